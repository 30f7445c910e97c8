"""The run folder: what a run leaves for the researcher, written after every generation.

``results/<name>/`` holds ``config.toml`` (the resolved config), ``log.csv`` (one row per
generation), ``best.bt`` / ``best.json`` / ``best.xml`` (the best tree as text, JSON and
BehaviorTree.CPP v4 XML), ``best_simplified.bt`` (the same behaviour, simplified),
``hall_of_fame.csv``, ``pareto.csv`` (two-objective mode),
``checkpoint.json`` and, when an evaluation failed, ``failed_tree.bt`` with ``failure.txt``.
Every file is replaced atomically. ``.evobt.lock`` is locked (``flock``) by the one process
writing the folder, for the life of its run: a second run, resume or study of the folder is
refused, and a killed run leaves no stale lock.

:class:`RunFolder` is the one place that knows these names: it reads and writes every file,
and :meth:`RunFolder.require` is the one "is this a run folder" check. It knows nothing of the
engine: the engine hands it a :class:`GenerationRecord` of plain values after each generation.
"""

from __future__ import annotations

import contextlib
import csv
import os
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from evobt.bt.errors import TreeError
from evobt.bt.formats import dump
from evobt.bt.simplify import simplify
from evobt.bt.text import to_text
from evobt.evo import checkpoint
from evobt.evo.checkpoint import write_atomic
from evobt.evo.config import ConfigError, read_toml, resolve, to_toml
from evobt.evo.tables import csv_text

if TYPE_CHECKING:
    from evobt.bt.nodes import Node
    from evobt.bt.vocabulary import Vocabulary
    from evobt.evo.evaluation import EvaluationError

CONFIG = "config.toml"
LOG = "log.csv"
BEST = "best.bt"
HALL_OF_FAME = "hall_of_fame.csv"
PARETO = "pareto.csv"
#: held (an exclusive lock, released when the process ends, however it ends) by the one
#: process writing the folder
LOCK = ".evobt.lock"
#: the files written atomically (temp file, then rename) into a run folder
_WRITTEN = frozenset(
    {CONFIG, LOG, BEST, HALL_OF_FAME, PARETO, checkpoint.CHECKPOINT, "best.json", "best.xml"}
    | {"best_simplified.bt", "failed_tree.bt", "failure.txt"}
)
#: the name of write_atomic's temp file for a file of the folder (tempfile.mkstemp's suffix)
_TEMP_FILE = re.compile(r"^\.(.+)\.[a-z0-9_]{8}$")
#: the columns of hall_of_fame.csv and pareto.csv
RANK_FIELDS = ("rank", "fitness", "objective", "size", "tree")


@dataclass(frozen=True)
class GenerationRecord:
    """What the engine hands the run folder after a generation: the whole log so far, the
    best tree, and the ranked rows (:data:`RANK_FIELDS`) of the hall of fame and Pareto front
    (None in single-objective mode)."""

    log: Sequence[Mapping[str, Any]]
    log_fields: Sequence[str]
    best_tree: Node
    vocabulary: Vocabulary
    hall_of_fame: Sequence[Mapping[str, Any]]
    pareto: Sequence[Mapping[str, Any]] | None


class FolderBusy(FileExistsError):
    """A run folder another living process is writing."""


class RunFolder:
    """One run's folder (see the module docstring); ``path`` need not exist yet."""

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        self._lock: Any = None  # the open lock file while this process writes the folder

    def __repr__(self) -> str:
        return f"RunFolder({str(self.path)!r})"

    # -- creating and recognising -----------------------------------------------------------

    @classmethod
    def create(
        cls, cfg: Mapping[str, Any], out: str | Path | None, root: str | Path = "results"
    ) -> RunFolder:
        """Create the run folder and write its config. ``out`` given: it must not exist yet
        (or be empty). Otherwise ``root/<name>``, or ``root/<name>-2``, ``-3``... when taken:
        never overwritten."""
        if out is not None:
            path = Path(out)
            if path.exists() and not path.is_dir():
                raise FileExistsError(f"--out {path} is a file: expected a new or empty folder")
            path.mkdir(parents=True, exist_ok=True)
            folder = cls(path)
            folder.lock()  # then the emptiness check cannot race with another run's
            if any(p.name != LOCK for p in path.iterdir()):
                folder.unlock()
                raise FileExistsError(
                    f"{path} exists and is not empty: choose another --out, or continue that "
                    f"run with 'evobt resume {path}'"
                )
        else:
            base = Path(root) / cfg["name"]
            base.parent.mkdir(parents=True, exist_ok=True)
            n = 1
            while True:  # mkdir claims a name atomically: two runs never share a folder
                path = base if n == 1 else base.with_name(f"{base.name}-{n}")
                try:
                    path.mkdir()
                    break
                except FileExistsError:
                    n += 1
            folder = cls(path)
            folder.lock()
        write_atomic(path / CONFIG, to_toml(cfg))
        return folder

    def lock(self) -> None:
        """Claim this folder for this process until it ends (or :meth:`unlock`); a folder
        another living process has claimed is refused with :class:`FolderBusy`. The lock is
        the OS's (``flock``), so a killed run leaves no stale lock. Where ``flock`` does not
        exist (Windows) this does nothing."""
        if self._lock is not None or not self.path.is_dir():
            return
        try:
            import fcntl
        except ImportError:  # pragma: no cover - not on POSIX
            return
        f = open(self.path / LOCK, "a+")  # noqa: SIM115 - held open for the life of the run
        try:
            fcntl.flock(f.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            f.close()
            raise FolderBusy(
                f"{self.path}: another evobt process is writing this run folder (a run, "
                "resume or study in progress); wait for it to end, or use another folder"
            ) from None
        f.seek(0)
        f.truncate()
        f.write(f"{os.getpid()}\n")
        f.flush()
        self._lock = f
        self._remove_stale_temp_files()

    def _remove_stale_temp_files(self) -> None:
        """Delete what a writer killed in the middle of :func:`write_atomic` left: its temp
        files (``.<name>.<8 characters>``) of this folder's own files, in a run folder (one
        with a ``config.toml``: a folder ``run --out`` is given is refused, not cleaned). Only
        the process holding the lock writes here, so none of them is in use."""
        if not (self.path / CONFIG).is_file():
            return
        for p in self.path.iterdir():
            m = _TEMP_FILE.match(p.name)
            if m and m.group(1) in _WRITTEN and p.is_file():
                p.unlink(missing_ok=True)

    def unlock(self) -> None:
        """Release :meth:`lock` (the end of the process releases it too)."""
        if self._lock is not None:
            self._lock.close()
            self._lock = None

    def require(
        self,
        name: str,
        error: type[Exception] = FileNotFoundError,
        *,
        made_by: bool = False,
        hint: bool = False,
    ) -> Path:
        """The path of file ``name`` in this folder; when it is missing, ``error`` saying
        "<folder>: no <name>; is this an evobt run folder?" (``made_by``: "... (made by
        'evobt run')?"; ``hint``: naming the run folders inside, for a study folder)."""
        p = self.path / name
        if not p.is_file():
            tail = " (made by 'evobt run')?" if made_by else "?"
            more = inner_runs_hint(self.path) if hint else ""
            raise error(f"{self.path}: no {name}; is this an evobt run folder{tail}{more}")
        return p

    # -- reading ----------------------------------------------------------------------------

    def read_config(self) -> dict[str, Any]:
        """The resolved config the run was started with."""
        path = self.require(CONFIG, ConfigError)
        return resolve(read_toml(path), source=str(path))

    def read_log(self) -> list[dict[str, float]]:
        """The log as a list of rows of floats (empty cells are NaN). A row that is not one
        number per column raises ValueError naming the file, the line and the column."""
        path = self.require(LOG)
        rows = []
        with open(path, newline="", encoding="utf-8") as f:
            reader = csv.DictReader(f)
            for r in reader:
                line = reader.line_num
                if None in r or None in r.values():  # more or fewer cells than the header
                    n = sum(v is not None for k, v in r.items() if k is not None)
                    n += len(r.get(None) or ())
                    raise ValueError(
                        f"{path}:{line}: {n} cells, but the header names "
                        f"{len(reader.fieldnames or ())} columns"
                    )
                row = {}
                for k, v in r.items():
                    try:
                        row[k] = float(v) if v != "" else float("nan")
                    except ValueError:
                        raise ValueError(
                            f"{path}:{line}: column {k!r} = {v!r}: expected a number"
                        ) from None
                rows.append(row)
        return rows

    def logged_generations(self) -> int:
        """How many generations ``log.csv`` has rows for (0 without a log)."""
        path = self.path / LOG
        if not path.is_file():
            return 0
        rows = [r for r in path.read_bytes().splitlines() if r.strip()]
        return max(0, len(rows) - 1)

    def in_first_generation(self) -> bool:
        """Whether the run was stopped before its first checkpoint: no checkpoint, and a log of
        at most generation 0 (the log and best trees are written just before the checkpoint,
        so a kill between them leaves generation 0 logged). Such a run starts again from
        generation 0 and loses only the generation in flight."""
        return not self.has_checkpoint() and self.logged_generations() <= 1

    def best_text(self) -> str:
        """The text of ``best.bt``."""
        return (self.path / BEST).read_text(encoding="utf-8")

    def has_checkpoint(self) -> bool:
        return checkpoint.has_checkpoint(self.path)

    def load_checkpoint(self, *, allow_pickle: bool = False) -> dict[str, Any]:
        """The state the last generation left (see :mod:`evobt.evo.checkpoint`; an older
        evobt's pickle only with ``allow_pickle``)."""
        if not self.has_checkpoint():
            self.require(checkpoint.CHECKPOINT)
        return checkpoint.load_checkpoint(self.path, allow_pickle=allow_pickle)

    # -- writing ----------------------------------------------------------------------------

    def write_generation(self, record: GenerationRecord) -> None:
        """Rewrite the log, best tree and hall of fame after a generation."""
        d = self.path
        write_atomic(d / LOG, csv_text(record.log, record.log_fields))
        files = tree_files(record.best_tree, record.vocabulary)
        for name, text in files.items():
            write_atomic(d / name, text)
        if "best.xml" not in files:  # not exportable: no stale XML of an earlier best tree
            (d / "best.xml").unlink(missing_ok=True)
        write_atomic(d / HALL_OF_FAME, csv_text(record.hall_of_fame, RANK_FIELDS))
        if record.pareto is not None:
            write_atomic(d / PARETO, csv_text(record.pareto, RANK_FIELDS))

    def set_generations(self, generations: int) -> None:
        """Rewrite ``config.toml`` with ``generations`` (a run continued past its config's;
        nothing else changes, and the checkpoint's config digest leaves it out)."""
        cfg = self.read_config()
        cfg["generations"] = generations
        write_atomic(self.path / CONFIG, to_toml(cfg))

    def save_checkpoint(self, state: dict[str, Any]) -> None:
        checkpoint.save_checkpoint(self.path, state)

    def save_failure(self, err: EvaluationError) -> None:
        """Keep the tree whose evaluation raised, and the traceback."""
        write_atomic(self.path / "failed_tree.bt", err.tree_text + "\n")
        write_atomic(
            self.path / "failure.txt",
            f"tree: {err.tree_text}\nseeds: {list(err.seeds)}\n\n{err.error}",
        )


def tree_files(tree: Node, vocabulary: Vocabulary) -> dict[str, str]:
    """The best tree's files: ``best.bt``, ``best.json``, ``best.xml``, ``best_simplified.bt``
    (no ``best.xml`` for a tree BT.CPP export refuses, e.g. one with ``give-up-after``)."""
    out = {BEST: to_text(tree, indent=2) + "\n"}
    out["best.json"] = dump(tree, "json", vocabulary)
    with contextlib.suppress(TreeError):
        out["best.xml"] = dump(tree, "xml", vocabulary)
    # the same behaviour, easier to read: GP's nested Seq2/Fb2 flattened, dead branches gone
    out["best_simplified.bt"] = to_text(simplify(tree, vocabulary), indent=2) + "\n"
    return out


def inner_runs_hint(path: Path) -> str:
    """A hint naming the run folders inside ``path`` (a study folder), or ''."""
    inner = sorted(str(p.parent) for p in path.glob(f"*/{LOG}"))
    inner += sorted(str(p.parent) for p in path.glob(f"*/*/{LOG}"))
    if not inner:
        return ""
    more = f" and {len(inner) - 3} more" if len(inner) > 3 else ""
    return f" It holds run folders: pass those, e.g. {', '.join(inner[:3])}{more}"


def new_run_dir(
    cfg: Mapping[str, Any], out: str | Path | None, root: str | Path = "results"
) -> Path:
    """:meth:`RunFolder.create`, returning the path."""
    return RunFolder.create(cfg, out, root).path


def read_log(run_dir: str | Path) -> list[dict[str, float]]:
    """:meth:`RunFolder.read_log` of ``run_dir``."""
    return RunFolder(run_dir).read_log()
