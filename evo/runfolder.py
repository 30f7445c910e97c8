"""The run folder: what a run leaves for the researcher, written after every generation.

``results/<name>/`` holds ``config.toml`` (the resolved config), ``log.csv`` (one row per
generation), ``best.bt`` / ``best.json`` / ``best.xml`` (the best tree as text, JSON and
BehaviorTree.CPP v4 XML), ``best_simplified.bt`` (the same behaviour, simplified),
``hall_of_fame.csv``, ``pareto.csv`` (two-objective mode),
``checkpoint.pkl`` and, when an evaluation failed, ``failed_tree.bt`` with ``failure.txt``.
Every file is replaced atomically.
"""

from __future__ import annotations

import contextlib
import csv
import io
import math
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import TYPE_CHECKING, Any

from evobt.bt.formats import dump
from evobt.bt.simplify import simplify
from evobt.bt.text import to_text
from evobt.evo.checkpoint import write_atomic
from evobt.evo.config import ConfigError, resolve, to_toml
from evobt.evo.genome import to_tree

if TYPE_CHECKING:
    from evobt.bt.nodes import Node
    from evobt.evo.engine import Evolution
    from evobt.evo.evaluation import EvaluationError

CONFIG = "config.toml"
LOG = "log.csv"


def new_run_dir(cfg: dict[str, Any], out: str | Path | None, root: str | Path = "results") -> Path:
    """Create the run folder. ``out`` given: it must not exist yet (or be empty). Otherwise
    ``root/<name>``, or ``root/<name>-2``, ``-3``... when taken: never overwritten."""
    if out is not None:
        path = Path(out)
        if path.exists() and not path.is_dir():
            raise FileExistsError(f"--out {path} is a file: expected a new or empty folder")
        if path.exists() and any(path.iterdir()):
            raise FileExistsError(
                f"{path} exists and is not empty: choose another --out, or continue that run "
                f"with 'evobt resume {path}'"
            )
        path.mkdir(parents=True, exist_ok=True)
    else:
        base = Path(root) / cfg["name"]
        path, n = base, 1
        while path.exists():
            n += 1
            path = base.with_name(f"{base.name}-{n}")
        path.mkdir(parents=True)
    write_atomic(path / CONFIG, to_toml(cfg))
    return path


def read_config(run_dir: str | Path) -> dict[str, Any]:
    """The resolved config a run folder was started with."""
    import tomllib

    path = Path(run_dir) / CONFIG
    if not path.is_file():
        raise ConfigError(f"{run_dir}: no {CONFIG}; is this an evobt run folder?")
    try:
        raw = tomllib.loads(path.read_text(encoding="utf-8"))
    except tomllib.TOMLDecodeError as e:
        raise ConfigError(f"{path}: invalid TOML: {e}") from None
    return resolve(raw, source=str(path))


def _csv(rows: list[dict[str, Any]], fields: list[str]) -> str:
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=fields, lineterminator="\n")
    w.writeheader()
    for r in rows:
        w.writerow({k: _fmt(r.get(k)) for k in fields})
    return buf.getvalue()


def _fmt(v: Any) -> Any:
    if isinstance(v, float):
        return "" if math.isnan(v) else repr(v)
    return v


def _tree_formats(tree: Node, evo: Evolution) -> dict[str, str]:
    out = {"best.bt": to_text(tree, indent=2) + "\n"}
    out["best.json"] = dump(tree, "json", evo.vocabulary)
    out["best.xml"] = dump(tree, "xml", evo.vocabulary)
    # the same behaviour, easier to read: GP's nested Seq2/Fb2 flattened, dead branches gone
    out["best_simplified.bt"] = to_text(simplify(tree, evo.vocabulary), indent=2) + "\n"
    return out


def write_generation(evo: Evolution, best_tree: Node, row: dict[str, Any]) -> None:
    """Rewrite the log, best tree and hall of fame after a generation."""
    d = evo.run_dir
    write_atomic(d / LOG, _csv(list(evo.logbook), list(evo.logbook.header)))
    for name, text in _tree_formats(best_tree, evo).items():
        write_atomic(d / name, text)
    fields = ["rank", "fitness", "objective", "size", "tree"]

    def rows(inds: list[Any]) -> list[dict[str, Any]]:
        return [
            {
                "rank": i + 1,
                "fitness": evo._task_of(ind),
                "objective": float("nan") if evo.multi else ind.fitness.values[0],
                "size": len(ind),
                "tree": to_text(to_tree(ind)),
            }
            for i, ind in enumerate(inds)
        ]

    write_atomic(d / "hall_of_fame.csv", _csv(rows(list(evo.hof)), fields))
    if evo.pareto is not None:
        write_atomic(d / "pareto.csv", _csv(rows(list(evo.pareto)), fields))


def save_failure(run_dir: Path, err: EvaluationError) -> None:
    """Keep the tree whose evaluation raised, and the traceback, in the run folder."""
    write_atomic(Path(run_dir) / "failed_tree.bt", err.tree_text + "\n")
    write_atomic(
        Path(run_dir) / "failure.txt",
        f"tree: {err.tree_text}\nseeds: {list(err.seeds)}\n\n{err.error}",
    )


def read_log(run_dir: str | Path) -> list[dict[str, float]]:
    """The log of a run folder as a list of rows of floats (empty cells are NaN)."""
    path = Path(run_dir) / LOG
    if not path.is_file():
        raise FileNotFoundError(f"{run_dir}: no {LOG}; is this an evobt run folder?")
    with open(path, newline="", encoding="utf-8") as f:
        return [
            {k: (float(v) if v != "" else float("nan")) for k, v in r.items()}
            for r in csv.DictReader(f)
        ]


class _NoBar:
    def update(self, n: int = 1) -> None:
        pass


@contextlib.contextmanager
def progress_bar(
    total: int, desc: str, enabled: bool | None, best: float | None = None
) -> Iterator[Any]:
    """A tqdm bar of one generation's evaluations on a terminal (ETA, evaluations per second,
    the best fitness so far); silent when not a terminal or disabled."""
    if enabled is None:
        enabled = sys.stderr.isatty()
    if not enabled or total == 0:
        yield _NoBar()
        return
    from tqdm import tqdm

    with tqdm(total=total, desc=desc, unit="eval", leave=False, dynamic_ncols=True) as bar:
        if best is not None:
            bar.set_postfix(best=f"{best:.3f}")
        yield bar
