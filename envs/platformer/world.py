"""The platformer's physics: a pymunk 7 space built from a :class:`Level`, stepped one control
period at a time.

Design choices (they matter for speed and exactness):

* The solver mode is set to ``pymunk.SolverMode.BASELINE`` explicitly and the step is fixed.
* Nothing in Python runs per physics step in the common case: controls are applied once per
  control period as bounded velocity *impulses* (never by overwriting the velocity every
  step, which tunnels through walls), then the physics steps ``steps_per_tick`` times
  (Chipmunk's C step, :class:`~evobt.envs.stepping.Stepper`).
  Python callbacks fire only when a player/enemy contact *begins* (a stomp or a death).
* Every shape is frictionless; walking speeds come from the impulses, so the player never
  sticks to walls in the air and enemies keep their speed.
* Static geometry is the tile map merged into rectangles (maximal horizontal runs, merged
  vertically), so a 100-tile level has a few dozen static shapes.
* Fireballs are not pymunk bodies: they fly straight and are swept against the tile map and
  the enemy boxes once per control period (exact for straight flight, and cheap).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import pymunk
from evobt.envs.platformer.level import Level, PhysicsParams
from evobt.envs.stepping import Stepper

try:  # pymunk's C functions: the per-period reads and writes without Vec2d objects
    from pymunk._chipmunk_cffi import ffi as _ffi
    from pymunk._chipmunk_cffi import lib as _cp

    _GET_POSITION = _cp.cpBodyGetPosition
    _SET_POSITION = _cp.cpBodySetPosition
    _GET_VELOCITY = _cp.cpBodyGetVelocity
    _SET_VELOCITY = _cp.cpBodySetVelocity
    _SET_FRICTION = _cp.cpShapeSetFriction
    _SET_COLLISION_TYPE = _cp.cpShapeSetCollisionType
    _APPLY_IMPULSE = _cp.cpBodyApplyImpulseAtLocalPoint
    _EACH_ARBITER = _cp.cpBodyEachArbiter
    _GET_NORMAL = _cp.cpArbiterGetNormal

    _FROM_HANDLE = _ffi.from_handle

    @_ffi.callback("void(cpBody *, cpArbiter *, void *)")
    def _touch_c(body: object, arbiter: object, data: object) -> None:
        """:meth:`World._contact` called from C (one contact of the player), written out."""
        n = _GET_NORMAL(arbiter)
        w = _FROM_HANDLE(data)
        if n.y < -0.7:
            w.on_ground = True
        else:
            nx = n.x
            if nx > 0.7:
                w.wall_right = True
            elif nx < -0.7:
                w.wall_left = True

    FAST = True
except Exception:  # pragma: no cover - another pymunk layout, or no C callbacks here
    FAST = False

PLAYER_TYPE = 1
ENEMY_TYPE = 2
FALL_LIMIT = -1.0  #: the player dies when its centre falls below this height (tiles)
SPAWN_AHEAD = 14.0  #: enemies wake when the player is this close (tiles), like "on screen"
ENEMY_FALL_LIMIT = -3.0


class Enemy:
    """A live Goomba-like enemy: its body, speed (tiles/s) and current direction."""

    __slots__ = ("body", "shape", "speed", "direction", "alive", "x", "y", "uid", "ptr")

    def __init__(self, body: pymunk.Body, shape: pymunk.Shape, speed: float, direction: int):
        self.body = body
        self.ptr = body._body if FAST else None  #: the C body (see FAST)
        self.shape = shape
        self.speed = speed
        self.direction = direction
        self.alive = True
        if FAST:
            pos = _GET_POSITION(self.ptr)
            self.x, self.y = pos.x, pos.y
        else:  # the plain pymunk path
            self.x, self.y = body.position
        self.uid = -1  #: spawn order in the episode (snapshots name enemies by it)


@dataclass(frozen=True)
class LevelGeometry:
    """What a World builds from its level's tiles, computed once per level (the env keeps it
    with the level): ``solid``, the tiles as flat bytes, row 0 (the bottom) first, 1 where
    :meth:`Level.is_solid`; ``rects``, the solid tiles merged (:func:`merge_rectangles`)."""

    solid: bytes
    rects: tuple[tuple[int, int, int, int], ...]

    @classmethod
    def of(cls, level: Level) -> LevelGeometry:
        """The geometry of ``level``'s tiles."""
        solid = bytes(
            1 if level.is_solid(col, row) else 0
            for row in range(level.height)
            for col in range(level.width)
        )
        return cls(solid, tuple(merge_rectangles(level)))


def merge_rectangles(level: Level) -> list[tuple[int, int, int, int]]:
    """Solid tiles as rectangles ``(x0, y0, x1, y1)`` in tiles (exclusive ends): maximal
    horizontal runs per row, stacked runs with the same extent merged vertically."""
    open_rects: dict[tuple[int, int], list[int]] = {}
    done: list[tuple[int, int, int, int]] = []
    for row in range(level.height):
        text = level.rows[level.height - 1 - row]
        runs = []
        col = 0
        w = len(text)
        while col < w:
            if text[col] != ".":
                start = col
                while col < w and text[col] != ".":
                    col += 1
                runs.append((start, col))
            else:
                col += 1
        still: dict[tuple[int, int], list[int]] = {}
        for run in runs:
            rect = open_rects.pop(run, None)
            if rect is None:
                rect = [run[0], row, run[1], row + 1]
            else:
                rect[3] = row + 1
            still[run] = rect
        done.extend(tuple(r) for r in open_rects.values())  # type: ignore[misc]
        open_rects = still
    done.extend(tuple(r) for r in open_rects.values())  # type: ignore[misc]
    done.sort(key=lambda r: (r[1], r[0]))
    return done


class World:
    """One episode's physical state. Build a new World to reset (bit-identical replays).

    Args:
        level: the level to build.
        params: physical constants.
        dt: the fixed physics step (s).
        steps_per_tick: physics steps per control period.
        iterations: solver iterations per step.
        geometry: ``LevelGeometry.of(level)``, when the caller keeps it (computed otherwise).
    """

    def __init__(
        self,
        level: Level,
        params: PhysicsParams,
        dt: float,
        steps_per_tick: int,
        iterations: int = 6,
        geometry: LevelGeometry | None = None,
    ) -> None:
        self.level = level
        if geometry is None:
            geometry = LevelGeometry.of(level)
        elif len(geometry.solid) != level.width * level.height:
            raise ValueError(
                f"geometry of {len(geometry.solid)} tiles given for a level of "
                f"{level.width} x {level.height}: pass LevelGeometry.of(level)"
            )
        self._solid = geometry.solid  # is_solid(col, row) = _solid[row * width + col]
        self.p = params
        self.dt = dt
        self.steps_per_tick = steps_per_tick
        self.tick_dt = dt * steps_per_tick
        # the most speed change one period allows, on the ground and in the air
        self._ground_dv = params.ground_accel * self.tick_dt
        self._air_dv = params.air_accel * self.tick_dt
        space = pymunk.Space()
        space.solver_mode = pymunk.SolverMode.BASELINE
        space.iterations = iterations
        space.gravity = (0.0, -params.gravity)
        space.collision_slop = 0.01
        self.space = space
        self.stepper = Stepper(space, dt)  #: the physics steps (benchmarks time them)

        static = space.static_body
        shapes = []
        for x0, y0, x1, y1 in geometry.rects:
            box = pymunk.Poly(static, [(x0, y0), (x1, y0), (x1, y1), (x0, y1)])
            if FAST:  # pymunk's friction setter is this C call
                _SET_FRICTION(box._shape, 0.0)
            else:  # the plain pymunk path
                box.friction = 0.0
            shapes.append(box)
        wall = pymunk.Segment(static, (0.0, -5.0), (0.0, level.height + 20.0), 0.0)
        wall.friction = 0.0
        shapes.append(wall)
        space.add(*shapes)

        pw, ph = params.player_width, params.player_height
        r = 0.05
        body = pymunk.Body(1.0, math.inf)
        sc, sr = level.start
        body.position = (sc + 0.5, sr + ph / 2 + 0.001)
        shape = pymunk.Poly.create_box(body, (pw - 2 * r, ph - 2 * r), radius=r)
        shape.friction = 0.0
        shape.collision_type = PLAYER_TYPE
        space.add(body, shape)
        self.player = body
        self.player_shape = shape
        self._pptr = body._body if FAST else None  # the player's C body (see FAST)
        self._handle = _ffi.new_handle(self) if FAST else None  # for the contact callback

        self.pending = list(level.enemies)  # sorted by column (Level.from_ascii/generator)
        self.pending.sort(key=lambda e: (e.col, e.row))
        self.enemies: list[Enemy] = []
        self._enemy_of: dict[pymunk.Shape, Enemy] = {}
        self.fireballs: list[list[float]] = []  # [x, y, direction, distance flown]
        self.facing = 1
        self.shoot_ready_at = 0.0

        self.time = 0.0
        self.physics_steps = 0
        self.ticks = 0
        self.dead = False
        self.fell = False
        self.completed = False
        self.kills = 0
        self.stomps = 0
        self.fire_kills = 0
        self.on_ground = False
        self.wall_left = False
        self.wall_right = False
        self.px, self.py = body.position
        self.start_x = self.px
        self.max_x = self.start_x
        self.flag_x = float(level.flag_col)
        self._stomped: list[Enemy] = []
        self._spawned = 0
        self._spare: dict[int, Enemy] = {}  # removed enemies, by uid, for restore()
        space.on_collision(PLAYER_TYPE, ENEMY_TYPE, begin=self._player_meets_enemy)
        self._spawn_enemies()
        # no contacts exist before the first step: the start cell stands on a tile or not
        self.on_ground = level.is_solid(sc, sr - 1)

    # -- contact callbacks ------------------------------------------------------------

    def _player_meets_enemy(self, arbiter: pymunk.Arbiter, space: pymunk.Space, data: object):
        # Player and enemy never push each other; the contact is a stomp or a death.
        arbiter.process_collision = False
        enemy = self._enemy_of.get(arbiter.shapes[1])
        if enemy is None or not enemy.alive or self.dead:
            return
        pb = self.player
        feet = pb.position.y - 0.5 * self.p.player_height
        if feet > enemy.body.position.y and pb.velocity.y - enemy.body.velocity.y < 0.5:
            enemy.alive = False
            self._stomped.append(enemy)
            self.kills += 1
            self.stomps += 1
            bounce = math.sqrt(2.0 * self.p.gravity * self.p.stomp_bounce_height)
            pb.velocity = (pb.velocity.x, bounce)
        else:
            self.dead = True

    # -- enemies ----------------------------------------------------------------------

    def _spawn_enemies(self) -> None:
        horizon = self.px + SPAWN_AHEAD
        pending = self.pending
        es = self.p.enemy_size
        while pending and pending[0].col < horizon:
            spec = pending.pop(0)
            body = pymunk.Body(1.0, math.inf)
            position = (spec.col + 0.5, spec.row + es / 2 + 0.001)
            velocity = (spec.direction * spec.speed, 0.0)
            if FAST:  # pymunk's property setters are these C calls (and an assert)
                _SET_POSITION(body._body, position)
                shape = pymunk.Poly.create_box(body, (es - 0.1, es - 0.1), radius=0.05)
                _SET_FRICTION(shape._shape, 0.0)
                _SET_COLLISION_TYPE(shape._shape, ENEMY_TYPE)
                _SET_VELOCITY(body._body, velocity)
            else:  # the plain pymunk path
                body.position = position
                shape = pymunk.Poly.create_box(body, (es - 0.1, es - 0.1), radius=0.05)
                shape.friction = 0.0
                shape.collision_type = ENEMY_TYPE
                body.velocity = velocity
            self.space.add(body, shape)
            enemy = Enemy(body, shape, spec.speed, spec.direction)
            enemy.uid = self._spawned
            self._spawned += 1
            self.enemies.append(enemy)
            self._enemy_of[shape] = enemy

    def _remove_enemy(self, enemy: Enemy) -> None:
        enemy.alive = False
        self.space.remove(enemy.body, enemy.shape)
        del self._enemy_of[enemy.shape]
        self.enemies.remove(enemy)
        self._spare[enemy.uid] = enemy

    # -- the control period -----------------------------------------------------------

    def velocity_x(self) -> float:
        """The player's horizontal speed now (tiles/s), bit-identical to
        ``player.velocity.x``."""
        if FAST:
            return _GET_VELOCITY(self._pptr).x
        return self.player.velocity.x  # the plain pymunk path

    def can_shoot(self) -> bool:
        return self.time >= self.shoot_ready_at and len(self.fireballs) < self.p.max_fireballs

    def tick(self, move: float, jump: bool, shoot: bool) -> None:
        """Simulate one control period: wanted horizontal speed ``move`` (tiles/s, signed;
        0 = no input), ``jump`` (take off if on the ground), ``shoot`` (fire if allowed).

        Python works once per period, around the ``steps_per_tick`` physics steps: the
        player's velocity is read once before them, its position and contacts once after.
        The common case (no stomp, no fireball, no spawn due) is written out here; the rest
        is :meth:`_after_steps` and :meth:`_after_move`, which the plain pymunk path calls."""
        if not FAST:  # the plain pymunk path
            return self._tick_slow(move, jump, shoot)
        ptr = self._pptr
        v = _GET_VELOCITY(ptr)
        dvx, dvy = self._controls(move, jump, shoot, v.x, v.y)
        if dvx != 0.0 or dvy != 0.0:
            _APPLY_IMPULSE(ptr, (dvx, dvy), (0, 0))  # mass 1: impulse = velocity change
        self.stepper.run(self.steps_per_tick)
        t = self.tick_dt
        self.physics_steps += self.steps_per_tick
        self.time += t
        self.ticks += 1
        self._after_steps(t)
        pos = _GET_POSITION(ptr)
        x = pos.x
        y = pos.y
        self.px = x
        self.py = y
        self._after_move(x, y, t)
        self.on_ground = self.wall_left = self.wall_right = False
        _EACH_ARBITER(ptr, _touch_c, self._handle)

    def _after_steps(self, t: float) -> None:
        """Stomped enemies out, the others walked (after a period's steps)."""
        if self._stomped:
            for e in self._stomped:
                self._remove_enemy(e)
            self._stomped.clear()
        if self.enemies:
            self._walk_enemies(t)

    def _after_move(self, x: float, y: float, t: float) -> None:
        """Fireballs, progress, falls, the flag and spawns, with the player at (x, y)."""
        if self.fireballs:
            self._move_fireballs(t)
        if x > self.max_x:
            self.max_x = x
        if y < FALL_LIMIT:
            self.dead = True
            self.fell = True
        if x >= self.flag_x and not self.dead:
            self.completed = True
        pending = self.pending
        if pending and pending[0].col < x + SPAWN_AHEAD:
            self._spawn_enemies()

    def _controls(
        self, move: float, jump: bool, shoot: bool, vx: float, vy: float
    ) -> tuple[float, float]:
        """The period's inputs at velocity (vx, vy): sets facing, takes off, fires; returns
        the velocity change to apply (the impulse, mass 1)."""
        if move > 0.0:
            self.facing = 1
            if self.wall_right:
                move = 0.0  # pressing into a wall it touches: no push (keeps penetration at 0)
        elif move < 0.0:
            self.facing = -1
            if self.wall_left:
                move = 0.0
        dvx = 0.0
        on_ground = self.on_ground
        if move != 0.0 or on_ground:
            limit = self._ground_dv if on_ground else self._air_dv
            dvx = move - vx
            if dvx > limit:
                dvx = limit
            elif dvx < -limit:
                dvx = -limit
        dvy = 0.0
        if jump and on_ground:
            dvy = self.p.jump_speed - vy
            self.on_ground = False
        if shoot and self.can_shoot():
            p = self.p
            self.fireballs.append([self.px + 0.5 * self.facing, self.py, float(self.facing), 0.0])
            self.shoot_ready_at = self.time + p.fireball_cooldown
        return dvx, dvy

    def _tick_slow(self, move: float, jump: bool, shoot: bool) -> None:
        """:meth:`tick` through pymunk's Python objects (when its C layer is not reachable)."""
        pb = self.player
        vx, vy = pb.velocity
        dvx, dvy = self._controls(move, jump, shoot, vx, vy)
        if dvx != 0.0 or dvy != 0.0:
            pb.apply_impulse_at_local_point((dvx, dvy))
        t = self.tick_dt
        self.stepper.run(self.steps_per_tick)
        self.physics_steps += self.steps_per_tick
        self.time += t
        self.ticks += 1
        self._after_steps(t)
        x, y = pb.position
        self.px, self.py = x, y
        self._after_move(x, y, t)
        self.on_ground = self.wall_left = self.wall_right = False
        pb.each_arbiter(self._touch)

    def _walk_enemies(self, t: float) -> None:
        """After a period: cache positions, turn enemies that were blocked (moved less than
        half their way), restore the speed of any that were slowed, drop fallen ones."""
        if not FAST:  # the plain pymunk path
            return self._walk_enemies_slow(t)
        fallen = None
        get = _GET_POSITION
        for e in self.enemies:
            pos = get(e.ptr)
            x = pos.x
            y = pos.y
            moved = (x - e.x) * e.direction
            e.x = x
            e.y = y
            if y < ENEMY_FALL_LIMIT:
                if fallen is None:
                    fallen = []
                fallen.append(e)
                continue
            way = e.speed * t
            if moved < 0.5 * way:
                e.direction = -e.direction  # blocked by a wall or another enemy: turn
                _SET_VELOCITY(e.ptr, (e.direction * e.speed, _GET_VELOCITY(e.ptr).y))
            elif abs(moved - way) > 1e-6 * way:
                _SET_VELOCITY(e.ptr, (e.direction * e.speed, _GET_VELOCITY(e.ptr).y))
        if fallen is not None:
            for e in fallen:
                self._remove_enemy(e)

    def _walk_enemies_slow(self, t: float) -> None:
        """:meth:`_walk_enemies` through pymunk's Python objects."""
        fallen = []
        for e in self.enemies:
            x, y = e.body.position
            moved = (x - e.x) * e.direction
            e.x, e.y = x, y
            if y < ENEMY_FALL_LIMIT:
                fallen.append(e)
                continue
            way = e.speed * t
            if moved < 0.5 * way:
                e.direction = -e.direction  # blocked by a wall or another enemy: turn
                self._set_speed(e)
            elif abs(moved - way) > 1e-6 * way:
                self._set_speed(e)
        for e in fallen:
            self._remove_enemy(e)

    @staticmethod
    def _set_speed(e: Enemy) -> None:
        """Enemy ``e`` walks at its speed in its direction (its vertical velocity kept)."""
        if FAST:
            _SET_VELOCITY(e.ptr, (e.direction * e.speed, _GET_VELOCITY(e.ptr).y))
        else:  # the plain pymunk path
            e.body.velocity = (e.direction * e.speed, e.body.velocity.y)

    def _touch(self, arbiter: pymunk.Arbiter) -> None:
        """One contact of the player (the normal points from the player to what it touches):
        ground below, walls left and right."""
        nx, ny = arbiter.normal
        self._contact(nx, ny)

    def _contact(self, nx: float, ny: float) -> None:
        """A contact of the player whose normal (from the player) is (nx, ny)."""
        if ny < -0.7:
            self.on_ground = True
        elif nx > 0.7:
            self.wall_right = True
        elif nx < -0.7:
            self.wall_left = True

    def _move_fireballs(self, t: float) -> None:
        """Sweep each fireball over this period's flight: it stops at the first solid tile or
        kills the first enemy whose box it crosses."""
        p = self.p
        speed = p.fireball_speed
        solid = self._solid
        width = self.level.width
        height = len(self.level.rows)
        reach = 0.5 * p.enemy_size + 0.25
        floor = math.floor
        keep = []
        for fb in self.fireballs:
            x, y, d, flown = fb
            nx = x + d * speed * t
            lo, hi = (x, nx) if d > 0 else (nx, x)
            row = floor(y)
            wall_at = None
            if 0 <= row < height:  # outside the map no tile is solid (Level.is_solid)
                base = row * width
                for col in range(max(floor(lo), 0), min(floor(hi) + 1, width)):
                    if solid[base + col]:
                        edge = float(col) if d > 0 else col + 1.0
                        if lo - 1e-9 <= edge <= hi + 1e-9 or floor(x) == col:
                            wall_at = (
                                edge
                                if wall_at is None
                                else (min(wall_at, edge) if d > 0 else max(wall_at, edge))
                            )
            if wall_at is not None:
                lo, hi = (x, wall_at) if d > 0 else (wall_at, x)
            victim = None
            best = math.inf
            for e in self.enemies:
                if not e.alive:
                    continue
                ex, ey = e.x, e.y
                if abs(ey - y) <= reach and lo - reach <= ex <= hi + reach:
                    dist = (ex - x) * d
                    if dist < best:
                        best, victim = dist, e
            if victim is not None:
                self.kills += 1
                self.fire_kills += 1
                self._remove_enemy(victim)
                continue
            flown += nx - x if d > 0 else x - nx
            if wall_at is None and flown < p.fireball_range:
                keep.append([nx, y, d, flown])
        self.fireballs = keep

    # -- snapshots (look-ahead search) ------------------------------------------------

    _SCALARS = (
        "facing",
        "shoot_ready_at",
        "time",
        "physics_steps",
        "ticks",
        "dead",
        "fell",
        "completed",
        "kills",
        "stomps",
        "fire_kills",
        "on_ground",
        "wall_left",
        "wall_right",
        "px",
        "py",
        "max_x",
    )

    def snapshot(self) -> tuple:
        """The episode's state between two control periods as a plain value (the static
        geometry is the level's). :meth:`restore` puts it back into a World of the same level.
        A restored world continues almost, not bit-, identically: pymunk's contact cache
        (warm starting) is not part of the state."""
        pb = self.player
        enemies = tuple(
            (e.uid, *e.body.position, *e.body.velocity, e.speed, e.direction, e.x, e.y)
            for e in self.enemies
        )
        return (
            (*pb.position, *pb.velocity),
            enemies,
            tuple(self.pending),
            tuple(tuple(f) for f in self.fireballs),
            tuple(getattr(self, k) for k in self._SCALARS),
            self._spawned,
        )

    def restore(self, snap: tuple) -> None:
        """Put the state of :meth:`snapshot` (taken from a World of the same level) back.
        Enemy bodies are reused by spawn order, so a restore costs a few microseconds."""
        player, enemies, pending, fireballs, scalars, spawned = snap
        space = self.space
        live = {e.uid: e for e in self.enemies}
        wanted = {spec[0] for spec in enemies}
        for uid, e in live.items():
            if uid not in wanted:
                space.remove(e.body, e.shape)
                del self._enemy_of[e.shape]
                self._spare[uid] = e
        self.enemies = []
        self._stomped = []
        for uid, x, y, vx, vy, speed, direction, ex, ey in enemies:
            enemy = live.get(uid)
            if enemy is None:
                enemy = self._spare.pop(uid, None)
                if enemy is None:
                    enemy = self._new_enemy_body(speed, direction)
                    enemy.uid = uid
                space.add(enemy.body, enemy.shape)
                self._enemy_of[enemy.shape] = enemy
            body = enemy.body
            body.position = (x, y)
            body.velocity = (vx, vy)
            enemy.speed, enemy.direction, enemy.x, enemy.y = speed, direction, ex, ey
            enemy.alive = True
            self.enemies.append(enemy)
        pb = self.player
        space.remove(pb, self.player_shape)  # drops the player's cached contacts
        pb.position = player[:2]
        pb.velocity = player[2:]
        space.add(pb, self.player_shape)
        self.pending = list(pending)
        self.fireballs = [list(f) for f in fireballs]
        self._spawned = spawned
        for k, v in zip(self._SCALARS, scalars, strict=True):
            setattr(self, k, v)

    def _new_enemy_body(self, speed: float, direction: int) -> Enemy:
        es = self.p.enemy_size
        body = pymunk.Body(1.0, math.inf)
        shape = pymunk.Poly.create_box(body, (es - 0.1, es - 0.1), radius=0.05)
        shape.friction = 0.0
        shape.collision_type = ENEMY_TYPE
        return Enemy(body, shape, speed, direction)
