"""Backward chaining: build behaviour trees from goals and action models.

The lecture's "Design BT using Planning (Backward Chaining)", with conflict handling in the
spirit of Colledanchise and Ögren's PA-BT. See ``docs/planning.md`` for the user guide.

Tree shape. A goal condition ``c`` that some actions achieve becomes
``(? c (-> pre(a1)... a1) (-> pre(a2)... a2) ...)`` over the actions whose ``post`` contains
``c``, in **declaration order** of the actions (an action without preconditions appears as the
bare action leaf). Every precondition is expanded the same way, one level deeper, until no
action achieves it, it already appears on the path above it (no cycles), or its level exceeds
``max_depth`` (goals are level 1). Several goals are put in a Sequence; one goal is its own tree.

Conflicts. In a Sequence, the child that achieves condition ``s`` *secures* ``s``. A conflict is
a later child whose subtree contains an action that may falsify (``breaks``) a condition secured
by an earlier child. An action falsifying its *own* preconditions (``place`` breaking
``object_in_gripper``) is not a conflict: its Sequence is done when it runs. Resolution:

1. raise priority: reorder the Sequence so that each subtree comes before every condition it can
   falsify (a stable topological order: declaration order wherever there is no constraint). A
   subtree that is already leftmost in its own Sequence but falsifies a condition secured higher
   up is moved with its whole branch in that higher Sequence ("up a level");
2. when no order works (a cycle), drop the alternatives that falsify the earlier-secured
   condition (the lecture's "Turn light off" -> "Hide camera" fix), keeping declaration order;
3. a condition that loses *all* its alternatives this way is an unresolved :class:`Conflict`.
   :func:`plan` raises :class:`ConflictError` listing them, with the safe (pruned) tree in
   its ``tree``.

:func:`plan` is the entry point; ``backward_chain`` and ``chain`` are kept for callers
outside ``bt/`` (same trees).
"""

from __future__ import annotations

import copy
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field

from evobt.bt import plan_search
from evobt.bt.errors import did_you_mean
from evobt.bt.nodes import Fallback, GiveUpAfter, Leaf, Node, Sequence
from evobt.bt.runner import Runner
from evobt.bt.status import Status
from evobt.bt.vocabulary import Vocabulary

DEFAULT_MAX_DEPTH = 10
#: size limit of a planned tree (nodes, about); beyond it planning fails with PlanningError
MAX_NODES = 200_000
FORMS = ("explicit", "implicit")


@dataclass(frozen=True)
class ActionTemplate:
    """An action model: the action leaf ``name``, the conditions that must hold before it
    (``pre``), the conditions it achieves (``post``) and those it may falsify (``breaks``)."""

    name: str
    pre: tuple[str, ...] = ()
    post: tuple[str, ...] = ()
    breaks: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        for field_name in ("pre", "post", "breaks"):
            value = getattr(self, field_name)
            if isinstance(value, str):
                value = (value,)
            object.__setattr__(self, field_name, tuple(value))


class PlanningError(ValueError):
    """Bad planning input (goals, action models, form) or a plan that cannot be built."""


class UnknownGoalError(PlanningError):
    """A goal names a condition that neither the action models nor the vocabulary know."""

    def __init__(self, message: str, unknown: tuple[str, ...]) -> None:
        super().__init__(message)
        self.unknown = unknown


@dataclass(frozen=True)
class Conflict:
    """An unresolved conflict: every way of achieving ``achieving`` inside ``where`` uses an
    action (``actions``) that may falsify ``falsifies``, a condition secured earlier there."""

    achieving: str
    falsifies: str
    actions: tuple[str, ...]
    where: str

    def __str__(self) -> str:
        acts = ", ".join(self.actions)
        return (
            f"{self.achieving!r} can only be achieved by {acts}, which may falsify "
            f"{self.falsifies!r} secured earlier in {self.where}; no order or alternative "
            "avoids it"
        )


class ConflictError(PlanningError):
    """Backward chaining met conflicts it could not resolve. ``conflicts`` lists them;
    ``tree`` is the safe tree with the conflicting alternatives removed."""

    def __init__(self, conflicts: tuple[Conflict, ...], tree: Node) -> None:
        self.conflicts = conflicts
        self.tree = tree
        lines = "\n  ".join(str(c) for c in conflicts)
        super().__init__(f"{len(conflicts)} unresolved conflict(s):\n  {lines}")


@dataclass(frozen=True)
class PlanResult:
    """A planned tree and the conflicts that could not be resolved (empty when none)."""

    tree: Node
    conflicts: tuple[Conflict, ...] = ()

    @property
    def ok(self) -> bool:
        return not self.conflicts


# --- the domain --------------------------------------------------------------------------


@dataclass(frozen=True)
class _Domain:
    actions: tuple[ActionTemplate, ...]
    achievers: Mapping[str, tuple[ActionTemplate, ...]]
    conditions: frozenset[str]


def _domain(actions: Iterable[ActionTemplate]) -> _Domain:
    acts = tuple(actions)
    seen: set[str] = set()
    for a in acts:
        if not isinstance(a, ActionTemplate):
            raise PlanningError(f"action model {a!r} is not an ActionTemplate")
        if not a.name or not isinstance(a.name, str):
            raise PlanningError(f"action model {a!r} needs a non-empty name")
        if a.name in seen:
            raise PlanningError(f"action {a.name!r} is declared twice; names must be unique")
        seen.add(a.name)
    conds = {c for a in acts for c in (*a.pre, *a.post, *a.breaks)}
    clash = sorted(conds & seen)
    if clash:
        raise PlanningError(
            f"names used both as action and as condition: {clash}; a condition must not be "
            "named like an action"
        )
    achievers: dict[str, list[ActionTemplate]] = {}
    for a in acts:
        for c in dict.fromkeys(a.post):
            achievers.setdefault(c, []).append(a)
    return _Domain(acts, {c: tuple(v) for c, v in achievers.items()}, frozenset(conds))


def _check_goals(
    goals: Iterable[str] | str, domain: _Domain, conditions: Iterable[str] | Vocabulary | None
) -> tuple[str, ...]:
    if isinstance(goals, str):
        goals = (goals,)
    goals = tuple(dict.fromkeys(goals))
    if not goals:
        raise PlanningError("no goals given: backward chaining needs at least one goal condition")
    if isinstance(conditions, Vocabulary):
        known = set(conditions.conditions)
    elif conditions is not None:
        known = set(conditions)
    else:
        known = set(domain.conditions)
    action_names = {a.name for a in domain.actions}
    bad = tuple(g for g in goals if g not in known or g in action_names)
    if bad:
        hints = "; ".join(f"{g!r}: {did_you_mean(g, sorted(known))}" for g in bad)
        raise UnknownGoalError(
            f"unknown goal condition(s) {list(bad)} ({hints}); known conditions: {sorted(known)}",
            bad,
        )
    return goals


# --- the plan as an editable structure -----------------------------------------------------


@dataclass(eq=False)
class _Cond:
    """A condition and the ways (alternatives) to achieve it."""

    cond: str
    level: int
    ancestors: frozenset[str]
    ways: list[_Way] = field(default_factory=list)
    expanded: bool = False
    #: still unexpanded but expandable (the reactive variant may give it ways later)
    pending: bool = False


@dataclass(eq=False)
class _Way:
    """One alternative: achieve the preconditions (in order), then run the action."""

    action: ActionTemplate
    pres: list[_Cond]


def _expandable(c: _Cond, domain: _Domain, max_depth: int) -> bool:
    return (
        not c.expanded
        and c.level <= max_depth
        and c.cond not in c.ancestors
        and c.cond in domain.achievers
    )


def _expand_one(c: _Cond, domain: _Domain, max_depth: int) -> None:
    """Give ``c`` its alternatives, with unexpanded preconditions."""
    c.expanded = True
    c.pending = False
    below = c.ancestors | {c.cond}
    c.ways = [
        _Way(a, [_new_cond(p, c.level + 1, below, domain, max_depth) for p in dict.fromkeys(a.pre)])
        for a in domain.achievers[c.cond]
    ]


def _new_cond(
    cond: str, level: int, ancestors: frozenset[str], domain: _Domain, max_depth: int
) -> _Cond:
    c = _Cond(cond, level, ancestors)
    c.pending = _expandable(c, domain, max_depth)
    return c


def _expand_all(c: _Cond, domain: _Domain, max_depth: int, budget: list[int]) -> None:
    if _expandable(c, domain, max_depth):
        _expand_one(c, domain, max_depth)
        budget[0] -= sum(2 + len(w.pres) for w in c.ways)
        if budget[0] < 0:
            raise PlanningError(
                f"the backward-chained tree exceeds {MAX_NODES} nodes at max_depth={max_depth};"
                " lower max_depth"
            )
    for w in c.ways:
        for p in w.pres:
            _expand_all(p, domain, max_depth, budget)


def _stable_topo(n: int, preds: list[set[int]]) -> list[int] | None:
    """Order 0..n-1 so that preds come first; smallest index first among the free ones."""
    done: set[int] = set()
    order: list[int] = []
    while len(order) < n:
        free = [i for i in range(n) if i not in done and preds[i] <= done]
        if not free:
            return None
        order.append(free[0])
        done.add(free[0])
    return order


def _cycle_edges(n: int, preds: list[set[int]], done: set[int]) -> list[tuple[int, int]]:
    """The edges (k, i) 'k must precede i' of one cycle among the children not in ``done``."""
    start = min(i for i in range(n) if i not in done)
    path = [start]
    pos = {start: 0}
    while True:
        nxt = min(k for k in preds[path[-1]] if k not in done)
        if nxt in pos:
            cyc = path[pos[nxt] :] + [nxt]
            break
        pos[nxt] = len(path)
        path.append(nxt)
    # cyc[j+1] must precede cyc[j]
    return [(cyc[j + 1], cyc[j]) for j in range(len(cyc) - 1)]


def _count_ways(c: _Cond) -> int:
    return sum(1 + sum(_count_ways(p) for p in w.pres) for w in c.ways)


def _cut_cost(child: _Cond, falsified: str) -> tuple[int, int]:
    """(conditions left without alternatives, alternatives removed) if ``child`` is pruned."""
    trial = copy.deepcopy(child)
    emptied: list[tuple[_Cond, tuple[str, ...]]] = []
    plan_search.prune(trial, falsified, emptied)
    return len(emptied), _count_ways(child) - _count_ways(trial)


def _resolve_sequence(children: list[_Cond], where: str, conflicts: list[Conflict]) -> list[_Cond]:
    """Reorder (and if needed prune) ``children`` so that no child's subtree may falsify a
    condition secured by a child to its left."""
    # A child that may falsify a sibling's condition which nothing in the tree can re-achieve
    # dooms the Sequence in either order: drop those alternatives first.
    for i, fixed in enumerate(children):
        if fixed.ways or fixed.pending:
            continue
        for k, other in enumerate(children):
            if k != i and fixed.cond in plan_search.breaks(other):
                emptied: list[tuple[_Cond, tuple[str, ...]]] = []
                plan_search.prune(other, fixed.cond, emptied)
                for c, dropped in emptied:
                    conflict = Conflict(c.cond, fixed.cond, dropped, where)
                    if conflict not in conflicts:
                        conflicts.append(conflict)
    while True:
        n = len(children)
        secured = [c.cond for c in children]
        br = [plan_search.breaks(c) for c in children]
        preds = [{k for k in range(n) if k != i and secured[i] in br[k]} for i in range(n)]
        order = _stable_topo(n, preds)
        if order is not None:
            return [children[j] for j in order]
        done: set[int] = set()
        # recompute the part the topological sort could place, to find a cycle in the rest
        while True:
            free = [i for i in range(n) if i not in done and preds[i] <= done]
            if not free:
                break
            done.add(free[0])
        # Break the cycle where pruning costs least: fewest conditions left without any
        # alternative, then fewest alternatives removed, then prefer pruning the later child
        # (keeping declaration priority), then by position.
        edges = _cycle_edges(n, preds, done)
        k, i = min(edges, key=lambda e: (*_cut_cost(children[e[0]], secured[e[1]]), e[1] > e[0], e))
        emptied: list[tuple[_Cond, tuple[str, ...]]] = []
        plan_search.prune(children[k], secured[i], emptied)
        for c, dropped in emptied:
            conflict = Conflict(c.cond, secured[i], dropped, where)
            if conflict not in conflicts:
                conflicts.append(conflict)


def _resolve(c: _Cond, conflicts: list[Conflict]) -> None:
    """Resolve conflicts bottom-up in every precondition Sequence below ``c``."""
    for w in c.ways:
        for p in w.pres:
            _resolve(p, conflicts)
        if len(w.pres) > 1:
            w.pres = _resolve_sequence(w.pres, f"the preconditions of {w.action.name!r}", conflicts)


def _resolve_goals(goals: list[_Cond], conflicts: list[Conflict]) -> list[_Cond]:
    for g in goals:
        _resolve(g, conflicts)
    if len(goals) > 1:
        return _resolve_sequence(goals, "the goal Sequence", conflicts)
    return goals


# --- emitting trees ---------------------------------------------------------------------


def _emit(
    goals: list[_Cond], doomed_after: int | None = None, wrapped: dict[int, _Way] | None = None
) -> tuple[Node, list[_Cond | None]]:
    """The tree, and per preorder index the unexpanded condition leaf there (else None).
    With ``doomed_after=K`` every alternative but the last of a Fallback with several is
    wrapped in ``(give-up-after K ...)``; ``wrapped`` then receives preorder index -> way."""
    owners: list[_Cond | None] = []

    def cond_node(c: _Cond) -> Node:
        if not c.ways:
            owners.append(c)
            return Leaf(c.cond)
        owners.append(None)  # the Fallback
        owners.append(None)  # its first child: the condition, already expanded
        kids: list[Node] = [Leaf(c.cond)]
        for j, w in enumerate(c.ways):
            if doomed_after is None or j == len(c.ways) - 1:
                kids.append(way_node(w))
                continue
            if wrapped is not None:
                wrapped[len(owners)] = w
            owners.append(None)  # the give-up-after node
            kids.append(GiveUpAfter(doomed_after, way_node(w)))
        return Fallback(tuple(kids))

    def way_node(w: _Way) -> Node:
        if not w.pres:
            owners.append(None)
            return Leaf(w.action.name)
        owners.append(None)  # the Sequence
        kids = [cond_node(p) for p in w.pres]
        owners.append(None)
        kids.append(Leaf(w.action.name))
        return Sequence(tuple(kids))

    if len(goals) == 1:
        return cond_node(goals[0]), owners
    owners.append(None)
    tree = Sequence(tuple(cond_node(g) for g in goals))
    return tree, owners


def _implicit(goals: list[_Cond]) -> Node:
    def two_level(g: _Cond) -> Node:
        if not g.ways:
            return Leaf(g.cond)
        ways: list[_Way] = []
        queue = [g]
        while queue:
            c = queue.pop(0)
            for w in c.ways:
                expandable = [p.cond for p in w.pres if p.ways]
                if len(expandable) > 1:
                    raise PlanningError(
                        f"the implicit-sequence form needs each action to have at most one "
                        f"precondition that other actions achieve; {w.action.name!r} has "
                        f"{expandable}: use form='explicit'"
                    )
                ways.append(w)
                queue.extend(w.pres)
        kids: list[Node] = [Leaf(g.cond)]
        for w in ways:
            seq = [Leaf(p.cond) for p in w.pres] + [Leaf(w.action.name)]
            kids.append(seq[0] if len(seq) == 1 else Sequence(tuple(seq)))
        return Fallback(tuple(kids))

    if len(goals) == 1:
        return two_level(goals[0])
    return Sequence(tuple(two_level(g) for g in goals))


# --- public API -------------------------------------------------------------------------


def _check_depth(max_depth: int) -> None:
    if not isinstance(max_depth, int) or isinstance(max_depth, bool) or max_depth < 0:
        raise PlanningError(f"max_depth must be an integer >= 0, got {max_depth!r}")


def _check_doomed(doomed_after: int | None, form: str = "explicit") -> None:
    if doomed_after is None:
        return
    if not isinstance(doomed_after, int) or isinstance(doomed_after, bool) or doomed_after < 1:
        raise PlanningError(f"doomed_after must be an integer >= 1, got {doomed_after!r}")
    if form != "explicit":
        raise PlanningError(
            "doomed_after needs form='explicit': the implicit form's entries fail whenever "
            "their condition does not hold yet, so counting their failures would give up "
            "sound sub-plans"
        )


def _planned(
    goals: Iterable[str] | str,
    actions: Iterable[ActionTemplate],
    max_depth: int,
    conditions: Iterable[str] | Vocabulary | None,
    lookahead: bool = False,
) -> tuple[list[_Cond], list[Conflict]]:
    _check_depth(max_depth)
    domain = _domain(actions)
    names = _check_goals(goals, domain, conditions)
    roots = [_new_cond(g, 1, frozenset(), domain, max_depth) for g in names]
    budget = [MAX_NODES]
    for r in roots:
        _expand_all(r, domain, max_depth, budget)
    raw = copy.deepcopy(roots) if lookahead else None
    conflicts: list[Conflict] = []
    roots = _resolve_goals(roots, conflicts)
    if lookahead and _may_falsify(roots):
        roots = plan_search.improve(
            roots,
            domain.actions,
            sorted(domain.conditions),
            raw,
            lambda g: _resolve(g, []),
        )[0]
    return roots, conflicts


def _may_falsify(roots: list[_Cond]) -> bool:
    """Whether some action of the tree may falsify a condition the tree tests."""
    tested: set[str] = set()
    broken: set[str] = set()

    def walk(c: _Cond) -> None:
        tested.add(c.cond)
        for w in c.ways:
            broken.update(w.action.breaks)
            for p in w.pres:
                walk(p)

    for r in roots:
        walk(r)
    return bool(tested & broken)


def plan(
    goals: Iterable[str] | str,
    actions: Iterable[ActionTemplate],
    *,
    max_depth: int = DEFAULT_MAX_DEPTH,
    form: str = "explicit",
    conditions: Iterable[str] | Vocabulary | None = None,
    doomed_after: int | None = None,
    lookahead: bool = True,
) -> Node:
    """The backward-chained tree for ``goals`` over ``actions``: the one entry point.

    ``max_depth``: conditions at levels 1..max_depth are expanded (goals are level 1; 0 gives
    the bare goal conditions). ``form``: ``"explicit"`` (the full backward-chained tree) or
    ``"implicit"`` (the lecture's two-level implicit-sequence form). ``conditions``: the valid
    goal names (default: every condition the action models mention). ``doomed_after=K``:
    every alternative but the last of each Fallback with several is wrapped in
    ``(give-up-after K ...)``, so a sub-plan that fails K times in an episode is abandoned
    for the next (the lamp slide; explicit form only). ``lookahead``: where the tree misses
    a state from which the action models reach the goals, reorder or drop alternatives,
    goals and preconditions by a bounded search over the models (``bt/plan_search.py``;
    explicit form only; a tree without misses is unchanged).

    Errors (all ``ValueError``s): :class:`UnknownGoalError` naming unknown goals,
    :class:`PlanningError` for bad models/depth/form, :class:`ConflictError` listing the
    unresolved conflicts, whose ``.tree`` is the safe tree without the conflicting
    alternatives (catch it to use that tree)."""
    result = _chain(goals, actions, max_depth, form, conditions, doomed_after, lookahead)
    if result.conflicts:
        raise ConflictError(result.conflicts, result.tree)
    return result.tree


def _chain(
    goals: Iterable[str] | str,
    actions: Iterable[ActionTemplate],
    max_depth: int,
    form: str,
    conditions: Iterable[str] | Vocabulary | None,
    doomed_after: int | None = None,
    lookahead: bool = False,
) -> PlanResult:
    if form not in FORMS:
        raise PlanningError(f"unknown form {form!r}; expected one of {list(FORMS)}")
    _check_doomed(doomed_after, form)
    lookahead = lookahead and form == "explicit"
    roots, conflicts = _planned(goals, actions, max_depth, conditions, lookahead)
    tree = _emit(roots, doomed_after)[0] if form == "explicit" else _implicit(roots)
    return PlanResult(tree, tuple(conflicts))


# --- backward-compatible names (used outside bt/; new code calls plan) ------------------


def backward_chain(
    goals: Iterable[str] | str,
    actions: Iterable[ActionTemplate],
    max_depth: int = DEFAULT_MAX_DEPTH,
    *,
    conditions: Iterable[str] | Vocabulary | None = None,
) -> Node:
    """Backward-compatible name of ``plan(goals, actions, max_depth=..., conditions=...)``."""
    return plan(goals, actions, max_depth=max_depth, conditions=conditions)


def chain(
    goals: Iterable[str] | str,
    actions: Iterable[ActionTemplate],
    *,
    max_depth: int = DEFAULT_MAX_DEPTH,
    form: str = "explicit",
    conditions: Iterable[str] | Vocabulary | None = None,
    doomed_after: int | None = None,
    lookahead: bool = True,
) -> PlanResult:
    """Backward-compatible (docs/planning.md): :func:`plan` returning the conflicts in a
    :class:`PlanResult` instead of raising :class:`ConflictError` (which carries the same
    ``tree`` and ``conflicts``)."""
    return _chain(goals, actions, max_depth, form, conditions, doomed_after, lookahead)


def find_conflicts(
    goals: Iterable[str] | str,
    actions: Iterable[ActionTemplate],
    *,
    max_depth: int = DEFAULT_MAX_DEPTH,
    conditions: Iterable[str] | Vocabulary | None = None,
) -> list[tuple[str, str, str]]:
    """Conflicts of the *unresolved* backward-chained tree (declaration order, nothing
    pruned): triples ``(where, action, falsified)`` — ``action`` sits in a Sequence child to
    the right of the child securing ``falsified``. For diagnosis and tests."""
    _check_depth(max_depth)
    domain = _domain(actions)
    roots = [_Cond(g, 1, frozenset()) for g in _check_goals(goals, domain, conditions)]
    budget = [MAX_NODES]
    for r in roots:
        _expand_all(r, domain, max_depth, budget)
    found: list[tuple[str, str, str]] = []

    def actions_in(c: _Cond) -> list[ActionTemplate]:
        out = []
        for w in c.ways:
            out.append(w.action)
            for p in w.pres:
                out.extend(actions_in(p))
        return out

    def check(children: list[_Cond], where: str) -> None:
        for k, later in enumerate(children):
            for a in actions_in(later):
                for earlier in children[:k]:
                    if earlier.cond in a.breaks and earlier.cond != later.cond:
                        found.append((where, a.name, earlier.cond))

    def walk(c: _Cond) -> None:
        for w in c.ways:
            check(w.pres, f"the preconditions of {w.action.name!r}")
            for p in w.pres:
                walk(p)

    check(roots, "the goal Sequence")
    for r in roots:
        walk(r)
    return list(dict.fromkeys(found))


@dataclass(frozen=True)
class ExpansionResult:
    """Outcome of :func:`expand_on_failure`: the final tree, the last tick's status, ticks
    used, the conditions expanded (in order) and unresolved conflicts met on the way."""

    tree: Node
    status: Status
    ticks: int
    expanded: tuple[str, ...]
    conflicts: tuple[Conflict, ...]

    @property
    def reached(self) -> bool:
        """True when the last tick returned SUCCESS (the goals hold)."""
        return self.status is Status.SUCCESS


def expand_on_failure(
    goals: Iterable[str] | str,
    actions: Iterable[ActionTemplate],
    leaves: Mapping[str, Callable[[], Status | bool]],
    *,
    advance: Callable[[], bool | None] | None = None,
    max_depth: int = DEFAULT_MAX_DEPTH,
    max_ticks: int = 10_000,
    conditions: Iterable[str] | Vocabulary | None = None,
    doomed_after: int | None = None,
) -> ExpansionResult:
    """Reactive backward chaining (PA-BT style): plan while acting.

    Start from the bare goal conditions; tick the tree with ``leaves`` (callables bound to a
    live environment), calling ``advance()`` after each tick (an environment step; a true
    return value ends the episode). While the tree is RUNNING, keep ticking. When it FAILS,
    expand the first condition (in tick order) that failed in that tick and can be expanded
    (some action achieves it, not on its own path, level <= ``max_depth``), one level only,
    then resolve conflicts as :func:`chain` does and go on ticking the same world. Stops when
    a tick returns SUCCESS, nothing failing can be expanded, the episode ends, or after
    ``max_ticks`` ticks. ``doomed_after=K`` wraps alternatives as :func:`plan` does; the
    failure counts carry over from one expansion to the next (one episode).
    """
    _check_depth(max_depth)
    _check_doomed(doomed_after)
    if max_ticks < 1:
        raise PlanningError(f"max_ticks must be >= 1, got {max_ticks!r}")
    domain = _domain(actions)
    names = _check_goals(goals, domain, conditions)
    cond_names = set(domain.conditions) | set(names)
    roots = [_new_cond(g, 1, frozenset(), domain, max_depth) for g in names]
    conflicts: list[Conflict] = []
    expanded: list[str] = []
    ticks = 0
    status = Status.FAILURE
    counts: dict[int, int] = {}  # id(way) -> failures of its give-up-after node so far
    kept: list[_Way] = []  # the counted ways stay alive, so their ids stay theirs
    while True:
        wrapped: dict[int, _Way] = {}
        tree, owners = _emit(roots, doomed_after, wrapped)
        runner = Runner(tree, leaves, conditions=cond_names, trace=True)
        for i, w in wrapped.items():
            runner.set_failure_count(i, counts.get(id(w), 0))
        ended = False
        while ticks < max_ticks:
            status = runner.tick()
            ticks += 1
            if advance is not None and advance():
                ended = True
            if status is not Status.RUNNING or ended:
                break
        if status is not Status.FAILURE or ended or ticks >= max_ticks:
            break
        target = next(
            (
                owners[i]
                for i, s in runner.last_trace
                if s is Status.FAILURE
                and owners[i] is not None
                and _expandable(owners[i], domain, max_depth)  # type: ignore[arg-type]
            ),
            None,
        )
        done = runner.failure_counts
        counts.update({id(w): done[i] for i, w in wrapped.items()})
        kept.extend(wrapped.values())
        runner.reset()
        if target is None:
            break
        _expand_one(target, domain, max_depth)
        expanded.append(target.cond)
        roots = _resolve_goals(roots, conflicts)
    final = _emit(roots, doomed_after)[0]
    return ExpansionResult(final, status, ticks, tuple(expanded), tuple(conflicts))


__all__ = [
    "DEFAULT_MAX_DEPTH",
    "ActionTemplate",
    "Conflict",
    "ConflictError",
    "ExpansionResult",
    "PlanResult",
    "PlanningError",
    "UnknownGoalError",
    "backward_chain",
    "chain",
    "expand_on_failure",
    "find_conflicts",
    "plan",
]
