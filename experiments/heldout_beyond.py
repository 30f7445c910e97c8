"""Each run's best tree of one or more studies, played on held-out levels beyond those the
study played: levels ``skip + 1`` to ``episodes`` of the env's held-out split (default 101 to
500). A study's held-out success (its first 100 levels) has chosen which config became a
default; these levels have chosen nothing. Prints, per study, each run's rate, their median
[IQR] and the pooled rate with its Wilson 95 % interval. With ``--blocks N`` it plays levels 1
to ``episodes`` instead, and prints the median [IQR] over the runs of each block of N levels
and the mean of those medians: how much a study's median on one block of 100 levels (what its
table reports) owes to that block.

    python experiments/heldout_beyond.py results/reference/platformer_scouts_study \\
        results/reference/platformer_champion_study [--skip 100] [--episodes 500]
    python experiments/heldout_beyond.py results/reference/platformer_polish_contrast_study \\
        --blocks 100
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


def outcomes(run_dir: Path, skip: int, episodes: int) -> list[bool]:
    """Whether the run's best tree completes each held-out level ``skip + 1`` ..
    ``episodes``, in order."""
    target = load_target(str(run_dir))
    env = target.env
    seeds = env.seeds("test", episodes)[skip:]
    return [env.success(run_episode(env, target.tree, seed).metrics) >= 0.5 for seed in seeds]


def beyond(run_dir: Path, skip: int, episodes: int) -> SuccessRate:
    """The run's best tree on held-out levels ``skip + 1`` .. ``episodes``."""
    won = outcomes(run_dir, skip, episodes)
    return SuccessRate(sum(won), len(won))


def median_iqr(values: list[float]) -> str:
    """``median [q1, q3]`` (inclusive quartiles), three decimals."""
    q1, _, q3 = statistics.quantiles(values, n=4, method="inclusive")
    return f"{statistics.median(values):.3f} [{q1:.3f}, {q3:.3f}]"


def print_blocks(study: Path, episodes: int, size: int) -> None:
    """Per block of ``size`` held-out levels (1 .. ``episodes``), the runs' median [IQR];
    then the mean of the blocks' medians."""
    won = [outcomes(d, 0, episodes) for d in run_dirs(study)]
    medians = []
    for start in range(0, episodes, size):
        end = min(start + size, episodes)
        rates = [sum(w[start:end]) / (end - start) for w in won]
        medians.append(statistics.median(rates))
        print(f"{study}: levels {start + 1}-{end}, {len(won)} runs: median {median_iqr(rates)}")
    print(f"{study}: mean of the {len(medians)} blocks' medians {statistics.fmean(medians):.3f}")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("studies", nargs="+", type=Path)
    ap.add_argument("--skip", type=int, default=100, help="held-out levels the study played")
    ap.add_argument("--episodes", type=int, default=500, help="held-out levels in all")
    ap.add_argument(
        "--blocks",
        type=int,
        default=0,
        help="play levels 1 to --episodes (no --skip) in blocks of this size",
    )
    args = ap.parse_args(argv)
    if not args.blocks and not 0 <= args.skip < args.episodes:
        ap.error(f"--skip {args.skip} must be at least 0 and below --episodes {args.episodes}")
    if not 0 <= args.blocks <= args.episodes:
        ap.error(f"--blocks {args.blocks} must be from 0 (off) to --episodes {args.episodes}")
    for study in args.studies:
        if not (study / "runs.csv").is_file():
            print(f"{study}: no runs.csv (not a study folder)", file=sys.stderr)
            return 2
        if args.blocks:
            print_blocks(study, args.episodes, args.blocks)
            continue
        rates = [beyond(d, args.skip, args.episodes) for d in run_dirs(study)]
        values = [r.rate for r in rates]
        everything = pooled(rates)
        lo, hi = wilson(everything.successes, everything.episodes)
        print(
            f"{study}: levels {args.skip + 1}-{args.episodes}, {len(rates)} runs: "
            + ", ".join(f"{v:.3f}" for v in values)
            + f"; median {median_iqr(values)}"
            + f"; pooled {everything.rate:.3f} [{lo:.3f}, {hi:.3f}]"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
