"""Fixed physics steps of a pymunk ``Space``, without pymunk's per-step Python bookkeeping.

``Space.step`` is a Python method around Chipmunk's ``cpSpaceStep``: before the C step it
checks the bodies added since the last step, after it it runs the adds, removals and
post-step callbacks queued during the step. On the small scenes of evobt's worlds that
bookkeeping costs about 0.6x the C solver itself, and there is nothing to do in it on almost
every step. :class:`Stepper` runs a control period's steps as C calls back to back, doing the
check of new bodies once before them, so the results are those of ``Space.step`` bit for bit
(tests/envs/test_stepping.py).

The one difference: callbacks that run during the steps must not add or remove bodies,
shapes or constraints, nor register post-step callbacks (``Space.step`` would run those
between two steps). The worlds' callbacks only flag contacts and set velocities; a callback
that queues such work makes :meth:`Stepper.run` raise instead of running it late.
"""

from __future__ import annotations

import math
from typing import Any

import pymunk

try:  # pymunk's C layer (the same cffi module the worlds read their bodies through)
    from pymunk._chipmunk_cffi import lib as _cp

    _C_STEP: Any = _cp.cpSpaceStep
except Exception:  # pragma: no cover - another pymunk layout: Space.step it is
    _C_STEP = None


class Stepper:
    """Advance ``space`` by fixed steps of ``dt`` seconds.

    ``c_step(handle, dt)`` is the one call per step (``cpSpaceStep`` on the space's C
    handle); benchmarks replace it on an instance to time each step inside an episode. When
    pymunk's C layer is not reachable, or the space is threaded, it calls ``Space.step``."""

    __slots__ = ("space", "dt", "c_step", "_handle", "_raw")

    def __init__(self, space: pymunk.Space, dt: float) -> None:
        self.space = space
        self.dt = dt
        self._raw = _C_STEP is not None and not space.threaded
        if self._raw:
            self._handle: Any = space._space
            self.c_step: Any = _C_STEP
        else:
            self._handle = None
            self.c_step = _space_step(space)

    def run(self, n: int) -> None:
        """``n`` steps of ``dt``: the same state as ``n`` calls of ``space.step(dt)``."""
        step, handle, dt = self.c_step, self._handle, self.dt
        if not self._raw:
            for _ in range(n):
                step(handle, dt)
            return
        space = self.space
        if space._bodies_to_check:
            _check_new_bodies(space)
        if space._add_later or space._remove_later or space._post_step_callbacks:
            raise RuntimeError(_QUEUED_BEFORE)
        space._locked = True  # an add or remove in a callback is queued, as Space.step does
        try:
            for _ in range(n):
                step(handle, dt)
        finally:
            space._locked = False
        # removed shapes are kept alive through the step after their removal (Chipmunk may
        # still name them in a separate callback); after these steps they can go
        space._removed_shapes.clear()
        if space._add_later or space._remove_later or space._post_step_callbacks:
            raise RuntimeError(_QUEUED)


_QUEUED_BEFORE = (
    "pymunk work is queued before the physics steps (an add or remove made while the space "
    "was locked, or a post-step callback): evobt.envs.stepping.Stepper does not run queued "
    "work; step with pymunk's Space.step"
)
_QUEUED = (
    "a collision callback added or removed an object, or registered a post-step callback, "
    "during the physics steps: evobt.envs.stepping.Stepper does not run queued work; do it "
    "after the steps (or step with pymunk's Space.step)"
)


def _space_step(space: pymunk.Space) -> Any:
    def step(_handle: object, dt: float) -> None:
        space.step(dt)

    return step


def _check_new_bodies(space: pymunk.Space) -> None:
    """What ``Space.step`` asserts of the bodies added since the last step: a dynamic body
    has a finite positive mass and a positive moment. Raises ValueError naming the body."""
    for b in space._bodies_to_check:
        if b.body_type == pymunk.Body.DYNAMIC and not (0.0 < b.mass < math.inf and b.moment > 0.0):
            raise ValueError(
                f"dynamic body {b} has mass {b.mass} and moment {b.moment}: a dynamic body "
                "needs a mass in (0, inf) and a moment > 0"
            )
    space._bodies_to_check.clear()
