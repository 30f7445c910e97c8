"""Scoring trees: evaluation tasks, the worker function, and the fitness cache.

A task is plain data (environment spec, tree text, episode seeds) so it crosses process and
machine boundaries without pickling DEAP classes. :func:`evaluate_task` runs in a worker and
never raises: an exception comes back as ``EvalResult.error`` with the traceback, and the
engine stops the run naming the tree.

Cache policy: the key is the tree's canonical text (after behaviour-preserving
simplification, :func:`evobt.bt.simplify`) plus the episode seeds. Episodes are
deterministic functions of (tree, seed), so a hit is exact: it costs nothing and is counted.
With ``seed_policy = "fixed"`` every generation uses the same training seeds and hits carry over
between generations; with ``"rotate"`` each generation draws new training seeds, so a hit only
happens for duplicates within a generation (and for the held-out seeds, which never change).
"""

from __future__ import annotations

import functools
import json
import math
import time
import traceback
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from evobt.bt.nodes import Node
from evobt.bt.simplify import simplify
from evobt.bt.text import parse, to_text

#: the largest size of an episode's fitness (larger ones overflow the run's statistics)
MAX_FITNESS = 1e12


@dataclass(frozen=True)
class EnvSpec:
    """Which environment, with which options (JSON text, sorted keys: hashable)."""

    name: str
    options_json: str = "{}"

    @classmethod
    def of(cls, name: str, options: Mapping[str, Any]) -> EnvSpec:
        return cls(name, json.dumps(dict(options), sort_keys=True))

    @property
    def options(self) -> dict[str, Any]:
        return json.loads(self.options_json)


@dataclass(frozen=True)
class EvalTask:
    """Score ``tree_text`` on the episodes ``seeds`` of ``env``."""

    env: EnvSpec
    tree_text: str
    seeds: tuple[int, ...]


@dataclass
class EvalResult:
    """Mean task fitness over the episodes, the fitness of each episode (in seed order), mean
    metrics, cost, or the error that occurred."""

    fitness: float = float("nan")
    per_episode: tuple[float, ...] = ()
    metrics: dict[str, float] = field(default_factory=dict)
    episodes: int = 0
    steps: int = 0
    seconds: float = 0.0
    error: str | None = None


def result_to_plain(res: EvalResult) -> dict[str, Any]:
    """``res`` as plain data (what a checkpoint stores)."""
    return {
        "fitness": res.fitness,
        "per_episode": list(res.per_episode),
        "metrics": dict(res.metrics),
        "episodes": res.episodes,
        "steps": res.steps,
        "seconds": res.seconds,
        "error": res.error,
    }


def result_from_plain(d: Mapping[str, Any]) -> EvalResult:
    """The :class:`EvalResult` of :func:`result_to_plain`'s ``d`` (types checked)."""
    error = d["error"]
    if error is not None and not isinstance(error, str):
        raise TypeError(f"error must be text or null, got {error!r}")
    metrics = d["metrics"]
    if not isinstance(metrics, dict):
        raise TypeError(f"metrics must be a table, got {metrics!r}")
    return EvalResult(
        fitness=_number(d["fitness"]),
        per_episode=tuple(_number(x) for x in d["per_episode"]),
        metrics={str(k): _number(v) for k, v in metrics.items()},
        episodes=int(d["episodes"]),
        steps=int(d["steps"]),
        seconds=_number(d["seconds"]),
        error=error,
    )


def _number(x: Any) -> float:
    if isinstance(x, bool) or not isinstance(x, (int, float)):
        raise TypeError(f"expected a number, got {x!r}")
    return x


@functools.lru_cache(maxsize=8)
def _worker_env(spec: EnvSpec):  # one env per spec per process, reused across tasks
    from evobt.envs.registry import make

    return make(spec.name, **spec.options)


def evaluate_task(task: EvalTask) -> EvalResult:
    """Run the episodes of ``task`` (in whatever process this is) and average them."""
    from evobt.envs.episode import run_episode

    start = time.perf_counter()
    try:
        env = _worker_env(task.env)
        tree = parse(task.tree_text, env.vocabulary())
        fits: list[float] = []
        sums: dict[str, float] = {}
        for seed in task.seeds:
            res = run_episode(env, tree, seed)
            if not (math.isfinite(res.fitness) and abs(res.fitness) <= MAX_FITNESS):
                # the one check of every backend's results: the run's statistics stay finite
                raise ValueError(
                    f"the episode of seed {seed} gave the fitness {res.fitness!r}: expected a "
                    f"finite number of size at most {MAX_FITNESS:g} (check the weights in [env])"
                )
            fits.append(res.fitness)
            for k, v in res.metrics.items():
                sums[k] = sums.get(k, 0.0) + float(v)
        n = len(task.seeds)
        metrics = {k: v / n for k, v in sums.items()}
        steps = int(sums.get("physics_steps", 0))
        return EvalResult(
            fitness=sum(fits) / n,
            per_episode=tuple(fits),
            metrics=metrics,
            episodes=n,
            steps=steps,
            seconds=time.perf_counter() - start,
        )
    except Exception:  # noqa: BLE001 - reported to the engine, which stops the run
        return EvalResult(error=traceback.format_exc(), seconds=time.perf_counter() - start)


def cache_key_text(tree: Node) -> str:
    """The canonical text the cache keys on (simplified when the simplifier is available)."""
    return to_text(simplify(tree))


class FitnessCache:
    """(canonical text, seeds) -> EvalResult, with hit and miss counters."""

    def __init__(self, entries: dict[tuple[str, tuple[int, ...]], EvalResult] | None = None):
        self.entries: dict[tuple[str, tuple[int, ...]], EvalResult] = dict(entries or {})
        self.hits = 0
        self.misses = 0

    def __len__(self) -> int:
        return len(self.entries)


def evaluate_trees(
    trees: Sequence[Node],
    seeds: Sequence[int],
    env: EnvSpec,
    backend: Any,
    cache: FitnessCache,
    progress: Any = None,
) -> tuple[list[EvalResult], int, int]:
    """Score ``trees`` on ``seeds``: cache hits are free, the rest go to ``backend`` once per
    distinct canonical tree. Returns (results in order, evaluations run, cache hits)."""
    (results,), (evals,), hits = evaluate_groups([(trees, seeds)], env, backend, cache, progress)
    return results, evals, hits


def evaluate_groups(
    groups: Sequence[tuple[Sequence[Node], Sequence[int]]],
    env: EnvSpec,
    backend: Any,
    cache: FitnessCache,
    progress: Any = None,
) -> tuple[list[list[EvalResult]], list[int], int]:
    """Score each group's trees on that group's seeds, as :func:`evaluate_trees` does, with
    one call of ``backend.map`` for all of them (one round trip to the workers). Returns (per
    group, its results in order; per group, the evaluations run for it, a tree shared with
    an earlier group on the same seeds counting there; cache hits)."""
    keyed = []
    for trees, seeds in groups:
        seeds_t = tuple(seeds)
        keyed.append([(cache_key_text(t), seeds_t) for t in trees])
    todo: dict[tuple[str, tuple[int, ...]], EvalTask] = {}
    evals = [0] * len(groups)
    hits = 0
    for g, keys in enumerate(keyed):
        for key in keys:
            if key in cache.entries or key in todo:
                hits += 1
                continue
            todo[key] = EvalTask(env, key[0], key[1])
            evals[g] += 1
    if todo:
        results = backend.map(list(todo.values()), progress)
        for key, res in zip(todo, results, strict=True):
            if res.error is not None:
                raise EvaluationError(key[0], key[1], res.error)
            cache.entries[key] = res
    cache.hits += hits
    cache.misses += len(todo)
    return [[cache.entries[k] for k in keys] for keys in keyed], evals, hits


class EvaluationError(RuntimeError):
    """An exception inside an evaluation: names the tree and the seeds."""

    def __init__(self, tree_text: str, seeds: tuple[int, ...], error: str) -> None:
        self.tree_text = tree_text
        self.seeds = seeds
        self.error = error
        last = error.strip().splitlines()[-1] if error.strip() else "unknown error"
        super().__init__(f"evaluation of tree {tree_text} on seeds {list(seeds)} failed: {last}")
