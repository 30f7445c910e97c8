"""The dask backend's chunking on a small map, side by side in one process: the bench's
platformer generation (48 random trees, 46 distinct, x 3 episodes: about 0.12 s of serial
work, 0.06 s per worker) mapped on one LocalCluster with 1, 2 and 4 chunks per worker, and
with the backend's own rule (:func:`evobt.evo.backends.dask_chunk_size`), against the serial
time. Each map is timed
after two warm-up maps (the trees compiled everywhere: a lower bound on a generation's cost,
unlike ``evobt bench``, which times new trees); the median of ``--repeats`` maps counts.

    python experiments/bench_dask_chunks.py [--repeats 7]
"""

from __future__ import annotations

import argparse
import statistics

import evobt.evo.backends as backends
from evobt.evo.bench.generation import generation_tasks, platformer_config, timed_maps


def _median_map_s(backend: backends.Backend, warm: list, tasks: list, repeats: int) -> float:
    """The median of ``repeats`` timed maps of ``tasks``, after a map of ``warm``."""
    backend.map(warm)
    return statistics.median(timed_maps(backend, tasks, repeats))


def per_worker(k: int):
    """A chunking rule of ``k`` chunks per worker, whatever the task time."""

    def fixed(n_tasks: int, workers: int, task_seconds: float = 0.0) -> int:
        return max(1, -(-n_tasks // (workers * k)))

    return fixed


#: label -> chunking rule (None: the backend's own)
ARMS = {
    "the backend's rule": None,
    "1 chunk per worker": per_worker(1),
    "2 chunks per worker": per_worker(2),
    "4 chunks per worker": per_worker(4),
}


def timed_arm(dask: backends.Backend, rule, warm: list, tasks: list, repeats: int) -> float:
    """The median map time of ``tasks`` on ``dask`` with ``rule`` as the chunking; the
    backend's own rule is back afterwards, whatever happened."""
    own = backends.dask_chunk_size
    backends.dask_chunk_size = rule or own
    try:
        return _median_map_s(dask, warm, tasks, repeats)
    finally:
        backends.dask_chunk_size = own


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=7)
    args = ap.parse_args(argv)
    cfg = platformer_config(48, 3)
    warm = generation_tasks(cfg)
    tasks = generation_tasks(cfg, seed=cfg["seed"] + 1)
    serial = _median_map_s(backends.SerialBackend(), warm, tasks, 3)
    print(f"{len(tasks)} tasks; serial {serial * 1e3:.0f} ms")
    with backends.DaskBackend(workers=2) as dask:
        for label, rule in ARMS.items():
            t = timed_arm(dask, rule, warm, tasks, args.repeats)
            print(f"{label}: {t * 1e3:.0f} ms, efficiency {serial / 2 / t:.2f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
