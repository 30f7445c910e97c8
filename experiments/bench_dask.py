"""One generation on a Dask scheduler you started yourself, next to serial and the process
backend, for the fetch quickstart population and a platformer population.

Start a scheduler and workers (each worker one process, one thread), then run this::

    export DASK_DISTRIBUTED__WORKER__PROFILE__ENABLED=False      # no sampling profiler
    dask scheduler --host 127.0.0.1 --port 8786 --no-dashboard &
    dask worker tcp://127.0.0.1:8786 --nworkers 1 --nthreads 1 --no-dashboard &
    dask worker tcp://127.0.0.1:8786 --nworkers 1 --nthreads 1 --no-dashboard &
    python experiments/bench_dask.py --address tcp://127.0.0.1:8786 [--json]

The workers need evobt importable (the same install). The "dask" row is that scheduler; the
process backend and the independent-processes ceiling use ``--workers`` local processes.
"""

from __future__ import annotations

import argparse
import json

from evobt.evo.bench.generation import bench_generation, generation_tasks, platformer_config
from evobt.evo.bench.readme import _generations
from evobt.evo.bench.report import QUICKSTART
from evobt.evo.config import resolve


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--address", required=True, help="the scheduler, e.g. tcp://127.0.0.1:8786")
    ap.add_argument("--workers", type=int, default=2, help="local processes to compare with")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    gens = {}
    for env, cfg in (("fetch", resolve(QUICKSTART)), ("platformer", platformer_config(48))):
        g = bench_generation(
            generation_tasks(cfg),
            workers=args.workers,
            repeats=args.repeats,
            dask_address=args.address,
        )
        g["train_episodes"] = cfg["evaluation"]["train_episodes"]
        gens[env] = g
    report = {"meta": {"workers": args.workers}, "generation": gens}
    label = f"scheduler {args.address}"
    print(json.dumps(report, indent=2) if args.json else _generations(report, label))


if __name__ == "__main__":
    main()
