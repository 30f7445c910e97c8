"""Ticking a tree: the runner holds all per-episode state; the tree stays an immutable value.

``Runner(tree, leaves)`` compiles the tree once into nested closures (no per-node objects,
loggers or clocks on the hot path). ``leaves`` maps each leaf name to a zero-argument callable
returning a :class:`Status` (conditions may return ``bool``). A callable with a ``halt()``
method is halted when preempted.

The halt contract: after a tick, every leaf that was RUNNING after the previous tick and was not
ticked in this one gets ``halt()`` called exactly once, in preorder. Memory composites and
Repeat/Retry counters that were RUNNING and are not ticked are halted the same way (their memory
clears). ``reset()`` halts whatever runs and clears all state, for a new episode.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping

from evobt.bt.errors import TreeError, did_you_mean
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
            :attr:`last_trace` (off by default: it costs time).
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
        self.ticks = 0
        self._stamp: list[int] = []
        self._halt_fns: dict[int, Callable[[], None]] = {}
        self._clear_fns: list[Callable[[], None]] = []
        self._running: list[int] = []
        self._prev_running: list[int] = []
        self._tick_no = [0]
        self._index = 0
        self._running_append = self._running.append
        self._root = self._compile(tree, leaves)

    # -- public ---------------------------------------------------------------------------

    def tick(self) -> Status:
        """Tick the root once and apply the halt contract. Returns the root's status."""
        self._tick_no[0] += 1
        self.ticks += 1
        if self._trace_on:
            self.last_trace = []
        status = self._root()
        prev = self._prev_running
        if prev:
            t = self._tick_no[0]
            stamp = self._stamp
            halted = [i for i in dict.fromkeys(prev) if stamp[i] != t]
            if halted:
                halted.sort()
                self.last_halted = halted
                for i in halted:
                    self._halt_fns[i]()
            elif self.last_halted:
                self.last_halted = []
        elif self.last_halted:
            self.last_halted = []
        self._prev_running = self._running
        self._running = []
        self._running_append = self._running.append
        return status

    def reset(self) -> None:
        """Halt everything still RUNNING (once each, in preorder) and clear all memory."""
        pending = sorted(dict.fromkeys(self._prev_running))
        for i in pending:
            self._halt_fns[i]()
        self.last_halted = pending
        for clear in self._clear_fns:
            clear()
        self._prev_running = []
        self._running.clear()
        self.last_trace = []

    # -- compilation ----------------------------------------------------------------------

    def _new_index(self) -> int:
        i = self._index
        self._index += 1
        self._stamp.append(0)
        return i

    def _compile(self, node: Node, leaves: Mapping[str, LeafFn]) -> Callable[[], Status]:
        i = self._new_index()
        fn = self._compile_node(i, node, leaves)
        if self._trace_on:

            def traced(f: Callable[[], Status] = fn, i: int = i) -> Status:
                s = f()
                self.last_trace.append((i, s))
                return s

            return traced
        return fn

    def _compile_node(
        self, i: int, node: Node, leaves: Mapping[str, LeafFn]
    ) -> Callable[[], Status]:
        stamp, tick_no = self._stamp, self._tick_no
        runner = self
        if isinstance(node, Leaf):
            return self._compile_leaf(i, node, leaves)
        kids = tuple(self._compile(c, leaves) for c in node.children)
        if isinstance(node, Sequence):
            if len(kids) == 1:
                return kids[0]

            def sequence() -> Status:
                for k in kids:
                    s = k()
                    if s is not SUCCESS:
                        return s
                return SUCCESS

            return sequence
        if isinstance(node, Fallback):
            if len(kids) == 1:
                return kids[0]

            def fallback() -> Status:
                for k in kids:
                    s = k()
                    if s is not FAILURE:
                        return s
                return FAILURE

            return fallback
        if isinstance(node, (SequenceMem, FallbackMem)):
            go_on = SUCCESS if isinstance(node, SequenceMem) else FAILURE
            mem = [0]
            n = len(kids)

            def memory() -> Status:
                stamp[i] = tick_no[0]
                j = mem[0]
                while j < n:
                    s = kids[j]()
                    if s is RUNNING:
                        mem[0] = j
                        runner._running_append(i)
                        return s
                    if s is not go_on:
                        mem[0] = 0
                        return s
                    j += 1
                mem[0] = 0
                return go_on

            def clear() -> None:
                mem[0] = 0

            self._halt_fns[i] = clear
            self._clear_fns.append(clear)
            return memory
        if isinstance(node, Parallel):
            need = node.threshold
            fail_limit = len(kids) - need

            def parallel() -> Status:
                ok = bad = 0
                for k in kids:
                    s = k()
                    if s is SUCCESS:
                        ok += 1
                    elif s is FAILURE:
                        bad += 1
                if ok >= need:
                    return SUCCESS
                if bad > fail_limit:
                    return FAILURE
                return RUNNING

            return parallel
        if isinstance(node, Inverter):
            (k,) = kids

            def inverter() -> Status:
                s = k()
                if s is SUCCESS:
                    return FAILURE
                if s is FAILURE:
                    return SUCCESS
                return s

            return inverter
        if isinstance(node, ForceSuccess):
            (k,) = kids

            def force_success() -> Status:
                s = k()
                return RUNNING if s is RUNNING else SUCCESS

            return force_success
        if isinstance(node, ForceFailure):
            (k,) = kids

            def force_failure() -> Status:
                s = k()
                return RUNNING if s is RUNNING else FAILURE

            return force_failure
        if isinstance(node, (Repeat, Retry)):
            (k,) = kids
            target = node.n
            # Repeat loops on SUCCESS, Retry on FAILURE; the other outcome ends at once.
            loop_on = SUCCESS if isinstance(node, Repeat) else FAILURE
            count = [0]

            def counted() -> Status:
                stamp[i] = tick_no[0]
                while True:
                    s = k()
                    if s is RUNNING:
                        runner._running_append(i)
                        return s
                    if s is not loop_on:
                        count[0] = 0
                        return s
                    count[0] += 1
                    if count[0] >= target:
                        count[0] = 0
                        return s

            def clear_count() -> None:
                count[0] = 0

            self._halt_fns[i] = clear_count
            self._clear_fns.append(clear_count)
            return counted
        raise TypeError(f"unknown node kind {type(node).__name__}")

    def _compile_leaf(
        self, i: int, node: Leaf, leaves: Mapping[str, LeafFn]
    ) -> Callable[[], Status]:
        name = node.name
        try:
            fn = leaves[name]
        except KeyError:
            raise TreeError(
                f"no callable for leaf {name!r}: {did_you_mean(name, leaves.keys())}",
                source="runner",
            ) from None
        if not callable(fn):
            raise TypeError(f"leaf {name!r} maps to {fn!r}, which is not callable")

        def bad(r: object) -> Status:
            if name in self._conditions and r is RUNNING:
                raise ConditionRunningError(
                    f"condition {name!r} returned RUNNING; conditions must return "
                    "SUCCESS/FAILURE (or True/False)")
            raise LeafResultError(
                f"leaf {name!r} returned {r!r}; expected a Status or a bool")

        if name in self._conditions:

            def condition() -> Status:
                r = fn()
                if r is True or r is SUCCESS:
                    return SUCCESS
                if r is False or r is FAILURE:
                    return FAILURE
                return bad(r)

            return condition

        halt = getattr(fn, "halt", None)
        if halt is None:

            def action() -> Status:
                r = fn()
                if r is SUCCESS or r is FAILURE or r is RUNNING:
                    return r
                if r is True:
                    return SUCCESS
                if r is False:
                    return FAILURE
                return bad(r)

            return action

        stamp, tick_no = self._stamp, self._tick_no
        runner = self
        self._halt_fns[i] = halt

        def haltable_action() -> Status:
            stamp[i] = tick_no[0]
            r = fn()
            if r is RUNNING:
                runner._running_append(i)
                return r
            if r is SUCCESS or r is FAILURE:
                return r
            if r is True:
                return SUCCESS
            if r is False:
                return FAILURE
            return bad(r)

        return haltable_action

