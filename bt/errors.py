"""Errors raised for bad trees, with the place (source, line, column) where they were found."""

from __future__ import annotations

import difflib
from collections.abc import Iterable


class TreeError(ValueError):
    """A tree (text, JSON or XML) is malformed or does not fit a vocabulary."""

    def __init__(
        self,
        message: str,
        *,
        source: str = "<text>",
        line: int | None = None,
        column: int | None = None,
    ) -> None:
        self.message = message
        self.source = source
        self.line = line
        self.column = column
        where = source
        if line is not None:
            where += f":{line}"
            if column is not None:
                where += f":{column}"
        super().__init__(f"{where}: {message}")


class UnknownLeafError(TreeError):
    """A leaf name is not in the vocabulary."""


def closest_names(name: str, valid: Iterable[str], n: int = 3) -> list[str]:
    """The valid names closest to ``name`` (for 'did you mean' hints)."""
    return difflib.get_close_matches(name, list(valid), n=n, cutoff=0.5)


def did_you_mean(name: str, valid: Iterable[str], among: str = "the vocabulary") -> str:
    """'did you mean 'x'?' naming the closest of ``valid``, else 'no close match in
    <among>'."""
    close = closest_names(name, valid)
    if close:
        return "did you mean " + ", ".join(repr(c) for c in close) + "?"
    return f"no close match in {among}"
