"""Levels: ASCII maps, the seeded generator, and the passability check it must pass."""

from __future__ import annotations

import pytest
from evobt.envs.platformer.level import (
    Level,
    PhysicsParams,
    check_passable,
    generate_level,
)

P = PhysicsParams()


@pytest.mark.parametrize("difficulty", range(0, 11))
def test_generated_levels_are_passable_at_every_difficulty(difficulty):
    for seed in range(40):
        level = generate_level(seed, difficulty, 100)
        assert check_passable(level, P) == []
        assert level.width == 100 and level.enemies == tuple(
            sorted(level.enemies, key=lambda e: e.col)
        )


def test_generated_features_respect_the_jump_limits():
    """Measure pits and steps straight from the tile map (independent of the checker)."""
    for seed in range(30):
        level = generate_level(seed, 10, 150)
        floor = []
        for c in range(level.width):
            h = 0
            while level.is_solid(c, h):
                h += 1
            floor.append(h)
        run = 0
        for c in range(level.start[0], level.flag_col):
            run = run + 1 if floor[c] == 0 else 0
            assert run <= P.max_gap
            if floor[c] and floor[c + 1]:
                assert floor[c + 1] - floor[c] <= P.max_rise


def test_the_checker_rejects_a_pit_too_wide():
    row = "#" * 10 + "." * (P.max_gap + 1) + "#" * 10
    level = Level.from_ascii("\n".join(["." * len(row), "..M" + "." * (len(row) - 3), row]))
    problems = check_passable(level, P)
    assert any("pit" in p and "max_gap" in p for p in problems)


def test_the_checker_rejects_a_step_too_tall():
    h = P.max_rise + 1
    rows = ["." * 10 + "#" * 10 for _ in range(h)]
    rows = ["." * 20] * 3 + rows[:-1] + ["..M" + "." * 7 + "#" * 10] + ["#" * 20]
    level = Level.from_ascii("\n".join(rows))
    assert any("step up" in p for p in check_passable(level, P))


def test_the_checker_rejects_a_ceiling_over_a_jump():
    level = Level.from_ascii("""
    ....................
    ........BBBB........
    ....................
    ..M.................
    ########...#########
    """)
    assert any("hangs over a jump" in p for p in check_passable(level, P))


def test_the_generator_is_a_function_of_its_seed():
    assert generate_level(7, 4) == generate_level(7, 4)
    assert generate_level(7, 4) != generate_level(8, 4)


def test_difficulty_brings_wider_pits_and_more_faster_enemies():
    def stats(d):
        pits, enemies, speeds = 0, 0, set()
        for seed in range(30):
            level = generate_level(seed, d)
            row = level.rows[-1]
            pits = max(pits, max(len(s) for s in row.split("#")))
            enemies += len(level.enemies)
            speeds |= {e.speed for e in level.enemies}
        return pits, enemies, max(speeds)

    easy, hard = stats(0), stats(8)
    assert hard[0] > easy[0] and hard[1] > 2 * easy[1] and hard[2] > easy[2]


def test_bad_levels_and_arguments_are_explained():
    with pytest.raises(ValueError, match="unknown tile 'x'"):
        Level.from_ascii("..M.x\n#####")
    with pytest.raises(ValueError, match="no player start"):
        Level.from_ascii("....\n####")
    with pytest.raises(ValueError, match="difficulty"):
        generate_level(0, 11)
    with pytest.raises(ValueError, match="too short"):
        generate_level(0, 1, 10)


def test_ascii_maps_round_trip_generated_levels():
    level = generate_level(3, 5)
    again = Level.from_ascii(level.to_ascii(), enemy_speed=level.enemies[0].speed)
    assert again.rows == level.rows and again.flag_col == level.flag_col
    assert [(e.col, e.row) for e in again.enemies] == [(e.col, e.row) for e in level.enemies]
