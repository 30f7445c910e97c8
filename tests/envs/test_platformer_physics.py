"""Physics sanity on crafted ASCII levels: jumps, pits, stomps, side hits, fireballs."""

from __future__ import annotations

from evobt.envs.platformer.env import PlatformerEnv
from evobt.envs.platformer.level import Level, PhysicsParams


def make(ascii_map: str, **kw) -> PlatformerEnv:
    env = PlatformerEnv(level=ascii_map, **kw)
    env.reset(seed=0)
    return env


def run_script(env: PlatformerEnv, policy, ticks: int) -> dict:
    """Tick ``policy(env) -> action name`` until the episode ends or ``ticks`` run out."""
    for _ in range(ticks):
        _, _, term, trunc, info = env.step(policy(env))
        if term or trunc:
            break
    return env.metrics()


PIPE2 = """
..........................
..........................
..........................
..........................
.............PP...........
.............PP...........
..M..........PP.........F.
##########################
##########################
"""


def test_a_jump_clears_a_two_tile_pipe():
    env = make(PIPE2)
    senses = env._senses

    def policy(e):
        return "jump_right" if senses.wall_ahead() else "move_right"

    m = run_script(env, policy, 200)
    assert m["completed"] == 1.0 and m["deaths"] == 0.0


def test_walking_into_a_pipe_never_passes_through_it():
    env = make(PIPE2, stall_time=100.0)
    m = run_script(env, lambda e: "run_right", 150)  # 10 s pushing at run speed
    x = env.world.player.position.x
    assert x < 13.0 - 0.3  # left face of the pipe minus half the player's width
    assert m["completed"] == 0.0 and m["deaths"] == 0.0


PIT = """
....................
....................
..M.............F...
#######....#########
#######....#########
"""


def test_a_pit_kills():
    env = make(PIT)
    m = run_script(env, lambda e: "move_right", 200)
    assert m["deaths"] == 1.0 and m["completed"] == 0.0
    assert env.world.fell


def test_a_running_jump_clears_the_widest_generated_pit():
    gap = PhysicsParams().max_gap
    row = "#" * 12 + "." * gap + "#" * 16
    level = "\n".join(["." * len(row)] * 6 + ["..M" + "." * (len(row) - 5) + "F.", row, row])
    env = make(level)
    senses = env._senses
    m = run_script(env, lambda e: "jump_right" if senses.pit_ahead() else "run_right", 300)
    # pit_ahead sees two columns ahead: a take-off up to 2 tiles early must still land
    assert m["completed"] == 1.0 and m["deaths"] == 0.0


def test_a_jump_reaches_the_top_of_the_tallest_generated_step():
    rise = PhysicsParams().max_rise
    rows = ["." * 24 for _ in range(rise + 4)]
    rows += ["..M" + "." * 7 + "#" * 14]
    rows = [
        r[:10] + ("#" * 14 if i >= len(rows) - rise - 1 else r[10:]) for i, r in enumerate(rows)
    ]
    rows[-rise - 2] = rows[-rise - 2][:22] + "F."
    rows += ["#" * 24, "#" * 24]
    env = make("\n".join(rows))
    senses = env._senses
    m = run_script(env, lambda e: "jump_right" if senses.wall_ahead() else "move_right", 300)
    assert m["completed"] == 1.0


STOMP = """
.............
.............
.....M.......
.............
.............
.............
.....E......F
#############
#############
"""


def test_landing_on_an_enemy_kills_it_and_bounces():
    env = make(STOMP)
    bounced = False
    for _ in range(30):
        env.step("idle")
        if env.world.stomps:
            bounced = env.world.player.velocity.y > 0
            break
    m = env.metrics()
    assert m["kills"] == 1.0 and m["stomps"] == 1.0 and m["deaths"] == 0.0
    assert bounced and env.world.enemies == []


SIDE = """
....................
....................
..M.......E.......F.
####################
####################
"""


def test_an_enemy_walking_into_the_player_kills_it():
    env = make(SIDE, stall_time=100.0)
    m = run_script(env, lambda e: "idle", 200)
    assert m["deaths"] == 1.0 and m["kills"] == 0.0


def test_a_fireball_kills_an_enemy_ahead():
    env = make(SIDE)
    m = run_script(env, lambda e: "shoot" if e.world.can_shoot() else "idle", 20)
    assert m["fire_kills"] == 1.0 and m["kills"] == 1.0
    assert env.world.enemies == [] and m["deaths"] == 0.0


WALLED = """
......................
......................
..M....P......E..P..F.
#######P.........P####
######################
"""


def test_a_fireball_stops_at_a_wall_and_enemies_turn_at_walls():
    env = make(WALLED, stall_time=100.0)
    for _ in range(75):  # 5 s: the enemy paces between the pipes
        env.step("shoot" if env.world.can_shoot() else "idle")
    assert env.metrics()["kills"] == 0.0
    (enemy,) = env.world.enemies
    assert 8.0 < enemy.body.position.x < 17.0


FALL = """
....................
....................
..M.......E.......F.
#####..#############
#####..#############
"""


def test_an_enemy_walks_into_a_pit_and_is_gone():
    env = make(FALL, stall_time=100.0)
    run_script(env, lambda e: "idle", 60)
    assert env.world.enemies == [] and env.metrics()["deaths"] == 0.0


def test_the_player_does_not_rotate():
    env = make(PIPE2)
    run_script(env, lambda e: "jump_right", 60)
    assert env.world.player.angle == 0.0


def test_ascii_level_round_trips():
    level = Level.from_ascii(SIDE)
    assert Level.from_ascii(level.to_ascii()) == level
