"""The whole ``evobt bench`` report: every benchmark side by side in one run, and the targets."""

from __future__ import annotations

import math
import os
import time
from collections.abc import Callable, Mapping
from typing import Any

from evobt.bt import parse
from evobt.evo.bench.cache import bench_cache
from evobt.evo.bench.cost import cost_breakdown, episode_length_scaling, tree_size_scaling
from evobt.evo.bench.generation import (
    GREEDY_BEAM_TREES,
    bench_generation,
    copy_cfg,
    generation_tasks,
    greedy_screen_tasks,
    platformer_config,
)
from evobt.evo.bench.physics import (
    PLATFORMER_MID_TREE,
    bench_fetch,
    bench_platformer,
    fetch_tree_text,
)
from evobt.evo.bench.profile import profile_evaluations
from evobt.evo.bench.runner import bench_runner

#: generation 0 of this config is the realistic fetch population (same values as
#: experiments/quickstart.toml when this was written; pass your own config to compare)
QUICKSTART: dict[str, Any] = {
    "name": "quickstart",
    "seed": 1,
    "generations": 40,
    "env": {"name": "fetch", "scenario": "basic"},
    "population": {"size": 64, "init": "random"},
    "evaluation": {"train_episodes": 4, "test_episodes": 20, "backend": "process"},
    "selection": {"tournament_size": 3, "elites": 2, "parsimony": 0.05},
    "variation": {"crossover_prob": 0.5, "mutation_prob": 0.8},
}


def _dask_available() -> bool:
    try:
        import distributed  # noqa: F401
    except ImportError:
        return False
    return True


def run_report(
    quick: bool = False,
    cfg: Mapping[str, Any] | None = None,
    workers: int = 0,
    progress: Callable[[str], None] | None = None,
) -> dict[str, Any]:
    """Every benchmark of ``evobt bench``, side by side in one run, as one JSON-able dict.

    ``cfg`` (default :data:`QUICKSTART`) gives the fetch population and the typical run for
    the cache numbers; ``workers`` the parallel backends' size (0: all cores). ``quick``
    shrinks every part (well under a minute); the full report takes a few minutes."""
    from evobt.evo.config import resolve

    say = progress or (lambda _m: None)
    cfg = resolve(QUICKSTART) if cfg is None else dict(cfg)
    n = workers or os.cpu_count() or 1
    start = time.perf_counter()
    report: dict[str, Any] = {
        "meta": {
            "quick": quick,
            "cpus": os.cpu_count(),
            "workers": n,
            "load_start": list(os.getloadavg()),
            "config": cfg["name"] or "<config>",
        }
    }
    backends = ("serial", "process", "dask") if _dask_available() else ("serial", "process")

    say("BT runner vs py_trees")
    report["runner"] = bench_runner(quick=quick)
    say("platformer: BT control vs bare physics")
    report["platformer"] = bench_platformer(quick=quick)
    say("fetch: BT control vs bare physics")
    report["fetch"] = bench_fetch(quick=quick)

    report["generation"], fetch_tasks = _generations(cfg, quick, n, backends, say)
    say("fitness cache: a real run")
    report["cache"] = _cache_run(cfg, quick, n)
    say("cost of an episode, profile, scaling")
    report.update(_costs(quick, fetch_tasks))
    report["targets"] = targets(report)
    report["meta"]["load_end"] = list(os.getloadavg())
    report["meta"]["seconds"] = time.perf_counter() - start
    return report


def _generations(
    cfg: Mapping[str, Any],
    quick: bool,
    n: int,
    backends: tuple[str, ...],
    say: Callable[[str], None],
) -> tuple[dict[str, Any], list[Any]]:
    """One generation of the fetch population of ``cfg`` and of a platformer population on
    every backend; also returns the fetch tasks (the cost model and profile reuse them)."""
    say("one generation: fetch population on every backend")
    fetch_cfg = copy_cfg(cfg)
    if quick:
        fetch_cfg["population"]["size"] = min(fetch_cfg["population"]["size"], 32)
    fetch_tasks = generation_tasks(fetch_cfg)
    # timed: another generation's trees, new to every process, as a GP generation's are
    gen: dict[str, Any] = {
        "fetch": bench_generation(
            fetch_tasks,
            workers=n,
            repeats=1 if quick else 3,
            backends=backends,
            timed_tasks=generation_tasks(fetch_cfg, seed=fetch_cfg["seed"] + 1),
        )
    }
    gen["fetch"]["population"] = fetch_cfg["population"]["size"]
    gen["fetch"]["train_episodes"] = fetch_cfg["evaluation"]["train_episodes"]
    say("one generation: platformer population on every backend")
    p_cfg = platformer_config(population=24 if quick else 48)
    gen["platformer"] = bench_generation(
        generation_tasks(p_cfg),
        workers=n,
        repeats=1 if quick else 3,
        backends=backends,
        timed_tasks=generation_tasks(p_cfg, seed=p_cfg["seed"] + 1),
    )
    gen["platformer"]["population"] = p_cfg["population"]["size"]
    gen["platformer"]["train_episodes"] = p_cfg["evaluation"]["train_episodes"]
    say("one greedy step's screen: the platformer default's neighbours on every backend")
    first, second = GREEDY_BEAM_TREES
    limit = 120 if quick else 0
    gen["platformer_greedy"] = bench_generation(
        greedy_screen_tasks(first, limit=limit),
        workers=n,
        repeats=1 if quick else 3,
        backends=backends,
        timed_tasks=greedy_screen_tasks(second, limit=limit),
    )
    gen["platformer_greedy"]["train_episodes"] = 4
    return gen, fetch_tasks


def _cache_run(cfg: Mapping[str, Any], quick: bool, n: int) -> dict[str, float]:
    """The fitness cache in a real run of ``cfg`` with ``n`` workers."""
    run_cfg = copy_cfg(cfg)
    run_cfg["evaluation"]["workers"] = n
    if quick:
        run_cfg["population"]["size"] = min(run_cfg["population"]["size"], 32)
        run_cfg["evaluation"]["test_episodes"] = min(run_cfg["evaluation"]["test_episodes"], 5)
    return bench_cache(run_cfg, generations=4 if quick else None)


def _costs(quick: bool, fetch_tasks: list[Any]) -> dict[str, Any]:
    """The report's ``cost``, ``profile`` and ``scaling`` parts."""
    from evobt.envs.fetch.env import FetchEnv
    from evobt.envs.platformer.env import PlatformerEnv

    k = 3 if quick else 10
    fenv = FetchEnv()
    penv = PlatformerEnv()
    gp_trees = [parse(t.tree_text, fenv.vocabulary()) for t in fetch_tasks[: 4 if quick else 16]]
    cost = {
        "fetch_reference": cost_breakdown(
            fenv, [parse(fetch_tree_text("basic"), fenv.vocabulary())], fenv.seeds("train", k)
        ),
        "fetch_generation0": cost_breakdown(fenv, gp_trees, fenv.seeds("train", 1)),
        "platformer_mid": cost_breakdown(
            penv, [parse(PLATFORMER_MID_TREE, penv.vocabulary())], penv.seeds("train", k)
        ),
    }
    return {
        "cost": cost,
        "profile": profile_evaluations(fetch_tasks[: 4 if quick else 16]),
        "scaling": {
            "tree_size": tree_size_scaling(
                fenv,
                sizes=(5, 15, 30, 60) if quick else (5, 15, 30, 60, 120),
                n_trees=2 if quick else 6,
            ),
            "episode_length": episode_length_scaling(
                (300, 1200) if quick else (300, 600, 1200, 2400, 4800)
            ),
        },
    }


def targets(report: Mapping[str, Any]) -> dict[str, dict[str, Any]]:
    """The issue's targets against the measured numbers: value, target and whether it holds."""
    out: dict[str, dict[str, Any]] = {}
    low = min(r["speedup"] for r in report["runner"])
    out["runner_speedup"] = {"value": low, "target": ">= 30", "ok": low >= 30}
    for env, static in (
        ("platformer", report["platformer"]["overhead_ratio"]),
        ("fetch", report["fetch"]["overhead"]),
    ):
        out[f"{env}_glue_overhead"] = {
            "value": static,
            "target": "<= 5 (vs bare steps of the freshly built scene)",
            "ok": static <= 5,
        }
    p = report["platformer"].get("scene_overhead_ratio")
    f = report["fetch"].get("scene_overhead")
    for env, v in (("platformer", p), ("fetch", f)):
        if v is not None:  # issue 16: the glue costs at most half the physics
            out[f"{env}_glue_overhead_in_scene"] = {
                "value": v,
                "target": "<= 1.5 (episode time / the steps timed inside the episodes)",
                "ok": v <= 1.5,
            }
    for name, c in report.get("cost", {}).items():
        if name.startswith("fetch_"):
            share = c["env_glue_share"] / c["physics_share"] if c["physics_share"] else math.inf
            out[f"{name}_glue_share_vs_physics"] = {
                "value": share,
                "target": "< 1 (env glue share / physics share of the episode cost)",
                "ok": share < 1,
            }
    for env, g in report["generation"].items():
        n = report["meta"]["workers"]
        row = g.get(f"process-{n}")
        if row is None:
            continue
        out[f"{env}_process_efficiency"] = {
            "value": row["efficiency"],
            "target": ">= 0.85 (wall clock)",
            "ok": row["efficiency"] >= 0.85,
        }
        ind = g.get("independent")
        if ind and ind["ceiling"] > 0:
            v = row["efficiency"] / ind["ceiling"]
            out[f"{env}_process_efficiency_vs_ceiling"] = {
                "value": v,
                "target": ">= 0.85 (wall clock / independent processes' ceiling)",
                "ok": v >= 0.85,
            }
        dask = g.get(f"dask-{n}")
        if dask and ind and ind["ceiling"] > 0 and "efficiency" in dask:
            v = dask["efficiency"] / ind["ceiling"]
            out[f"{env}_dask_efficiency_vs_ceiling"] = {
                "value": v,
                "target": ">= 0.85 (wall clock / independent processes' ceiling)",
                "ok": v >= 0.85,
            }
        out[f"{env}_process_projected_efficiency"] = {
            "value": row["projected_efficiency"],
            "target": ">= 0.85 (CPU time, idle cores)",
            "ok": row["projected_efficiency"] >= 0.85,
        }
    return out
