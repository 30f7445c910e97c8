"""The platformer's metrics and leaves: contracts that mutation testing found unpinned (issue 17,
docs/testing.md)."""

from __future__ import annotations

import pytest
from evobt.bt import parse
from evobt.envs import run_episode
from evobt.envs.platformer.env import PlatformerEnv

SHORT = """
    ............
    ..M......F..
    ############
    """


def test_time_left_is_the_time_remaining_at_the_flag_even_when_under_a_second():
    took = run_episode(PlatformerEnv(level=SHORT), parse("run_right"), 0).metrics["sim_time"]
    env = PlatformerEnv(level=SHORT, time_limit=took + 0.25)
    r = run_episode(env, parse("run_right"), 0)
    assert r.metrics["completed"] == 1.0
    assert r.metrics["time_left"] == pytest.approx(0.25)
    assert r.fitness == pytest.approx(16 * r.metrics["distance"] + 1024 + 8 * 0.25)


@pytest.mark.parametrize("predictive", [False, True])
def test_the_leaves_are_exactly_the_vocabularys_names(predictive):
    env = PlatformerEnv(predictive=predictive)
    assert sorted(env.leaves()) == sorted(env.vocabulary().names)
