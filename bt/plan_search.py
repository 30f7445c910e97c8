"""Look-ahead for backward chaining: repair the planned tree where it misses plans.

Backward chaining has no look-ahead: with side effects (``breaks``) the planned tree can
falsify a condition it needs later and cannot re-achieve (the first way to ``object_at_goal``
leaves a safe area the robot cannot return to), although another order or alternative would
have reached the goals. :func:`improve` searches, as a planner would, over the action models:

1. the initial states: every state over the domain's conditions when there are at most
   ``2**FULL_FACTS`` of them, else a fixed sample of ``SAMPLE_STATES`` (seeded: the same in
   every process); the states reachable from them are explored breadth-first (at most
   ``MAX_STATES``; beyond that the look-ahead gives up and leaves the tree as it is);
2. which of them are *solvable*: some action sequence reaches the goals (backward
   reachability over that state graph, all actions);
3. the tree's *misses*: solvable initial states from which ticking the tree in the symbolic
   model (the STRIPS semantics of ``evobt.bt.strips``) does not return SUCCESS, with actions
   that return RUNNING (the effect is seen next tick; a loop is a miss) or with actions that
   return SUCCESS.

With no miss the tree is returned unchanged. Otherwise a greedy search over edits that keep
the conflict rule (no Sequence child may falsify a condition secured to its left), started
from the tree and from the structure resolved in every other goal order (up to
``MAX_GOAL_ORDERS`` goals): move an alternative of a Fallback earlier or drop one (choice
among alternatives); move a child of a Sequence earlier, pruning what would then falsify it
(goal and precondition order); insert a copy of a condition's subtree into a Sequence
(a subgoal). Each round applies the reorder or drop with fewest misses if it lowers them,
else the best insertion, else the best pair of reorders/drops; at most ``MAX_ROUNDS`` rounds
per start, within ``MAX_WORK``. See docs/planning.md ("Look-ahead").
"""

from __future__ import annotations

import copy
import itertools
import random
from collections import deque
from collections.abc import Callable, Iterable, Sequence
from typing import Any

#: all states are enumerated up to this many conditions (2**12 = 4096 states)
FULL_FACTS = 12
#: beyond FULL_FACTS conditions, this many sampled initial states
SAMPLE_STATES = 4096
#: the look-ahead explores at most this many states, else leaves the tree unchanged
MAX_STATES = 50_000
#: at most this many improving edits (or pairs of edits) per starting point
MAX_ROUNDS = 10
#: work bound of the edit search: initial states ticked from, over all evaluations
MAX_WORK = 200_000
#: work charged per candidate tree on top of its states
EVAL_COST = 20
#: the other goal orders are tried as starting points up to this many goals
MAX_GOAL_ORDERS = 4

_SUCCESS, _FAILURE, _RUNNING = 0, 1, 2


class _Model:
    """The action models over bitmask states."""

    def __init__(self, actions: Sequence[Any], conditions: Sequence[str], goals: Iterable[str]):
        self.index = {c: i for i, c in enumerate(conditions)}
        self.n = len(conditions)
        self.acts = {
            a.name: (self.mask(a.pre), self.mask(a.post), self.mask(a.breaks)) for a in actions
        }
        self.order = [self.acts[a.name] for a in actions]
        self.goal = self.mask(goals)

    def mask(self, conds: Iterable[str]) -> int:
        m = 0
        for c in conds:
            m |= 1 << self.index[c]
        return m

    def successors(self, s: int) -> Iterable[int]:
        for pre, post, brk in self.order:
            if s & pre == pre:
                yield (s & ~brk) | post


def _initial_states(n: int) -> list[int]:
    if n <= FULL_FACTS:
        return list(range(1 << n))
    rng = random.Random(n)
    return sorted({rng.getrandbits(n) for _ in range(SAMPLE_STATES)})


def _solvable(model: _Model, inits: list[int]) -> set[int] | None:
    """The states (reachable from ``inits``) from which a plan reaches the goals; None when
    more than MAX_STATES states are reachable."""
    if len(inits) > MAX_STATES:
        return None
    succ: dict[int, list[int]] = {}
    queue = deque(inits)
    for s in inits:
        succ.setdefault(s, [])
    seen = set(inits)
    while queue:
        s = queue.popleft()
        nxt = list(dict.fromkeys(model.successors(s)))
        succ[s] = nxt
        for t in nxt:
            if t not in seen:
                if len(seen) >= MAX_STATES:
                    return None
                seen.add(t)
                queue.append(t)
    pred: dict[int, list[int]] = {}
    for s, ts in succ.items():
        for t in ts:
            pred.setdefault(t, []).append(s)
    good = {s for s in seen if s & model.goal == model.goal}
    queue = deque(good)
    while queue:
        t = queue.popleft()
        for s in pred.get(t, ()):
            if s not in good:
                good.add(s)
                queue.append(s)
    return good


class _Evaluator:
    """Tick the plan structure (``_Cond``/``_Way`` of ``bt.planning``) in the model."""

    def __init__(self, model: _Model, goals: list[Any]):
        self.model = model
        self.goals = goals

    def tick(self, s: int, instant: bool) -> tuple[int, int]:
        status = _SUCCESS
        for g in self.goals:
            status, s = self._cond(g, s, instant)
            if status != _SUCCESS:
                break
        return status, s

    def _cond(self, c: Any, s: int, instant: bool) -> tuple[int, int]:
        if s >> self.model.index[c.cond] & 1:
            return _SUCCESS, s
        for w in c.ways:
            status, s = self._way(w, s, instant)
            if status != _FAILURE:
                return status, s
        return _FAILURE, s

    def _way(self, w: Any, s: int, instant: bool) -> tuple[int, int]:
        for p in w.pres:
            status, s = self._cond(p, s, instant)
            if status != _SUCCESS:
                return status, s
        pre, post, brk = self.model.acts[w.action.name]
        if s & pre != pre:
            return _FAILURE, s
        return (_SUCCESS if instant else _RUNNING), (s & ~brk) | post

    def reaches(self, s: int, instant: bool, memo: dict[int, bool]) -> bool:
        """Whether ticking from ``s`` until the tree stops returns SUCCESS."""
        if instant:
            return self.tick(s, True)[0] == _SUCCESS
        path: list[int] = []
        on_path: set[int] = set()
        result = False
        while True:
            if s in memo:
                result = memo[s]
                break
            if s in on_path:  # the tree runs in a loop
                break
            path.append(s)
            on_path.add(s)
            status, s = self.tick(s, False)
            if status != _RUNNING:
                result = status == _SUCCESS
                break
        for p in path:
            memo[p] = result
        return result

    def misses(self, states: Iterable[int]) -> list[int]:
        memo: dict[int, bool] = {}
        return [
            s for s in states if not (self.reaches(s, False, memo) and self.reaches(s, True, memo))
        ]


def breaks(c: Any) -> frozenset[str]:
    """Conditions that actions anywhere in the subtree of condition ``c`` (the planner's or
    this module's structure: ``c.ways``, each with ``action.breaks`` and ``pres``) may
    falsify."""
    out: set[str] = set()
    for w in c.ways:
        out.update(w.action.breaks)
        for p in w.pres:
            out |= breaks(p)
    return frozenset(out)


def _sequence_ok(children: list[Any]) -> bool:
    """No child may falsify a condition secured by a child to its left."""
    secured: set[str] = set()
    for c in children:
        if breaks(c) & (secured - {c.cond}):
            return False
        secured.add(c.cond)
    return True


def prune(c: Any, falsified: str, emptied: list[tuple[Any, tuple[str, ...]]] | None = None) -> None:
    """Drop, in place, every way in ``c``'s subtree whose action may falsify ``falsified``;
    each condition that loses its last way goes to ``emptied`` (if given) with the names of
    the actions it lost, and its subtree is left as it was."""
    if not c.ways:
        return
    kept = [w for w in c.ways if falsified not in w.action.breaks]
    if not kept and emptied is not None:
        emptied.append((c, tuple(w.action.name for w in c.ways)))
    c.ways[:] = kept
    for w in kept:
        for p in w.pres:
            prune(p, falsified, emptied)


def _force(children: list[Any]) -> None:
    """Make the order of ``children`` valid by pruning: each child loses the alternatives
    that may falsify a condition secured to its left (the planner's rule 2)."""
    secured: list[str] = []
    for c in children:
        for s in secured:
            if s != c.cond and s in breaks(c):
                prune(c, s)
        secured.append(c.cond)


def _lists(goals: list[Any], ways: bool = True) -> list[list[Any]]:
    """Every list of the structure: the goals, each condition's ways (unless ``ways`` is
    false), each way's pres."""
    out = [goals]

    def cond(c: Any) -> None:
        if ways:
            out.append(c.ways)
        for w in c.ways:
            out.append(w.pres)
            for p in w.pres:
                cond(p)

    for g in goals:
        cond(g)
    return out


#: (kind, apply): kind 0 reorder, 1 reorder with pruning, 2 drop, 3 insert a subgoal
_Edit = tuple[int, Any]
INSERT = 3


def _valid(goals: list[Any]) -> bool:
    """Every Sequence of the structure keeps the conflict rule (see :func:`_sequence_ok`)."""
    return all(_sequence_ok(xs) for xs in _lists(goals, ways=False))


def _edits(goals: list[Any], inserts: bool | None = None) -> list[_Edit]:
    """Single edits, in preorder of the structure: ``inserts`` None all (subgoal insertions
    last), False none, True only the insertions."""
    out: list[_Edit] = []
    later: list[_Edit] = []
    templates: dict[str, Any] = {}

    def moved(xs: list[Any], j: int, i: int) -> list[Any]:
        return xs[:i] + [xs[j]] + xs[i:j] + xs[j + 1 :]

    def setter(target: list[Any], new: list[Any], force: bool = False) -> Any:
        def apply() -> None:
            target[:] = new
            if force:
                _force(target)

        return apply

    def sequence(children: list[Any]) -> None:
        for j in range(1, len(children)):
            for i in range(j):
                new = moved(children, j, i)
                ok = _sequence_ok(new)
                out.append((0 if ok else 1, setter(children, new, not ok)))

    def inserter(target: list[Any], i: int, template: Any) -> Any:
        def apply() -> None:
            memo = {id(x.action): x.action for x in _ways(template)}
            target.insert(i, copy.deepcopy(template, memo))

        return apply

    def cond(c: Any) -> None:
        ways = c.ways
        if ways and c.cond not in templates:
            templates[c.cond] = c
        for j in range(1, len(ways)):
            for i in range(j):
                out.append((0, setter(ways, moved(ways, j, i))))
        if len(ways) > 1:
            for j in range(len(ways)):
                out.append((2, setter(ways, ways[:j] + ways[j + 1 :])))
        for w in ways:
            if len(w.pres) > 1:
                sequence(w.pres)
            for p in w.pres:
                cond(p)

    if len(goals) > 1:
        sequence(goals)
    for g in goals:
        cond(g)
    if inserts is not False:
        for c in _conds(goals):
            for w in c.ways:
                have = {c.cond, *c.ancestors, *(p.cond for p in w.pres)}
                for t in templates.values():
                    if t.cond not in have:
                        for i in range(len(w.pres) + 1):
                            later.append((INSERT, inserter(w.pres, i, t)))
        # a subgoal in the goal Sequence, secured like a goal (never last: nothing needs it)
        top = {g.cond for g in goals}
        for t in templates.values():
            if t.cond not in top:
                for i in range(len(goals)):
                    later.append((INSERT, inserter(goals, i, t)))
    return later if inserts else out + later


def _conds(goals: list[Any]) -> list[Any]:
    out: list[Any] = []

    def cond(c: Any) -> None:
        out.append(c)
        for w in c.ways:
            for p in w.pres:
                cond(p)

    for g in goals:
        cond(g)
    return out


def _ways(c: Any) -> list[Any]:
    return [w for x in _conds([c]) for w in x.ways]


def _restore(lists: list[list[Any]], saved: list[list[Any]]) -> None:
    for xs, old in zip(lists, saved, strict=True):
        xs[:] = old


def _goal_orders(
    raw: list[Any], resolve: Callable[[Any], None], skip: list[str]
) -> Iterable[list[Any]]:
    """The unresolved structure ``raw`` resolved (by ``resolve``) in every goal order but
    ``skip``, each order made valid by pruning (at most MAX_GOAL_ORDERS goals)."""
    if not 1 < len(raw) <= MAX_GOAL_ORDERS:
        return
    for order in itertools.permutations(raw):
        if [g.cond for g in order] == skip:
            continue
        goals = copy.deepcopy(list(order))
        for g in goals:
            resolve(g)
        _force(goals)
        yield goals


class _Budget:
    """Work left: per evaluation of a candidate tree, the states ticked from, plus
    ``EVAL_COST`` (the cost of building the candidate)."""

    def __init__(self, work: int) -> None:
        self.left = work

    def misses(self, ev: _Evaluator, states: list[int]) -> list[int]:
        self.left -= len(states) + EVAL_COST
        return ev.misses(states)


def _best_edit(
    ev: _Evaluator, inits: list[int], missed: list[int], budget: _Budget, stage: int
) -> list[int] | None:
    """The best edit that lowers the misses, as its position(s) in the edit lists (stage 0:
    single reorders and drops, 1: single insertions, 2: pairs of reorders and drops); None
    when none does (or the budget is spent)."""
    pairs = stage == 2
    lists = _lists(ev.goals)
    saved = [list(xs) for xs in lists]
    best: tuple[int, int, list[int]] | None = None
    for k, (kind, apply) in enumerate(_edits(ev.goals, stage == 1)):
        if budget.left <= 0:
            break
        apply()
        seconds = _edits(ev.goals, False) if pairs else [(0, None)]
        for k2, (kind2, apply2) in enumerate(seconds):
            if budget.left <= 0:
                break
            if apply2 is not None:
                _restore(lists, saved)
                apply()
                apply2()
            if kind == INSERT and not _valid(ev.goals):
                continue
            if len(budget.misses(ev, missed)) < len(missed):  # it repairs a missed state
                key = (len(budget.misses(ev, inits)), kind + kind2, [k, k2] if pairs else [k])
                if best is None or key[:2] < best[:2]:
                    best = key
        _restore(lists, saved)
    if best is None or best[0] >= len(missed):
        return None
    return best[2]


def _greedy(ev: _Evaluator, inits: list[int], missed: list[int], budget: _Budget) -> list[int]:
    """Apply improving edits (single ones, else pairs) to ``ev.goals``; the misses left."""
    for _ in range(MAX_ROUNDS):
        if not missed or budget.left <= 0:
            break
        for stage in range(3):
            found = _best_edit(ev, inits, missed, budget, stage)
            if found is not None:
                break
        if found is None:
            break
        for k in found:
            _edits(ev.goals, stage == 1)[k][1]()
        missed = ev.misses(inits)
    return missed


def improve(
    goals: list[Any],
    actions: Sequence[Any],
    conditions: Iterable[str],
    raw: list[Any] | None = None,
    resolve: Callable[[Any], None] | None = None,
) -> tuple[list[Any], int, int]:
    """Edit the plan structure ``goals`` (``_Cond``s of ``bt.planning``, in place) until the
    tree misses no solvable state, or no edit reduces the misses. ``raw`` (the structure
    before conflict resolution) and ``resolve`` (the planner's resolution of one goal's
    subtree) add the other goal orders as starting points. Returns the goals (possibly
    another structure), the misses before and after (-1, -1 when the look-ahead gave up)."""
    conds = list(dict.fromkeys([*conditions, *(g.cond for g in goals)]))
    model = _Model(actions, conds, [g.cond for g in goals])
    good = _solvable(model, _initial_states(model.n))
    if good is None:
        return goals, -1, -1
    inits = [s for s in _initial_states(model.n) if s in good]
    ev = _Evaluator(model, goals)
    missed = ev.misses(inits)
    before = len(missed)
    if not missed:
        return goals, 0, 0
    budget = _Budget(MAX_WORK)
    starts = [goals]
    if raw is not None and resolve is not None:
        starts += list(_goal_orders(raw, resolve, [g.cond for g in goals]))
    best_goals, best_missed = goals, missed
    for start in starts:
        ev = _Evaluator(model, start)
        left = _greedy(ev, inits, budget.misses(ev, inits), budget)
        if len(left) < len(best_missed):
            best_goals, best_missed = start, left
        if not best_missed or budget.left <= 0:
            break
    return best_goals, before, len(best_missed)
