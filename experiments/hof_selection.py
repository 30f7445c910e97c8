"""Is the champion the best a study's runs found? Each run's champion (``best.bt``) against
every tree of its hall of fame, on the validation levels the champion was chosen on and on
held-out levels the study never played (101 to 500 by default).

    python experiments/hof_selection.py results/reference/platformer_scouts_study \\
        [--validation 200] [--skip 100] [--episodes 500] [--workers 2]

Per run it prints the champion's mean validation fitness and held-out success, the same for
the hall-of-fame tree with the best validation fitness (what choosing over the whole hall of
fame would have picked), and the best held-out success of any hall-of-fame tree (what no
selection could have known). A run whose hall of fame holds no better tree on new levels
is limited by its search, not by how its champion was chosen.
"""

from __future__ import annotations

import argparse
import csv
import functools
import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

from evobt.bt import parse
from evobt.envs.episode import run_episode
from evobt.evo.analysis.replay import load_target

sys.path.insert(0, str(Path(__file__).resolve().parent))
from heldout_beyond import run_dirs  # noqa: E402  (experiments/ is not a package)


def score(job: tuple[str, str, int, int, int]) -> tuple[float, float]:
    """(mean validation fitness on the first ``validation`` validation levels, success rate
    on held-out levels ``skip + 1`` .. ``episodes``) of tree ``text`` in run ``run_dir``'s
    environment."""
    run_dir, text, validation, skip, episodes = job
    env = _env(run_dir)
    tree = parse(text, env.vocabulary())
    seeds = env.seeds("validation", validation)
    fitness = sum(run_episode(env, tree, s).fitness for s in seeds) / len(seeds)
    held = env.seeds("test", episodes)[skip:]
    wins = sum(env.success(run_episode(env, tree, s).metrics) >= 0.5 for s in held)
    return fitness, wins / len(held)


@functools.lru_cache(maxsize=4)
def _env(run_dir: str):  # one env per run and worker: its levels are generated once
    return load_target(run_dir).env


def hall_of_fame(run_dir: Path) -> list[str]:
    with open(run_dir / "hall_of_fame.csv", newline="", encoding="utf-8") as f:
        return [row["tree"] for row in csv.DictReader(f)]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("study", type=Path)
    ap.add_argument("--validation", type=int, default=200, help="validation levels")
    ap.add_argument("--skip", type=int, default=100, help="held-out levels the study played")
    ap.add_argument("--episodes", type=int, default=500, help="held-out levels in all")
    ap.add_argument("--workers", type=int, default=2)
    args = ap.parse_args(argv)
    if args.validation < 1 or not 0 <= args.skip < args.episodes:
        ap.error(
            f"need --validation >= 1 (got {args.validation}) and 0 <= --skip < --episodes "
            f"(got {args.skip} and {args.episodes})"
        )
    if not (args.study / "runs.csv").is_file():
        print(f"{args.study}: no runs.csv (not a study folder)", file=sys.stderr)
        return 2
    runs = [
        (d, (d / "best.bt").read_text(encoding="utf-8"), hall_of_fame(d))
        for d in run_dirs(args.study)
    ]
    jobs = [
        (str(d), text, args.validation, args.skip, args.episodes)
        for d, best, hof in runs
        for text in (best, *hof)
    ]
    with ProcessPoolExecutor(args.workers) as pool:
        scores = iter(list(pool.map(score, jobs, chunksize=1)))
    held = f"held-out {args.skip + 1}-{args.episodes}"
    for d, _best, hof in runs:
        champion = next(scores)
        others = [next(scores) for _ in hof]
        if not others:
            print(
                f"{d.name}: champion validation {champion[0]:.0f}, {held} "
                f"{champion[1]:.3f} | empty hall of fame"
            )
            continue
        pick = max(others, key=lambda s: s[0])
        print(
            f"{d.name}: champion validation {champion[0]:.0f}, {held} {champion[1]:.3f} | "
            f"hall of fame ({len(others)}) best on validation {pick[0]:.0f}, {held} "
            f"{pick[1]:.3f} | best {held} in it {max(s[1] for s in others):.3f}"
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
