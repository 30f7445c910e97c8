"""BehaviorTree.CPP v4 XML: export element names pinned against BT.CPP 4.x's documented node
semantics, leaf names BT.CPP loads, import of real BT.CPP files, and the XML round trip."""

from __future__ import annotations

import re

import pytest
from evobt.bt import (
    AlwaysFailure,
    AlwaysSuccess,
    Fallback,
    FallbackMem,
    ForceFailure,
    ForceSuccess,
    Inverter,
    Leaf,
    Parallel,
    Repeat,
    Retry,
    Sequence,
    SequenceMem,
    TreeError,
    Vocabulary,
    parse,
)
from evobt.bt.btcpp_names import RESERVED, decode_name, encode_name
from evobt.bt.btcpp_xml import from_xml, to_xml, xml_vocabulary
from evobt.bt.nodes import LEAF_NAME
from hypothesis import given, settings
from hypothesis import strategies as st

#: BT.CPP's findForbiddenChar (basic_types.cpp) and XML's element-name rule
BTCPP_FORBIDDEN = set(" \t\n\r<>&\"'/\\:*?|.")
XML_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_\-]*\Z")


def body(tree, vocabulary=None):
    """The lines inside <BehaviorTree>, without indentation."""
    xml = to_xml(tree, vocabulary)
    inner = xml.split('<BehaviorTree ID="MainTree">')[1].split("</BehaviorTree>")[0]
    return [line.strip() for line in inner.strip().splitlines()]


# --- export: which BT.CPP node each kind becomes ---------------------------------------

# (evobt text, first element) with the BT.CPP semantics that make it the right element
EXPORTED_AS = [
    # reactive: ReactiveSequence re-ticks from child 1 every tick (reactive_sequence.cpp)
    ("(-> a b)", "<ReactiveSequence>"),
    ("(? a b)", "<ReactiveFallback>"),
    # with memory: v4's Sequence resumes at the RUNNING child and restarts after a FAILURE;
    # SequenceWithMemory would retry the failed child, so it is never written
    ("(->* a b)", "<Sequence>"),
    ("(?* a b)", "<Fallback>"),
    # ParallelNode with the threshold and the failure count at which success is out of reach
    ("(par 2 a b c)", '<Parallel success_count="2" failure_count="2">'),
    ("(par 3 a b c)", '<Parallel success_count="3" failure_count="1">'),
    ("(not a)", "<Inverter>"),
    ("(force-success a)", "<ForceSuccess>"),
    ("(force-failure a)", "<ForceFailure>"),
    # Repeat/RetryUntilSuccessful return RUNNING between iterations (repeat_node.cpp); a
    # memory Sequence/Fallback of N copies loops within the tick as evobt's counters do
    ("(repeat 2 a)", '<Sequence name="evobt:repeat 2">'),
    ("(retry 3 a)", '<Fallback name="evobt:retry 3">'),
]


@pytest.mark.parametrize(("text", "element"), EXPORTED_AS)
def test_each_kind_is_written_as_the_btcpp_node_with_its_semantics(text, element):
    assert body(parse(text))[0] == element


def test_no_kind_is_written_as_a_btcpp_node_with_other_semantics():
    every = "(? (-> a (->* b c)) (?* (par 1 a b) (not (repeat 2 (retry 2 a)))))"
    lines = body(parse(every))
    for tag in ("SequenceWithMemory", "<Repeat", "RetryUntilSuccessful", "ParallelAll"):
        assert not any(tag in line for line in lines)


def test_repeat_and_retry_are_written_as_n_copies_of_the_child():
    assert body(parse("(repeat 3 (-> a b))")) == [
        '<Sequence name="evobt:repeat 3">',
        *["<ReactiveSequence>", "<a/>", "<b/>", "</ReactiveSequence>"] * 3,
        "</Sequence>",
    ]
    assert body(parse("(retry 2 a)")) == ['<Fallback name="evobt:retry 2">', "<a/>", "<a/>",
                                          "</Fallback>"]  # fmt: skip


def test_export_refuses_trees_whose_copies_would_be_too_large():
    tree = parse("(repeat 50 (repeat 50 (repeat 50 (-> a b))))")
    with pytest.raises(TreeError, match=r"would have 377551 elements.*N copies of x"):
        to_xml(tree)


# --- export: leaf names ------------------------------------------------------------------


def test_leaves_are_their_own_elements_even_under_reactive_controls():
    # BT.CPP's ReactiveSequence check looks children up by element name: <Action ID=...>
    # fails to load there ("Unknown node type: Action")
    lines = body(parse("(-> a.b Sequence door_open)"), Vocabulary(("door_open",), ()))
    assert lines == [
        "<ReactiveSequence>",
        "<a_x2E_b/>",
        "<_x53_equence/>",
        "<door_open/>",
        "</ReactiveSequence>",
    ]
    model = to_xml(parse("(-> a.b Sequence door_open)"), Vocabulary(("door_open",), ()))
    assert '<Action ID="a_x2E_b"/>' in model and '<Condition ID="door_open"/>' in model


@pytest.mark.parametrize(
    ("name", "written"),
    [
        ("door_open", "door_open"),
        ("a.b", "a_x2E_b"),
        ("alt>1000ft", "alt_x3E_1000ft"),
        ("x:y/z", "x_x3A_y_x2F_z"),
        ("Sequence", "_x53_equence"),
        ("AlwaysSuccess", "_x41_lwaysSuccess"),
        ("SubTree", "_x53_ubTree"),
        ("root", "_x72_oot"),
        ("Action", "_x41_ction"),
        ("a_x2E_b", "a_x5F_x2E_b"),
        ("b-2", "b-2"),  # a hyphen after the first character is a name character
        ("xmlfoo", "_x78_mlfoo"),  # XML reserves names starting with "xml", in any case
        ("XmlFoo", "_x58_mlFoo"),
    ],
)
def test_names_are_escaped_reversibly(name, written):
    assert encode_name(name) == written
    assert decode_name(written) == name


leaf_names = st.from_regex(LEAF_NAME, fullmatch=True).filter(lambda n: len(n) < 40)


@settings(max_examples=400, deadline=None)
@given(leaf_names | st.sampled_from(sorted(RESERVED)))
def test_every_leaf_name_exports_to_a_name_btcpp_loads_and_back(name):
    written = encode_name(name)
    assert XML_NAME.match(written)
    assert not BTCPP_FORBIDDEN & set(written)
    assert written not in RESERVED and not written.lower().startswith("xml")
    assert decode_name(written) == name


# --- the XML round trip --------------------------------------------------------------------

NAMES = ("a", "door_open", "x.y", "Sequence", "alt>1000ft", "b-2", "_x41_", "Repeat")


def trees():
    def extend(children):
        kids = st.lists(children, min_size=1, max_size=3).map(tuple)
        return st.one_of(
            *(kids.map(k) for k in (Sequence, Fallback, SequenceMem, FallbackMem)),
            kids.flatmap(lambda cs: st.integers(1, len(cs)).map(lambda k: Parallel(k, cs))),
            *(children.map(k) for k in (Inverter, ForceSuccess, ForceFailure)),
            st.tuples(st.integers(1, 4), children).map(lambda t: Repeat(*t)),
            st.tuples(st.integers(1, 4), children).map(lambda t: Retry(*t)),
        )

    leaves = st.sampled_from(NAMES).map(Leaf) | st.sampled_from((AlwaysSuccess(), AlwaysFailure()))
    return st.recursive(leaves, extend, max_leaves=12)


@settings(max_examples=300, deadline=None)
@given(trees(), st.sets(st.sampled_from(NAMES)))
def test_xml_round_trip_keeps_every_tree_and_its_model(tree, conditions):
    vocabulary = Vocabulary(sorted(conditions), sorted(set(NAMES) - conditions))
    xml = to_xml(tree, vocabulary)
    assert from_xml(xml, vocabulary) == tree
    model = xml_vocabulary(xml)
    assert from_xml(to_xml(tree, model)) == tree
    assert to_xml(from_xml(xml), model) == xml  # the TreeNodesModel survives re-export


def test_a_memory_sequence_that_is_not_a_repeat_stays_one():
    wrap = '<root BTCPP_format="4"><BehaviorTree ID="T">{}</BehaviorTree></root>'
    assert from_xml(wrap.format("<Sequence><a/><a/></Sequence>")) == parse("(->* a a)")
    edited = '<Sequence name="evobt:repeat 2"><a/><b/></Sequence>'
    assert from_xml(wrap.format(edited)) == parse("(->* a b)")


def test_tree_ids_btcpp_would_refuse_are_refused_at_export():
    # BT.CPP: "The attribute [ID] of tag <BehaviorTree> must not use the name of a registered
    # Node", and IDs are model names (no . : / ...)
    with pytest.raises(TreeError, match="a leaf has that name") as err:
        to_xml(parse("(-> MainTree b)"))
    assert err.value.source == "xml export"
    assert str(err.value).endswith("tree named like a node; pass another tree_id")
    assert '<BehaviorTree ID="Other">' in to_xml(parse("(-> MainTree b)"), tree_id="Other")
    for bad in ("Main.Tree", "Sequence", ""):
        with pytest.raises(TreeError, match="cannot export with tree_id"):
            to_xml(parse("a"), tree_id=bad)


@pytest.mark.parametrize("bad", ["xmlTree", "XMLTree", "Xml_1"])
def test_tree_ids_starting_with_xml_in_any_case_are_refused(bad):
    # XML reserves names that start with "xml" in any mix of cases
    with pytest.raises(TreeError) as err:
        to_xml(parse("a"), tree_id=bad)
    assert err.value.source == "xml export"
    assert str(err.value).endswith("(without spaces, . : / and the like)")
    assert f"tree_id={bad!r}" in str(err.value)


def test_a_tree_id_with_forbidden_characters_names_them():
    with pytest.raises(TreeError, match=r"\(without \. /\)") as err:
        to_xml(parse("a"), tree_id="a.b/c")
    assert err.value.source == "xml export"
    assert to_xml(parse("a"), tree_id="MyTree_x2").count('ID="MyTree_x2"') == 1


@pytest.mark.parametrize(
    ("export", "message"),
    [
        (
            lambda: to_xml(parse("(give-up-after 2 a)")),
            "cannot export (give-up-after 2 ...): BT.CPP 4 has no node that counts a child's "
            "failures over an episode (a blackboard script would, but it is not a node and "
            "needs the counter initialised outside the tree); export the tree without it",
        ),
        (
            lambda: to_xml(parse("(-> a b)"), ports=(("a", ()),)),
            "cannot export with ports: they were recorded for 1 leaves, the tree has 2 and "
            "differs at leaf 2; the tree changed since read_xml: export it without ports=",
        ),
        (
            lambda: to_xml(parse("(-> a b)"), ports=(("a", ()), ("c", ()))),
            "cannot export with ports: they were recorded for 2 leaves, the tree has 2 and "
            "differs at leaf 2; the tree changed since read_xml: export it without ports=",
        ),
        (
            lambda: to_xml(parse("a"), ports=(("a", (("ID", "x"),)),)),
            "cannot export port 'ID' of leaf 'a': a port is an XML name that is not ID, "
            "_autoremap or a pre/post-condition script",
        ),
    ],
    ids=["give_up_after", "ports_fewer", "ports_other_leaf", "port_name"],
)
def test_export_refusals_say_what_is_wrong_and_come_from_the_xml_export(export, message):
    with pytest.raises(TreeError) as err:
        export()
    assert err.value.source == "xml export"
    assert str(err.value) == f"xml export: {message}"
