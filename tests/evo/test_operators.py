import random

from deap import creator
from evobt.bt import Fallback, Sequence, Vocabulary, parse, size, subtrees, to_text
from evobt.bt import depth as tree_depth
from evobt.evo.config import MUTATION_OPERATORS
from evobt.evo.genome import from_tree, make_pset, to_tree
from evobt.evo.operators import Limits, Variation, is_valid
from evobt.evo.rng import deap_uses
from hypothesis import given, settings
from hypothesis import strategies as st

VOCAB = Vocabulary(["c1", "c2", "c3"], ["a1", "a2", "a3"])
LIMITS = Limits(max_size=25, max_depth=5)


def variation(seed: int, weights=None) -> Variation:
    weights = weights or {name: 1.0 for name in MUTATION_OPERATORS}
    return Variation(
        make_pset(VOCAB), VOCAB, LIMITS, creator.EvobtIndividual, weights, random.Random(seed)
    )


def check(genome) -> None:
    tree = to_tree(genome)
    assert is_valid(tree, VOCAB), to_text(tree)
    assert size(tree) <= LIMITS.max_size
    assert tree_depth(tree) <= LIMITS.max_depth


@settings(max_examples=60, deadline=None)
@given(st.integers(0, 10**6), st.sampled_from(MUTATION_OPERATORS))
def test_every_mutation_keeps_trees_valid_and_within_limits(seed, op):
    var = variation(seed, {op: 1.0})
    with deap_uses(var.rng):
        g = var.random_genome(2, 4)
        for _ in range(5):
            g, _name = var.mutate(g)
            check(g)


@settings(max_examples=60, deadline=None)
@given(st.integers(0, 10**6))
def test_crossover_keeps_trees_valid_and_within_limits(seed):
    var = variation(seed)
    with deap_uses(var.rng):
        a, b = var.random_genome(2, 4), var.random_genome(2, 4)
        for _ in range(5):
            a, b = var.crossover(a, b)
            check(a)
            check(b)


def test_random_initialisation_is_valid_and_depth_ramped():
    var = variation(0)
    with deap_uses(var.rng):
        trees = [to_tree(var.random_genome(2, 4)) for _ in range(60)]
    assert all(is_valid(t, VOCAB) for t in trees)
    assert {tree_depth(t) for t in trees} >= {2, 3}


def test_a_sequence_ending_in_a_condition_is_invalid():
    assert not is_valid(parse("(-> a1 c1)"), VOCAB)
    assert is_valid(parse("(-> c1 a1)"), VOCAB)
    assert not is_valid(parse("(? c1 c2)"), VOCAB)  # no action at all
    assert is_valid(parse("(-> (? c1 c2) a1)"), VOCAB)


def test_sibling_swap_changes_order_only():
    var = variation(1, {"sibling_swap": 1.0})
    tree = parse("(? (-> c1 a1) (-> c2 a2) a3)")
    g = from_tree(tree, var.pset, creator.EvobtIndividual)
    child, name = var.mutate(g)
    assert name == "sibling_swap"
    assert sorted(map(str, to_tree(child).children)) == sorted(map(str, tree.children))
    assert to_tree(child) != tree


def test_genome_round_trip_keeps_the_planned_tree_behaviour():
    pset = make_pset(VOCAB)
    wide = parse("(? c1 (-> c2 a1) (-> c3 a2) a3 (-> c1 a1))")  # 5 children: nested on the way
    back = to_tree(from_tree(wide, pset))
    assert back.children[:3] == wide.children[:3]
    assert back.children[3].children == wide.children[3:]


def test_a_mutation_never_returns_its_parent_unchanged_when_it_reports_an_operator():
    var = variation(5)
    with deap_uses(var.rng):
        for _ in range(40):
            g = var.random_genome(2, 4)
            child, name = var.mutate(g)
            assert (name == "none") == (list(child) == list(g))


def test_no_enabled_mutation_gives_a_copy():
    var = variation(5, {"hoist": 0.0})
    with deap_uses(var.rng):
        g = var.random_genome(2, 3)
        child, name = var.mutate(g)
    assert name == "none" and list(child) == list(g)


def test_plan_guard_puts_a_planned_condition_tree_in_front_of_a_subtree():
    guard = parse("(? c1 (-> c2 a1))")
    var = Variation(
        make_pset(VOCAB),
        VOCAB,
        LIMITS,
        creator.EvobtIndividual,
        {"plan_guard": 1.0},
        random.Random(3),
        guards=[guard],
    )
    tree = parse("(? (-> c3 a2) a3)")
    with deap_uses(var.rng):
        child, name = var.mutate(from_tree(tree, var.pset, creator.EvobtIndividual))
    assert name == "plan_guard"
    child_tree = to_tree(child)
    # the guard now stands first in a Sequence, in front of what was there
    sequences = [n for n in subtrees(child_tree) if isinstance(n, Sequence)]
    assert any(s.children[0] == guard for s in sequences)
    # inserted into the existing Sequence (+guard) or wrapping a subtree (+guard +1 node)
    assert size(child_tree) - size(tree) in (size(guard), size(guard) + 1)


def test_plan_guard_without_action_models_leaves_the_tree_alone():
    var = variation(2, {"plan_guard": 1.0})
    with deap_uses(var.rng):
        g = var.random_genome(2, 3)
        child, name = var.mutate(g)
    assert name == "none" and list(child) == list(g)


def test_insert_rule_adds_one_condition_action_pair_before_the_last_fallback_child():
    var = variation(5, {"insert_rule": 1.0})
    g = var.genome(parse("(? (-> c1 a1) a2)"))
    with deap_uses(var.rng):
        for _ in range(20):
            child, name = var.mutate(g)
            tree = to_tree(child)
            assert name == "insert_rule"
            assert size(tree) in (size(to_tree(g)) + 3, size(to_tree(g)) + 4)  # (not c) adds 1
            assert to_text(tree.children[-1]) == "a2"  # the fallback's last resort stays last
            assert len(tree.children) == 3
            rules = [k for k in tree.children[:-1] if to_text(k) != "(-> c1 a1)"] or [
                tree.children[0]
            ]
            assert isinstance(rules[0], Sequence)
            cond, act = rules[0].children
            assert (
                to_text(act) in VOCAB.actions
                and to_text(cond).strip("()").split()[-1] in VOCAB.conditions
            )


def test_refine_makes_one_action_conditional_with_another_action_behind_it():
    var = variation(7, {"refine": 1.0})
    g = var.genome(parse("(-> c1 a1)"))
    seen = set()
    with deap_uses(var.rng):
        for _ in range(40):
            child, name = var.mutate(g)
            tree = to_tree(child)
            assert name == "refine"
            c1, fb = tree.children
            assert to_text(c1) == "c1" and isinstance(fb, Fallback)
            seq, other = fb.children
            cond, act = seq.children
            assert to_text(act) == "a1" and to_text(other) != "a1"
            assert to_text(other) in VOCAB.actions
            seen.add(to_text(cond))
    assert any(t.startswith("(not") for t in seen) and any(t in VOCAB.conditions for t in seen)


def test_refine_needs_a_second_action_and_a_condition():
    one = Vocabulary(["c1"], ["a1"])
    var = Variation(
        make_pset(one), one, LIMITS, creator.EvobtIndividual, {"refine": 1.0}, random.Random(0)
    )
    assert var._refine(parse("(-> c1 a1)")) is None


def test_insert_rule_puts_a_tree_without_room_behind_the_new_rule():
    var = variation(2, {"insert_rule": 1.0})
    with deap_uses(var.rng):
        child, _ = var.mutate(var.genome(parse("(-> c1 a1)")))
    tree = to_tree(child)
    assert to_text(tree).startswith("(? (->") and to_text(tree.children[1]) == "(-> c1 a1)"


def test_insert_rule_and_refine_are_off_unless_a_config_weights_them():
    from evobt.evo.config import resolve

    weights = resolve({})["variation"]["mutation_weights"]
    assert weights["insert_rule"] == 0.0 and weights["refine"] == 0.0
    assert all(w == 1.0 for k, w in weights.items() if k not in ("insert_rule", "refine"))


# -- pinned by mutation testing (docs/testing.md): each test kills a mutant that survived -----


def test_a_genome_of_exactly_the_size_and_depth_limits_is_ok():
    from evobt.evo.operators import genome_ok

    pset = make_pset(VOCAB)
    tree = parse("(? (-> c1 a1) (-> c2 a2))")  # 7 nodes, 3 levels
    g = from_tree(tree, pset, creator.EvobtIndividual)
    assert genome_ok(g, VOCAB, Limits(max_size=7, max_depth=3))
    assert not genome_ok(g, VOCAB, Limits(max_size=6, max_depth=3))
    assert not genome_ok(g, VOCAB, Limits(max_size=7, max_depth=2))


def test_random_init_that_cannot_meet_the_limits_falls_back_to_one_action():
    var = Variation(
        make_pset(VOCAB),
        VOCAB,
        Limits(max_size=1, max_depth=5),  # no tree of 2+ levels fits
        creator.EvobtIndividual,
        {"hoist": 1.0},
        random.Random(4),
    )
    with deap_uses(var.rng):
        trees = {to_text(to_tree(var.random_genome(2, 3))) for _ in range(30)}
    assert trees <= set(VOCAB.actions) and len(trees) > 1  # a random action each time


def _crossover_children(seed: int, n: int = 40):
    var = variation(seed)
    out = []
    with deap_uses(var.rng):
        for _ in range(n):
            a, b = var.random_genome(3, 4), var.random_genome(3, 4)
            ca, cb = var.crossover(a, b)
            out.append((list(a), list(b), list(ca), list(cb)))
    return out


def test_crossover_gives_both_children_new_material_not_parent_copies():
    pairs = _crossover_children(11)
    # each child position is, most of the time, a mix: neither parent
    new_a = sum(ca not in (a, b) for a, b, ca, _cb in pairs)
    new_b = sum(cb not in (a, b) for a, b, _ca, cb in pairs)
    assert new_a > len(pairs) // 2 and new_b > len(pairs) // 2


def test_crossover_that_cannot_make_a_valid_child_returns_copies_of_the_parents():
    var = Variation(
        make_pset(VOCAB),
        VOCAB,
        Limits(max_size=2, max_depth=5),  # every child (a composite at the root) is too big
        creator.EvobtIndividual,
        {"hoist": 1.0},
        random.Random(0),
    )
    a = var.genome(parse("(-> c1 (? a1 a2))"))
    b = var.genome(parse("(? c2 (-> c3 a3))"))
    with deap_uses(var.rng):
        ca, cb = var.crossover(a, b)
    assert (list(ca), list(cb)) == (list(a), list(b))
    assert ca is not a and cb is not b


def test_mutation_weights_decide_how_often_each_operator_is_drawn():
    var = variation(8, {"hoist": 50.0, "sibling_swap": 1.0})
    g = var.genome(parse("(? (-> c1 a1) (-> c2 a2) a3)"))
    with deap_uses(var.rng):
        names = [var.mutate(g)[1] for _ in range(100)]
    assert names.count("hoist") > 80


def test_uniform_mutation_grows_subtrees_of_at_most_two_levels_below_the_cut():
    var = variation(0)
    uniform = var.mutations[[m[0] for m in var.mutations].index("uniform")][1]
    g = var.genome(parse("(? a1 a2)"))  # depth 2: a cut at depth 1 or 2
    with deap_uses(var.rng):
        depths = {tree_depth(to_tree(uniform(var.cls(g)))) for _ in range(300)}
    # a new subtree of genGrow height <= 2 (3 levels) under the root: at most 4 levels
    assert max(depths) == 4


def _op(var: Variation, name: str):
    return var.mutations[[m[0] for m in var.mutations].index(name)][1]


def test_a_tree_edit_may_give_a_leaf_or_a_one_child_root_within_the_depth_limit():
    var = variation(0)
    g = var.genome(parse("(? c1 a1)"))
    assert to_text(to_tree(var.tree_op(lambda t: parse("a2"))(g))) == "a2"
    one_child = var.tree_op(lambda t: parse("(not (-> c1 a1))"))(g)
    assert to_text(to_tree(one_child)) == "(not (-> c1 a1))"
    deepest = parse("(? (-> c1 (? c2 (-> c3 a1))) a2)")  # depth 5 = max_depth
    assert tree_depth(deepest) == LIMITS.max_depth
    assert var.tree_op(lambda t: deepest)(g) is not None
    deeper = parse("(? (-> c1 (? c2 (-> c3 (not a1)))) a2)")
    assert var.tree_op(lambda t: deeper)(g) is None


def test_plan_guard_wraps_a_full_sequence_instead_of_adding_a_fifth_child():
    guard = parse("(? c1 (-> c2 a1))")
    full = parse("(-> c1 a1 c2 a2)")
    var = Variation(
        make_pset(VOCAB),
        VOCAB,
        Limits(max_size=40, max_depth=6),
        creator.EvobtIndividual,
        {"plan_guard": 1.0},
        random.Random(0),
        guards=[guard],
    )
    seen = set()
    with deap_uses(var.rng):
        for _ in range(30):
            new = var._plan_guard(full)
            if new.children[-1] == full:  # the guard went in front of the whole tree
                seen.add("wrapped")
                assert new == Sequence((guard, full))
            assert len(new.children) <= 4
    assert "wrapped" in seen


def test_insert_rule_needs_conditions_and_actions():
    for vocab in (Vocabulary([], ["a1", "a2"]), Vocabulary(["c1"], [])):
        var = Variation(
            make_pset(vocab, inverter=False),
            vocab,
            LIMITS,
            creator.EvobtIndividual,
            {"insert_rule": 1.0},
            random.Random(0),
        )
        assert var._insert_rule(parse("(? a1 a2)" if vocab.actions else "(? c1 c1)")) is None


def test_insert_rule_inverts_the_condition_about_half_the_time_and_only_with_the_inverter():
    def conditions(inverter: bool) -> list[str]:
        var = Variation(
            make_pset(VOCAB, inverter=inverter),
            VOCAB,
            LIMITS,
            creator.EvobtIndividual,
            {"insert_rule": 1.0},
            random.Random(1),
        )
        out = []
        for _ in range(100):
            rule = var._insert_rule(parse("(-> c1 a1)")).children[0]
            out.append(to_text(rule.children[0]))
        return out

    with_not = conditions(True)
    inverted = sum(c.startswith("(not") for c in with_not)
    assert 25 < inverted < 75
    assert not any(c.startswith("(not") for c in conditions(False))


def test_insert_rule_puts_a_tree_whose_fallbacks_are_full_behind_the_rule():
    var = variation(3, {"insert_rule": 1.0})
    full = parse("(? (-> c1 a1) (-> c2 a2) (-> c3 a3) a1)")
    for _ in range(20):
        new = var._insert_rule(full)
        assert len(new.children) == 2 and new.children[1] == full


def test_insert_child_adds_one_leaf_to_a_composite_with_room():
    var = variation(2)
    tree = parse("(? (-> c1 a1) a2)")
    sizes = set()
    for _ in range(20):
        new = var._insert_child(tree)
        assert new is not None and size(new) == size(tree) + 1
        sizes.add(max(len(n.children) for n in subtrees(new)))
    assert sizes == {3}


def test_delete_child_removes_one_child_and_a_last_child_takes_its_parents_place():
    from evobt.evo.operators import _delete_child

    rng = random.Random(0)
    three = parse("(? a1 a2 a3)")
    for _ in range(20):
        new = _delete_child(three, rng)
        assert len(new.children) == 2 and set(new.children) < set(three.children)
    two = parse("(? a1 a2)")
    assert {to_text(_delete_child(two, rng)) for _ in range(20)} == {"a1", "a2"}


def test_validity_looks_at_each_sequences_last_child_and_answers_a_bool():
    assert not is_valid(parse("(-> a1 a2 c1)"), VOCAB)  # the last, not the second, child
    assert is_valid(parse("(-> a1 c1 a2)"), VOCAB)
    assert is_valid(parse("(? c1 c2)"), VOCAB) is False  # no action: False, not None
    assert is_valid(parse("(-> c1 a1)"), VOCAB) is True


def test_unknown_mutation_operators_are_refused_by_name():
    import pytest

    with pytest.raises(ValueError, match=r"unknown mutation operators: \['hoisst'\]"):
        variation(0, {"hoisst": 1.0, "hoist": 1.0})
