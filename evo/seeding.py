"""Seeds for the initial population: the backward-chained tree of the environment's goals,
and trees of your own (e.g. a hand-written controller to improve on)."""

from __future__ import annotations

from evobt.bt.nodes import Node
from evobt.envs.base import BTEnv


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
