"""The robot fetch task as a :class:`~evobt.envs.base.BTEnv` (the lecture's robot example).

Options (constructor keywords, e.g. from a TOML ``[env]`` table):

* ``scenario``: one of :data:`~evobt.envs.fetch.scenarios.SCENARIOS` (default ``"basic"``);
* ``weights``: a table overriding entries of :data:`DEFAULT_WEIGHTS` (fitness weights);
* ``max_steps``: episode time limit in physics steps (default: the scenario's).

Physics runs at ``physics_hz`` = 60 Hz; the tree is ticked every ``steps_per_tick`` = 4 steps
(15 Hz). Actions set the robot's commanded velocity for one control period; when no action
drives it, the robot brakes. See docs/fetch.md for the conditions, actions and scenarios.
"""

from __future__ import annotations

import math
import random
from collections.abc import Callable, Mapping
from typing import Any, ClassVar

import numpy as np
from evobt.bt.planning import ActionTemplate
from evobt.bt.status import Status
from evobt.bt.vocabulary import Vocabulary
from evobt.envs.base import BTEnv, StateAxis
from evobt.envs.fetch.layout import (
    AT_CHARGER,
    CELL,
    GOAL_R,
    HEIGHT,
    INFLATE,
    NEAR_GOAL,
    NEAR_OBJECT,
    OBJECT_R,
    ROBOT_R,
    WIDTH,
    Layout,
    generate_layout,
)
from evobt.envs.fetch.leaves import LEAVES, MAX_SPEED, LeafFn, leaf_specs
from evobt.envs.fetch.navigation import INF, Box, Grid
from evobt.envs.fetch.scenarios import SCENARIOS, Scenario, scenario
from evobt.envs.fetch.world import HOLD_DIST, World
from evobt.envs.stepping import Stepper

#: a held object farther than this from its grip point has slipped out
SLIP_DIST = 0.25
_hypot = math.hypot

DEFAULT_WEIGHTS: dict[str, float] = {
    "success": 100.0,  # 1 when the required objects are delivered
    "delivered": 20.0,  # times delivered / required
    "progress": 30.0,  # times 1 - remaining_distance / initial_remaining_distance
    "grasped": 10.0,  # 1 when an object was ever in the gripper
    "approach": 10.0,  # times 1 - closest_approach / initial_approach_distance
    "time": 10.0,  # minus, times time / time_limit
    "battery_depletions": 10.0,  # minus, per depletion
    "collisions": 0.0,  # minus, per robot-wall contact
}

OPTIONS = ("scenario", "weights", "max_steps")

BASE_CONDITIONS = tuple(s.name for s in LEAVES if not s.is_action and not s.spare)
BASE_ACTIONS = tuple(s.name for s in LEAVES if s.is_action and not s.spare)
SPARE_CONDITIONS = tuple(s.name for s in LEAVES if not s.is_action and s.spare)
SPARE_ACTIONS = tuple(s.name for s in LEAVES if s.is_action and s.spare)


class FetchEnv(BTEnv):
    """Fetch an object to the goal area in a pymunk room (see the module docstring)."""

    name: ClassVar[str] = "fetch"
    success_metric: ClassVar[str] = "success"
    physics_hz: ClassVar[float] = 60.0
    steps_per_tick: ClassVar[int] = 4

    def __init__(self, **options: Any) -> None:
        self.check_options(options, OPTIONS)
        self.scenario: Scenario = scenario(options.get("scenario", "basic"))
        self.weights = self.check_weights(options.get("weights") or None, DEFAULT_WEIGHTS)
        max_steps = options.get("max_steps", self.scenario.max_steps)
        if isinstance(max_steps, bool) or not isinstance(max_steps, int) or max_steps <= 0:
            raise ValueError(f"fetch option 'max_steps' must be a positive int, got {max_steps!r}")
        self.max_steps = max_steps
        self.dt = 1.0 / self.physics_hz
        self.tick_dt = self.dt * self.steps_per_tick
        sc = self.scenario
        self._specs = leaf_specs(spare=sc.blocked or sc.doomed, doomed=sc.doomed)
        self._vocabulary = Vocabulary(
            [s.name for s in self._specs if not s.is_action],
            [s.name for s in self._specs if s.is_action],
        )
        self._layouts: dict[int, tuple[Layout, Grid]] = {}
        self._grids: dict[tuple[Box, ...], Grid] = {}
        self._leaves: dict[str, LeafFn] = {s.name: s.bind(self) for s in self._specs}
        self.world: World | None = None

    # -- interface ------------------------------------------------------------------------

    def vocabulary(self) -> Vocabulary:
        return self._vocabulary

    def action_models(self) -> list[ActionTemplate]:
        """What the planner knows. The battery, the pocket and the disturbances are not in it."""
        actions = sorted((s for s in self._specs if s.is_action), key=lambda s: s.plan_rank)
        return [s.model for s in actions]

    def goals(self) -> list[str]:
        return ["object_at_goal"]

    def leaves(self) -> Mapping[str, Callable[[], Status | bool]]:
        return self._leaves

    def layout(self, seed: int) -> Layout:
        """The floor plan of episode ``seed`` (cached)."""
        return self._layout_grid(seed)[0]

    def _layout_grid(self, seed: int) -> tuple[Layout, Grid]:
        hit = self._layouts.get(seed)
        if hit is None:
            lay = generate_layout(seed, self.scenario)
            hit = (lay, lay.grid())
            if len(self._layouts) >= 256:
                self._layouts.clear()
            self._layouts[seed] = hit
        return hit

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        """Rebuild the world for episode ``seed`` (default 0). ``options`` must be empty."""
        if options:
            raise ValueError(
                f"fetch reset() takes no options, got {sorted(options)}; "
                f"set {', '.join(OPTIONS)} in the constructor"
            )
        seed = 0 if seed is None else int(seed)
        lay, grid = self._layout_grid(seed)
        self.layout_now = lay
        self.grid = grid
        self.world = World(lay, self.dt)
        self.walls = list(lay.walls)
        s = self.scenario
        self.goal = lay.goal
        self.charger = lay.charger
        self.safe = lay.safe_area
        self.spare = lay.spare
        self.n_objects = len(lay.objects)
        self.main_objects = [i for i in range(self.n_objects) if i != lay.spare]
        self.battery = s.battery_start
        self.depleted = False
        self.depletions = 0
        self._recharging = False
        self._charging_now = False
        self.steps = 0
        self.ticks = 0
        self.done = False
        self.ever_grasped = False
        self._cmd = (0.0, 0.0)
        self._disturbances = s.disturbances
        # the per-period terms of the battery, computed as advance() did per period
        self._drain_per_tick = s.drain_per_s * self.tick_dt
        self._charge_per_tick = s.charge_per_s * self.tick_dt
        self._drain_per_m = s.drain_per_m
        n = self.n_objects
        self.ox, self.oy = [0.0] * n, [0.0] * n
        self._in_goal, self._dist = [False] * n, [0.0] * n
        self._read_state()
        self.initial_remaining = self._remaining_distance()
        self.initial_approach = max(self._approach_distance(), 1e-6)
        self.closest_approach = self.initial_approach
        self.held_ticks = 0
        self.events: list[tuple[int, str]] = []
        if s.disturbances:
            rng = random.Random(f"evobt-fetch-disturbances/{seed}")
            self._slip_after = rng.randint(8, 20)
            self._knock_at = rng.randint(15, 45)
            self._obstacle_at = rng.randint(10, 40)
            self._knock_dir = rng.uniform(0.0, 2.0 * math.pi)
        else:
            self._slip_after = self._knock_at = self._obstacle_at = -1
        return self._observation(), {"seed": seed, "scenario": s.name}

    def advance(self) -> bool:
        """Simulate one control period; True when the episode is over (success, time limit, or
        a flat battery away from the charger). The physics steps run back to back; the state
        is read and the bookkeeping done once per period, after them."""
        w = self.world
        if w is None:
            raise RuntimeError("call reset() before advance()")
        if self.done:
            return True
        vx, vy = (0.0, 0.0) if self.depleted else self._cmd
        v = _hypot(vx, vy)
        if v > MAX_SPEED:  # the velocity controller's limit
            vx, vy = vx * MAX_SPEED / v, vy * MAX_SPEED / v
        w.drive(vx, vy)
        x0 = self.rx
        y0 = self.ry
        w.stepper.run(self.steps_per_tick)
        steps = self.steps + self.steps_per_tick
        self.steps = steps
        self.ticks += 1
        self._read_state()
        rx = self.rx
        ry = self.ry
        level = self.battery - (self._drain_per_m * _hypot(rx - x0, ry - y0) + self._drain_per_tick)
        if self._charging_now and self._at_charger():
            level += self._charge_per_tick
        level = min(max(level, 0.0), 100.0)
        if level <= 0.0 and not self.depleted:
            self.depleted = True
            self.depletions += 1
        elif level > 0.0:
            self.depleted = False
        self.battery = level
        held = w.held
        if held >= 0:
            self.ever_grasped = True
            self.held_ticks += 1
            ax, ay = w.grip_anchor
            if _hypot(self.ox[held] - rx - ax, self.oy[held] - ry - ay) > SLIP_DIST:
                self._event("slip")
            held = w.held  # a slip let go
        if self._disturbances:
            self._disturb()
            held = w.held
        # _approach_distance() and _delivered(), written out over the period's state
        in_goal = self._in_goal
        delivered = 0
        if held >= 0:
            a = 0.0
            for i, at in enumerate(in_goal):
                if at and i != held:
                    delivered += 1
        else:
            best = INF
            dist = self._dist
            for i, at in enumerate(in_goal):
                if at:
                    delivered += 1
                else:
                    best = min(best, max(dist[i] - NEAR_OBJECT, 0.0))
            a = 0.0 if best == INF else best
        if a < self.closest_approach:
            self.closest_approach = a
        self._cmd = (0.0, 0.0)
        self._charging_now = False
        if (
            delivered >= self.scenario.required
            or steps >= self.max_steps
            or (self.depleted and not self._at_charger())
        ):
            self.done = True
        return self.done

    def step(self, action: int | str) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        """gymnasium step: tick action ``action`` (index into or name from
        ``vocabulary().actions``) once, then advance one control period. The reward is 1.0 on
        the step that completes the task, else 0.0."""
        status = self._leaves[self.action_name(action)]()
        done = self.advance()
        success = self._delivered() >= self.scenario.required
        truncated = done and not success and self.steps >= self.max_steps
        return (
            self._observation(),
            1.0 if success else 0.0,
            done and not truncated,
            truncated,
            {"status": status.name, "metrics": self.metrics() if done else None},
        )

    def metrics(self) -> dict[str, float]:
        """Per-episode metrics (all floats); distances in m, time in s."""
        s = self.scenario
        delivered = self._delivered()
        return {
            "delivered": float(delivered),
            "success": 1.0 if delivered >= s.required else 0.0,
            "remaining_distance": self._remaining_distance(),
            "time": self.steps * self.dt,
            "battery_depletions": float(self.depletions),
            "collisions": float(self.world.collisions),
            "physics_steps": float(self.steps),
            "ticks": float(self.ticks),
            "grasped": 1.0 if self.ever_grasped else 0.0,
            "closest_approach": self.closest_approach,
            "battery": self.battery,
            "required": float(s.required),
            "initial_remaining_distance": self.initial_remaining,
            "initial_approach_distance": self.initial_approach,
            "time_limit": self.max_steps * self.dt,
        }

    def fitness(self, metrics: Mapping[str, float]) -> float:
        """Weighted sum (see :data:`DEFAULT_WEIGHTS`); higher is better, no tree-size term."""
        w = self.weights
        m = metrics
        init = m["initial_remaining_distance"]
        progress = 1.0 - m["remaining_distance"] / init if init > 0 else m["success"]
        progress = min(max(progress, 0.0), 1.0)
        approach = 1.0 - m["closest_approach"] / m["initial_approach_distance"]
        approach = min(max(approach, 0.0), 1.0)
        return (
            w["success"] * m["success"]
            + w["delivered"] * m["delivered"] / m["required"]
            + w["progress"] * progress
            + w["grasped"] * m["grasped"]
            + w["approach"] * approach
            - w["time"] * m["time"] / m["time_limit"]
            - w["battery_depletions"] * m["battery_depletions"]
            - w["collisions"] * m["collisions"]
        )

    def state_axes(self) -> dict[str, StateAxis]:
        """Distance from the charger, battery level, robot start x and y (envs/fetch/axes.py)."""
        from evobt.envs.fetch.axes import fetch_axes

        return fetch_axes(self)

    def physics_stepper(self) -> Stepper | None:
        return None if self.world is None else self.world.stepper

    def bare_physics(self, seed: int) -> Callable[[int], None]:
        """The layout's world freshly built, the robot driven at a constant velocity."""
        world = World(self.layout(seed), self.dt)
        world.drive(0.8, 0.3)
        return world.step

    def render(self, width: int = 480, height: int = 270) -> np.ndarray:
        from evobt.envs.fetch.render import render_frame

        return render_frame(self, width, height)

    # -- state ----------------------------------------------------------------------------

    def _read_state(self) -> None:
        """Read the bodies once (after a control period, a reset or a move) and derive what
        the leaves and the bookkeeping ask for several times per period: which objects lie in
        the goal area and how far each is from the robot. The lists are updated in place."""
        self._routes: dict[tuple[float, float, float], tuple[Any, int]] = {}
        ox = self.ox
        oy = self.oy
        rx, ry = self.world.read_into(ox, oy)
        self.rx = rx
        self.ry = ry
        gx, gy = self.goal
        hypot = _hypot
        in_goal = self._in_goal
        dist = self._dist
        for i in range(len(ox)):
            x = ox[i]
            y = oy[i]
            in_goal[i] = hypot(x - gx, y - gy) <= GOAL_R
            dist[i] = hypot(x - rx, y - ry)

    def _observation(self) -> np.ndarray:
        cur = self._current()
        ox, oy = (self.ox[cur], self.oy[cur]) if cur >= 0 else (self.goal)
        v = self.world.robot.velocity
        return np.array(
            [
                self.rx,
                self.ry,
                v.x,
                v.y,
                ox,
                oy,
                *self.goal,
                self.battery / 100.0,
                1.0 if self.world.held >= 0 else 0.0,
            ],
            dtype=np.float64,
        )

    def _at_goal(self, i: int) -> bool:
        return self._in_goal[i]

    def _delivered(self) -> int:
        held = self.world.held
        n = 0
        for i, at in enumerate(self._in_goal):
            if at and i != held:
                n += 1
        return n

    def _current(self) -> int:
        """'The object': the held one, else the lowest-numbered task object not at the goal."""
        held = self.world.held
        if held >= 0:
            return held
        at = self._in_goal
        for i in self.main_objects:
            if not at[i]:
                return i
        return -1

    def _remaining_distance(self) -> float:
        """The distance (m) the ``required`` nearest objects still have to travel into the goal
        area (0 for one in it, held or not)."""
        g = self.goal
        ds = sorted(
            max(math.hypot(self.ox[i] - g[0], self.oy[i] - g[1]) - GOAL_R, 0.0)
            for i in range(self.n_objects)
        )
        return float(sum(ds[: self.scenario.required]))

    def _approach_distance(self) -> float:
        if self.world.held >= 0:
            return 0.0
        best = INF
        dist = self._dist
        for i, at in enumerate(self._in_goal):
            if not at:
                d = dist[i] - NEAR_OBJECT
                best = min(best, max(d, 0.0))
        return 0.0 if best == INF else best

    def _at_charger(self) -> bool:
        c = self.charger
        return math.hypot(self.rx - c[0], self.ry - c[1]) <= AT_CHARGER

    def _near(self, i: int) -> bool:
        if i < 0:
            return False
        if self.world.held == i:
            return True
        return self._dist[i] <= NEAR_OBJECT

    def _route(self, tx: float, ty: float, radius: float) -> tuple[Any, int]:
        """The distance field to (tx, ty) within ``radius`` and the cell the robot steers from
        (-1: no free path), memoised until the robot moves or the walls change (a condition
        and the action after it ask the same within one tick; both are pure functions of the
        grid, the target and the robot's position, so the memo changes no result)."""
        key = (tx, ty, radius)
        hit = self._routes.get(key)
        if hit is None:
            f = self.grid.field(tx, ty, radius)
            hit = (f, self.grid.robot_cell(f, self.rx, self.ry))
            self._routes[key] = hit
        return hit

    def _path(self, tx: float, ty: float, radius: float) -> bool:
        return self._route(tx, ty, radius)[1] >= 0

    # -- disturbances ---------------------------------------------------------------------

    def _event(self, kind: str) -> None:
        self.events.append((self.ticks, kind))
        if kind in ("slip", "knock"):
            self.world.release()

    def _disturb(self) -> None:
        w = self.world
        if self._slip_after >= 0 and w.held >= 0 and self.held_ticks >= self._slip_after:
            self._slip_after = -1
            self._event("slip")
        if self.ticks == self._knock_at:
            cur = self._current()
            if cur >= 0 and not self._at_goal(cur):
                self._event("knock")
                a = self._knock_dir
                w.objects[cur].velocity = (1.5 * math.cos(a), 1.5 * math.sin(a))
        if self.ticks == self._obstacle_at:
            self._appear_obstacle()

    def _appear_obstacle(self) -> None:
        """Drop a 0.9 m board across the straight line from 'the object' (or the robot) to the
        goal, where it keeps all free paths open; skipped when no such place exists."""
        cur = self._current()
        sx, sy = (self.ox[cur], self.oy[cur]) if cur >= 0 else (self.rx, self.ry)
        gx, gy = self.goal
        vertical = abs(gx - sx) >= abs(gy - sy)
        for t in (0.5, 0.35, 0.65, 0.25, 0.75):
            x, y = sx + (gx - sx) * t, sy + (gy - sy) * t
            box = Box(x, y, 0.08, 0.45) if vertical else Box(x, y, 0.45, 0.08)
            if box.distance(self.rx, self.ry) < ROBOT_R + 0.3:
                continue
            if any(
                box.distance(self.ox[i], self.oy[i]) < OBJECT_R + 0.3 for i in range(self.n_objects)
            ):
                continue
            if box.distance(gx, gy) < NEAR_GOAL + 0.2:
                continue
            walls = (*self.walls, box)
            grid = self._grids.get(walls)
            if grid is None:  # a pure function of the walls, so caching changes no result
                grid = Grid(WIDTH, HEIGHT, CELL, walls, INFLATE)
                if len(self._grids) >= 256:
                    self._grids.clear()
                self._grids[walls] = grid
            goal_f = grid.field(gx, gy, NEAR_GOAL - 0.05)
            rc = grid.robot_cell(goal_f, self.rx, self.ry)
            obj_ok = (
                cur < 0
                or grid.robot_cell(
                    grid.field(self.ox[cur], self.oy[cur], NEAR_OBJECT - 0.05), self.rx, self.ry
                )
                >= 0
            )
            if rc < 0 or not obj_ok:
                continue
            self.walls.append(box)
            self.grid = grid
            self._routes = {}  # the memo was of the old walls
            self.world.add_box(box)
            self.events.append((self.ticks, "obstacle"))
            return


__all__ = ["DEFAULT_WEIGHTS", "OPTIONS", "SCENARIOS", "FetchEnv", "HOLD_DIST"]
