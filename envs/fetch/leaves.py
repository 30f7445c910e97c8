"""The fetch task's leaves, from one table: each row names a condition or an action, the
function behind it and, for actions, what the planner knows of it (:class:`ActionTemplate`).

:data:`LEAVES` gives the vocabulary (conditions, then actions, in table order; the rows marked
``spare`` only in ``blocked`` and ``doomed``, ``grasp_spare_object`` only in ``doomed``), the
leaf callables bound to an env, and the action models (in ``plan_rank`` order). The battery,
the pocket, the fixed object and the disturbances are not in the models. Leaf functions take
the :class:`~evobt.envs.fetch.env.FetchEnv` and read its live state.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from functools import partial
from typing import Any

from evobt.bt.planning import ActionTemplate
from evobt.bt.status import FAILURE, RUNNING, SUCCESS, Status
from evobt.envs.fetch.layout import AT_CHARGER, GOAL_R, NEAR_GOAL, NEAR_OBJECT, OBJECT_R, SAFE_HALF

#: the :class:`~evobt.envs.fetch.env.FetchEnv` whose live state is read; named, not imported,
#: so that env.py -> this module stays the only direction (no import circle, not even for types)
FetchEnvT = Any

MAX_SPEED = 1.2  # m/s
PLACE_SPEED = 0.6  # m/s
#: the target radius of paths to an object
NEAR_R = NEAR_OBJECT - 0.05
#: object centre within this distance of the goal centre: place releases it
PLACE_TOL = GOAL_R - OBJECT_R

LeafFn = Callable[[], "Status | bool"]
_hypot = math.hypot


# -- conditions ------------------------------------------------------------------------------


def robot_near_object(env: FetchEnvT) -> bool:
    """``env._near(env._current())``, written out (a leaf of nearly every tree)."""
    if env.world.held >= 0:  # the held object is the current one, and near
        return True
    at = env._in_goal
    for i in env.main_objects:
        if not at[i]:
            return env._dist[i] <= NEAR_OBJECT
    return False


def object_in_gripper(env: FetchEnvT) -> bool:
    return env.world.held >= 0


def near_goal(env: FetchEnvT) -> bool:
    g = env.goal
    return _hypot(env.rx - g[0], env.ry - g[1]) < NEAR_GOAL


def object_at_goal(env: FetchEnvT) -> bool:
    return env._delivered() >= env.scenario.required


def free_path_to_object_exists(env: FetchEnvT) -> bool:
    if env.world.held >= 0:  # the held object is the current one
        return True
    cur = env._current()
    if cur < 0:
        return False
    return env._route(env.ox[cur], env.oy[cur], NEAR_R)[1] >= 0


def free_path_to_goal_exists(env: FetchEnvT) -> bool:
    return env._path(*env.goal, NEAR_GOAL - 0.05)


def free_path_to_charger_exists(env: FetchEnvT) -> bool:
    return env._path(*env.charger, AT_CHARGER - 0.05)


def free_path_to_safe_area_exists(env: FetchEnvT) -> bool:
    return env._path(env.safe.cx, env.safe.cy, SAFE_HALF)


def at_charger(env: FetchEnvT) -> bool:
    return env._at_charger()


def battery_above_20(env: FetchEnvT) -> bool:
    if env._recharging and not env._at_charger():
        env._recharging = False
    return env.battery > 20.0 and not env._recharging


def in_safe_area(env: FetchEnvT) -> bool:
    return env.safe.contains(env.rx, env.ry)


def robot_near_spare_object(env: FetchEnvT) -> bool:
    return env._near(env.spare)


def free_path_to_spare_object_exists(env: FetchEnvT) -> bool:
    sp = env.spare
    return env.world.held == sp or env._path(env.ox[sp], env.oy[sp], NEAR_R)


# -- actions ---------------------------------------------------------------------------------


def steer(env: FetchEnvT, tx: float, ty: float, radius: float, stop: float) -> Status:
    """Drive towards (tx, ty) along the grid; FAILURE when no free path exists."""
    if env.depleted:
        return FAILURE
    f, c = env._route(tx, ty, radius)
    if c < 0:
        return FAILURE
    wp = f.waypoints.get(c)  # Grid.waypoint's cache, read here
    wx, wy = env.grid.waypoint(f, c) if wp is None else wp
    dx, dy = wx - env.rx, wy - env.ry
    d = _hypot(dx, dy)
    if d < 1e-9:
        return RUNNING
    speed = MAX_SPEED
    if wx == f.tx and wy == f.ty:
        speed = min(MAX_SPEED, max(0.25, 2.5 * (d - stop)))
    env._cmd = (dx / d * speed, dy / d * speed)
    return RUNNING


def move_to_object(env: FetchEnvT) -> Status:
    cur = env._current()
    if cur < 0:
        return FAILURE
    if env._near(cur):
        return SUCCESS
    return steer(env, env.ox[cur], env.oy[cur], NEAR_R, NEAR_OBJECT - 0.1)


def move_to_goal(env: FetchEnvT) -> Status:
    if near_goal(env):
        return SUCCESS
    return steer(env, *env.goal, NEAR_GOAL - 0.05, 0.0)


def move_to_charger(env: FetchEnvT) -> Status:
    if env._at_charger():
        return SUCCESS
    return steer(env, *env.charger, AT_CHARGER - 0.05, 0.0)


def move_to_safe_area(env: FetchEnvT) -> Status:
    if in_safe_area(env):
        return SUCCESS
    return steer(env, env.safe.cx, env.safe.cy, SAFE_HALF, 0.0)


def move_to_spare_object(env: FetchEnvT) -> Status:
    sp = env.spare
    if env._near(sp):
        return SUCCESS
    return steer(env, env.ox[sp], env.oy[sp], NEAR_R, NEAR_OBJECT - 0.1)


def grasp_object(env: FetchEnvT) -> Status:
    w = env.world
    if w.held >= 0:
        return SUCCESS
    best, best_d = -1, NEAR_OBJECT
    for i in range(env.n_objects):
        if env._at_goal(i):
            continue
        d = math.hypot(env.ox[i] - env.rx, env.oy[i] - env.ry)
        if d <= best_d:
            best, best_d = i, d
    if best < 0 or best == env.layout_now.fixed:  # doomed: the fixed object does not lift
        return FAILURE
    w.grasp(best)
    env.ever_grasped = True
    return SUCCESS


def grasp_spare_object(env: FetchEnvT) -> Status:
    w = env.world
    if w.held == env.spare:
        return SUCCESS
    if w.held >= 0 or not env._near(env.spare) or env._at_goal(env.spare):
        return FAILURE
    w.grasp(env.spare)
    env.ever_grasped = True
    return SUCCESS


def place_object_at_goal(env: FetchEnvT) -> Status:
    w = env.world
    if w.held < 0 or not near_goal(env):
        return FAILURE
    g = env.goal
    i = w.held
    if math.hypot(env.ox[i] - g[0], env.oy[i] - g[1]) <= PLACE_TOL:
        w.release()
        return SUCCESS
    if env.depleted:
        return FAILURE
    ax, ay = w.grip_anchor
    dx, dy = g[0] - ax - env.rx, g[1] - ay - env.ry
    d = math.hypot(dx, dy)
    speed = min(PLACE_SPEED, 2.0 * d)
    env._cmd = (dx / d * speed, dy / d * speed) if d > 1e-9 else (0.0, 0.0)
    return RUNNING


class Recharge:
    """The recharge_battery leaf: RUNNING while charging at the charger, SUCCESS when full.
    Halting it ends the recharge (so battery_above_20 may hold again)."""

    def __init__(self, env: FetchEnvT) -> None:
        self.env = env

    def __call__(self) -> Status:
        env = self.env
        if not env._at_charger():
            env._recharging = False
            return FAILURE
        if env.battery >= 100.0:
            env._recharging = False
            return SUCCESS
        env._recharging = True
        env._charging_now = True
        return RUNNING

    def halt(self) -> None:
        self.env._recharging = False


# -- the table -------------------------------------------------------------------------------


@dataclass(frozen=True)
class LeafSpec:
    """One leaf: its name, how to bind it to an env, and (actions) its planner model."""

    name: str
    bind: Callable[[FetchEnvT], LeafFn]
    model: ActionTemplate | None = None  # None: a condition
    plan_rank: int = 0  # the model's place in action_models()
    spare: bool = False  # only in scenarios with a spare object
    doomed: bool = False  # only in the doomed scenario

    @property
    def is_action(self) -> bool:
        return self.model is not None


def _cond(fn: Callable[[FetchEnvT], bool], spare: bool = False) -> LeafSpec:
    return LeafSpec(fn.__name__, lambda env: partial(fn, env), spare=spare)


def _act(
    fn: Callable[[FetchEnvT], Status],
    rank: int,
    pre: tuple[str, ...],
    post: tuple[str, ...],
    breaks: tuple[str, ...] = (),
    *,
    spare: bool = False,
    doomed: bool = False,
) -> LeafSpec:
    name = fn.__name__
    model = ActionTemplate(name, pre=pre, post=post, breaks=breaks)
    return LeafSpec(name, lambda env: partial(fn, env), model, rank, spare, doomed)


_AWAY = ("near_goal", "at_charger", "in_safe_area")

#: every fetch leaf: conditions, then actions, in vocabulary order
LEAVES: tuple[LeafSpec, ...] = (
    _cond(robot_near_object),
    _cond(object_in_gripper),
    _cond(near_goal),
    _cond(object_at_goal),
    _cond(free_path_to_object_exists),
    _cond(free_path_to_goal_exists),
    _cond(free_path_to_charger_exists),
    _cond(free_path_to_safe_area_exists),
    _cond(at_charger),
    _cond(battery_above_20),
    _cond(in_safe_area),
    _act(move_to_object, 0, ("free_path_to_object_exists",), ("robot_near_object",), _AWAY),
    _act(
        move_to_goal,
        2,
        ("free_path_to_goal_exists",),
        ("near_goal",),
        ("at_charger", "in_safe_area"),
    ),
    _act(
        move_to_charger,
        4,
        ("free_path_to_charger_exists",),
        ("at_charger",),
        ("near_goal", "in_safe_area"),
    ),
    _act(
        move_to_safe_area,
        6,
        ("free_path_to_safe_area_exists",),
        ("in_safe_area",),
        ("near_goal", "at_charger"),
    ),
    _act(grasp_object, 1, ("robot_near_object",), ("object_in_gripper",)),
    _act(
        place_object_at_goal,
        3,
        ("object_in_gripper", "near_goal"),
        ("object_at_goal",),
        ("object_in_gripper",),
    ),
    LeafSpec(
        "recharge_battery",
        Recharge,
        ActionTemplate("recharge_battery", pre=("at_charger",), post=("battery_above_20",)),
        5,
    ),
    _cond(robot_near_spare_object, spare=True),
    _cond(free_path_to_spare_object_exists, spare=True),
    _act(
        move_to_spare_object,
        7,
        ("free_path_to_spare_object_exists",),
        ("robot_near_spare_object",),
        _AWAY,
        spare=True,
    ),
    _act(
        grasp_spare_object,
        8,
        ("robot_near_spare_object",),
        ("object_in_gripper",),
        spare=True,
        doomed=True,
    ),
)


def leaf_specs(spare: bool, doomed: bool = False) -> list[LeafSpec]:
    """The rows of a scenario (``spare``: one with a spare object; ``doomed``: the doomed
    scenario, whose models also know how to grasp the spare)."""
    return [s for s in LEAVES if (spare or not s.spare) and (doomed or not s.doomed)]
