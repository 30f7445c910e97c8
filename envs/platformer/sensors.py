"""What a tree sees: the receptive field around the player, computed from the tile map and the
enemy positions with integer arithmetic (no physics queries).

Cell numbering for the default 5 x 5 field (``P`` is the player's cell, 12)::

     0  1  2  3  4        row +2 (two tiles above the player)
     5  6  7  8  9        row +1
    10 11  P 13 14        the player's row (12 is the player's own cell)
    15 16 17 18 19        row -1 (the tiles the player stands on)
    20 21 22 23 24        row -2

    col -2 -1  0 +1 +2    (right is the direction of the flag)

Cell ``K`` is row ``K // N`` (top first) and column ``K % N`` (left first) of the ``N x N``
field, ``N`` odd. The player's cell is the tile holding the centre of its body. Outside the map,
cells left of column 0 are solid (the level's left wall), all others empty.
"""

from __future__ import annotations

import math

from evobt.envs.platformer.level import Level
from evobt.envs.platformer.world import FALL_LIMIT, World

_floor = math.floor

NEAR_AHEAD = 2.5  #: tiles ahead within which ``enemy_near`` sees an enemy
NEAR_HEIGHT = 1.0  #: tiles of height difference ``enemy_near`` accepts
MAX_FLIGHT = 2.5  #: s of flight :meth:`Senses.jump_lands_safe` predicts at most
LANDING_MARGIN = 0.3  #: s after landing during which no enemy may meet the player
FOE_RANGE = 12.0  #: tiles: enemies further away cannot reach the jump's path in time
SKIN = 0.05  #: tiles a box may overlap a tile's edge without touching it
JUMP_MEMO_SIZE = 100_000  #: predictions remembered (by their inputs) before the memo restarts


def cell_offsets(field: int) -> list[tuple[int, int]]:
    """``(d_col, d_row)`` of cell K relative to the player's cell, for K = 0 .. field^2 - 1
    (d_row positive upwards)."""
    if field < 3 or field % 2 == 0:
        raise ValueError(f"field {field!r}: the receptive field must be an odd size >= 3")
    half = field // 2
    return [(j - half, half - i) for i in range(field) for j in range(field)]


class TileGrid:
    """The level's solid tiles as a padded flat ``bytes`` (1 = solid), for O(1) lookups.

    Flat index of tile ``(col, row)`` is ``(row + pad) * stride + (col + pad)``.
    """

    __slots__ = ("pad", "stride", "rows", "cells", "min_solid_row", "width", "height")

    def __init__(self, level: Level, pad: int) -> None:
        self.pad = pad
        self.width, self.height = level.width, level.height
        self.stride = level.width + 2 * pad
        self.rows = level.height + 2 * pad
        buf = bytearray(self.stride * self.rows)
        for row in range(-pad, level.height + pad):
            base = (row + pad) * self.stride
            for col in range(-pad, level.width + pad):
                if col < 0 or level.is_solid(col, row):
                    buf[base + col + pad] = 1
        self.cells = bytes(buf)
        # lowest solid row per column (padded columns); a large number where there is none
        low = []
        for col in range(-pad, level.width + pad):
            r = next((r for r in range(level.height) if col < 0 or level.is_solid(col, r)), 10**6)
            low.append(r)
        self.min_solid_row = tuple(low)

    def index(self, col: int, row: int) -> int:
        """Flat index of ``(col, row)``, clamped into the padded area."""
        p = self.pad
        col = min(max(col, 1 - p), self.width + p - 2)
        row = min(max(row, 1 - p), self.height + p - 2)
        return (row + p) * self.stride + col + p


class Senses:
    """Per-tick view of a :class:`World` that the condition leaves read.

    ``update()`` (after every control period) caches the player's cell; enemy cells are
    computed on the first enemy query of a period.
    """

    __slots__ = (
        "world",
        "grid",
        "cells",
        "clamp",
        "field",
        "offsets",
        "flat_offsets",
        "base",
        "col",
        "row",
        "enemy_cells",
        "enemy_stamp",
        "stamp",
        "jump_stamp",
        "jump_answer",
        "jump_memo",
    )

    def __init__(self, field: int) -> None:
        self.field = field
        self.offsets = cell_offsets(field)
        self.world: World | None = None
        self.grid: TileGrid | None = None
        self.cells = b""  #: the grid's cells (the leaves read them every tick)
        self.clamp = (0, 0, 0, 0, 0)  #: TileGrid.index's bounds, the stride, the pad's offset
        self.flat_offsets: tuple[int, ...] = ()
        self.base = 0
        self.col = 0
        self.row = 0
        self.enemy_cells: frozenset[int] = frozenset()
        self.enemy_stamp = -1
        self.stamp = 0
        self.jump_stamp = -1
        self.jump_answer = False
        #: answers of :meth:`_predict_jump` by everything it reads that can change: the grid,
        #: the player's position and speed, each enemy's position and velocity (the physics
        #: parameters and the time step are the env's own, fixed at its construction)
        self.jump_memo: dict[tuple, bool] = {}

    def attach(self, world: World, grid: TileGrid) -> None:
        self.world = world
        self.grid = grid
        self.cells = grid.cells
        s = grid.stride
        p = grid.pad
        self.clamp = (1 - p, grid.width + p - 2, grid.height + p - 2, s, p * s + p)
        self.flat_offsets = tuple(dr * s + dc for dc, dr in self.offsets)
        self.enemy_stamp = -1
        self.jump_stamp = -1
        self.update()

    def update(self) -> None:
        """After a period: the player's cell and its flat index (:meth:`TileGrid.index`,
        written out: this runs every tick)."""
        w = self.world
        col = _floor(w.px)
        row = _floor(w.py)
        self.col = col
        self.row = row
        lo, col_hi, row_hi, stride, corner = self.clamp
        c = lo if col < lo else (col_hi if col > col_hi else col)
        r = lo if row < lo else (row_hi if row > row_hi else row)
        self.base = r * stride + c + corner
        self.stamp += 1

    def enemies(self) -> frozenset[int]:
        """Flat grid indices of the cells holding an enemy's centre (this period)."""
        if self.enemy_stamp != self.stamp:
            g = self.grid
            reach = self.field // 2 + 1
            col, row = self.col, self.row
            cells = set()
            for e in self.world.enemies:
                ex, ey = e.x, e.y
                c, r = math.floor(ex), math.floor(ey)
                if abs(c - col) <= reach and abs(r - row) <= reach:
                    cells.add(g.index(c, r))
            self.enemy_cells = frozenset(cells)
            self.enemy_stamp = self.stamp
        return self.enemy_cells

    # -- named senses (also used by the leaves) ---------------------------------------

    def obstacle(self, k: int) -> bool:
        return self.cells[self.base + self.flat_offsets[k]] == 1

    def enemy(self, k: int) -> bool:
        return (self.base + self.flat_offsets[k]) in self.enemies()

    def wall_ahead(self) -> bool:
        """A solid tile right of the player's cell, at its own row."""
        return self.cells[self.base + 1] == 1

    def pit_ahead(self) -> bool:
        """One of the next two columns has no solid tile below the player's row."""
        g = self.grid
        i = self.col + g.pad
        low = g.min_solid_row
        row = self.row
        n = len(low)
        return (i + 1 < n and low[i + 1] >= row) or (i + 2 < n and low[i + 2] >= row)

    def enemy_ahead(self) -> bool:
        """An enemy within 4 tiles ahead (right) of the player and 1.5 tiles of its height."""
        px, py = self.world.px, self.world.py
        for e in self.world.enemies:
            ex, ey = e.x, e.y
            if 0.0 < ex - px <= 4.0 and abs(ey - py) <= 1.5:
                return True
        return False

    def enemy_near(self) -> bool:
        """An enemy's centre within 2.5 tiles ahead (right) of the player's and 1 tile of its
        height: close enough that walking on meets it within half a second."""
        px, py = self.world.px, self.world.py
        for e in self.world.enemies:
            dx = e.x - px
            if 0.0 < dx <= NEAR_AHEAD and abs(e.y - py) <= NEAR_HEIGHT:
                return True
        return False

    def jump_lands_safe(self) -> bool:
        """Would ``jump_right`` taken now land on solid ground, meeting no enemy side-on?

        A prediction from the tile map and the enemies' present walk, not a physics query:
        the player's box takes off at the jump speed, keeps the horizontal speed
        ``jump_right`` holds (walk speed, or the run in progress), is stopped by walls, and
        lands on the first solid tile top below it. Unsafe when it falls out of the level, or
        when its box meets an enemy's (each assumed to keep walking at its speed, turning
        never) from the side or below during the flight or the ``LANDING_MARGIN`` seconds
        after landing; landing on an enemy from above is a stomp, which is safe. Cached per
        control period, and remembered by its inputs: the episodes of one level under trees
        that act alike for a while pass the same states again."""
        if self.jump_stamp == self.stamp:
            return self.jump_answer
        w = self.world
        key = (
            self.grid,
            w.px,
            w.py,
            w.velocity_x(),
            tuple([(e.x, e.y, e.speed * e.direction) for e in w.enemies]),
        )
        memo = self.jump_memo
        answer = memo.get(key)
        if answer is None:
            answer = self._predict_jump()
            if len(memo) >= JUMP_MEMO_SIZE:
                memo.clear()
            memo[key] = answer
        self.jump_answer = answer
        self.jump_stamp = self.stamp
        return answer

    def _predict_jump(self) -> bool:
        w = self.world
        p = w.p
        g = self.grid
        cells, pad, stride = g.cells, g.pad, g.stride
        row_lo, row_hi = 1 - pad, g.height + pad - 2  # the rows TileGrid.index clamps to
        col_lo, col_hi = 1 - pad, g.width + pad - 2
        x, y = w.px, w.py
        vx = w.velocity_x()
        walk, run = p.walk_speed, p.run_speed
        target = walk if vx < walk else (run if vx > run else vx)
        vy = p.jump_speed
        hw, hh = 0.5 * p.player_width, 0.5 * p.player_height
        dt = w.dt
        per_tick = w.steps_per_tick
        gdt = p.gravity * dt
        # the speed change one control period allows: the take-off period is still on the
        # ground (ground acceleration), every later one in the air
        accel = p.ground_accel * dt * per_tick
        air_accel = p.air_accel * dt * per_tick
        # 1. the player's path, one entry per physics step: (x, y, vy), until 0.3 s after
        #    landing; a fall out of the level is unsafe at once. A tile test whose cells are
        #    those of the step before has that step's answer (the map does not change): the
        #    last cells tested and their answer are kept, the tests run only on new cells
        floor = math.floor
        skin, fall_limit = SKIN, FALL_LIMIT  # locals: read on every step
        path = []
        append = path.append
        steps = round(MAX_FLIGHT / dt)
        landed_at = -1
        wall_c = wall_r0 = wall_r1 = land_r = land_c0 = land_c1 = None
        wall_hit = False
        for i in range(steps):
            if i % per_tick == 0:
                d = target - vx
                vx += accel if d > accel else (-accel if d < -accel else d)
                accel = air_accel
            vy -= gdt
            nx = x + vx * dt
            if vx > 0.0:
                c = floor(nx + hw)
                r0 = floor(y - hh + skin)
                r1 = floor(y + hh - skin)
                if c != wall_c or r0 != wall_r0 or r1 != wall_r1:
                    wall_c, wall_r0, wall_r1 = c, r0, r1
                    wall_hit = False
                    c = col_lo if c < col_lo else (col_hi if c > col_hi else c)
                    for r in range(r0, r1 + 1):
                        r = row_lo if r < row_lo else (row_hi if r > row_hi else r)
                        if cells[(r + pad) * stride + c + pad] == 1:
                            wall_hit = True
                            break
                if wall_hit:
                    vx, nx = 0.0, x
            x = nx
            ny = y + vy * dt
            if vy < 0.0:
                r = floor(ny - hh)
                c0 = floor(x - hw + skin)
                c1 = floor(x + hw - skin)
                if r != land_r or c0 != land_c0 or c1 != land_c1:
                    land_r, land_c0, land_c1 = r, c0, c1
                    r = row_lo if r < row_lo else (row_hi if r > row_hi else r)
                    base = (r + pad) * stride + pad
                    for c in range(c0, c1 + 1):
                        c = col_lo if c < col_lo else (col_hi if c > col_hi else c)
                        if cells[base + c] == 1:
                            landed_at = i
                            break
                    if landed_at >= 0:
                        append((x, y, 0.0))
                        break
            y = ny
            if y < fall_limit:
                return False
            append((x, y, vy))
        # 2. each enemy that can come near the path walks on; meeting it other than from
        #    above (a stomp) is unsafe
        if not w.enemies:
            return True
        if landed_at >= 0:  # on the ground: walking on at the landing speed
            for _ in range(min(round(LANDING_MARGIN / dt), steps - 1 - landed_at)):
                x += vx * dt
                append((x, y, 0.0))
        reach_x, reach_y = hw + 0.5 * p.enemy_size, hh + 0.5 * p.enemy_size
        span = len(path) * dt
        xs = [q[0] for q in path]
        x_lo = min(xs) - reach_x
        x_hi = max(xs) + reach_x
        for e in w.enemies:
            ex0, ey, ev = e.x, e.y, e.speed * e.direction
            if max(ex0, ex0 + ev * span) < x_lo or min(ex0, ex0 + ev * span) > x_hi:
                continue
            step = ev * dt
            ex = ex0
            for px, py, pvy in path:
                ex += step
                if (
                    -reach_x < ex - px < reach_x
                    and -reach_y < ey - py < reach_y
                    and not (py - hh > ey and pvy < 0.5)
                ):
                    return False
        return True

    def observation(self) -> list[float]:
        """Flat feature list: N*N obstacle bits, N*N enemy bits, on_ground, can_shoot,
        vx / run_speed, vy / jump_speed."""
        w = self.world
        n = self.field * self.field
        obs = [1.0 if self.obstacle(k) else 0.0 for k in range(n)]
        obs += [1.0 if self.enemy(k) else 0.0 for k in range(n)]
        vx, vy = w.player.velocity
        obs += [
            1.0 if w.on_ground else 0.0,
            1.0 if w.can_shoot() else 0.0,
            vx / w.p.run_speed,
            vy / w.p.jump_speed,
        ]
        return obs
