"""Behaviour trees as immutable values.

A tree is built from frozen node objects: hashable, equal by structure, picklable and cheap to
copy (copying a tree is sharing it). Runtime state (memory indices, counters, running leaves)
never lives here; it lives in :class:`evobt.bt.runner.Runner`.

Node kinds and their text spelling (see :mod:`evobt.bt.text`):

=====================  ======================  ==================================================
kind                   text                    semantics
=====================  ======================  ==================================================
``Leaf``               ``name``                condition or action, resolved by a vocabulary
``Sequence``           ``(-> a b ...)``        reactive: every tick starts at the first child
``Fallback``           ``(? a b ...)``         reactive: every tick starts at the first child
``SequenceMem``        ``(->* a b ...)``       with memory: resumes at the child that was RUNNING
``FallbackMem``        ``(?* a b ...)``        with memory: resumes at the child that was RUNNING
``Parallel``           ``(par K a b ...)``     SUCCESS once K succeeded (BT.CPP's ParallelNode)
``Inverter``           ``(not a)``             swaps SUCCESS and FAILURE
``ForceSuccess``       ``(force-success a)``   FAILURE becomes SUCCESS
``ForceFailure``       ``(force-failure a)``   SUCCESS becomes FAILURE
``Repeat``             ``(repeat N a)``        child must succeed N times
``Retry``              ``(retry N a)``         up to N attempts while the child fails
``AlwaysSuccess``      ``(always-success)``    SUCCESS, no children (BT.CPP's AlwaysSuccess)
``AlwaysFailure``      ``(always-failure)``    FAILURE, no children (BT.CPP's AlwaysFailure)
``GiveUpAfter``        ``(give-up-after K a)`` FAILURE without ticking ``a`` once ``a`` failed K
                                               times in the episode (a doomed sub-plan)
=====================  ======================  ==================================================
"""

from __future__ import annotations

import re
from collections.abc import Iterator
from dataclasses import dataclass
from typing import ClassVar, TypeVar

#: a valid leaf name: letters, digits and ``_ - . : / < > = + %``, not starting with a digit
LEAF_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_\-.:/<>=+%]*\Z")


class Node:
    """Base of all node kinds. Every node has a tuple ``children`` (empty for leaves)."""

    __slots__ = ()
    children: tuple[Node, ...]
    #: text keyword of the kind, e.g. ``"->"``; empty for leaves
    keyword: ClassVar[str] = ""
    #: names of the kind's integer parameters, in the order the text writes them
    params: ClassVar[tuple[str, ...]] = ()
    #: True for kinds with exactly one child (``child``), False for one or more (``children``)
    one_child: ClassVar[bool] = False
    #: True for kinds that never have children (leaves and constants)
    childless: ClassVar[bool] = False

    def param_values(self) -> tuple[int, ...]:
        """The values of :attr:`params`, e.g. ``(2,)`` for ``(par 2 a b)``."""
        return tuple(getattr(self, p) for p in self.params)

    @classmethod
    def build(cls, params: tuple[int, ...], children: tuple[Node, ...]) -> Node:
        """A node of this kind from its parameters and children (every format's parser
        builds nodes this way). Raises ValueError for a wrong number of children."""
        what = f"({cls.keyword} ...)" if cls.keyword else cls.__name__
        if cls.childless:
            if children:
                raise ValueError(f"{what} takes no children, found {len(children)}")
            return cls(*params)  # type: ignore[call-arg]
        if cls.one_child:
            if len(children) != 1:
                raise ValueError(f"{what} takes exactly one child, found {len(children)}")
            return cls(*params, children[0])  # type: ignore[call-arg]
        return cls(*params, tuple(children))  # type: ignore[call-arg]

    def with_children(self, children: tuple[Node, ...]) -> Node:
        """The same node with other children (same kind and parameters)."""
        raise NotImplementedError

    @property
    def is_leaf(self) -> bool:
        return not self.children and isinstance(self, Leaf)

    def __str__(self) -> str:
        from evobt.bt.text import to_text

        return to_text(self)


@dataclass(frozen=True, slots=True)
class Leaf(Node):
    """A condition or an action, named by an environment's vocabulary."""

    name: str
    children: ClassVar[tuple[Node, ...]] = ()
    childless: ClassVar[bool] = True

    @classmethod
    def build(cls, params: tuple[int, ...], children: tuple[Node, ...]) -> Node:
        raise TypeError("a Leaf is built from its name: Leaf(name)")

    def __post_init__(self) -> None:
        if not isinstance(self.name, str) or not LEAF_NAME.match(self.name):
            raise ValueError(
                f"invalid leaf name {self.name!r}: expected ASCII letters, digits and "
                "_ - . : / < > = + %, not starting with a digit"
            )
        if self.name in KIND_BY_KEYWORD:
            raise ValueError(f"invalid leaf name {self.name!r}: it is a node keyword")

    def with_children(self, children: tuple[Node, ...]) -> Node:
        if children:
            raise ValueError(f"leaf {self.name!r} cannot have children")
        return self


@dataclass(frozen=True, slots=True)
class _Composite(Node):
    children: tuple[Node, ...]

    def __post_init__(self) -> None:
        if not isinstance(self.children, tuple):
            object.__setattr__(self, "children", tuple(self.children))
        if not self.children:
            raise ValueError(f"{type(self).__name__} needs at least one child")
        for c in self.children:
            if not isinstance(c, Node):
                raise TypeError(f"{type(self).__name__} child {c!r} is not a Node")

    def with_children(self, children: tuple[Node, ...]) -> Node:
        return type(self)(tuple(children))


@dataclass(frozen=True, slots=True)
class Sequence(_Composite):
    """Reactive sequence (→): ticks children left to right from the first, every tick;
    returns the first FAILURE or RUNNING, SUCCESS when all succeed."""

    keyword: ClassVar[str] = "->"


@dataclass(frozen=True, slots=True)
class Fallback(_Composite):
    """Reactive fallback (?): ticks children left to right from the first, every tick;
    returns the first SUCCESS or RUNNING, FAILURE when all fail."""

    keyword: ClassVar[str] = "?"


@dataclass(frozen=True, slots=True)
class SequenceMem(_Composite):
    """Sequence with memory: a tick resumes at the child that returned RUNNING last time;
    children before it are not re-ticked. Memory clears on completion or halt."""

    keyword: ClassVar[str] = "->*"


@dataclass(frozen=True, slots=True)
class FallbackMem(_Composite):
    """Fallback with memory: a tick resumes at the child that returned RUNNING last time."""

    keyword: ClassVar[str] = "?*"


@dataclass(frozen=True, slots=True)
class Parallel(Node):
    """BehaviorTree.CPP 4.x's ParallelNode with ``success_count=K, failure_count=N-K+1``.

    Ticks the children left to right, skipping those that already finished (SUCCESS or
    FAILURE) since the node last started. It returns SUCCESS as soon as ``threshold`` children
    have succeeded and FAILURE as soon as so many failed that the threshold is out of reach,
    without ticking the remaining children, and then halts its children still RUNNING at once
    and forgets which had finished. Otherwise RUNNING. Halting the node also forgets."""

    threshold: int
    children: tuple[Node, ...]
    keyword: ClassVar[str] = "par"
    params: ClassVar[tuple[str, ...]] = ("threshold",)

    def __post_init__(self) -> None:
        if not isinstance(self.children, tuple):
            object.__setattr__(self, "children", tuple(self.children))
        if not self.children:
            raise ValueError("Parallel needs at least one child")
        for c in self.children:
            if not isinstance(c, Node):
                raise TypeError(f"Parallel child {c!r} is not a Node")
        if not isinstance(self.threshold, int) or isinstance(self.threshold, bool):
            raise ValueError(f"Parallel threshold must be an integer, got {self.threshold!r}")
        if not 1 <= self.threshold <= len(self.children):
            raise ValueError(
                f"Parallel threshold {self.threshold} must be between 1 and the number of "
                f"children ({len(self.children)})"
            )

    def with_children(self, children: tuple[Node, ...]) -> Node:
        children = tuple(children)
        return Parallel(min(self.threshold, len(children)), children)


@dataclass(frozen=True, slots=True)
class _Decorator(Node):
    child: Node
    one_child: ClassVar[bool] = True

    def __post_init__(self) -> None:
        if not isinstance(self.child, Node):
            raise TypeError(f"{type(self).__name__} child {self.child!r} is not a Node")

    @property
    def children(self) -> tuple[Node, ...]:  # type: ignore[override]
        return (self.child,)

    def with_children(self, children: tuple[Node, ...]) -> Node:
        (child,) = children
        return type(self)(child)


@dataclass(frozen=True, slots=True)
class Inverter(_Decorator):
    """SUCCESS ↔ FAILURE; RUNNING stays RUNNING."""

    keyword: ClassVar[str] = "not"


@dataclass(frozen=True, slots=True)
class ForceSuccess(_Decorator):
    """FAILURE becomes SUCCESS; RUNNING stays RUNNING."""

    keyword: ClassVar[str] = "force-success"


@dataclass(frozen=True, slots=True)
class ForceFailure(_Decorator):
    """SUCCESS becomes FAILURE; RUNNING stays RUNNING."""

    keyword: ClassVar[str] = "force-failure"


#: the most nodes of a tree read from a file or a text (an evolved tree has at most
#: ``variation.max_size``, itself at most 10,000): a tree is compiled to run it, about 24 KB per
#: node, so a larger one would take gigabytes
MAX_TREE_NODES = 20_000
#: the largest count of a Repeat or Retry: one tick may run the child this many times (and
#: nested counted nodes multiply), so the count is bounded to keep a tick short
MAX_COUNT = 1000


@dataclass(frozen=True, slots=True)
class _Counted(Node):
    n: int
    child: Node
    params: ClassVar[tuple[str, ...]] = ("n",)
    one_child: ClassVar[bool] = True
    #: the count is of re-ticks within one tick (bounded by :data:`MAX_COUNT`)
    in_one_tick: ClassVar[bool] = True

    def __post_init__(self) -> None:
        if not isinstance(self.n, int) or isinstance(self.n, bool) or self.n < 1:
            raise ValueError(f"{type(self).__name__} count must be an integer >= 1, got {self.n!r}")
        if self.in_one_tick and self.n > MAX_COUNT:
            raise ValueError(
                f"{type(self).__name__} count {self.n} is over the limit of {MAX_COUNT} (one "
                "tick runs the child up to that many times)"
            )
        if not isinstance(self.child, Node):
            raise TypeError(f"{type(self).__name__} child {self.child!r} is not a Node")

    @property
    def children(self) -> tuple[Node, ...]:  # type: ignore[override]
        return (self.child,)

    def with_children(self, children: tuple[Node, ...]) -> Node:
        (child,) = children
        return type(self)(self.n, child)


@dataclass(frozen=True, slots=True)
class Repeat(_Counted):
    """Ticks the child again in the same tick each time it succeeds, until it has succeeded
    ``n`` times (then SUCCESS). Child FAILURE → FAILURE; RUNNING → RUNNING, keeping the count.
    Each iteration is a fresh run of the child: what the last one left RUNNING is halted
    before the next starts (as in the N copies BT.CPP export writes)."""

    keyword: ClassVar[str] = "repeat"


@dataclass(frozen=True, slots=True)
class Retry(_Counted):
    """Ticks the child again in the same tick each time it fails, up to ``n`` attempts in all
    (then FAILURE). Child SUCCESS → SUCCESS; RUNNING → RUNNING, keeping the count. Each attempt
    is a fresh run of the child, as for :class:`Repeat`."""

    keyword: ClassVar[str] = "retry"


@dataclass(frozen=True, slots=True)
class GiveUpAfter(_Counted):
    """Gives up a doomed sub-plan (the lecture's lamp slide): ticks the child and returns its
    status, counting each tick in which the child returns FAILURE; once the child has failed
    ``n`` times in the episode, returns FAILURE without ticking it. The count lives in the
    runner, survives halts and clears only on ``Runner.reset()`` (a new episode). In a
    Fallback this is both of the slide's fixes: the failed alternative is switched off (a
    precondition that deactivates it) and the next one becomes the first option (the swap)."""

    keyword: ClassVar[str] = "give-up-after"
    in_one_tick: ClassVar[bool] = False  # a count over the episode's ticks: no cap needed


@dataclass(frozen=True, slots=True)
class _Constant(Node):
    children: ClassVar[tuple[Node, ...]] = ()
    childless: ClassVar[bool] = True

    def with_children(self, children: tuple[Node, ...]) -> Node:
        if children:
            raise ValueError(f"{type(self).__name__} cannot have children")
        return self


@dataclass(frozen=True, slots=True)
class AlwaysSuccess(_Constant):
    """Returns SUCCESS, ticks nothing (BT.CPP's ``AlwaysSuccess``)."""

    keyword: ClassVar[str] = "always-success"


@dataclass(frozen=True, slots=True)
class AlwaysFailure(_Constant):
    """Returns FAILURE, ticks nothing (BT.CPP's ``AlwaysFailure``)."""

    keyword: ClassVar[str] = "always-failure"


COMPOSITE_KINDS: tuple[type[Node], ...] = (Sequence, Fallback, SequenceMem, FallbackMem)
DECORATOR_KINDS: tuple[type[Node], ...] = (Inverter, ForceSuccess, ForceFailure)
COUNTED_KINDS: tuple[type[Node], ...] = (Repeat, Retry)
CONSTANT_KINDS: tuple[type[Node], ...] = (AlwaysSuccess, AlwaysFailure)
ALL_KINDS: tuple[type[Node], ...] = (
    (Leaf,)
    + COMPOSITE_KINDS
    + (Parallel,)
    + DECORATOR_KINDS
    + COUNTED_KINDS
    + CONSTANT_KINDS
    + (GiveUpAfter,)
)
KIND_BY_KEYWORD: dict[str, type[Node]] = {k.keyword: k for k in ALL_KINDS if k.keyword}

_T = TypeVar("_T")


def per_kind(concern: str, table: dict[type[Node], _T]) -> dict[type[Node], _T]:
    """``table`` (node kind -> what ``concern`` does with it), checked to cover exactly
    :data:`ALL_KINDS`. Every concern that treats kinds differently (a format, the runner, the
    simplifier, drawing) declares one such table, so adding a kind means one entry per concern
    and a forgotten entry fails at import, naming the concern and the kind."""
    missing = [k.__name__ for k in ALL_KINDS if k not in table]
    extra = [k.__name__ for k in table if k not in ALL_KINDS]
    if missing or extra:
        raise TypeError(f"{concern}: node kinds missing {missing}, unknown {extra}")
    return table


def dispatch(table: dict[type[Node], _T], node: Node) -> _T:
    """The entry of a :func:`per_kind` table for ``node``'s kind."""
    try:
        return table[type(node)]
    except KeyError:
        raise TypeError(f"unknown node kind {type(node).__name__}") from None


# --- tree operations (GP needs these) -------------------------------------------------------


def iter_preorder(tree: Node) -> Iterator[Node]:
    """All subtrees in preorder (root first); the position in this order is the node's index."""
    stack = [tree]
    while stack:
        node = stack.pop()
        yield node
        stack.extend(reversed(node.children))


def subtrees(tree: Node) -> list[Node]:
    """The list of subtrees by preorder index: ``subtrees(t)[0] is t``."""
    return list(iter_preorder(tree))


def size(tree: Node) -> int:
    """Number of nodes."""
    n = 0
    stack = [tree]
    while stack:
        node = stack.pop()
        n += 1
        stack.extend(node.children)
    return n


def depth(tree: Node) -> int:
    """Depth of the tree: 1 for a single leaf."""
    if not tree.children:
        return 1
    return 1 + max(depth(c) for c in tree.children)


def leaf_names(tree: Node) -> list[str]:
    """Leaf names in preorder, with repeats."""
    return [n.name for n in iter_preorder(tree) if isinstance(n, Leaf)]


def replace_at(tree: Node, index: int, new: Node) -> Node:
    """A new tree where the subtree at preorder ``index`` is replaced by ``new``."""
    if index == 0:
        return new
    if index < 0:
        raise IndexError(f"subtree index {index} is negative")
    offset = 1
    children = list(tree.children)
    for i, child in enumerate(children):
        n = size(child)
        if index < offset + n:
            children[i] = replace_at(child, index - offset, new)
            return tree.with_children(tuple(children))
        offset += n
    raise IndexError(f"subtree index {index} out of range for a tree of size {offset}")


def path_to(tree: Node, index: int) -> list[int]:
    """Child positions leading from the root to the subtree at preorder ``index``."""
    path: list[int] = []
    node = tree
    while index:
        offset = 1
        for i, child in enumerate(node.children):
            n = size(child)
            if index < offset + n:
                path.append(i)
                node = child
                index -= offset
                break
            offset += n
        else:
            raise IndexError("subtree index out of range")
    return path
