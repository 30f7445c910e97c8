"""evobt analyze: regions of attraction over an environment's initial-state axes."""

from __future__ import annotations

import json
import math

import pytest
from evobt.bt import parse
from evobt.envs.fetch.env import FetchEnv
from evobt.envs.fetch.scenarios import BATTERY_GUARDED_TREE, LECTURE_TREE
from evobt.evo.analysis.portrait import draw_region, region
from evobt.evo.cli import main


def test_fetch_axes_set_the_start():
    env = FetchEnv(scenario="battery")
    env.reset(seed=1_000_000)
    axes = env.state_axes()
    assert list(axes) == ["charger_distance", "battery", "x", "y"]
    axes["charger_distance"].set(1.25)
    assert math.isclose(axes["charger_distance"].get(), 1.25, abs_tol=1e-9)
    axes["battery"].set(40.0)
    assert env.battery == 40.0
    with pytest.raises(ValueError, match="cannot start"):
        axes["x"].set(0.05)  # inside the outer wall's inflation


def test_the_guard_enlarges_the_region_from_which_the_battery_task_succeeds():
    env = FetchEnv(scenario="battery")
    seed = env.seeds("test", 1)[0]
    axes = ("charger_distance", "battery")
    planned = region(env, parse(LECTURE_TREE, env.vocabulary()), seed, axes, grid=4)
    guarded = region(env, parse(BATTERY_GUARDED_TREE, env.vocabulary()), seed, axes, grid=4)
    assert planned["started"] == guarded["started"] == 16
    assert guarded["reached_goal"] > planned["reached_goal"]
    low = [p for p in planned["points"] if p["start"][1] < 25]
    assert all(p["outcome"] == "battery empty" for p in low)
    for p in guarded["points"]:
        assert p["trajectory"][0] == pytest.approx(p["start"], abs=1e-3)
        assert len(p["trajectory"]) == p["ticks"] + 1


def test_cli_json_png_and_errors(tmp_path, capsys):
    args = [LECTURE_TREE, "--env", "fetch", "--scenario", "battery", "--grid", "2"]
    assert main(["analyze", *args, "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert [a["name"] for a in out["axes"]] == ["charger_distance", "battery"]
    assert {p["outcome"] for p in out["points"]} <= {"goal", "battery empty", "timeout"}
    png = tmp_path / "r.png"
    assert main(["analyze", *args, "--axes", "x,y", "-o", str(png)]) == 0
    assert png.read_bytes()[:4] == b"\x89PNG"
    assert main(["analyze", *args, "--axes", "x,z"]) == 2
    assert "expected two of the axes fetch offers" in capsys.readouterr().err
    assert main(["analyze", "move", "--env", "toy_env:ToyEnv"]) == 2
    assert "offers no initial-state axes" in capsys.readouterr().err


def test_draw_marks_starts_that_cannot_be_placed(tmp_path):
    env = FetchEnv()
    res = region(env, parse(LECTURE_TREE, env.vocabulary()), 0, ("x", "y"), grid=5)
    assert any(p["outcome"] == "no start" for p in res["points"])
    assert draw_region(res, tmp_path / "m.png").exists()


@pytest.mark.parametrize(
    ("more", "message"),
    [
        (["-o", "region"], "region: the region is drawn as a PNG; use a .png file name"),
        (["-o", "a.txt"], "a.txt: the region is drawn as a PNG"),
        (["--axes", "battery,battery"], "--axes battery,battery: name two different axes"),
    ],
)
def test_analyze_refuses_an_output_it_would_not_write_and_one_axis_twice(capsys, more, message):
    from evobt.evo.cli import main

    assert main(["analyze", "(-> move_to_goal)", "--env", "fetch", "--grid", "2", *more]) == 2
    assert message in capsys.readouterr().err
