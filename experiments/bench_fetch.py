"""Benchmark the fetch env: episodes/s and physics steps/s per core under BT control, against
bare physics (``space.step`` only) of the same scenes in the same run.

Run: ``python experiments/bench_fetch.py [--quick] [--scenario basic]``. ``bench_fetch(quick)``
returns the numbers as a dict (for ``evobt bench``).
"""

from __future__ import annotations

import argparse
import json
import time

from evobt.bt import parse
from evobt.envs.episode import run_episode
from evobt.envs.fetch.env import FetchEnv
from evobt.envs.fetch.scenarios import BATTERY_GUARDED_TREE, LECTURE_TREE, SPARE_TREE
from evobt.envs.fetch.world import World

TREES = {"battery": BATTERY_GUARDED_TREE, "blocked": SPARE_TREE}


def bench_fetch(quick: bool = False, scenario: str = "basic") -> dict[str, float | str]:
    """Time the planned (or the scenario's reference) tree on training seeds, one process.

    Returns episodes/s and steps/s under BT control (layouts cached, as in GP where seeds
    repeat), the same with cold layouts, bare ``space.step`` steps/s over the same scenes
    and step counts, and ``overhead`` = (BT time per step) / (bare time per step)."""
    env = FetchEnv(scenario=scenario)
    tree = parse(TREES.get(scenario, LECTURE_TREE), env.vocabulary())
    seeds = env.seeds("train", 10 if quick else 40)
    rounds = 2 if quick else 5

    t0 = time.perf_counter()
    first = [run_episode(env, tree, s) for s in seeds]  # builds (and caches) the layouts
    cold_s = time.perf_counter() - t0
    steps_per_episode = [int(r.metrics["physics_steps"]) for r in first]
    total_steps = sum(steps_per_episode)

    bt_s = bare_s = 0.0
    for _ in range(rounds):  # interleaved, so machine noise hits both alike
        t0 = time.perf_counter()
        for s in seeds:
            run_episode(env, tree, s)
        bt_s += time.perf_counter() - t0
        worlds = [World(env.layout(s), env.dt) for s in seeds]
        t0 = time.perf_counter()
        for w, n in zip(worlds, steps_per_episode, strict=True):
            w.drive(0.8, 0.3)
            w.step(n)
        bare_s += time.perf_counter() - t0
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
    }


def scenario_table(n_seeds: int = 50) -> list[dict[str, float | str]]:
    """Planned tree (backward chaining from the env's models) and the reference fixes, per
    scenario, on ``n_seeds`` held-out seeds: success rate, mean fitness, mean ticks."""
    from evobt.bt import to_text
    from evobt.bt.planning import backward_chain
    from evobt.envs.fetch.scenarios import SCENARIOS

    rows: list[dict[str, float | str]] = []
    for name in SCENARIOS:
        env = FetchEnv(scenario=name)
        planned = backward_chain(env.goals(), env.action_models(), conditions=env.vocabulary())
        trees = {"planned": planned}
        if name in TREES:
            trees["reference fix"] = parse(TREES[name], env.vocabulary())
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


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--scenario", default="basic")
    ap.add_argument("--table", action="store_true", help="score the planned tree per scenario")
    args = ap.parse_args()
    if args.table:
        for row in scenario_table():
            print(
                f"| {row['scenario']} | {row['tree']} | {row['success_rate']:.2f} | "
                f"{row['mean_fitness']:.1f} | {row['mean_ticks']:.0f} | "
                f"{row['mean_depletions']:.2f} |"
            )
        return
    print(json.dumps(bench_fetch(args.quick, args.scenario), indent=2))


if __name__ == "__main__":
    main()
