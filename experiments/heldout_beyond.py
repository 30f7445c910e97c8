"""Each run's best tree of one or more studies, played on held-out levels beyond those the
study played: levels ``skip + 1`` to ``episodes`` of the env's held-out split (default 101 to
500). A study's held-out success (its first 100 levels) has chosen which config became a
default; these levels have chosen nothing. Prints, per study, each run's rate, their median
[IQR] and the pooled rate with its Wilson 95 % interval.

    python experiments/heldout_beyond.py results/reference/platformer_scouts_study \\
        results/reference/platformer_champion_study [--skip 100] [--episodes 500]
"""

from __future__ import annotations

import argparse
import csv
import statistics
import sys
from pathlib import Path

from evobt.envs.episode import run_episode
from evobt.evo.analysis.replay import load_target
from evobt.evo.analysis.success import SuccessRate, pooled, wilson

ROOT = Path(__file__).resolve().parents[1]


def run_dirs(study: Path) -> list[Path]:
    """The run folders of a study, as its ``runs.csv`` lists them (relative to the repository
    when they do not exist as written)."""
    with open(study / "runs.csv", newline="", encoding="utf-8") as f:
        dirs = [Path(r["run_dir"]) for r in csv.DictReader(f)]
    return [d if d.is_dir() else ROOT / d for d in dirs]


def beyond(run_dir: Path, skip: int, episodes: int) -> SuccessRate:
    """The run's best tree on held-out levels ``skip + 1`` .. ``episodes``."""
    target = load_target(str(run_dir))
    env = target.env
    wins = 0
    seeds = env.seeds("test", episodes)[skip:]
    for seed in seeds:
        wins += int(env.success(run_episode(env, target.tree, seed).metrics) >= 0.5)
    return SuccessRate(wins, len(seeds))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("studies", nargs="+", type=Path)
    ap.add_argument("--skip", type=int, default=100, help="held-out levels the study played")
    ap.add_argument("--episodes", type=int, default=500, help="held-out levels in all")
    args = ap.parse_args(argv)
    if not 0 <= args.skip < args.episodes:
        ap.error(f"--skip {args.skip} must be at least 0 and below --episodes {args.episodes}")
    for study in args.studies:
        if not (study / "runs.csv").is_file():
            print(f"{study}: no runs.csv (not a study folder)", file=sys.stderr)
            return 2
        rates = [beyond(d, args.skip, args.episodes) for d in run_dirs(study)]
        values = [r.rate for r in rates]
        q1, _, q3 = statistics.quantiles(values, n=4, method="inclusive")
        everything = pooled(rates)
        lo, hi = wilson(everything.successes, everything.episodes)
        print(
            f"{study}: levels {args.skip + 1}-{args.episodes}, {len(rates)} runs: "
            + ", ".join(f"{v:.3f}" for v in values)
            + f"; median {statistics.median(values):.3f} [{q1:.3f}, {q3:.3f}]"
            + f"; pooled {everything.rate:.3f} [{lo:.3f}, {hi:.3f}]"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
