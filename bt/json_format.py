"""JSON form of a tree: nested dicts with a ``"type"`` key naming the node kind.

=================  =====================================================================
kind               dict
=================  =====================================================================
leaf               ``{"type": "Leaf", "name": "door_open"}``
composites         ``{"type": "Sequence" | "Fallback" | "SequenceMem" | "FallbackMem",
                   "children": [...]}``
parallel           ``{"type": "Parallel", "threshold": 2, "children": [...]}``
decorators         ``{"type": "Inverter" | "ForceSuccess" | "ForceFailure", "child": {...}}``
counted            ``{"type": "Repeat" | "Retry", "n": 3, "child": {...}}``
constants          ``{"type": "AlwaysSuccess" | "AlwaysFailure"}``
=================  =====================================================================

``from_dict(to_dict(t)) == t`` and ``from_json(to_json(t)) == t``. Errors are
:class:`TreeError` naming the JSON path (``$.children[1].type``) and, for JSON syntax errors,
line and column.
"""

from __future__ import annotations

import json
from typing import Any

from evobt.bt.errors import TreeError, UnknownLeafError, did_you_mean
from evobt.bt.nodes import ALL_KINDS, Leaf, Node
from evobt.bt.vocabulary import Vocabulary

_KINDS: dict[str, type[Node]] = {k.__name__: k for k in ALL_KINDS}


def _keys(kind: type[Node]) -> tuple[str, ...]:
    """The keys of a kind's dict, in order: type, its parameters, then child or children."""
    if kind is Leaf:
        return ("type", "name")
    if kind.childless:
        return ("type", *kind.params)
    return ("type", *kind.params, "child" if kind.one_child else "children")


_KEYS: dict[type[Node], tuple[str, ...]] = {k: _keys(k) for k in ALL_KINDS}


def to_dict(tree: Node) -> dict[str, Any]:
    """The dict form of ``tree`` (JSON-serialisable)."""
    if isinstance(tree, Leaf):
        return {"type": "Leaf", "name": tree.name}
    d: dict[str, Any] = {"type": type(tree).__name__}
    d.update(zip(tree.params, tree.param_values(), strict=True))
    if tree.childless:
        return d
    if tree.one_child:
        d["child"] = to_dict(tree.children[0])
    else:
        d["children"] = [to_dict(c) for c in tree.children]
    return d


def to_json(tree: Node, indent: int | None = 2) -> str:
    """JSON text of :func:`to_dict` (keys in a fixed order; ``indent=None`` for one line)."""
    return json.dumps(to_dict(tree), indent=indent)


def from_dict(
    data: Any, vocabulary: Vocabulary | None = None, *, source: str = "<json>", path: str = "$"
) -> Node:
    """Build a tree from its dict form. Raises :class:`TreeError` naming the JSON path."""

    def fail(msg: str, at: str) -> TreeError:
        return TreeError(f"at {at}: {msg}", source=source)

    def _int_key(d: dict[str, Any], key: str, at: str) -> int:
        v = d[key]
        if not isinstance(v, int) or isinstance(v, bool):
            raise fail(f"'{key}' must be an integer, found {_json_type(v)}", f"{at}.{key}")
        return v

    def build(d: Any, at: str, level: int) -> Node:
        if level > 200:
            raise fail("trees nested deeper than 200 levels are not supported", at)
        if not isinstance(d, dict):
            raise fail(f"expected an object with a 'type' key, found {_json_type(d)}", at)
        if "type" not in d:
            raise fail(f"missing key 'type': expected one of {', '.join(_KINDS)}", at)
        type_name = d["type"]
        kind = _KINDS.get(type_name) if isinstance(type_name, str) else None
        if kind is None:
            raise fail(
                f"unknown node type {type_name!r}: expected one of {', '.join(_KINDS)}",
                at + ".type",
            )
        allowed = _KEYS[kind]
        for key in d:
            if key not in allowed:
                raise fail(
                    f"unexpected key {key!r} for a {type_name}: allowed keys are "
                    + ", ".join(repr(k) for k in allowed),
                    at,
                )
        for key in allowed:
            if key not in d:
                raise fail(f"a {type_name} needs the key {key!r}", at)
        try:
            if kind is Leaf:
                name = d["name"]
                if not isinstance(name, str):
                    raise fail(
                        f"leaf name must be a string, found {_json_type(name)}", at + ".name"
                    )
                if vocabulary is not None and name not in vocabulary:
                    raise UnknownLeafError(
                        f"at {at}.name: unknown leaf {name!r}: "
                        f"{did_you_mean(name, vocabulary.names)}",
                        source=source,
                    )
                return Leaf(name)
            params = tuple(_int_key(d, p, at) for p in kind.params)
            if kind.childless:
                return kind.build(params, ())
            if kind.one_child:
                return kind.build(params, (build(d["child"], at + ".child", level + 1),))
            kids = d["children"]
            if not isinstance(kids, list) or not kids:
                raise fail(
                    f"'children' must be a non-empty list, found "
                    f"{'an empty list' if kids == [] else _json_type(kids)}",
                    at + ".children",
                )
            children = tuple(build(c, f"{at}.children[{j}]", level + 1) for j, c in enumerate(kids))
            return kind.build(params, children)
        except (ValueError, TypeError) as e:
            if isinstance(e, TreeError):
                raise
            raise fail(str(e), at) from None

    return build(data, path, 1)


def _no_duplicates(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for k, v in pairs:
        if k in out:
            raise ValueError(f"duplicate key {k!r}")
        out[k] = v
    return out


def from_json(text: str, vocabulary: Vocabulary | None = None, *, source: str = "<json>") -> Node:
    """Parse JSON text made by :func:`to_json`. Raises :class:`TreeError`."""
    try:
        data = json.loads(text, object_pairs_hook=_no_duplicates)
    except json.JSONDecodeError as e:
        raise TreeError(
            f"invalid JSON: {e.msg}", source=source, line=e.lineno, column=e.colno
        ) from None
    except RecursionError:
        raise TreeError("JSON nested too deeply", source=source) from None
    except ValueError as e:  # a duplicate key, an integer of thousands of digits
        raise TreeError(f"invalid JSON: {e}", source=source) from None
    return from_dict(data, vocabulary, source=source)


def _json_type(v: Any) -> str:
    if v is None:
        return "null"
    if isinstance(v, bool):
        return f"boolean {str(v).lower()}"
    if isinstance(v, (int, float)):
        return f"number {v!r}"
    if isinstance(v, str):
        return f"string {v!r}"
    if isinstance(v, list):
        return "a list"
    return "an object"
