"""BT.CPP leaves with ports and the Groot2 ``<TreeNodesModel>``: ``read_xml`` keeps both beside
the tree and ``to_xml(ports=, model=)`` writes them back; ``from_xml``/``load`` refuse ports
instead of dropping them; ``evobt show --tree-id`` picks a tree; ``--format xml`` keeps ports."""

from __future__ import annotations

import pytest
from evobt.bt import GiveUpAfter, TreeError, parse
from evobt.bt.btcpp_xml import from_xml, read_xml, to_xml, xml_vocabulary
from evobt.bt.formats import load, load_xml_tree
from evobt.bt.nodes import Leaf, iter_preorder
from evobt.evo.cli import main
from hypothesis import given, settings
from hypothesis import strategies as st

from tests.bt.strategies import every_kind_tree

PORTED = """<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <SaySomething message="hello &amp; &quot;bye&quot;"/>
      <Condition ID="IsDoorOpen" name="door?"/>
      <MoveTo goal="{target}"/>
    </Sequence>
  </BehaviorTree>
  <TreeNodesModel>
    <Action ID="MoveTo">
      <input_port name="goal" type="Pose2D">where to go &lt;x;y&gt;</input_port>
    </Action>
    <Action ID="SaySomething"><input_port name="message"/></Action>
    <Condition ID="IsDoorOpen"/>
    <Action ID="NotInTheTree"/>
  </TreeNodesModel>
</root>
"""


def test_ports_are_kept_beside_the_tree_and_written_back():
    doc = read_xml(PORTED)
    assert doc.tree == parse("(->* SaySomething IsDoorOpen MoveTo)")
    assert doc.ports == (
        ("SaySomething", (("message", 'hello & "bye"'),)),
        ("IsDoorOpen", (("name", "door?"),)),
        ("MoveTo", (("goal", "{target}"),)),
    )
    out = to_xml(doc.tree, ports=doc.ports, model=doc.model)
    assert """<SaySomething message='hello &amp; "bye"'/>""" in out  # quoteattr's quoting
    assert '<MoveTo goal="{target}"/>' in out
    again = read_xml(out)
    assert (again.tree, again.ports) == (doc.tree, doc.ports)


def test_the_tree_nodes_model_of_the_leaves_is_kept_as_written():
    doc = read_xml(PORTED)
    model = dict(doc.model)
    assert sorted(model) == ["IsDoorOpen", "MoveTo", "SaySomething"]  # not NotInTheTree
    out = to_xml(doc.tree, ports=doc.ports, model=doc.model)  # no vocabulary needed
    assert '<input_port name="goal" type="Pose2D">where to go &lt;x;y&gt;</input_port>' in out
    assert '<Condition ID="IsDoorOpen"/>' in out
    assert "NotInTheTree" not in out
    assert xml_vocabulary(out) == xml_vocabulary(PORTED.replace('<Action ID="NotInTheTree"/>', ""))
    assert dict(read_xml(out).model) == model


def test_bare_tree_apis_refuse_ports_and_say_what_keeps_them(tmp_path):
    with pytest.raises(TreeError, match=r"^<xml>:4:7: <SaySomething>: ports \(message\) on leaf "
                       r"'SaySomething' are not kept by from_xml/load.*read_xml"):  # fmt: skip
        from_xml(PORTED)
    f = tmp_path / "ported.xml"
    f.write_text(PORTED)
    with pytest.raises(TreeError, match=r"ported.xml:4:7: <SaySomething>: ports"):
        load(f)
    assert load_xml_tree(f).ports == read_xml(PORTED).ports
    assert load_xml_tree("(-> a b)").ports == ()  # other formats: a tree without ports
    # a leaf's name alone is no port
    assert from_xml(PORTED.replace(' message="hello &amp; &quot;bye&quot;"', "").replace(
        ' goal="{target}"', "")) == parse("(->* SaySomething IsDoorOpen MoveTo)")  # fmt: skip


def test_ports_that_inlining_would_move_to_another_blackboard_are_refused():
    def file(subtree_attrs, port):
        return (
            '<root BTCPP_format="4" main_tree_to_execute="Main">'
            f'<BehaviorTree ID="Main"><SubTree ID="S"{subtree_attrs}/></BehaviorTree>\n'
            f'<BehaviorTree ID="S"><MoveTo goal="{port}"/></BehaviorTree></root>'
        )

    assert read_xml(file("", "kitchen")).ports == (("MoveTo", (("goal", "kitchen"),)),)
    assert read_xml(file("", "a{b}")).tree == Leaf("MoveTo")  # a literal for BT.CPP too
    assert read_xml(file(' _autoremap="true"', "{target}")).tree == Leaf("MoveTo")
    assert read_xml(file("", "{@target}")).tree == Leaf("MoveTo")  # the root blackboard
    with pytest.raises(TreeError, match=r"<xml>:2:\d+: <MoveTo>: port goal='\{target\}' of leaf "
                       r"'MoveTo' in subtree 'S': the subtree has its own blackboard"):  # fmt: skip
        read_xml(file("", "{target}"))
    with pytest.raises(TreeError, match="private _key"):
        read_xml(file(' _autoremap="true"', "{_target}"))
    defaults = (
        file("", "kitchen")
        .replace(' goal="kitchen"', "")
        .replace(
            "</root>",
            '<TreeNodesModel><Action ID="MoveTo"><input_port name="goal" default="{target}"/>'
            "</Action></TreeNodesModel></root>",
        )
    )
    with pytest.raises(TreeError, match=r"port goal='\{target\}' \(its default in <TreeNodes"):
        from_xml(defaults)


def test_ports_follow_repeat_copies_and_must_fit_the_tree():
    tree = parse("(-> (repeat 2 (? a b)) c)")
    ports = (("a", (("x", "1"),)), ("b", ()), ("c", (("y", "{z}"),)))
    out = to_xml(tree, ports=ports)
    assert out.count('<a x="1"/>') == 2 and '<c y="{z}"/>' in out
    assert read_xml(out).ports == ports and read_xml(out).tree == tree
    with pytest.raises(TreeError, match="recorded for 3 leaves, the tree has 2 .*at leaf 2"):
        to_xml(parse("(-> a c)"), ports=ports)
    with pytest.raises(TreeError, match="port '_skipIf' of leaf 'a'"):
        to_xml(parse("a"), ports=(("a", (("_skipIf", "x"),)),))


_VALUE = st.text(st.sampled_from("ab {}<>&\"'=;.\n\t"), max_size=8)
_PORTS = st.dictionaries(st.sampled_from(["goal", "message", "name", "x_1"]), _VALUE, max_size=3)


@settings(max_examples=150, deadline=None)
@given(
    every_kind_tree(["a", "b.c", "Sequence"], max_children=3, max_count=3, max_leaves=8).filter(
        lambda t: not any(isinstance(n, GiveUpAfter) for n in iter_preorder(t))
    ),
    st.data(),
)
def test_every_tree_with_ports_round_trips(tree, data):
    names = [n.name for n in iter_preorder(tree) if isinstance(n, Leaf)]
    ports = tuple((n, tuple(data.draw(_PORTS).items())) for n in names)
    doc = read_xml(to_xml(tree, ports=ports))
    assert (doc.tree, doc.ports) == (tree, ports)


def test_repeat_and_retry_with_one_iteration_import_other_counts_are_refused():
    def file(body):
        return f'<root BTCPP_format="4"><BehaviorTree ID="T">\n{body}</BehaviorTree></root>'

    assert from_xml(file('<Repeat num_cycles="1"><a/></Repeat>')) == parse("(repeat 1 a)")
    assert from_xml(
        file('<RetryUntilSuccessful num_attempts=" 1"><a/></RetryUntilSuccessful>')
    ) == parse("(retry 1 a)")
    with pytest.raises(TreeError, match=r"<xml>:2:1: <Repeat>: num_cycles='3' is not supported: "
                       r"BT.CPP's Repeat returns RUNNING between iterations.*N copies of the child "
                       r"in a <Sequence>"):  # fmt: skip
        from_xml(file('<Repeat num_cycles="3"><a/></Repeat>'))
    with pytest.raises(TreeError, match="num_attempts='-1' is not supported"):
        from_xml(file('<RetryUntilSuccessful num_attempts="-1"><a/></RetryUntilSuccessful>'))
    with pytest.raises(TreeError, match="<Repeat>: needs the num_cycles attribute"):
        from_xml(file("<Repeat><a/></Repeat>"))
    with pytest.raises(TreeError, match=r"num_cycles='\{n\}' is not supported"):
        from_xml(file('<Repeat num_cycles="{n}"><a/></Repeat>'))


def test_show_tree_id_picks_a_tree_and_lists_the_others_when_wrong(tmp_path, capsys):
    f = tmp_path / "two.xml"
    f.write_text(
        '<root BTCPP_format="4" main_tree_to_execute="A"><BehaviorTree ID="A"><a/></BehaviorTree>'
        '<BehaviorTree ID="B"><Inverter><b/></Inverter></BehaviorTree></root>'
    )
    assert main(["show", str(f), "--format", "text"]) == 0
    assert capsys.readouterr().out.strip() == "a"
    assert main(["show", str(f), "--format", "text", "--tree-id", "B"]) == 0
    assert capsys.readouterr().out.strip() == "(not b)"
    assert main(["show", str(f), "--tree-id", "C"]) == 2
    assert "no <BehaviorTree ID='C'>; found ['A', 'B']" in capsys.readouterr().err
    assert main(["show", "(-> a b)", "--tree-id", "B"]) == 2
    assert "applies to XML files only" in capsys.readouterr().err


def test_show_keeps_ports_and_model_in_xml_and_refuses_to_drop_them(tmp_path, capsys):
    f = tmp_path / "ported.xml"
    f.write_text(PORTED)
    out = tmp_path / "out.xml"
    assert main(["show", str(f), "--format", "xml", "-o", str(out)]) == 0
    again, before = read_xml(out.read_text()), read_xml(PORTED)
    assert (again.ports, dict(again.model)) == (before.ports, dict(before.model))
    assert main(["show", str(f)]) == 0  # the ASCII view shows the tree
    assert "MoveTo" in capsys.readouterr().out
    assert main(["show", str(f), "--format", "text"]) == 2  # text would drop the ports
    assert "are not kept by from_xml/load" in capsys.readouterr().err


def test_show_writes_xml_of_a_text_or_json_tree(tmp_path, capsys):
    text = "(? (-> object_at_goal done) (-> move_to_object grasp_object))"
    (tmp_path / "t.bt").write_text(text)
    assert (
        main(["show", str(tmp_path / "t.bt"), "--format", "json", "-o", str(tmp_path / "t.json")])
        == 0
    )
    for source in (text, str(tmp_path / "t.bt"), str(tmp_path / "t.json")):
        capsys.readouterr()
        assert main(["show", source, "--format", "xml"]) == 0, capsys.readouterr().err
        assert from_xml(capsys.readouterr().out) == parse(text)
