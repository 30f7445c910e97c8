"""Steering around obstacles: an inflated occupancy grid, Dijkstra distance fields, waypoints.

Method (cheap on purpose):

* The floor is cut into square cells (``cell`` metres). A cell is *blocked* when its centre is
  closer than ``inflate`` metres (robot radius plus a margin) to any wall or obstacle box, so the
  robot's centre may move freely between free cells.
* A *distance field* is computed once per target and map version: Dijkstra over free cells with
  8-connectivity (no corner cutting), started from the *seed* cells (free cells whose centre lies
  within the arrival radius of the target), each seeded with its straight distance to the target.
  Every cell keeps its parent, one step closer to the target.
* Steering from cell ``c``: walk the parent chain up to :data:`LOOKAHEAD` cells and aim at the
  farthest one still in line of sight (a sampled segment over free cells); when that one is a seed
  cell, aim at the target point itself. The waypoint of each cell is cached in its field.

A target whose field does not reach the robot's cell has no free path: the move fails.
"""

from __future__ import annotations

import heapq
import math
from dataclasses import dataclass

import numpy as np

INF = math.inf
LOOKAHEAD = 10
#: lattice (m) that targets snap to before a field is computed
SNAP = 0.05
_SQRT2 = math.sqrt(2.0)


@dataclass(frozen=True)
class Box:
    """An axis-aligned rectangle: centre (cx, cy) and half extents (hw, hh), in metres."""

    cx: float
    cy: float
    hw: float
    hh: float

    def distance(self, x: float, y: float) -> float:
        """Euclidean distance from point (x, y) to the box (0 inside)."""
        dx = max(abs(x - self.cx) - self.hw, 0.0)
        dy = max(abs(y - self.cy) - self.hh, 0.0)
        return math.hypot(dx, dy)

    def contains(self, x: float, y: float) -> bool:
        return abs(x - self.cx) <= self.hw and abs(y - self.cy) <= self.hh


class Field:
    """Distance (metres along free cells) to one target, with parents and cached waypoints."""

    __slots__ = ("dist", "parent", "tx", "ty", "waypoints")

    def __init__(self, dist: list[float], parent: list[int], tx: float, ty: float) -> None:
        self.dist = dist
        self.parent = parent
        self.tx = tx
        self.ty = ty
        self.waypoints: dict[int, tuple[float, float]] = {}


class Grid:
    """Inflated occupancy grid of a ``width`` x ``height`` metre floor with obstacle ``boxes``."""

    def __init__(
        self, width: float, height: float, cell: float, boxes: tuple[Box, ...], inflate: float
    ) -> None:
        self.width = width
        self.height = height
        self.cell = cell
        self.inflate = inflate
        self.boxes = boxes
        self.nx = nx = int(math.ceil(width / cell))
        self.ny = ny = int(math.ceil(height / cell))
        xs = (np.arange(nx) + 0.5) * cell
        ys = (np.arange(ny) + 0.5) * cell
        gx, gy = np.meshgrid(xs, ys)
        blocked = (gx < inflate) | (gx > width - inflate) | (gy < inflate) | (gy > height - inflate)
        r2 = inflate * inflate
        for b in boxes:
            dx = np.maximum(np.abs(gx - b.cx) - b.hw, 0.0)
            dy = np.maximum(np.abs(gy - b.cy) - b.hh, 0.0)
            blocked |= dx * dx + dy * dy < r2
        self.free: list[bool] = (~blocked).ravel().tolist()
        self._fields: dict[tuple[int, int, float], Field] = {}
        self._by_target: dict[tuple[float, float, float], Field] = {}

    # -- cells ----------------------------------------------------------------------------

    def cell_of(self, x: float, y: float) -> int:
        """Index of the cell holding point (x, y) (clamped to the grid)."""
        i = int(x / self.cell)
        j = int(y / self.cell)
        i = 0 if i < 0 else (self.nx - 1 if i >= self.nx else i)
        j = 0 if j < 0 else (self.ny - 1 if j >= self.ny else j)
        return j * self.nx + i

    def center(self, c: int) -> tuple[float, float]:
        return ((c % self.nx + 0.5) * self.cell, (c // self.nx + 0.5) * self.cell)

    def cells_within(self, x: float, y: float, radius: float) -> list[tuple[int, float]]:
        """Free cells whose centre lies within ``radius`` of (x, y), with that distance."""
        out = []
        s = self.cell
        i0 = max(int((x - radius) / s), 0)
        i1 = min(int((x + radius) / s), self.nx - 1)
        j0 = max(int((y - radius) / s), 0)
        j1 = min(int((y + radius) / s), self.ny - 1)
        free = self.free
        for j in range(j0, j1 + 1):
            cy = (j + 0.5) * s
            for i in range(i0, i1 + 1):
                c = j * self.nx + i
                if free[c]:
                    d = math.hypot((i + 0.5) * s - x, cy - y)
                    if d <= radius:
                        out.append((c, d))
        return out

    def line_of_sight(self, x0: float, y0: float, x1: float, y1: float) -> bool:
        """True when every sample (every half cell) of the segment lies in a free cell."""
        length = math.hypot(x1 - x0, y1 - y0)
        n = int(length / (0.5 * self.cell)) + 1
        free = self.free
        cell_of = self.cell_of
        for k in range(n + 1):
            t = k / n
            if not free[cell_of(x0 + (x1 - x0) * t, y0 + (y1 - y0) * t)]:
                return False
        return True

    # -- fields ---------------------------------------------------------------------------

    def field(self, tx: float, ty: float, radius: float) -> Field:
        """Distance field to target (tx, ty), seeded by free cells within ``radius`` of it.

        The target is snapped to a :data:`SNAP` metre lattice first, so the field is a pure
        function of (grid, snapped target, radius) and the cache never changes a result,
        whatever was asked before; a slowly moving target is recomputed only every SNAP."""
        quick = (tx, ty, radius)
        f = self._by_target.get(quick)
        if f is not None:
            return f
        key = (round(tx / SNAP), round(ty / SNAP), radius)
        f = self._fields.get(key)
        if f is None:
            f = self._field(key[0] * SNAP, key[1] * SNAP, radius)
            if len(self._fields) > 64:
                self._fields.clear()
            self._fields[key] = f
        if len(self._by_target) > 256:
            self._by_target.clear()
        self._by_target[quick] = f
        return f

    def _field(self, tx: float, ty: float, radius: float) -> Field:
        seeds = self.cells_within(tx, ty, radius)
        n = self.nx * self.ny
        dist = [INF] * n
        parent = [-1] * n
        heap: list[tuple[float, int]] = []
        for c, d in seeds:
            if d < dist[c]:
                dist[c] = d
                heap.append((d, c))
        heapq.heapify(heap)
        free, nx, ny, s = self.free, self.nx, self.ny, self.cell
        diag = _SQRT2 * s
        pop, push = heapq.heappop, heapq.heappush
        while heap:
            d, c = pop(heap)
            if d > dist[c]:
                continue
            i, j = c % nx, c // nx
            left = i > 0 and free[c - 1]
            right = i < nx - 1 and free[c + 1]
            down = j > 0 and free[c - nx]
            up = j < ny - 1 and free[c + nx]
            for ok, nb, cost in (
                (left, c - 1, s),
                (right, c + 1, s),
                (down, c - nx, s),
                (up, c + nx, s),
                (left and down and free[c - nx - 1], c - nx - 1, diag),
                (right and down and free[c - nx + 1], c - nx + 1, diag),
                (left and up and free[c + nx - 1], c + nx - 1, diag),
                (right and up and free[c + nx + 1], c + nx + 1, diag),
            ):
                if ok:
                    nd = d + cost
                    if nd < dist[nb]:
                        dist[nb] = nd
                        parent[nb] = c
                        push(heap, (nd, nb))
        return Field(dist, parent, tx, ty)

    def robot_cell(self, field: Field, x: float, y: float) -> int:
        """The cell the robot at (x, y) steers from: its own cell, or when that one is blocked
        (pushed into the inflation margin) the neighbour within two rings closest to the target;
        -1 when none of them reaches the target."""
        c = self.cell_of(x, y)
        dist = field.dist
        if dist[c] < INF:
            return c
        nx, ny = self.nx, self.ny
        i0, j0 = c % nx, c // nx
        best, best_d = -1, INF
        for r in (1, 2):
            for j in range(max(j0 - r, 0), min(j0 + r, ny - 1) + 1):
                for i in range(max(i0 - r, 0), min(i0 + r, nx - 1) + 1):
                    k = j * nx + i
                    if dist[k] < best_d:
                        best, best_d = k, dist[k]
            if best >= 0:
                return best
        return -1

    def waypoint(self, field: Field, c: int) -> tuple[float, float]:
        """The point to steer to from free cell ``c`` (see the module docstring)."""
        wp = field.waypoints.get(c)
        if wp is not None:
            return wp
        parent = field.parent
        x0, y0 = self.center(c)
        wp = (field.tx, field.ty) if parent[c] < 0 else self.center(parent[c])
        k = c
        for _ in range(LOOKAHEAD):
            nxt = parent[k]
            if nxt < 0:
                # k is a seed cell: from there the target itself is straight ahead.
                if self.line_of_sight(x0, y0, *self.center(k)):
                    wp = (field.tx, field.ty)
                break
            cx, cy = self.center(nxt)
            if not self.line_of_sight(x0, y0, cx, cy):
                break
            wp = (cx, cy)
            k = nxt
        field.waypoints[c] = wp
        return wp
