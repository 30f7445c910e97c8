import numpy as np
import pytest
from evobt.bt import parse
from evobt.bt.draw import STATUS_FILL
from evobt.bt.status import Status
from evobt.envs import make
from evobt.evo.analysis.replay import frame_count, frame_ticks, replay
from evobt.evo.cli import main
from PIL import Image

from .helpers import run_toy

FETCH_TREE = (
    "(? object_at_goal (-> (? object_in_gripper (-> (? robot_near_object move_to_object) "
    "grasp_object)) (? near_goal move_to_goal) place_object_at_goal))"
)


def gif_frames(path):
    with Image.open(path) as im:
        return im.n_frames


@pytest.mark.parametrize(
    ("ticks", "every", "expected"),
    [
        (10, 3, [1, 4, 7, 10]),
        (11, 3, [1, 4, 7, 10, 11]),
        (1, 5, [1]),
        (4, 1, [1, 2, 3, 4]),
        (0, 2, []),
    ],
)
def test_frame_ticks_are_every_kth_tick_plus_the_last(ticks, every, expected):
    assert frame_ticks(ticks, every) == expected
    assert frame_count(ticks, every) == len(expected)


def test_frame_ticks_reject_a_zero_step():
    with pytest.raises(ValueError, match="every"):
        frame_ticks(5, 0)


def test_gif_has_the_predicted_number_of_frames_for_a_run_folder(tmp_path, capsys):
    run = run_toy(tmp_path, generations=1, population__size=8)
    out = tmp_path / "r.gif"
    assert main(["replay", str(run), "-o", str(out), "--every", "7", "--level", "1"]) == 0
    err = capsys.readouterr().err
    ticks = int(err.split(" ticks")[0].rsplit(" ", 1)[1])
    assert gif_frames(out) == frame_count(ticks, 7)
    # the default file name is in the run folder
    assert main(["replay", str(run), "--every", "50"]) == 0
    assert gif_frames(run / "replay.gif") == frame_count(ticks, 50)


def test_fetch_replay_colours_the_tree_and_is_deterministic(tmp_path):
    env = make("fetch")
    tree = parse(FETCH_TREE, env.vocabulary())
    seed = env.seeds("test", 1)[0]
    frames = []
    a = replay(tree, env, seed, tmp_path / "a.gif", every=25, on_frame=frames.append)
    assert a.ticks > 25
    assert a.frames == frame_count(a.ticks, 25) == gif_frames(tmp_path / "a.gif")
    assert len(frames) == a.frames
    pixels = {tuple(p) for p in np.asarray(frames[0]).reshape(-1, 3)[::7]}
    assert STATUS_FILL[Status.RUNNING] in pixels or STATUS_FILL[Status.SUCCESS] in pixels
    assert STATUS_FILL[Status.FAILURE] in pixels  # object_at_goal fails on the first tick
    b = replay(tree, make("fetch"), seed, tmp_path / "b.gif", every=25)
    assert (b.ticks, b.fitness) == (a.ticks, a.fitness)
    assert (tmp_path / "a.gif").read_bytes() == (tmp_path / "b.gif").read_bytes()


def test_platformer_replay_of_a_tree_file(tmp_path):
    tree = tmp_path / "t.bt"
    tree.write_text("(? (-> on_ground obstacle_in_cell_8 jump_right) move_right)\n")
    out = tmp_path / "p.gif"
    args = ["replay", str(tree), "--env", "platformer", "--env-opt", "level_length=30"]
    assert main([*args, "--seed", "3", "--every", "40", "-o", str(out)]) == 0
    with Image.open(out) as im:
        assert im.n_frames >= 2
        assert im.size[0] > 480


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["(-> a b)"], "give the environment of the tree with --env"),
        (["(-> nope)", "--env", "fetch"], "nope"),
        (["(-> a b)", "--env", "fetchh"], "did you mean 'fetch'"),
    ],
)
def test_bad_replay_targets_give_clear_errors(args, message, capsys):
    assert main(["replay", *args]) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err


def test_bad_run_folders_for_replay(tmp_path, capsys):
    run = run_toy(tmp_path, generations=1, population__size=8)
    assert main(["replay", str(run), "--env", "fetch"]) == 2
    assert "its config.toml sets the environment" in capsys.readouterr().err
    (run / "best.bt").unlink()
    assert main(["replay", str(run)]) == 2
    assert "no best.bt" in capsys.readouterr().err
    assert main(["replay", str(tmp_path)]) == 2
    assert "It holds run folders" in capsys.readouterr().err


def test_show_without_a_display_is_a_clear_error(tmp_path, monkeypatch, capsys):
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    assert main(["replay", "(-> move_to_goal)", "--env", "fetch", "--show"]) == 2
    assert "--show needs a display" in capsys.readouterr().err


def test_replay_refuses_a_non_gif_output(tmp_path, capsys):
    out = tmp_path / "r.mp4"
    assert main(["replay", "(-> move_to_goal)", "--env", "fetch", "-o", str(out)]) == 2
    assert "use a .gif file name" in capsys.readouterr().err


def test_a_wide_tree_goes_below_the_world_and_stays_legible():
    from evobt.evo.analysis.replay import FrameComposer

    env = make("platformer")
    leaves = " ".join(f"obstacle_in_cell_{i}" for i in range(24))
    wide = parse(f"(? (-> {leaves}) move_right)", env.vocabulary())
    c = FrameComposer(wide, env)
    assert c.stacked and c.painter.drawing.scale >= 0.6
    small = FrameComposer(parse("(? on_ground move_right)", env.vocabulary()), env)
    assert not small.stacked
    frame = small.compose(np.zeros((270, 480, 3), np.uint8), [], "header")
    assert frame.size == small.size


# -- the world legend and the end status (issue 18) ---------------------------------------------


@pytest.mark.parametrize(
    ("env_name", "options", "tree", "status"),
    [
        ("fetch", {}, FETCH_TREE, "goal reached at t=5.9 s (1/1 delivered)"),
        ("fetch", {"scenario": "battery"}, FETCH_TREE, "battery empty at t=3.9 s"),
        ("fetch", {}, "(-> at_charger)", "timeout: time limit of 25 s reached"),
        ("platformer", {}, "idle", "stalled at t=3.0 s: no progress for 3 s"),
        ("platformer", {"time_limit": 2.0}, "move_right", "timeout: time limit of 2 s reached"),
        (
            "platformer",
            {"level_length": 30},
            "(? (-> on_ground obstacle_in_cell_8 jump_right) move_right)",
            "player died at t=1.7 s",
        ),
    ],
)
def test_the_replay_states_how_the_episode_ended(env_name, options, tree, status):
    env = make(env_name, **options)
    r = replay(parse(tree, env.vocabulary()), env, env.seeds("test", 1)[0], None, every=50)
    assert r.status.startswith(status)


def test_end_status_of_a_platformer_episode_at_the_flag_and_of_an_unknown_env():
    from evobt.evo.analysis.replay import end_status

    env = make("platformer")
    won = {"completed": 1.0, "deaths": 0.0, "sim_time": 20.52}
    assert end_status(env, won) == "flag reached at t=20.5 s"
    assert end_status(env, {"score": 1.0}) == "episode over"


def _dark_share(img, box) -> float:
    """The share of near-black pixels of ``img`` (RGB) in ``box`` (x0, y0, x1, y1)."""
    a = np.asarray(img.convert("RGB").crop(box)).reshape(-1, 3)
    return float((a.max(axis=1) < 40).mean())


def test_only_the_final_frame_shows_the_end_status_under_the_world(tmp_path):
    from evobt.evo.analysis.replay import FrameComposer

    env = make("fetch")
    tree = parse(FETCH_TREE, env.vocabulary())
    frames = []
    r = replay(tree, env, env.seeds("test", 1)[0], None, every=20, on_frame=frames.append)
    assert r.frames == len(frames) >= 3
    c = FrameComposer(tree, env)
    (x, y), (ww, wh) = c.world_at, c.world_size
    banner = (x, y + wh + 2, x + ww, y + wh + 26)
    assert _dark_share(frames[-1], banner) > 0.5  # the dark band with the status in white
    assert all(_dark_share(f, banner) == 0.0 for f in frames[:-1])


def test_the_fetch_legend_names_every_colour_the_frame_uses_and_is_drawn():
    from evobt.envs.fetch import render
    from evobt.evo.analysis.replay import FrameComposer, world_legend

    env = make("fetch")
    assert world_legend(env) == render.LEGEND
    labels = " ".join(label for label, _c, _s in render.LEGEND)
    for thing in (
        "robot",
        "object",
        "held",
        "goal",
        "charger",
        "safe area",
        "obstacles",
        "battery",
    ):
        assert thing in labels
    env.reset(seed=env.seeds("test", 1)[0])
    world = {tuple(p) for p in env.render().reshape(-1, 3)}
    # what a first frame shows: everything but a held or spare object
    shown = {c for label, c, _s in render.LEGEND if label not in ("held object", "spare object")}
    assert shown <= world
    c = FrameComposer(parse(FETCH_TREE, env.vocabulary()), env)
    (x, y), (ww, wh) = c.world_at, c.world_size
    key = np.asarray(c.background.crop((x, y + wh, x + ww, c.size[1]))).reshape(-1, 3)
    key_colours = {tuple(p) for p in key}
    assert {colour for _l, colour, _s in render.LEGEND} <= key_colours


def test_the_platformer_has_a_legend_and_an_env_without_one_gets_none():
    from evobt.envs.platformer import render
    from evobt.evo.analysis.replay import world_legend

    from .toy_env import ToyEnv

    assert world_legend(make("platformer")) == render.LEGEND
    assert "player" in render.LEGEND[0][0]
    assert world_legend(ToyEnv()) == ()


def test_replay_frame_sizes_and_the_frames_memory_are_bounded(tmp_path, capsys, monkeypatch):
    import evobt.evo.analysis.replay as replay_mod

    out = str(tmp_path / "r.gif")
    with pytest.raises(SystemExit):  # argparse: exit 2 with the flag's message
        main(["replay", "(-> move_to_goal)", "--env", "fetch", "-o", out, "--width", "100000"])
    assert "--width: must be in 16..4096, got 100000" in capsys.readouterr().err
    monkeypatch.setattr(replay_mod, "MAX_REPLAY_PIXELS", 3 * 480 * 270)
    args = ["replay", "(-> move_to_goal)", "--env", "fetch", "-o", out]
    assert main(args) == 2
    err = capsys.readouterr().err
    assert "Mpx of memory" in err and "--every, now 1" in err and "Traceback" not in err
    assert not (tmp_path / "r.gif").exists()


def test_a_live_view_without_a_gif_keeps_only_the_last_frame():
    import gc
    import weakref

    import evobt.evo.analysis.replay as replay_mod
    from evobt.bt import parse
    from evobt.envs.fetch.env import FetchEnv

    env = FetchEnv()
    seen, alive = [], []

    def show(frame):
        seen.append(weakref.ref(frame))
        gc.collect()
        alive.append(sum(r() is not None for r in seen))

    tree = parse("(-> move_to_object)", env.vocabulary())
    result = replay_mod.replay(tree, env, 0, None, on_frame=show)
    assert result.path is None and result.frames == len(seen) > 3
    assert max(alive) <= 2  # the frame shown and the one kept before it, not every frame
