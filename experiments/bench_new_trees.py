"""Benchmark: a generation's parallel efficiency timed on the trees again, or on new trees.

Run: ``python experiments/bench_new_trees.py [--rounds 6] [--maps 5] [--population 48]``.
The workload is ``evobt bench``'s platformer generation (generation 0 of a random population,
3 training levels). Each round starts the serial backend, then the process backend with 2
workers; each is warmed with one map of that generation and then timed, ``--maps`` times in
turn, on a map of the same trees again ("same") and on a map of another generation's trees
("new": generation 0 of the next config seeds, the same for both backends, never met before).
A GP generation's trees are new: their compiled code (``bt.Runner``'s fast path) is built
once per process, and the serial backend's one process has it for every tree of a map it has
run before, the workers only for those they ran. Printed: the median time of each backend
and kind of map, and the efficiency of each kind (serial time / (2 x process time), summed).
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

from evobt.evo.backends import make_backend
from evobt.evo.bench.generation import generation_tasks, platformer_config


def main(argv: list[str] | None = None) -> dict[str, float]:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=6)
    ap.add_argument("--maps", type=int, default=5, help="timed maps of each kind per round")
    ap.add_argument("--population", type=int, default=48)
    args = ap.parse_args(argv)
    cfg = platformer_config(population=args.population)
    warm = generation_tasks(cfg)
    n_new = args.rounds * args.maps
    new = [generation_tasks(cfg, seed=cfg["seed"] + 1 + k) for k in range(n_new)]
    times: dict[tuple[str, str], list[float]] = {}
    fits: dict[str, list[float]] = {}
    print(f"load average {os.getloadavg()[0]:.2f} at the start")
    for r in range(args.rounds):
        for name, workers in (("serial", 1), ("process", 2)):
            with make_backend(name, workers=workers) as b:
                b.map(warm)
                for k in range(args.maps):
                    for kind, tasks in (("same", warm), ("new", new[r * args.maps + k])):
                        t0 = time.perf_counter()
                        out = b.map(tasks)
                        times.setdefault((name, kind), []).append(time.perf_counter() - t0)
                        fits.setdefault(name, []).extend(x.fitness for x in out)
    if fits["serial"] != fits["process"]:
        raise SystemExit("the two backends gave different fitnesses")
    eff = {}
    for (name, kind), v in sorted(times.items()):
        print(f"{name:8s} {kind}: median {statistics.median(v) * 1000:.1f} ms over {len(v)} maps")
    for kind in ("same", "new"):
        eff[kind] = sum(times[("serial", kind)]) / sum(times[("process", kind)]) / 2
        print(f"efficiency, {kind} trees: {eff[kind]:.3f}")
    print(f"load average {os.getloadavg()[0]:.2f} at the end; same fitnesses on both backends")
    return eff


if __name__ == "__main__":
    main()
