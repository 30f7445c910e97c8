"""experiments/platformer_prediction_check.py: the replay a prediction is checked against."""

from evobt.envs.platformer.env import PlatformerEnv

from .scripts import load_script

FLAT = "." * 40 + "\n" + "M" + "." * 38 + "F\n" + "#" * 40 + "\n"


def test_the_replayed_jump_lands_and_walks_on_without_jumping_again():
    mod = load_script("platformer_prediction_check")
    env = PlatformerEnv(level=FLAT, predictive=True)
    probe = PlatformerEnv(level=FLAT, predictive=True)
    env.reset(seed=0)
    x0 = env.world.px
    assert mod.jump_survives(probe, env.snapshot()) is True
    w = probe.world
    # 5 periods after the landing it is still on the ground, walking right: holding
    # jump_right there would have taken off again
    assert w.on_ground and w.px > x0 + 4 and not w.dead
