"""One generation on every evaluation backend: evaluations per second, efficiency, CPU time,
memory, and the hardware's own ceiling."""

from __future__ import annotations

import os
import statistics
import time
from collections.abc import Callable, Mapping
from typing import Any

from evobt.evo.backends import Backend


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
    evo = Evolution(cfg)  # no run folder: nothing is written
    population = evo.initial_population()
    seeds = tuple(evo.train_seeds(0))
    keys = dict.fromkeys(cache_key_text(to_tree(g)) for g in population)
    return [EvalTask(evo.env_spec, k, seeds) for k in keys]


def timed_maps(backend: Backend, tasks: list[Any], maps: int) -> list[float]:
    """Wall seconds of ``maps`` maps of ``tasks`` on ``backend``, after one warm map (the
    trees compiled where they run)."""
    backend.map(tasks)
    out = []
    for _ in range(maps):
        t0 = time.perf_counter()
        backend.map(tasks)
        out.append(time.perf_counter() - t0)
    return out


def copy_cfg(cfg: Mapping[str, Any]) -> dict[str, Any]:
    """A deep copy of a config (so benchmarks can resize it)."""
    import copy

    return copy.deepcopy(dict(cfg))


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


#: the platformer default's vocabulary (experiments/platformer.toml's [env])
PLATFORMER_DEFAULT_ENV: dict[str, Any] = {"difficulty": 2, "field": 3, "predictive": True}
#: beam trees of the platformer default's steps: their neighbours are a step's screen map
GREEDY_BEAM_TREES: tuple[str, ...] = (
    "(? (-> path_clear move_right) jump_right)",
    "(? (-> obstacle_in_cell_7 shoot) (-> path_clear move_right) jump_right)",
)


def greedy_screen_tasks(tree_text: str, episodes: int = 4, limit: int = 0) -> list[Any]:
    """The screen map of a step of the platformer default (``learner.kind = "greedy"``):
    every neighbour of ``tree_text`` within the default's limits, each on ``episodes``
    training levels (the default screens on 4), one task per distinct canonical tree; the
    first ``limit`` of them (0: all)."""
    from evobt.bt.text import parse
    from evobt.envs.registry import make
    from evobt.evo.evaluation import EnvSpec, EvalTask, cache_key_text
    from evobt.evo.greedy import neighbours

    env = make("platformer", **PLATFORMER_DEFAULT_ENV)
    vocabulary = env.vocabulary()
    spec = EnvSpec.of("platformer", PLATFORMER_DEFAULT_ENV)
    seeds = tuple(env.seeds("train", episodes))
    trees = neighbours(
        parse(tree_text, vocabulary), vocabulary, max_rules=5, max_conditions=3, last_rule=True
    )
    keys = list(dict.fromkeys(cache_key_text(t) for t in trees))
    return [EvalTask(spec, k, seeds) for k in keys[: limit or None]]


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


def worker_peak_memory_mb(backend: Backend) -> list[float]:
    """Peak resident memory of each worker of ``backend`` in MiB (this process for serial)."""
    return sorted(_per_worker(backend, _peak_rss_mb, _proc_peak_mb))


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


def _worker_cpu_s(backend: Backend) -> list[float]:
    """CPU seconds (user + system) used so far by each worker of ``backend``, and by this
    process for serial."""
    return _per_worker(backend, time.process_time, _proc_cpu_s)


def _per_worker(
    backend: Backend, fn: Callable[[], float], by_pid: Callable[[int], float]
) -> list[float]:
    """``fn()`` in each worker (:meth:`Backend.on_workers`), else ``by_pid`` of each local
    worker process (:meth:`Backend.worker_pids`)."""
    out = backend.on_workers(fn)
    if out is not None:
        return list(out)
    pids = backend.worker_pids()
    if pids is None:
        raise ValueError(f"backend {backend.name!r} offers no per-worker measurement")
    return [by_pid(p) for p in pids]


def _serial_pass(
    tasks: list[Any], min_s: float = 1.0, timed: list[Any] | None = None
) -> tuple[int, float, float]:
    """In a worker: evaluate ``tasks`` for at least ``min_s`` seconds to warm up (and to let
    the other workers start), then ``timed`` (default: ``tasks``) repeatedly for at least
    ``min_s`` timed, each pass of ``timed`` with the trees' compiled code forgotten first (as
    a new generation meets them). Returns (pid, wall seconds, CPU seconds) per timed pass."""
    from evobt.bt.runner_kinds import clear_code_cache
    from evobt.evo.evaluation import evaluate_task

    t0 = time.perf_counter()
    while time.perf_counter() - t0 < min_s:
        for t in tasks:
            evaluate_task(t)
    passes = 0
    c0, t0 = time.process_time(), time.perf_counter()
    while passes == 0 or time.perf_counter() - t0 < min_s:
        if timed is not None:
            clear_code_cache()
        for t in timed or tasks:
            evaluate_task(t)
        passes += 1
    return os.getpid(), (time.perf_counter() - t0) / passes, (time.process_time() - c0) / passes


def independent_passes(
    tasks: list[Any], workers: int, min_s: float = 1.0, timed: list[Any] | None = None
) -> dict[str, float]:
    """``workers`` processes each evaluate all of ``tasks`` at the same time, with no
    scheduling between them: the slowdown of each against one process alone is what the
    hardware (shared caches, memory, clock) and the other jobs on the machine take from any
    parallel backend; each process warms up on ``tasks`` and then times passes of ``timed``
    (default ``tasks``; see :func:`_serial_pass`) for ``min_s`` seconds. Returns
    ``wall_s`` and ``cpu_s`` (mean per process) and ``distinct`` (whether every pass ran in
    its own process)."""
    import concurrent.futures as cf
    import multiprocessing

    ctx = multiprocessing.get_context("spawn")
    with cf.ProcessPoolExecutor(max_workers=workers, mp_context=ctx) as pool:
        out = list(pool.map(_serial_pass, [tasks] * workers, [min_s] * workers, [timed] * workers))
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
    dask_address: str = "",
    timed_tasks: list[Any] | None = None,
) -> dict[str, Any]:
    """Evaluations per second of one generation on each backend, side by side.

    In each of ``repeats`` rounds, every backend in turn is started, warmed by one full map
    of ``tasks`` (its start-up cost, ``startup_s`` = construction + first map - timed map,
    median over the rounds, is excluded from the rate), timed on a second map, and closed, so
    only one backend is alive at a time; the best round counts. The timed map is of
    ``timed_tasks`` when given (less those whose tree is in ``tasks``), trees that no process
    has met (as a GP generation's are new: compiling a tree is part of its cost; this process,
    where the serial backend evaluates, and workers that can be reached, forget their compiled
    code before each timed map; give them the warm-up's levels, or they count as new too),
    else ``tasks`` again; ``startup_s`` then also holds the warm-up trees' compilation. The
    process backend runs with 1 worker and with ``workers`` (0: all cores).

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
    the first backend). ``dask_address``: measure the dask backend on that running scheduler
    (its workers as they are) instead of a LocalCluster of ``workers``. Also ``tasks``,
    ``episodes``, ``steps``, the load average before and after, and ``independent``
    (:func:`independent_passes` with ``workers`` processes, with
    ``ceiling`` = serial time / their time: the efficiency no backend can beat here)."""

    n = workers or os.cpu_count() or 1
    specs = _backend_specs(backends, n)
    if not tasks:
        raise ValueError("bench_generation needs at least one task")
    load_before = os.getloadavg()
    if timed_tasks is None:
        timed = tasks
    else:  # trees of the warm-up map (a config's seed trees, say) are not new
        warm = {t.tree_text for t in tasks}
        timed = [t for t in timed_tasks if t.tree_text not in warm]
        if not timed:
            raise ValueError("bench_generation: every timed task's tree is in the warm-up map")
    out: dict[str, Any] = {"tasks": len(timed)}
    m = _Measured(specs)
    for _ in range(repeats):
        # One backend alive at a time: a live dask client or pool thread in this process
        # would slow the serial baseline (GIL) and flatter the parallel speedups.
        for label, name, w in specs:
            _measure_backend(label, name, w, (tasks, timed), m, out, dask_address)
    serial_cpu = sum(m.cpu["serial"][1]) if "serial" in m.cpu else None
    serial_best = min(m.times["serial"]) if "serial" in m.times else None
    for label, _name, w in specs:
        out[label] = _backend_row(label, w, len(timed), m, serial_best, serial_cpu)
    if serial_best is not None and n > 1 and "process" in backends:
        ind = independent_passes(tasks, n, timed=None if timed is tasks else timed)
        ind["ceiling"] = serial_best / ind["wall_s"]
        out["independent"] = ind
    out["load_before"] = list(load_before)
    out["load_after"] = list(os.getloadavg())
    return out


def _backend_specs(backends: tuple[str, ...], n: int) -> list[tuple[str, str, int]]:
    """(label, backend name, workers) of each measured backend."""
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
    return specs


class _Measured:
    """What the rounds of :func:`bench_generation` measured, per backend label."""

    def __init__(self, specs: list[tuple[str, str, int]]) -> None:
        self.reference: list[float] | None = None  # the first backend's fitnesses, both maps
        self.same: dict[str, bool] = {label: True for label, _n, _w in specs}
        self.times: dict[str, list[float]] = {label: [] for label, _n, _w in specs}
        self.startup: dict[str, list[float]] = {label: [] for label, _n, _w in specs}
        self.cpu: dict[str, tuple[float, list[float]]] = {}
        self.peak: dict[str, list[float]] = {}


def _measure_backend(
    label: str,
    name: str,
    w: int,
    maps: tuple[list[Any], list[Any]],
    m: _Measured,
    out: dict[str, Any],
    dask_address: str = "",
) -> None:
    """One round of one backend: start it, warm it with a map of ``maps[0]``, time a map of
    ``maps[1]``, close it."""
    from evobt.bt.runner_kinds import clear_code_cache
    from evobt.evo.backends import make_backend

    tasks, timed = maps
    if timed is not tasks:
        clear_code_cache()  # the serial backend evaluates here: its timed trees are new
    t0 = time.perf_counter()
    with make_backend(name, workers=w, dask_address=dask_address) as b:
        res = b.map(tasks)  # warm: workers started, envs and layouts cached
        first = time.perf_counter() - t0
        if timed is not tasks:  # workers that outlive a round (a running dask scheduler's)
            b.on_workers(clear_code_cache)
        w0, p0 = _worker_cpu_s(b), time.process_time()
        t0 = time.perf_counter()
        timed_res = b.map(timed)
        wall = time.perf_counter() - t0
        p1, w1 = time.process_time(), _worker_cpu_s(b)
        errors = [r.error for r in res + timed_res if r.error]
        if errors:
            raise RuntimeError(f"benchmark evaluation failed on {label}: {errors[0]}")
        fits = [r.fitness for r in res + timed_res]
        if m.reference is None:
            m.reference = fits
            out["episodes"] = sum(r.episodes for r in timed_res)
            out["steps"] = sum(r.steps for r in timed_res)
        m.same[label] = m.same[label] and fits == m.reference
        if not m.times[label] or wall < min(m.times[label]):
            per_worker = [b1 - a1 for a1, b1 in zip(w0, w1, strict=True)]
            m.cpu[label] = (0.0 if b.name == "serial" else p1 - p0, per_worker)
        m.times[label].append(wall)
        m.startup[label].append(max(0.0, first - wall))
        m.peak[label] = worker_peak_memory_mb(b)


def _backend_row(
    label: str,
    w: int,
    n_tasks: int,
    m: _Measured,
    serial_best: float | None,
    serial_cpu: float | None,
) -> dict[str, Any]:
    """The numbers of one backend's best round (see :func:`bench_generation`)."""
    best = min(m.times[label])
    parent, per_worker = m.cpu[label]
    row: dict[str, Any] = {
        "workers": w,
        "evals_per_s": n_tasks / best,
        "best_s": best,
        "median_s": statistics.median(m.times[label]),
        "startup_s": statistics.median(m.startup[label]),
        "cpu_s": parent + sum(per_worker),
        "worker_cpu_s": per_worker,
        "busy": sum(per_worker) / (w * best),
        "peak_mb": m.peak[label],
        "same_results": m.same[label],
    }
    if serial_best is not None and serial_cpu is not None:
        row["speedup"] = serial_best / best
        row["efficiency"] = serial_best / best / w
        row["cpu_efficiency"] = serial_cpu / row["cpu_s"]
        row["projected_efficiency"] = serial_cpu / (w * max(max(per_worker), parent))
    return row
