"""Seeds for the initial population: the backward-chained tree of the environment's goals,
and trees of your own (e.g. a hand-written controller to improve on)."""

from __future__ import annotations

from evobt.bt.nodes import Node, depth, size
from evobt.envs.base import BTEnv
from evobt.evo.operators import Limits


def planned_tree(env: BTEnv, max_depth: int) -> Node:
    """Backward-chain the environment's goals over its action models (see
    :mod:`evobt.bt.planning`)."""
    from evobt.bt import planning

    return planning.backward_chain(
        env.goals(), env.action_models(), max_depth=max_depth, conditions=env.vocabulary()
    )


PLAN = "plan"


def seed_tree(env: BTEnv, spec: str, plan_max_depth: int) -> Node:
    """The seed tree named by ``spec``: ``"plan"`` is the backward-chained tree, anything else
    a tree file (text, JSON or XML; a relative path is taken from the current folder) whose
    leaves must be in the environment's vocabulary."""
    from evobt.bt.formats import load

    if spec == PLAN:
        return planned_tree(env, plan_max_depth)
    return load(spec, env.vocabulary())


def plan_guards(env: BTEnv, plan_max_depth: int, limits: Limits) -> list[Node]:
    """The backward-chained tree of every condition some action achieves, in vocabulary order,
    for the ``plan_guard`` mutation; conditions whose plan has a conflict or breaks the limits
    are left out."""
    from evobt.bt import planning

    models = env.action_models()
    achievable = {c for a in models for c in a.post}
    vocab = env.vocabulary()
    guards: list[Node] = []
    for cond in vocab.conditions:
        if cond not in achievable:
            continue
        try:
            tree = planning.plan(cond, models, max_depth=plan_max_depth, conditions=vocab)
        except planning.PlanningError:
            continue
        if size(tree) < limits.max_size and depth(tree) < limits.max_depth:
            guards.append(tree)
    return guards
