"""Seeds from the planner: ``planned_tree``, the backward-chained tree of the environment's
goals over its vocabulary, and ``plan_guards``, the tree of each achievable condition for the
``plan_guard`` mutation (conditions it cannot plan, or whose plan breaks the limits, are left
out one by one; the others still count)."""

from __future__ import annotations

from evobt.bt import Vocabulary, depth, size, to_text
from evobt.bt.planning import ActionTemplate as A
from evobt.evo.operators import Limits
from evobt.evo.seeding import plan_guards, planned_tree

# c needs p and q, but each achiever of one falsifies the other: no order avoids the conflict
CONFLICTED = (
    A("reach_c", pre=("p", "q"), post=("c",)),
    A("make_p", post=("p",), breaks=("q",)),
    A("make_q", post=("q",), breaks=("p",)),
)


class _Domain:
    """The two things ``plan_guards`` asks of an environment."""

    def __init__(self, conditions: tuple[str, ...], goals: tuple[str, ...] = ()) -> None:
        self._voc = Vocabulary(conditions, [a.name for a in CONFLICTED])
        self._goals = goals

    def goals(self) -> tuple[str, ...]:
        return self._goals

    def action_models(self) -> tuple[A, ...]:
        return CONFLICTED

    def vocabulary(self) -> Vocabulary:
        return self._voc


def test_a_condition_that_cannot_be_planned_is_skipped_and_the_later_ones_kept():
    guards = plan_guards(_Domain(("c", "p", "q")), 5, Limits(max_size=50, max_depth=10))
    assert [to_text(g) for g in guards] == ["(? p make_p)", "(? q make_q)"]


def test_conditions_no_action_achieves_get_no_guard():
    guards = plan_guards(_Domain(("unreachable", "q")), 5, Limits(max_size=50, max_depth=10))
    assert [to_text(g) for g in guards] == ["(? q make_q)"]


def test_a_guard_must_be_strictly_inside_both_limits():
    # each guard here has 3 nodes and 2 levels
    fits = Limits(max_size=4, max_depth=3)
    assert len(plan_guards(_Domain(("p", "q")), 5, fits)) == 2
    for at_a_limit in (Limits(max_size=3, max_depth=3), Limits(max_size=4, max_depth=2)):
        assert plan_guards(_Domain(("p", "q")), 5, at_a_limit) == []
    g = plan_guards(_Domain(("p",)), 5, fits)[0]
    assert (size(g), depth(g)) == (3, 2)


def test_the_planned_tree_knows_the_goals_of_the_vocabulary_that_no_action_achieves():
    # "lit" is a condition of the environment that no action model mentions: a goal to check,
    # not an unknown name (the planner alone, without the vocabulary, would refuse it)
    env = _Domain(("p", "lit"), goals=("p", "lit"))
    assert to_text(planned_tree(env, 5)) == "(-> (? p make_p) lit)"
