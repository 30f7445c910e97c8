"""Reactive backward chaining: tick, expand only the conditions that fail, repeat."""

import importlib.util
import pathlib

from evobt import bt
from evobt.bt.planning import ActionTemplate as A
from evobt.bt.planning import expand_on_failure, plan
from evobt.bt.strips import StripsWorld

_spec = importlib.util.spec_from_file_location(
    "planning_domains", pathlib.Path(__file__).with_name("planning_domains.py")
)
_domains = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(_domains)


def test_leave_the_room_expands_each_failing_condition_and_ends_with_the_full_tree():
    world = StripsWorld(_domains.ROOM)
    res = expand_on_failure("agent_has_passed", _domains.ROOM, world.leaves())
    assert res.reached
    assert res.expanded == ("agent_has_passed", "door_open", "handle_grasped", "arm_extended")
    assert res.tree == plan("agent_has_passed", _domains.ROOM)
    assert world.log == ["extend_arm", "grasp_handle", "open_door", "pass_through_door"]


def test_conditions_that_hold_are_not_expanded():
    world = StripsWorld(_domains.FOOD, {"has_apple", "has_key"})
    res = expand_on_failure(["not_hungry", "not_freezing"], _domains.FOOD, world.leaves())
    assert res.reached and res.conflicts == ()
    assert res.expanded == ("not_hungry", "not_freezing", "door_is_open")
    assert bt.to_text(res.tree) == (
        "(-> (? not_hungry (-> has_apple eat_apple) (-> has_banana eat_banana)) (? not_freezing "
        "(-> has_warm_jacket wear_jacket) (-> (? door_is_open (-> has_key open_door_with_key) "
        "(-> thin_door has_crowbar break_door_open) (-> person_nearby ask_person_to_open_door)) "
        "go_inside)))"
    )
    assert world.log == ["eat_apple", "open_door_with_key", "go_inside"]


def test_stops_when_nothing_failing_can_be_expanded():
    world = StripsWorld(_domains.FOOD)
    res = expand_on_failure(["not_hungry", "not_freezing"], _domains.FOOD, world.leaves())
    assert not res.reached and res.status is bt.FAILURE
    assert res.expanded == ("not_hungry",)  # has_apple / has_banana: nothing achieves them
    assert world.log == []


def test_respects_max_depth_and_calls_advance_each_tick():
    calls = []
    world = StripsWorld(_domains.ROOM)
    res = expand_on_failure(
        "agent_has_passed",
        _domains.ROOM,
        world.leaves(),
        advance=lambda: calls.append(1),
        max_depth=2,
    )
    assert not res.reached and res.expanded == ("agent_has_passed", "door_open")
    assert len(calls) == res.ticks


def test_episode_end_from_advance_stops_the_loop():
    world = StripsWorld(_domains.ROOM)
    res = expand_on_failure("agent_has_passed", _domains.ROOM, world.leaves(), advance=lambda: True)
    assert res.ticks == 1 and not res.reached


def test_reactive_conflicts_are_resolved_like_the_full_plan():
    world = StripsWorld(_domains.BURGLAR)
    goals = ["camera_sees_burglar", "burglar_cannot_see_camera"]
    res = expand_on_failure(goals, _domains.BURGLAR, world.leaves())
    assert res.reached and res.conflicts == ()
    assert "turn_light_off" not in bt.leaf_names(res.tree)
    assert world.state >= set(goals)


def test_running_actions_are_ticked_until_done_before_expanding():
    state = {"ticks": 0, "done": False}

    def slow():
        state["ticks"] += 1
        if state["ticks"] < 3:
            return bt.RUNNING
        state["done"] = True
        return bt.SUCCESS

    leaves = {"done": lambda: state["done"], "slow_action": slow}
    res = expand_on_failure("done", [A("slow_action", (), "done")], leaves)
    assert res.reached and res.ticks == 4 and res.expanded == ("done",)
