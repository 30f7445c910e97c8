"""Benchmark of the platformer: physics steps per second per core under BT control and bare
``space.step`` on the same levels, in the same run, plus the reset (rebuild) time.

    python experiments/bench_platformer.py [--quick] [--profile] [--json]
"""

from __future__ import annotations

import argparse
import cProfile
import json
import pstats
import time
from pathlib import Path

from evobt.bt import parse, size
from evobt.envs.episode import run_episode
from evobt.envs.platformer.env import PlatformerEnv
from evobt.envs.platformer.world import World

MID_TREE = """
(? (-> (? enemy_in_cell_13 enemy_in_cell_14 enemy_in_cell_8) can_shoot shoot)
   (-> on_ground (? wall_ahead obstacle_in_cell_8 obstacle_in_cell_13 pit_ahead
                    enemy_ahead) jump_right)
   (-> (not on_ground) (? obstacle_in_cell_13 obstacle_in_cell_18) jump_right)
   run_right)
"""


def bench_platformer(quick: bool = False) -> dict[str, float]:
    """Measure, side by side: episodes of a mid-size tree (steps/s and ticks/s under BT
    control, reset excluded), bare ``space.step`` on the same levels (freshly built, the
    player standing at the start), and the time to rebuild a level's world. Returns plain
    floats: ``bt_steps_per_s``, ``bare_steps_per_s``, ``overhead_ratio`` (bare / BT),
    ``reset_ms`` (World rebuild), ``env_reset_ms`` (env.reset with the level cached),
    ``episode_ms`` (mean wall time per episode), ``episodes``, ``tree_size``."""
    env = PlatformerEnv()
    tree = parse(MID_TREE, env.vocabulary())
    n_levels = 10 if quick else 40
    seeds = env.seeds("train", n_levels)
    for s in seeds:  # generate (and cache) the levels outside the timing
        env.level_for(s)

    steps = 0
    episode_time = 0.0
    for s in seeds:
        env.reset(seed=s)
        t0 = time.perf_counter()
        r = run_episode(env, tree, s)
        episode_time += time.perf_counter() - t0
        steps += int(r.metrics["physics_steps"])
    # run_episode resets inside; time that reset separately and take it out
    t0 = time.perf_counter()
    for s in seeds:
        env.reset(seed=s)
    env_reset = (time.perf_counter() - t0) / len(seeds)
    bt_time = episode_time - env_reset * len(seeds)

    bare_steps = 0
    bare_time = 0.0
    per_level = max(1, steps // len(seeds))
    for s in seeds:
        world = World(env.level_for(s), env.params, env.dt, env.steps_per_tick)
        step, dt = world.space.step, env.dt
        t0 = time.perf_counter()
        for _ in range(per_level):
            step(dt)
        bare_time += time.perf_counter() - t0
        bare_steps += per_level

    reps = 50 if quick else 200
    levels = [env.level_for(s) for s in seeds]
    t0 = time.perf_counter()
    for i in range(reps):
        World(levels[i % len(levels)], env.params, env.dt, env.steps_per_tick)
    reset = (time.perf_counter() - t0) / reps

    bt_rate = steps / bt_time
    bare_rate = bare_steps / bare_time
    return {
        "bt_steps_per_s": bt_rate,
        "bt_ticks_per_s": bt_rate / env.steps_per_tick,
        "bare_steps_per_s": bare_rate,
        "overhead_ratio": bare_rate / bt_rate,
        "reset_ms": reset * 1e3,
        "env_reset_ms": env_reset * 1e3,
        "episode_ms": episode_time / len(seeds) * 1e3,
        "episodes": float(len(seeds)),
        "physics_steps": float(steps),
        "tree_size": float(size(tree)),
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="10 levels instead of 40")
    ap.add_argument("--profile", action="store_true", help="print the top cProfile entries")
    ap.add_argument("--json", action="store_true", help="print the result as JSON")
    args = ap.parse_args()
    if args.profile:
        prof = cProfile.Profile()
        prof.enable()
        result = bench_platformer(args.quick)
        prof.disable()
        pstats.Stats(prof).sort_stats("tottime").print_stats(15)
    else:
        result = bench_platformer(args.quick)
    if args.json:
        print(json.dumps(result, indent=2))
    else:
        print(
            f"{Path(__file__).name}: mid-size tree of {result['tree_size']:.0f} nodes, "
            f"{result['episodes']:.0f} levels, {result['physics_steps']:.0f} physics steps"
        )
        print(
            f"  under BT control: {result['bt_steps_per_s']:10.0f} physics steps/s "
            f"({result['bt_ticks_per_s']:.0f} ticks/s)"
        )
        print(f"  bare space.step:  {result['bare_steps_per_s']:10.0f} physics steps/s")
        print(f"  overhead ratio (bare / BT): {result['overhead_ratio']:.2f}")
        print(
            f"  reset (rebuild the world): {result['reset_ms']:.3f} ms; "
            f"env.reset: {result['env_reset_ms']:.3f} ms"
        )
        print(f"  mean episode wall time: {result['episode_ms']:.1f} ms")


if __name__ == "__main__":
    main()
