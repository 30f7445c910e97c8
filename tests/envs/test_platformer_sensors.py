"""The receptive field and the named conditions against crafted layouts."""

from __future__ import annotations

import pytest
from evobt.envs.platformer.env import PlatformerEnv
from evobt.envs.platformer.sensors import cell_offsets

# player at (2, 2); brick up-right (3, 3) = cell 8; enemy right (3, 2) = cell 13;
# pipe two right (4, 2) = cell 14; rows 1 and 0 below are ground = cells 15..24
LAYOUT = """
............
...B........
..MEP......F
############
############
"""


def conditions(env: PlatformerEnv, prefix: str) -> set[int]:
    leaves = env.leaves()
    n = env.field**2
    return {k for k in range(n) if leaves[f"{prefix}{k}"]() is True}


def test_obstacle_cells_match_the_layout():
    env = PlatformerEnv(level=LAYOUT)
    env.reset(seed=0)
    assert conditions(env, "obstacle_in_cell_") == {8, 14} | set(range(15, 25))


def test_enemy_cells_match_the_layout():
    env = PlatformerEnv(level=LAYOUT)
    env.reset(seed=0)
    assert conditions(env, "enemy_in_cell_") == {13}


def test_named_conditions_on_the_layout():
    env = PlatformerEnv(level=LAYOUT)
    env.reset(seed=0)
    leaves = env.leaves()
    assert leaves["on_ground"]() is True
    assert leaves["can_jump"]() is True
    assert leaves["can_shoot"]() is True
    assert leaves["enemy_ahead"]() is True
    assert leaves["wall_ahead"]() is False  # the enemy's cell is free of tiles
    assert leaves["pit_ahead"]() is False
    assert leaves["path_clear"]() is False
    assert leaves["flag_reached"]() is False


def test_wall_pit_and_ceiling_conditions():
    env = PlatformerEnv(
        level="""
    ..........
    ..B.......
    ..M#..#..F
    ####..####
    """
    )
    env.reset(seed=0)
    leaves = env.leaves()
    assert leaves["wall_ahead"]() is True
    assert leaves["pit_ahead"]() is True  # columns 4 and 5 have no floor
    assert leaves["can_jump"]() is False  # a brick right above the head
    assert leaves["enemy_ahead"]() is False
    assert leaves["path_clear"]() is False


def test_cells_left_of_the_map_are_wall():
    env = PlatformerEnv(
        level="""
    ......
    M....F
    ######
    """
    )
    env.reset(seed=0)
    cells = conditions(env, "obstacle_in_cell_")
    assert {0, 1, 5, 6, 10, 11, 15, 16, 20, 21} <= cells  # columns -2 and -1
    assert 12 not in cells and 13 not in cells


def test_the_enemy_cell_follows_the_enemy():
    env = PlatformerEnv(
        level="""
    ............
    ............
    ..M...E....F
    ############
    """,
        stall_time=100.0,
    )
    env.reset(seed=0)
    assert conditions(env, "enemy_in_cell_") == set()  # 4 columns right: outside 5 x 5
    seen = []
    for _ in range(36):
        env.step("idle")
        seen.append(conditions(env, "enemy_in_cell_"))
    assert {14} in seen and {13} in seen
    assert seen.index({14}) < seen.index({13})


def test_cell_numbering_is_row_major_from_the_top_left():
    offs = cell_offsets(5)
    assert offs[0] == (-2, 2) and offs[4] == (2, 2) and offs[12] == (0, 0)
    assert offs[13] == (1, 0) and offs[17] == (0, -1) and offs[24] == (2, -2)
    assert cell_offsets(7)[24] == (0, 0)
    with pytest.raises(ValueError, match="odd"):
        cell_offsets(4)


def test_a_7x7_field_offers_49_cells_of_each_kind():
    env = PlatformerEnv(level=LAYOUT, field=7)
    env.reset(seed=0)
    v = env.vocabulary()
    assert "obstacle_in_cell_48" in v.conditions and "enemy_in_cell_48" in v.conditions
    assert "obstacle_in_cell_49" not in v
    # player's cell in 7x7 is 24; the pipe two to the right is 26
    assert 26 in conditions(env, "obstacle_in_cell_")
    assert conditions(env, "enemy_in_cell_") == {25}


# --- bounds of the named senses, pinned where mutation testing found them loose --------------


def leaf(level: str, name: str) -> bool:
    env = PlatformerEnv(level=level, stall_time=100.0)
    env.reset(seed=0)
    return env.leaves()[name]()


@pytest.mark.parametrize(
    ("ground", "pit"),
    [
        ("###.######", True),  # the next column
        ("####.#####", True),  # the one after
        ("#####.####", False),  # three columns ahead: not yet
        ("##.#######", False),  # under the player
    ],
)
def test_pit_ahead_looks_at_the_next_two_columns(ground, pit):
    assert leaf(f"..........\n..M......F\n{ground}\n", "pit_ahead") is pit


@pytest.mark.parametrize("col", [3, 4])
def test_a_block_at_the_players_height_over_a_hole_is_a_pit(col):
    # the column's lowest solid tile is at the player's row: nothing below it to land on
    row = "..M" + "." * (col - 3) + "#" + "." * (5 - col) + "...F"
    ground = "#" * col + "." + "#" * (9 - col)
    assert leaf(f"..........\n{row}\n{ground}\n", "pit_ahead") is True


@pytest.mark.parametrize(
    ("level", "ahead"),
    [
        ("..........\n..M...E..F\n##########\n", True),  # exactly 4 tiles ahead
        ("...........\n..M....E..F\n###########\n", False),  # 5 tiles ahead
        ("..........\n.EM......F\n##########\n", False),  # behind
        ("......E....\n......#....\n..M.......F\n###########\n", False),  # 2 rows up
        ("...........\n.....E.....\n..M..#....F\n###########\n", True),  # 1 row up
    ],
)
def test_enemy_ahead_is_within_4_tiles_ahead_and_about_the_players_height(level, ahead):
    assert leaf(level, "enemy_ahead") is ahead


# -- the predictive conditions (option predictive = true) -------------------------------------


def predicted(level: str, name: str = "jump_lands_safe") -> bool:
    env = PlatformerEnv(level=level, stall_time=100.0, predictive=True)
    env.reset(seed=0)
    return env.leaves()[name]()


def jump_and_see(level: str) -> bool:
    """Take jump_right now and hold it until the player has landed and walked on for 0.3 s
    (or died): did it survive?"""
    env = PlatformerEnv(level=level, stall_time=100.0, predictive=True)
    env.reset(seed=0)
    jump = env.leaves()["jump_right"]
    jump()
    env.advance()
    landed = None
    for tick in range(60):
        jump()
        if env.advance():
            break
        if env.world.on_ground and landed is None:
            landed = tick
        if landed is not None and tick - landed >= 5:
            break
    return not env.world.dead


@pytest.mark.parametrize("width", [1, 2, 3, 4, 5, 6])
def test_jump_lands_safe_predicts_what_the_physics_does_over_a_pit(width):
    level = f"...............\n..M...........F\n{'###' + '.' * width + '#' * (12 - width)}\n"
    assert predicted(level) is jump_and_see(level)


def test_jump_lands_safe_is_false_over_a_pit_a_standing_jump_cannot_clear():
    assert predicted("...............\n..M...........F\n###......######\n") is False
    assert predicted("...............\n..M...........F\n###..##########\n") is True


def test_jump_lands_safe_is_false_when_an_enemy_walks_into_the_landing():
    # the enemy walks left (as every spawn does first) to where the jump comes down
    level = "................\n..M......E.....F\n################\n"
    assert predicted(level) is jump_and_see(level) is False
    assert predicted("................\n..M.............F\n################\n") is True


def test_enemy_near_sees_enemies_within_two_and_a_half_tiles_ahead():
    assert predicted("..........\n..M.E....F\n##########\n", "enemy_near") is True
    assert predicted("..........\n..M...E..F\n##########\n", "enemy_near") is False
    assert predicted("..........\n.EM......F\n##########\n", "enemy_near") is False


def test_the_predictive_conditions_are_offered_only_when_asked_for():
    plain = PlatformerEnv().vocabulary()
    assert "jump_lands_safe" not in plain and "enemy_near" not in plain
    extended = PlatformerEnv(predictive=True).vocabulary()
    assert extended.conditions == plain.conditions + ("jump_lands_safe", "enemy_near")
    with pytest.raises(ValueError, match="option predictive='yes': must be true or false"):
        PlatformerEnv(predictive="yes")


# --- the grid's padding and the observation vector (mutation testing: not pinned before) -----


@pytest.mark.parametrize("pad", [1, 3])
def test_the_padded_grid_is_wall_left_of_the_map_empty_elsewhere_outside_it(pad):
    from evobt.envs.platformer.level import Level
    from evobt.envs.platformer.sensors import TileGrid

    level = Level.from_ascii(LAYOUT)
    grid = TileGrid(level, pad)
    assert (grid.stride, grid.rows) == (level.width + 2 * pad, level.height + 2 * pad)
    for row in range(-pad, level.height + pad):
        for col in range(-pad, level.width + pad):
            solid = col < 0 or (0 <= row < level.height and level.is_solid(col, row))
            flat = (row + pad) * grid.stride + col + pad
            assert grid.cells[flat] == (1 if solid else 0), (col, row)

    # lookups far outside clamp to the padded ring's inner edge, never out of the buffer
    def at(col, row):
        return (row + pad) * grid.stride + col + pad

    assert grid.index(-100, 2) == grid.index(1 - pad, 2) == at(1 - pad, 2)
    assert grid.index(level.width + 100, 2) == at(level.width + pad - 2, 2)
    assert grid.index(level.width + pad - 2, 2) == at(level.width + pad - 2, 2)
    assert grid.index(3, -100) == grid.index(3, 1 - pad) == at(3, 1 - pad)
    assert grid.index(3, level.height + 100) == at(3, level.height + pad - 2)
    assert grid.index(3, level.height + pad - 2) == at(3, level.height + pad - 2)
    assert grid.index(3, 2) == at(3, 2)
    # the lowest solid row of each column, a large number over a column without any
    assert grid.min_solid_row[pad + 0] == 0 and grid.min_solid_row[0] == 0  # left: wall
    assert len(grid.min_solid_row) == grid.stride  # one per padded column
    pit = Level.from_ascii("......\nM....F\n##.###\n")
    assert TileGrid(pit, pad).min_solid_row[pad + 2] > 10**5
    first = Level.from_ascii("......\n.M...F\n.#####\n")  # no ground in column 0
    assert TileGrid(first, pad).min_solid_row[pad + 0] > 10**5


def test_the_observation_is_the_cell_bits_then_ground_shot_and_speeds():
    env = PlatformerEnv(level=LAYOUT)
    obs, _ = env.reset(seed=0)
    n = env.field**2
    assert len(obs) == 2 * n + 4
    assert [k for k in range(n) if obs[k] == 1.0] == [8, 14, *range(15, 25)]
    assert [k for k in range(n) if obs[n + k] == 1.0] == [13]
    assert set(obs[: 2 * n]) <= {0.0, 1.0}
    assert list(obs[2 * n :]) == [1.0, 1.0, 0.0, 0.0]  # standing, may shoot, at rest

    flat = PlatformerEnv(level="............\n..M........F\n############\n", stall_time=100.0)
    flat.reset(seed=0)
    for _ in range(4):
        obs, *_ = flat.step("run_right")
    p, v = flat.world.p, flat.world.player.velocity
    assert obs[-2] == pytest.approx(v.x / p.run_speed) and 0.0 < obs[-2] <= 1.0
    obs, *_ = flat.step("shoot")
    assert obs[-3] == 0.0  # the fireball's cooldown
    obs, *_ = flat.step("jump")
    v = flat.world.player.velocity
    assert obs[-4] == 0.0  # in the air
    assert obs[-1] == pytest.approx(v.y / p.jump_speed, abs=1e-6) and obs[-1] > 0.0


# --- the per-period caches and the player's cell at the map's edges (mutation testing) -------


def fresh_senses(level_text: str):
    """A reset env's world and grid, seen by new Senses attached to them (nothing queried)."""
    from evobt.envs.platformer.sensors import Senses

    env = PlatformerEnv(level=level_text)
    env.reset(seed=0)
    senses = Senses(env.field)
    senses.attach(env.world, env._senses.grid)
    return env, senses


def test_the_players_cell_clamps_at_every_edge_as_the_grid_index_does():
    env, senses = fresh_senses(LAYOUT)
    grid, w = senses.grid, env.world
    for col in range(-grid.pad - 3, grid.width + grid.pad + 3):
        for row in range(-grid.pad - 3, grid.height + grid.pad + 3):
            w.px, w.py = col + 0.5, row + 0.5
            senses.update()
            assert (senses.col, senses.row) == (col, row)
            assert senses.base == grid.index(col, row), (col, row)


def test_the_first_period_after_attach_sees_the_enemies_and_predicts_the_jump():
    _, senses = fresh_senses(LAYOUT)
    assert senses.base + senses.flat_offsets[13] in senses.enemies()  # the enemy at cell 13
    _, senses = fresh_senses("............\n..M........F\n############\n")
    assert senses.jump_lands_safe() is True  # flat ground: nothing cached yet to answer with


def test_pit_ahead_looks_at_the_next_two_padded_columns_up_to_the_grids_right_end():
    env, senses = fresh_senses(LAYOUT)
    g, w = senses.grid, env.world
    low, n = g.min_solid_row, len(g.min_solid_row)
    for col in range(-g.pad, g.width + g.pad):
        i = col + g.pad
        w.px, w.py = col + 0.5, 2.5
        senses.update()
        expected = any(j < n and low[j] >= 2 for j in (i + 1, i + 2))
        assert senses.pit_ahead() is expected, col  # and never an index past the grid


@pytest.mark.parametrize(
    ("dx", "dy", "ahead", "near"),
    [
        (0.0, 0.0, False, False),  # level with the player: not ahead
        (0.5, 0.0, True, True),
        (2.5, 1.0, True, True),  # the bounds of enemy_near are inclusive
        (2.5, 1.25, True, False),
        (4.0, 1.5, True, False),  # and those of enemy_ahead
        (4.0, 1.75, False, False),
        (4.25, 0.0, False, False),
        (-0.5, 0.0, False, False),  # behind
    ],
)
def test_enemy_ahead_and_enemy_near_bounds(dx, dy, ahead, near):
    env, senses = fresh_senses(LAYOUT)
    w = env.world
    (enemy,) = w.enemies
    w.px, w.py = 2.5, 2.5  # sums and differences of these are exact in binary
    enemy.x, enemy.y = w.px + dx, w.py + dy
    assert (senses.enemy_ahead(), senses.enemy_near()) == (ahead, near)


@pytest.mark.parametrize("field", [3, 5, 7])
def test_every_odd_field_from_3_has_its_cells(field):
    offsets = cell_offsets(field)
    assert len(offsets) == field**2 and offsets[field**2 // 2] == (0, 0)


@pytest.mark.parametrize("field", [1, 2, 4])
def test_a_field_that_is_even_or_below_3_is_refused(field):
    with pytest.raises(ValueError, match="must be an odd size >= 3"):
        cell_offsets(field)


def test_jump_lands_safe_asked_twice_in_a_period_answers_the_same():
    _, senses = fresh_senses("............\n..M........F\n############\n")
    assert senses.jump_lands_safe() is True
    assert senses.jump_lands_safe() is True  # the period's cached answer
    pit = "................\n..M............F\n####......######\n"
    _, senses = fresh_senses(pit)
    assert senses.jump_lands_safe() is False
    assert senses.jump_lands_safe() is False
