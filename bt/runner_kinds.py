"""How the runner ticks each node kind: a closure per kind (tracing path) and generated
Python code per kind (fast path), in one :func:`evobt.bt.nodes.per_kind` table, ``_KINDS``.

A closure or code emitter gets the preorder index ``i`` of its node; memory lives in
``run._memory[i]`` (generated code: ``m{i}``), ``st`` stamps the tick in which a stateful node
was ticked, ``app(i)`` records a RUNNING node, ``hw(lo, hi)`` halts what runs in a preorder
range at once (:meth:`evobt.bt.runner.Runner._halt_within`). Episode memory (the failure
count of ``give-up-after``) is kept through halts and cleared only by ``Runner.reset()``.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from dataclasses import dataclass
from types import CodeType
from typing import TYPE_CHECKING

from evobt.bt.nodes import (
    AlwaysFailure,
    AlwaysSuccess,
    Fallback,
    FallbackMem,
    ForceFailure,
    ForceSuccess,
    GiveUpAfter,
    Inverter,
    Leaf,
    Node,
    Parallel,
    Repeat,
    Retry,
    Sequence,
    SequenceMem,
    dispatch,
    iter_preorder,
    per_kind,
    size,
)
from evobt.bt.status import Status

if TYPE_CHECKING:
    from evobt.bt.runner import Runner

SUCCESS = Status.SUCCESS
FAILURE = Status.FAILURE
RUNNING = Status.RUNNING

#: how a leaf is ticked: a condition (never RUNNING), an action, an action with halt()
_CONDITION, _ACTION, _HALTABLE = 1, 2, 3

# -- closures per kind (tracing path): (runner, preorder index, node, compiled children) ----

Kids = tuple[Callable[[], Status], ...]


def _reactive_closure(run: Runner, i: int, node: Node, kids: Kids) -> Callable[[], Status]:
    go_on = _GO_ON[type(node)]

    def reactive() -> Status:
        s = go_on
        for k in kids:
            s = k()
            if s is not go_on:
                return s
        return s

    return reactive


def _memory_closure(run: Runner, i: int, node: Node, kids: Kids) -> Callable[[], Status]:
    go_on = _GO_ON[type(node)]
    stamp, ns, mem = run._stamp, run._ns, run._memory[i]
    n = len(kids)

    def memory() -> Status:
        stamp[i] = ns["T"]  # type: ignore[assignment]
        j = mem[0]
        while j < n:
            s = kids[j]()
            if s is RUNNING:
                mem[0] = j
                ns["app"](i)  # type: ignore[operator]
                return s
            if s is not go_on:
                mem[0] = 0
                return s
            j += 1
        mem[0] = 0
        return go_on

    return memory


def _parallel_closure(run: Runner, i: int, node: Node, kids: Kids) -> Callable[[], Status]:
    need = node.threshold  # type: ignore[attr-defined]
    fail_limit = len(kids) - need
    stamp, ns, mem = run._stamp, run._ns, run._memory[i]
    zeros = [0] * len(mem)
    lo, hi = i + 1, i + size(node)
    halt_within = run._halt_within

    def parallel() -> Status:
        stamp[i] = ns["T"]  # type: ignore[assignment]
        for j, k in enumerate(kids):
            if mem[2 + j]:
                continue
            s = k()
            if s is SUCCESS:
                mem[2 + j] = 1
                mem[0] += 1
                if mem[0] >= need:
                    mem[:] = zeros
                    halt_within(lo, hi)
                    return s
            elif s is FAILURE:
                mem[2 + j] = 2
                mem[1] += 1
                if mem[1] > fail_limit:
                    mem[:] = zeros
                    halt_within(lo, hi)
                    return s
        ns["app"](i)  # type: ignore[operator]
        return RUNNING

    return parallel


def _give_up_closure(run: Runner, i: int, node: Node, kids: Kids) -> Callable[[], Status]:
    (k,) = kids
    limit = node.n  # type: ignore[attr-defined]
    fails = run._memory[i]

    def give_up() -> Status:
        if fails[0] >= limit:
            return FAILURE
        s = k()
        if s is FAILURE:
            fails[0] += 1
        return s

    return give_up


def _constant_closure(run: Runner, i: int, node: Node, kids: Kids) -> Callable[[], Status]:
    status = _CONSTANT[type(node)]
    return lambda: status


def _decorator_closure(run: Runner, i: int, node: Node, kids: Kids) -> Callable[[], Status]:
    (k,) = kids
    table = _DECORATOR_TABLE[type(node)]

    def decorator() -> Status:
        return table[k()]

    return decorator


def _counted_closure(run: Runner, i: int, node: Node, kids: Kids) -> Callable[[], Status]:
    (k,) = kids
    target = node.n  # type: ignore[attr-defined]
    loop_on = _GO_ON[type(node)]
    stamp, ns, count = run._stamp, run._ns, run._memory[i]
    lo, hi = i + 1, i + size(node)
    halt_within = run._halt_within

    def counted() -> Status:
        stamp[i] = ns["T"]  # type: ignore[assignment]
        while True:
            s = k()
            if s is RUNNING:
                ns["app"](i)  # type: ignore[operator]
                return s
            if s is not loop_on:
                count[0] = 0
                return s
            count[0] += 1
            if count[0] >= target:
                count[0] = 0
                return s
            halt_within(lo, hi)

    return counted


#: the status on which a composite goes on to its next child (a counter ticks again)
_GO_ON: dict[type[Node], Status] = {
    Sequence: SUCCESS,
    SequenceMem: SUCCESS,
    Repeat: SUCCESS,
    Fallback: FAILURE,
    FallbackMem: FAILURE,
    Retry: FAILURE,
}

_CONSTANT: dict[type[Node], Status] = {AlwaysSuccess: SUCCESS, AlwaysFailure: FAILURE}

_DECORATOR_TABLE: dict[type[Node], dict[Status, Status]] = {
    Inverter: {SUCCESS: FAILURE, FAILURE: SUCCESS, RUNNING: RUNNING},
    ForceSuccess: {SUCCESS: SUCCESS, FAILURE: SUCCESS, RUNNING: RUNNING},
    ForceFailure: {SUCCESS: FAILURE, FAILURE: FAILURE, RUNNING: RUNNING},
}


# -- code generation (fast path) ------------------------------------------------------------


def _leaf_lines(i: int, kind: int) -> list[str]:
    """Statements that tick leaf ``i`` and leave its Status in ``r``."""
    if kind == _CONDITION:
        return [
            f"r = f{i}()",
            "if r is True or r is SUCCESS: r = SUCCESS",
            "elif r is False or r is FAILURE: r = FAILURE",
            f"else: r = norm{i}(r)",
        ]
    if kind == _HALTABLE:
        return [
            f"st[{i}] = T",
            f"r = f{i}()",
            f"if r is RUNNING: app({i})",
            f"elif r is not SUCCESS and r is not FAILURE: r = norm{i}(r)",
        ]
    return [
        f"r = f{i}()",
        f"if r is not SUCCESS and r is not FAILURE and r is not RUNNING: r = norm{i}(r)",
    ]


@functools.lru_cache(maxsize=4096)
def _generated_code(tree: Node, kinds: tuple[int, ...]) -> CodeType:
    """Python code defining ``root()`` for ``tree``: one function per inner node, leaves
    inlined. ``kinds[i]`` tells how leaf ``i`` (preorder) is ticked. Pure, hence cached."""
    nodes = list(iter_preorder(tree))
    pos = 0
    # preorder indices of every node's children
    child_index: list[list[int]] = [[] for _ in nodes]

    def number(node: Node) -> int:
        nonlocal pos
        i = pos
        pos += 1
        child_index[i] = [number(c) for c in node.children]
        return i

    number(tree)
    out: list[str] = []

    def child(j: int, pad: str) -> list[str]:
        if isinstance(nodes[j], Leaf):
            return [pad + line for line in _leaf_lines(j, kinds[j])]
        return [f"{pad}r = n{j}()"]

    for i, node in enumerate(nodes):
        if isinstance(node, Leaf) and i != 0:
            continue
        kids = child_index[i]
        if isinstance(node, Leaf):
            body = [*child(i, "    "), "    return r"]
        else:
            body = dispatch(_KINDS, node).code(i, node, kids, child)
        out.append(f"def n{i}():")
        out += body
    out.append("root = n0")
    return compile("\n".join(out) + "\n", f"<bt.Runner tree of {len(nodes)} nodes>", "exec")


def clear_code_cache() -> None:
    """Forget the compiled code of every tree (this process only): a benchmark that times
    trees as a new generation meets them, their compilation included."""
    _generated_code.cache_clear()


# -- generated code per kind (fast path): (index, node, children's indices, child) -> body ----

Child = Callable[[int, str], list[str]]


def _reactive_code(i: int, node: Node, kids: list[int], child: Child) -> list[str]:
    go_on = _GO_ON[type(node)].name
    body: list[str] = []
    for j in kids[:-1]:
        body += child(j, "    ")
        body.append(f"    if r is not {go_on}: return r")
    body += child(kids[-1], "    ")
    body.append("    return r")
    return body


def _memory_code(i: int, node: Node, kids: list[int], child: Child) -> list[str]:
    go_on = _GO_ON[type(node)].name
    body = [f"    st[{i}] = T", f"    j = m{i}[0]"]
    for pos, j in enumerate(kids):
        body.append(f"    if j <= {pos}:")
        body += child(j, "        ")
        body += [
            "        if r is RUNNING:",
            f"            m{i}[0] = {pos}",
            f"            app({i})",
            "            return r",
            f"        if r is not {go_on}:",
            f"            m{i}[0] = 0",
            "            return r",
        ]
    body += [f"    m{i}[0] = 0", f"    return {go_on}"]
    return body


def _parallel_code(i: int, node: Node, kids: list[int], child: Child) -> list[str]:
    threshold = node.threshold  # type: ignore[attr-defined]
    zeros = [0] * (len(kids) + 2)
    lo, hi = i + 1, i + size(node)
    body = [f"    st[{i}] = T", f"    m = m{i}"]
    for pos, j in enumerate(kids):
        body.append(f"    if not m[{pos + 2}]:")
        body += child(j, "        ")
        body += [
            "        if r is SUCCESS:",
            f"            m[{pos + 2}] = 1",
            "            m[0] += 1",
            f"            if m[0] >= {threshold}:",
            f"                m[:] = {zeros}",
            f"                hw({lo}, {hi})",
            "                return r",
            "        elif r is FAILURE:",
            f"            m[{pos + 2}] = 2",
            "            m[1] += 1",
            f"            if m[1] > {len(kids) - threshold}:",
            f"                m[:] = {zeros}",
            f"                hw({lo}, {hi})",
            "                return r",
        ]
    body += [f"    app({i})", "    return RUNNING"]
    return body


def _decorator_code(i: int, node: Node, kids: list[int], child: Child) -> list[str]:
    table = _DECORATOR_TABLE[type(node)]
    body = child(kids[0], "    ")
    for s in (SUCCESS, FAILURE):
        if table[s] is not s:
            body.append(f"    if r is {s.name}: return {table[s].name}")
    body.append("    return r")
    return body


def _counted_code(i: int, node: Node, kids: list[int], child: Child) -> list[str]:
    loop_on = _GO_ON[type(node)].name
    body = [f"    st[{i}] = T", "    while True:"]
    body += child(kids[0], "        ")
    body += [
        "        if r is RUNNING:",
        f"            app({i})",
        "            return r",
        f"        if r is not {loop_on}:",
        f"            m{i}[0] = 0",
        "            return r",
        f"        m{i}[0] += 1",
        f"        if m{i}[0] >= {node.n}:",  # type: ignore[attr-defined]
        f"            m{i}[0] = 0",
        "            return r",
        f"        hw({i + 1}, {i + size(node)})",
    ]
    return body


def _give_up_code(i: int, node: Node, kids: list[int], child: Child) -> list[str]:
    body = [f"    if m{i}[0] >= {node.n}: return FAILURE"]  # type: ignore[attr-defined]
    body += child(kids[0], "    ")
    body += [f"    if r is FAILURE: m{i}[0] += 1", "    return r"]
    return body


def _constant_code(i: int, node: Node, kids: list[int], child: Child) -> list[str]:
    return [f"    return {_CONSTANT[type(node)].name}"]


def _one_slot(node: Node) -> int:
    return 1


@dataclass(frozen=True)
class _RunKind:
    """How the runner ticks one node kind: its closure (tracing), its generated code (fast
    path) and whether it keeps memory (a resume index or a counter, cleared on halt)."""

    closure: Callable[[Runner, int, Node, Kids], Callable[[], Status]] | None
    code: Callable[[int, Node, list[int], Child], list[str]] | None
    #: how many memory slots a node of the kind needs (None: it keeps no memory)
    memory: Callable[[Node], int] | None = None
    #: True when the memory lasts the episode: kept through halts, cleared only by reset()
    episode: bool = False


_KINDS: dict[type[Node], _RunKind] = per_kind(
    "runner",
    {
        Leaf: _RunKind(None, None),  # leaves are ticked by Runner._leaf_closure / _leaf_lines
        Sequence: _RunKind(_reactive_closure, _reactive_code),
        Fallback: _RunKind(_reactive_closure, _reactive_code),
        SequenceMem: _RunKind(_memory_closure, _memory_code, memory=_one_slot),
        FallbackMem: _RunKind(_memory_closure, _memory_code, memory=_one_slot),
        Parallel: _RunKind(_parallel_closure, _parallel_code, memory=lambda n: len(n.children) + 2),
        Inverter: _RunKind(_decorator_closure, _decorator_code),
        ForceSuccess: _RunKind(_decorator_closure, _decorator_code),
        ForceFailure: _RunKind(_decorator_closure, _decorator_code),
        Repeat: _RunKind(_counted_closure, _counted_code, memory=_one_slot),
        Retry: _RunKind(_counted_closure, _counted_code, memory=_one_slot),
        AlwaysSuccess: _RunKind(_constant_closure, _constant_code),
        AlwaysFailure: _RunKind(_constant_closure, _constant_code),
        GiveUpAfter: _RunKind(_give_up_closure, _give_up_code, memory=_one_slot, episode=True),
    },
)
