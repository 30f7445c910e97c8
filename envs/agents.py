"""Agents that play episodes without a tree: names -> entry points, like the env registry.

An agent is built as ``Agent(env, **options)`` and plays with ``run_episode(seed) ->
EpisodeResult`` (the same metrics and fitness as a tree's episode). ``evobt eval --agent NAME``
runs one. The built-in one is the platformer's look-ahead search, the ceiling GP is measured
against.
"""

from __future__ import annotations

import importlib
from typing import Any, Protocol

from evobt.bt.errors import did_you_mean
from evobt.envs.base import BTEnv
from evobt.envs.episode import EpisodeResult

#: agent name -> (entry point, the environment it plays)
AGENTS: dict[str, tuple[str, str]] = {
    "lookahead": ("evobt.envs.platformer.lookahead:LookaheadAgent", "platformer"),
}


class Agent(Protocol):
    def run_episode(self, seed: int) -> EpisodeResult: ...


def make_agent(name: str, env: BTEnv, **options: Any) -> Agent:
    """Agent ``name`` playing ``env``; wrong names, envs and options raise ValueError."""
    try:
        target, env_name = AGENTS[name]
    except KeyError:
        hint = did_you_mean(name, AGENTS, "the agents")
        raise ValueError(
            f"unknown agent {name!r}: {hint} (available: {', '.join(AGENTS)})"
        ) from None
    if env.name != env_name:
        raise ValueError(f"agent {name!r} plays the {env_name} environment, not {env.name!r}")
    module, cls = target.split(":")
    return getattr(importlib.import_module(module), cls).with_options(env, options)
