"""``Senses.jump_lands_safe`` against the plain step-by-step prediction it was before its
tile tests were memoised (issue 16: the same answers, faster). The reference below is that
implementation, kept verbatim as the oracle; random states (positions on and over the ground,
speeds, enemies around) reach the cases episodes rarely do."""

from __future__ import annotations

import math
import random
from types import SimpleNamespace

import pytest
from evobt.envs.platformer.env import PlatformerEnv
from evobt.envs.platformer.sensors import (
    FOE_RANGE,  # noqa: F401  (the reference's module constants, as they were)
    LANDING_MARGIN,
    MAX_FLIGHT,
    SKIN,
)
from evobt.envs.platformer.world import FALL_LIMIT


def reference_prediction(self) -> bool:
    w = self.world
    p = w.p
    g = self.grid
    cells, pad, stride = g.cells, g.pad, g.stride
    row_lo, row_hi = 1 - pad, g.height + pad - 2  # the rows TileGrid.index clamps to
    col_lo, col_hi = 1 - pad, g.width + pad - 2
    x, y = w.px, w.py
    vx = w.player.velocity.x
    walk, run = p.walk_speed, p.run_speed
    target = walk if vx < walk else (run if vx > run else vx)
    vy = p.jump_speed
    hw, hh = 0.5 * p.player_width, 0.5 * p.player_height
    dt = w.dt
    per_tick = w.steps_per_tick
    gdt = p.gravity * dt
    # the speed change one control period allows: the take-off period is still on the
    # ground (ground acceleration), every later one in the air
    accel = p.ground_accel * dt * per_tick
    air_accel = p.air_accel * dt * per_tick
    # 1. the player's path, one entry per physics step: (x, y, vy), until 0.3 s after
    #    landing; a fall out of the level is unsafe at once
    path = []
    landed_at = -1
    after = round(LANDING_MARGIN / dt)
    for i in range(round(MAX_FLIGHT / dt)):
        if landed_at >= 0:
            if i - landed_at > after:
                break
            x += vx * dt
            path.append((x, y, 0.0))
            continue
        if i % per_tick == 0:
            d = target - vx
            vx += accel if d > accel else (-accel if d < -accel else d)
            accel = air_accel
        vy -= gdt
        nx = x + vx * dt
        if vx > 0.0:
            c = math.floor(nx + hw)
            c = col_lo if c < col_lo else (col_hi if c > col_hi else c)
            for r in range(math.floor(y - hh + SKIN), math.floor(y + hh - SKIN) + 1):
                r = row_lo if r < row_lo else (row_hi if r > row_hi else r)
                if cells[(r + pad) * stride + c + pad] == 1:
                    vx, nx = 0.0, x
                    break
        x = nx
        ny = y + vy * dt
        if vy < 0.0:
            r = math.floor(ny - hh)
            r = row_lo if r < row_lo else (row_hi if r > row_hi else r)
            base = (r + pad) * stride + pad
            for c in range(math.floor(x - hw + SKIN), math.floor(x + hw - SKIN) + 1):
                c = col_lo if c < col_lo else (col_hi if c > col_hi else c)
                if cells[base + c] == 1:
                    landed_at, vy = i, 0.0
                    break
            if landed_at >= 0:
                path.append((x, y, 0.0))
                continue
        y = ny
        if y < FALL_LIMIT:
            return False
        path.append((x, y, vy))
    # 2. each enemy that can come near the path walks on; meeting it other than from
    #    above (a stomp) is unsafe
    if not w.enemies:
        return True
    reach_x, reach_y = hw + 0.5 * p.enemy_size, hh + 0.5 * p.enemy_size
    span = len(path) * dt
    x_lo = min(q[0] for q in path) - reach_x
    x_hi = max(q[0] for q in path) + reach_x
    for e in w.enemies:
        ex0, ey, ev = e.x, e.y, e.speed * e.direction
        if max(ex0, ex0 + ev * span) < x_lo or min(ex0, ex0 + ev * span) > x_hi:
            continue
        step = ev * dt
        ex = ex0
        for px, py, pvy in path:
            ex += step
            if (
                -reach_x < ex - px < reach_x
                and -reach_y < ey - py < reach_y
                and not (py - hh > ey and pvy < 0.5)
            ):
                return False
    return True


class FakeWorld(SimpleNamespace):
    """The parts of a World the prediction reads, set by hand."""

    def velocity_x(self) -> float:
        return self.player.velocity.x


def random_state(rng: random.Random, env: PlatformerEnv) -> FakeWorld:
    """A state of ``env``'s world with the player put somewhere on or above the map, at a
    random speed, and enemies walking around it."""
    w = env.world
    level = env.level_for(env.seed)
    col = rng.randrange(1, level.width - 3)
    floor_rows = [r for r in range(level.height) if level.is_solid(col, r)]
    ground = (max(floor_rows) + 1) if floor_rows else rng.randrange(1, 6)
    px = col + rng.random()
    py = ground + 0.5 * w.p.player_height + rng.choice((0.0, 0.0, rng.random() * 4))
    enemies = [
        SimpleNamespace(
            x=px + rng.uniform(-6, 12),
            y=ground + rng.choice((0.4, 0.4, rng.uniform(-2, 4))),
            speed=rng.uniform(0.5, 4.0),
            direction=rng.choice((-1, 1)),
        )
        for _ in range(rng.choice((0, 1, 2, 4)))
    ]
    return FakeWorld(
        px=px,
        py=py,
        # every speed the player reaches (walking or running either way), and a little past
        player=SimpleNamespace(velocity=SimpleNamespace(x=rng.uniform(-w.p.run_speed, 11))),
        p=w.p,
        dt=w.dt,
        steps_per_tick=w.steps_per_tick,
        enemies=enemies,
    )


@pytest.mark.parametrize("difficulty", [0, 2, 5, 8, 10])
def test_jump_lands_safe_answers_as_the_plain_prediction_on_random_states(difficulty):
    env = PlatformerEnv(difficulty=difficulty, predictive=True)
    rng = random.Random(difficulty)
    senses = env._senses
    answers = set()
    for seed in range(6):
        env.reset(seed=seed)
        real = senses.world
        for _ in range(1500):
            senses.world = random_state(rng, env)
            expected = reference_prediction(senses)
            assert senses._predict_jump() == expected, vars(senses.world)
            answers.add(expected)
        senses.world = real
    assert answers == {True, False}


@pytest.mark.parametrize("speed", [1.0, 2.5])
def test_an_enemy_walking_into_the_landing_is_seen_to_the_same_last_step(speed):
    # a flat floor, the player walking right; one enemy placed ever further ahead, walking
    # towards the landing: where the answer turns is the path's last step
    env = PlatformerEnv(level="." * 40 + "\n" + "..M" + "." * 36 + "F\n" + "#" * 40 + "\n")
    env.reset(seed=0)
    senses = env._senses
    real = senses.world
    turns = []
    for k in range(600):
        state = FakeWorld(
            px=real.px,
            py=real.py,
            player=SimpleNamespace(velocity=SimpleNamespace(x=real.p.walk_speed)),
            p=real.p,
            dt=real.dt,
            steps_per_tick=real.steps_per_tick,
            enemies=[
                SimpleNamespace(
                    x=real.px + 3 + k * 0.01, y=real.py - 0.05, speed=speed, direction=-1
                )
            ],
        )
        senses.world = state
        expected = reference_prediction(senses)
        assert senses._predict_jump() == expected, k
        turns.append(expected)
    senses.world = real
    assert False in turns and True in turns


def ask(senses, state) -> bool:
    """jump_lands_safe in a new control period (the per-period cache out of the way)."""
    senses.world = state
    senses.stamp += 1
    return senses.jump_lands_safe()


def copy_state(state, part=None, value=None, k=0):
    """``state`` with one input set to ``value``: px, py, vx, or enemy ``k``'s x, y or
    direction."""
    s = FakeWorld(**vars(state))
    s.enemies = [SimpleNamespace(**vars(e)) for e in state.enemies]
    s.player = SimpleNamespace(velocity=SimpleNamespace(x=state.player.velocity.x))
    if part in ("px", "py"):
        setattr(s, part, value)
    elif part == "vx":
        s.player.velocity.x = value
    elif part is not None:
        setattr(s.enemies[k], {"enemy_x": "x", "enemy_y": "y"}.get(part, part), value)
    return s


def input_of(state, part, k=0):
    if part in ("px", "py"):
        return getattr(state, part)
    if part == "vx":
        return state.player.velocity.x
    return getattr(state.enemies[k], {"enemy_x": "x", "enemy_y": "y"}.get(part, part))


@pytest.mark.parametrize("part", ["px", "py", "vx", "enemy_x", "enemy_y", "direction"])
def test_the_remembered_answer_is_never_that_of_a_state_that_differs_in_one_input(part):
    # pairs of states that differ in one input and get different answers, then the same
    # pairs brought within 1e-9 of each other by bisection: asked in turn, each gets its own
    env = PlatformerEnv(difficulty=5, predictive=True)
    rng = random.Random(part)
    senses = env._senses
    env.reset(seed=1)
    real = senses.world

    def truth(state):
        senses.world = state
        return reference_prediction(senses)

    close = 0
    for _ in range(300):
        a = random_state(rng, env)
        k = rng.randrange(len(a.enemies)) if a.enemies else None
        if (part.startswith("enemy") or part == "direction") and k is None:
            continue
        lo = input_of(a, part, k or 0)
        step = rng.uniform(-2, 2) * rng.choice((1.0, 0.1))
        hi = -lo if part == "direction" else lo + step
        b = copy_state(a, part, hi, k or 0)
        want_a, want_b = truth(a), truth(b)
        assert (ask(senses, a), ask(senses, b), ask(senses, b)) == (want_a, want_b, want_b)
        if want_a == want_b or part == "direction":
            continue
        for _ in range(60):  # bisect to a pair of states 1e-9 apart with different answers
            mid = 0.5 * (lo + hi)
            if truth(copy_state(a, part, mid, k or 0)) == want_a:
                lo = mid
            else:
                hi = mid
            if abs(hi - lo) < 1e-9:
                break
        a, b = copy_state(a, part, lo, k or 0), copy_state(a, part, hi, k or 0)
        want_a, want_b = truth(a), truth(b)
        assert want_a != want_b
        senses.jump_memo.clear()
        assert (ask(senses, a), ask(senses, b)) == (want_a, want_b)
        close += 1
    senses.world = real
    assert close or part == "direction"


def test_a_remembered_answer_is_never_that_of_another_level():
    env = PlatformerEnv(difficulty=5, predictive=True)
    other = PlatformerEnv(difficulty=5, predictive=True)
    rng = random.Random(3)
    senses = env._senses
    env.reset(seed=1)
    other.reset(seed=2)
    grids = (senses.grid, other._senses.grid)
    real = senses.world
    differ = 0
    for _ in range(300):
        state = random_state(rng, env)
        want = []
        for g in grids:
            senses.grid, senses.world = g, state
            want.append(reference_prediction(senses))
        got = []
        for g in grids:
            senses.grid = g
            got.append(ask(senses, state))
        assert got == want
        differ += want[0] != want[1]
    senses.world, senses.grid = real, grids[0]
    assert differ


def test_the_memo_starts_over_when_full_and_its_answers_stay_right(monkeypatch):
    from evobt.envs.platformer import sensors

    monkeypatch.setattr(sensors, "JUMP_MEMO_SIZE", 3)
    env = PlatformerEnv(difficulty=2, predictive=True)
    rng = random.Random(5)
    senses = env._senses
    env.reset(seed=0)
    real = senses.world
    states = [random_state(rng, env) for _ in range(20)]
    for state in states + states[::-1]:
        senses.world = state
        want = reference_prediction(senses)
        assert ask(senses, state) == want
        assert len(senses.jump_memo) <= 3
    senses.world = real


def edge_state(rng: random.Random, env: PlatformerEnv) -> SimpleNamespace:
    """:func:`random_state` with the player near the map's edges: by its left wall, at its
    right end or past it, or above its top (a custom level may put ground in its top rows),
    where the tile tests clamp into the padded grid."""
    state = random_state(rng, env)
    g = env._senses.grid
    where = rng.choice(("left", "right", "top", "both"))
    if where == "left":
        state.px = rng.uniform(0.3, 6.0)
    if where in ("right", "both"):
        state.px = g.width + rng.uniform(-3.0, g.pad + 1.0)
    if where in ("top", "both"):
        state.py = g.height + rng.uniform(-2.0, g.pad + 2.0)
    return state


#: pits and a wall by the left wall, ground up to the top row at the right end
EDGE_LEVEL = """
.................#####
.................#####
....................##
.......B............##
.M.........E........F#
##..#.#..######..#####
##..###..######..#####
"""


@pytest.mark.parametrize("level", [None, EDGE_LEVEL], ids=["generated", "crafted"])
def test_jump_lands_safe_answers_as_the_plain_prediction_at_the_maps_edges(level):
    env = PlatformerEnv(difficulty=2, predictive=True, level=level)
    rng = random.Random(11)
    senses = env._senses
    for seed in range(3):
        env.reset(seed=seed)
        real = senses.world
        for _ in range(1500):
            senses.world = edge_state(rng, env)
            assert senses._predict_jump() == reference_prediction(senses), vars(senses.world)
        senses.world = real


@pytest.mark.parametrize(
    ("px", "ex", "ey", "speed", "direction", "vx"),
    [
        (
            8.116959119342116,
            11.601230331067349,
            6.764368238464033,
            4.150756268619978,
            -1,
            1.2880022422926483,
        ),
        (
            6.4166394564316755,
            7.896254902778717,
            6.656221520171363,
            3.39214080852174,
            1,
            4.763130106202931,
        ),
    ],
)
def test_an_enemy_met_at_the_apex_while_still_rising_is_a_hit_not_a_stomp(
    px, ex, ey, speed, direction, vx
):
    # found by a search (a script, not committed) over jumps from the ground of level 0
    # (difficulty 0) towards an enemy at the height of the jump's top: the player meets it
    # with its feet above the enemy's middle but still rising (0.5 <= vy < 1.5), which
    # counts as a stomp only once falling
    env = PlatformerEnv(difficulty=0, predictive=True)
    env.reset(seed=0)
    senses = env._senses
    w = env.world
    enemy = SimpleNamespace(x=ex, y=ey, speed=speed, direction=direction)
    senses.world = FakeWorld(
        px=px,
        py=2.45,
        player=SimpleNamespace(velocity=SimpleNamespace(x=vx)),
        p=w.p,
        dt=w.dt,
        steps_per_tick=w.steps_per_tick,
        enemies=[enemy],
    )
    assert reference_prediction(senses) is False
    assert senses._predict_jump() is False


def scan_enemy(level: str, px: float, py: float, vx: float, enemy_at) -> list[bool]:
    """On ``level``, the player at (px, py) with speed ``vx``; the prediction asked with each
    of the enemies ``enemy_at(k)`` gives (k = 0, 1, ...) until it gives None: each answer
    checked against the plain prediction; the answers in order."""
    env = PlatformerEnv(level=level)
    env.reset(seed=0)
    senses = env._senses
    real = senses.world
    answers = []
    k = 0
    while (enemy := enemy_at(k)) is not None:
        senses.world = FakeWorld(
            px=px,
            py=py,
            player=SimpleNamespace(velocity=SimpleNamespace(x=vx)),
            p=real.p,
            dt=real.dt,
            steps_per_tick=real.steps_per_tick,
            enemies=[enemy],
        )
        expected = reference_prediction(senses)
        assert senses._predict_jump() == expected, k
        answers.append(expected)
        k += 1
    senses.world = real
    return answers


def enemies(n: int, x0: float, dx: float, y: float, speed: float, direction: int):
    """``enemy_at`` for :func:`scan_enemy`: ``n`` enemies placed from ``x0`` on, ``dx`` apart."""
    return lambda k: (
        SimpleNamespace(x=x0 + k * dx, y=y, speed=speed, direction=direction) if k < n else None
    )


#: a shaft 95 tiles deep over a floor 4 tiles thick (a fall that fast crosses more than a
#: tile a step)
SHAFT = "\n".join(["." * 40] * 95 + ["M" + "." * 38 + "F"] + ["#" * 40] * 4) + "\n"


@pytest.mark.parametrize("speed", [1.0, 3.0])
def test_a_landing_in_the_flights_last_steps_walks_on_only_to_the_windows_end(speed):
    # a jump from 85 tiles above the floor lands after 2.35 s, within MAX_FLIGHT's last
    # LANDING_MARGIN: the walk after the landing is cut at the end of the flight window, as in
    # the plain prediction; one enemy placed ever further ahead, walking towards the landing
    p = PlatformerEnv().params
    t = (p.jump_speed + math.sqrt(p.jump_speed**2 + 2 * p.gravity * 85.0)) / p.gravity
    assert MAX_FLIGHT - LANDING_MARGIN < t < MAX_FLIGHT
    py = 4.0 + 85.0 + 0.5 * p.player_height
    answers = scan_enemy(SHAFT, 2.5, py, p.walk_speed, enemies(500, 14.0, 0.025, 4.4, speed, -1))
    assert False in answers and True in answers


#: a wall 11 tiles high right of the start: a jump there goes straight up and comes down
WALL = "\n".join(["." * 10 + "#" + "." * 9] * 10 + ["M" + "." * 9 + "#" + "." * 8 + "F", "#" * 20])


def test_an_enemy_walking_up_from_behind_meets_a_jump_a_wall_stops():
    # the player stands against the wall, so its jump lands where it took off, 1.2 s of path
    # with the walk after it; an enemy behind it walks right, placed ever closer: it meets
    # the player in the last part of that path, seen to the same last step as the plain
    # prediction
    py = 1.0 + 0.5 * PlatformerEnv().params.player_height
    answers = scan_enemy(WALL + "\n", 9.5, py, 0.0, enemies(300, 3.0, 0.02, 1.4, 2.0, 1))
    assert False in answers and True in answers


#: a platform 4 tiles above the floor: a full jump's feet top out inside it (4.81 tiles up)
OVERHANG = "\n".join(
    ["." * 40] * 3 + ["#" * 40] + ["." * 40] * 3 + ["M" + "." * 38 + "F", "#" * 40]
)


@pytest.mark.parametrize("speed", [1.0, 2.5])
def test_a_jump_topping_out_inside_a_platform_lands_there_only_once_falling(speed):
    # the prediction has no ceilings: the jump rises through the platform above and, its
    # feet inside it at the top, lands on it once falling (not while still rising, vy < 1);
    # an enemy on the platform walks towards that landing, placed ever further ahead
    p = PlatformerEnv().params
    py = 1.0 + 0.5 * p.player_height
    answers = scan_enemy(
        OVERHANG + "\n", 2.5, py, p.walk_speed, enemies(400, 4.0, 0.02, 6.4, speed, -1)
    )
    assert False in answers and True in answers
