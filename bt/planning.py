"""Backward chaining: build behaviour trees from goals and action models.

(Work in progress: the action template is defined here first so that environments can declare
their models.)
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class ActionTemplate:
    """An action model: the action leaf ``name``, the conditions that must hold before it
    (``pre``), the conditions it achieves (``post``) and those it may falsify (``breaks``)."""

    name: str
    pre: tuple[str, ...] = ()
    post: tuple[str, ...] = ()
    breaks: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        for field in ("pre", "post", "breaks"):
            value = getattr(self, field)
            if isinstance(value, str):
                value = (value,)
            object.__setattr__(self, field, tuple(value))
