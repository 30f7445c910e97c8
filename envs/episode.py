"""Running one episode of a tree in an environment."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from evobt.bt.nodes import Node
from evobt.bt.runner import Runner
from evobt.envs.base import BTEnv


@dataclass(frozen=True)
class EpisodeResult:
    """Metrics of one episode and the task fitness computed from them."""

    seed: int
    metrics: dict[str, float]
    fitness: float


def run_episode(
    env: BTEnv,
    tree: Node,
    seed: int,
    *,
    trace: bool = False,
    on_tick: Callable[[BTEnv, Runner], None] | None = None,
) -> EpisodeResult:
    """Reset ``env`` to episode ``seed`` and run ``tree``, one tick per control period, until
    the episode ends. ``on_tick(env, runner)`` is called after each tick's physics (replays)."""
    env.reset(seed=seed)
    runner = Runner(tree, env.leaves(), conditions=env.vocabulary(), trace=trace)
    tick = runner.tick
    advance = env.advance
    if on_tick is None:
        while True:
            tick()
            if advance():
                break
    else:
        while True:
            tick()
            done = advance()
            on_tick(env, runner)
            if done:
                break
    runner.reset()
    metrics = env.metrics()
    return EpisodeResult(seed=seed, metrics=metrics, fitness=env.fitness(metrics))
