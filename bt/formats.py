"""One entry point for every tree format: :func:`dump` and :func:`load`.

Every format is declared once, in :data:`FORMATS`: ``text`` (S-expressions,
:mod:`evobt.bt.text`), ``ascii`` (terminal view, output only), ``json``
(:mod:`evobt.bt.json_format`), ``xml`` (BehaviorTree.CPP v4, :mod:`evobt.bt.btcpp_xml`) and
``dot`` (Graphviz, output only), ``andor`` (the success condition as an AND/OR formula,
:mod:`evobt.bt.andor`, output only). :data:`DUMP_FORMATS`, :data:`LOAD_FORMATS` and
:data:`SUFFIX_FORMATS` are derived from it.
"""

from __future__ import annotations

import os
import stat
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from evobt.bt.andor import to_andor
from evobt.bt.ascii_tree import to_ascii
from evobt.bt.btcpp_xml import XmlTree, from_xml, read_xml, to_xml
from evobt.bt.dot import to_dot
from evobt.bt.errors import TreeError
from evobt.bt.json_format import from_json, to_json
from evobt.bt.nodes import MAX_TREE_NODES, Node, size
from evobt.bt.text import parse, to_text
from evobt.bt.vocabulary import Vocabulary, check_vocabulary


@dataclass(frozen=True)
class TreeFormat:
    """One tree format, declared once: what :func:`dump` and :func:`load` (and the CLI's
    ``--format`` choices) know about it."""

    name: str
    #: (tree, vocabulary) -> text; None for input-only formats
    dump: Callable[[Node, Vocabulary | None], str] | None
    #: (text, vocabulary, source, options) -> tree; None for output-only formats. ``options``
    #: holds ``path`` (the file read, or None) and format-specific ones such as ``tree_id``
    load: Callable[[str, Vocabulary | None, str, dict[str, Any]], Node] | None = None
    #: file suffixes :func:`load` reads as this format
    suffixes: tuple[str, ...] = ()
    #: first character of a text in this format, for :func:`detect_format`
    starts_with: str = ""


#: every format, by name (a new format is one entry here)
FORMATS: dict[str, TreeFormat] = {
    f.name: f
    for f in (
        TreeFormat(
            "text",
            lambda t, v: to_text(t, indent=2),
            lambda s, v, src, opts: parse(s, v, source=src),
            (".bt", ".txt"),
        ),
        TreeFormat("ascii", to_ascii),
        TreeFormat(
            "json",
            lambda t, v: to_json(t),
            lambda s, v, src, opts: from_json(s, v, source=src),
            (".json",),
            "{",
        ),
        TreeFormat(
            "xml",
            to_xml,
            lambda s, v, src, opts: from_xml(s, v, source=src, **opts),
            (".xml",),
            "<",
        ),
        TreeFormat("dot", to_dot),
        TreeFormat("andor", to_andor),
    )
}
#: formats :func:`dump` writes
DUMP_FORMATS = tuple(n for n, f in FORMATS.items() if f.dump is not None)
#: formats :func:`load` reads
LOAD_FORMATS = tuple(n for n, f in FORMATS.items() if f.load is not None)
#: file suffix -> format, for :func:`load`
SUFFIX_FORMATS = {s: f.name for f in FORMATS.values() for s in f.suffixes}


def dump(tree: Node, fmt: str = "text", vocabulary: Vocabulary | None = None) -> str:
    """``tree`` written in ``fmt`` (one of :data:`DUMP_FORMATS`). The vocabulary marks
    conditions vs actions in ascii, xml and dot; text and json do not need it."""
    f = FORMATS.get(fmt)
    if f is None or f.dump is None:
        raise ValueError(f"unknown tree format {fmt!r}: expected one of {', '.join(DUMP_FORMATS)}")
    return f.dump(tree, vocabulary)


def detect_format(text: str) -> str:
    """``xml`` if the text starts with ``<``, ``json`` if with ``{``, else ``text``."""
    head = text.lstrip("\ufeff \t\r\n")
    for f in FORMATS.values():
        if f.starts_with and head.startswith(f.starts_with):
            return f.name
    return "text"


def _looks_like_path(s: str) -> bool:
    if "\n" in s or s.lstrip().startswith(("(", "{", "<")):
        return False
    return os.path.exists(s) or Path(s).suffix.lower() in SUFFIX_FORMATS or os.sep in s


#: the largest tree file read (bytes): far more than any tree of MAX_TREE_NODES nodes
MAX_TREE_FILE_BYTES = 16 * 2**20


def _read_file(path: Path) -> str:
    """The text of the file at ``path``, read once (a pipe or ``/dev/stdin`` works; a FIFO
    that nothing writes to reads as empty instead of waiting forever) and at most
    :data:`MAX_TREE_FILE_BYTES` long."""
    source = str(path)
    try:
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
    except FileNotFoundError:
        raise TreeError("no such file", source=source) from None
    except OSError as e:
        raise TreeError(f"cannot read file: {e.strerror or e}", source=source) from None
    try:
        mode = os.fstat(fd).st_mode
        if stat.S_ISDIR(mode):
            raise TreeError("a folder, not a tree file", source=source)
        if not stat.S_ISREG(mode) and hasattr(os, "set_blocking"):
            os.set_blocking(fd, True)  # a pipe opened without waiting for a writer: read it
        chunks, left = [], MAX_TREE_FILE_BYTES + 1
        while left > 0:
            chunk = os.read(fd, min(left, 1 << 20))
            if not chunk:
                break
            chunks.append(chunk)
            left -= len(chunk)
    except OSError as e:
        raise TreeError(f"cannot read file: {e.strerror or e}", source=source) from None
    finally:
        os.close(fd)
    data = b"".join(chunks)
    if len(data) > MAX_TREE_FILE_BYTES:
        raise TreeError(
            f"larger than {MAX_TREE_FILE_BYTES // 2**20} MB: not a tree file (a tree has at "
            f"most {MAX_TREE_NODES:,} nodes)",
            source=source,
        )
    try:
        return data.decode("utf-8-sig")  # a UTF-8 BOM is accepted
    except UnicodeDecodeError as e:
        raise TreeError(f"cannot read file: not UTF-8 text ({e})", source=source) from None


def _read(
    text_or_path: str | os.PathLike[str], fmt: str | None
) -> tuple[str, str, str, Path | None]:
    """(content, source, format, path or None) of a file path or of a tree's own text."""
    if fmt is not None and fmt not in LOAD_FORMATS:
        raise ValueError(f"cannot load format {fmt!r}: expected one of {', '.join(LOAD_FORMATS)}")
    if isinstance(text_or_path, os.PathLike) or _looks_like_path(str(text_or_path)):
        path = Path(text_or_path)
        content = _read_file(path)
        kind = fmt or SUFFIX_FORMATS.get(path.suffix.lower()) or detect_format(content)
        return content, str(path), kind, path
    content = str(text_or_path).removeprefix("\ufeff")
    return content, "<text>", fmt or detect_format(content), None


def _checked_size(tree: Node, source: str) -> Node:
    n = size(tree)
    if n > MAX_TREE_NODES:
        raise TreeError(
            f"a tree of {n:,} nodes: at most {MAX_TREE_NODES:,} are supported", source=source
        )
    return tree


def load(
    text_or_path: str | os.PathLike[str],
    vocabulary: Vocabulary | None = None,
    fmt: str | None = None,
    *,
    tree_id: str | None = None,
) -> Node:
    """A tree from a file path or from the tree's own text.

    A ``Path``, or a string naming an existing file (or ending in .bt/.txt/.json/.xml), is read
    as a file whose suffix gives the format (unknown suffix: detected from the content);
    any other string is parsed directly, its format detected from the content. ``fmt`` forces
    one of :data:`LOAD_FORMATS`. Every problem (missing file, bad syntax, unknown leaf, a tree
    of more than :data:`~evobt.bt.nodes.MAX_TREE_NODES` nodes) raises :class:`TreeError`
    naming the file (or ``<text>``), line and column where known.
    ``tree_id`` names the ``<BehaviorTree>`` of an XML file with several (other formats: an
    error). XML leaves with ports are refused (:func:`load_xml_tree` keeps them)."""
    check_vocabulary(vocabulary)
    return _load_read(_read(text_or_path, fmt), vocabulary, tree_id)


def _load_read(
    read: tuple[str, str, str, Path | None], vocabulary: Vocabulary | None, tree_id: str | None
) -> Node:
    content, source, kind, path = read
    options: dict[str, Any] = {"path": path} if kind == "xml" else {}
    if tree_id is not None:
        if kind != "xml":
            raise TreeError(f"tree_id={tree_id!r} applies to XML files only", source=source)
        options["tree_id"] = tree_id
    loader = FORMATS[kind].load
    if loader is None:  # pragma: no cover - every suffix and detection names a loadable format
        raise ValueError(f"cannot load format {kind!r}")
    return _checked_size(loader(content, vocabulary, source, options), source)


def load_xml_tree(
    text_or_path: str | os.PathLike[str],
    vocabulary: Vocabulary | None = None,
    *,
    tree_id: str | None = None,
) -> XmlTree:
    """Like :func:`load`, but an XML input keeps its leaves' ports and ``<TreeNodesModel>``
    entries (:func:`evobt.bt.btcpp_xml.read_xml`); other formats give an :class:`XmlTree`
    without them."""
    check_vocabulary(vocabulary)
    read = _read(text_or_path, None)  # read once: a pipe cannot be read again
    content, source, kind, path = read
    if kind != "xml":
        return XmlTree(_load_read(read, vocabulary, tree_id))
    doc = read_xml(content, vocabulary, source=source, path=path, tree_id=tree_id)
    _checked_size(doc.tree, source)
    return doc
