"""Benchmarks behind ``evobt bench``: the BT runner, the environments, evaluation backends, the
fitness cache, and a cost model of one episode.

Every function returns plain numbers (dicts of floats, ints, strings and bools) so the CLI can
print them as tables or JSON. Numbers are wall-clock times on a shared machine: compare the
ratios measured side by side in one run, never absolute numbers across runs. Sizes are set by
``quick`` (short runs, for a smoke check) or by explicit arguments (tiny, for tests).
"""

from __future__ import annotations

import contextlib
import cProfile
import csv
import functools
import itertools
import os
import pstats
import random
import statistics
import tempfile
import time
from collections.abc import Callable, Iterator, Mapping
from pathlib import Path
from typing import Any

from evobt.bt import Fallback, Inverter, Leaf, Node, Runner, Sequence, Status, parse, size
from evobt.envs.base import BTEnv
from evobt.envs.episode import run_episode

# -- BT runner vs py_trees ----------------------------------------------------------------------

CONDITIONS = tuple(f"c{i}" for i in range(6))
ACTIONS = tuple(f"a{i}" for i in range(6))


def random_tree(
    rng: random.Random,
    n_nodes: int,
    leaves: tuple[str, ...] = CONDITIONS + ACTIONS,
) -> Node:
    """A random tree of exactly ``n_nodes`` nodes over Sequence, Fallback, Inverter and
    ``leaves`` (names drawn uniformly)."""
    if n_nodes < 1:
        raise ValueError(f"n_nodes must be >= 1, got {n_nodes}")
    if n_nodes == 1:
        return Leaf(rng.choice(leaves))
    if n_nodes == 2 or rng.random() < 0.08:
        return Inverter(random_tree(rng, n_nodes - 1, leaves))
    rest = n_nodes - 1
    k = min(rest, rng.randint(2, 4))
    cuts = sorted(rng.sample(range(1, rest), k - 1))
    parts = [b - a for a, b in zip([0, *cuts], [*cuts, rest], strict=True)]
    kind = rng.choice((Sequence, Fallback))
    return kind(tuple(random_tree(rng, p, leaves) for p in parts))


class _HaltCounter:
    __slots__ = ("halts",)

    def __init__(self) -> None:
        self.halts = 0

    def __call__(self) -> None:
        self.halts += 1


def make_leaves(rng: random.Random, length: int = 997) -> dict[str, Callable[[], Status]]:
    """Fresh leaf callables for :data:`CONDITIONS` and :data:`ACTIONS`, cycling through random
    outcomes (same ``rng`` state -> same outcomes).

    Leaves are C-level callables (``functools.partial(next, cycle)``) so that the benchmark
    measures the tree runner, not the leaves; actions carry a ``halt`` counter."""
    leaves: dict[str, Callable[[], Status]] = {}
    for name in CONDITIONS:
        outcomes = [rng.choice((Status.SUCCESS, Status.FAILURE)) for _ in range(length)]
        leaves[name] = functools.partial(next, itertools.cycle(outcomes))
    for name in ACTIONS:
        outcomes = [
            rng.choice((Status.SUCCESS, Status.FAILURE, Status.RUNNING)) for _ in range(length)
        ]
        fn = functools.partial(next, itertools.cycle(outcomes))
        fn.halt = _HaltCounter()  # type: ignore[attr-defined]
        leaves[name] = fn
    return leaves


def _time_per_tick(tick: Callable[[], object], ticks: int, repeats: int) -> float:
    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        for _ in range(ticks):
            tick()
        best = min(best, (time.perf_counter() - t0) / ticks)
    return best


def bench_runner(
    quick: bool = False,
    seed: int = 0,
    sizes: tuple[int, ...] = (15, 50, 100),
    n_trees: int | None = None,
) -> list[dict[str, float]]:
    """Tick the same random trees with py_trees 2.x and :class:`evobt.bt.Runner`; one row per
    tree size.

    Both see the same outcome streams (see :func:`make_leaves`); halting is on in both. Row
    keys: ``nodes``, ``trees``, ``py_trees_us`` and ``runner_us`` (microseconds per tick, mean
    over the trees, best of a few repeats), ``py_trees_ticks_per_s``, ``runner_ticks_per_s``,
    ``speedup`` (py_trees time / runner time)."""
    from evobt.bt.py_trees_bridge import to_py_trees

    rows: list[dict[str, float]] = []
    n_trees = n_trees or (3 if quick else 10)
    ticks_pt = 100 if quick else 400
    ticks_bt = 2000 if quick else 10000
    repeats = 2 if quick else 3
    for n_nodes in sizes:
        rng = random.Random(f"{seed}-{n_nodes}")
        pt_total = bt_total = 0.0
        for _ in range(n_trees):
            tree = random_tree(rng, n_nodes)
            leaf_seed = rng.random()
            pt_leaves = make_leaves(random.Random(leaf_seed))
            bt_leaves = make_leaves(random.Random(leaf_seed))
            root = to_py_trees(tree, pt_leaves, conditions=CONDITIONS)
            runner = Runner(tree, bt_leaves, conditions=CONDITIONS)
            pt_total += _time_per_tick(root.tick_once, ticks_pt, repeats)
            bt_total += _time_per_tick(runner.tick, ticks_bt, repeats)
        pt_us = pt_total / n_trees * 1e6
        bt_us = bt_total / n_trees * 1e6
        rows.append(
            {
                "nodes": n_nodes,
                "trees": n_trees,
                "py_trees_us": pt_us,
                "runner_us": bt_us,
                "py_trees_ticks_per_s": 1e6 / pt_us,
                "runner_ticks_per_s": 1e6 / bt_us,
                "speedup": pt_us / bt_us,
            }
        )
    return rows


def format_runner_table(rows: list[dict[str, float]]) -> str:
    """A Markdown table of :func:`bench_runner` rows."""
    lines = [
        "| nodes | trees | py_trees µs/tick | bt.Runner µs/tick | py_trees ticks/s "
        "| bt.Runner ticks/s | speedup |",
        "|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for r in rows:
        lines.append(
            f"| {r['nodes']} | {r['trees']} | {r['py_trees_us']:.1f} | {r['runner_us']:.2f} "
            f"| {r['py_trees_ticks_per_s']:,.0f} | {r['runner_ticks_per_s']:,.0f} "
            f"| {r['speedup']:.0f}x |"
        )
    return "\n".join(lines)


# -- environments: BT control vs bare physics ------------------------------------------------

PLATFORMER_MID_TREE = """
(? (-> (? enemy_in_cell_13 enemy_in_cell_14 enemy_in_cell_8) can_shoot shoot)
   (-> on_ground (? wall_ahead obstacle_in_cell_8 obstacle_in_cell_13 pit_ahead
                    enemy_ahead) jump_right)
   (-> (not on_ground) (? obstacle_in_cell_13 obstacle_in_cell_18) jump_right)
   run_right)
"""


def _bare_physics_seconds(env: BTEnv, seed: int, steps: int) -> float:
    """Wall time of ``steps`` bare ``space.step`` calls on a fresh copy of episode ``seed``'s
    scene (built outside the timing); fetch drives the robot at a constant velocity."""
    from evobt.envs.fetch.env import FetchEnv
    from evobt.envs.platformer.env import PlatformerEnv

    if isinstance(env, PlatformerEnv):
        from evobt.envs.platformer.world import World as PWorld

        world = PWorld(env.level_for(seed), env.params, env.dt, env.steps_per_tick)
        step, dt = world.space.step, env.dt
        t0 = time.perf_counter()
        for _ in range(steps):
            step(dt)
        return time.perf_counter() - t0
    if isinstance(env, FetchEnv):
        from evobt.envs.fetch.world import World as FWorld

        fworld = FWorld(env.layout(seed), env.dt)
        fworld.drive(0.8, 0.3)
        t0 = time.perf_counter()
        fworld.step(steps)
        return time.perf_counter() - t0
    raise ValueError(f"no bare-physics benchmark for {type(env).__name__}: platformer or fetch")


def _timer_overhead_s(n: int = 2000) -> float:
    """Seconds that timing one no-op call with perf_counter reports (the bias of the timed
    steps in :func:`episode_physics_seconds`, subtracted there)."""
    pc = time.perf_counter
    acc = 0.0
    for _ in range(n):
        t0 = pc()
        _noop()
        acc += pc() - t0
    return acc / n


def episode_physics_seconds(env: BTEnv, tree: Node, seed: int) -> tuple[float, int]:
    """Run one episode and time every ``space.step`` call inside it (the physics of the very
    scene the tree plays: moving bodies, contacts, spawned enemies). Returns (seconds, number
    of steps); the timer's own cost is subtracted. Needs ``env.world.space`` (both built-in
    environments have it)."""
    pc = time.perf_counter
    env.reset(seed=seed)
    space = env.world.space  # type: ignore[attr-defined]
    real = space.step
    acc = [0.0, 0]

    def timed(dt: float) -> None:
        t0 = pc()
        real(dt)
        acc[0] += pc() - t0
        acc[1] += 1

    space.step = timed  # an instance attribute shadows the method for this world only
    runner = Runner(tree, env.leaves(), conditions=env.vocabulary())
    while True:
        runner.tick()
        if env.advance():
            break
    runner.reset()
    return max(0.0, acc[0] - acc[1] * _timer_overhead_s()), int(acc[1])


def bench_platformer(quick: bool = False, n_levels: int | None = None) -> dict[str, float]:
    """Platformer, side by side: episodes of a mid-size tree (steps/s and ticks/s under BT
    control, reset excluded), bare ``space.step`` on the same levels (freshly built, the
    player standing at the start), and the time to rebuild a level's world.

    Keys: ``bt_steps_per_s``, ``bt_ticks_per_s``, ``bare_steps_per_s``, ``overhead_ratio``
    (bare rate / BT rate), ``scene_steps_per_s`` (the ``space.step`` calls inside the same
    episodes, timed one by one: see :func:`episode_physics_seconds`), ``scene_overhead_ratio``
    (scene rate / BT rate), ``reset_ms`` (World rebuild), ``env_reset_ms`` (``env.reset`` with
    the level cached), ``episode_ms`` (mean wall time per episode), ``episodes``,
    ``physics_steps``, ``tree_size``."""
    from evobt.envs.platformer.env import PlatformerEnv
    from evobt.envs.platformer.world import World

    env = PlatformerEnv()
    tree = parse(PLATFORMER_MID_TREE, env.vocabulary())
    seeds = env.seeds("train", n_levels or (10 if quick else 40))
    for s in seeds:  # generate (and cache) the levels outside the timing
        env.level_for(s)
    run_episode(env, tree, seeds[0])  # warm-up: first-call costs are not per episode
    episode_physics_seconds(env, tree, seeds[0])
    steps = 0
    episode_time = 0.0
    bare_time = 0.0
    scene_time = 0.0
    for s in seeds:  # interleaved: machine noise hits both alike
        env.reset(seed=s)
        t0 = time.perf_counter()
        r = run_episode(env, tree, s)
        episode_time += time.perf_counter() - t0
        n = int(r.metrics["physics_steps"])
        steps += n
        bare_time += _bare_physics_seconds(env, s, n)
        scene_time += episode_physics_seconds(env, tree, s)[0]
    # run_episode resets inside; time that reset separately and take it out
    t0 = time.perf_counter()
    for s in seeds:
        env.reset(seed=s)
    env_reset = (time.perf_counter() - t0) / len(seeds)
    bt_time = episode_time - env_reset * len(seeds)

    reps = 50 if quick else 200
    levels = [env.level_for(s) for s in seeds]
    t0 = time.perf_counter()
    for i in range(reps):
        World(levels[i % len(levels)], env.params, env.dt, env.steps_per_tick)
    reset = (time.perf_counter() - t0) / reps

    bt_rate = steps / bt_time
    bare_rate = steps / bare_time
    scene_rate = steps / scene_time
    return {
        "bt_steps_per_s": bt_rate,
        "bt_ticks_per_s": bt_rate / env.steps_per_tick,
        "bare_steps_per_s": bare_rate,
        "overhead_ratio": bare_rate / bt_rate,
        "scene_steps_per_s": scene_rate,
        "scene_overhead_ratio": scene_rate / bt_rate,
        "reset_ms": reset * 1e3,
        "env_reset_ms": env_reset * 1e3,
        "episode_ms": episode_time / len(seeds) * 1e3,
        "episodes": float(len(seeds)),
        "physics_steps": float(steps),
        "tree_size": float(size(tree)),
    }


def fetch_tree_text(scenario: str) -> str:
    """The reference tree benchmarked in a fetch scenario (the lecture's tree, or the
    scenario's fix)."""
    from evobt.envs.fetch.scenarios import BATTERY_GUARDED_TREE, LECTURE_TREE, SPARE_TREE

    return {"battery": BATTERY_GUARDED_TREE, "blocked": SPARE_TREE}.get(scenario, LECTURE_TREE)


def bench_fetch(
    quick: bool = False, scenario: str = "basic", n_seeds: int | None = None
) -> dict[str, float | str]:
    """Fetch: the scenario's reference tree on training seeds, one process, against bare
    physics (``space.step`` only, robot driven at a constant velocity) of the same scenes and
    step counts, interleaved.

    Keys: ``episodes_per_s`` and ``steps_per_s`` under BT control (layouts cached, as in GP
    where seeds repeat), ``cold_*`` the same with layouts built, ``bare_steps_per_s``,
    ``overhead`` (BT time per step / bare time per step), ``scene_steps_per_s`` and
    ``scene_overhead`` (the same against the ``space.step`` calls timed inside the episodes,
    :func:`episode_physics_seconds`), ``reset_ms`` (``env.reset``, layout
    cached), ``mean_steps_per_episode``, ``success_rate``."""
    from evobt.envs.fetch.env import FetchEnv

    env = FetchEnv(scenario=scenario)
    tree = parse(fetch_tree_text(scenario), env.vocabulary())
    seeds = env.seeds("train", n_seeds or (10 if quick else 40))
    rounds = 2 if quick else 5

    t0 = time.perf_counter()
    first = [run_episode(env, tree, s) for s in seeds]  # builds (and caches) the layouts
    cold_s = time.perf_counter() - t0
    steps_per_episode = [int(r.metrics["physics_steps"]) for r in first]
    total_steps = sum(steps_per_episode)

    bt_s = bare_s = scene_s = 0.0
    for _ in range(rounds):  # interleaved, so machine noise hits both alike
        t0 = time.perf_counter()
        for s in seeds:
            run_episode(env, tree, s)
        bt_s += time.perf_counter() - t0
        for s, n in zip(seeds, steps_per_episode, strict=True):
            bare_s += _bare_physics_seconds(env, s, n)
            scene_s += episode_physics_seconds(env, tree, s)[0]
    t0 = time.perf_counter()
    for s in seeds:
        env.reset(seed=s)
    reset_s = (time.perf_counter() - t0) / len(seeds)
    episodes = rounds * len(seeds)
    steps = rounds * total_steps
    return {
        "scenario": scenario,
        "episodes": float(episodes),
        "mean_steps_per_episode": total_steps / len(seeds),
        "success_rate": sum(r.metrics["success"] for r in first) / len(first),
        "episodes_per_s": episodes / bt_s,
        "steps_per_s": steps / bt_s,
        "cold_episodes_per_s": len(seeds) / cold_s,
        "cold_steps_per_s": total_steps / cold_s,
        "bare_steps_per_s": steps / bare_s,
        "overhead": bt_s / bare_s,
        "scene_steps_per_s": steps / scene_s,
        "scene_overhead": bt_s / scene_s,
        "reset_ms": reset_s * 1e3,
    }


def fetch_scenario_table(n_seeds: int = 50) -> list[dict[str, float | str]]:
    """Planned tree (backward chaining from the env's models) and the reference fixes, per
    fetch scenario, on ``n_seeds`` held-out seeds: success rate, mean fitness, mean ticks."""
    from evobt.bt import to_text
    from evobt.bt.planning import backward_chain
    from evobt.envs.fetch.env import FetchEnv
    from evobt.envs.fetch.scenarios import SCENARIOS

    rows: list[dict[str, float | str]] = []
    for name in SCENARIOS:
        env = FetchEnv(scenario=name)
        planned = backward_chain(env.goals(), env.action_models(), conditions=env.vocabulary())
        trees = {"planned": planned}
        if name in ("battery", "blocked"):
            trees["reference fix"] = parse(fetch_tree_text(name), env.vocabulary())
        for label, tree in trees.items():
            res = [run_episode(env, tree, s) for s in env.seeds("test", n_seeds)]
            n = len(res)
            rows.append(
                {
                    "scenario": name,
                    "tree": label,
                    "text": to_text(tree),
                    "success_rate": sum(r.metrics["success"] for r in res) / n,
                    "mean_fitness": sum(r.fitness for r in res) / n,
                    "mean_ticks": sum(r.metrics["ticks"] for r in res) / n,
                    "mean_depletions": sum(r.metrics["battery_depletions"] for r in res) / n,
                }
            )
    return rows


# -- evaluation backends: one generation ----------------------------------------------------


def generation_tasks(cfg: Mapping[str, Any], seed: int | None = None) -> list[Any]:
    """The evaluation tasks of generation 0 of ``cfg``: the engine's own initial population
    (random or seeded, from the config's seed or ``seed``), one task per distinct canonical
    tree, on the generation's training seeds. The same config gives the same tasks."""
    from evobt.evo.engine import Evolution
    from evobt.evo.evaluation import EvalTask, cache_key_text
    from evobt.evo.genome import to_tree

    cfg = dict(cfg)
    if seed is not None:
        cfg["seed"] = seed
    with tempfile.TemporaryDirectory() as d:
        evo = Evolution(cfg, Path(d))
        population = _initial_population(evo)
        seeds = tuple(evo._seeds(0))
        keys = dict.fromkeys(cache_key_text(to_tree(g)) for g in population)
        return [EvalTask(evo.env_spec, k, seeds) for k in keys]


def _initial_population(evo: Any) -> list[Any]:
    """Generation 0 as :meth:`Evolution._initialise` breeds it, without evaluating it."""
    from evobt.evo.rng import deap_uses
    from evobt.evo.seeding import planned_tree

    cfg = evo.cfg
    pop_cfg = cfg["population"]
    n = pop_cfg["size"]
    population: list[Any] = []
    with deap_uses(evo.rng):
        evo.rng.seed(cfg["seed"])
        if pop_cfg["init"] == "seeded" or pop_cfg["keep_planned"]:
            plan = planned_tree(evo.env, pop_cfg["plan_max_depth"])
        if pop_cfg["init"] == "seeded":
            plan_genome = evo.var.genome(plan)
            population.append(plan_genome)
            while len(population) < max(1, round(pop_cfg["seeded_share"] * n)):
                g = evo.cls(plan_genome)
                for _ in range(evo.rng.randint(1, 3)):
                    g, _op = evo.var.mutate(g)
                population.append(g)
        while len(population) < n:
            population.append(
                evo.var.random_genome(pop_cfg["init_min_depth"], pop_cfg["init_max_depth"])
            )
    return population


def platformer_config(population: int = 48, episodes: int = 3) -> dict[str, Any]:
    """A realistic platformer GP config (random initial population, difficulty 2)."""
    from evobt.evo.config import resolve

    cfg = resolve(
        {
            "name": "bench-platformer",
            "seed": 1,
            "env": {"name": "platformer"},
            "population": {"size": population, "init": "random"},
            "evaluation": {"train_episodes": episodes, "test_episodes": 0},
        }
    )
    return cfg


def _peak_rss_mb() -> float:
    """Peak resident memory of this process in MiB (Linux/macOS ``ru_maxrss``)."""
    import resource
    import sys

    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return rss / (1024 * 1024) if sys.platform == "darwin" else rss / 1024


def _proc_peak_mb(pid: int) -> float:
    """Peak resident memory (VmHWM) of process ``pid`` in MiB; current RSS where /proc has
    no peak."""
    try:
        with open(f"/proc/{pid}/status", encoding="ascii") as f:
            for line in f:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1]) / 1024
    except OSError:
        pass
    try:
        import psutil
    except ImportError:
        return float("nan")
    return psutil.Process(pid).memory_info().rss / (1024 * 1024)


def worker_peak_memory_mb(backend: Any) -> list[float]:
    """Peak resident memory of each worker of ``backend`` in MiB (this process for serial)."""
    if backend.name == "serial":
        return [_peak_rss_mb()]
    if backend.name == "process":
        pids = list(backend._pool._processes)  # noqa: SLF001 - the executor keeps no public list
        return sorted(_proc_peak_mb(p) for p in pids)
    if backend.name == "dask":
        return sorted(backend._client.run(_peak_rss_mb).values())  # noqa: SLF001
    raise ValueError(f"unknown backend {backend.name!r}")


def _proc_cpu_s(pid: int) -> float:
    """CPU seconds (user + system) process ``pid`` has used (psutil, else /proc)."""
    try:
        import psutil
    except ImportError:
        with open(f"/proc/{pid}/stat", encoding="ascii") as f:
            fields = f.read().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")
    t = psutil.Process(pid).cpu_times()
    return t.user + t.system


def _worker_cpu_s(backend: Any) -> list[float]:
    """CPU seconds (user + system) used so far by each worker of ``backend``, and by this
    process for serial."""
    if backend.name == "serial":
        return [time.process_time()]
    if backend.name == "process":
        return [_proc_cpu_s(pid) for pid in backend._pool._processes]  # noqa: SLF001
    if backend.name == "dask":
        return list(backend._client.run(time.process_time).values())  # noqa: SLF001
    raise ValueError(f"unknown backend {backend.name!r}")


def _serial_pass(tasks: list[Any], min_s: float = 1.0) -> tuple[int, float, float]:
    """In a worker: evaluate ``tasks`` for at least ``min_s`` seconds to warm up (and to let
    the other workers start), then repeatedly for at least ``min_s`` timed. Returns (pid, wall
    seconds, CPU seconds) per timed pass."""
    from evobt.evo.evaluation import evaluate_task

    t0 = time.perf_counter()
    while time.perf_counter() - t0 < min_s:
        for t in tasks:
            evaluate_task(t)
    passes = 0
    c0, t0 = time.process_time(), time.perf_counter()
    while passes == 0 or time.perf_counter() - t0 < min_s:
        for t in tasks:
            evaluate_task(t)
        passes += 1
    return os.getpid(), (time.perf_counter() - t0) / passes, (time.process_time() - c0) / passes


def independent_passes(tasks: list[Any], workers: int, min_s: float = 1.0) -> dict[str, float]:
    """``workers`` processes each evaluate all of ``tasks`` at the same time, with no
    scheduling between them: the slowdown of each against one process alone is what the
    hardware (shared caches, memory, clock) and the other jobs on the machine take from any
    parallel backend; each process warms up and then times for ``min_s`` seconds. Returns
    ``wall_s`` and ``cpu_s`` (mean per process) and ``distinct`` (whether every pass ran in
    its own process)."""
    import concurrent.futures as cf
    import multiprocessing

    ctx = multiprocessing.get_context("spawn")
    with cf.ProcessPoolExecutor(max_workers=workers, mp_context=ctx) as pool:
        out = list(pool.map(_serial_pass, [tasks] * workers, [min_s] * workers))
    return {
        "wall_s": statistics.fmean(o[1] for o in out),
        "cpu_s": statistics.fmean(o[2] for o in out),
        "distinct": len({o[0] for o in out}) == workers,
    }


def bench_generation(
    tasks: list[Any],
    *,
    workers: int = 0,
    repeats: int = 3,
    backends: tuple[str, ...] = ("serial", "process", "dask"),
) -> dict[str, Any]:
    """Evaluations per second of one generation (``tasks``) on each backend, side by side.

    In each of ``repeats`` rounds, every backend in turn is started, warmed by one full map
    (its start-up cost, ``startup_s`` = construction + first map - timed map, median over the
    rounds, is excluded from the rate), timed on a second map, and closed, so only one backend
    is alive at a time; the best round counts. The process backend runs with 1 worker and
    with ``workers`` (0: all cores).

    On a machine shared with other jobs, wall-clock speedup measures the share of the cores
    the run got as much as the backend, so CPU time is measured too (per worker, in the best
    round): ``cpu_efficiency`` = serial CPU / (workers' + this process's CPU) is the work the
    backend adds (pickling, IPC, dispatch), and ``projected_efficiency`` = serial CPU /
    (workers x busiest worker's CPU) is the efficiency on otherwise idle cores, including the
    load imbalance. Keys per backend label (``serial``, ``process-1``, ``process-N``,
    ``dask-N``): ``workers``, ``evals_per_s``, ``best_s``, ``median_s``, ``startup_s``,
    ``speedup`` (serial best / best), ``efficiency`` (speedup / workers), ``cpu_s``,
    ``worker_cpu_s``, ``cpu_efficiency``, ``projected_efficiency``, ``busy`` (workers' CPU /
    (workers x wall)), ``peak_mb`` (per worker), ``same_results`` (fitnesses bit-identical to
    the first backend). Also ``tasks``, ``episodes``, ``steps``, the load average before and
    after, and ``independent`` (:func:`independent_passes` with ``workers`` processes, with
    ``ceiling`` = serial time / their time: the efficiency no backend can beat here)."""
    from evobt.evo.backends import make_backend

    n = workers or os.cpu_count() or 1
    specs: list[tuple[str, str, int]] = []
    for name in backends:
        if name == "serial":
            specs.append(("serial", "serial", 1))
        elif name == "process":
            specs.append(("process-1", "process", 1))
            if n > 1:
                specs.append((f"process-{n}", "process", n))
        elif name == "dask":
            specs.append((f"dask-{n}", "dask", n))
        else:
            raise ValueError(f"unknown backend {name!r}: expected serial, process or dask")
    if not tasks:
        raise ValueError("bench_generation needs at least one task")
    load_before = os.getloadavg()
    out: dict[str, Any] = {"tasks": len(tasks)}
    reference: list[float] | None = None
    same: dict[str, bool] = {label: True for label, _n, _w in specs}
    times: dict[str, list[float]] = {label: [] for label, _n, _w in specs}
    startup: dict[str, list[float]] = {label: [] for label, _n, _w in specs}
    cpu: dict[str, tuple[float, list[float]]] = {}
    peak: dict[str, list[float]] = {}
    for _ in range(repeats):
        # One backend alive at a time: a live dask client or pool thread in this process
        # would slow the serial baseline (GIL) and flatter the parallel speedups.
        for label, name, w in specs:
            t0 = time.perf_counter()
            with make_backend(name, workers=w) as b:
                res = b.map(tasks)  # warm: workers started, envs and layouts cached
                first = time.perf_counter() - t0
                errors = [r.error for r in res if r.error]
                if errors:
                    raise RuntimeError(f"benchmark evaluation failed on {label}: {errors[0]}")
                fits = [r.fitness for r in res]
                if reference is None:
                    reference = fits
                    out["episodes"] = sum(r.episodes for r in res)
                    out["steps"] = sum(r.steps for r in res)
                same[label] = same[label] and fits == reference
                w0, p0 = _worker_cpu_s(b), time.process_time()
                t0 = time.perf_counter()
                b.map(tasks)
                wall = time.perf_counter() - t0
                p1, w1 = time.process_time(), _worker_cpu_s(b)
                if not times[label] or wall < min(times[label]):
                    per_worker = [b1 - a1 for a1, b1 in zip(w0, w1, strict=True)]
                    cpu[label] = (0.0 if b.name == "serial" else p1 - p0, per_worker)
                times[label].append(wall)
                startup[label].append(max(0.0, first - wall))
                peak[label] = worker_peak_memory_mb(b)
    serial_cpu = sum(cpu["serial"][1]) if "serial" in cpu else None
    serial_best = min(times["serial"]) if "serial" in times else None
    for label, _name, w in specs:
        best = min(times[label])
        parent, per_worker = cpu[label]
        row: dict[str, Any] = {
            "workers": w,
            "evals_per_s": len(tasks) / best,
            "best_s": best,
            "median_s": statistics.median(times[label]),
            "startup_s": statistics.median(startup[label]),
            "cpu_s": parent + sum(per_worker),
            "worker_cpu_s": per_worker,
            "busy": sum(per_worker) / (w * best),
            "peak_mb": peak[label],
            "same_results": same[label],
        }
        if serial_best is not None and serial_cpu is not None:
            row["speedup"] = serial_best / best
            row["efficiency"] = serial_best / best / w
            row["cpu_efficiency"] = serial_cpu / row["cpu_s"]
            row["projected_efficiency"] = serial_cpu / (w * max(max(per_worker), parent))
        out[label] = row
    if serial_best is not None and n > 1 and "process" in backends:
        ind = independent_passes(tasks, n)
        ind["ceiling"] = serial_best / ind["wall_s"]
        out["independent"] = ind
    out["load_before"] = list(load_before)
    out["load_after"] = list(os.getloadavg())
    return out


# -- the fitness cache in a real run -------------------------------------------------------


class _TimedBackend:
    """Forwards ``map`` to a backend and records (number of tasks, seeds per task, seconds)."""

    def __init__(self, inner: Any) -> None:
        self.inner = inner
        self.name = inner.name
        self.workers = inner.workers
        self.calls: list[tuple[int, int, float]] = []

    def map(self, tasks: list[Any], progress: Any = None) -> list[Any]:
        t0 = time.perf_counter()
        out = self.inner.map(tasks, progress)
        seeds = len(tasks[0].seeds) if tasks else 0
        self.calls.append((len(tasks), seeds, time.perf_counter() - t0))
        return out

    def close(self) -> None:
        self.inner.close()


def bench_cache(
    cfg: Mapping[str, Any], generations: int | None = None, backend: Any = None
) -> dict[str, float]:
    """Run ``cfg`` for real (into a temporary folder) and read its ``log.csv``: evaluations
    run, cache hits (evaluations saved), the hit rate hits / (hits + evaluations), the run's
    wall time and final best fitness. ``backend`` (default: the config's, with its workers) is
    timed: ``map_s`` is the time spent in evaluation maps (``heldout_map_s`` of it in the
    one-tree maps of the held-out episodes), ``parent_s`` the rest (breeding, cache keys,
    logging, checkpoints: the serial part of a generation)."""
    from evobt.evo.backends import make_backend
    from evobt.evo.engine import Evolution

    cfg = copy_cfg(cfg)
    if generations is not None:
        cfg["generations"] = generations
    ev = cfg["evaluation"]
    own = backend is None
    inner = backend or make_backend(
        ev["backend"],
        workers=ev["workers"],
        start_method=ev["start_method"],
        dask_address=ev["dask_address"],
    )
    timed = _TimedBackend(inner)
    try:
        with tempfile.TemporaryDirectory() as d:
            inner.map(generation_tasks(cfg)[:1])  # start the workers outside the timing
            t0 = time.perf_counter()
            Evolution(cfg, Path(d), backend=timed, progress=False).run()
            wall = time.perf_counter() - t0
            with open(Path(d) / "log.csv", encoding="utf-8", newline="") as f:
                rows = list(csv.DictReader(f))
    finally:
        if own:
            inner.close()
    evals = sum(int(r["evaluations"]) for r in rows)
    hits = sum(int(r["cache_hits"]) for r in rows)
    test_k = ev["test_episodes"]
    heldout = [c for c in timed.calls if c[0] == 1 and c[1] == test_k and test_k]
    map_s = sum(c[2] for c in timed.calls)
    return {
        "generations": float(len(rows) - 1),
        "population": float(cfg["population"]["size"]),
        "evaluations": float(evals),
        "cache_hits": float(hits),
        "hit_rate": hits / (hits + evals) if hits + evals else 0.0,
        "evaluations_saved": float(hits),
        "wall_s": wall,
        "map_s": map_s,
        "heldout_map_s": sum(c[2] for c in heldout),
        "heldout_maps": float(len(heldout)),
        "parent_s": max(0.0, wall - map_s),
        "workers": float(inner.workers),
        "best_fitness": float(rows[-1]["best_fitness"]),
        "first_generation_evaluations": float(rows[0]["evaluations"]),
    }


# -- cost model of an episode ------------------------------------------------------------------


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


def _noop() -> None:
    pass


@contextlib.contextmanager
def _leaves_replaced(env: BTEnv, leaves: Mapping[str, Callable[[], Any]]) -> Iterator[None]:
    original = env.leaves
    env.leaves = lambda: leaves  # type: ignore[method-assign]
    try:
        yield
    finally:
        env.leaves = original  # type: ignore[method-assign]


def episode_cost(env: BTEnv, tree: Node, seed: int) -> dict[str, float]:
    """Where one episode's wall time goes, in seconds, measured without a profiler.

    The episode runs four times (it is deterministic): once timing ``reset``, each
    ``runner.tick()`` and each ``env.advance()``; once recording what every leaf returns; once
    timing each ``space.step`` call (:func:`episode_physics_seconds`); and the tree alone,
    replaying the recorded leaf results through C-level iterators. Then ``tree`` = the replay,
    ``leaves`` = tick time - tree (conditions, actions, path planning), ``physics`` = the timed
    steps, ``env_glue`` = advance time - physics (pymunk's Python wrapper excluded, the env's
    own per-period work: state reads, sensors, contacts, bookkeeping), ``reset``; plus
    ``ticks``, ``steps``, ``leaf_calls``. A part measured below zero by noise is 0."""
    pc = time.perf_counter
    t0 = pc()
    env.reset(seed=seed)
    t_reset = pc() - t0
    runner = Runner(tree, env.leaves(), conditions=env.vocabulary())
    tick, advance = runner.tick, env.advance
    t_tick = t_adv = 0.0
    ticks = 0
    while True:
        t0 = pc()
        tick()
        t1 = pc()
        done = advance()
        t_adv += pc() - t1
        t_tick += t1 - t0
        ticks += 1
        if done:
            break
    runner.reset()
    steps = int(env.metrics()["physics_steps"])

    record: dict[str, list[Any]] = {name: [] for name in env.leaves()}
    wrapped = {name: _Recorder(fn, record[name]) for name, fn in env.leaves().items()}
    with _leaves_replaced(env, wrapped):
        again = run_episode(env, tree, seed)
    if int(again.metrics["physics_steps"]) != steps:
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


def cost_breakdown(env: BTEnv, trees: list[Node], seeds: list[int]) -> dict[str, float]:
    """:func:`episode_cost` summed over ``trees`` x ``seeds``, as per-episode milliseconds
    (``*_ms``), shares of the total (``*_share``), and µs per tick / per step."""
    for s in seeds:  # build the scenes' caches (levels, layouts) outside the timing
        env.reset(seed=s)
    run_episode(env, trees[0], seeds[0])  # warm-up: first-call costs are not per episode
    episode_physics_seconds(env, trees[0], seeds[0])
    total = _sum_costs([episode_cost(env, t, s) for t in trees for s in seeds])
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


# -- profile ---------------------------------------------------------------------------------


def _category(filename: str, funcname: str) -> str:
    f = filename.replace("\\", "/")
    if "/pymunk/" in f or "_chipmunk" in funcname or "cffi" in funcname:
        return "physics"
    if "/bt/" in f:
        return "tree"
    if f.endswith(("sensors.py", "navigation.py")):
        return "sensors"
    if "/envs/" in f:
        return "env"
    return "other"


def profile_evaluations(tasks: list[Any], top: int = 12) -> dict[str, Any]:
    """cProfile of evaluating ``tasks`` serially in this process. Returns the share of the
    profiled time per category (``physics``: pymunk and its C calls; ``tree``: evobt.bt;
    ``sensors``: sensors/navigation modules; ``env``: other environment code, i.e. leaves,
    actions, advance; ``other``: the rest) — a built-in's time goes to its caller's category
    — and the ``top`` functions by own time as ``[name, seconds, calls]``. cProfile slows
    Python calls more than C code, so the Python shares are overstated."""
    from evobt.evo.evaluation import evaluate_task

    prof = cProfile.Profile()
    prof.enable()
    for t in tasks:
        evaluate_task(t)
    prof.disable()
    stats = pstats.Stats(prof).stats  # type: ignore[attr-defined]
    shares: dict[str, float] = dict.fromkeys(("physics", "tree", "sensors", "env", "other"), 0.0)
    for (filename, _line, funcname), (_cc, _nc, tt, _ct, callers) in stats.items():
        if filename == "~" and _category(filename, funcname) != "physics":
            total_caller = sum(v[2] for v in callers.values()) or 1.0
            for (cf, _cl, cn), v in callers.items():
                shares[_category(cf, cn)] += tt * v[2] / total_caller if callers else 0.0
            if not callers:
                shares["other"] += tt
        else:
            shares[_category(filename, funcname)] += tt
    total = sum(shares.values()) or 1.0
    ranked = sorted(stats.items(), key=lambda kv: kv[1][2], reverse=True)[:top]
    top_rows = [
        [f"{Path(fn).name}:{line}({name})" if fn != "~" else name, v[2], v[1]]
        for (fn, line, name), v in ranked
    ]
    return {
        "seconds": total,
        "shares": {k: v / total for k, v in shares.items()},
        "top": top_rows,
    }


# -- the whole report ------------------------------------------------------------------------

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

    say("one generation: fetch population on every backend")
    fetch_cfg = copy_cfg(cfg)
    if quick:
        fetch_cfg["population"]["size"] = min(fetch_cfg["population"]["size"], 32)
    fetch_tasks = generation_tasks(fetch_cfg)
    gen: dict[str, Any] = {
        "fetch": bench_generation(
            fetch_tasks, workers=n, repeats=1 if quick else 3, backends=backends
        )
    }
    gen["fetch"]["population"] = fetch_cfg["population"]["size"]
    gen["fetch"]["train_episodes"] = fetch_cfg["evaluation"]["train_episodes"]
    say("one generation: platformer population on every backend")
    p_cfg = platformer_config(population=24 if quick else 48)
    gen["platformer"] = bench_generation(
        generation_tasks(p_cfg), workers=n, repeats=1 if quick else 3, backends=backends
    )
    gen["platformer"]["population"] = p_cfg["population"]["size"]
    gen["platformer"]["train_episodes"] = p_cfg["evaluation"]["train_episodes"]
    report["generation"] = gen

    say("fitness cache: a real run")
    run_cfg = copy_cfg(cfg)
    run_cfg["evaluation"]["workers"] = n
    if quick:
        run_cfg["population"]["size"] = min(run_cfg["population"]["size"], 32)
        run_cfg["evaluation"]["test_episodes"] = min(run_cfg["evaluation"]["test_episodes"], 5)
    report["cache"] = bench_cache(run_cfg, generations=4 if quick else None)

    say("cost of an episode, profile, scaling")
    from evobt.envs.fetch.env import FetchEnv
    from evobt.envs.platformer.env import PlatformerEnv

    k = 3 if quick else 10
    fenv = FetchEnv()
    penv = PlatformerEnv()
    gp_trees = [parse(t.tree_text, fenv.vocabulary()) for t in fetch_tasks[: 4 if quick else 16]]
    report["cost"] = {
        "fetch_reference": cost_breakdown(
            fenv, [parse(fetch_tree_text("basic"), fenv.vocabulary())], fenv.seeds("train", k)
        ),
        "fetch_generation0": cost_breakdown(fenv, gp_trees, fenv.seeds("train", 1)),
        "platformer_mid": cost_breakdown(
            penv, [parse(PLATFORMER_MID_TREE, penv.vocabulary())], penv.seeds("train", k)
        ),
    }
    report["profile"] = profile_evaluations(fetch_tasks[: 4 if quick else 16])
    report["scaling"] = {
        "tree_size": tree_size_scaling(
            fenv,
            sizes=(5, 15, 30, 60) if quick else (5, 15, 30, 60, 120),
            n_trees=2 if quick else 6,
        ),
        "episode_length": episode_length_scaling(
            (300, 1200) if quick else (300, 600, 1200, 2400, 4800)
        ),
    }
    report["targets"] = targets(report)
    report["meta"]["load_end"] = list(os.getloadavg())
    report["meta"]["seconds"] = time.perf_counter() - start
    return report


def copy_cfg(cfg: Mapping[str, Any]) -> dict[str, Any]:
    """A deep copy of a config (so benchmarks can resize it)."""
    import copy

    return copy.deepcopy(dict(cfg))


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
        if v is not None:
            out[f"{env}_glue_overhead_in_scene"] = {
                "value": v,
                "target": "<= 5 (vs the steps timed inside the episodes)",
                "ok": v <= 5,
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
        out[f"{env}_process_projected_efficiency"] = {
            "value": row["projected_efficiency"],
            "target": ">= 0.85 (CPU time, idle cores)",
            "ok": row["projected_efficiency"] >= 0.85,
        }
    return out


def _md(headers: list[str], rows: list[list[str]]) -> str:
    lines = ["| " + " | ".join(headers) + " |", "|" + "---:|" * len(headers)]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(lines)


def format_report(report: Mapping[str, Any]) -> str:
    """The report as Markdown tables (what ``evobt bench`` prints)."""
    m = report["meta"]
    ls, le = m["load_start"], m.get("load_end", m["load_start"])
    parts = [
        f"evobt bench{' --quick' if m['quick'] else ''}: {m['cpus']} CPUs, {m['workers']} "
        f"workers, config {m['config']}; load average {ls[0]:.2f} at start, {le[0]:.2f} at end"
        f"; {m.get('seconds', 0):.0f} s",
        "",
        "## BT ticks per second (same trees, same leaf outcomes)",
        format_runner_table(report["runner"]),
        "",
        "## Environments: physics steps per second, one core",
    ]
    p, f = report["platformer"], report["fetch"]
    parts.append(
        _md(
            [
                "env",
                "steps/s under BT",
                "bare space.step, fresh scene",
                "overhead",
                "space.step inside the episodes",
                "overhead",
                "env.reset ms",
            ],
            [
                [
                    "platformer",
                    f"{p['bt_steps_per_s']:,.0f}",
                    f"{p['bare_steps_per_s']:,.0f}",
                    f"{p['overhead_ratio']:.2f}x",
                    f"{p['scene_steps_per_s']:,.0f}",
                    f"{p['scene_overhead_ratio']:.2f}x",
                    f"{p['env_reset_ms']:.2f} (world rebuild {p['reset_ms']:.2f})",
                ],
                [
                    "fetch",
                    f"{f['steps_per_s']:,.0f}",
                    f"{f['bare_steps_per_s']:,.0f}",
                    f"{f['overhead']:.2f}x",
                    f"{f['scene_steps_per_s']:,.0f}",
                    f"{f['scene_overhead']:.2f}x",
                    f"{f['reset_ms']:.2f}",
                ],
            ],
        )
    )
    for env, g in report["generation"].items():
        parts += [
            "",
            f"## One generation, {env}: {g['tasks']} distinct trees of a generation-0 "
            f"population of {g['population']} x {g['train_episodes']} episodes "
            f"({g['steps']:,} physics steps); load {g['load_before'][0]:.2f} -> "
            f"{g['load_after'][0]:.2f}",
        ]
        rows = []
        for label, r in g.items():
            if not isinstance(r, dict) or label == "independent":
                continue
            rows.append(
                [
                    label,
                    f"{r['evals_per_s']:.1f}",
                    f"{r['speedup']:.2f}",
                    f"{r['efficiency']:.0%}",
                    f"{r['cpu_efficiency']:.0%}",
                    f"{r['projected_efficiency']:.0%}",
                    f"{r['busy']:.0%}",
                    f"{r['startup_s']:.2f}",
                    f"{max(r['peak_mb']):.0f}",
                    "yes" if r["same_results"] else "NO",
                ]
            )
        ind = g.get("independent")
        if ind:
            parts.append(
                f"Hardware ceiling: {report['meta']['workers']} independent processes each "
                f"evaluating the whole generation at once take {ind['wall_s']:.2f} s each "
                f"(serial alone: {g['serial']['best_s']:.2f} s): at most "
                f"{ind['ceiling']:.0%} efficiency for any backend on this machine now."
            )
            parts.append("")
        parts.append(
            _md(
                [
                    "backend",
                    "evals/s",
                    "speedup",
                    "efficiency (wall)",
                    "CPU efficiency",
                    "projected efficiency",
                    "workers busy",
                    "start-up s",
                    "peak MiB/worker",
                    "same fitness",
                ],
                rows,
            )
        )
    c = report["cache"]
    parts += [
        "",
        f"## Fitness cache in a real run ({c['generations']:.0f} generations of "
        f"{c['population']:.0f}, {c['workers']:.0f} workers, {c['wall_s']:.1f} s)",
        _md(
            [
                "evaluations run",
                "cache hits (evaluations saved)",
                "hit rate",
                "best fitness",
                "in maps s",
                "of which held-out s",
                "parent (serial) s",
            ],
            [
                [
                    f"{c['evaluations']:.0f}",
                    f"{c['cache_hits']:.0f}",
                    f"{c['hit_rate']:.0%}",
                    f"{c['best_fitness']:.2f}",
                    f"{c['map_s']:.1f}",
                    f"{c['heldout_map_s']:.1f} ({c['heldout_maps']:.0f} maps)",
                    f"{c['parent_s']:.1f}",
                ]
            ],
        ),
        "",
        "## Cost of one episode (ms per episode, share of the episode's wall time)",
    ]
    rows = []
    for name, cb in report["cost"].items():
        rows.append(
            [name, f"{cb['total_ms']:.2f}", f"{cb['ticks_per_episode']:.0f}"]
            + [
                f"{cb[k + '_ms']:.2f} ({cb[k + '_share']:.0%})"
                for k in ("physics", "env_glue", "leaves", "tree", "reset")
            ]
            + [f"{cb['us_per_tick']:.1f}", f"{cb['leaf_calls_per_tick']:.1f}"]
        )
    parts.append(
        _md(
            [
                "episodes",
                "total",
                "ticks",
                "physics",
                "env glue",
                "leaves",
                "tree",
                "reset",
                "µs/tick",
                "leaf calls/tick",
            ],
            rows,
        )
    )
    pr = report["profile"]
    parts += [
        "",
        "## cProfile of generation-0 fetch evaluations (share of profiled time)",
        _md(list(pr["shares"]), [[f"{v:.0%}" for v in pr["shares"].values()]]),
        "",
        _md(
            ["function (own time)", "s", "calls"],
            [[name, f"{s:.3f}", f"{calls:,}"] for name, s, calls in pr["top"]],
        ),
        "",
        "## Scaling: tree size (fetch, random trees, one episode each)",
        _md(
            ["nodes", "µs/tick", "tree µs/tick", "leaves µs/tick", "leaf calls/tick"],
            [
                [
                    f"{r['nodes']:.0f}",
                    f"{r['us_per_tick']:.1f}",
                    f"{r['tree_us_per_tick']:.2f}",
                    f"{r['leaves_us_per_tick']:.2f}",
                    f"{r['leaf_calls_per_tick']:.1f}",
                ]
                for r in report["scaling"]["tree_size"]
            ],
        ),
        "",
        "## Scaling: episode length (fetch, a tree that runs to the time limit)",
        _md(
            ["max steps", "episode ms", "µs/step", "reset ms"],
            [
                [
                    f"{r['max_steps']:.0f}",
                    f"{r['episode_ms']:.2f}",
                    f"{r['us_per_step']:.2f}",
                    f"{r['reset_ms']:.2f}",
                ]
                for r in report["scaling"]["episode_length"]
            ],
        ),
        "",
        "## Targets",
        _md(
            ["target", "measured", "wanted", "holds"],
            [
                [k, f"{v['value']:.2f}", v["target"], "yes" if v["ok"] else "NO"]
                for k, v in report["targets"].items()
            ],
        ),
    ]
    return "\n".join(parts)
