"""plan(..., doomed_after=K) on the lecture's lamp slide ("When does this fail? (#2)")."""

from __future__ import annotations

import itertools

import pytest
from evobt.bt import GiveUpAfter, Status, iter_preorder, parse, to_text
from evobt.bt.planning import ActionTemplate as A
from evobt.bt.planning import PlanningError, expand_on_failure, plan
from evobt.bt.strips import StripsWorld, run_tree, shortest_plan

GOAL = "room_is_not_dark"
#: what the planner is told: either lamp lights the room once the robot is near it
LAMPS = [
    A("move_to_lamp_1", post=("robot_near_lamp_1",), breaks=("robot_near_lamp_2",)),
    A("turn_lamp_1_on", pre=("robot_near_lamp_1",), post=(GOAL,)),
    A("move_to_lamp_2", post=("robot_near_lamp_2",), breaks=("robot_near_lamp_1",)),
    A("turn_lamp_2_on", pre=("robot_near_lamp_2",), post=(GOAL,)),
]
#: the truth: a lamp lights only if it is OK (the hidden precondition of the slide)
WORLD = [
    LAMPS[0],
    A("turn_lamp_1_on", pre=("robot_near_lamp_1", "lamp_1_ok"), post=(GOAL,)),
    LAMPS[2],
    A("turn_lamp_2_on", pre=("robot_near_lamp_2", "lamp_2_ok"), post=(GOAL,)),
]
#: the lecture's tree (lecture-trees.md, "Doomed sub-plan (lamps)")
LECTURE = (
    "(? room_is_not_dark (-> (? robot_near_lamp_1 move_to_lamp_1) turn_lamp_1_on) "
    "(-> (? robot_near_lamp_2 move_to_lamp_2) turn_lamp_2_on))"
)


def initial_states(lamp_1_ok: bool = False):
    """Every dark-room state: robot near lamp 1, near lamp 2 or neither (the lamps are apart);
    lamp 2 OK or not."""
    for near1, near2, ok2 in itertools.product((False, True), repeat=3):
        if near1 and near2:
            continue
        facts = {"robot_near_lamp_1"} if near1 else set()
        facts |= {"robot_near_lamp_2"} if near2 else set()
        facts |= {"lamp_2_ok"} if ok2 else set()
        facts |= {"lamp_1_ok"} if lamp_1_ok else set()
        yield facts


def reaches_light(tree, facts) -> bool:
    world = StripsWorld(WORLD, facts, conditions=("lamp_1_ok", "lamp_2_ok"))
    status, states = run_tree(tree, world, max_ticks=200)
    return status is Status.SUCCESS and GOAL in states[-1]


def test_the_planner_builds_the_lecture_tree_and_wraps_only_the_first_lamp():
    assert to_text(plan(GOAL, LAMPS)) == LECTURE
    fixed = plan(GOAL, LAMPS, doomed_after=3)
    first, second = parse(LECTURE).children[1:]
    assert fixed == parse(LECTURE).with_children((parse(GOAL), GiveUpAfter(3, first), second))


def test_with_lamp_1_broken_the_planned_tree_never_gets_light():
    tree = plan(GOAL, LAMPS)
    assert not any(reaches_light(tree, facts) for facts in initial_states())


@pytest.mark.parametrize("k", [1, 3, 10])
def test_with_doomed_after_it_reaches_light_exactly_where_a_plan_exists(k):
    tree = plan(GOAL, LAMPS, doomed_after=k)
    for lamp_1_ok in (False, True):
        for facts in initial_states(lamp_1_ok):
            exists = shortest_plan(WORLD, facts, [GOAL]) is not None
            assert reaches_light(tree, facts) == exists, (k, sorted(facts))


def test_expand_on_failure_counts_failures_across_expansions():
    for facts in initial_states():
        world = StripsWorld(WORLD, facts, conditions=("lamp_1_ok", "lamp_2_ok"))
        plain = expand_on_failure(GOAL, LAMPS, world.leaves(), max_ticks=300)
        # it expands only what fails, so it is trapped only when it starts near no lamp
        near = {"robot_near_lamp_1", "robot_near_lamp_2"} & facts
        assert plain.reached == ("lamp_2_ok" in facts and bool(near)), sorted(facts)
        world = StripsWorld(WORLD, facts, conditions=("lamp_1_ok", "lamp_2_ok"))
        res = expand_on_failure(GOAL, LAMPS, world.leaves(), max_ticks=300, doomed_after=3)
        assert res.reached == ("lamp_2_ok" in facts), sorted(facts)
        assert any(isinstance(n, GiveUpAfter) for n in iter_preorder(res.tree))


def test_doomed_after_is_checked():
    with pytest.raises(PlanningError, match="doomed_after must be an integer >= 1, got 0"):
        plan(GOAL, LAMPS, doomed_after=0)
    with pytest.raises(PlanningError, match="doomed_after needs form='explicit'"):
        plan(GOAL, LAMPS, doomed_after=2, form="implicit")


def test_single_alternatives_are_not_wrapped():
    room = [A("open_door", post=("door_open",)), A("pass", pre=("door_open",), post=("out",))]
    assert plan("out", room, doomed_after=3) == plan("out", room)


def test_expand_on_failure_carries_each_alternatives_own_failure_count():
    # two counted alternatives (of f2 and of f0) whose counts differ when f1 fails; the model
    # misses preconditions the world has (found by a search over random 5-fact domains). With
    # one count shared by both (a bug planted by hand: the counts keyed by one id), the run
    # gives up an alternative early and ends after 4 ticks without expanding f1
    model = [
        A("a0", ("f3",), ("f2",)),
        A("a1", ("f2",), ("f3",), ("f0",)),
        A("a2", (), ("f1",), ("f2",)),
        A("a3", ("f1",), ("f0",), ("f1",)),
        A("a4", ("f0",), ("f2",)),
        A("a5", ("f0",), ("f0",)),
    ]
    hidden = {"a1": ("f1",), "a3": ("f2",), "a5": ("f1",)}
    world_actions = [A(a.name, a.pre + hidden.get(a.name, ()), a.post, a.breaks) for a in model]
    facts = [f"f{i}" for i in range(5)]
    world = StripsWorld(world_actions, set(), conditions=facts)
    res = expand_on_failure(
        ["f2", "f1"], model, world.leaves(), max_ticks=200, doomed_after=2, conditions=facts
    )
    assert res.expanded == ("f2", "f3", "f0", "f1") and res.ticks == 6
    assert to_text(res.tree) == (
        "(-> (? f2 (give-up-after 2 (-> (? f3 (-> f2 a1)) a0)) "
        "(-> (? f0 (give-up-after 2 (-> (? f1 a2) a3)) (-> f0 a5)) a4)) f1)"
    )
