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
