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
from evobt.envs.platformer.world import World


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
        "field",
        "offsets",
        "flat_offsets",
        "base",
        "col",
        "row",
        "enemy_cells",
        "enemy_stamp",
        "stamp",
    )

    def __init__(self, field: int) -> None:
        self.field = field
        self.offsets = cell_offsets(field)
        self.world: World | None = None
        self.grid: TileGrid | None = None
        self.flat_offsets: tuple[int, ...] = ()
        self.base = 0
        self.col = 0
        self.row = 0
        self.enemy_cells: frozenset[int] = frozenset()
        self.enemy_stamp = -1
        self.stamp = 0

    def attach(self, world: World, grid: TileGrid) -> None:
        self.world = world
        self.grid = grid
        s = grid.stride
        self.flat_offsets = tuple(dr * s + dc for dc, dr in self.offsets)
        self.enemy_stamp = -1
        self.update()

    def update(self) -> None:
        w = self.world
        x, y = w.px, w.py
        self.col = math.floor(x)
        self.row = math.floor(y)
        self.base = self.grid.index(self.col, self.row)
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
        return self.grid.cells[self.base + self.flat_offsets[k]] == 1

    def enemy(self, k: int) -> bool:
        return (self.base + self.flat_offsets[k]) in self.enemies()

    def wall_ahead(self) -> bool:
        """A solid tile right of the player's cell, at its own row."""
        return self.grid.cells[self.base + 1] == 1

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
