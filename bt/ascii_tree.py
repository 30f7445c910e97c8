"""Terminal tree view in the lecture's symbols: ``→`` Sequence, ``?`` Fallback.

Example, for ``(? (-> peel_banana eat_banana) eat_sandwich)``::

    ?
    ├── →
    │   ├── peel_banana
    │   └── eat_banana
    └── eat_sandwich

With a vocabulary, conditions are drawn ``(name)`` (the slides' ovals) and actions
``[name]`` (rectangles). ``unicode=False`` uses only ASCII (``->``, ``|--``, ``\\--``).
"""

from __future__ import annotations

from evobt.bt.nodes import (
    Fallback,
    FallbackMem,
    ForceFailure,
    ForceSuccess,
    Inverter,
    Leaf,
    Node,
    Parallel,
    Repeat,
    Retry,
    Sequence,
    SequenceMem,
)
from evobt.bt.vocabulary import Vocabulary


def node_label(node: Node, vocabulary: Vocabulary | None = None, unicode: bool = True) -> str:
    """The one-line label of a node (without its children)."""
    if isinstance(node, Leaf):
        if vocabulary is not None and vocabulary.is_condition(node.name):
            return f"({node.name})"
        if vocabulary is not None and vocabulary.is_action(node.name):
            return f"[{node.name}]"
        return node.name
    arrow = "→" if unicode else "->"
    if isinstance(node, Sequence):
        return arrow
    if isinstance(node, SequenceMem):
        return arrow + "*"
    if isinstance(node, Fallback):
        return "?"
    if isinstance(node, FallbackMem):
        return "?*"
    if isinstance(node, Parallel):
        return f"⇉ {node.threshold}" if unicode else f"par {node.threshold}"
    if isinstance(node, Inverter):
        return "not"
    if isinstance(node, ForceSuccess):
        return "force-success"
    if isinstance(node, ForceFailure):
        return "force-failure"
    if isinstance(node, Repeat):
        return f"repeat {node.n}"
    if isinstance(node, Retry):
        return f"retry {node.n}"
    raise TypeError(f"unknown node kind {type(node).__name__}")


def to_ascii(tree: Node, vocabulary: Vocabulary | None = None, unicode: bool = True) -> str:
    """The tree drawn with box-drawing branches, one node per line (no trailing newline)."""
    tee, last, bar = ("├── ", "└── ", "│   ") if unicode else ("|-- ", "\\-- ", "|   ")
    lines = [node_label(tree, vocabulary, unicode)]

    def emit(node: Node, prefix: str) -> None:
        kids = node.children
        for j, c in enumerate(kids):
            end = j == len(kids) - 1
            lines.append(prefix + (last if end else tee) + node_label(c, vocabulary, unicode))
            emit(c, prefix + ("    " if end else bar))

    emit(tree, "")
    return "\n".join(lines)
