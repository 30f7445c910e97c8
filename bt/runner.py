"""Ticking a tree: the runner holds all per-episode state; the tree stays an immutable value.

``Runner(tree, leaves)`` compiles the tree once into nested closures (no per-node objects,
loggers or clocks on the hot path). ``leaves`` maps each leaf name to a zero-argument callable
returning a :class:`Status` (conditions may return ``bool``). A callable with a ``halt()``
method is halted when preempted.

The halt contract: after a tick, every leaf that was RUNNING after the previous tick and was not
ticked in this one gets ``halt()`` called exactly once, in preorder. Memory composites and
Repeat/Retry counters that were RUNNING and are not ticked are halted the same way (their memory
clears). One exception, as in BehaviorTree.CPP: a Parallel that finishes halts at once, in the
same tick, its descendants that are still RUNNING (see :class:`evobt.bt.nodes.Parallel`); they
are listed in ``last_halted`` with the others. ``reset()`` halts whatever runs and clears all
state, for a new episode; it is the only thing that clears the failure counts of
``give-up-after`` nodes (they count per episode, through halts).
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping

from evobt.bt.errors import TreeError, did_you_mean
from evobt.bt.nodes import (
    Leaf,
    Node,
    dispatch,
    iter_preorder,
)
from evobt.bt.runner_kinds import (
    _ACTION,
    _CONDITION,
    _HALTABLE,
    _KINDS,
    _generated_code,
)
from evobt.bt.status import Status
from evobt.bt.vocabulary import Vocabulary

SUCCESS = Status.SUCCESS
FAILURE = Status.FAILURE
RUNNING = Status.RUNNING

LeafFn = Callable[[], "Status | bool"]


class ConditionRunningError(RuntimeError):
    """A condition leaf returned RUNNING (conditions must answer at once)."""


class LeafResultError(TypeError):
    """A leaf callable returned something that is neither a Status nor a bool."""


class Runner:
    """Ticks ``tree`` with the given leaf callables.

    Args:
        tree: the tree to run.
        leaves: leaf name -> callable returning Status or bool.
        conditions: names that are conditions (RUNNING from them is an error); a
            :class:`Vocabulary` may be passed instead.
        trace: record, per tick, each ticked node's preorder index and returned status in
            :attr:`last_trace`, in the order the nodes finished (children before parents).
            Off by default: it costs time.

    Without tracing the tree is compiled to Python source (one function per inner node,
    leaves inlined) and cached per tree shape; with tracing it runs as nested closures.
    Both follow the same semantics (a property test checks they agree).
    """

    def __init__(
        self,
        tree: Node,
        leaves: Mapping[str, LeafFn],
        *,
        conditions: Iterable[str] | Vocabulary = (),
        trace: bool = False,
    ) -> None:
        self.tree = tree
        if isinstance(conditions, Vocabulary):
            conditions = conditions.conditions
        self._conditions = frozenset(conditions)
        self._trace_on = trace
        self.last_trace: list[tuple[int, Status]] = []
        self.last_halted: list[int] = []
        self._t = 0
        nodes = list(iter_preorder(tree))
        self._stamp: list[int] = [0] * len(nodes)
        self._halt_fns: dict[int, Callable[[], None]] = {}
        self._clear_fns: list[Callable[[], None]] = []
        self._memory: dict[int, list[int]] = {}
        self._episode: dict[int, list[int]] = {}
        self._running: list[int] = []
        self._prev_running: list[int] = []
        self._halted_now: list[int] = []
        fns: list[LeafFn | None] = [None] * len(nodes)
        kinds: list[int] = [0] * len(nodes)
        for i, node in enumerate(nodes):
            if isinstance(node, Leaf):
                fn, kinds[i] = self._resolve_leaf(node.name, leaves)
                fns[i] = fn
                if kinds[i] == _HALTABLE:
                    self._halt_fns[i] = fn.halt  # type: ignore[union-attr]
            elif _KINDS[type(node)].memory is not None:
                mem = [0] * _KINDS[type(node)].memory(node)  # type: ignore[misc]
                self._memory[i] = mem
                clear = _clearer(mem)
                if _KINDS[type(node)].episode:  # episode memory survives halts
                    self._episode[i] = mem
                else:
                    self._halt_fns[i] = clear
                self._clear_fns.append(clear)
        self._ns: dict[str, object] = {
            "T": 0,
            "app": self._running.append,
            "hw": self._halt_within,
        }
        if trace:
            self._index = 0
            self._root = self._compile(tree, fns, kinds)
        else:
            code = _generated_code(tree, tuple(kinds))
            ns = self._ns
            ns.update(SUCCESS=SUCCESS, FAILURE=FAILURE, RUNNING=RUNNING, st=self._stamp)
            for i, fn in enumerate(fns):
                if fn is not None:
                    ns[f"f{i}"] = fn
                    ns[f"norm{i}"] = self._normaliser(nodes[i].name, kinds[i])  # type: ignore[attr-defined]
            for i, mem in self._memory.items():
                ns[f"m{i}"] = mem
            exec(code, ns)
            self._root = ns["root"]  # type: ignore[assignment]

    @property
    def ticks(self) -> int:
        """Number of ticks since the runner was built."""
        return self._t

    # -- public ---------------------------------------------------------------------------

    @property
    def failure_counts(self) -> dict[int, int]:
        """Preorder index -> failures counted so far in this episode, per ``give-up-after``."""
        return {i: mem[0] for i, mem in self._episode.items()}

    def set_failure_count(self, index: int, count: int) -> None:
        """Set the failure count of the ``give-up-after`` node at preorder ``index`` (to carry
        an episode's counts over to a rebuilt tree, as ``expand_on_failure`` does)."""
        if index not in self._episode:
            raise KeyError(f"node {index} is not a give-up-after node")
        self._episode[index][0] = count

    def tick(self) -> Status:
        """Tick the root once and apply the halt contract. Returns the root's status."""
        t = self._t + 1
        self._t = t
        ns = self._ns
        ns["T"] = t
        if self._trace_on:
            self.last_trace = []
        status = self._root()
        prev = self._prev_running
        now = self._halted_now
        if prev or now:
            self._apply_halts(t, prev, now)
        elif self.last_halted:
            self.last_halted = []
        running = self._running
        if running or prev:
            self._prev_running = running
            self._running = running = []
            ns["app"] = running.append
        return status

    def _apply_halts(self, t: int, prev: list[int], now: list[int]) -> None:
        """The halt contract after tick ``t``: halt what ran after the last tick and was not
        ticked in this one (except what was halted during the tick, ``now``)."""
        halted: list[int] = []
        if prev:
            stamp = self._stamp
            halted = [i for i in prev if stamp[i] != t]
            if halted and now:
                done = set(now)
                halted = [i for i in halted if i not in done]
            if halted:
                if len(halted) > 1:
                    halted = sorted(set(halted))
                halt_fns = self._halt_fns
                for i in halted:
                    halt_fns[i]()
        if now:
            halted = sorted(set(halted).union(now))
            now.clear()
        if halted or self.last_halted:
            self.last_halted = halted

    def _halt_within(self, lo: int, hi: int) -> None:
        """Halt at once, in preorder, what runs in the preorder range ``[lo, hi)``: nodes ticked
        RUNNING in this tick and nodes RUNNING after the last tick and not ticked since. Called
        when a Parallel finishes (it halts its RUNNING children, as BT.CPP does) and when
        Repeat/Retry starts another iteration of its child (each iteration is a fresh run of
        the child, as the N copies it is exported to in BT.CPP XML)."""
        running, t, stamp = self._running, self._t, self._stamp
        done = set(self._halted_now)
        inside = {j for j in self._prev_running if lo <= j < hi and stamp[j] != t} - done
        live = [j for j in running if lo <= j < hi]
        if live:
            running[:] = [j for j in running if not lo <= j < hi]
            inside.update(live)
        if not inside:
            return
        halt_fns = self._halt_fns
        for j in sorted(inside):
            halt_fns[j]()
        self._halted_now.extend(sorted(inside))

    def reset(self) -> None:
        """Halt everything still RUNNING (once each, in preorder) and clear all memory."""
        pending = sorted(set(self._prev_running))
        for i in pending:
            self._halt_fns[i]()
        self.last_halted = pending
        for clear in self._clear_fns:
            clear()
        self._prev_running = []
        self._running.clear()
        self.last_trace = []

    # -- leaves -----------------------------------------------------------------------------

    def _resolve_leaf(self, name: str, leaves: Mapping[str, LeafFn]) -> tuple[LeafFn, int]:
        try:
            fn = leaves[name]
        except KeyError:
            hint = did_you_mean(name, leaves.keys(), "the leaves given")
            raise TreeError(f"no callable for leaf {name!r}: {hint}", source="runner") from None
        if not callable(fn):
            raise TypeError(f"leaf {name!r} maps to {fn!r}, which is not callable")
        if name in self._conditions:
            return fn, _CONDITION
        if callable(getattr(fn, "halt", None)):
            return fn, _HALTABLE
        return fn, _ACTION

    def _normaliser(self, name: str, kind: int) -> Callable[[object], Status]:
        """Maps a leaf's non-Status result to a Status, or raises the error naming the leaf."""

        def norm(r: object) -> Status:
            if r is True:
                return SUCCESS
            if r is False:
                return FAILURE
            if kind == _CONDITION and r is RUNNING:
                raise ConditionRunningError(
                    f"condition {name!r} returned RUNNING; conditions must return "
                    "SUCCESS/FAILURE (or True/False)"
                )
            raise LeafResultError(f"leaf {name!r} returned {r!r}; expected a Status or a bool")

        return norm

    # -- closure compilation (tracing) ------------------------------------------------------

    def _compile(
        self, node: Node, fns: list[LeafFn | None], kinds: list[int]
    ) -> Callable[[], Status]:
        i = self._index
        self._index += 1
        fn = self._compile_node(i, node, fns, kinds)

        def traced(f: Callable[[], Status] = fn, i: int = i) -> Status:
            s = f()
            self.last_trace.append((i, s))
            return s

        return traced

    def _compile_node(
        self, i: int, node: Node, fns: list[LeafFn | None], kinds: list[int]
    ) -> Callable[[], Status]:
        if isinstance(node, Leaf):
            return self._leaf_closure(i, node, fns[i], kinds[i])
        kids = tuple(self._compile(c, fns, kinds) for c in node.children)
        return dispatch(_KINDS, node).closure(self, i, node, kids)

    def _leaf_closure(
        self, i: int, node: Leaf, fn: LeafFn | None, kind: int
    ) -> Callable[[], Status]:
        stamp, ns = self._stamp, self._ns
        norm = self._normaliser(node.name, kind)

        def leaf() -> Status:
            stamp[i] = ns["T"]  # type: ignore[assignment]
            r = fn()  # type: ignore[misc]
            if r is RUNNING:
                if kind == _CONDITION:
                    return norm(r)
                if kind == _HALTABLE:
                    ns["app"](i)  # type: ignore[operator]
                return r
            if r is SUCCESS or r is FAILURE:
                return r
            return norm(r)

        return leaf


def _clearer(mem: list[int]) -> Callable[[], None]:
    if len(mem) == 1:

        def clear() -> None:
            mem[0] = 0

        return clear
    zeros = [0] * len(mem)

    def clear_all() -> None:
        mem[:] = zeros

    return clear_all
