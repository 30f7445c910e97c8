"""A tiny STRIPS world for testing planned trees: facts are conditions, actions are models.

A state is the set of facts that hold. An action whose preconditions all hold removes its
``breaks`` and then adds its ``post`` (so a fact in both ends up true). :meth:`StripsWorld.leaves`
gives leaf callables for :class:`evobt.bt.Runner`: a condition returns whether its fact holds;
an action whose preconditions fail returns FAILURE and changes nothing; otherwise it applies its
effects and returns ``action_status`` — RUNNING by default (the action takes this tick; the tree
sees the effect on the next tick), or SUCCESS (effect visible at once, the tick goes on).
"""

from __future__ import annotations

from collections import deque
from collections.abc import Callable, Iterable

from evobt.bt.nodes import Node
from evobt.bt.planning import ActionTemplate
from evobt.bt.runner import Runner
from evobt.bt.status import Status


class StripsWorld:
    """Mutable world state over a fixed set of action models."""

    def __init__(
        self,
        actions: Iterable[ActionTemplate],
        facts: Iterable[str] = (),
        *,
        conditions: Iterable[str] = (),
        action_status: Status = Status.RUNNING,
    ) -> None:
        self.actions = {a.name: a for a in actions}
        if action_status not in (Status.RUNNING, Status.SUCCESS):
            raise ValueError(f"action_status must be RUNNING or SUCCESS, got {action_status!r}")
        self.action_status = action_status
        self.conditions = tuple(
            dict.fromkeys(
                [c for a in self.actions.values() for c in (*a.pre, *a.post, *a.breaks)]
                + list(conditions)
            )
        )
        self.state: set[str] = set(facts)
        #: names of the actions applied so far, in order
        self.log: list[str] = []

    def holds(self, fact: str) -> bool:
        return fact in self.state

    def applicable(self, name: str) -> bool:
        return all(p in self.state for p in self.actions[name].pre)

    def apply(self, name: str) -> bool:
        """Apply action ``name`` if its preconditions hold; returns whether it was applied."""
        if not self.applicable(name):
            return False
        a = self.actions[name]
        self.state.difference_update(a.breaks)
        self.state.update(a.post)
        self.log.append(name)
        return True

    def leaves(self) -> dict[str, Callable[[], Status | bool]]:
        """Leaf callables bound to this world (conditions and actions)."""
        out: dict[str, Callable[[], Status | bool]] = {}
        for c in self.conditions:
            out[c] = lambda c=c: c in self.state
        for name in self.actions:

            def act(name: str = name) -> Status:
                return self.action_status if self.apply(name) else Status.FAILURE

            out[name] = act
        return out


def successors(
    actions: Iterable[ActionTemplate], state: frozenset[str]
) -> Iterable[tuple[str, frozenset[str]]]:
    """(action name, next state) for every applicable action, in declaration order."""
    for a in actions:
        if all(p in state for p in a.pre):
            yield a.name, (state - frozenset(a.breaks)) | frozenset(a.post)


def shortest_plan(
    actions: Iterable[ActionTemplate],
    facts: Iterable[str],
    goals: Iterable[str],
    *,
    max_length: int = 50,
) -> list[str] | None:
    """Breadth-first search: a shortest action sequence reaching all ``goals`` from ``facts``
    with at most ``max_length`` actions, or None."""
    acts = tuple(actions)
    goal = frozenset(goals)
    start = frozenset(facts)
    if goal <= start:
        return []
    parent: dict[frozenset[str], tuple[frozenset[str], str] | None] = {start: None}
    frontier = deque([(start, 0)])
    while frontier:
        state, n = frontier.popleft()
        if n >= max_length:
            continue
        for name, nxt in successors(acts, state):
            if nxt in parent:
                continue
            parent[nxt] = (state, name)
            if goal <= nxt:
                plan: list[str] = []
                s = nxt
                while parent[s] is not None:
                    prev, act = parent[s]  # type: ignore[misc]
                    plan.append(act)
                    s = prev
                return plan[::-1]
            frontier.append((nxt, n + 1))
    return None


def run_tree(
    tree: Node, world: StripsWorld, *, max_ticks: int = 200
) -> tuple[Status, list[frozenset[str]]]:
    """Tick ``tree`` in ``world`` until it returns SUCCESS or FAILURE (or ``max_ticks``);
    returns the last status and the state before the first tick and after each tick."""
    runner = Runner(tree, world.leaves(), conditions=world.conditions)
    states = [frozenset(world.state)]
    status = Status.RUNNING
    for _ in range(max_ticks):
        status = runner.tick()
        states.append(frozenset(world.state))
        if status is not Status.RUNNING:
            break
    return status, states
