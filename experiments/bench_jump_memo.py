"""Benchmark: a greedy step's platformer episodes with and without the jump prediction's memo.

Run: ``python experiments/bench_jump_memo.py [--neighbours 300] [--levels 4] [--repeat 2]``.
The workload is what a greedy step screens: the first ``--neighbours`` one-edit neighbours of
a learned decision list (``--tree``, default the platformer study's seed-7 tree), each played on
the first ``--levels`` training levels of the platformer default's env (difficulty 2, 3x3
field, predictive conditions). Both ways run side by side in one process, alternating, best of
``--repeat`` rounds:

* memo: ``jump_lands_safe`` as it is, answers remembered by the prediction's inputs;
* plain: the same with a memo that keeps nothing, so every period predicts again.

Both must give the same fitness on every episode (checked). Printed: episodes, predictions
asked for and computed, seconds each way and the ratio.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from evobt.bt import load
from evobt.envs.episode import run_episode
from evobt.envs.platformer.env import PlatformerEnv
from evobt.envs.platformer.sensors import Senses
from evobt.evo.greedy import neighbours

ROOT = Path(__file__).resolve().parents[1]
TREE = ROOT / "results/reference/platformer_failures_study/platformer_failures/seed-7/best.bt"


class _Forget(dict):
    """A memo that remembers nothing."""

    def __setitem__(self, key: object, value: object) -> None:
        pass


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tree", type=Path, default=TREE)
    ap.add_argument("--neighbours", type=int, default=300)
    ap.add_argument("--levels", type=int, default=4)
    ap.add_argument("--repeat", type=int, default=2)
    args = ap.parse_args(argv)
    env = PlatformerEnv(difficulty=2, field=3, predictive=True)
    tree = load(args.tree)
    trees = neighbours(tree, env.vocabulary(), max_rules=5, max_conditions=3, last_rule=True)
    trees = trees[: args.neighbours]
    seeds = env.seeds("train", args.levels)
    computed = [0]
    predict = Senses._predict_jump

    def counted(self: Senses) -> bool:
        computed[0] += 1
        return predict(self)

    Senses._predict_jump = counted
    try:
        best: dict[str, float] = {}
        results: dict[str, list[float]] = {}
        asked = 0
        for _ in range(args.repeat):
            for way in ("plain", "memo"):
                env._senses.jump_memo = _Forget() if way == "plain" else {}
                computed[0] = 0
                t = time.perf_counter()
                results[way] = [run_episode(env, t_, s).fitness for t_ in trees for s in seeds]
                best[way] = min(best.get(way, float("inf")), time.perf_counter() - t)
                if way == "plain":
                    asked = computed[0]
                else:
                    kept = computed[0]
    finally:
        Senses._predict_jump = predict
    if results["plain"] != results["memo"]:
        raise SystemExit("the memo changed a fitness")
    print(f"{len(results['memo'])} episodes ({len(trees)} neighbours x {len(seeds)} levels)")
    print(f"predictions asked for {asked}, computed with the memo {kept}")
    print(
        f"plain {best['plain']:.2f} s, memo {best['memo']:.2f} s, "
        f"ratio {best['memo'] / best['plain']:.2f}"
    )


if __name__ == "__main__":
    main()
