"""Atomic file writes and the run checkpoint (the only pickle evobt writes or reads)."""

from __future__ import annotations

import os
import pickle
import tempfile
from pathlib import Path
from typing import Any

CHECKPOINT = "checkpoint.pkl"
VERSION = 1


def write_atomic(path: Path, data: bytes | str) -> None:
    """Write ``data`` to ``path`` so that a kill at any moment leaves the old or the new file,
    never a partial one (temp file in the same folder, fsync, rename)."""
    path = Path(path)
    raw = data.encode("utf-8") if isinstance(data, str) else data
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(raw)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def save_checkpoint(run_dir: Path, state: dict[str, Any]) -> None:
    """Pickle ``state`` to ``run_dir/checkpoint.pkl`` atomically."""
    write_atomic(Path(run_dir) / CHECKPOINT, pickle.dumps({"version": VERSION, **state}))


def load_checkpoint(run_dir: Path) -> dict[str, Any]:
    """Read the checkpoint of a run folder the user named (never of an untrusted file)."""
    path = Path(run_dir) / CHECKPOINT
    if not path.is_file():
        raise FileNotFoundError(f"{run_dir}: no {CHECKPOINT}; is this an evobt run folder?")
    with open(path, "rb") as f:
        state = pickle.load(f)
    if state.get("version") != VERSION:
        raise ValueError(f"{path}: checkpoint version {state.get('version')} is not {VERSION}")
    return state
