"""Planning contracts pinned by mutation testing of bt/planning.py (docs/testing.md): the
conflict messages, the implicit form's shapes, the old entry points, find_conflicts' levels and
places, and expand_on_failure's argument checks and tick budget."""

from __future__ import annotations

import pytest
from evobt import bt
from evobt.bt.planning import ActionTemplate as A
from evobt.bt.planning import (
    Conflict,
    ConflictError,
    PlanningError,
    backward_chain,
    chain,
    expand_on_failure,
    find_conflicts,
    plan,
)

ROOM = [
    A("pass_through_door", ("door_open",), ("agent_has_passed",)),
    A("open_door", ("handle_grasped",), ("door_open",)),
    A("grasp_handle", ("arm_extended",), ("handle_grasped",)),
    A("extend_arm", (), ("arm_extended",)),
]


def test_a_conflict_and_the_error_listing_conflicts_read_as_sentences():
    a = Conflict("lit", "hidden", ("light_on", "flash"), "the goal Sequence")
    b = Conflict("x", "y", ("z",), "the preconditions of 'w'")
    assert str(a) == (
        "'lit' can only be achieved by light_on, flash, which may falsify 'hidden' secured "
        "earlier in the goal Sequence; no order or alternative avoids it"
    )
    err = ConflictError((a, b), bt.parse("z"))
    assert str(err) == f"2 unresolved conflict(s):\n  {a}\n  {b}"


def test_the_implicit_form_keeps_bare_goals_bare_actions_and_a_goal_sequence():
    acts = [A("open_door", (), "door_open"), A("pass_door", "door_open", "passed")]
    one = plan("passed", acts, form="implicit")
    assert bt.to_text(one) == "(? passed (-> door_open pass_door) open_door)"
    both = plan(["passed", "lamp_on"], acts, form="implicit", conditions=["passed", "lamp_on"])
    assert bt.to_text(both) == "(-> (? passed (-> door_open pass_door) open_door) lamp_on)"


def test_the_old_entry_points_pass_every_argument_to_plan():
    assert backward_chain("agent_has_passed", ROOM, 2) == plan(
        "agent_has_passed", ROOM, max_depth=2
    )
    with pytest.raises(PlanningError, match="lamp"):
        backward_chain("lamp", ROOM, conditions=["agent_has_passed"])
    assert backward_chain("lamp_on", ROOM, conditions=["lamp_on"]) == bt.parse("lamp_on")
    got = chain("agent_has_passed", ROOM, max_depth=3, form="implicit")
    assert got.ok and got.tree == plan("agent_has_passed", ROOM, max_depth=3, form="implicit")
    two_ways = [A("eat_apple", (), "fed"), A("eat_bread", (), "fed")]
    doomed = chain("fed", two_ways, doomed_after=2)
    assert bt.to_text(doomed.tree) == "(? fed (give-up-after 2 eat_apple) eat_bread)"
    assert chain("lamp_on", ROOM, conditions=["lamp_on"]).tree == bt.parse("lamp_on")
    assert chain("agent_has_passed", ROOM).tree == plan("agent_has_passed", ROOM)


def test_find_conflicts_counts_goals_as_level_one_and_names_the_precondition_sequence():
    acts = [
        A("act", ("p", "q"), "goal"),
        A("get_p", (), "p"),
        A("get_q", (), "q", ("p",)),  # achieving q may falsify p, secured before it
    ]
    assert find_conflicts("goal", acts) == [("the preconditions of 'act'", "get_q", "p")]
    # max_depth=1: only the goal (level 1) is expanded, so p and q have no subtrees
    assert find_conflicts("goal", acts, max_depth=1) == []
    assert find_conflicts("goal", acts, max_depth=2) == [
        ("the preconditions of 'act'", "get_q", "p")
    ]


def test_expand_on_failure_checks_its_arguments():
    leaves = {"extend_arm": lambda: bt.SUCCESS}
    with pytest.raises(PlanningError, match=r"^max_ticks must be >= 1, got 0$"):
        expand_on_failure("arm_extended", ROOM, leaves, max_ticks=0)
    with pytest.raises(PlanningError, match="doomed_after must be an integer >= 1, got 0"):
        expand_on_failure("arm_extended", ROOM, leaves, doomed_after=0)


def test_expand_on_failure_ticks_at_most_max_ticks_times():
    calls = []

    def slow() -> bt.Status:
        calls.append(1)
        return bt.RUNNING

    leaves = {"extend_arm": slow, "arm_extended": lambda: False}
    res = expand_on_failure("arm_extended", ROOM, leaves, max_ticks=1)
    assert res.ticks == 1 and res.status is bt.FAILURE and res.expanded == ()
    res = expand_on_failure("arm_extended", ROOM, leaves, max_ticks=3)
    assert res.ticks == 3 and res.status is bt.RUNNING and len(calls) == 2


def test_expand_on_failure_stops_after_10_000_ticks_by_default():
    leaves = {"extend_arm": lambda: bt.RUNNING, "arm_extended": lambda: False}
    res = expand_on_failure("arm_extended", ROOM, leaves)
    assert res.ticks == 10_000 and res.status is bt.RUNNING


def test_expand_on_failure_carries_give_up_counts_over_expansions():
    # g by act_a (needs p) or act_b (needs q); doomed_after=1. The first full tick fails the
    # act_a alternative once, which gives it up; expanding p afterwards must not revive it.
    acts = [A("act_a", "p", "g"), A("act_b", "q", "g"), A("get_p", (), "p"), A("get_q", (), "q")]
    state: set[str] = set()
    log: list[str] = []

    def act(name: str, adds: str):
        def run() -> bt.Status:
            log.append(name)
            state.add(adds)
            return bt.SUCCESS

        return run

    leaves = {c: (lambda c=c: c in state) for c in ("g", "p", "q")}
    leaves |= {"act_a": act("act_a", "g"), "act_b": act("act_b", "g")}
    leaves |= {"get_p": act("get_p", "p"), "get_q": act("get_q", "q")}
    res = expand_on_failure("g", acts, leaves, doomed_after=1)
    assert res.reached and res.expanded == ("g", "p", "q")
    assert log == ["get_q", "act_b"]  # the given-up act_a branch was never ticked again


def test_expand_on_failure_refuses_a_precondition_that_returns_running():
    from evobt.bt.runner import ConditionRunningError

    acts = [A("act_a", "p", "g")]
    leaves = {"g": lambda: False, "p": lambda: bt.RUNNING, "act_a": lambda: bt.SUCCESS}
    with pytest.raises(ConditionRunningError, match="'p'"):
        expand_on_failure("g", acts, leaves)


# -- conflict resolution: where a cycle is cut -------------------------------------------------


def _chain_text(acts: list[A], goals: list[str], **kw: object) -> str:
    res = chain(goals, acts, **kw)
    assert res.ok, res.conflicts
    return bt.to_text(res.tree)


def test_a_cycle_is_cut_where_no_condition_loses_all_its_alternatives():
    # x1 may falsify y, y1 may falsify x: pruning x1 leaves x2; pruning y1 would leave y none
    acts = [A("x1", (), "x", ("y",)), A("x2", (), "x"), A("y1", (), "y", ("x",))]
    assert _chain_text(acts, ["x", "y"]) == "(-> (? y y1) (? x x2))"


def test_a_cycle_is_cut_where_fewest_alternatives_are_removed_nested_ones_included():
    # pruning x1 would remove x1 and the two ways to its precondition p: prune y1 instead
    acts = [
        A("x1", ("p",), "x", ("y",)),
        A("get_p", (), "p"),
        A("get_p2", (), "p"),
        A("x2", (), "x"),
        A("y1", (), "y", ("x",)),
        A("y2", (), "y"),
    ]
    assert _chain_text(acts, ["x", "y"]) == "(-> (? x (-> (? p get_p get_p2) x1) x2) (? y y2))"


def test_weighing_a_cut_leaves_the_tree_as_it_was():
    # weighing the cut of x (its nested get_p1 may falsify y) must not prune the real tree:
    # the cut chosen (equal cost: the later child) is y1, and get_p1 stays
    acts = [
        A("x1", "p", "x"),
        A("get_p1", (), "p", ("y",)),
        A("get_p2", (), "p"),
        A("y1", (), "y", ("x",)),
        A("y2", (), "y"),
    ]
    assert _chain_text(acts, ["x", "y"]) == "(-> (? x (-> (? p get_p1 get_p2) x1)) (? y y2))"


def test_a_cycle_after_a_free_first_child_is_found_and_cut():
    acts = [
        A("z1", (), "z"),
        A("x1", (), "x", ("y",)),
        A("x2", (), "x"),
        A("y1", (), "y", ("x",)),
    ]
    assert _chain_text(acts, ["z", "x", "y"]) == "(-> (? z z1) (? y y1) (? x x2))"


def test_a_goal_nothing_achieves_prunes_what_falsifies_it_naming_the_goal_sequence():
    res = chain(["x", "y"], [A("y1", (), "y", ("x",))], conditions=["x", "y"])
    assert res.conflicts == (Conflict("y", "x", ("y1",), "the goal Sequence"),)


def test_the_size_limit_counts_two_nodes_per_alternative_plus_its_preconditions(monkeypatch):
    from evobt.bt import planning

    monkeypatch.setattr(planning, "MAX_NODES", 11)  # ROOM: 3 + 3 + 3 + 2
    assert plan("agent_has_passed", ROOM).children[0] == bt.parse("agent_has_passed")
    monkeypatch.setattr(planning, "MAX_NODES", 10)
    with pytest.raises(PlanningError) as e:
        plan("agent_has_passed", ROOM)
    assert str(e.value) == (
        "the backward-chained tree exceeds 10 nodes at max_depth=10; lower max_depth"
    )


def test_a_cut_is_weighed_by_the_alternatives_it_removes_not_by_what_is_left():
    # pruning x1 removes 1 of x's 4 ways, pruning y1 and y2 removes 2 of y's 3: prune x1
    acts = [A("x1", (), "x", ("y",)), A("x2", (), "x"), A("x3", (), "x"), A("x4", (), "x")]
    acts += [A("y1", (), "y", ("x",)), A("y2", (), "y", ("x",)), A("y3", (), "y")]
    assert _chain_text(acts, ["x", "y"]) == "(-> (? y y1 y2 y3) (? x x2 x3 x4))"


def test_only_the_edges_of_the_cycle_are_candidates_for_the_cut():
    # x3 may falsify w, which only asks for x before w; the cycle is x <-> y: x3 stays
    acts = [A("w1", (), "w"), A("x1", (), "x", ("y",)), A("x3", (), "x", ("w",)), A("x2", (), "x")]
    acts += [A("y1", (), "y", ("x",)), A("y2", (), "y")]
    assert _chain_text(acts, ["w", "x", "y"]) == "(-> (? x x1 x3 x2) (? w w1) (? y y2))"


def test_an_unresolvable_cycle_names_its_sequence_goal_or_preconditions():
    goals = chain(["a", "b"], [A("a1", (), "a", ("b",)), A("b1", (), "b", ("a",))])
    assert goals.conflicts == (Conflict("b", "a", ("b1",), "the goal Sequence"),)
    acts = [A("act", ("p", "q"), "g"), A("get_p", (), "p", ("q",)), A("get_q", (), "q", ("p",))]
    pres = chain("g", acts)
    assert pres.conflicts == (Conflict("q", "p", ("get_q",), "the preconditions of 'act'"),)
    assert bt.to_text(pres.tree) == "(? g (-> (? p get_p) q act))"


def test_expand_on_failure_never_expands_a_condition_twice():
    # b's only way is pruned (it falsifies a): b is a bare leaf again, and stays unexpanded
    acts = [A("a1", (), "a", ("b",)), A("b1", (), "b", ("a",))]
    leaves = {"a": lambda: False, "b": lambda: False}
    leaves |= {"a1": lambda: bt.SUCCESS, "b1": lambda: bt.SUCCESS}
    res = expand_on_failure(["a", "b"], acts, leaves, max_ticks=50)
    assert res.expanded == ("a", "b") and res.ticks == 3 and res.status is bt.FAILURE
    assert res.conflicts == (Conflict("b", "a", ("b1",), "the goal Sequence"),)


def test_expand_on_failure_prunes_what_falsifies_a_condition_left_without_ways():
    # y's only way falsifies w, which nothing achieves: y1 is pruned once y is expanded, and y
    # must then hold as it is, so z1 (which falsifies y) is pruned too, leaving z2
    acts = [A("y1", (), "y", ("w",)), A("z1", (), "z", ("y",)), A("z2", (), "z")]

    def world() -> tuple[set[str], dict]:
        state = {"w", "y"}

        def act(a: A):
            def run() -> bt.Status:
                state.difference_update(a.breaks)
                state.update(a.post)
                return bt.SUCCESS

            return run

        leaves = {c: (lambda c=c: c in state) for c in ("w", "y", "z")}
        return state, leaves | {a.name: act(a) for a in acts}

    _, leaves = world()
    res = expand_on_failure(["w", "z", "y"], acts, leaves, max_ticks=50)
    assert res.expanded == ("z", "y") and bt.to_text(res.tree) == "(-> w (? z z2) y)"
    _, fresh = world()  # the tree it returns solves the task from the start
    assert bt.Runner(res.tree, fresh).tick() is bt.SUCCESS


# -- bad input: what each refusal says ---------------------------------------------------------


@pytest.mark.parametrize(
    ("actions", "message"),
    [
        (["open"], "action model 'open' is not an ActionTemplate"),
        (
            [A("", (), "x")],
            "action model ActionTemplate(name='', pre=(), post=('x',), breaks=()) "
            "needs a non-empty name",
        ),
        (
            [A("a", (), "b"), A("b", (), "c")],
            "names used both as action and as condition: ['b']; a condition must not be named "
            "like an action",
        ),
    ],
)
def test_bad_action_models_are_refused_saying_what_is_wrong(actions, message):
    with pytest.raises(PlanningError) as e:
        plan("x", actions)
    assert str(e.value) == message


def test_bad_goals_are_refused_with_a_hint_per_goal():
    acts = [A("open", (), "opened"), A("pass", "opened", "passed")]
    with pytest.raises(PlanningError) as e:
        plan([], acts)
    assert str(e.value) == "no goals given: backward chaining needs at least one goal condition"
    with pytest.raises(PlanningError) as e:
        plan(["opn", "pas"], acts)
    assert str(e.value) == (
        "unknown goal condition(s) ['opn', 'pas'] ('opn': did you mean 'opened'?; 'pas': did "
        "you mean 'passed'?); known conditions: ['opened', 'passed']"
    )


@pytest.mark.parametrize("bad", [True, 2.5, "3"])
def test_max_depth_and_doomed_after_must_be_integers(bad):
    with pytest.raises(PlanningError, match="max_depth must be an integer >= 0"):
        plan("agent_has_passed", ROOM, max_depth=bad)
    with pytest.raises(PlanningError, match="doomed_after must be an integer >= 1"):
        plan("agent_has_passed", ROOM, doomed_after=bad)


def test_doomed_after_with_the_implicit_form_says_why_not():
    with pytest.raises(PlanningError) as e:
        plan("agent_has_passed", ROOM, form="implicit", doomed_after=2)
    assert str(e.value) == (
        "doomed_after needs form='explicit': the implicit form's entries fail whenever their "
        "condition does not hold yet, so counting their failures would give up sound sub-plans"
    )
