"""The dask backend's LocalCluster with the scheduler's worker-saturation at dask's default
(chunks handed out as workers free up) against "inf" (every chunk sent ahead), side by side.

A run keeps one backend for all its generations, so each arm starts one LocalCluster of 2
workers, warms it with a map and times ``--maps`` maps of one generation (the bench's fetch
quickstart population and its platformer population); the arms alternate ``--rounds`` times.
Efficiency = serial time / (2 x map time), best and median over an arm's maps::

    python experiments/bench_dask_saturation.py [--rounds 3] [--maps 6] [--json]

With ``--fresh``, each arm is measured as ``evobt bench`` measures a backend instead
(:func:`~evobt.evo.bench.generation.bench_generation`: a new cluster per round, one timed map,
the best of 3 rounds), on the platformer generation, as a share of the independent-processes
ceiling measured in the same call.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import statistics
from collections.abc import Iterator
from contextlib import contextmanager

from evobt.evo import backends
from evobt.evo.bench.generation import generation_tasks, platformer_config, timed_maps
from evobt.evo.bench.report import QUICKSTART
from evobt.evo.config import resolve

ARMS = {"default": {}, "inf": {"distributed.scheduler.worker-saturation": math.inf}}


@contextmanager
def cluster_settings(extra: dict) -> Iterator[None]:
    """The dask backend's LocalCluster settings with ``extra`` on top, the plain ones back
    afterwards."""
    plain = backends.LOCAL_CLUSTER_CONFIG
    backends.LOCAL_CLUSTER_CONFIG = {**plain, **extra}
    try:
        yield
    finally:
        backends.LOCAL_CLUSTER_CONFIG = plain


def arm(tasks: list, extra: dict, maps: int, workers: int) -> list[float]:
    """The map times of one LocalCluster with ``extra`` dask settings."""
    with cluster_settings(extra), backends.DaskBackend(workers=workers) as b:
        return timed_maps(b, tasks, maps)


def fresh(rounds: int, workers: int) -> None:
    """``--fresh``: each arm's efficiency of the ceiling in ``bench_generation``, alternating."""
    from evobt.evo.bench.generation import bench_generation

    tasks = generation_tasks(platformer_config())
    for _ in range(rounds):
        for name, extra in ARMS.items():
            with cluster_settings(extra):
                r = bench_generation(tasks, workers=workers, backends=("serial", "process", "dask"))
            share = r[f"dask-{workers}"]["efficiency"] / r["independent"]["ceiling"]
            print(f"platformer {name}: dask {share:.2f} of the ceiling", flush=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--maps", type=int, default=6)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--fresh", action="store_true", help="measure as evobt bench does")
    args = ap.parse_args()
    if args.fresh:
        fresh(args.rounds, args.workers)
        return
    generations = {
        "fetch": generation_tasks(resolve(QUICKSTART)),
        "platformer": generation_tasks(platformer_config()),
    }
    report: dict = {"load_start": list(os.getloadavg()), "workers": args.workers}
    for env, tasks in generations.items():
        with backends.SerialBackend() as s:
            serial = min(timed_maps(s, tasks, 2))
        times: dict[str, list[float]] = {name: [] for name in ARMS}
        for _ in range(args.rounds):
            for name, extra in ARMS.items():
                times[name] += arm(tasks, extra, args.maps, args.workers)
        report[env] = {"tasks": len(tasks), "serial_s": serial}
        for name, ts in times.items():
            report[env][name] = {
                "best_efficiency": serial / (args.workers * min(ts)),
                "median_efficiency": serial / (args.workers * statistics.median(ts)),
                "maps": len(ts),
            }
    report["load_end"] = list(os.getloadavg())
    if args.json:
        print(json.dumps(report, indent=2))
        return
    print(f"load {report['load_start'][0]:.2f} -> {report['load_end'][0]:.2f}")
    for env in generations:
        r = report[env]
        row = "  ".join(
            f"{n}: best {r[n]['best_efficiency']:.2f}, median {r[n]['median_efficiency']:.2f}"
            for n in ARMS
        )
        print(f"{env} ({r['tasks']} trees, serial {r['serial_s']:.3f} s): {row}")


if __name__ == "__main__":
    main()
