"""Atomic file writes and the run checkpoint, ``checkpoint.json``: plain data that cannot run
code when read.

The file is one JSON object::

    {"format": "evobt-checkpoint", "version": 2, "sha256": "<hex>", "state": {...}}

``sha256`` is the digest of the state as written (keys sorted, no spaces, ASCII). Floats are
written with ``repr`` and read back bit for bit; NaN and the infinities, which JSON lacks, are
written as ``{"$float": "nan"}``, ``{"$float": "inf"}`` and ``{"$float": "-inf"}``; tuples
become lists. Reading checks the format, the version and the digest, and refuses NaN/Infinity
literals and duplicate keys.

Checkpoints of evobt before version 2 are pickles (``checkpoint.pkl``), which can run any code
when read: they are read only with ``allow_pickle=True`` (``evobt resume --allow-pickle``),
for a file you trust; the next generation's checkpoint is written as JSON.
"""

from __future__ import annotations

import copy
import hashlib
import json
import math
import numbers
import os
import re
import stat
import tempfile
from collections.abc import Mapping, Sequence
from itertools import repeat
from pathlib import Path
from typing import Any

CHECKPOINT = "checkpoint.json"
#: the pickle of evobt before checkpoint format 2: read only when allowed
LEGACY_CHECKPOINT = "checkpoint.pkl"
FORMAT = "evobt-checkpoint"
VERSION = 2
_FLOAT_TAG = "$float"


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
        os.chmod(tmp, 0o644)  # mkstemp makes 0600 files; run folders are meant to be shared
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


class CheckpointError(ValueError):
    """A checkpoint that cannot be read: names the file and what is wrong."""


#: the ``[evaluation]`` keys that never change a run's results (``resume`` may change them),
#: and ``generations``, which only says where it stops
_FREE_KEYS = ("backend", "workers", "dask_address", "start_method")


def config_digest(cfg: Mapping[str, Any]) -> str:
    """The sha256 of the resolved config, without the keys a resumed run may change: stored
    in the checkpoint, so that ``resume`` notices a config.toml edited after the start."""
    from evobt.evo.config import to_toml

    fixed = {k: v for k, v in cfg.items() if k != "generations"}
    if isinstance(fixed.get("evaluation"), Mapping):
        ev = fixed["evaluation"]
        fixed["evaluation"] = {k: v for k, v in ev.items() if k not in _FREE_KEYS}
    return hashlib.sha256(to_toml(fixed).encode("utf-8")).hexdigest()


#: keys added to the config after checkpoints held its digest, oldest first (append a new key
#: at the end: the digests of older runs are made by taking keys off from the end), with the value
#: every older run had (None: the whole table at its defaults): such a run's config.toml lacks
#: the keys added after it was made, and so did its digest
_LATER_KEYS: tuple[tuple[tuple[str, ...], Any], ...] = (
    (("variation", "guard_search"), 0),
    (("learner",), None),
    (("learner", "refine"), False),
    (("variation", "mutation_weights", "refine"), 0.0),
    (("learner", "restart_levels"), False),
    (("learner", "screen"), "first"),
    (("learner", "restart_from"), "init"),
    (("learner", "patience_on"), "training"),
    (("learner", "reorder"), False),
    (("learner", "beam_on"), "training"),
    (("learner", "scouts"), 0),
    (("learner", "scout_steps"), 3),
    (("learner", "refine_scope"), "all"),
    (("learner", "climb_episodes"), 0),
    (("learner", "polish_steps"), 0),
    (("learner", "polish_episodes"), 200),
    (("learner", "polish_screen"), "screen"),
    (("learner", "polish_screen_episodes"), 0),
    (("learner", "scout_beam"), 0),
    (("learner", "swap"), "off"),
)


def _table(cfg: dict[str, Any], parents: list[str]) -> dict[str, Any]:
    for p in parents:
        cfg = cfg.get(p, {})
    return cfg


def config_digests(cfg: Mapping[str, Any]) -> set[str]:
    """The digests a checkpoint of ``cfg`` may hold: :func:`config_digest` now, and those an
    older evobt made, without the keys of :data:`_LATER_KEYS` added after it (each at its old
    value; a key at another value cannot be from an older run)."""
    from evobt.evo.config import defaults

    out = {config_digest(cfg)}
    older = copy.deepcopy(dict(cfg))
    then = defaults()  # the defaults as they were, keys popped as from ``older``
    for path, old in reversed(_LATER_KEYS):
        *parents, last = path
        table, base = _table(older, parents), _table(then, parents)
        value = base.get(last) if old is None else old
        if table.get(last, value) != value:
            break
        table.pop(last, None)
        base.pop(last, None)
        out.add(config_digest(older))
    return out


def has_checkpoint(run_dir: Path) -> bool:
    """Whether ``run_dir`` holds a checkpoint (of either format; anything by that name counts,
    so that a directory or a broken file is reported rather than taken for "none")."""
    d = Path(run_dir)
    return os.path.lexists(d / CHECKPOINT) or os.path.lexists(d / LEGACY_CHECKPOINT)


def to_plain(value: Any) -> Any:
    """``value`` as JSON data: tuples as lists, numbers as int/float, non-finite floats tagged."""
    if value is None or isinstance(value, (bool, str)):
        return value
    if isinstance(value, numbers.Integral):
        return int(value)
    if isinstance(value, numbers.Real):
        x = float(value)
        if math.isfinite(x):
            return x
        return {_FLOAT_TAG: "nan" if math.isnan(x) else ("inf" if x > 0 else "-inf")}
    if isinstance(value, Mapping):
        out = {}
        for k, v in value.items():
            if not isinstance(k, str):
                raise TypeError(f"checkpoint keys must be strings, got {k!r}")
            out[k] = to_plain(v)
        return out
    if isinstance(value, (list, tuple)):
        return [to_plain(v) for v in value]
    raise TypeError(f"a checkpoint holds plain data only, got {type(value).__name__}")


def _pairs(pairs: list[tuple[str, Any]]) -> Any:
    out: dict[str, Any] = {}
    for k, v in pairs:
        if k in out:
            raise ValueError(f"duplicate key {k!r}")
        out[k] = v
    if len(out) == 1 and _FLOAT_TAG in out:
        tag = out[_FLOAT_TAG]
        if tag not in ("nan", "inf", "-inf"):
            raise ValueError(f"bad {_FLOAT_TAG} value {tag!r}")
        return float(tag)
    return out


def _no_constants(name: str) -> Any:
    raise ValueError(f"{name} is not JSON")


_CONTAINERS = (dict, list, tuple)
#: what ``json.dumps`` writes for a key that is an int, float, bool or None (or a string
#: that looks like one, or such a string in a list: :func:`_check_keys` then tells)
_KEY_LIKE_A_NUMBER = re.compile(r'[{,]"(?:-?[0-9]|true"|false"|null"|NaN"|-?Infinity")')


def _dumps(value: Any) -> str:
    return json.dumps(value, sort_keys=True, separators=(",", ":"), allow_nan=False)


def _check_keys(value: Any) -> None:
    """Refuse a mapping key that is not a string anywhere in ``value``, as :func:`to_plain`
    does (``json.dumps`` would quietly write an int key 3 as "3", read back as another key)."""
    stack = [value]
    while stack:
        v = stack.pop()
        if isinstance(v, dict):
            if not all(map(isinstance, v, repeat(str))):
                k = next(k for k in v if not isinstance(k, str))
                raise TypeError(f"checkpoint keys must be strings, got {k!r}")
            items: Any = v.values()
        else:
            items = v
        # the C-level scan first: most lists here are long lists of numbers
        if any(map(isinstance, items, repeat(_CONTAINERS))):
            stack.extend(i for i in items if isinstance(i, _CONTAINERS))


class JsonText(str):
    """A state entry already in its canonical text (:func:`json_text`, :func:`json_list`):
    written as it is. An engine keeps the text of what does not change between checkpoints
    (the evaluation cache, which only grows) instead of encoding it again every generation."""


def json_text(value: Any) -> JsonText:
    """The canonical JSON text of ``value``, as :func:`checkpoint_text` writes it."""
    try:
        text = _dumps(value)
    except (ValueError, TypeError):
        return JsonText(_dumps(to_plain(value)))
    if _KEY_LIKE_A_NUMBER.search(text):  # rare: then find out whether it was one
        _check_keys(value)
    return JsonText(text)


def json_list(item_texts: Sequence[str]) -> JsonText:
    """The canonical text of a list whose items' texts (:func:`json_text`) are given: the same
    as ``json_text`` of the list itself."""
    return JsonText("[" + ",".join(item_texts) + "]")


def _state_text(state: Mapping[str, Any]) -> str:
    """The canonical text of ``state``: compact JSON with sorted keys, of what
    :func:`to_plain` makes of it. Each top-level entry goes through the C encoder directly
    when it can (only JSON's own types and finite floats: the same text, many times faster
    for the cache), else through :func:`to_plain` (NaN and infinities to tag, numpy numbers)."""
    parts = []
    for key in sorted(state):
        if not isinstance(key, str):
            raise TypeError(f"checkpoint keys must be strings, got {key!r}")
        value = state[key]
        text = value if isinstance(value, JsonText) else json_text(value)
        parts.append(f"{json.dumps(key)}:{text}")
    return "{" + ",".join(parts) + "}"


def checkpoint_text(state: Mapping[str, Any]) -> str:
    """The text of the checkpoint of ``state`` (format, version, digest, state)."""
    body = _state_text(state)
    digest = hashlib.sha256(body.encode("ascii")).hexdigest()
    return f'{{"format":"{FORMAT}","version":{VERSION},"sha256":"{digest}",\n"state":{body}}}\n'


def save_checkpoint(run_dir: Path, state: Mapping[str, Any]) -> None:
    """Write ``state`` (plain data) to ``run_dir/checkpoint.json`` atomically; an old
    ``checkpoint.pkl`` is removed once the JSON one is in place."""
    d = Path(run_dir)
    write_atomic(d / CHECKPOINT, checkpoint_text(state))
    legacy = d / LEGACY_CHECKPOINT
    if legacy.is_file():
        legacy.unlink()


def parse_checkpoint(text: str, path: Path | str = CHECKPOINT) -> dict[str, Any]:
    """The state of a checkpoint's ``text``; :class:`CheckpointError` naming ``path`` when it
    is not a whole, unchanged evobt checkpoint of this version."""

    def bad(what: str) -> CheckpointError:
        return CheckpointError(
            f"{path}: {what}; the run folder's other files are intact, but this run cannot be "
            "resumed from it"
        )

    try:
        doc = json.loads(text, object_pairs_hook=_pairs, parse_constant=_no_constants)
    except (ValueError, RecursionError) as e:
        raise bad(f"damaged checkpoint (not JSON: {e})") from None
    if not isinstance(doc, dict) or doc.get("format") != FORMAT:
        raise bad("not an evobt checkpoint")
    if doc.get("version") != VERSION:
        raise bad(
            f"an evobt checkpoint of format version {doc.get('version')!r}; this evobt reads "
            f"version {VERSION}"
        )
    state = doc.get("state")
    if not isinstance(state, dict):
        raise bad("damaged checkpoint (no state)")
    digest = hashlib.sha256(_state_text(state).encode("ascii")).hexdigest()
    if digest != doc.get("sha256"):
        raise bad("damaged or edited checkpoint (its sha256 does not match its contents)")
    return state


def load_checkpoint(run_dir: Path, *, allow_pickle: bool = False) -> dict[str, Any]:
    """Read the checkpoint of ``run_dir`` (see the module docstring). A pickled checkpoint of
    an older evobt is read only with ``allow_pickle``; use
    :meth:`evobt.evo.runfolder.RunFolder.load_checkpoint`, which first checks that it exists."""
    d = Path(run_dir)
    path = d / CHECKPOINT
    if not os.path.lexists(path) and os.path.lexists(d / LEGACY_CHECKPOINT):
        return _load_legacy(d / LEGACY_CHECKPOINT, allow_pickle)
    # One open, no "exists?" then "is a file?": the checkpoint is renamed into place while a
    # run is going, and two checks could see two different folders.
    try:
        # O_NONBLOCK: a FIFO named like the checkpoint must not hang the reader
        with os.fdopen(os.open(path, os.O_RDONLY | os.O_NONBLOCK), "rb") as f:
            if not stat.S_ISREG(os.fstat(f.fileno()).st_mode):
                raise CheckpointError(f"{path}: not a file; this run cannot be resumed from it")
            raw = f.read()
    except FileNotFoundError:
        raise FileNotFoundError(f"{d}: no {CHECKPOINT}") from None
    except IsADirectoryError:
        raise CheckpointError(f"{path}: not a file; this run cannot be resumed from it") from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as e:
        raise CheckpointError(f"{path}: damaged checkpoint (not UTF-8: {e})") from None
    return parse_checkpoint(text, path)


def _load_legacy(path: Path, allow_pickle: bool) -> dict[str, Any]:
    if not allow_pickle:
        raise CheckpointError(
            f"{path}: a checkpoint in the pickle format of an older evobt, which can run code "
            "when read, so evobt does not read it. If you trust this file (you made it), "
            f"continue with: evobt resume --allow-pickle {path.parent} (the next checkpoint is "
            "written as checkpoint.json)"
        )
    if not path.is_file():
        raise CheckpointError(f"{path}: not a file; this run cannot be resumed from it")
    import pickle

    try:
        # O_NONBLOCK: a FIFO named like the checkpoint must not hang the reader
        with os.fdopen(os.open(path, os.O_RDONLY | os.O_NONBLOCK), "rb") as f:
            state = pickle.load(f)  # noqa: S301 - only on the user's explicit --allow-pickle
    except Exception as e:  # noqa: BLE001 - any unpickling failure means a damaged file
        raise CheckpointError(
            f"{path}: damaged checkpoint ({type(e).__name__}: {e}); the run folder's other "
            "files are intact, but this run cannot be resumed from it"
        ) from None
    if not isinstance(state, dict) or state.get("version") != 1:
        version = state.get("version") if isinstance(state, dict) else None
        raise CheckpointError(f"{path}: not an evobt checkpoint of version 1 (found {version!r})")
    from evobt.evo.evaluation import result_to_plain

    cache = state.get("cache", {})
    state["cache"] = [[k[0], list(k[1]), result_to_plain(r)] for k, r in cache.items()]
    return state
