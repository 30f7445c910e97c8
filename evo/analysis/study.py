"""Several configs, several seeds each: ``evobt study``.

Each config is run for ``seeds`` seeds (seed = the config's ``seed`` + i, i = 0..N-1) into
``OUT/<config name>/seed-<seed>/``, an ordinary run folder. Runs are spread over a process
pool of whole runs (``workers`` processes); inside a run the fitness evaluations are serial,
so no pool is nested in another. A run depends only on its config and seed, and the serial
backend gives the same results as the process and dask ones, so a study's numbers are the
same whatever ``workers`` is. Running a study again continues it: a run folder that already
holds a checkpoint is resumed (to the configured generations) instead of started anew.

The study folder then gets the comparison plots (``fitness_generation.png``,
``fitness_evaluations.png``), a per-run table ``runs.csv`` and the summary per config
``summary.csv`` / ``summary.md``: median fitness evaluations until the best training fitness
first reached ``threshold`` (runs that never reached it count as infinitely late, so the
median is "not reached" when half the runs or more never got there), final training and
held-out fitness of the best (median and interquartile range) and the best tree's size.
"""

from __future__ import annotations

import json
import math
import os
from collections.abc import Callable, Sequence
from concurrent.futures import as_completed
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np
from evobt.bt.formats import load
from evobt.bt.nodes import Node, size
from evobt.evo.analysis.success import SuccessRate, heldout_success, pooled
from evobt.evo.backends import process_pool, stop_pool
from evobt.evo.engine import build_env
from evobt.evo.tables import csv_text, markdown_table


@dataclass(frozen=True)
class RunSpec:
    """One run of a study: config file, overrides (seed and serial evaluation included),
    run folder and label."""

    config: str
    overrides: tuple[str, ...]
    run_dir: str
    label: str
    seed: int


@dataclass(frozen=True)
class RunRow:
    """The numbers of one finished run (NaN when not available)."""

    label: str
    seed: int
    run_dir: str
    generations: int
    total_evaluations: float
    evaluations_to_threshold: float
    final_best: float
    final_heldout: float
    final_size: float
    wall_seconds: float
    heldout_success: float = math.nan
    heldout_successes: int = 0
    success_episodes: int = 0
    simplified_size: float = math.nan


def plan_study(
    configs: Sequence[str | Path],
    seeds: int,
    out_dir: str | Path,
    overrides: Sequence[str] = (),
) -> list[RunSpec]:
    """The runs of a study, config by config and seed by seed. Validates every config."""
    from evobt.evo.config import load_config

    if seeds < 1:
        raise ValueError(f"--seeds must be >= 1, got {seeds}")
    if not configs:
        raise ValueError("no config given")
    specs: list[RunSpec] = []
    labels: dict[str, str] = {}
    for path in configs:
        if not Path(path).is_file():
            raise FileNotFoundError(f"{path}: no such config file")
        cfg = load_config(path, list(overrides))
        label = cfg["name"]
        if label in labels:
            raise ValueError(
                f"{path} and {labels[label]} are both named {label!r}: give each config of a "
                'study its own name = "..."'
            )
        labels[label] = str(path)
        for i in range(seeds):
            seed = cfg["seed"] + i
            specs.append(
                RunSpec(
                    config=str(path),
                    overrides=(*overrides, f"seed={seed}", 'evaluation.backend="serial"'),
                    run_dir=str(Path(out_dir) / label / f"seed-{seed}"),
                    label=label,
                    seed=seed,
                )
            )
    return specs


def check_run_folder(spec: RunSpec) -> bool:
    """Whether ``spec``'s run folder holds a run already (to continue); raises
    FileExistsError naming the folder when that run is not one of this very config
    (``generations`` aside, which says where to stop) or cannot be continued. A study run
    again into its folder with other settings is refused so, instead of reporting the old
    runs under the new settings."""
    from evobt.evo.checkpoint import config_digest
    from evobt.evo.config import load_config
    from evobt.evo.runfolder import CONFIG, RunFolder

    d = Path(spec.run_dir)
    if not (d / CONFIG).is_file():
        return False
    folder = RunFolder(d)
    if config_digest(folder.read_config()) != config_digest(
        load_config(spec.config, list(spec.overrides))
    ):
        given = "".join(
            f" --set {o}" for o in spec.overrides[:-2] if not o.startswith("generations=")
        )
        raise FileExistsError(
            f"{d} holds a run of other settings than {spec.config}{given}: run the study as "
            "it was started (its study.json lists the configs and overrides), or into a new "
            "--out"
        )
    if not (folder.has_checkpoint() or folder.in_first_generation()):
        raise FileExistsError(
            f"{d}: no checkpoint, but a log of {folder.logged_generations()} generation(s): "
            f"the run cannot be continued; continue the study into a new --out, or start that "
            f"run again with 'evobt resume --restart {d}'"
        )
    return True


def run_one(spec: RunSpec) -> str:
    """Run (or continue) one run of a study in this process; returns its run folder.

    A folder that holds a run of this config already (:func:`check_run_folder`) is
    continued: from its checkpoint, or from generation 0 when the run was stopped before its
    first checkpoint (a kill in generation 0 loses only that generation)."""
    from evobt.evo.config import load_config
    from evobt.evo.engine import Evolution
    from evobt.evo.runfolder import RunFolder

    cfg = load_config(spec.config, list(spec.overrides))
    d = Path(spec.run_dir)
    if check_run_folder(spec):
        evo = Evolution.resume(d, progress=False)
        evo.set_evaluation(backend="serial")
        evo.run(cfg["generations"])
        return str(d)
    evo = Evolution(cfg, None, progress=False)
    evo.folder = RunFolder.create(cfg, d)  # claimed (locked) until the run ends
    evo.run()
    return str(d)


def run_all(
    specs: Sequence[RunSpec],
    workers: int = 0,
    echo: Callable[[str], None] | None = None,
) -> None:
    """Run ``specs`` over ``workers`` processes (0: all cores; 1: here, one after another)."""
    if workers < 0:
        raise ValueError(f"--workers must be >= 0 (0: all cores), got {workers}")
    say = echo or (lambda _m: None)
    n = len(specs)
    workers = min(n, workers or os.cpu_count() or 1)
    if workers <= 1:
        for k, s in enumerate(specs, 1):
            run_one(s)
            say(f"study: {k}/{n} done: {s.label} seed {s.seed}")
        return
    pool = process_pool(workers)  # its workers exit when this process dies
    try:
        futures = {pool.submit(run_one, s): s for s in specs}
        for k, fut in enumerate(as_completed(futures), 1):
            s = futures[fut]
            fut.result()  # re-raise a failed run's error here
            say(f"study: {k}/{n} done: {s.label} seed {s.seed}")
    except BaseException:  # a failed run, Ctrl-C, SIGTERM: end the other runs now
        stop_pool(pool)
        raise
    pool.shutdown(wait=True)


def run_row(spec: RunSpec, threshold: float | None, success_episodes: int = 0) -> RunRow:
    """The numbers of a finished run. The run's best tree is the validation champion where the
    run had one; ``success_episodes`` > 0 plays it on that many held-out episodes."""
    from evobt.bt.simplify import simplify
    from evobt.evo.analysis.plot import load_run
    from evobt.evo.runfolder import BEST, RunFolder

    log = load_run(spec.run_dir, spec.label).columns
    folder = RunFolder(spec.run_dir)
    tree = load(folder.require(BEST))  # errors name the file, line and column
    success: dict[str, Any] = {"simplified_size": float(size(simplify(tree)))}
    if success_episodes:
        rate = heldout_success(build_env(folder.read_config()), tree, success_episodes)
        if rate is not None:
            success.update(
                heldout_success=rate.rate,
                heldout_successes=rate.successes,
                success_episodes=rate.episodes,
            )
    heldout = log.get("champion_heldout", log.get("heldout_best", np.array([math.nan])))
    sizes = log.get("champion_size", log["best_size"])
    best = log["best_fitness"]
    reached = np.flatnonzero(best >= threshold) if threshold is not None else np.array([])
    return RunRow(
        label=spec.label,
        seed=spec.seed,
        run_dir=spec.run_dir,
        generations=int(log["generation"][-1]),
        total_evaluations=float(log["total_evaluations"][-1]),
        evaluations_to_threshold=(
            float(log["total_evaluations"][reached[0]]) if len(reached) else math.nan
        ),
        final_best=float(best[-1]),
        final_heldout=float(heldout[-1]),
        final_size=float(sizes[-1]),
        wall_seconds=float(np.nansum(log.get("wall_seconds", np.array([0.0])))),
        **success,
    )


def _quartiles(values: Sequence[float]) -> tuple[float, float, float]:
    v = np.array([x for x in values if not math.isnan(x)], dtype=float)
    if len(v) == 0:
        return math.nan, math.nan, math.nan
    q1, med, q3 = np.percentile(v, [25, 50, 75])
    return float(med), float(q1), float(q3)


def summarise(
    rows: Sequence[RunRow],
    threshold: float | None,
    reference: SuccessRate | None = None,
) -> list[dict[str, Any]]:
    """One summary row per label (see the module docstring). With held-out success rates:
    their median [IQR], the pooled rate with its Wilson 95 % interval, and (given the
    ``reference`` tree's rate on the same episodes) how many runs beat it."""
    out = []
    labels = list(dict.fromkeys(r.label for r in rows))
    for label in labels:
        rs = [r for r in rows if r.label == label]
        row: dict[str, Any] = {"config": label, "runs": len(rs)}
        if threshold is not None:
            late = [
                math.inf if math.isnan(r.evaluations_to_threshold) else r.evaluations_to_threshold
                for r in rs
            ]
            med = float(np.median(late))
            row["threshold"] = threshold
            row["reached"] = sum(not math.isnan(r.evaluations_to_threshold) for r in rs)
            row["median_evaluations_to_threshold"] = med if math.isfinite(med) else math.nan
        for key, attr in (
            ("final_best", "final_best"),
            ("final_heldout", "final_heldout"),
            ("best_size", "final_size"),
        ):
            med, q1, q3 = _quartiles([getattr(r, attr) for r in rs])
            row[f"{key}_median"], row[f"{key}_q1"], row[f"{key}_q3"] = med, q1, q3
        rated = [r for r in rs if r.success_episodes]
        if rated:
            med, q1, q3 = _quartiles([r.heldout_success for r in rated])
            row["success_median"], row["success_q1"], row["success_q3"] = med, q1, q3
            both = pooled([SuccessRate(r.heldout_successes, r.success_episodes) for r in rated])
            row["success_pooled"] = both.rate
            row["success_wilson_low"], row["success_wilson_high"] = both.interval
            row["success_episodes"] = rated[0].success_episodes
            if reference is not None:
                row["runs_above_reference"] = sum(r.heldout_success > reference.rate for r in rated)
        med, q1, q3 = _quartiles([r.simplified_size for r in rs])
        row["simplified_size_median"], row["simplified_size_q1"], row["simplified_size_q3"] = (
            med,
            q1,
            q3,
        )
        row["generations"] = min(r.generations for r in rs)
        row["median_total_evaluations"] = float(np.median([r.total_evaluations for r in rs]))
        out.append(row)
    return out


def _cell(v: Any) -> str:
    if isinstance(v, float):
        return "" if math.isnan(v) else f"{v:.6g}"
    return str(v)


def to_csv(rows: Sequence[dict[str, Any]]) -> str:
    """Rows of dicts as CSV (NaN as an empty cell)."""
    return csv_text(rows, cell=_cell)


def _fmt(v: float, digits: int = 3) -> str:
    return "–" if math.isnan(v) else f"{v:.{digits}f}"


def to_markdown(
    summary: Sequence[dict[str, Any]],
    threshold: float | None,
    reference: SuccessRate | None = None,
) -> str:
    """The summary as a markdown table with medians and [interquartile ranges]; success
    columns when the runs have held-out success rates."""
    rated = any("success_median" in s for s in summary)
    head = ["config", "runs"]
    if threshold is not None:
        head.append(f"median evaluations to fitness ≥ {threshold:g} (reached)")
    head += [
        "final training fitness [IQR]",
        "final held-out fitness [IQR]",
        "best tree size [IQR]",
    ]
    if rated:
        n = next(s["success_episodes"] for s in summary if "success_episodes" in s)
        head += [
            f"held-out success, {n} levels [IQR]",
            "pooled success [Wilson 95 %]",
            "simplified size [IQR]",
        ]
        if reference is not None:
            head.append(f"runs above the reference ({reference.text()})")
    head.append("generations")
    lines = []
    for s in summary:
        cells = [f"`{s['config']}`", str(s["runs"])]
        if threshold is not None:
            med = s["median_evaluations_to_threshold"]
            first = "not reached" if math.isnan(med) else f"{med:.0f}"
            cells.append(f"{first} ({s['reached']}/{s['runs']})")
        for key, digits in (("final_best", 3), ("final_heldout", 3), ("best_size", 0)):
            med, q1, q3 = s[f"{key}_median"], s[f"{key}_q1"], s[f"{key}_q3"]
            cells.append(f"{_fmt(med, digits)} [{_fmt(q1, digits)}, {_fmt(q3, digits)}]")
        if rated:
            if "success_median" in s:
                cells.append(
                    f"{_fmt(s['success_median'], 2)} "
                    f"[{_fmt(s['success_q1'], 2)}, {_fmt(s['success_q3'], 2)}]"
                )
                cells.append(
                    f"{_fmt(s['success_pooled'], 3)} [{_fmt(s['success_wilson_low'], 3)}, "
                    f"{_fmt(s['success_wilson_high'], 3)}]"
                )
            else:
                cells += ["–", "–"]
            med, q1, q3 = (s[f"simplified_size_{k}"] for k in ("median", "q1", "q3"))
            cells.append(f"{_fmt(med, 0)} [{_fmt(q1, 0)}, {_fmt(q3, 0)}]")
            if reference is not None:
                cells.append(f"{s.get('runs_above_reference', '–')}/{s['runs']}")
        cells.append(str(s["generations"]))
        lines.append(cells)
    return markdown_table(head, lines, align="---") + "\n"


@dataclass(frozen=True)
class StudyResult:
    """Paths a study wrote, and its per-run and per-config rows."""

    out_dir: Path
    runs: list[RunRow]
    summary: list[dict[str, Any]]
    files: list[Path]


def report(
    specs: Sequence[RunSpec],
    out_dir: str | Path,
    threshold: float | None = None,
    success_episodes: int = 0,
    reference: Node | None = None,
) -> StudyResult:
    """Write the plots and tables of finished runs into ``out_dir``. ``success_episodes`` > 0
    plays each run's best tree (and the ``reference`` tree, if given, in the first run's env)
    on that many held-out episodes."""
    from evobt.evo.analysis.plot import plot_runs
    from evobt.evo.runfolder import RunFolder

    out = Path(out_dir)
    rows = [run_row(s, threshold, success_episodes) for s in specs]
    ref_rate = None
    if reference is not None and success_episodes and specs:
        env = build_env(RunFolder(specs[0].run_dir).read_config())
        ref_rate = heldout_success(env, reference, success_episodes)
    summary = summarise(rows, threshold, ref_rate)
    dirs = [s.run_dir for s in specs]
    labels = [s.label for s in specs]
    files = [
        plot_runs(dirs, out / "fitness_generation.png", labels=labels, threshold=threshold),
        plot_runs(
            dirs,
            out / "fitness_evaluations.png",
            labels=labels,
            x="evaluations",
            threshold=threshold,
        ),
    ]
    for name, text in (
        ("runs.csv", to_csv([asdict(r) for r in rows])),
        ("summary.csv", to_csv(summary)),
        ("summary.md", to_markdown(summary, threshold, ref_rate)),
    ):
        (out / name).write_text(text, encoding="utf-8")
        files.append(out / name)
    return StudyResult(out, rows, summary, files)


def check_reference(reference: Node, spec: RunSpec, overrides: Sequence[str]) -> None:
    """Raise ValueError, before any run, when the reference tree cannot play in the env it is
    scored in (the first config's): a leaf that env does not have."""
    from evobt.bt.nodes import leaf_names
    from evobt.evo.config import load_config

    names = set(build_env(load_config(spec.config, list(overrides))).vocabulary().names)
    missing = sorted({n for n in leaf_names(reference) if n not in names})
    if missing:
        raise ValueError(
            f"--reference: leaf {missing[0]!r} (of {len(missing)} unknown) is not in the "
            f"vocabulary of {spec.config}'s environment, where the reference is scored; "
            "give a tree of that environment's leaves, or no --reference"
        )


def run_study(
    configs: Sequence[str | Path],
    seeds: int,
    out_dir: str | Path,
    *,
    threshold: float | None = None,
    workers: int = 0,
    overrides: Sequence[str] = (),
    echo: Callable[[str], None] | None = None,
    success_episodes: int = 0,
    reference: Node | None = None,
) -> StudyResult:
    """Run every config for ``seeds`` seeds into ``out_dir`` and write the comparison
    (held-out success of each run's best tree on ``success_episodes`` episodes, and of the
    ``reference`` tree)."""
    specs = plan_study(configs, seeds, out_dir, overrides)
    if reference is not None and success_episodes and specs:
        check_reference(reference, specs[0], overrides)
    for spec in specs:  # a folder of other settings is refused before study.json is written
        check_run_folder(spec)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    (out / "study.json").write_text(
        json.dumps(
            {
                "configs": [str(c) for c in configs],
                "seeds": seeds,
                "threshold": threshold,
                "overrides": list(overrides),
                "runs": [s.run_dir for s in specs],
            },
            indent=2,
        )
        + "\n",
        encoding="utf-8",
    )
    run_all(specs, workers, echo)
    return report(specs, out, threshold, success_episodes, reference)
