"""Shared helpers for engine tests."""

from __future__ import annotations

import csv
from pathlib import Path

from evobt.evo import runfolder
from evobt.evo.config import resolve
from evobt.evo.engine import Evolution


def toy_config(**over):
    raw = {
        "name": "toy",
        "seed": 3,
        "generations": 4,
        "env": {"name": "toy_env:ToyEnv"},
        "population": {"size": 16},
        "evaluation": {"backend": "serial", "test_episodes": 2, "train_episodes": 2},
    }
    for dotted, value in over.items():
        node = raw
        *path, last = dotted.split("__")
        for p in path:
            node = node.setdefault(p, {})
        node[last] = value
    return resolve(raw)


def run_toy(tmp: Path, out: str = "run", generations=None, **over) -> Path:
    cfg = toy_config(**over)
    evo = Evolution(cfg, tmp / out, progress=False)  # validates before making the folder
    runfolder.new_run_dir(cfg, tmp / out)
    evo.run(generations)
    return tmp / out


def log_without_time(run_dir: Path) -> list[dict[str, str]]:
    with open(run_dir / "log.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        r.pop("wall_seconds")
    return rows


def spy_evaluations(monkeypatch, record) -> None:
    """Make the engine call ``record(trees, seeds, evaluations)`` for every group of trees it
    scores on the same seeds, through ``evaluate_trees`` or ``evaluate_groups`` (one call
    per group, after it is scored; ``evaluations``: those run for it, hits not counted)."""
    import evobt.evo.engine as engine

    real_trees, real_groups = engine.evaluate_trees, engine.evaluate_groups

    def trees(trees, seeds, *args, **kw):
        out = real_trees(trees, seeds, *args, **kw)
        record(list(trees), list(seeds), out[1])
        return out

    def groups(groups, *args, **kw):
        out = real_groups(groups, *args, **kw)
        for (ts, seeds), evals in zip(groups, out[1], strict=True):
            record(list(ts), list(seeds), evals)
        return out

    monkeypatch.setattr(engine, "evaluate_trees", trees)
    monkeypatch.setattr(engine, "evaluate_groups", groups)
