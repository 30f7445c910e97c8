"""The fetch fitness: each term of the weighted sum with its sign and its normalisation,
the clamped progress and approach terms, and the metrics an episode reports for it."""

from __future__ import annotations

import pytest
from evobt.bt import parse
from evobt.envs import run_episode
from evobt.envs.fetch.env import DEFAULT_WEIGHTS, FetchEnv
from evobt.envs.fetch.layout import GOAL_R
from evobt.envs.fetch.scenarios import LECTURE_TREE

#: metrics whose every term is 0 under any weights: the base each case below changes
ZERO = {
    "success": 0.0,
    "delivered": 0.0,
    "required": 2.0,
    "remaining_distance": 4.0,
    "initial_remaining_distance": 4.0,
    "grasped": 0.0,
    "closest_approach": 5.0,
    "initial_approach_distance": 5.0,
    "time": 0.0,
    "time_limit": 60.0,
    "battery_depletions": 0.0,
    "collisions": 0.0,
}

#: (metrics changed from ZERO, the weighted term they give, as a multiple of the weight)
TERMS = [
    ({"success": 1.0}, "success", 1.0),
    ({"delivered": 1.0}, "delivered", 0.5),  # 1 of the 2 required
    ({"remaining_distance": 1.0}, "progress", 0.75),  # 3 of 4 m closed
    ({"grasped": 1.0}, "grasped", 1.0),
    ({"closest_approach": 2.0}, "approach", 0.6),  # 3 of 5 m closed
    ({"time": 15.0}, "time", -0.25),  # a quarter of the time limit
    ({"battery_depletions": 3.0}, "battery_depletions", -3.0),
    ({"collisions": 2.0}, "collisions", -2.0),
]


def _weights(**w: float) -> dict[str, float]:
    """Every weight 0 but those given."""
    return {k: 0.0 for k in DEFAULT_WEIGHTS} | w


def test_zero_metrics_give_zero_fitness_under_any_weights():
    assert FetchEnv().fitness(ZERO) == 0.0
    assert FetchEnv(weights=dict.fromkeys(DEFAULT_WEIGHTS, 7.0)).fitness(ZERO) == 0.0


@pytest.mark.parametrize(("change", "weight", "factor"), TERMS, ids=[t[1] for t in TERMS])
def test_each_term_is_its_weight_times_its_normalised_metric_with_its_sign(change, weight, factor):
    metrics = ZERO | change
    assert FetchEnv(weights=_weights(**{weight: 8.0})).fitness(metrics) == pytest.approx(
        8.0 * factor
    )
    # and no other weight reads that metric
    others = _weights(**{k: 3.0 for k in DEFAULT_WEIGHTS if k != weight})
    assert FetchEnv(weights=others).fitness(metrics) == pytest.approx(0.0)


def test_the_default_weights_add_up_the_terms():
    metrics = ZERO
    for change, _weight, _factor in TERMS:
        metrics = metrics | change
    expected = sum(DEFAULT_WEIGHTS[w] * f for _c, w, f in TERMS)
    assert FetchEnv().fitness(metrics) == pytest.approx(expected)


def test_progress_and_approach_are_clamped_to_0_and_1():
    progress = FetchEnv(weights=_weights(progress=10.0))
    approach = FetchEnv(weights=_weights(approach=10.0))
    farther = ZERO | {"remaining_distance": 6.0, "closest_approach": 9.0}  # moved away
    assert progress.fitness(farther) == 0.0 and approach.fitness(farther) == 0.0
    past = ZERO | {"remaining_distance": -1.0, "closest_approach": -1.0}  # never below 0 m,
    assert progress.fitness(past) == 10.0 and approach.fitness(past) == 10.0  # yet clamped


def test_progress_under_a_metre_is_a_fraction_too():
    short = ZERO | {"remaining_distance": 0.25, "initial_remaining_distance": 0.5}
    assert FetchEnv(weights=_weights(progress=10.0)).fitness(short) == pytest.approx(5.0)


def test_the_remaining_distance_is_that_of_the_required_nearest_objects_outside_the_goal():
    env = FetchEnv(scenario="blocked")  # 2 objects, 1 required
    env.reset(seed=2)
    gx, gy = env.goal
    env.ox[0], env.oy[0] = gx + 0.5 * GOAL_R, gy  # inside the goal area, off its centre
    env.ox[1], env.oy[1] = gx, gy + GOAL_R + 1.5  # 1.5 m outside the area's edge
    assert env._remaining_distance() == 0.0
    env.ox[0] = gx + GOAL_R + 2.0
    assert env._remaining_distance() == pytest.approx(1.5)
    multi = FetchEnv(scenario="multi")  # 3 objects, all 3 required
    multi.reset(seed=2)
    gx, gy = multi.goal
    for i, d in enumerate((0.0, 1.0, 2.5)):
        multi.ox[i], multi.oy[i] = gx + GOAL_R + d, gy
    assert multi._remaining_distance() == pytest.approx(3.5)


def test_progress_with_nothing_left_to_carry_is_the_success():
    # an episode that starts with the objects at the goal: no distance to close
    start_done = ZERO | {"remaining_distance": 0.0, "initial_remaining_distance": 0.0}
    progress = FetchEnv(weights=_weights(progress=10.0))
    assert progress.fitness(start_done) == 0.0
    assert progress.fitness(start_done | {"success": 1.0}) == 10.0


def test_an_episode_reports_the_metrics_the_fitness_reads_and_its_fitness_from_them():
    env = FetchEnv()
    res = run_episode(env, parse(LECTURE_TREE), 3)
    m = res.metrics
    assert set(ZERO) <= set(m)
    assert res.fitness == env.fitness(m)
    assert m["required"] == float(env.scenario.required)
    assert m["time_limit"] == pytest.approx(env.max_steps * env.dt)
    assert m["time"] == pytest.approx(m["physics_steps"] * env.dt)
    assert m["success"] == (1.0 if m["delivered"] >= m["required"] else 0.0)
    assert m["success"] == 1.0 and m["grasped"] == 1.0  # the lecture's tree solves basic
    assert 0.0 <= m["closest_approach"] <= m["initial_approach_distance"]
    assert m["remaining_distance"] < m["initial_remaining_distance"]
