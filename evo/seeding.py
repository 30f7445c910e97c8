"""Seeds for the initial population: the backward-chained tree of the environment's goals."""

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
