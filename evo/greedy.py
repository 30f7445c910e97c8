"""Greedy growth of decision lists: the neighbourhood of ``[learner] kind = "greedy"``.

The learner of Colledanchise, Parasuraman and Ögren ("Learning of Behavior Trees for
Autonomous Agents", IEEE Trans. Games 2019) grows a tree one situation-response rule at a
time. Here the tree is read as a decision list ``(? r1 .. rn default)``, each rule ``r`` a
Sequence of condition literals (``c`` or ``(not c)``) ending in an action, and one greedy step
tries every tree one edit away (:func:`neighbours`):

* a new rule ``(-> lit a)`` in front, for every literal and action (with ``last_rule``, also
  just before the default);
* one more literal in front of a rule's action; one literal dropped from a rule of two or
  more (a rule of one literal goes only as a whole);
* another action for a rule, or an action for the default (whatever the default was);
* a rule removed;
* with ``refine``, a rule split in two: ``(-> lits a)`` becomes ``(-> lits lit a)`` followed
  by ``(-> lits b)`` ("a only when lit, else b"), and so does the default action ``a``
  (``(-> lit a)``, then the default ``b``). The platformer's "jump where the jump lands
  safely, else walk on" is one such edit from "jump at every obstacle"; as two edits the
  first (the guard alone) scores worse;
* with ``reorder``, a rule moved to another place in the list (order decides which rule
  answers a situation that several match: "walk on where the jump would not land" helps only
  in front of the rule that jumps at every obstacle);
* with ``swap``, one literal of a rule replaced by another, its negation included
  (``(-> on_ground shoot)`` becomes
  ``(-> obstacle_in_cell_7 shoot)``): the right response to the wrong situation is two edits
  away without it, and the first of them, the rule's removal, scores worse. These come last.

The engine (:mod:`evobt.evo.engine`) keeps the ``beam`` best trees of each step and tries all
their neighbours in the next, so a first choice that only looks best (a standing jump
whenever it is safe, on the platformer) does not decide the whole run. Any tree is a decision
list: a tree that is not a Fallback is the default of an empty list, and a Fallback's last
child that is itself a Fallback is read as more rules (the same behaviour for reactive
Fallbacks; genomes nest Fallbacks of more than four children that way).
"""

from __future__ import annotations

from collections.abc import Iterator

from evobt.bt.nodes import Fallback, Inverter, Leaf, Node, Sequence
from evobt.bt.text import to_text
from evobt.bt.vocabulary import Vocabulary

#: a rule as the edits see it: its literals (condition name, negated) and its action; None
#: for a rule of any other shape (kept as it is, and only ever removed)
Parts = tuple[tuple[tuple[str, bool], ...], str] | None


def split(tree: Node) -> tuple[tuple[Node, ...], Node]:
    """``tree`` as a decision list: (rules, default); see the module docstring."""
    rules: list[Node] = []
    while isinstance(tree, Fallback) and len(tree.children) >= 2:
        rules.extend(tree.children[:-1])
        tree = tree.children[-1]
    return tuple(rules), tree


def join(rules: tuple[Node, ...], default: Node) -> Node:
    """The decision list's tree: ``default`` alone without rules."""
    return Fallback((*rules, default)) if rules else default


def rule_parts(rule: Node, vocabulary: Vocabulary) -> Parts:
    """``rule``'s literals and action, or None when it is not ``(-> lit.. action)`` (or a
    bare action)."""
    if isinstance(rule, Leaf):
        return ((), rule.name) if rule.name in vocabulary.actions else None
    if not isinstance(rule, Sequence):
        return None
    *conds, last = rule.children
    if not (isinstance(last, Leaf) and last.name in vocabulary.actions):
        return None
    literals = []
    for c in conds:
        negated = isinstance(c, Inverter)
        leaf = c.child if negated else c
        if not (isinstance(leaf, Leaf) and leaf.name in vocabulary.conditions):
            return None
        literals.append((leaf.name, negated))
    return tuple(literals), last.name


def make_rule(literals: tuple[tuple[str, bool], ...], action: str) -> Node:
    """``(-> lit.. action)``; the bare action without literals."""
    if not literals:
        return Leaf(action)
    parts = [Inverter(Leaf(c)) if neg else Leaf(c) for c, neg in literals]
    return Sequence((*parts, Leaf(action)))


def _edits(
    tree: Node,
    vocabulary: Vocabulary,
    max_rules: int,
    max_conditions: int,
    inverter: bool,
    last_rule: bool,
    refine: bool = False,
    reorder: bool = False,
    swap: bool = False,
) -> Iterator[Node]:
    rules, default = split(tree)
    signs = (False, True) if inverter else (False,)
    literals = [(c, neg) for c in vocabulary.conditions for neg in signs]
    actions = vocabulary.actions
    if len(rules) < max_rules:
        for lit in literals:
            for a in actions:
                yield join((make_rule((lit,), a), *rules), default)
        if rules and last_rule:  # "otherwise, if lit: a", just before the default
            for lit in literals:
                for a in actions:
                    yield join((*rules, make_rule((lit,), a)), default)
    for i, rule in enumerate(rules):
        before, after = rules[:i], rules[i + 1 :]
        yield join(before + after, default)
        parts = rule_parts(rule, vocabulary)
        if parts is None:
            continue
        lits, action = parts
        used = {c for c, _neg in lits}
        if len(lits) < max_conditions:
            for lit in literals:
                if lit[0] not in used:
                    yield join((*before, make_rule((*lits, lit), action), *after), default)
        if len(lits) > 1:
            for j in range(len(lits)):
                yield join((*before, make_rule(lits[:j] + lits[j + 1 :], action), *after), default)
        for a in actions:
            if a != action:
                yield join((*before, make_rule(lits, a), *after), default)
    for a in actions:  # any default (a random tree's, too) may become an action
        if default != Leaf(a):
            yield join(rules, Leaf(a))
    if refine and len(rules) < max_rules:
        yield from _refinements(rules, default, vocabulary, literals, max_conditions)
    if reorder:
        for i, rule in enumerate(rules):
            rest = rules[:i] + rules[i + 1 :]
            for j in range(len(rules)):
                if j != i:
                    yield join((*rest[:j], rule, *rest[j:]), default)
    if swap:
        yield from _swaps(rules, default, vocabulary, literals)


def _swaps(
    rules: tuple[Node, ...],
    default: Node,
    vocabulary: Vocabulary,
    literals: list[tuple[str, bool]],
) -> Iterator[Node]:
    """Each rule with one of its literals replaced by another: its negation, or a literal of
    a condition the rule does not test."""
    for i, rule in enumerate(rules):
        parts = rule_parts(rule, vocabulary)
        if parts is None:
            continue
        lits, action = parts
        before, after = rules[:i], rules[i + 1 :]
        for j in range(len(lits)):
            others = {c for k, (c, _neg) in enumerate(lits) if k != j}
            for lit in literals:
                if lit != lits[j] and lit[0] not in others:
                    swapped = (*lits[:j], lit, *lits[j + 1 :])
                    yield join((*before, make_rule(swapped, action), *after), default)


def _refinements(
    rules: tuple[Node, ...],
    default: Node,
    vocabulary: Vocabulary,
    literals: list[tuple[str, bool]],
    max_conditions: int,
) -> Iterator[Node]:
    """Each rule, and an action default, split into "a only when lit" and "else b"."""
    actions = vocabulary.actions
    for i, rule in enumerate((*rules, default)):
        if i == len(rules) and not isinstance(rule, Leaf):
            continue  # a default of another shape (a random tree's) is not split
        parts = rule_parts(rule, vocabulary)
        if parts is None or len(parts[0]) >= max_conditions:
            continue
        lits, action = parts
        used = {c for c, _neg in lits}
        before, after = rules[:i], rules[i + 1 :]
        for lit in literals:
            if lit[0] in used:
                continue
            narrow = make_rule((*lits, lit), action)
            for b in actions:
                if b == action:
                    continue
                if i == len(rules):  # the default: (-> lit a), then b as the default
                    yield join((*rules, narrow), Leaf(b))
                else:
                    yield join((*before, narrow, make_rule(lits, b), *after), default)


def neighbours(
    tree: Node,
    vocabulary: Vocabulary,
    *,
    max_rules: int,
    max_conditions: int,
    inverter: bool = True,
    last_rule: bool = False,
    refine: bool = False,
    reorder: bool = False,
    swap: bool = False,
) -> list[Node]:
    """Every tree one edit away from ``tree`` (module docstring), each once, in a fixed order
    (rule insertions first), without ``tree`` itself. ``max_rules`` bounds the rules in front
    of the default, ``max_conditions`` the literals of a rule; ``inverter`` offers ``(not c)``;
    ``last_rule`` also inserts each new rule just before the default (an "otherwise, if");
    ``refine`` adds the rule splits, then ``reorder`` the moves of a rule to another place,
    then ``swap`` the replacements of one literal of a rule (last in the order)."""
    seen = {to_text(tree)}
    out = []
    for t in _edits(
        tree, vocabulary, max_rules, max_conditions, inverter, last_rule, refine, reorder, swap
    ):
        text = to_text(t)
        if text not in seen:
            seen.add(text)
            out.append(t)
    return out
