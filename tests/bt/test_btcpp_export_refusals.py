"""BT.CPP XML export: the written layout, the element limit, and what each refusal says word
for word. Pinned by mutation testing of bt/btcpp_xml.py (issue 17, docs/testing.md)."""

from __future__ import annotations

import pytest
from evobt.bt import TreeError, Vocabulary, parse
from evobt.bt.btcpp_import import MAX_EXPORT_NODES
from evobt.bt.btcpp_xml import exported_size, to_xml

WRITTEN = """\
<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveSequence>
      <c/>
      <ReactiveFallback>
        <a/>
        <Inverter>
          <b/>
        </Inverter>
      </ReactiveFallback>
    </ReactiveSequence>
  </BehaviorTree>
  <TreeNodesModel>
    <Action ID="a"/>
    <Action ID="b"/>
    <Condition ID="c"/>
  </TreeNodesModel>
</root>
"""


def test_the_export_is_indented_two_spaces_per_level_under_the_declaration():
    assert to_xml(parse("(-> c (? a (not b)))"), Vocabulary(["c"], ["a", "b"])) == WRITTEN


def test_a_tree_of_exactly_the_element_limit_exports_and_one_more_is_refused():
    # 1 + 369 * (1 + 270) = 100 000 elements; 1 + 400 * (1 + 249) = 100 001
    at_limit = parse("(repeat 369 (repeat 270 a))")
    assert exported_size(at_limit) == MAX_EXPORT_NODES == 100_000
    assert to_xml(at_limit).count("<a/>") == 369 * 270
    with pytest.raises(TreeError) as e:
        to_xml(parse("(repeat 400 (repeat 249 a))"))
    assert str(e.value) == (
        "xml export: cannot export: the BT.CPP tree would have 100001 elements (limit 100000); "
        "each (repeat N x) / (retry N x) is written as N copies of x"
    )


@pytest.mark.parametrize("tree_id", ["xmlTree", "XMLTree", "XmlTree"])
def test_tree_ids_starting_with_xml_in_any_case_are_refused(tree_id):
    # XML reserves names that start with "xml" in any case
    with pytest.raises(TreeError, match=f"^xml export: cannot export with tree_id='{tree_id}'"):
        to_xml(parse("a"), tree_id=tree_id)


ID_TEXT = "xml export: cannot export with tree_id={!r}: BT.CPP needs a model name that is not a "
PORTS_TEXT = (
    "xml export: cannot export with ports: they were recorded for {} leaves, the tree has {} "
    "and differs at leaf {}; the tree changed since read_xml: export it without ports="
)


@pytest.mark.parametrize(
    ("text", "options", "message"),
    [
        (
            "(? (give-up-after 2 a) b)",
            {},
            "xml export: cannot export (give-up-after 2 ...): BT.CPP 4 has no node that counts a "
            "child's failures over an episode (a blackboard script would, but it is not a node "
            "and needs the counter initialised outside the tree); export the tree without it",
        ),
        ("a", {"tree_id": "Main.Tree"}, ID_TEXT.format("Main.Tree") + "built-in (without .)"),
        ("a", {"tree_id": "a b:c"}, ID_TEXT.format("a b:c") + "built-in (without   :)"),
        (
            "a",
            {"tree_id": "Sequence"},
            ID_TEXT.format("Sequence") + "built-in (without spaces, . : / and the like)",
        ),
        (
            "(-> MainTree b)",
            {},
            "xml export: cannot export with tree_id='MainTree': a leaf has that name, and BT.CPP "
            "refuses a tree named like a node; pass another tree_id",
        ),
        # as many ports as leaves, but for another leaf
        ("(-> a c)", {"ports": (("a", ()), ("b", ()))}, PORTS_TEXT.format(2, 2, 2)),
        # the recorded leaves are the first of the tree's: it differs where they end
        ("(-> a b c)", {"ports": (("a", ()), ("b", ()))}, PORTS_TEXT.format(2, 3, 3)),
        (
            "a",
            {"ports": (("a", (("_skipIf", "x"),)),)},
            "xml export: cannot export port '_skipIf' of leaf 'a': a port is an XML name that is "
            "not ID, _autoremap or a pre/post-condition script",
        ),
    ],
    ids=["give-up-after", "dot", "space-colon", "builtin", "leaf-name", "ports", "prefix", "port"],
)
def test_every_export_refusal_says_what_is_wrong_word_for_word(text, options, message):
    with pytest.raises(TreeError) as e:
        to_xml(parse(text), **options)
    assert str(e.value) == message
