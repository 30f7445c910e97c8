"""What the XML reader says about a file that is not BT.CPP XML: the reason, the file, the
line and the column, exactly (mutation testing found these unpinned)."""

from __future__ import annotations

import pytest
from evobt.bt import TreeError, parse
from evobt.bt.btcpp_xml import from_xml


def error_of(xml: str) -> TreeError:
    with pytest.raises(TreeError) as info:
        from_xml(xml, source="f.xml")
    return info.value


@pytest.mark.parametrize(
    ("xml", "where", "message"),
    [
        (  # text between elements, the first 30 characters quoted
            '<root BTCPP_format="4">\n  <BehaviorTree ID="T">\n'
            "    <a/> stray words that go on and on and on\n  </BehaviorTree>\n</root>\n",
            (3, 9),
            "unexpected text 'stray words that go on and on ': BT.CPP XML holds only elements",
        ),
        (
            '<root BTCPP_format="4">\n  <BehaviorTree ID="T">\n    <a></b>\n'
            "  </BehaviorTree>\n</root>\n",
            (3, 10),
            "malformed XML: mismatched tag",
        ),
        (  # cut off: the parser is told the text is all there is
            '<root BTCPP_format="4">\n  <BehaviorTree ID="T">\n    <a/>\n',
            (4, 1),
            "malformed XML: no element found",
        ),
        ("", (1, 1), "malformed XML: no element found"),
    ],
    ids=["text", "mismatched", "truncated", "empty"],
)
def test_a_file_that_is_not_xml_of_elements_is_refused_at_its_line_and_column(xml, where, message):
    e = error_of(xml)
    assert (e.source, e.line, e.column, e.message) == ("f.xml", *where, message)
    assert str(e) == f"f.xml:{where[0]}:{where[1]}: {message}"


def test_text_inside_the_node_models_is_port_documentation_not_an_error():
    xml = (
        '<root BTCPP_format="4">\n  <BehaviorTree ID="T"><a/></BehaviorTree>\n'
        '  <TreeNodesModel><Action ID="a"><input_port name="x">what x is</input_port>'
        "</Action></TreeNodesModel>\n</root>\n"
    )
    assert from_xml(xml) == parse("a")


def test_a_bare_ampersand_in_an_attribute_is_read_as_the_ampersand_it_is():
    # tinyxml2 (BT.CPP) accepts a bare "&"; so does the reader, keeping it as written
    xml = '<root BTCPP_format="4" main_tree_to_execute="A&B">\n'
    xml += '  <BehaviorTree ID="T"><a/></BehaviorTree>\n</root>\n'
    assert error_of(xml).message == "<root>: no <BehaviorTree ID='A&B'>; found ['T']"
    ok = xml.replace('ID="T"', 'ID="A&B"')
    assert from_xml(ok) == parse("a")


def leaf_error(body: str, **kw) -> TreeError:
    xml = '<root BTCPP_format="4">\n  <BehaviorTree ID="T">\n    ' + body
    xml += '\n  </BehaviorTree>\n  <BehaviorTree ID="Action"><b/></BehaviorTree>\n</root>\n'
    with pytest.raises(TreeError) as info:
        from_xml(xml, source="f.xml", tree_id="T", **kw)
    e = info.value
    assert (e.source, e.line, e.column) == ("f.xml", 3, 5)
    return e


@pytest.mark.parametrize(
    ("body", "message"),
    [
        (
            '<MoveTo goal="{g}" speed="2"/>',
            "<MoveTo>: ports (goal, speed) on leaf 'MoveTo' are not kept by from_xml/load, "
            "which return a bare tree (evobt leaves are names, ports have no meaning for GP "
            "leaves): read it with evobt.bt.btcpp_xml.read_xml (or `evobt show FILE --format "
            "xml`), which keeps them for export, or remove the ports",
        ),
        (
            "<MoveTo><b/></MoveTo>",
            "<MoveTo>: unknown node type <MoveTo> with child elements: the nodes with children "
            "evobt reads are Fallback, ForceFailure, ForceSuccess, Inverter, Parallel, "
            "ReactiveFallback, ReactiveSequence, Repeat, RetryUntilSuccessful, Sequence (any "
            "other tag is a leaf, which has none)",
        ),
        ('<Action ID="a"><b/></Action>', "<Action>: a leaf cannot have child elements"),
        (
            '<Action ID="a b"/>',
            "<Action>: invalid leaf name 'a b': expected ASCII letters, digits and "
            "_ - . : / < > = + %, not starting with a digit",
        ),
        (  # BT.CPP takes an ID that no registered node has for the tree's: a subtree
            '<Action ID="Action"/>',
            "<Action>: names a <BehaviorTree>: write <SubTree ID='Action'/> to use it (BT.CPP "
            "would not load it as a leaf)",
        ),
    ],
    ids=["ports", "unknown_parent", "children", "bad_name", "a_tree_by_its_id"],
)
def test_a_leaf_that_cannot_be_one_is_refused_with_the_reason_at_its_element(body, message):
    assert leaf_error(body).message == message


def test_an_unknown_leaf_is_refused_at_its_element_with_the_closest_names():
    from evobt.bt import Vocabulary
    from evobt.bt.errors import UnknownLeafError

    e = leaf_error("<movv/>", vocabulary=Vocabulary(actions=("move", "b"), conditions=()))
    assert isinstance(e, UnknownLeafError)
    assert e.message == "unknown leaf 'movv': did you mean 'move'?"


def trees_error(*trees: str, reader=from_xml) -> TreeError:
    xml = '<root BTCPP_format="4" main_tree_to_execute="T">\n' + "\n".join(trees) + "\n</root>\n"
    with pytest.raises(TreeError) as info:
        reader(xml, source="f.xml")
    return info.value


def tree(body: str, tree_id: str = "T") -> str:
    return f'  <BehaviorTree ID="{tree_id}">{body}</BehaviorTree>'


@pytest.mark.parametrize(
    ("trees", "where", "message"),
    [
        (
            [tree("<SubTree/>")],
            (2, 24),
            "<SubTree>: needs an ID attribute naming a <BehaviorTree>",
        ),
        (
            [tree('<SubTree ID="A" x="{a}" y="{b}"/>'), tree("<a/>", "A")],
            (2, 24),
            "<SubTree>: port remapping (x, y) is not supported: the subtree is inlined; use "
            '_autoremap="true" with the same keys',
        ),
        (
            [tree('<SubTree ID="B"/>'), tree("<a/>", "A")],
            (2, 24),
            "<SubTree>: no <BehaviorTree ID='B'>; found ['A', 'T'] (a tree registered in C++ is "
            "not in the file: <include> the file that defines it)",
        ),
        (  # T -> A -> T -> A: refused where A would be inlined inside itself
            [tree('<SubTree ID="A"/>'), tree('<SubTree ID="T"/>', "A")],
            (2, 24),
            "<SubTree>: subtree 'A' uses itself: A -> T",
        ),
        (
            [tree('<SubTree ID="A"/>'), tree("<a/><b/>", "A")],
            (3, 3),
            "<BehaviorTree>: must hold exactly one root node, found 2",
        ),
        (  # only Parallel has attributes of its own
            [tree('<Sequence success_count="1"><a/></Sequence>')],
            (2, 24),
            "<Sequence>: attribute 'success_count' is not supported; allowed: name",
        ),
        (
            [tree('<Parallel foo="1"><a/></Parallel>')],
            (2, 24),
            "<Parallel>: attribute 'foo' is not supported; allowed: name, success_count, "
            "failure_count",
        ),
        ([tree("<Sequence/>")], (2, 24), "<Sequence>: needs at least one child element"),
    ],
    ids=[
        "subtree_without_id",
        "remapping",
        "missing_subtree",
        "cycle",
        "two_roots",
        "sequence_attribute",
        "parallel_attribute",
        "empty_sequence",
    ],
)
def test_a_subtree_or_control_node_that_cannot_be_read_is_refused_with_the_reason(
    trees, where, message
):
    e = trees_error(*trees)
    assert (e.source, e.line, e.column, e.message) == ("f.xml", *where, message)


def test_autoremap_1_shares_the_blackboard_as_true_does():
    from evobt.bt.btcpp_xml import read_xml

    inner = tree('<a x="{k}"/>', "A")
    for flag in ("true", "1", " TRUE "):
        xml = '<root BTCPP_format="4" main_tree_to_execute="T">\n'
        xml += tree(f'<SubTree ID="A" _autoremap="{flag}"/>') + "\n" + inner + "\n</root>\n"
        assert read_xml(xml).tree == parse("a")
    e = trees_error(tree('<SubTree ID="A" _autoremap="0"/>'), inner, reader=read_xml)
    assert e.message.startswith("<a>: port x='{k}' of leaf 'a' in subtree 'A': the subtree has")


def nested(n: int, leaf: str = "<a/>") -> str:
    return "<Inverter>" * n + leaf + "</Inverter>" * n


@pytest.fixture
def deep_stack():
    """Room on the stack for 200 levels under a tracer or mutmut's trampolines too."""
    import sys

    before = sys.getrecursionlimit()
    sys.setrecursionlimit(max(before, 20_000))
    yield
    sys.setrecursionlimit(before)


def test_elements_nested_200_deep_are_read_and_201_refused_a_subtree_counting_as_one(
    deep_stack,
):
    from evobt.bt.btcpp_import import MAX_NESTING

    assert MAX_NESTING == 200
    xml = '<root BTCPP_format="4" main_tree_to_execute="T">\n{}\n</root>\n'
    assert from_xml(xml.format(tree(nested(199)))) == parse("(not " * 199 + "a" + ")" * 199)
    deep = trees_error(tree(nested(200)))
    assert deep.message == "<a>: trees nested deeper than 200 levels are not supported"
    # the SubTree element is one level, its tree's root the next
    assert from_xml(xml.format(tree('<SubTree ID="A"/>') + "\n" + tree(nested(198), "A")))
    deep = trees_error(tree('<SubTree ID="A"/>'), tree(nested(199), "A"))
    assert deep.message == "<a>: trees nested deeper than 200 levels are not supported"
    sequences = "<Sequence>" * 199 + "<a/>" + "</Sequence>" * 199
    assert from_xml(xml.format(tree(sequences)))
    assert trees_error(tree("<Sequence>" + sequences + "</Sequence>")).line == 2


@pytest.mark.parametrize(
    ("xml", "where", "message"),
    [
        (
            '<BehaviorTree ID="T"><a/></BehaviorTree>\n',
            (1, 1),
            '<BehaviorTree>: expected <root BTCPP_format="4"> as the top element',
        ),
        (  # a tree without an ID is the tree of ID ""
            '<root BTCPP_format="4">\n  <BehaviorTree><a/></BehaviorTree>\n'
            "  <BehaviorTree><b/></BehaviorTree>\n</root>\n",
            (3, 3),
            "<BehaviorTree>: a second <BehaviorTree ID=''>",
        ),
        (
            '<root BTCPP_format="4">\n  <BehaviorTree ID="T"><a/></BehaviorTree>\n'
            "  <Foo/>\n</root>\n",
            (3, 3),
            "<Foo>: expected <BehaviorTree>, <include> or <TreeNodesModel> in <root>",
        ),
        (
            '<root BTCPP_format="4">\n  <TreeNodesModel/>\n</root>\n',
            (1, 1),
            "<root>: has no <BehaviorTree ID=...> element",
        ),
        (
            '<root BTCPP_format="4">\n  <BehaviorTree ID="A"><a/></BehaviorTree>\n'
            '  <BehaviorTree ID="B"><b/></BehaviorTree>\n</root>\n',
            (1, 1),
            "<root>: several <BehaviorTree> (['A', 'B']) and no main_tree_to_execute: name the "
            "tree to import (tree_id=..., or evobt show --tree-id ID)",
        ),
        (
            '<root BTCPP_format="4">\n  <include ros_pkg="p" path="x.xml"/>\n</root>\n',
            (2, 3),
            "<include>: ros_pkg includes are not supported; use a relative path",
        ),
        (
            '<root BTCPP_format="4">\n  <include/>\n</root>\n',
            (2, 3),
            "<include>: needs a path attribute",
        ),
    ],
    ids=["not_root", "two_without_id", "other_element", "no_tree", "several", "ros", "no_path"],
)
def test_a_file_whose_root_cannot_be_read_is_refused_with_the_reason(xml, where, message):
    e = error_of(xml)
    assert (e.source, e.line, e.column, e.message) == ("f.xml", *where, message)


def test_only_action_and_condition_models_describe_leaves():
    from evobt.bt.btcpp_xml import read_xml

    def read(model_tag):
        xml = '<root BTCPP_format="4" main_tree_to_execute="T">\n'
        xml += tree('<SubTree ID="A"/>') + "\n" + tree("<a/>", "A") + "\n"
        xml += f'  <TreeNodesModel><{model_tag} ID="a"><input_port name="x" default="{{k}}"/>'
        xml += f"</{model_tag}></TreeNodesModel>\n</root>\n"
        return read_xml(xml, source="f.xml")

    assert read("Decorator").tree == parse("a")  # a Decorator model is not leaf a's
    with pytest.raises(TreeError, match=r"^f.xml:3:24: <a>: port x='\{k\}' \(its default in"):
        read("Action")


def included(tmp_path, main_body: str, files: dict[str, str]) -> TreeError:
    tmp_path.mkdir(parents=True, exist_ok=True)
    for name, text in files.items():
        (tmp_path / name).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / name).write_text(text)
    main = tmp_path / "main.xml"
    main.write_text('<root BTCPP_format="4">\n' + main_body + "\n</root>\n")
    with pytest.raises(TreeError) as info:
        from_xml(main.read_text(), source=str(main), path=main)
    return info.value


def test_include_refusals_name_the_include_and_what_went_wrong(tmp_path):
    main = str(tmp_path / "main.xml")
    e = included(tmp_path / "a", '  <include path="../x.xml"/>', {})
    assert e.message == f"<include>: include '../x.xml' leaves the folder {str(tmp_path / 'a')!r}"
    e = included(tmp_path, '  <include path="none.xml"/>', {})
    assert (e.source, e.line, e.message) == (
        main,
        2,
        "<include>: cannot read include 'none.xml': No such file or directory",
    )
    sub = '<root BTCPP_format="4">\n  <BehaviorTree ID="S"><a/></BehaviorTree>\n</root>\n'
    e = included(tmp_path, '  <include path="s.xml"/>\n  <include path="s.xml"/>', {"s.xml": sub})
    assert (e.line, e.message) == (
        3,
        "<include>: include 's.xml' is included twice (or includes itself)",
    )
    # an error inside an included file is that file's, at its line
    bad = '<root BTCPP_format="4">\n  <BehaviorTree ID="S"><a></b></BehaviorTree>\n</root>\n'
    e = included(tmp_path, '  <include path="lib/bad.xml"/>', {"lib/bad.xml": bad})
    assert (e.source, e.line) == (str((tmp_path / "lib/bad.xml").resolve()), 2)
    assert e.message == "malformed XML: mismatched tag"
    # an included file's own includes are read relative to it
    nested = '<root BTCPP_format="4">\n  <include path="../none.xml"/>\n</root>\n'
    e = included(tmp_path, '  <include path="lib/n.xml"/>', {"lib/n.xml": nested})
    assert e.message == "<include>: cannot read include '../none.xml': No such file or directory"
    assert e.source == str((tmp_path / "lib/n.xml").resolve())


def one_tree_error(body: str, reader=from_xml) -> TreeError:
    return trees_error(tree(body), reader=reader)


@pytest.mark.parametrize(
    ("body", "message"),
    [
        ("<Action/>", "<Action>: needs an ID attribute naming the leaf"),
        (
            '<a _post="x:=1" _skipIf="y"/>',
            "<a>: pre/post-condition scripts (_post, _skipIf) are not supported: evobt nodes "
            "have no blackboard; remove them",
        ),
        (
            '<Repeat num_cycles="1" foo="2"><a/></Repeat>',
            "<Repeat>: attribute 'foo' is not supported; allowed: name, num_cycles",
        ),
        (
            '<Repeat num_cycles="1"><a/><b/></Repeat>',
            "<Repeat>: takes exactly one child element, found 2",
        ),
        (
            '<Parallel success_count="x"><a/></Parallel>',
            "<Parallel>: attribute success_count='x' is not an integer",
        ),
        (
            '<Parallel success_count="0"><a/><b/></Parallel>',
            "<Parallel>: success_count=0 failure_count=1 with 2 children cannot be represented: "
            "evobt's (par K ...) fails exactly when success is out of reach, i.e. "
            "failure_count must be 3",
        ),
        (
            '<Parallel success_count="1" failure_count="0"><a/><b/></Parallel>',
            "<Parallel>: success_count=1 failure_count=0 with 2 children cannot be represented: "
            "evobt's (par K ...) fails exactly when success is out of reach, i.e. "
            "failure_count must be 2",
        ),
    ],
    ids=[
        "action_without_id",
        "scripts",
        "repeat_attribute",
        "repeat_children",
        "not_int",
        "zero",
        "zero_failures",
    ],
)
def test_a_node_written_wrongly_is_refused_with_the_reason(body, message):
    e = one_tree_error(body)
    assert (e.line, e.column, e.message) == (2, 24, message)


def test_the_no_kind_refusal_says_what_to_do():
    e = one_tree_error('<Delay delay_msec="5"><a/></Delay>')
    assert e.message == (
        "<Delay>: not supported: evobt has no node kind with its BT.CPP semantics (remove it, "
        "or replace it by a leaf of your own)"
    )


@pytest.mark.parametrize(
    ("success", "failure", "threshold"),
    [
        ("-1", "1", 3),  # BT.CPP's defaults: all must succeed, one failure fails
        ("-2", "2", 2),
        ("-3", "3", 1),
        ("2", "-2", 2),  # failure_count -2 of 3 children: 2
        ("1", "-1", 1),
        ("3", "-3", 3),
    ],
)
def test_negative_parallel_counts_count_from_the_number_of_children(success, failure, threshold):
    xml = '<root BTCPP_format="4">\n' + tree(
        f'<Parallel success_count="{success}" failure_count="{failure}"><a/><b/><c/></Parallel>'
    )
    assert from_xml(xml + "\n</root>\n") == parse(f"(par {threshold} a b c)")


def test_a_repeat_of_one_may_have_a_name_and_counts_as_a_level(deep_stack):
    named = tree('<Repeat num_cycles="1" name="again"><a/></Repeat>')
    assert from_xml('<root BTCPP_format="4">\n' + named + "\n</root>\n") == parse("(repeat 1 a)")
    chain = '<Repeat num_cycles="1">' * 199 + "<a/>" + "</Repeat>" * 199
    assert from_xml('<root BTCPP_format="4">\n' + tree(chain) + "\n</root>\n")
    deeper = '<Repeat num_cycles="1">' + chain + "</Repeat>"
    assert one_tree_error(deeper).message == (
        "<a>: trees nested deeper than 200 levels are not supported"
    )


@pytest.mark.parametrize(
    ("ports", "refused"),
    [
        ('x="{k}"', True),
        ('x=" {k} "', True),  # spaces around a pointer, as BT.CPP strips them
        ('x="&#9;{k}"', False),  # a tab (the XML's attribute rules keep &#9;): a literal
        ('x="{}"', False),  # too short to name an entry
        ('x="{@}"', False),  # the root blackboard
        ('x="X{k}X"', False),  # only spaces are stripped
        ('y="literal" x="{k}"', True),  # every port is looked at
        ('y="{@g}" x="{k}"', True),
    ],
)
def test_which_port_values_a_subtree_without_autoremap_refuses(ports, refused):
    from evobt.bt.btcpp_xml import read_xml

    xml = '<root BTCPP_format="4" main_tree_to_execute="T">\n'
    xml += tree('<SubTree ID="A"/>') + "\n" + tree(f"<a {ports}/>", "A") + "\n</root>\n"
    if not refused:
        assert read_xml(xml).tree == parse("a")
        return
    with pytest.raises(TreeError) as info:
        read_xml(xml, source="f.xml")
    key = "x"
    assert info.value.message.startswith(f"<a>: port {key}=")
    assert info.value.message.endswith(
        "of leaf 'a' in subtree 'A': the subtree has its own blackboard (no "
        '_autoremap="true" on every <SubTree> above it, or a private _key), so inlined it '
        'would read the parent\'s; use _autoremap="true" and a public key'
    )


def test_a_private_key_is_refused_even_with_autoremap_and_a_model_port_needs_a_default():
    from evobt.bt.btcpp_xml import read_xml

    def read(leaf, model=""):
        xml = '<root BTCPP_format="4" main_tree_to_execute="T">\n'
        xml += tree('<SubTree ID="A" _autoremap="true"/>') + "\n" + tree(leaf, "A") + "\n"
        xml += f"  <TreeNodesModel>{model}</TreeNodesModel>\n</root>\n"
        return read_xml(xml)

    assert read('<a x="{k}"/>').tree == parse("a")
    for private in ('<a x="{_k}"/>', '<a x="{_}"/>'):
        with pytest.raises(TreeError, match="a private _key"):
            read(private)
    # a model port without a default says nothing about the value
    assert read("<a/>", '<Action ID="a"><input_port name="x"/></Action>').tree == parse("a")


def test_a_file_that_includes_itself_is_refused(tmp_path):
    main = tmp_path / "main.xml"
    main.write_text('<root BTCPP_format="4">\n  <include path="main.xml"/>\n</root>\n')
    with pytest.raises(TreeError, match="include 'main.xml' is included twice"):
        from_xml(main.read_text(), path=main)


def test_read_xml_checks_the_vocabulary_and_reads_includes(tmp_path):
    from evobt.bt import Vocabulary
    from evobt.bt.btcpp_xml import read_xml
    from evobt.bt.errors import UnknownLeafError

    (tmp_path / "s.xml").write_text(
        '<root BTCPP_format="4">\n  <BehaviorTree ID="S"><a/></BehaviorTree>\n</root>\n'
    )
    main = tmp_path / "main.xml"
    main.write_text(
        '<root BTCPP_format="4" main_tree_to_execute="M">\n  <include path="s.xml"/>\n'
        '  <BehaviorTree ID="M"><SubTree ID="S"/></BehaviorTree>\n</root>\n'
    )
    assert read_xml(main.read_text(), path=main).tree == parse("a")
    with pytest.raises(UnknownLeafError, match="unknown leaf 'a'"):
        read_xml(main.read_text(), Vocabulary(actions=("b",), conditions=()), path=main)


def test_the_main_tree_must_hold_one_root_node():
    e = one_tree_error("<a/><b/>")
    assert (e.line, e.column, e.message) == (
        2,
        3,
        "<BehaviorTree>: must hold exactly one root node, found 2",
    )


def test_an_include_of_the_file_that_includes_it_is_refused_there(tmp_path):
    (tmp_path / "s.xml").write_text(
        '<root BTCPP_format="4">\n  <include path="main.xml"/>\n</root>\n'
    )
    main = tmp_path / "main.xml"
    main.write_text('<root BTCPP_format="4">\n  <include path="s.xml"/>\n</root>\n')
    with pytest.raises(TreeError) as info:
        from_xml(main.read_text(), path=main)
    e = info.value
    assert e.source == str((tmp_path / "s.xml").resolve())
    assert e.message == "<include>: include 'main.xml' is included twice (or includes itself)"


def test_xml_vocabulary_reads_every_model_with_an_id_and_names_its_source():
    from evobt.bt import Vocabulary
    from evobt.bt.btcpp_xml import xml_vocabulary

    xml = (
        '<root BTCPP_format="4">\n  <TreeNodesModel><Action/><Condition ID="c"/>'
        '<Action ID="a"/><Decorator ID="d"/></TreeNodesModel>\n</root>\n'
    )
    assert xml_vocabulary(xml) == Vocabulary(conditions=("c",), actions=("a",))
    with pytest.raises(TreeError) as info:
        xml_vocabulary("<root>")
    assert info.value.source == "<xml>"
    with pytest.raises(TreeError) as info:
        xml_vocabulary("<root>", source="m.xml")
    assert str(info.value) == "m.xml:1:7: malformed XML: no element found"


def test_xml_nested_deeper_than_400_elements_is_refused_while_parsing():
    from evobt.bt.btcpp_import import MAX_XML_DEPTH

    assert MAX_XML_DEPTH == 400
    model = '<Action ID="a">' * 3000 + "</Action>" * 3000  # read by no tree: crashed before
    xml = f'<root BTCPP_format="4"><BehaviorTree ID="T"><a/></BehaviorTree><TreeNodesModel>{model}'
    e = error_of(xml + "</TreeNodesModel></root>")
    assert (e.line, e.message) == (
        1,
        "<Action>: XML nested deeper than 400 elements is not supported",
    )
    # the 400th element is read: root, TreeNodesModel and 398 models
    ok = '<Action ID="a">' * 398 + "</Action>" * 398
    xml = f'<root BTCPP_format="4"><BehaviorTree ID="T"><a/></BehaviorTree><TreeNodesModel>{ok}'
    assert from_xml(xml + "</TreeNodesModel></root>") == parse("a")
    # a tree deeper than 200 still gets the tree's own reason, at its element
    assert one_tree_error(nested(300)).message == (
        "<Inverter>: trees nested deeper than 200 levels are not supported"
    )


def test_an_import_reads_at_most_100_files(tmp_path):
    def chain(n):
        for i in range(n):
            body = f'  <include path="f{i + 1}.xml"/>' if i + 1 < n else ""
            own = f'  <BehaviorTree ID="T{i}"><a/></BehaviorTree>'
            (tmp_path / f"f{i}.xml").write_text(
                f'<root BTCPP_format="4">\n{body}\n{own}\n</root>\n'
            )
        return tmp_path / "f0.xml"

    first = chain(100)
    assert from_xml(first.read_text(), path=first, tree_id="T0") == parse("a")
    first = chain(101)
    with pytest.raises(TreeError, match="include 'f100.xml': more than 100 files in one import"):
        from_xml(first.read_text(), path=first, tree_id="T0")
