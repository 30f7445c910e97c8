"""The envs set shape and joint properties through pymunk's C setters when reachable (a
world has dozens of them); the plain property path builds the same worlds."""

from __future__ import annotations

from evobt.bt import parse
from evobt.envs.episode import run_episode
from evobt.envs.fetch import world as fetch_world
from evobt.envs.fetch.env import FetchEnv
from evobt.envs.fetch.scenarios import LECTURE_TREE

_SETTERS = ("_SET_FRICTION", "_SET_COLLISION_TYPE", "_SET_MAX_BIAS", "_SET_MAX_FORCE")


def _world_props(scenario: str, seed: int) -> list[tuple]:
    env = FetchEnv(scenario=scenario)
    w = fetch_world.World(env.layout(seed), env.dt)
    shapes = [(s.friction, s.collision_type, s.filter) for s in w.space.shapes]
    joints = [(type(c).__name__, c.max_bias, c.max_force) for c in w.space.constraints]
    return shapes + joints


def _metrics() -> list[dict[str, float]]:
    out = []
    for scenario in ("basic", "doomed"):
        env = FetchEnv(scenario=scenario)
        tree = parse(LECTURE_TREE, env.vocabulary())
        out += [run_episode(env, tree, s).metrics for s in (0, 4)]
    return out


def test_fetch_world_properties_are_the_same_on_the_plain_path(monkeypatch):
    assert all(getattr(fetch_world, name) is not None for name in _SETTERS)
    fast = [_world_props(sc, s) for sc in ("basic", "doomed", "multi") for s in (0, 1)]
    for name in _SETTERS:
        monkeypatch.setattr(fetch_world, name, None)
    assert [_world_props(sc, s) for sc in ("basic", "doomed", "multi") for s in (0, 1)] == fast


def test_fetch_episodes_are_the_same_on_the_plain_setter_path(monkeypatch):
    fast = _metrics()
    for name in _SETTERS:
        monkeypatch.setattr(fetch_world, name, None)
    assert _metrics() == fast
