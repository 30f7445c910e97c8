"""Episodes per second of two versions of evobt, side by side on one machine.

    python experiments/bench_versions.py OLD_REV [NEW_REV] [--rounds 6] [--levels 20]
    python experiments/bench_versions.py OLD_REV [NEW_REV] --dask [--rounds 6] [--maps 20]

Each revision (any git revision; NEW_REV defaults to the working tree) is exported to a
temporary folder and imported from there as ``evobt`` in its own worker process; the workers
alternate (old then new, then new then old) ``--rounds`` times, so a change of the machine's
load hits both alike. A worker plays fixed episodes (the bench's mid-size platformer tree on
``--levels`` training levels; the lecture's fetch tree on as many basic seeds), each
``--repeats`` times, and reports each episode's minimum wall time (reset included): a time
slice lost to another process lands in one repetition, not in the minimum. Printed: per version
the median over rounds of milliseconds per episode and episodes per second per core, and new /
old.
The episodes' metrics must be the same in both versions (a speed change that changes a result
is a bug); the script says so when they are not.

With ``--dask`` a worker times backends instead of episodes: the platformer generation of
``evobt bench`` (generation 0 of the next config seed, 46 trees x 3 levels, after a warm-up map
of the config's own generation 0) mapped ``--maps`` times on the dask backend's LocalCluster of 2
workers, then on the process backend's 2 workers, one backend alive at a time; it reports each
backend's median milliseconds per map, and the fitnesses, which must be the same everywhere.
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import tarfile
import tempfile
from io import BytesIO
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
FOLDERS = ("bt", "evo", "envs")

WORKER = r"""
import json, sys, time
import evobt.envs
from evobt.bt import parse
from evobt.envs.episode import run_episode
from evobt.envs.fetch.env import FetchEnv
from evobt.envs.fetch.scenarios import LECTURE_TREE
from evobt.envs.platformer.env import PlatformerEnv
from evobt.evo.bench.physics import PLATFORMER_MID_TREE

levels, repeats = int(sys.argv[1]), int(sys.argv[2])
if not evobt.envs.__path__[0].startswith(sys.argv[3]):  # an installed evobt came first
    sys.exit(f"imported evobt from {evobt.envs.__path__[0]}, not from {sys.argv[3]}")
out = {}
for name, env, text in (
    ("platformer", PlatformerEnv(), PLATFORMER_MID_TREE),
    ("fetch", FetchEnv(scenario="basic"), LECTURE_TREE),
):
    tree = parse(text, env.vocabulary())
    seeds = env.seeds("train", levels)
    metrics = [run_episode(env, tree, s).metrics for s in seeds]  # warm caches, first calls
    total = 0.0
    for s in seeds:
        best = float("inf")
        for _ in range(repeats):
            t0 = time.perf_counter()
            run_episode(env, tree, s)
            best = min(best, time.perf_counter() - t0)
        total += best
    out[name] = {"ms_per_episode": total / len(seeds) * 1e3, "metrics": repr(metrics)}
# an editable install serves any module the exported tree lacks from its own checkout
stray = sorted(
    m.__file__ for n, m in list(sys.modules.items())
    if n.startswith("evobt.") and getattr(m, "__file__", None)
    and not m.__file__.startswith(sys.argv[3])
)
if stray:
    sys.exit(f"imported evobt modules from outside {sys.argv[3]}: {stray}")
print(json.dumps(out))
"""


WORKER_DASK = r"""
import json, statistics, sys, time
import evobt.envs
from evobt.evo.backends import make_backend
from evobt.evo.bench.generation import generation_tasks, platformer_config

maps = int(sys.argv[1])
if not evobt.envs.__path__[0].startswith(sys.argv[3]):  # an installed evobt came first
    sys.exit(f"imported evobt from {evobt.envs.__path__[0]}, not from {sys.argv[3]}")
cfg = platformer_config()
warm, timed = generation_tasks(cfg), generation_tasks(cfg, seed=cfg["seed"] + 1)
out = {}
for name in ("dask", "process"):
    with make_backend(name, workers=2) as b:
        b.map(warm)
        fits = [r.fitness for r in b.map(timed)]
        times = []
        for _ in range(maps):
            t0 = time.perf_counter()
            b.map(timed)
            times.append(time.perf_counter() - t0)
    out[name] = {"ms_per_map": statistics.median(times) * 1e3, "metrics": repr(fits)}
print(json.dumps(out))
"""


def export(rev: str | None, into: Path) -> Path:
    """The code folders of git revision ``rev`` (None: the working tree) under
    ``into/evobt/``, importable with ``into`` on sys.path (evobt is a namespace package)."""
    pkg = into / "evobt"
    pkg.mkdir(parents=True)
    if rev is None:
        for f in FOLDERS:
            (pkg / f).symlink_to(ROOT / f, target_is_directory=True)
        return into
    data = subprocess.run(
        ["git", "-C", str(ROOT), "archive", "--format=tar", rev, *FOLDERS],
        check=True,
        capture_output=True,
    ).stdout
    with tarfile.open(fileobj=BytesIO(data)) as tar:
        tar.extractall(pkg, filter="data")
    return into


def run_worker(
    path: Path, levels: int, repeats: int, code: str = WORKER
) -> dict[str, dict[str, object]]:
    """One worker's result: per env (or backend, with :data:`WORKER_DASK`), its time
    (``ms_per_episode`` or ``ms_per_map``) and the ``metrics`` it measured."""
    env = {"PYTHONPATH": str(path), "PATH": "/usr/bin:/bin"}
    done = subprocess.run(
        [sys.executable, "-c", code, str(levels), str(repeats), str(path)],
        capture_output=True,
        text=True,
        env=env,
        cwd=path,
    )
    if done.returncode != 0:
        raise SystemExit(f"the worker for {path} failed:\n{done.stderr.strip()}")
    return json.loads(done.stdout)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("old", help="the old git revision, e.g. HEAD~3")
    ap.add_argument("new", nargs="?", help="the new git revision (default: the working tree)")
    ap.add_argument("--rounds", type=int, default=6, help="old/new pairs of workers")
    ap.add_argument("--levels", type=int, default=20, help="episodes per env")
    ap.add_argument("--repeats", type=int, default=3, help="runs of each episode (minimum)")
    ap.add_argument("--dask", action="store_true", help="time backend maps, not episodes")
    ap.add_argument("--maps", type=int, default=20, help="timed maps per backend (--dask)")
    args = ap.parse_args(argv)
    code, unit = (WORKER_DASK, "map") if args.dask else (WORKER, "episode")
    what = "the maps' fitnesses" if args.dask else "the episodes' metrics"
    size = args.maps if args.dask else args.levels
    with tempfile.TemporaryDirectory() as tmp:
        paths = {
            "old": export(args.old, Path(tmp) / "old"),
            "new": export(args.new, Path(tmp) / "new"),
        }
        runs: dict[str, list[dict]] = {"old": [], "new": []}
        for r in range(args.rounds):
            for which in ("old", "new") if r % 2 == 0 else ("new", "old"):
                runs[which].append(run_worker(paths[which], size, args.repeats, code))
            print(f"round {r + 1}/{args.rounds} done", file=sys.stderr)
    label = {"old": args.old, "new": args.new or "working tree"}
    same = True
    for env in runs["old"][0]:
        med = {w: statistics.median(x[env][f"ms_per_{unit}"] for x in runs[w]) for w in runs}
        for w in ("old", "new"):
            rate = "" if args.dask else f", {1e3 / med[w]:.0f} episodes/s per core"
            print(
                f"{env:10s} {w} ({label[w]}): {med[w]:.3f} ms per {unit}{rate} "
                f"(median of {args.rounds} rounds)"
            )
        print(f"{env:10s} new / old: {med['new'] / med['old']:.3f} of the time per {unit}")
        if {x[env]["metrics"] for x in runs["old"] + runs["new"]} != {
            runs["old"][0][env]["metrics"]
        }:
            same = False
            print(f"{env:10s} {what} differ between the versions")
    if same:
        print(f"{what} are the same in both versions")
    return 0 if same else 1


if __name__ == "__main__":
    raise SystemExit(main())
