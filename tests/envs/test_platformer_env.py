"""PlatformerEnv as a BTEnv: options, episodes, determinism, early stop, gym face, frames."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from evobt.bt import parse
from evobt.bt.status import Status
from evobt.envs import make, run_episode
from evobt.envs.platformer.env import DEFAULT_WEIGHTS, PlatformerEnv

EXAMPLE = Path(__file__).resolve().parents[2] / "experiments" / "platformer_example.bt"
TREE = """(? (-> (? enemy_in_cell_13 enemy_in_cell_14) shoot)
   (-> (? wall_ahead pit_ahead enemy_ahead) jump_right)
   run_right)"""


def test_registry_builds_the_platformer_with_options():
    env = make("platformer", difficulty=4, level_length=60)
    assert isinstance(env, PlatformerEnv) and env.level_for(5).width == 60


@pytest.mark.parametrize(
    ("options", "message"),
    [
        ({"difficulty": 11}, "difficulty=11"),
        ({"difficulty": "hard"}, "difficulty='hard'"),
        ({"level_length": 5}, "level_length=5"),
        ({"field": 4}, "field=4"),
        ({"time_limit": -1}, "time_limit=-1"),
        ({"weights": {"coins": 1}}, "coins"),
        ({"weights": {"win": "x"}}, "weights.win"),
        ({"speed": 3}, "unknown platformer option"),
        ({"level": "...."}, "option level"),
    ],
)
def test_bad_options_raise_naming_the_option(options, message):
    with pytest.raises(ValueError, match=message):
        PlatformerEnv(**options)


def test_vocabulary_has_the_field_the_extras_and_the_actions():
    v = PlatformerEnv().vocabulary()
    assert len(v.conditions) == 2 * 25 + 8
    for name in (
        "on_ground",
        "can_jump",
        "can_shoot",
        "pit_ahead",
        "enemy_ahead",
        "wall_ahead",
        "obstacle_in_cell_24",
        "enemy_in_cell_0",
    ):
        assert name in v.conditions
    assert set(v.actions) == {
        "move_right",
        "move_left",
        "run_right",
        "jump",
        "jump_right",
        "shoot",
        "idle",
    }


def test_train_and_test_seeds_are_disjoint():
    env = PlatformerEnv()
    train, test = env.seeds("train", 1000), env.seeds("test", 1000)
    assert len(set(train)) == 1000 and not set(train) & set(test)
    with pytest.raises(ValueError, match="split"):
        env.seeds("valid", 3)


def test_same_tree_and_seed_give_identical_metrics_in_one_process():
    env = PlatformerEnv(difficulty=4)
    tree = parse(TREE, env.vocabulary())
    a = [run_episode(env, tree, s).metrics for s in range(1, 8)]
    other = PlatformerEnv(difficulty=4)
    run_episode(other, tree, 9)  # a different history before
    b = [run_episode(other, tree, s).metrics for s in range(1, 8)]
    assert a == b
    assert any(m["kills"] > 0 for m in a) and any(m["physics_steps"] > 200 for m in a)


def test_same_tree_and_seed_give_identical_metrics_across_processes():
    code = f"""
import json
from evobt.bt import parse
from evobt.envs import run_episode
from evobt.envs.platformer.env import PlatformerEnv
env = PlatformerEnv(difficulty=4)
tree = parse({TREE!r}, env.vocabulary())
print(json.dumps([run_episode(env, tree, s).metrics for s in (3, 1, 2)]))
"""
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True, timeout=60
    )
    theirs = json.loads(out.stdout)
    env = PlatformerEnv(difficulty=4)
    tree = parse(TREE, env.vocabulary())
    ours = [run_episode(env, tree, s).metrics for s in (3, 1, 2)]
    # json round-trips floats exactly (repr), so equality here is bit equality
    assert ours == theirs


def test_an_idle_player_is_stopped_after_the_stall_time():
    env = PlatformerEnv(
        stall_time=2.0,
        level="""
    ..............................
    ..M..........................F
    ##############################
    """,
    )
    r = run_episode(env, parse("idle"), 0)
    assert r.metrics["completed"] == 0.0 and r.metrics["deaths"] == 0.0
    assert 2.0 <= r.metrics["sim_time"] < 2.0 + 2 * env.steps_per_tick / env.physics_hz


def test_slow_progress_is_not_a_stall_but_the_time_limit_ends_it():
    env = PlatformerEnv(
        stall_time=2.0,
        time_limit=4.0,
        level="""
    ..........................................................................
    ..M......................................................................F
    ##########################################################################
    """,
    )
    r = run_episode(env, parse("move_right"), 0)
    assert r.metrics["completed"] == 0.0 and r.metrics["distance"] > 15
    assert r.metrics["sim_time"] == pytest.approx(4.0, abs=0.07)


def test_reaching_the_flag_wins_with_time_left():
    env = PlatformerEnv(
        level="""
    ............
    ..M......F..
    ############
    """
    )
    r = run_episode(env, parse("run_right"), 0)
    m = r.metrics
    assert m["completed"] == 1.0 and m["distance"] == pytest.approx(9 - 2.5)
    assert 38.0 < m["time_left"] < 40.0
    assert r.fitness == pytest.approx(16 * m["distance"] + 1024 + 8 * m["time_left"])


def test_weights_change_the_fitness():
    env = PlatformerEnv(weights={"win": 0.0, "distance": 1.0, "death": -100.0})
    m = dict.fromkeys(("distance", "completed", "time_left", "kills", "deaths"), 1.0)
    assert env.fitness(m) == pytest.approx(1.0 + 0 + 8.0 + 42.0 - 100.0)
    assert set(DEFAULT_WEIGHTS) == {"distance", "win", "time_left", "kills", "death"}


def test_action_statuses():
    env = PlatformerEnv(
        level="""
    ........
    ..M....F
    ########
    """
    )
    env.reset(seed=0)
    leaves = env.leaves()
    assert leaves["move_right"]() is Status.RUNNING
    assert leaves["run_right"]() is Status.RUNNING
    assert leaves["move_left"]() is Status.RUNNING
    assert leaves["idle"]() is Status.SUCCESS
    assert leaves["shoot"]() is Status.SUCCESS
    assert leaves["jump"]() is Status.SUCCESS
    env.advance()  # the jump takes off, the fireball flies
    assert leaves["shoot"]() is Status.FAILURE  # cooldown
    assert leaves["jump"]() is Status.FAILURE  # in the air
    assert leaves["jump_right"]() is Status.RUNNING  # in the air: keeps steering right


def test_gym_reset_and_step():
    env = PlatformerEnv()
    obs, info = env.reset(seed=5)
    assert obs.shape == (2 * 25 + 4,) and obs.dtype == np.float32 and info["seed"] == 5
    total = 0.0
    for _ in range(20):
        obs, reward, terminated, truncated, info = env.step("run_right")
        total += reward
    assert total == pytest.approx(env.fitness(env.metrics()))
    _, _, _, _, _ = env.step(0)
    with pytest.raises(ValueError, match="action"):
        env.step("fly")


def test_render_gives_a_frame_following_the_player():
    env = PlatformerEnv()
    env.reset(seed=1)
    first = env.render(160, 90)
    for _ in range(30):
        env.step("run_right")
    later = env.render(160, 90)
    assert first.shape == (90, 160, 3) and first.dtype == np.uint8
    assert not np.array_equal(first, later)


def test_the_example_tree_parses_and_completes_a_training_level():
    env = PlatformerEnv()
    tree = parse(EXAMPLE.read_text(), env.vocabulary(), source=str(EXAMPLE))
    results = [run_episode(env, tree, s) for s in env.seeds("train", 5)]
    assert max(r.metrics["completed"] for r in results) == 1.0


def test_a_greedy_runs_levels_are_generated_once_each(monkeypatch):
    # train levels of 6 climbs, 50 held-out and 200 validation levels, played in turn again
    # and again: a cache of 256 levels generated most of them anew on every pass
    from evobt.envs.platformer import env as platformer_env

    made = []
    real = platformer_env.generate_level

    def counting(seed, *args):
        made.append(seed)
        return real(seed, *args)

    monkeypatch.setattr(platformer_env, "generate_level", counting)
    env = PlatformerEnv(level_length=30)
    seeds = env.seeds("train", 120) + env.seeds("test", 50) + env.seeds("validation", 200)
    for _ in range(2):
        for s in seeds:
            env.reset(seed=s)
    assert sorted(made) == sorted({0, *seeds})


def test_the_players_speed_is_read_bit_identical_to_pymunks_velocity():
    env = PlatformerEnv()
    env.reset(seed=4)
    w = env.world
    for move in (3.0, 3.0, 9.0, -2.0, 0.0):
        w.tick(move, True, False)
        assert w.velocity_x() == w.player.velocity.x
