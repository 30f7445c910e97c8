"""Variation operators on genomes, and the validity rules they keep.

Taken from DEAP (``deap.gp``): ``cxOnePoint`` (subtree crossover), ``mutUniform`` (replace a
subtree by a random one), ``mutNodeReplacement`` (swap a node for one of the same arity, e.g.
Seq3 <-> Fb3, or a leaf for another leaf), ``mutShrink`` (replace a node by one of its
children), ``mutInsert`` (``wrap``: a new composite above a node, keeping the node as one of its
children and filling the others with random leaves) and ``genHalfAndHalf`` (ramped
half-and-half initialisation).

Written here because DEAP lacks them and BTs need them: ``plan_guard`` (put the
backward-chained tree of one condition in front of a subtree, the lecture's safety and
power-supply pattern: GP cannot build such a guard one node at a time when its parts alone
score worse), ``sibling_swap`` (order is what a BT
means: swapping two children changes priorities without changing content), ``insert_child`` and
``delete_child`` (change a composite's arity, which fixed-arity DEAP primitives cannot), and
``hoist`` (replace a subtree by one of its own subtrees: fights bloat); ``insert_rule`` and
``refine`` (off unless weighted: a condition-action rule into a Fallback; an action made
conditional with another action behind it).

Validity (:func:`is_valid`): the tree has at least one action, and no Sequence ends with a
condition (it could never act after its last check: useless, as the GP literature notes).
Every operator returns a valid child within the size and depth limits that differs from its
parent, or an unchanged copy of its parent after a few failed attempts. All randomness comes
from the ``rng`` given to :class:`Variation` (DEAP's own operators are pointed at the same
generator by :func:`evobt.evo.rng.deap_uses`).
"""

from __future__ import annotations

import random
from collections.abc import Callable
from collections.abc import Sequence as Seq
from dataclasses import dataclass
from functools import partial

from deap import gp
from evobt.bt.nodes import (
    Fallback,
    Inverter,
    Leaf,
    Node,
    Sequence,
    iter_preorder,
    replace_at,
    subtrees,
)
from evobt.bt.nodes import depth as tree_depth
from evobt.bt.vocabulary import Vocabulary
from evobt.evo.genome import MAX_ARITY, from_tree, to_tree

ATTEMPTS = 10


@dataclass(frozen=True)
class Limits:
    """Size (nodes) and depth (levels, a leaf is 1) limits of genomes."""

    max_size: int
    max_depth: int


def is_valid(tree: Node, vocabulary: Vocabulary) -> bool:
    """At least one action, and no Sequence whose last child is a condition."""
    has_action = False
    for node in iter_preorder(tree):
        if isinstance(node, Leaf):
            if vocabulary.is_action(node.name) or node.name not in vocabulary:
                has_action = True
        elif isinstance(node, Sequence):
            last = node.children[-1]
            if isinstance(last, Leaf) and vocabulary.is_condition(last.name):
                return False
    return has_action


def genome_ok(genome: gp.PrimitiveTree, vocabulary: Vocabulary, limits: Limits) -> bool:
    """Valid and within limits."""
    if len(genome) > limits.max_size or genome.height + 1 > limits.max_depth:
        return False
    return is_valid(to_tree(genome), vocabulary)


class Variation:
    """The configured operators over one primitive set, vocabulary and limits."""

    def __init__(
        self,
        pset: gp.PrimitiveSet,
        vocabulary: Vocabulary,
        limits: Limits,
        individual_cls: type,
        mutation_weights: dict[str, float],
        rng: random.Random,
        guards: Seq[Node] = (),
    ) -> None:
        self.rng = rng
        self.guards = tuple(guards)
        self.pset = pset
        self.vocabulary = vocabulary
        self.limits = limits
        self.cls = individual_cls
        self.inverter = any(p.name == "Not" for p in pset.primitives[pset.ret])
        unknown = set(mutation_weights) - set(MUTATIONS)
        if unknown:
            raise ValueError(f"unknown mutation operators: {sorted(unknown)}")
        self.mutations = [
            (name, MUTATIONS[name](self), w) for name, w in mutation_weights.items() if w > 0
        ]

    # -- initialisation ---------------------------------------------------------------------

    def random_genome(self, min_depth: int, max_depth: int) -> gp.PrimitiveTree:
        """Ramped half-and-half (DEAP), redrawn until valid and within limits."""
        # DEAP's heights count edges: a tree of depth d (levels) has height d - 1.
        for _ in range(100):
            g = self.cls(gp.genHalfAndHalf(self.pset, min_depth - 1, max_depth - 1))
            if genome_ok(g, self.vocabulary, self.limits):
                return g
        action = self.rng.choice(self.vocabulary.actions)
        return self.cls(from_tree(Leaf(action), self.pset))

    def random_rules(self) -> gp.PrimitiveTree:
        """A random decision list, the shape of the lecture's trees with random contents:
        ``(? (-> c a) ... a0)``, one to ``MAX_ARITY - 1`` rules of one or two conditions (each
        inverted with probability 1/2 when the inverter is on) and an action, then a default
        action. Redrawn until within limits; a single action if none fits."""
        conditions, actions = self.vocabulary.conditions, self.vocabulary.actions
        rng = self.rng
        for _ in range(100):
            if not conditions:
                break
            rules: list[Node] = []
            for _r in range(rng.randint(1, MAX_ARITY - 1)):
                conds: list[Node] = []
                for _c in range(rng.randint(1, 2)):
                    conds.append(self._random_literal())
                rules.append(Sequence((*conds, Leaf(rng.choice(actions)))))
            tree = Fallback((*rules, Leaf(rng.choice(actions))))
            g = self.cls(from_tree(tree, self.pset))
            if genome_ok(g, self.vocabulary, self.limits):
                return g
        return self.cls(from_tree(Leaf(rng.choice(actions)), self.pset))

    def genome(self, tree: Node) -> gp.PrimitiveTree:
        return from_tree(tree, self.pset, self.cls)

    # -- variation --------------------------------------------------------------------------

    def crossover(
        self, a: gp.PrimitiveTree, b: gp.PrimitiveTree
    ) -> tuple[gp.PrimitiveTree, gp.PrimitiveTree]:
        """DEAP's one-point subtree crossover; a child that breaks the rules is replaced by
        its parent."""
        for _ in range(ATTEMPTS):
            ca, cb = self.cls(a), self.cls(b)
            ca, cb = gp.cxOnePoint(ca, cb)
            oka = genome_ok(ca, self.vocabulary, self.limits)
            okb = genome_ok(cb, self.vocabulary, self.limits)
            if oka or okb:
                return (ca if oka else self.cls(a)), (cb if okb else self.cls(b))
        return self.cls(a), self.cls(b)

    def mutate(self, g: gp.PrimitiveTree) -> tuple[gp.PrimitiveTree, str]:
        """One mutation chosen by weight; returns the child and the operator's name. A draw
        that breaks the rules or changes nothing is retried; after a few failed draws (or with
        no operator enabled) the child is an unchanged copy, named ``"none"``."""
        names = [m[0] for m in self.mutations]
        weights = [m[2] for m in self.mutations]
        for _ in range(ATTEMPTS if names else 0):
            i = self.rng.choices(range(len(names)), weights=weights)[0]
            child = self.mutations[i][1](self.cls(g))
            if (
                child is not None
                and list(child) != list(g)
                and genome_ok(child, self.vocabulary, self.limits)
            ):
                return child, names[i]
        return self.cls(g), "none"

    def _mut_uniform(self, g: gp.PrimitiveTree) -> gp.PrimitiveTree:
        expr = partial(gp.genGrow, min_=0, max_=2)
        (child,) = gp.mutUniform(g, expr=expr, pset=self.pset)
        return child

    def tree_op(
        self, op: Callable[[Node], Node | None]
    ) -> Callable[[gp.PrimitiveTree], gp.PrimitiveTree | None]:
        def apply(g: gp.PrimitiveTree) -> gp.PrimitiveTree | None:
            new = op(to_tree(g))
            if new is None:
                return None
            if len(new.children) == 0 and not isinstance(new, Leaf):
                return None
            if tree_depth(new) > self.limits.max_depth:
                return None
            return self.cls(from_tree(new, self.pset))

        return apply

    def _plan_guard(self, tree: Node) -> Node | None:
        """Put a planned guard in front of a random subtree S: ``(-> G S)``, or G as the first
        child when S is a Sequence with room. G is the backward-chained tree of one condition,
        e.g. ``(? battery_above_20 (-> ... recharge_battery))``: the lecture's "Guarantee
        Power Supply" pattern, which subtree GP cannot reach one node at a time."""
        if not self.guards:
            return None
        guard = self.rng.choice(self.guards)
        nodes = subtrees(tree)
        i = self.rng.randrange(len(nodes))
        target = nodes[i]
        if isinstance(target, Sequence) and len(target.children) < MAX_ARITY:
            new: Node = Sequence((guard, *target.children))
        else:
            new = Sequence((guard, target))
        return replace_at(tree, i, new)

    def _insert_rule(self, tree: Node) -> Node | None:
        """Add one condition-action rule ``(-> c a)`` (``c`` possibly inverted) to a Fallback
        with room, at a random place, or put the tree behind it: ``(? (-> c a) T)``. The unit
        of the greedy learner of Colledanchise et al.: one situation, one response."""
        conditions, actions = self.vocabulary.conditions, self.vocabulary.actions
        if not conditions or not actions:
            return None
        rule = Sequence((self._random_literal(), Leaf(self.rng.choice(actions))))
        nodes = subtrees(tree)
        spots = [
            i
            for i, n in enumerate(nodes)
            if isinstance(n, Fallback) and len(n.children) < MAX_ARITY
        ]
        if not spots:
            return Fallback((rule, tree))
        i = self.rng.choice(spots)
        kids = list(nodes[i].children)
        kids.insert(self.rng.randrange(len(kids)), rule)  # never after the last child
        return replace_at(tree, i, nodes[i].with_children(tuple(kids)))

    def _random_literal(self) -> Node:
        """A random condition, inverted with probability 1/2 when the inverter is on."""
        cond: Node = Leaf(self.rng.choice(self.vocabulary.conditions))
        if self.inverter and self.rng.random() < 0.5:
            cond = Inverter(cond)
        return cond

    def _refine(self, tree: Node) -> Node | None:
        """Make a random action ``A`` conditional, with another action behind it:
        ``A`` becomes ``(? (-> c A) B)`` (``c`` possibly inverted, ``B`` another action):
        "do A only when c, else B". The step from "jump at every obstacle" to "jump where
        the jump lands safely, else walk on", which takes two edits one node at a time, the
        first of them worse alone (the platformer's guarded jump without its fallback)."""
        conditions, actions = self.vocabulary.conditions, self.vocabulary.actions
        spots = [
            i for i, n in enumerate(subtrees(tree)) if isinstance(n, Leaf) and n.name in actions
        ]
        if not conditions or len(actions) < 2 or not spots:
            return None
        i = self.rng.choice(spots)
        action = subtrees(tree)[i]
        cond = self._random_literal()
        other = Leaf(self.rng.choice([a for a in actions if a != action.name]))
        return replace_at(tree, i, Fallback((Sequence((cond, action)), other)))

    def _insert_child(self, tree: Node) -> Node | None:
        spots = [
            i
            for i, n in enumerate(subtrees(tree))
            if isinstance(n, (Sequence, Fallback)) and len(n.children) < MAX_ARITY
        ]
        if not spots:
            return None
        i = self.rng.choice(spots)
        node = subtrees(tree)[i]
        leaf = Leaf(self.rng.choice(self.vocabulary.names))
        kids = list(node.children)
        kids.insert(self.rng.randrange(len(kids) + 1), leaf)
        return replace_at(tree, i, node.with_children(tuple(kids)))


def _deap_mut(op: Callable, g: gp.PrimitiveTree, **kw: object) -> gp.PrimitiveTree:
    (child,) = op(g, **kw)
    return child


def _pick_composite(tree: Node, rng: random.Random) -> tuple[int, Node] | None:
    """A random Sequence or Fallback of ``tree``: (preorder index, node), or None."""
    nodes = subtrees(tree)
    spots = [i for i, n in enumerate(nodes) if isinstance(n, (Sequence, Fallback))]
    if not spots:
        return None
    i = rng.choice(spots)
    return i, nodes[i]


def _delete_child(tree: Node, rng: random.Random) -> Node | None:
    picked = _pick_composite(tree, rng)
    if picked is None:
        return None
    i, node = picked
    kids = list(node.children)
    del kids[rng.randrange(len(kids))]
    new = kids[0] if len(kids) == 1 else node.with_children(tuple(kids))
    return replace_at(tree, i, new)


def _sibling_swap(tree: Node, rng: random.Random) -> Node | None:
    picked = _pick_composite(tree, rng)
    if picked is None:
        return None
    i, node = picked
    a, b = rng.sample(range(len(node.children)), 2)
    kids = list(node.children)
    kids[a], kids[b] = kids[b], kids[a]
    return replace_at(tree, i, node.with_children(tuple(kids)))


def _hoist(tree: Node, rng: random.Random) -> Node | None:
    nodes = subtrees(tree)
    spots = [i for i, n in enumerate(nodes) if n.children]
    if not spots:
        return None
    i = rng.choice(spots)
    inner = subtrees(nodes[i])[1:]
    return replace_at(tree, i, rng.choice(inner))


Mutation = Callable[[gp.PrimitiveTree], "gp.PrimitiveTree | None"]

#: mutation name -> builder of the operator for one :class:`Variation`: the one list of
#: mutation operators, in the order the config's ``variation.mutation_weights`` lists them. To
#: add one: a function ``Variation -> (genome -> genome or None)``, e.g. ``lambda v:
#: v.tree_op(my_tree_edit)`` for an edit of :mod:`evobt.bt` trees, registered here by name.
MUTATIONS: dict[str, Callable[[Variation], Mutation]] = {
    "uniform": lambda v: v._mut_uniform,
    "node_replacement": lambda v: partial(_deap_mut, gp.mutNodeReplacement, pset=v.pset),
    "shrink": lambda v: partial(_deap_mut, gp.mutShrink),
    "wrap": lambda v: partial(_deap_mut, gp.mutInsert, pset=v.pset),
    "insert_child": lambda v: v.tree_op(v._insert_child),
    "delete_child": lambda v: v.tree_op(partial(_delete_child, rng=v.rng)),
    "sibling_swap": lambda v: v.tree_op(partial(_sibling_swap, rng=v.rng)),
    "hoist": lambda v: v.tree_op(partial(_hoist, rng=v.rng)),
    "plan_guard": lambda v: v.tree_op(v._plan_guard),
    "insert_rule": lambda v: v.tree_op(v._insert_rule),
    "refine": lambda v: v.tree_op(v._refine),
}
#: operators that are off unless a config gives them a weight (added after configs existed,
#: whose runs must stay as they were)
OFF_BY_DEFAULT: tuple[str, ...] = ("insert_rule", "refine")


__all__ = ["MUTATIONS", "OFF_BY_DEFAULT", "Limits", "Variation", "genome_ok", "is_valid"]
