"""The run's own random number generator, also used by DEAP's operators.

DEAP's operators draw from the ``random`` module. Other libraries in the same process draw from
it too — dask's client does, from a background thread, at moments no one controls — which would
make a run depend on its backend. So a run owns a ``random.Random``; :func:`deap_uses` points
DEAP's modules at it while the run breeds and selects, and the run checkpoints its state.
"""

from __future__ import annotations

import contextlib
import random
from collections.abc import Iterator

from deap import gp
from deap.tools import crossover, emo, mutation, selection

_DEAP_MODULES = (gp, crossover, emo, mutation, selection)


@contextlib.contextmanager
def deap_uses(rng: random.Random) -> Iterator[random.Random]:
    """Within the block, DEAP's operators and selections draw from ``rng``."""
    saved = [m.random for m in _DEAP_MODULES]
    for m in _DEAP_MODULES:
        m.random = rng  # type: ignore[attr-defined]
    try:
        yield rng
    finally:
        for m, r in zip(_DEAP_MODULES, saved, strict=True):
            m.random = r  # type: ignore[attr-defined]
