"""experiments/glue_split.py: the parts add up, the timing changes no episode and is undone."""

import pytest
from evobt.envs.platformer import world as pworld

from .scripts import load_script


@pytest.mark.parametrize("env", ["platformer", "fetch"])
def test_the_glue_split_names_every_part_and_leaves_the_env_as_it_was(env):
    mod = load_script("glue_split")
    each = pworld._EACH_ARBITER
    r = mod.split(env, levels=2, repeats=1)  # raises if the wrappers changed a metric
    assert pworld._EACH_ARBITER is each  # the module's C function back in place
    parts = {row["part"]: row["us_per_tick"] for row in r["rows"]}
    assert parts["C steps"] > 0
    assert "stepping loop (Python around the C steps)" in parts
    if env == "platformer":
        assert "player contacts (C callback per arbiter)" in parts
    else:
        assert "state read, goal and object distances" in parts
    # C steps + every named part + the rest is advance() itself; glue is advance - C steps
    assert sum(parts.values()) == pytest.approx(r["advance_us"])
    assert r["glue_us"] == pytest.approx(r["advance_us"] - parts["C steps"])
    assert r["glue_over_physics"] == pytest.approx(r["glue_us"] / parts["C steps"])
    assert r["ticks"] > 0 and r["episodes"] == 2


def test_the_glue_split_refuses_an_unknown_env():
    mod = load_script("glue_split")
    with pytest.raises(ValueError, match="choose platformer or fetch"):
        mod.split("maze", levels=1, repeats=1)


def test_the_glue_split_prints_a_table_per_env(capsys):
    mod = load_script("glue_split")
    assert mod.main(["--env", "fetch", "--levels", "1", "--repeats", "1"]) == 0
    out = capsys.readouterr().out
    assert "fetch: 1 episodes" in out
    assert "| state read, goal and object distances" in out
