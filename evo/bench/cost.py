"""A cost model of one episode, measured without a profiler (reset, tree, leaves, physics,
environment glue), and how it scales with tree size and episode length."""

from __future__ import annotations

import functools
import random
import time
from collections.abc import Callable
from typing import Any

from evobt.bt import Node, Runner, parse
from evobt.envs.base import BTEnv
from evobt.envs.episode import play, run_episode
from evobt.evo.bench.physics import _noop, episode_physics_seconds
from evobt.evo.bench.runner import random_tree


class _Recorder:
    """Wraps a leaf and appends each result (the halt method is forwarded)."""

    def __init__(self, fn: Callable[[], Any], out: list[Any]) -> None:
        self.fn = fn
        self.out = out
        halt = getattr(fn, "halt", None)
        if callable(halt):
            self.halt = halt

    def __call__(self) -> Any:
        r = self.fn()
        self.out.append(r)
        return r


def episode_cost(env: BTEnv, tree: Node, seed: int) -> dict[str, float]:
    """Where one episode's wall time goes, in seconds, measured without a profiler.

    The episode runs four times (it is deterministic): once timing ``reset``, each
    ``runner.tick()`` and each ``env.advance()``; once recording what every leaf returns; once
    timing each physics step, Chipmunk's C step (:func:`episode_physics_seconds`); and the
    tree alone, replaying the recorded leaf results through C-level iterators. Then ``tree`` =
    the replay, ``leaves`` = tick time - tree (conditions, actions, path planning),
    ``physics`` = the timed steps, ``env_glue`` = advance time - physics (the env's own
    per-period work: state reads, sensors, contacts, bookkeeping), ``reset``; plus ``ticks``,
    ``steps``, ``leaf_calls``. A part measured below zero by noise is 0."""
    pc = time.perf_counter
    t0 = pc()
    env.reset(seed=seed)
    t_reset = pc() - t0
    runner = Runner(tree, env.leaves(), conditions=env.vocabulary())
    tick, advance = runner.tick, env.advance
    spent = [0.0, 0.0]  # in tick, in advance

    def timed_tick() -> None:
        t0 = pc()
        tick()
        spent[0] += pc() - t0

    def timed_advance() -> bool:
        t0 = pc()
        done = advance()
        spent[1] += pc() - t0
        return done

    ticks = play(timed_tick, timed_advance)
    runner.reset()
    t_tick, t_adv = spent
    steps = int(env.metrics()["physics_steps"])

    record: dict[str, list[Any]] = {name: [] for name in env.leaves()}
    wrapped = {name: _Recorder(fn, record[name]) for name, fn in env.leaves().items()}
    env.reset(seed=seed)
    recording = Runner(tree, wrapped, conditions=env.vocabulary())
    play(recording.tick, env.advance)
    recording.reset()
    if int(env.metrics()["physics_steps"]) != steps:
        raise RuntimeError("episode is not deterministic: cannot attribute its cost")

    replay: dict[str, Callable[[], Any]] = {}
    for name, outs in record.items():
        fn = functools.partial(next, iter(outs))
        if callable(getattr(env.leaves()[name], "halt", None)):
            fn.halt = _noop  # type: ignore[attr-defined]
        replay[name] = fn
    runner = Runner(tree, replay, conditions=env.vocabulary())
    rtick = runner.tick
    t0 = pc()
    for _ in range(ticks):
        rtick()
    t_tree = pc() - t0
    physics, n_steps = episode_physics_seconds(env, tree, seed)
    if n_steps != steps:
        raise RuntimeError("episode is not deterministic: cannot attribute its cost")
    return {
        "reset": t_reset,
        "tree": t_tree,
        "leaves": max(0.0, t_tick - t_tree),
        "physics": physics,
        "env_glue": max(0.0, t_adv - physics),
        "total": t_reset + t_tick + t_adv,
        "ticks": float(ticks),
        "steps": float(steps),
        "leaf_calls": float(sum(len(v) for v in record.values())),
    }


def _sum_costs(costs: list[dict[str, float]]) -> dict[str, float]:
    return {k: sum(c[k] for c in costs) for k in costs[0]}


def cost_breakdown(
    env: BTEnv, trees: list[Node], seeds: list[int], repeats: int = 3
) -> dict[str, float]:
    """:func:`episode_cost` summed over ``trees`` x ``seeds``, as per-episode milliseconds
    (``*_ms``), shares of the total (``*_share``), and µs per tick / per step; the first tree
    plays every seed once before (warm caches, as when seeds repeat). Each episode is measured
    ``repeats`` times and each part taken at its minimum: on a shared machine a time slice lost
    to another process (milliseconds) would otherwise land in whichever part was running."""
    # warm-up, outside the timing: the scenes' caches (levels, layouts, and the path fields
    # of each layout, which fetch's path leaves fill on a seed's first episode) and first-call
    # costs are not per episode when seeds repeat, as in GP and in bench_fetch's timed rounds
    for s in seeds:
        run_episode(env, trees[0], s)
    episode_physics_seconds(env, trees[0], seeds[0])
    costs = []
    for t in trees:
        for s in seeds:
            runs = [episode_cost(env, t, s) for _ in range(max(1, repeats))]
            best = {k: min(r[k] for r in runs) for k in runs[0]}
            best["total"] = sum(best[k] for k in ("reset", "tree", "leaves", "physics", "env_glue"))
            costs.append(best)
    total = _sum_costs(costs)
    n = len(trees) * len(seeds)
    out: dict[str, float] = {"episodes": float(n)}
    for k in ("reset", "tree", "leaves", "physics", "env_glue"):
        out[f"{k}_ms"] = total[k] / n * 1e3
        out[f"{k}_share"] = total[k] / total["total"]
    out["total_ms"] = total["total"] / n * 1e3
    out["ticks_per_episode"] = total["ticks"] / n
    out["steps_per_episode"] = total["steps"] / n
    out["leaf_calls_per_tick"] = total["leaf_calls"] / total["ticks"]
    out["us_per_tick"] = (total["total"] - total["reset"]) / total["ticks"] * 1e6
    out["tree_us_per_tick"] = total["tree"] / total["ticks"] * 1e6
    out["leaves_us_per_tick"] = total["leaves"] / total["ticks"] * 1e6
    out["physics_us_per_step"] = total["physics"] / total["steps"] * 1e6
    return out


def tree_size_scaling(
    env: BTEnv, sizes: tuple[int, ...] = (5, 15, 30, 60), n_trees: int = 4, seed: int = 0
) -> list[dict[str, float]]:
    """Cost per tick against tree size: random trees over ``env``'s vocabulary (random leaf
    names, as in generation 0), one training episode each. One row per size: ``nodes``,
    ``us_per_tick``, ``tree_us_per_tick``, ``leaves_us_per_tick``, ``leaf_calls_per_tick``,
    ``ticks_per_episode``."""
    voc = env.vocabulary()
    names = tuple(voc.conditions) + tuple(voc.actions)
    ep_seed = env.seeds("train", 1)[0]
    rows = []
    for n in sizes:
        rng = random.Random(f"{seed}-{n}")
        trees = [random_tree(rng, n, names) for _ in range(n_trees)]
        c = cost_breakdown(env, trees, [ep_seed])
        rows.append(
            {
                "nodes": float(n),
                "us_per_tick": c["us_per_tick"],
                "tree_us_per_tick": c["tree_us_per_tick"],
                "leaves_us_per_tick": c["leaves_us_per_tick"],
                "leaf_calls_per_tick": c["leaf_calls_per_tick"],
                "ticks_per_episode": c["ticks_per_episode"],
            }
        )
    return rows


#: a fetch tree that keeps moving and never finishes the task, so episodes last the time limit
FETCH_WANDER_TREE = (
    "(? (-> object_in_gripper move_to_goal) (-> robot_near_object move_to_charger) move_to_object)"
)


def episode_length_scaling(
    max_steps: tuple[int, ...] = (300, 600, 1200, 2400), seed: int = 0
) -> list[dict[str, float]]:
    """Episode wall time against episode length (fetch ``max_steps``), for a tree that runs to
    the time limit. One row per length: ``steps``, ``episode_ms``, ``us_per_step``,
    ``reset_ms``."""
    from evobt.envs.fetch.env import FetchEnv

    rows = []
    for m in max_steps:
        env = FetchEnv(scenario="basic", max_steps=m)
        tree = parse(FETCH_WANDER_TREE, env.vocabulary())
        c = cost_breakdown(env, [tree], env.seeds("train", 2))
        rows.append(
            {
                "max_steps": float(m),
                "steps": c["steps_per_episode"],
                "episode_ms": c["total_ms"],
                "us_per_step": (c["total_ms"] - c["reset_ms"]) * 1e3 / c["steps_per_episode"],
                "reset_ms": c["reset_ms"],
            }
        )
    return rows
