"""The text notation: S-expressions that mirror the lecture's slides.

``(-> a b)`` is a Sequence, ``(? a b)`` a Fallback; the other kinds are spelled as listed in
:mod:`evobt.bt.nodes` (``(->* ...)``, ``(?* ...)``, ``(par K ...)``, ``(not x)``,
``(force-success x)``, ``(force-failure x)``, ``(repeat N x)``, ``(retry N x)``,
``(always-success)``, ``(always-failure)``).
A leaf is a bare name: letters, digits and ``_ - . : / < > = + %`` (not starting with a digit
and not a keyword). ``;`` starts a comment to the end of the line. Whitespace is free.

``to_text(tree)`` gives the canonical one-line form; ``parse(to_text(t)) == t``.
"""

from __future__ import annotations

import re

from evobt.bt.errors import TreeError, UnknownLeafError, did_you_mean
from evobt.bt.nodes import KIND_BY_KEYWORD, LEAF_NAME, Leaf, Node
from evobt.bt.vocabulary import Vocabulary, check_vocabulary

_TOKEN = re.compile(r"\s+|;[^\n]*|\(|\)|[^\s();]+")
_NAME = LEAF_NAME
#: how parse errors name a parameter (see ``Node.params``)
_PARAM_WORDS = {"threshold": "the success threshold of", "n": "the count of"}
#: deepest nesting the parser accepts (deeper text is an error, not a RecursionError)
MAX_NESTING = 200
_INT = re.compile(r"[0-9]+\Z")


def _tokens(text: str, source: str) -> list[tuple[str, int, int]]:
    out: list[tuple[str, int, int]] = []
    line, line_start = 1, 0
    for m in _TOKEN.finditer(text):
        tok = m.group()
        col = m.start() - line_start + 1
        if tok[0].isspace() or tok[0] == ";":
            nl = tok.count("\n")
            if nl:
                line += nl
                line_start = m.start() + tok.rfind("\n") + 1
            continue
        out.append((tok, line, col))
    return out


def parse(text: str, vocabulary: Vocabulary | None = None, *, source: str = "<text>") -> Node:
    """Parse one tree from its text. With a ``vocabulary``, unknown leaf names are errors that
    list the closest valid names. Raises :class:`TreeError` with line and column, and
    TypeError when ``vocabulary`` is not a :class:`Vocabulary`."""
    check_vocabulary(vocabulary)
    p = _Parser(text, vocabulary, source)
    if not p.toks:
        raise TreeError(
            "empty text: expected a tree such as '(-> a b)'", source=source, line=1, column=1
        )
    tree, pos = p.node(0, 1)
    if pos != len(p.toks):
        raise p.err(
            f"unexpected {p.toks[pos][0]!r} after the end of the tree: expected one tree", pos
        )
    return tree


class _Parser:
    """Recursive descent over the tokens; every method takes and returns token positions."""

    def __init__(self, text: str, vocabulary: Vocabulary | None, source: str) -> None:
        self.text, self.vocabulary, self.source = text, vocabulary, source
        self.toks = _tokens(text, source)

    def err(self, msg: str, i: int) -> TreeError:
        """A TreeError at token ``i`` (or at the end of the text)."""
        if i < len(self.toks):
            _, line, col = self.toks[i]
        else:
            line = self.text.count("\n") + 1
            col = len(self.text) - (self.text.rfind("\n") + 1) + 1
        return TreeError(msg, source=self.source, line=line, column=col)

    def parse_int(self, i: int, what: str) -> int:
        if i >= len(self.toks):
            raise self.err(f"unexpected end of text: expected {what}", i)
        tok = self.toks[i][0]
        if not _INT.match(tok):
            raise self.err(f"expected {what} (a positive integer), found {tok!r}", i)
        if len(tok) > 18:  # int() refuses 4300+ digits with a message naming no place
            raise self.err(f"{what}: {tok[:12]}... ({len(tok)} digits) is far too large", i)
        return int(tok)

    def node(self, i: int, level: int) -> tuple[Node, int]:
        """The tree starting at token ``i`` and the position after it."""
        if i >= len(self.toks):
            raise self.err("unexpected end of text: expected a leaf name or '('", i)
        tok = self.toks[i][0]
        if tok == ")":
            raise self.err("unexpected ')': expected a leaf name or '('", i)
        if tok != "(":
            return self.leaf(i), i + 1
        if level > MAX_NESTING:
            raise self.err(f"trees nested deeper than {MAX_NESTING} levels are not supported", i)
        return self.inner(i, level)

    def leaf(self, i: int) -> Node:
        tok, line, col = self.toks[i]
        if tok in KIND_BY_KEYWORD:
            raise self.err(f"{tok!r} is a node keyword and must follow '(' as in '({tok} a b)'", i)
        if not _NAME.match(tok):
            raise self.err(
                f"invalid leaf name {tok!r}: expected ASCII letters, digits and "
                "_ - . : / < > = + %, not starting with a digit",
                i,
            )
        vocabulary = self.vocabulary
        if vocabulary is not None and tok not in vocabulary:
            raise UnknownLeafError(
                f"unknown leaf {tok!r}: {did_you_mean(tok, vocabulary.names)}",
                source=self.source,
                line=line,
                column=col,
            )
        return Leaf(tok)

    def inner(self, open_i: int, level: int) -> tuple[Node, int]:
        """The node whose '(' is token ``open_i``: keyword, parameters, children, ')'."""
        toks, i = self.toks, open_i + 1
        if i >= len(toks):
            raise self.err(
                "unexpected end of text after '(': expected a keyword such as '->' or '?'", i
            )
        kw = toks[i][0]
        kind = KIND_BY_KEYWORD.get(kw)
        if kind is None:
            raise self.err(
                f"unknown node keyword {kw!r}: expected one of "
                + ", ".join(repr(k) for k in KIND_BY_KEYWORD),
                i,
            )
        i += 1
        params: list[int] = []
        for p in kind.params:
            params.append(self.parse_int(i, f"{_PARAM_WORDS.get(p, p)} '{kw}'"))
            i += 1
        children: list[Node] = []
        while True:
            if i >= len(toks):
                raise self.err(
                    f"unexpected end of text: '(' opened at line {toks[open_i][1]} column "
                    f"{toks[open_i][2]} is never closed; expected ')'",
                    i,
                )
            if toks[i][0] == ")":
                break
            child, i = self.node(i, level + 1)
            children.append(child)
        try:
            if not kind.one_child and not kind.childless and not kind.params and not children:
                raise ValueError(f"'({kw} ...)' needs at least one child")
            if kind.one_child and len(children) != 1:
                raise ValueError(f"'({kw} ...)' takes exactly one child, found {len(children)}")
            return kind.build(tuple(params), tuple(children)), i + 1
        except ValueError as e:
            raise self.err(str(e), i) from None


def _head(node: Node) -> str:
    return " ".join((node.keyword, *map(str, node.param_values())))


def to_text(tree: Node, indent: int | None = None) -> str:
    """Canonical one-line text, or an indented multi-line layout when ``indent`` is given."""
    if indent is None:
        parts: list[str] = []

        def emit(n: Node) -> None:
            if isinstance(n, Leaf):
                parts.append(n.name)
                return
            parts.append("(" + _head(n))
            for c in n.children:
                parts.append(" ")
                emit(c)
            parts.append(")")

        emit(tree)
        return "".join(parts)

    lines: list[str] = []

    def emit_lines(n: Node, level: int) -> None:
        pad = " " * (indent * level)
        flat = to_text(n)
        if isinstance(n, Leaf) or len(flat) + len(pad) <= 80:
            lines.append(pad + flat)
            return
        lines.append(pad + "(" + _head(n))
        for c in n.children:
            emit_lines(c, level + 1)
        lines[-1] += ")"

    emit_lines(tree, 0)
    return "\n".join(lines)
