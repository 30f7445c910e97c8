"""One entry point for every tree format: :func:`dump` and :func:`load`.

Formats: ``text`` (S-expressions, :mod:`evobt.bt.text`), ``ascii`` (terminal view, output only),
``json`` (:mod:`evobt.bt.json_format`), ``xml`` (BehaviorTree.CPP v4,
:mod:`evobt.bt.btcpp_xml`) and ``dot`` (Graphviz, output only).
"""

from __future__ import annotations

import os
from pathlib import Path

from evobt.bt.ascii_tree import to_ascii
from evobt.bt.btcpp_xml import from_xml, to_xml
from evobt.bt.dot import to_dot
from evobt.bt.errors import TreeError
from evobt.bt.json_format import from_json, to_json
from evobt.bt.nodes import Node
from evobt.bt.text import parse, to_text
from evobt.bt.vocabulary import Vocabulary

#: formats :func:`dump` writes
DUMP_FORMATS = ("text", "ascii", "json", "xml", "dot")
#: formats :func:`load` reads
LOAD_FORMATS = ("text", "json", "xml")
#: file suffix -> format, for :func:`load`
SUFFIX_FORMATS = {".bt": "text", ".txt": "text", ".json": "json", ".xml": "xml"}


def dump(tree: Node, fmt: str = "text", vocabulary: Vocabulary | None = None) -> str:
    """``tree`` written in ``fmt`` (one of :data:`DUMP_FORMATS`). The vocabulary marks
    conditions vs actions in ascii, xml and dot; text and json do not need it."""
    if fmt == "text":
        return to_text(tree, indent=2)
    if fmt == "ascii":
        return to_ascii(tree, vocabulary)
    if fmt == "json":
        return to_json(tree)
    if fmt == "xml":
        return to_xml(tree, vocabulary)
    if fmt == "dot":
        return to_dot(tree, vocabulary)
    raise ValueError(f"unknown tree format {fmt!r}: expected one of {', '.join(DUMP_FORMATS)}")


def detect_format(text: str) -> str:
    """``xml`` if the text starts with ``<``, ``json`` if with ``{``, else ``text``."""
    head = text.lstrip("\ufeff \t\r\n")
    if head.startswith("<"):
        return "xml"
    if head.startswith("{"):
        return "json"
    return "text"


def _looks_like_path(s: str) -> bool:
    if "\n" in s or s.lstrip().startswith(("(", "{", "<")):
        return False
    return os.path.exists(s) or Path(s).suffix.lower() in SUFFIX_FORMATS or os.sep in s


def load(
    text_or_path: str | os.PathLike[str],
    vocabulary: Vocabulary | None = None,
    fmt: str | None = None,
) -> Node:
    """A tree from a file path or from the tree's own text.

    A ``Path``, or a string naming an existing file (or ending in .bt/.txt/.json/.xml), is read
    as a file whose suffix gives the format (unknown suffix: detected from the content);
    any other string is parsed directly, its format detected from the content. ``fmt`` forces
    one of :data:`LOAD_FORMATS`. Every problem (missing file, bad syntax, unknown leaf) raises
    :class:`TreeError` naming the file (or ``<text>``), line and column where known."""
    if fmt is not None and fmt not in LOAD_FORMATS:
        raise ValueError(f"cannot load format {fmt!r}: expected one of {', '.join(LOAD_FORMATS)}")
    if isinstance(text_or_path, os.PathLike) or _looks_like_path(str(text_or_path)):
        path = Path(text_or_path)
        source = str(path)
        try:
            content = path.read_text(encoding="utf-8")
        except FileNotFoundError:
            raise TreeError("no such file", source=source) from None
        except (OSError, UnicodeDecodeError) as e:
            raise TreeError(f"cannot read file: {e}", source=source) from None
        kind = fmt or SUFFIX_FORMATS.get(path.suffix.lower()) or detect_format(content)
    else:
        content = str(text_or_path)
        source = "<text>"
        kind = fmt or detect_format(content)
    if kind == "json":
        return from_json(content, vocabulary, source=source)
    if kind == "xml":
        return from_xml(content, vocabulary, source=source)
    return parse(content, vocabulary, source=source)
