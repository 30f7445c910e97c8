"""``PlatformerEnv``: the Mario-like platformer as a :class:`~evobt.envs.base.BTEnv`.

Options (constructor keywords, also a TOML ``[env]`` table):

=============== ============ ==================================================================
option          default      meaning
=============== ============ ==================================================================
difficulty      2            0..10: wider pits, taller obstacles, more and faster enemies
level_length    100          level width in tiles (30..1000)
time_limit      40.0         seconds of simulated time per episode
stall_time      3.0          end the episode after this many seconds without 1 tile of progress
field           5            receptive field size (odd, 3..9): ``field**2`` cells
predictive      false        add the predictive conditions ``jump_lands_safe``, ``enemy_near``
weights         see below    fitness weights, any subset of the keys of DEFAULT_WEIGHTS
level           None         a fixed level (ASCII map text or a Level) used for every seed
=============== ============ ==================================================================

Fitness follows the Mario AI benchmark's system of values: ``distance`` per tile (16, i.e. 1
per pixel of a 16-pixel tile), ``win`` 1024 for reaching the flag, ``time_left`` 8 per second
left at the flag, ``kills`` 42 per enemy killed, ``death`` 0 per death (make it negative to
punish dying).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any, ClassVar

import numpy as np
from evobt.bt.planning import ActionTemplate
from evobt.bt.status import Status
from evobt.bt.vocabulary import Vocabulary
from evobt.envs.base import BTEnv, LeafFn, StateAxis
from evobt.envs.platformer.level import (
    MAX_DIFFICULTY,
    MIN_DIFFICULTY,
    Level,
    PhysicsParams,
    generate_level,
)
from evobt.envs.platformer.sensors import Senses, TileGrid
from evobt.envs.platformer.world import LevelGeometry, World
from evobt.envs.stepping import Stepper

SUCCESS, FAILURE, RUNNING = Status.SUCCESS, Status.FAILURE, Status.RUNNING

DEFAULT_WEIGHTS: dict[str, float] = {
    "distance": 16.0,
    "win": 1024.0,
    "time_left": 8.0,
    "kills": 42.0,
    "death": 0.0,
}
OPTIONS = (
    "difficulty",
    "level_length",
    "time_limit",
    "stall_time",
    "field",
    "predictive",
    "weights",
    "level",
)
EXTRA_CONDITIONS = (
    "on_ground",
    "can_jump",
    "can_shoot",
    "pit_ahead",
    "enemy_ahead",
    "wall_ahead",
    "path_clear",
    "flag_reached",
)
#: conditions that predict instead of look: added with the option ``predictive = true``
PREDICTIVE_CONDITIONS = ("jump_lands_safe", "enemy_near")
ACTIONS = ("move_right", "move_left", "run_right", "jump", "jump_right", "shoot", "idle")
#: levels kept with their grid and geometry: a greedy run's working set (the training levels of
#: its climbs, 50 held-out and 200 validation levels) fits, so no level is generated twice
_LEVEL_CACHE_SIZE = 1024


def _check_number(name: str, value: Any, lo: float, hi: float, integer: bool) -> Any:
    ok_type = isinstance(value, int) if integer else isinstance(value, (int, float))
    if isinstance(value, bool) or not ok_type or not lo <= value <= hi:
        kind = "an integer" if integer else "a number"
        raise ValueError(f"option {name}={value!r}: must be {kind} in {lo}..{hi}")
    return int(value) if integer else float(value)


class PlatformerEnv(BTEnv):
    """A Mario-like platformer: run right to the flag, jump pits and pipes, stomp or shoot
    Goomba-like enemies. See the module docstring for the options."""

    name: ClassVar[str] = "platformer"
    success_metric: ClassVar[str] = "completed"
    errors: ClassVar[Mapping[str, str]] = {
        "split": "seed split {split!r}: must be 'train' or 'test'",
        "count": "number of seeds {n!r}: must be an integer in 0..{limit}",
        "options": "unknown platformer option(s) {names_bare}; allowed: {valid}",
        "weights_table": "option weights={weights!r}: must be a table of numbers",
        "weights_keys": "option weights: unknown key(s) {names_list}; allowed: {valid_sorted}",
        "weight_value": "option weights.{key}={value!r}: must be a finite number of size "
        "at most 1e9",
        "action_name": "action {action!r}: must be an index or one of {valid_list}",
        "action_index": "action index {action!r}: must be in 0..{last}",
    }
    physics_hz: ClassVar[float] = 60.0
    steps_per_tick: ClassVar[int] = 4

    def __init__(
        self,
        *,
        difficulty: int = 2,
        level_length: int = 100,
        time_limit: float = 40.0,
        stall_time: float = 3.0,
        field: int = 5,
        predictive: bool = False,
        weights: Mapping[str, float] | None = None,
        level: str | Level | None = None,
        **unknown: Any,
    ) -> None:
        self.check_options(unknown, OPTIONS)
        self.difficulty = _check_number(
            "difficulty", difficulty, MIN_DIFFICULTY, MAX_DIFFICULTY, True
        )
        self.level_length = _check_number("level_length", level_length, 30, 1000, True)
        self.time_limit = _check_number("time_limit", time_limit, 0.1, 3600.0, False)
        self.stall_time = _check_number("stall_time", stall_time, 0.1, 3600.0, False)
        self.field = _check_number("field", field, 3, 9, True)
        if self.field % 2 == 0:
            raise ValueError(f"option field={field!r}: must be odd (3, 5, 7 or 9)")
        if not isinstance(predictive, bool):
            raise ValueError(f"option predictive={predictive!r}: must be true or false")
        self.predictive = predictive
        self.weights = self.check_weights(weights, DEFAULT_WEIGHTS)
        if isinstance(level, str):
            try:
                level = Level.from_ascii(level)
            except ValueError as exc:
                raise ValueError(f"option level: {exc}") from None
        elif level is not None and not isinstance(level, Level):
            raise ValueError(f"option level={level!r}: must be an ASCII map or a Level")
        self.fixed_level: Level | None = level
        self.params = PhysicsParams()
        self.dt = 1.0 / self.physics_hz
        self._levels: dict[int, tuple[Level, TileGrid, LevelGeometry]] = {}
        self._pad = self.field // 2 + 3
        self._senses = Senses(self.field)
        self._ctl = [0.0, False, False]  # wanted speed, jump, shoot: for this control period
        self._leaves = self._make_leaves()
        self._vocab = Vocabulary(
            [f"obstacle_in_cell_{k}" for k in range(self.field**2)]
            + [f"enemy_in_cell_{k}" for k in range(self.field**2)]
            + list(EXTRA_CONDITIONS)
            + list(PREDICTIVE_CONDITIONS if predictive else ()),
            ACTIONS,
        )
        self.world: World | None = None
        self.seed: int | None = None
        self._stall_mark = 0.0
        self._stall_since = 0.0
        self._done = False
        self._truncated = False
        self.reset(seed=0)

    # -- levels ---------------------------------------------------------------------------

    def level_for(self, seed: int) -> Level:
        """The level episode ``seed`` is played on (generated, or the fixed level)."""
        return self._level_entry(seed)[0]

    def _level_entry(self, seed: int) -> tuple[Level, TileGrid, LevelGeometry]:
        got = self._levels.get(seed)
        if got is None:
            if self.fixed_level is not None:  # one level: one grid and geometry for every seed
                first = next(iter(self._levels.values()), None)
                got = first or (
                    self.fixed_level,
                    TileGrid(self.fixed_level, self._pad),
                    LevelGeometry.of(self.fixed_level),
                )
            else:
                level = generate_level(seed, self.difficulty, self.level_length, self.params)
                got = (level, TileGrid(level, self._pad), LevelGeometry.of(level))
            if len(self._levels) >= _LEVEL_CACHE_SIZE:
                self._levels.pop(next(iter(self._levels)))
            self._levels[seed] = got
        return got

    # -- vocabulary and leaves --------------------------------------------------------------

    def vocabulary(self) -> Vocabulary:
        return self._vocab

    def leaves(self) -> Mapping[str, LeafFn]:
        return self._leaves

    def _make_leaves(self) -> dict[str, LeafFn]:
        """Leaf name -> callable: the receptive field's cells, the conditions, the actions."""
        S = self._senses
        leaves: dict[str, LeafFn] = {}

        def obstacle(k: int) -> LeafFn:
            def f() -> bool:
                return S.cells[S.base + S.flat_offsets[k]] == 1

            return f

        def enemy(k: int) -> LeafFn:
            def f() -> bool:  # Senses.enemies(), its per-period cache read here
                cells = S.enemy_cells if S.enemy_stamp == S.stamp else S.enemies()
                return (S.base + S.flat_offsets[k]) in cells

            return f

        for k in range(self.field**2):
            leaves[f"obstacle_in_cell_{k}"] = obstacle(k)
        for k in range(self.field**2):
            leaves[f"enemy_in_cell_{k}"] = enemy(k)
        leaves.update(self._condition_leaves())
        leaves.update(self._action_leaves())
        return leaves

    def _condition_leaves(self) -> dict[str, LeafFn]:
        """The engineered conditions (beyond the receptive field)."""
        S = self._senses

        def on_ground() -> bool:
            return S.world.on_ground

        def can_jump() -> bool:  # on the ground with no solid tile right above the head
            return S.world.on_ground and S.cells[S.base + S.grid.stride] != 1

        def can_shoot() -> bool:
            return S.world.can_shoot()

        def path_clear() -> bool:
            return not (S.wall_ahead() or S.pit_ahead() or S.enemy_ahead())

        def flag_reached() -> bool:
            return S.world.completed

        predictive = (
            dict(jump_lands_safe=S.jump_lands_safe, enemy_near=S.enemy_near)
            if self.predictive
            else {}
        )
        return dict(
            **predictive,
            on_ground=on_ground,
            can_jump=can_jump,
            can_shoot=can_shoot,
            pit_ahead=S.pit_ahead,
            enemy_ahead=S.enemy_ahead,
            wall_ahead=S.wall_ahead,
            path_clear=path_clear,
            flag_reached=flag_reached,
        )

    def _action_leaves(self) -> dict[str, LeafFn]:
        """The actions: each sets this control period's controls."""
        S = self._senses
        ctl = self._ctl
        p = self.params
        walk, run = p.walk_speed, p.run_speed

        def move_right() -> Status:
            ctl[0] = walk
            return RUNNING

        def move_left() -> Status:
            ctl[0] = -walk
            return RUNNING

        def run_right() -> Status:
            ctl[0] = run
            return RUNNING

        def jump() -> Status:
            if S.world.on_ground:
                ctl[1] = True
                return SUCCESS
            return FAILURE

        def jump_right() -> Status:
            # at least walking speed; a run in progress keeps its speed
            vx = S.world.velocity_x()
            target = walk if vx < walk else (run if vx > run else vx)
            if ctl[0] < target:
                ctl[0] = target
            if S.world.on_ground:
                ctl[1] = True
                return SUCCESS
            return RUNNING

        def shoot() -> Status:
            if S.world.can_shoot():
                ctl[2] = True
                return SUCCESS
            return FAILURE

        def idle() -> Status:
            ctl[0] = 0.0
            ctl[1] = False
            return SUCCESS

        return dict(
            move_right=move_right,
            move_left=move_left,
            run_right=run_right,
            jump=jump,
            jump_right=jump_right,
            shoot=shoot,
            idle=idle,
        )

    def action_models(self) -> list[ActionTemplate]:
        """Simple models for backward chaining towards ``flag_reached``: running right gets
        there while the path is clear; a jump to the right or a fireball clears the path."""
        return [
            ActionTemplate("run_right", pre=("path_clear",), post=("flag_reached",)),
            ActionTemplate(
                "jump_right", pre=("can_jump",), post=("path_clear",), breaks=("on_ground",)
            ),
            ActionTemplate("shoot", pre=("can_shoot", "enemy_ahead"), post=("path_clear",)),
        ]

    def goals(self) -> list[str]:
        return ["flag_reached"]

    # -- episodes ---------------------------------------------------------------------------

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[Any, dict[str, Any]]:
        """Rebuild the world for level ``seed`` (default 0). ``options`` is not used (the
        constructor takes the options); passing any raises ValueError."""
        if options:
            raise ValueError(
                f"reset options {sorted(options)} are not supported: pass options to the "
                "PlatformerEnv constructor"
            )
        seed = 0 if seed is None else seed
        if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)):
            raise ValueError(f"seed {seed!r}: must be an integer")
        seed = int(seed)
        level, grid, geometry = self._level_entry(seed)
        self.seed = seed
        self.world = World(level, self.params, self.dt, self.steps_per_tick, geometry=geometry)
        self._senses.attach(self.world, grid)
        self._ctl[0], self._ctl[1], self._ctl[2] = 0.0, False, False
        self._stall_mark = self.world.max_x
        self._stall_since = 0.0
        self._done = False
        self._truncated = False
        return self._observation(), {"seed": seed, "level_width": level.width}

    def advance(self) -> bool:
        """Simulate one control period with the controls the leaves set, then clear them.
        Returns True when the episode ended (flag, death, time limit or no progress)."""
        if self._done:
            return True
        ctl = self._ctl
        w = self.world
        w.tick(ctl[0], ctl[1], ctl[2])
        ctl[0], ctl[1], ctl[2] = 0.0, False, False
        self._senses.update()
        if w.max_x >= self._stall_mark + 1.0:
            self._stall_mark = w.max_x
            self._stall_since = w.time
        if w.dead or w.completed:
            self._done = True
        elif w.time >= self.time_limit - 1e-9 or w.time - self._stall_since >= self.stall_time:
            self._done = True
            self._truncated = True
        return self._done

    def snapshot(self) -> tuple:
        """The episode's state between two ticks as a plain value, for look-ahead search:
        :meth:`restore` puts it back into this env or another one with the same options."""
        return (self.seed, self.world.snapshot(), self._stall_mark, self._stall_since, self._done)

    def restore(self, snap: tuple) -> None:
        """Continue from a :meth:`snapshot` (see :meth:`World.snapshot` for its exactness)."""
        seed, world, self._stall_mark, self._stall_since, self._done = snap
        if self.seed != seed or self.world is None:
            self.reset(seed=seed)
        self.world.restore(world)
        self._senses.update()
        self._ctl[0], self._ctl[1], self._ctl[2] = 0.0, False, False
        self._truncated = False

    def step(self, action: int | str) -> tuple[Any, float, bool, bool, dict[str, Any]]:
        """gymnasium step: ``action`` (index into or name from ``vocabulary().actions``) for
        one control period. Reward is the change of the fitness; terminated at the flag or a
        death, truncated at the time limit or for lack of progress."""
        name = self.action_name(action)
        before = self.fitness(self.metrics())
        self._leaves[name]()
        done = self.advance()
        m = self.metrics()
        reward = self.fitness(m) - before
        truncated = done and self._truncated
        return self._observation(), reward, done and not truncated, truncated, m

    def _observation(self) -> np.ndarray:
        return np.asarray(self._senses.observation(), dtype=np.float32)

    def metrics(self) -> dict[str, float]:
        """distance (tiles, furthest x reached past the start), completed (0/1), time_left
        (s, only when completed), kills, deaths (0/1), physics_steps, ticks, stomps,
        fire_kills, sim_time (s)."""
        w = self.world
        distance = (w.flag_x if w.completed else w.max_x) - w.start_x
        return {
            "distance": float(max(0.0, distance)),
            "completed": 1.0 if w.completed else 0.0,
            "time_left": float(max(0.0, self.time_limit - w.time)) if w.completed else 0.0,
            "kills": float(w.kills),
            "deaths": 1.0 if w.dead else 0.0,
            "physics_steps": float(w.physics_steps),
            "ticks": float(w.ticks),
            "stomps": float(w.stomps),
            "fire_kills": float(w.fire_kills),
            "sim_time": float(w.time),
        }

    def fitness(self, metrics: Mapping[str, float]) -> float:
        """Mario AI benchmark values: w.distance * distance + w.win * completed
        + w.time_left * time_left + w.kills * kills + w.death * deaths."""
        w = self.weights
        return (
            w["distance"] * metrics["distance"]
            + w["win"] * metrics["completed"]
            + w["time_left"] * metrics["time_left"]
            + w["kills"] * metrics["kills"]
            + w["death"] * metrics["deaths"]
        )

    def state_axes(self) -> dict[str, StateAxis]:
        """The start offset along the level and the running speed at the start
        (envs/platformer/axes.py)."""
        from evobt.envs.platformer.axes import platformer_axes

        return platformer_axes(self)

    def restart_progress(self) -> None:
        """Count progress (and stalling) from where the player is now: after it was moved."""
        self._stall_mark = self.world.max_x
        self._stall_since = self.world.time
        self._senses.update()

    def physics_stepper(self) -> Stepper | None:
        return None if self.world is None else self.world.stepper

    def bare_physics(self, seed: int) -> Callable[[int], None]:
        """The level's world freshly built, the player standing at the start."""
        level, _, geometry = self._level_entry(seed)
        world = World(level, self.params, self.dt, self.steps_per_tick, geometry=geometry)
        return world.stepper.run

    def render(self, width: int = 480, height: int = 270) -> np.ndarray:
        """Headless RGB frame (camera on the player); see :mod:`.render`."""
        from evobt.envs.platformer.render import render_frame

        return render_frame(self.world, width, height)
