"""Environments under BT control against their bare physics: steps per second, on any
:class:`~evobt.envs.base.BTEnv` that offers its physics (:meth:`BTEnv.physics_stepper`,
:meth:`BTEnv.bare_physics`)."""

from __future__ import annotations

import time

from evobt.bt import Node, parse, size
from evobt.envs.base import BTEnv
from evobt.envs.episode import run_episode

PLATFORMER_MID_TREE = """
(? (-> (? enemy_in_cell_13 enemy_in_cell_14 enemy_in_cell_8) can_shoot shoot)
   (-> on_ground (? wall_ahead obstacle_in_cell_8 obstacle_in_cell_13 pit_ahead
                    enemy_ahead) jump_right)
   (-> (not on_ground) (? obstacle_in_cell_13 obstacle_in_cell_18) jump_right)
   run_right)
"""


def _noop() -> None:
    pass


def _bare_physics_seconds(env: BTEnv, seed: int, steps: int) -> float:
    """Wall time of ``steps`` bare physics steps on a fresh copy of episode ``seed``'s scene
    (built outside the timing, :meth:`BTEnv.bare_physics`)."""
    run = env.bare_physics(seed)
    if run is None:
        raise ValueError(f"{type(env).__name__} offers no bare physics (BTEnv.bare_physics)")
    t0 = time.perf_counter()
    run(steps)
    return time.perf_counter() - t0


def _timer_overhead_s(n: int = 2000) -> float:
    """Seconds that timing one no-op call with perf_counter reports (the bias of the timed
    steps in :func:`episode_physics_seconds`, subtracted there): the median of ``n`` timed
    calls. A mean would take in any time slice lost to another process during the loop, and
    a few milliseconds spread over the samples, subtracted once per physics step, would make
    an episode's physics look too quick (and a minimum over repeated runs picks just that
    run)."""
    pc = time.perf_counter
    samples = []
    for _ in range(n):
        t0 = pc()
        _noop()
        samples.append(pc() - t0)
    samples.sort()
    return samples[n // 2]


def episode_physics_seconds(env: BTEnv, tree: Node, seed: int) -> tuple[float, int]:
    """Run one episode and time every physics step inside it (Chipmunk's C step on the very
    scene the tree plays: moving bodies, contacts, spawned enemies). Returns (seconds, number
    of steps); the timer's own cost is subtracted. Needs :meth:`BTEnv.physics_stepper`."""
    pc = time.perf_counter
    acc = [0.0, 0]

    def instrument(e: BTEnv) -> None:
        stepper = e.physics_stepper()
        if stepper is None:
            raise ValueError(f"{type(e).__name__} offers no physics stepper to time")
        real = stepper.c_step

        def timed(handle: object, dt: float) -> None:
            t0 = pc()
            real(handle, dt)
            acc[0] += pc() - t0
            acc[1] += 1

        stepper.c_step = timed  # this world's stepper only

    run_episode(env, tree, seed, on_reset=instrument)
    return max(0.0, acc[0] - acc[1] * _timer_overhead_s()), int(acc[1])


def bench_platformer(quick: bool = False, n_levels: int | None = None) -> dict[str, float]:
    """Platformer, side by side: episodes of a mid-size tree (steps/s and ticks/s under BT
    control, reset excluded), bare physics steps (Chipmunk's C step) on the same levels
    (freshly built, the player standing at the start), and the time to rebuild a level's
    world.

    Keys: ``bt_steps_per_s``, ``bt_ticks_per_s``, ``bare_steps_per_s``, ``overhead_ratio``
    (bare rate / BT rate), ``scene_steps_per_s`` (the C steps inside the same
    episodes, timed one by one: see :func:`episode_physics_seconds`), ``scene_overhead_ratio``
    (scene rate / BT rate), ``reset_ms`` (world rebuild, :meth:`BTEnv.bare_physics`),
    ``env_reset_ms`` (``env.reset`` with the level cached), ``episode_ms`` (mean wall time
    per episode, reset included) and ``episodes_per_s`` (its inverse: episodes per second on
    one core), ``episodes``, ``physics_steps``, ``tree_size``."""
    from evobt.envs.platformer.env import PlatformerEnv

    env = PlatformerEnv()
    tree = parse(PLATFORMER_MID_TREE, env.vocabulary())
    seeds = env.seeds("train", n_levels or (10 if quick else 40))
    for s in seeds:  # generate (and cache) the levels outside the timing
        env.reset(seed=s)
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
    t0 = time.perf_counter()
    for i in range(reps):
        env.bare_physics(seeds[i % len(seeds)])  # a fresh world of a cached level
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
        "episodes_per_s": len(seeds) / episode_time,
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
    physics (C steps only, robot driven at a constant velocity) of the same scenes and
    step counts, interleaved.

    Keys: ``episodes_per_s`` and ``steps_per_s`` under BT control (layouts cached, as in GP
    where seeds repeat), ``cold_*`` the same with layouts built, ``bare_steps_per_s``,
    ``overhead`` (BT time per step / bare time per step), ``scene_steps_per_s`` and
    ``scene_overhead`` (the same against the C steps timed inside the episodes,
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
