"""experiments/greedy_rules.py: the decision list and its one-edit neighbourhood."""

from evobt.bt import to_text

from .scripts import load_script


def load():
    return load_script("greedy_rules")


def test_a_decision_list_is_rules_in_order_then_the_default():
    g = load()
    rules = (((("c1", False),), "a1"), ((("c2", True), ("c1", False)), "a2"))
    assert to_text(g.build(rules, "a3")) == "(? (-> c1 a1) (-> (not c2) c1 a2) a3)"
    assert to_text(g.build((), "a3")) == "a3"


def test_the_neighbourhood_holds_every_kind_of_edit_once():
    g = load()
    rules = (((("c1", False),), "a1"),)
    got = list(g.edits(rules, "a2", ("c1", "c2"), ("a1", "a2"), max_rules=3))
    texts = [to_text(g.build(*n)) for n in got]
    assert len(texts) == len(set(texts))
    assert "(? (-> (not c2) a2) (-> c1 a1) a2)" in texts  # a new rule in front
    assert "(? (-> c1 (not c2) a1) a2)" in texts  # one more condition in a rule
    assert "a2" in texts  # the rule removed
    assert "(? (-> c1 a1) a1)" in texts  # another default action
    # 4 literals x 2 actions new rules, 2 literals of c2 added, 1 removal, 1 default
    assert len(texts) == 8 + 2 + 1 + 1


def test_no_new_rule_beyond_the_limit():
    g = load()
    rules = (((("c1", False),), "a1"),)
    got = list(g.edits(rules, "a2", ("c1", "c2"), ("a1", "a2"), max_rules=1))
    assert all(len(r) <= 1 for r, _d in got)
