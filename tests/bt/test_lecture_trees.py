"""The lecture's trees (shared/lecture-trees.md) ticked with scripted leaves: expected statuses,
which actions run, halting, and re-ticking after a disturbance."""

from __future__ import annotations

import pickle

import pytest
from evobt import bt
from evobt.bt import FAILURE, RUNNING, SUCCESS, Runner, parse

BANANA = "(? (-> peel_banana eat_banana) eat_sandwich eat_apple)"
DOOR = (
    "(? door_is_open (-> has_key open_door_with_key) (-> thin_door has_crowbar break_door_open)"
    " (-> person_nearby ask_person_to_open_door))"
)
IF_THEN_ELSE = "(? (-> condition action_if_true) action_if_false)"
SAFETY = "(-> (? altitude_above_1000ft pull_up) do_other_stuff)"


class Script:
    """Leaf callables whose results are set per test; records ticks and halts in order."""

    def __init__(self, **results):
        self.results = dict(results)
        self.log: list[str] = []

    def leaves(self, tree):
        out = {}
        for name in set(bt.leaf_names(tree)):
            out[name] = self._make(name)
        return out

    def _make(self, name):
        def fn():
            self.log.append(name)
            return self.results[name]

        fn.halt = lambda: self.log.append(f"halt:{name}")
        return fn


def runner_for(text, conditions=(), **results):
    tree = parse(text)
    script = Script(**results)
    return Runner(tree, script.leaves(tree), conditions=conditions), script


def test_banana_peel_and_eat_when_both_succeed():
    r, s = runner_for(
        BANANA, peel_banana=SUCCESS, eat_banana=SUCCESS, eat_sandwich=SUCCESS, eat_apple=SUCCESS
    )
    assert r.tick() is SUCCESS
    assert s.log == ["peel_banana", "eat_banana"]


def test_banana_falls_back_to_sandwich_then_apple():
    r, s = runner_for(
        BANANA, peel_banana=FAILURE, eat_banana=SUCCESS, eat_sandwich=FAILURE, eat_apple=RUNNING
    )
    assert r.tick() is RUNNING
    assert s.log == ["peel_banana", "eat_sandwich", "eat_apple"]
    s.results["eat_apple"] = FAILURE
    assert r.tick() is FAILURE


def test_banana_reactive_fallback_halts_apple_when_peeling_works_again():
    r, s = runner_for(
        BANANA, peel_banana=FAILURE, eat_banana=RUNNING, eat_sandwich=FAILURE, eat_apple=RUNNING
    )
    assert r.tick() is RUNNING
    s.results["peel_banana"] = SUCCESS
    s.log.clear()
    assert r.tick() is RUNNING
    assert s.log == ["peel_banana", "eat_banana", "halt:eat_apple"]
    assert r.last_halted == [5]  # eat_apple's preorder index


DOOR_CONDS = ("door_is_open", "has_key", "thin_door", "has_crowbar", "person_nearby")


@pytest.mark.parametrize(
    "facts, expected, actions",
    [
        ({"door_is_open": True}, SUCCESS, []),
        ({"has_key": True}, SUCCESS, ["open_door_with_key"]),
        ({"thin_door": True, "has_crowbar": True}, RUNNING, ["break_door_open"]),
        ({"thin_door": True, "person_nearby": True}, RUNNING, ["ask_person_to_open_door"]),
        ({}, FAILURE, []),
    ],
)
def test_door_uses_the_first_applicable_way(facts, expected, actions):
    results = {c: facts.get(c, False) for c in DOOR_CONDS}
    results.update(
        open_door_with_key=SUCCESS, break_door_open=RUNNING, ask_person_to_open_door=RUNNING
    )
    r, s = runner_for(DOOR, conditions=DOOR_CONDS, **results)
    assert r.tick() is expected
    assert [x for x in s.log if x not in DOOR_CONDS] == actions


def test_door_halts_crowbar_when_key_is_found():
    results = {c: False for c in DOOR_CONDS}
    results.update(
        thin_door=True,
        has_crowbar=True,
        open_door_with_key=RUNNING,
        break_door_open=RUNNING,
        ask_person_to_open_door=RUNNING,
    )
    r, s = runner_for(DOOR, conditions=DOOR_CONDS, **results)
    assert r.tick() is RUNNING
    s.results["has_key"] = True
    s.log.clear()
    assert r.tick() is RUNNING
    assert s.log == ["door_is_open", "has_key", "open_door_with_key", "halt:break_door_open"]
    s.log.clear()
    assert r.tick() is RUNNING
    assert "halt:break_door_open" not in s.log  # halted exactly once


@pytest.mark.parametrize("cond, expected", [(True, "action_if_true"), (False, "action_if_false")])
def test_if_then_else(cond, expected):
    r, s = runner_for(
        IF_THEN_ELSE,
        conditions=("condition",),
        condition=cond,
        action_if_true=SUCCESS,
        action_if_false=SUCCESS,
    )
    assert r.tick() is SUCCESS
    assert s.log == ["condition", expected]


def test_if_then_else_failing_then_branch_falls_to_else():
    # a known property of this encoding: the else branch also runs when the then-action fails
    r, s = runner_for(
        IF_THEN_ELSE,
        conditions=("condition",),
        condition=True,
        action_if_true=FAILURE,
        action_if_false=SUCCESS,
    )
    assert r.tick() is SUCCESS
    assert s.log == ["condition", "action_if_true", "action_if_false"]


def test_safety_pull_up_preempts_other_stuff_below_1000ft():
    r, s = runner_for(
        SAFETY,
        conditions=("altitude_above_1000ft",),
        altitude_above_1000ft=True,
        pull_up=RUNNING,
        do_other_stuff=RUNNING,
    )
    assert r.tick() is RUNNING
    assert s.log == ["altitude_above_1000ft", "do_other_stuff"]
    s.results["altitude_above_1000ft"] = False
    s.log.clear()
    assert r.tick() is RUNNING
    assert s.log == ["altitude_above_1000ft", "pull_up", "halt:do_other_stuff"]
    s.results["altitude_above_1000ft"] = True
    s.log.clear()
    assert r.tick() is RUNNING
    assert s.log == ["altitude_above_1000ft", "do_other_stuff", "halt:pull_up"]


def test_handling_disturbances_reticks_sequence_from_the_first_condition():
    # (-> (? door_open open_door) pass_through_door): the door slams shut while passing
    text = "(-> (? door_open open_door) pass_through_door)"
    r, s = runner_for(
        text,
        conditions=("door_open",),
        door_open=False,
        open_door=RUNNING,
        pass_through_door=RUNNING,
    )
    assert r.tick() is RUNNING and s.log == ["door_open", "open_door"]
    s.results["door_open"] = True
    s.log.clear()
    assert r.tick() is RUNNING
    assert s.log == ["door_open", "pass_through_door", "halt:open_door"]
    s.results["door_open"] = False  # disturbance
    s.log.clear()
    assert r.tick() is RUNNING
    assert s.log == ["door_open", "open_door", "halt:pass_through_door"]
    s.results.update(door_open=True, pass_through_door=SUCCESS)
    assert r.tick() is SUCCESS


def test_sequence_with_memory_does_not_recheck_finished_children():
    r, s = runner_for("(->* a b)", a=SUCCESS, b=RUNNING)
    r.tick()
    s.log.clear()
    r.tick()
    assert s.log == ["b"]
    s.results["b"] = FAILURE
    assert r.tick() is FAILURE
    s.log.clear()
    s.results["b"] = RUNNING
    r.tick()
    assert s.log == ["a", "b"]  # memory cleared after the failure


def test_reset_halts_running_leaves_once_and_clears_memory():
    r, s = runner_for("(->* a b)", a=SUCCESS, b=RUNNING)
    r.tick()
    s.log.clear()
    r.reset()
    assert s.log == ["halt:b"]
    r.reset()
    assert s.log == ["halt:b"]
    r.tick()
    assert s.log == ["halt:b", "a", "b"]


def test_halted_memory_composite_restarts_from_its_first_child():
    text = "(? c (->* a b))"
    r, s = runner_for(text, conditions=("c",), c=False, a=SUCCESS, b=RUNNING)
    r.tick()
    s.results["c"] = True
    r.tick()  # preempts the memory sequence: b halted, memory cleared
    s.results["c"] = False
    s.log.clear()
    r.tick()
    assert s.log == ["c", "a", "b"]


def test_repeat_and_retry_count_within_one_tick():
    r, s = runner_for("(repeat 3 a)", a=SUCCESS)
    assert r.tick() is SUCCESS and s.log == ["a", "a", "a"]
    r, s = runner_for("(retry 2 a)", a=FAILURE)
    assert r.tick() is FAILURE and s.log == ["a", "a"]


def test_parallel_threshold():
    r, _ = runner_for("(par 2 a b c)", a=SUCCESS, b=RUNNING, c=SUCCESS)
    assert r.tick() is SUCCESS
    r, _ = runner_for("(par 2 a b c)", a=FAILURE, b=RUNNING, c=FAILURE)
    assert r.tick() is FAILURE
    r, _ = runner_for("(par 2 a b c)", a=FAILURE, b=RUNNING, c=SUCCESS)
    assert r.tick() is RUNNING


def test_condition_returning_running_is_an_error_naming_it():
    r, _ = runner_for("(-> door_open a)", conditions=("door_open",), door_open=RUNNING, a=SUCCESS)
    with pytest.raises(bt.ConditionRunningError, match="door_open"):
        r.tick()


def test_leaf_returning_garbage_is_an_error_naming_it():
    r, _ = runner_for("(-> a)", a=3)
    with pytest.raises(bt.LeafResultError, match="'a' returned 3"):
        r.tick()


def test_missing_leaf_callable_names_closest():
    with pytest.raises(bt.TreeError, match="did you mean 'door_open'"):
        Runner(parse("door_opn"), {"door_open": lambda: True})


def test_trace_lists_ticked_nodes_children_first():
    tree = parse("(? (-> c a) b)")
    r = Runner(
        tree,
        {"c": lambda: False, "a": lambda: SUCCESS, "b": lambda: SUCCESS},
        conditions=("c",),
        trace=True,
    )
    assert r.tick() is SUCCESS
    assert r.last_trace == [(2, FAILURE), (1, FAILURE), (4, SUCCESS), (0, SUCCESS)]


def test_trees_are_hashable_picklable_values():
    a, b = parse(BANANA), parse(BANANA)
    assert a == b and hash(a) == hash(b) and a is not b
    assert pickle.loads(pickle.dumps(a)) == a
    assert bt.size(a) == 6 and bt.depth(a) == 3
    assert bt.subtrees(a)[1] == parse("(-> peel_banana eat_banana)")
    assert bt.to_text(bt.replace_at(a, 2, bt.Leaf("buy_banana"))) == (
        "(? (-> buy_banana eat_banana) eat_sandwich eat_apple)"
    )
    assert bt.Sequence((bt.Leaf("a"),)) != bt.Fallback((bt.Leaf("a"),))


def test_leaf_names_that_text_cannot_hold_are_rejected():
    # was accepted before, and then to_text produced text that parse() rejects
    for bad in ("a b", "(x", "->", "", "3d"):
        with pytest.raises(ValueError, match="invalid leaf name"):
            bt.Leaf(bad)
