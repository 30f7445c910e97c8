"""Benchmark of the platformer: physics steps per second per core under BT control and bare
physics steps (Chipmunk's C step) on the same levels, in the same run, plus the reset
(rebuild) time.

    python experiments/bench_platformer.py [--quick] [--profile] [--json]

The code lives in :mod:`evobt.evo.bench` (``bench_platformer``); ``evobt bench`` runs it
next to the other benchmarks.
"""

from __future__ import annotations

import argparse
import cProfile
import json
import pstats
from pathlib import Path

from evobt.evo.bench import PLATFORMER_MID_TREE as MID_TREE
from evobt.evo.bench import bench_platformer

__all__ = ["MID_TREE", "bench_platformer"]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="10 levels instead of 40")
    ap.add_argument("--profile", action="store_true", help="print the top cProfile entries")
    ap.add_argument("--json", action="store_true", help="print the result as JSON")
    args = ap.parse_args()
    if args.profile:
        prof = cProfile.Profile()
        prof.enable()
        result = bench_platformer(args.quick)
        prof.disable()
        pstats.Stats(prof).sort_stats("tottime").print_stats(15)
    else:
        result = bench_platformer(args.quick)
    if args.json:
        print(json.dumps(result, indent=2))
        return
    print(
        f"{Path(__file__).name}: mid-size tree of {result['tree_size']:.0f} nodes, "
        f"{result['episodes']:.0f} levels, {result['physics_steps']:.0f} physics steps"
    )
    print(
        f"  under BT control: {result['bt_steps_per_s']:10.0f} physics steps/s "
        f"({result['bt_ticks_per_s']:.0f} ticks/s)"
    )
    print(f"  bare C steps:     {result['bare_steps_per_s']:10.0f} physics steps/s")
    print(f"  overhead ratio (bare / BT): {result['overhead_ratio']:.2f}")
    print(
        f"  reset (rebuild the world): {result['reset_ms']:.3f} ms; "
        f"env.reset: {result['env_reset_ms']:.3f} ms"
    )
    print(f"  mean episode wall time: {result['episode_ms']:.1f} ms")


if __name__ == "__main__":
    main()
