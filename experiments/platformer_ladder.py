"""The platformer difficulty ladder: held-out success of the look-ahead ceiling, the
hand-written example tree and evolved trees, one row per difficulty, Wilson 95 % intervals.

    python experiments/platformer_ladder.py --out results/reference/platformer_ladder \
        [--difficulties 0 2 5 8] [--episodes 100] [--workers 2] [--runs STUDY_DIR ...]

The levels the ceiling fails are replayed with a larger search (``--retry``): a level either
finishes is completable. Every ``--runs`` folder is searched for run folders (``config.toml``
and ``best.bt``); each run's best tree is played on the held-out levels of its own config's
difficulty, and the runs are grouped by (config name, difficulty). The ceiling and the example
are played here. Results go to ``ladder.json`` and ``ladder.md`` in ``--out``; agent results
are cached in ``ceiling-d<D>.json`` and ``retry-d<D>.json`` (delete them to measure again).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from multiprocessing import get_context
from pathlib import Path
from statistics import median

from evobt.bt.formats import load
from evobt.envs.platformer.env import PlatformerEnv
from evobt.envs.platformer.lookahead import LookaheadAgent, LookaheadOptions
from evobt.evo.analysis.success import SuccessRate, heldout_success, pooled
from evobt.evo.engine import build_env
from evobt.evo.runfolder import RunFolder
from evobt.evo.tables import markdown_table

EXAMPLE = Path(__file__).with_name("platformer_example.bt")
PREDICTIVE = Path(__file__).with_name("platformer_predictive.bt")


def _agent_episodes(args: tuple[int, list[int], LookaheadOptions]) -> list[tuple[int, bool]]:
    difficulty, seeds, options = args
    env = PlatformerEnv(difficulty=difficulty)
    agent = LookaheadAgent(env, options)
    return [(s, agent.run_episode(s).metrics["completed"] >= 0.5) for s in seeds]


def median_text(m: float) -> str:
    """A median of success rates on 100 levels: two decimals, three when it falls between two
    (the median of an even number of runs), never rounded to the next hundredth (0.895 is not
    0.90)."""
    text = f"{m:.3f}"
    return text[:-1] if text.endswith("0") else text


def ceiling(
    difficulty: int, episodes: int, workers: int, options: LookaheadOptions, cache: Path
) -> dict:
    """The look-ahead agent on the first ``episodes`` held-out levels (cached in ``cache``)."""
    if cache.is_file():
        return json.loads(cache.read_text())
    seeds = PlatformerEnv(difficulty=difficulty).seeds("test", episodes)
    chunks = [seeds[i::workers] for i in range(workers)]
    start = time.perf_counter()
    with ProcessPoolExecutor(workers, mp_context=get_context("spawn")) as pool:
        done = [
            r
            for part in pool.map(_agent_episodes, [(difficulty, c, options) for c in chunks])
            for r in part
        ]
    failed = sorted(s for s, ok in done if not ok)
    out = {
        "difficulty": difficulty,
        "options": options.__dict__,
        "successes": len(done) - len(failed),
        "episodes": len(done),
        "failed_seeds": failed,
        "seconds": time.perf_counter() - start,
        "workers": workers,
    }
    cache.write_text(json.dumps(out, indent=2) + "\n")
    return out


def retry(difficulty: int, seeds: list[int], options: LookaheadOptions, cache: Path) -> dict:
    """The levels the ceiling failed, played again with a larger search budget ``options``:
    a level either budget finishes is completable (cached in ``cache``)."""
    if cache.is_file():
        return json.loads(cache.read_text())
    env = PlatformerEnv(difficulty=difficulty)
    agent = LookaheadAgent(env, options)
    start = time.perf_counter()
    finished = [s for s in seeds if agent.run_episode(s).metrics["completed"] >= 0.5]
    out = {
        "difficulty": difficulty,
        "options": options.__dict__,
        "retried_seeds": seeds,
        "finished_seeds": finished,
        "seconds": time.perf_counter() - start,
    }
    cache.write_text(json.dumps(out, indent=2) + "\n")
    return out


def config_kind(cfg: dict) -> str:
    """The ladder's name for a run's config: its initial population (random or seeded, or
    "greedy" for the greedy learner, or "greedy-actions" for it from the actions alone,
    ``init = "actions"``), "-scouts" added with scouting climbs (``learner.scouts``) and
    "-beamN" when they grow N behaviours a step (``learner.scout_beam``), "-polish" with a
    polishing step (``learner.polish_steps``), plus "+predictive" when the env offered the
    predictive conditions."""
    init = cfg["population"]["init"]
    learner = cfg.get("learner", {})
    if learner.get("kind", "gp") == "greedy":
        init = "greedy-actions" if init == "actions" else "greedy"
        if learner.get("scouts", 0):
            init += "-scouts"
            if learner.get("scout_beam", 0):
                init += f"-beam{learner['scout_beam']}"
        if learner.get("polish_steps", 0):
            init += "-polish"
    if cfg["env"].get("predictive", False):
        init += "+predictive"
    return init


def evolved(
    folders: list[Path], episodes: int
) -> dict[tuple[str, int], list[tuple[SuccessRate, int]]]:
    """(:func:`config_kind`, difficulty) -> the held-out success and the generations of each
    finished run's best tree."""
    groups: dict[tuple[str, int], list[tuple[SuccessRate, int]]] = {}
    for root in folders:
        for cfg_file in sorted(root.rglob("config.toml")):
            folder = RunFolder(cfg_file.parent)
            if not (folder.path / "best.bt").is_file():
                continue
            cfg = folder.read_config()
            if int(folder.read_log()[-1]["generation"]) < int(cfg["generations"]):
                continue  # unfinished
            env = build_env(cfg)
            rate = heldout_success(env, load(folder.path / "best.bt", env.vocabulary()), episodes)
            key = (config_kind(cfg), int(cfg["env"].get("difficulty", 2)))
            groups.setdefault(key, []).append((rate, int(cfg["generations"])))
    return groups


LABELS = {
    "random": "evolved from random trees (pooled [Wilson 95 %])",
    "seeded": "evolved from the example (seeded) (pooled [Wilson 95 %])",
    "random+predictive": "evolved from random trees, predictive (pooled [Wilson 95 %])",
    "seeded+predictive": "evolved from the example, predictive (pooled [Wilson 95 %])",
    "greedy": "greedy learner (pooled [Wilson 95 %])",
    "greedy+predictive": "greedy learner, predictive (pooled [Wilson 95 %])",
    "greedy-actions": "greedy learner from the actions (pooled [Wilson 95 %])",
    "greedy-actions+predictive": "greedy learner from the actions, predictive "
    "(pooled [Wilson 95 %])",
    "greedy-actions-scouts+predictive": "greedy learner from the actions, scouting climbs "
    "first, predictive (pooled [Wilson 95 %])",
    "greedy-actions-scouts-polish+predictive": "greedy learner from the actions, scouting "
    "climbs first, the champion polished last, predictive: the default before (pooled "
    "[Wilson 95 %])",
    "greedy-actions-scouts-beam1-polish+predictive": "greedy learner from the actions, 6 "
    "scouting climbs of a beam of 1 first, the champion polished last, predictive: the "
    "default (pooled [Wilson 95 %])",
}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--out", required=True, type=Path)
    p.add_argument("--difficulties", type=int, nargs="+", default=[0, 2, 5, 8])
    p.add_argument("--episodes", type=int, default=100)
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--runs", type=Path, nargs="*", default=[], help="study or run folders")
    p.add_argument("--depth", type=int, default=LookaheadOptions.depth)
    p.add_argument("--repeat", type=int, default=LookaheadOptions.repeat)
    p.add_argument("--beam", type=int, default=LookaheadOptions.beam)
    p.add_argument(
        "--retry",
        default="9,2,10",
        help="depth,repeat,beam of the larger search that replays the levels the ceiling "
        "failed ('' to skip)",
    )
    p.add_argument(
        "--retry-difficulties",
        type=int,
        nargs="*",
        help="replay failed levels only at these difficulties (default: all)",
    )
    a = p.parse_args(argv)
    a.out.mkdir(parents=True, exist_ok=True)
    options = LookaheadOptions(a.depth, a.repeat, a.beam)
    bigger = LookaheadOptions(*map(int, a.retry.split(","))) if a.retry else None
    groups = evolved(a.runs, a.episodes)
    kinds = tuple(LABELS)
    labels = [init for init in kinds if any(k[0] == init for k in groups)]
    rows, data = [], []
    for d in a.difficulties:
        ceil = ceiling(d, a.episodes, a.workers, options, a.out / f"ceiling-d{d}.json")
        ceil_rate = SuccessRate(ceil["successes"], ceil["episodes"])
        completable = "–"
        if bigger is not None and (a.retry_difficulties is None or d in a.retry_difficulties):
            again = retry(d, ceil["failed_seeds"], bigger, a.out / f"retry-d{d}.json")
            ok = ceil["successes"] + len(again["finished_seeds"])
            completable = SuccessRate(ok, ceil["episodes"]).text()
        env = PlatformerEnv(difficulty=d)
        example = heldout_success(env, load(EXAMPLE, env.vocabulary()), a.episodes)
        seeing = PlatformerEnv(difficulty=d, predictive=True)
        hand = heldout_success(seeing, load(PREDICTIVE, seeing.vocabulary()), a.episodes)
        row = [str(d), ceil_rate.text(), completable, example.text(), hand.text()]
        entry = {
            "difficulty": d,
            "ceiling": ceil,
            "completable": completable,
            "example": example.__dict__,
            "predictive_tree": hand.__dict__,
            "evolved": {},
        }
        for label in labels:
            runs = groups.get((label, d), [])
            if not runs:
                row.append("–")
                continue
            rates = [r for r, _g in runs]
            gens = "/".join(str(g) for g in sorted({g for _r, g in runs}))
            both = pooled(rates)
            med = median(r.rate for r in rates)
            runs_word = "run" if len(rates) == 1 else "runs"
            row.append(
                f"{both.text()}; median {median_text(med)}, {len(rates)} {runs_word} × {gens} gen."
            )
            entry["evolved"][label] = [{**r.__dict__, "generations": g} for r, g in runs]
        rows.append(row)
        data.append(entry)
        print(" | ".join(row), flush=True)
    head = [
        "difficulty",
        "look-ahead ceiling",
        "completable (either search budget)",
        "hand-written example",
        "hand-written predictive tree",
    ] + [LABELS[label] for label in labels]
    table = markdown_table(head, rows, align="---")
    (a.out / "ladder.md").write_text(
        f"Held-out success on {a.episodes} levels per difficulty; the ceiling is the "
        f"look-ahead agent (depth {options.depth}, repeat {options.repeat}, beam "
        f"{options.beam}); levels it fails are replayed with a larger search "
        f"({a.retry or 'none'}: depth,repeat,beam) for the 'completable' column.\n\n{table}\n",
        encoding="utf-8",
    )
    (a.out / "ladder.json").write_text(json.dumps(data, indent=2) + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
