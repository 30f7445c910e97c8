"""Benchmarks behind ``evobt bench``, one module per job: the BT runner (:mod:`.runner`), the
environments against their bare physics (:mod:`.physics`), one generation on every backend
(:mod:`.generation`), the fitness cache (:mod:`.cache`), the cost model of an episode
(:mod:`.cost`), a profile (:mod:`.profile`), the whole report (:mod:`.report`) and its tables
(:mod:`.format`).

Every function returns plain numbers (dicts of floats, ints, strings and bools) so the CLI can
print them as tables or JSON. Numbers are wall-clock times on a shared machine: compare the
ratios measured side by side in one run, never absolute numbers across runs. Sizes are set by
``quick`` (short runs, for a smoke check) or by explicit arguments (tiny, for tests).
Application layer: imports the engine, never the reverse.
"""

from evobt.evo.bench.cache import bench_cache
from evobt.evo.bench.cost import (
    FETCH_WANDER_TREE,
    cost_breakdown,
    episode_cost,
    episode_length_scaling,
    tree_size_scaling,
)
from evobt.evo.bench.format import format_report
from evobt.evo.bench.generation import (
    GREEDY_BEAM_TREES,
    bench_generation,
    copy_cfg,
    generation_tasks,
    greedy_screen_tasks,
    independent_passes,
    platformer_config,
    worker_peak_memory_mb,
)
from evobt.evo.bench.physics import (
    PLATFORMER_MID_TREE,
    bench_fetch,
    bench_platformer,
    episode_physics_seconds,
    fetch_scenario_table,
    fetch_tree_text,
)
from evobt.evo.bench.profile import profile_evaluations
from evobt.evo.bench.report import QUICKSTART, run_report, targets
from evobt.evo.bench.runner import (
    ACTIONS,
    CONDITIONS,
    bench_runner,
    format_runner_table,
    make_leaves,
    random_tree,
)

__all__ = [
    "ACTIONS",
    "CONDITIONS",
    "FETCH_WANDER_TREE",
    "GREEDY_BEAM_TREES",
    "PLATFORMER_MID_TREE",
    "QUICKSTART",
    "bench_cache",
    "bench_fetch",
    "bench_generation",
    "bench_platformer",
    "bench_runner",
    "copy_cfg",
    "cost_breakdown",
    "episode_cost",
    "episode_length_scaling",
    "episode_physics_seconds",
    "fetch_scenario_table",
    "fetch_tree_text",
    "format_report",
    "format_runner_table",
    "generation_tasks",
    "greedy_screen_tasks",
    "independent_passes",
    "make_leaves",
    "platformer_config",
    "profile_evaluations",
    "random_tree",
    "run_report",
    "targets",
    "tree_size_scaling",
    "worker_peak_memory_mb",
]
