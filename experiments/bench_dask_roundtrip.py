"""What one map costs the dask backend beyond its work: the round trip of ``client.map`` +
``gather`` of one task per worker, each busy for 0, 30, 60, 120 and 240 ms, on the backend's
own LocalCluster (or a scheduler at ``--address``). The efficiency of a map is its work per
worker over its round trip: a floor of what any chunking can reach on a map that small. Then
the same for the backend's own path since 2026-12-24: one call per worker of its
:class:`~evobt.evo.backends.Evaluator` actor, each with a chunk that holds no task (no work:
the fixed cost of a map on that path).

    python experiments/bench_dask_roundtrip.py [--workers 2] [--rounds 30] [--address tcp://...]
"""

from __future__ import annotations

import argparse
import statistics
import time
from typing import Any

#: work per task, seconds (one task per worker)
WORK = (0.0, 0.03, 0.06, 0.12, 0.24)


def busy(seconds: float) -> float:
    """Spin for ``seconds`` (a task's work, CPU-bound as an episode is)."""
    start = time.perf_counter()
    while time.perf_counter() - start < seconds:
        pass
    return seconds


def round_trip(client: Any, tasks: int, seconds: float, rounds: int) -> float:
    """The median, over ``rounds``, of the wall time of mapping ``tasks`` tasks of ``seconds``
    of work each and gathering their results."""
    times = []
    for _ in range(rounds):
        start = time.perf_counter()
        client.gather(client.map(busy, [seconds] * tasks, pure=False))
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def rows(client: Any, workers: int, rounds: int) -> list[tuple[float, float, float]]:
    """(work per task s, median round trip s, efficiency) for each of WORK."""
    out = []
    for seconds in WORK:
        rt = round_trip(client, workers, seconds, rounds)
        out.append((seconds, rt, seconds / rt if seconds else 0.0))
    return out


def actor_round_trip(actors: list[Any], rounds: int) -> float:
    """The median, over ``rounds``, of the wall time of one empty evaluation call to each of
    ``actors`` at once (the key of an empty spec tuple, loaded first), results awaited."""
    for a in actors:
        a.load(-1, ()).result()
    times = []
    for _ in range(rounds):
        start = time.perf_counter()
        for f in [a.evaluate(-1, []) for a in actors]:
            f.result()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main(argv: list[str] | None = None) -> None:
    from evobt.evo.backends import DaskBackend

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--rounds", type=int, default=30)
    ap.add_argument("--address", default="", help="a running scheduler (default: a LocalCluster)")
    args = ap.parse_args(argv)
    backend = DaskBackend(args.address, args.workers)
    try:
        workers = backend.workers
        print(f"{workers} workers, median of {args.rounds} maps of one task per worker")
        print("| work per task | round trip | efficiency |")
        print("|---:|---:|---:|")
        for seconds, rt, eff in rows(backend._client, workers, args.rounds):
            print(
                f"| {seconds * 1e3:.0f} ms | {rt * 1e3:.1f} ms | {eff:.2f} |"
                if seconds
                else f"| 0 ms | {rt * 1e3:.1f} ms | |"
            )
        actors = [a for _, a in backend._evaluators()]
        rt = actor_round_trip(actors, args.rounds)
        print(f"actor calls, one per worker, no work: {rt * 1e3:.1f} ms (median)")
    finally:
        backend.close()


if __name__ == "__main__":
    main()
