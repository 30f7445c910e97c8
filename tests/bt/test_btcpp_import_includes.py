"""BT.CPP XML import: ``<include>`` chains. Pinned by mutation testing of bt/btcpp_import.py
(issue 17, docs/testing.md)."""

from __future__ import annotations

import pytest
from evobt.bt import TreeError, parse
from evobt.bt.formats import load


def root(*parts: str) -> str:
    return '<root BTCPP_format="4">\n' + "\n".join(parts) + "\n</root>\n"


def bt(tree_id: str, body: str) -> str:
    return f'<BehaviorTree ID="{tree_id}">{body}</BehaviorTree>'


def test_an_included_file_includes_relative_to_its_own_folder(tmp_path):
    (tmp_path / "lib").mkdir()
    (tmp_path / "lib" / "leaf.xml").write_text(root(bt("Leaf", "<a/>")))
    (tmp_path / "lib" / "sub.xml").write_text(
        root(
            '<include path="leaf.xml"/>', bt("Sub", '<Fallback><SubTree ID="Leaf"/><b/></Fallback>')
        )
    )
    main = tmp_path / "main.xml"
    main.write_text(root('<include path="lib/sub.xml"/>', bt("Main", '<SubTree ID="Sub"/>')))
    assert load(main) == parse("(?* a b)")


def test_a_file_included_twice_is_refused(tmp_path):
    (tmp_path / "sub.xml").write_text(root(bt("Sub", "<a/>")))
    main = tmp_path / "main.xml"
    main.write_text(
        root(
            '<include path="sub.xml"/>', '<include path="sub.xml"/>', bt("M", '<SubTree ID="Sub"/>')
        )
    )
    with pytest.raises(
        TreeError, match=r"main.xml:3:\d+: <include>: include 'sub.xml' is included"
    ):
        load(main)


def test_an_error_in_an_included_file_names_that_file(tmp_path):
    (tmp_path / "sub.xml").write_text(root(bt("Sub", "<a>")))  # not closed
    main = tmp_path / "main.xml"
    main.write_text(root('<include path="sub.xml"/>', bt("M", '<SubTree ID="Sub"/>')))
    with pytest.raises(TreeError) as e:
        load(main)
    assert str(e.value).startswith(str(tmp_path / "sub.xml") + ":")
