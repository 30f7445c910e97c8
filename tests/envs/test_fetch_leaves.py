"""The fetch leaves' contracts that mutation testing found unpinned (issue 17, docs/testing.md):
the battery and recharge hysteresis, grasping, and that each path condition predicts its move."""

from __future__ import annotations

import pytest
from evobt.bt import Status
from evobt.envs.fetch import leaves as L
from evobt.envs.fetch.env import FetchEnv


def drive(env: FetchEnv, action, limit: int = 400) -> Status:
    """Tick ``action`` once per control period until it stops RUNNING."""
    for _ in range(limit):
        s = action(env)
        if s is not Status.RUNNING:
            return s
        env.advance()
    return Status.RUNNING


def at_charger_with(battery: float) -> FetchEnv:
    env = FetchEnv(scenario="battery")
    env.reset(seed=0)
    assert drive(env, L.move_to_charger) is Status.SUCCESS
    env.state_axes()["battery"].set(battery)
    return env


def test_battery_above_20_is_false_at_exactly_20_and_true_just_above():
    env = FetchEnv(scenario="battery")
    env.reset(seed=0)
    axis = env.state_axes()["battery"]
    axis.set(20.0)
    assert L.battery_above_20(env) is False
    axis.set(20.001)
    assert L.battery_above_20(env) is True


def test_leaving_the_charger_mid_recharge_ends_the_recharge():
    env = at_charger_with(50.0)
    recharge = L.Recharge(env)
    assert recharge() is Status.RUNNING
    assert not L.battery_above_20(env)  # recharging: not done yet (hysteresis)
    while L.at_charger(env):
        L.move_to_goal(env)
        env.advance()
    assert L.battery_above_20(env)  # 50 % and no longer recharging
    env.state_axes()["x"].set(env.charger[0])  # back at the charger, without a recharge
    env.state_axes()["y"].set(env.charger[1])
    assert L.at_charger(env) and L.battery_above_20(env)


def test_a_recharge_refused_away_from_the_charger_starts_none():
    env = FetchEnv(scenario="battery")
    env.reset(seed=0)
    assert not L.at_charger(env)
    env.state_axes()["battery"].set(50.0)
    assert L.Recharge(env)() is Status.FAILURE
    assert drive(env, L.move_to_charger) is Status.SUCCESS
    assert L.battery_above_20(env)  # no recharge was started: the condition holds


def test_halting_the_recharge_ends_it():
    env = at_charger_with(50.0)
    leaf = env.leaves()["recharge_battery"]
    assert leaf() is Status.RUNNING and not L.battery_above_20(env)
    leaf.halt()
    assert L.battery_above_20(env)


def test_grasp_while_holding_an_object_over_the_goal_keeps_it_and_succeeds():
    env = FetchEnv()
    env.reset(seed=7)
    assert drive(env, L.move_to_object) is Status.SUCCESS
    assert L.grasp_object(env) is Status.SUCCESS
    assert drive(env, L.move_to_goal) is Status.SUCCESS
    assert env._at_goal(0)  # the held object is over the goal area, not yet placed
    assert L.grasp_object(env) is Status.SUCCESS
    assert env.world.held == 0


def test_grasp_spare_object_only_when_near_it():
    env = FetchEnv(scenario="doomed")
    env.reset(seed=0)
    assert not L.robot_near_spare_object(env)
    assert L.grasp_spare_object(env) is Status.FAILURE and env.world.held == -1
    assert drive(env, L.move_to_spare_object) is Status.SUCCESS
    assert L.grasp_spare_object(env) is Status.SUCCESS and env.world.held == env.spare


def test_with_every_object_delivered_there_is_no_path_to_an_object():
    env = FetchEnv()
    env.reset(seed=7)
    drive(env, L.move_to_object)
    L.grasp_object(env)
    drive(env, L.move_to_goal)
    assert drive(env, L.place_object_at_goal) is Status.SUCCESS
    assert L.object_at_goal(env) and env._current() == -1
    assert L.free_path_to_object_exists(env) is False
    assert L.move_to_object(env) is Status.FAILURE


# condition -> the move it guards: the condition must ask for the route the move drives
PAIRS = [
    ("basic", L.free_path_to_object_exists, L.move_to_object),
    ("basic", L.free_path_to_goal_exists, L.move_to_goal),
    ("basic", L.free_path_to_charger_exists, L.move_to_charger),
    ("basic", L.free_path_to_safe_area_exists, L.move_to_safe_area),
    ("blocked", L.free_path_to_spare_object_exists, L.move_to_spare_object),
]


@pytest.mark.parametrize(
    ("scenario", "condition", "move"), PAIRS, ids=[p[1].__name__ for p in PAIRS]
)
def test_each_path_condition_asks_for_the_route_its_move_drives(scenario, condition, move):
    env = FetchEnv(scenario=scenario)
    env.reset(seed=2)
    asked: list[tuple] = []
    real = env._route

    def route(*key):
        asked.append(key)
        return real(*key)

    env._route = route
    assert condition(env) is True
    by_condition = set(asked)
    asked.clear()
    assert move(env) is Status.RUNNING
    assert set(asked) == by_condition and len(by_condition) == 1


def test_with_no_free_path_every_path_condition_is_false_and_every_move_fails():
    env = FetchEnv(scenario="blocked")
    env.reset(seed=2)
    env._route = lambda tx, ty, radius: (None, -1)
    for _scenario, condition, move in PAIRS:
        assert condition(env) is False, condition.__name__
        assert move(env) is Status.FAILURE, move.__name__


def test_leaf_specs_leave_out_the_doomed_rows_unless_asked():
    plain = [s.name for s in L.leaf_specs(spare=True)]
    assert "grasp_spare_object" not in plain and "move_to_spare_object" in plain
    doomed = [s.name for s in L.leaf_specs(spare=True, doomed=True)]
    assert doomed == [*plain, "grasp_spare_object"]
    assert "move_to_spare_object" not in [s.name for s in L.leaf_specs(spare=False)]


PLACES = ("near_goal", "at_charger", "in_safe_area")


def test_the_move_models_say_that_driving_leaves_the_other_places():
    """The goal, the charger and the safe area lie apart: a move that reaches one of them (or
    an object) may falsify being at the others; placing the object empties the gripper."""
    env = FetchEnv(scenario="doomed")
    models = {m.name: m for m in env.action_models()}
    for name, m in models.items():
        if name.startswith("move_to_"):
            (post,) = m.post
            assert set(m.breaks) == set(PLACES) - {post}, name
    assert models["place_object_at_goal"].breaks == ("object_in_gripper",)
    for name in ("grasp_object", "grasp_spare_object", "recharge_battery"):
        assert models[name].breaks == (), name


class _Field:
    """A route's field as steer reads it: its target and its cached waypoints."""

    def __init__(self, tx: float, ty: float, waypoint: tuple[float, float]) -> None:
        self.tx, self.ty = tx, ty
        self.waypoints = {0: waypoint}


class _Env:
    """What steer reads of the env: the robot's position, the battery, the route."""

    def __init__(self, field: _Field) -> None:
        self.depleted = False
        self.rx, self.ry = 0.0, 0.0
        self._field = field
        self._cmd = (0.0, 0.0)

    def _route(self, tx, ty, radius):
        return self._field, 0


@pytest.mark.parametrize(
    "waypoint, target, slowed",
    [
        ((0.5, 0.0), (0.5, 0.0), True),  # the waypoint is the target: the final approach
        ((0.5, 0.0), (0.5, 1.5), False),  # a waypoint on the target's column: full speed
        ((0.5, 0.0), (1.5, 0.0), False),  # ... on its row: full speed
    ],
)
def test_steer_slows_down_only_on_the_final_approach_to_the_target(waypoint, target, slowed):
    env = _Env(_Field(*target, waypoint))
    assert L.steer(env, *target, 0.3, 0.1) is Status.RUNNING
    speed = (env._cmd[0] ** 2 + env._cmd[1] ** 2) ** 0.5
    # 0.5 m from the waypoint, 0.1 m to stop short: 2.5 * (0.5 - 0.1) = 1.0 m/s
    assert speed == pytest.approx(1.0 if slowed else L.MAX_SPEED)
    assert env._cmd[1] == 0.0 and env._cmd[0] > 0  # towards the waypoint
