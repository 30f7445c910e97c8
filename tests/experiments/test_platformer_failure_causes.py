"""experiments/platformer_failure_causes.py: each failed level by how the episode ended and
how the last flight before a death began."""

import pytest

from .scripts import load_script

G, A = True, False  # on the ground, in the air


def load():
    return load_script("platformer_failure_causes")


def ticks(*spec):
    """(on_ground, jump_lands_safe on the ground, vertical speed) per control period."""
    return [(g, s if g else None, vy) for g, s, vy in spec]


@pytest.mark.parametrize(
    "hist, how",
    [
        # took off (upward speed) from a state the condition called safe, died in the air
        (ticks((G, True, 0.0), (A, None, 9.0), (A, None, -3.0)), "after a jump it called safe"),
        (ticks((G, False, 0.0), (A, None, 9.0)), "after a jump it called unsafe"),
        (ticks((G, None, 0.0), (A, None, 9.0)), "after a jump"),  # no predictive conditions
        # left the ground falling: walked off an edge
        (ticks((G, True, 0.0), (A, None, -0.5), (A, None, -4.0)), "walked off an edge"),
        # landed, died within RECENT_TICKS periods: the flight's
        (
            ticks((G, False, 0.0), (A, None, 9.0), *[(G, True, 0.0)] * 5),
            "after a jump it called unsafe",
        ),
        # landed, died later on the ground: not the flight's
        (ticks((G, False, 0.0), (A, None, 9.0), *[(G, True, 0.0)] * 6), "on the ground"),
        (ticks(*[(G, True, 0.0)] * 4), "on the ground"),
        (ticks((A, None, -1.0), (A, None, -4.0)), "in the air since the start"),
    ],
)
def test_a_death_is_put_down_to_the_flight_it_ended_or_to_the_ground(hist, how):
    assert load()._last_flight(hist) == how


def test_every_held_out_level_is_counted_once_and_a_walker_never_jumps():
    mod = load()
    env, tree = mod._env_and_tree("move_right", {})
    seeds = env.seeds("test", 12)
    counts, records = mod.failures(env, tree, seeds)
    kinds = ("finished", "fell into a pit", "met an enemy", "stalled", "out of time")
    assert sum(counts[k] for k in kinds) == 12 and len(records) == 12 - counts["finished"]
    assert [r["seed"] for r in records] == [s for s in seeds if s in {r["seed"] for r in records}]
    assert records and not any("jump" in r["flight"] for r in records)
    for r in records:
        assert r["kind"] in kinds[1:]
        assert (r["flight"] != "") == (r["kind"] in ("fell into a pit", "met an enemy"))


@pytest.mark.parametrize(
    "argv, says",
    [
        (["/no/such/run"], "no such file"),
        (["move_right", "--episodes", "-3"], "must be an integer >= 0"),
        (["move_right", "--env-opt", "nosuch=1"], "unknown platformer option"),
    ],
)
def test_bad_input_is_a_one_line_error_not_a_traceback(argv, says, capsys):
    with pytest.raises(SystemExit) as e:
        load().main(argv)
    assert e.value.code == 2 and says in capsys.readouterr().err
