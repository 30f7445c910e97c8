"""Benchmark the fetch env: episodes/s and physics steps/s per core under BT control, against
bare physics (Chipmunk's C steps only) of the same scenes in the same run.

Run: ``python experiments/bench_fetch.py [--quick] [--scenario basic] [--table]``. The code
lives in :mod:`evobt.evo.bench` (``bench_fetch``, ``fetch_scenario_table``); ``evobt
bench`` runs it next to the other benchmarks.
"""

from __future__ import annotations

import argparse
import json

from evobt.evo.bench import bench_fetch
from evobt.evo.bench import fetch_scenario_table as scenario_table

__all__ = ["bench_fetch", "scenario_table"]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--scenario", default="basic")
    ap.add_argument("--table", action="store_true", help="score the planned tree per scenario")
    args = ap.parse_args()
    if args.table:
        for row in scenario_table():
            print(
                f"| {row['scenario']} | {row['tree']} | {row['success_rate']:.2f} | "
                f"{row['mean_fitness']:.1f} | {row['mean_ticks']:.0f} | "
                f"{row['mean_depletions']:.2f} |"
            )
        return
    print(json.dumps(bench_fetch(args.quick, args.scenario), indent=2))


if __name__ == "__main__":
    main()
