"""How often does the platformer's ``jump_lands_safe`` agree with the physics?

Plays a tree on held-out levels; every third control period on the ground it asks the
condition, then replays the jump in a second env restored from a snapshot (``jump_right`` held
in the air, then ``move_right`` for 5 control periods, 0.33 s, after landing) and records
whether the player survived. Prints the confusion
counts (predicted safe / unsafe x survived / died).

    python experiments/platformer_prediction_check.py [--tree T] [--levels N] [--difficulty D]
"""

from __future__ import annotations

import argparse
import collections
from pathlib import Path

from evobt.bt.runner import Runner
from evobt.bt.text import parse
from evobt.envs.platformer.env import PlatformerEnv

HERE = Path(__file__).resolve().parent


def jump_survives(probe: PlatformerEnv, snap: tuple) -> bool:
    """Restore ``snap`` into ``probe``, take off with jump_right and hold it in the air, then
    walk on (move_right: holding jump_right on the ground would jump again) until 5 periods
    after landing; whether the player is still alive."""
    probe.restore(snap)
    leaves = probe.leaves()
    jump, walk = leaves["jump_right"], leaves["move_right"]
    jump()
    done = probe.advance()
    landed = None
    for k in range(60):
        if done:
            break
        if landed is None and probe.world.on_ground:
            landed = k
        if landed is not None and k - landed >= 5:
            break
        (jump if landed is None else walk)()
        done = probe.advance()
    return not probe.world.dead


def confusion(tree_text: str, levels: int, difficulty: int) -> collections.Counter:
    env = PlatformerEnv(difficulty=difficulty, predictive=True)
    probe = PlatformerEnv(difficulty=difficulty, predictive=True)
    tree = parse(tree_text, env.vocabulary())
    counts: collections.Counter = collections.Counter()
    for seed in env.seeds("test", levels):
        env.reset(seed=seed)
        runner = Runner(tree, env.leaves())
        period = 0
        while True:
            if env.world.on_ground and period % 3 == 0:
                said = env.leaves()["jump_lands_safe"]()
                counts[(said, jump_survives(probe, env.snapshot()))] += 1
            runner.tick()
            period += 1
            if env.advance():
                break
    return counts


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tree", default=str(HERE / "platformer_predictive.bt"))
    ap.add_argument("--levels", type=int, default=30)
    ap.add_argument("--difficulty", type=int, default=2)
    args = ap.parse_args()
    c = confusion(Path(args.tree).read_text(), args.levels, args.difficulty)
    total = sum(c.values())
    agree = c[(True, True)] + c[(False, False)]
    print(f"states {total}  agreement {agree / total:.3f}")
    print(f"  said safe:   survived {c[(True, True)]:5d}  died {c[(True, False)]:5d}")
    print(f"  said unsafe: survived {c[(False, True)]:5d}  died {c[(False, False)]:5d}")


if __name__ == "__main__":
    main()
