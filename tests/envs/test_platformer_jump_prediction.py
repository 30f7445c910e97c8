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


def random_state(rng: random.Random, env: PlatformerEnv) -> SimpleNamespace:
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
    return SimpleNamespace(
        px=px,
        py=py,
        player=SimpleNamespace(velocity=SimpleNamespace(x=rng.uniform(-3, 11))),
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
        state = SimpleNamespace(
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


@pytest.mark.parametrize("part", ["px", "py", "vx", "enemy_x", "enemy_y", "direction", "grid"])
def test_the_remembered_answer_is_never_that_of_a_state_that_differs_in_one_input(part):
    env = PlatformerEnv(difficulty=5, predictive=True)
    rng = random.Random(part)
    senses = env._senses
    env.reset(seed=1)
    real, grid = senses.world, senses.grid
    other = PlatformerEnv(difficulty=5, predictive=True)
    other.reset(seed=2)

    def changed(state):
        s = SimpleNamespace(**vars(state))
        s.enemies = [SimpleNamespace(**vars(e)) for e in state.enemies]
        s.player = SimpleNamespace(velocity=SimpleNamespace(x=state.player.velocity.x))
        e = s.enemies[0] if s.enemies else None
        if part == "px":
            s.px += rng.uniform(-2, 2)
        elif part == "py":
            s.py += rng.uniform(-1, 2)
        elif part == "vx":
            s.player.velocity.x = rng.uniform(-3, 11)
        elif e is not None and part == "enemy_x":
            e.x += rng.uniform(-2, 2)
        elif e is not None and part == "enemy_y":
            e.y += rng.uniform(-1, 1)
        elif e is not None and part == "direction":
            e.direction = -e.direction
        return s

    differ = 0
    for _ in range(400):
        a = random_state(rng, env)
        b = changed(a)
        grid_b = other._senses.grid if part == "grid" else grid
        senses.grid, senses.world = grid, a
        want_a = reference_prediction(senses)
        senses.grid = grid_b
        senses.world = b
        want_b = reference_prediction(senses)
        senses.grid = grid
        assert ask(senses, a) == want_a
        senses.grid = grid_b
        assert ask(senses, b) == want_b
        assert ask(senses, b) == want_b  # remembered now
        differ += want_a != want_b
    senses.world, senses.grid = real, grid
    assert differ  # the inputs told apart did change the answer
