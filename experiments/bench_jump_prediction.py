"""The cost of one ``jump_lands_safe`` flight prediction, this code against a git revision's.

    python experiments/bench_jump_prediction.py OLD_REV [--levels 40] [--rounds 6]

Records the states at which the hand-written predictive tree
(``experiments/platformer_predictive.bt``, env option ``predictive = true``) asks for a
prediction on ``--levels`` training levels (the memo cleared per level, so every asked state
is predicted), then predicts every recorded state with ``Senses._predict_jump`` of
``OLD_REV``'s ``envs/platformer/sensors.py`` and of this checkout, alternating ``--rounds``
times. Prints the microseconds per prediction of each (the minimum over rounds), new / old,
and whether the two versions gave the same answer on every state.
"""

from __future__ import annotations

import argparse
import importlib.util
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from types import ModuleType, SimpleNamespace

from evobt.bt import parse
from evobt.envs.episode import run_episode
from evobt.envs.platformer import sensors
from evobt.envs.platformer.env import PlatformerEnv

ROOT = Path(__file__).resolve().parents[1]
TREE = ROOT / "experiments" / "platformer_predictive.bt"


class RecordedWorld(SimpleNamespace):
    """What the prediction reads of a World, copied at the moment it was asked."""

    def velocity_x(self) -> float:
        return self.player.velocity.x


def record(levels: int) -> tuple[sensors.Senses, list[RecordedWorld]]:
    """The senses of a predictive platformer env and the states its predictions were asked
    at, over ``levels`` training levels."""
    env = PlatformerEnv(predictive=True)
    tree = parse(TREE.read_text(encoding="utf-8"), env.vocabulary())
    senses = env._senses
    states: list[RecordedWorld] = []
    real = sensors.Senses._predict_jump

    def capture(self: sensors.Senses) -> bool:
        w = self.world
        vx = w.velocity_x()
        states.append(
            RecordedWorld(
                px=w.px,
                py=w.py,
                player=SimpleNamespace(velocity=SimpleNamespace(x=vx)),
                p=w.p,
                dt=w.dt,
                steps_per_tick=w.steps_per_tick,
                enemies=[
                    SimpleNamespace(x=e.x, y=e.y, speed=e.speed, direction=e.direction)
                    for e in w.enemies
                ],
                grid=self.grid,
            )
        )
        return real(self)

    sensors.Senses._predict_jump = capture  # Senses has slots: the class, for this recording
    try:
        for seed in env.seeds("train", levels):
            senses.jump_memo.clear()
            run_episode(env, tree, seed)
    finally:
        sensors.Senses._predict_jump = real
    return senses, states


def old_module(rev: str, folder: Path) -> ModuleType:
    """``rev``'s ``envs/platformer/sensors.py``, imported as a module of its own."""
    text = subprocess.run(
        ["git", "-C", str(ROOT), "show", f"{rev}:envs/platformer/sensors.py"],
        check=True,
        capture_output=True,
        text=True,
    ).stdout
    path = folder / "old_platformer_sensors.py"
    path.write_text(text, encoding="utf-8")
    spec = importlib.util.spec_from_file_location("old_platformer_sensors", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def predict_all(senses: sensors.Senses, states: list[RecordedWorld], fn) -> tuple[float, list]:
    """Seconds to predict every state with ``fn`` (a ``_predict_jump``), and the answers."""
    answers = []
    real_world, real_grid = senses.world, senses.grid
    t0 = time.perf_counter()
    for w in states:
        senses.world = w
        senses.grid = w.grid
        answers.append(fn(senses))
    seconds = time.perf_counter() - t0
    senses.world, senses.grid = real_world, real_grid
    return seconds, answers


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("old", help="the git revision to compare with, e.g. HEAD~1")
    ap.add_argument("--levels", type=int, default=40)
    ap.add_argument("--rounds", type=int, default=6)
    args = ap.parse_args(argv)
    senses, states = record(args.levels)
    if not states:
        print("no prediction was asked for on these levels", file=sys.stderr)
        return 2
    with tempfile.TemporaryDirectory() as tmp:
        old = old_module(args.old, Path(tmp)).Senses._predict_jump
    new = sensors.Senses._predict_jump
    best = {"old": float("inf"), "new": float("inf")}
    answers = {}
    pairs = (("old", old), ("new", new))
    for r in range(args.rounds):
        for name, fn in pairs if r % 2 == 0 else pairs[::-1]:
            seconds, answers[name] = predict_all(senses, states, fn)
            best[name] = min(best[name], seconds)
    n = len(states)
    print(f"{n} recorded states ({args.levels} levels)")
    for name in ("old", "new"):
        print(f"{name}: {best[name] / n * 1e6:.2f} µs per prediction (best of {args.rounds})")
    print(f"new / old: {best['new'] / best['old']:.3f}")
    same = answers["old"] == answers["new"]
    print("the same answer on every state" if same else "the answers differ")
    return 0 if same else 1


if __name__ == "__main__":
    raise SystemExit(main())
