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
        ("<MoveTo><b/></MoveTo>", "<MoveTo>: a leaf cannot have child elements"),
        (
            '<Action ID="a b"/>',
            "<Action>: invalid leaf name 'a b': expected letters, digits and _ - . : / < > = + "
            "%, not starting with a digit",
        ),
        (  # BT.CPP looks the ID up among the registered nodes, never among the trees
            '<Action ID="Action"/>',
            "<Action>: names a <BehaviorTree>: write <SubTree ID='Action'/> to use it (BT.CPP "
            "would not load it as a leaf)",
        ),
    ],
    ids=["ports", "children", "bad_name", "a_tree_by_its_id"],
)
def test_a_leaf_that_cannot_be_one_is_refused_with_the_reason_at_its_element(body, message):
    assert leaf_error(body).message == message


def test_an_unknown_leaf_is_refused_at_its_element_with_the_closest_names():
    from evobt.bt import Vocabulary
    from evobt.bt.errors import UnknownLeafError

    e = leaf_error("<movv/>", vocabulary=Vocabulary(actions=("move", "b"), conditions=()))
    assert isinstance(e, UnknownLeafError)
    assert e.message == "unknown leaf 'movv': did you mean 'move'?"
