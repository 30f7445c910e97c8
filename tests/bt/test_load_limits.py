"""Reading a tree is bounded: its size in nodes, its file in bytes, and a file that is no
regular file (a folder, a FIFO, /dev/zero, a pipe) is read once or refused, never waited on."""

import os
import re
import subprocess
import sys
import time

import pytest
from evobt.bt import TreeError
from evobt.bt.formats import MAX_TREE_FILE_BYTES, load, load_xml_tree
from evobt.bt.nodes import MAX_TREE_NODES


def test_a_tree_of_more_nodes_than_supported_is_refused_in_every_format(tmp_path):
    leaves = " ".join(["a"] * MAX_TREE_NODES)
    (tmp_path / "big.bt").write_text(f"(-> {leaves})")
    with pytest.raises(TreeError, match=r"big\.bt: a tree of 20,001 nodes: at most 20,000"):
        load(tmp_path / "big.bt")
    assert len(load(f"(-> {' '.join(['a'] * (MAX_TREE_NODES - 1))})").children) == 19_999
    with pytest.raises(TreeError, match="at most 20,000"):
        load_xml_tree(tmp_path / "big.bt")


def test_subtrees_used_twice_per_level_are_refused_before_they_blow_up(tmp_path):
    trees = "".join(
        f'<BehaviorTree ID="T{i}"><Sequence><SubTree ID="T{i + 1}"/><SubTree ID="T{i + 1}"/>'
        "</Sequence></BehaviorTree>"
        for i in range(40)
    )
    xml = (
        f'<root BTCPP_format="4" main_tree_to_execute="T0">{trees}'
        '<BehaviorTree ID="T40"><a/></BehaviorTree></root>'
    )
    (tmp_path / "fan.xml").write_text(xml)
    t0 = time.perf_counter()
    with pytest.raises(TreeError, match="more than 20,000 nodes with its <SubTree>s inlined"):
        load(tmp_path / "fan.xml")
    assert time.perf_counter() - t0 < 30  # 2**40 leaves otherwise


def test_a_file_larger_than_any_tree_is_refused_unread(tmp_path):
    with pytest.raises(TreeError, match=r"/dev/zero: larger than 16 MB: not a tree file"):
        load("/dev/zero", fmt="text")
    assert MAX_TREE_FILE_BYTES == 16 * 2**20


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="POSIX FIFOs")
def test_a_fifo_nothing_writes_to_reads_as_empty_and_a_folder_is_named(tmp_path):
    os.mkfifo(tmp_path / "f.bt")
    with pytest.raises(TreeError, match=r"f\.bt.*empty"):
        load(tmp_path / "f.bt")
    with pytest.raises(TreeError, match="a folder, not a tree file"):
        load(str(tmp_path) + "/")


def test_show_reads_a_tree_from_a_pipe_once():
    out = subprocess.run(
        [sys.executable, "-m", "evobt.evo.cli", "show", "/dev/stdin"],
        input="(-> a (? b c))",
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == ["→", "├──", "a", "└──", "?", "├──", "b", "└──", "c"]


def test_a_regular_file_is_read_without_touching_its_blocking_mode(tmp_path, monkeypatch):
    def refuse(fd, blocking):  # Windows: set_blocking works on pipes only (or not at all)
        raise OSError(1, "Incorrect function")

    monkeypatch.setattr(os, "set_blocking", refuse)
    (tmp_path / "t.bt").write_text("(-> a b)")
    assert len(load(tmp_path / "t.bt").children) == 2


def test_subtree_elements_are_not_counted_as_nodes(tmp_path):
    leaves = "".join("<a/>" for _ in range(MAX_TREE_NODES - 2))
    xml = (
        '<root BTCPP_format="4" main_tree_to_execute="M">'
        '<BehaviorTree ID="M"><Sequence><SubTree ID="S"/></Sequence></BehaviorTree>'
        f'<BehaviorTree ID="S"><Sequence>{leaves}</Sequence></BehaviorTree></root>'
    )
    (tmp_path / "t.xml").write_text(xml)
    assert len(load(tmp_path / "t.xml").children[0].children) == MAX_TREE_NODES - 2


def test_a_known_leaf_with_children_is_called_a_leaf():
    from evobt.bt.vocabulary import Vocabulary

    voc = Vocabulary(conditions=("near",), actions=("go",))
    xml = '<root BTCPP_format="4"><BehaviorTree ID="M"><go><near/></go></BehaviorTree></root>'
    with pytest.raises(TreeError, match="<go>: a leaf cannot have child elements"):
        load(xml, voc)


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("(always-success x)", "(always-success ...) takes no children, found 1"),
        ('{"type": "Sequence", "children": []}', "non-empty list, found an empty list"),
        ("(-> ünï)", "expected ASCII letters"),
    ],
)
def test_malformed_nodes_are_named_in_their_errors(text, message):
    with pytest.raises(TreeError, match=re.escape(message)):
        load(text)
