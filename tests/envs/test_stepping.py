"""The worlds step pymunk through Chipmunk's C step (evobt.envs.stepping.Stepper): the same
episodes as pymunk's Space.step, bit for bit, and the bookkeeping Space.step does around
the C call is either done (new bodies checked, removed shapes released) or refused."""

from __future__ import annotations

import pymunk
import pytest
from evobt.bt import parse
from evobt.envs import stepping
from evobt.envs.episode import run_episode
from evobt.envs.fetch.env import FetchEnv
from evobt.envs.fetch.scenarios import LECTURE_TREE
from evobt.envs.platformer.env import PlatformerEnv
from evobt.envs.stepping import Stepper
from evobt.evo.bench.physics import PLATFORMER_MID_TREE


def _bodies(env, _runner, out: list) -> None:
    """Every body's position and velocity after a tick's physics."""
    space = env.physics_stepper().space
    out.append(tuple((*b.position, *b.velocity) for b in space.bodies))


def _episodes() -> list:
    """Metrics and the bodies' states after every tick, of episodes in both envs."""
    out: list = []
    for difficulty in (2, 6):  # 6: more and faster enemies, stomps and fireball kills
        env = PlatformerEnv(difficulty=difficulty)
        tree = parse(PLATFORMER_MID_TREE, env.vocabulary())
        for s in (0, 1, 5, 9):
            r = run_episode(env, tree, s, on_tick=lambda e, r: _bodies(e, r, out))
            out.append(r.metrics)
    for scenario in ("basic", "disturbances", "multi"):  # grasps add and remove joints
        env = FetchEnv(scenario=scenario)
        tree = parse(LECTURE_TREE, env.vocabulary())
        for s in (0, 3):
            r = run_episode(env, tree, s, on_tick=lambda e, r: _bodies(e, r, out))
            out.append(r.metrics)
    return out


def test_episodes_are_the_same_as_through_pymunks_space_step(monkeypatch):
    assert stepping._C_STEP is not None
    fast = _episodes()
    metrics = [m for m in fast if isinstance(m, dict)]
    assert sum(m.get("kills", 0.0) for m in metrics) > 0  # the enemy paths ran
    assert len(fast) > 10 * len(metrics)
    monkeypatch.setattr(stepping, "_C_STEP", None)
    assert Stepper(pymunk.Space(), 0.1)._raw is False
    assert _episodes() == fast


def _ball_on_floor() -> tuple[pymunk.Space, pymunk.Body, pymunk.Shape]:
    space = pymunk.Space()
    space.gravity = (0.0, -10.0)
    floor = pymunk.Segment(space.static_body, (-10.0, 0.0), (10.0, 0.0), 0.1)
    body = pymunk.Body(1.0, 1.0)
    body.position = (0.0, 0.6)
    ball = pymunk.Circle(body, 0.5)
    ball.collision_type = 7
    space.add(floor, body, ball)
    return space, body, ball


def test_a_callback_that_removes_a_body_during_the_steps_is_refused_not_run_late():
    space, body, ball = _ball_on_floor()

    def remove(arbiter, space, data):
        space.remove(body, ball)  # queued: the space is locked during the steps

    space.on_collision(7, None, begin=remove)
    with pytest.raises(RuntimeError, match="added or removed an object"):
        Stepper(space, 1 / 60).run(30)


def test_a_dynamic_body_without_mass_is_refused_naming_it():
    space = pymunk.Space()
    body = pymunk.Body()  # dynamic, mass and moment 0 until a shape gives them
    space.add(body)
    with pytest.raises(ValueError, match=r"mass 0\.0 and moment 0\.0"):
        Stepper(space, 1 / 60).run(1)


def test_new_bodies_are_checked_once_and_removed_shapes_released_after_the_steps():
    space, body, ball = _ball_on_floor()
    stepper = Stepper(space, 1 / 60)
    assert space._bodies_to_check
    stepper.run(1)
    assert not space._bodies_to_check
    space.remove(ball)
    assert ball in space._removed_shapes
    stepper.run(2)
    assert not space._removed_shapes
    assert not space._locked


@pytest.mark.parametrize("make", [PlatformerEnv, FetchEnv])
def test_the_bench_times_every_physics_step_of_an_episode(make):
    from evobt.evo.bench.physics import episode_physics_seconds

    env = make()
    text = PLATFORMER_MID_TREE if make is PlatformerEnv else LECTURE_TREE
    tree = parse(text, env.vocabulary())
    seed = env.seeds("train", 1)[0]
    seconds, steps = episode_physics_seconds(env, tree, seed)
    assert steps == run_episode(env, tree, seed).metrics["physics_steps"] > 0
    assert seconds > 0.0
