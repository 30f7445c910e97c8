"""Same tree + seed -> bit-identical fetch metrics, in this process and in spawned ones."""

from __future__ import annotations

import multiprocessing as mp

from evobt.bt import parse
from evobt.envs import run_episode
from evobt.envs.fetch.env import FetchEnv
from evobt.envs.fetch.scenarios import BATTERY_GUARDED_TREE, LECTURE_TREE

CASES = [
    ("basic", LECTURE_TREE, 1_000_001),
    ("disturbances", LECTURE_TREE, 3),
    ("battery", BATTERY_GUARDED_TREE, 5),
    ("multi", "(? object_at_goal (-> move_to_object grasp_object move_to_goal))", 2),
]


def episode_metrics(case: tuple[str, str, int]) -> dict[str, float]:
    scen, text, seed = case
    env = FetchEnv(scenario=scen)
    return run_episode(env, parse(text, env.vocabulary()), seed).metrics


def test_metrics_are_bit_identical_across_spawned_processes():
    here = [episode_metrics(c) for c in CASES]
    ctx = mp.get_context("spawn")
    with ctx.Pool(2) as pool:
        there = pool.map(episode_metrics, CASES)
    assert [repr(m) for m in there] == [repr(m) for m in here]
    assert here[0]["success"] == 1.0
