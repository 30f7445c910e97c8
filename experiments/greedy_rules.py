"""The prototype of the greedy learner (learner.kind = "greedy") on the platformer.

It made results/reference/platformer_greedy_pilot/ and is kept for that; new work uses the
learner (evo/greedy.py and the engine), which adds the beam, screening and restarts.

In the spirit of the greedy learner of Colledanchise, Parasuraman and Ögren (IEEE Trans.
Games 2019): the tree is a decision list ``(? (-> c.. a) ... default)``, grown one edit at a
time. Each step tries every edit of one of these kinds and keeps the best, by mean training
fitness minus ``--parsimony`` per node:

* a new rule ``(-> c a)`` in front, for every condition ``c`` or ``(not c)`` and action ``a``;
* one more condition (or its negation) in front of a rule's action;
* another default action; a rule removed.

It stops when no edit gains more than ``--min-gain``; the returned tree is the step's tree
with the best validation fitness. The training levels are fixed per seed (seed ``s`` takes
the ``s``-th block of ``--train`` training levels), so a seed is a choice of training levels.

    python experiments/greedy_rules.py --seed 0 [--train 12] [--workers 2] [--out DIR]
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

from evobt.bt.nodes import Fallback, Inverter, Leaf, Node, Sequence, size
from evobt.bt.text import to_text
from evobt.envs.episode import run_episode
from evobt.envs.platformer.env import PlatformerEnv
from evobt.evo.backends import make_backend
from evobt.evo.evaluation import EnvSpec, FitnessCache, evaluate_trees

Rule = tuple[tuple[tuple[str, bool], ...], str]  # ((condition, negated), ...), action


def build(rules: tuple[Rule, ...], default: str) -> Node:
    """The decision list as a tree."""
    if not rules:
        return Leaf(default)
    kids: list[Node] = []
    for conds, action in rules:
        parts: list[Node] = [Inverter(Leaf(c)) if neg else Leaf(c) for c, neg in conds]
        kids.append(Sequence((*parts, Leaf(action))))
    return Fallback((*kids, Leaf(default)))


def edits(rules: tuple[Rule, ...], default: str, conditions, actions, max_rules: int):
    """Every one-edit neighbour of the decision list."""
    literals = [(c, neg) for c in conditions for neg in (False, True)]
    if len(rules) < max_rules:
        for lit in literals:
            for a in actions:
                yield ((((lit,), a),) + rules, default)
    for i, (conds, action) in enumerate(rules):
        if len(conds) < 3:
            for lit in literals:
                if lit[0] not in {c for c, _n in conds}:
                    new = (conds + (lit,), action)
                    yield (rules[:i] + (new,) + rules[i + 1 :], default)
        yield (rules[:i] + rules[i + 1 :], default)
    for a in actions:
        if a != default:
            yield (rules, a)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--difficulty", type=int, default=2)
    ap.add_argument("--train", type=int, default=12)
    ap.add_argument("--validation", type=int, default=30)
    ap.add_argument("--test", type=int, default=100)
    ap.add_argument("--parsimony", type=float, default=2.0)
    ap.add_argument("--min-gain", type=float, default=1.0)
    ap.add_argument("--max-steps", type=int, default=12)
    ap.add_argument("--max-rules", type=int, default=3)  # a Fallback holds at most 4 children
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--out", type=Path, default=Path("results/greedy"))
    a = ap.parse_args()
    options = {"difficulty": a.difficulty, "predictive": True}
    env = PlatformerEnv(**options)
    voc = env.vocabulary()
    k = a.train
    train = tuple(env.seeds("train", k * (a.seed + 1))[k * a.seed :])
    val = tuple(env.seeds("validation", a.validation))
    a.out.mkdir(parents=True, exist_ok=True)
    log = []
    start = time.perf_counter()
    evaluations = 0
    spec, cache = EnvSpec.of("platformer", options), FitnessCache()
    # evobt's process backend: its workers die with this script, and its cache skips repeats
    with make_backend("process", workers=a.workers) as backend:

        def fitness(trees: list[Node], seeds: tuple[int, ...]) -> list[float]:
            results, _evals, _hits = evaluate_trees(trees, seeds, spec, backend, cache)
            return [r.fitness for r in results]

        def objective(cands):
            trees = [build(*c) for c in cands]
            fits = fitness(trees, train)
            return [f - a.parsimony * size(t) for f, t in zip(fits, trees, strict=True)]

        current = ((), "move_right")
        (score,) = objective([current])
        evaluations += 1
        best_val = None
        for step in range(a.max_steps + 1):
            tree = build(*current)
            (v,) = fitness([tree], val)
            log.append(
                {
                    "step": step,
                    "tree": to_text(tree),
                    "size": size(tree),
                    "train_objective": score,
                    "validation_fitness": v,
                    "evaluations": evaluations,
                    "seconds": time.perf_counter() - start,
                }
            )
            print(json.dumps(log[-1]), flush=True)
            if best_val is None or v > best_val[0]:
                best_val = (v, current)
            if step == a.max_steps:
                break
            cands = list(dict.fromkeys(edits(*current, voc.conditions, voc.actions, a.max_rules)))
            scores = objective(cands)
            evaluations += len(cands)
            i = max(range(len(cands)), key=scores.__getitem__)
            if scores[i] <= score + a.min_gain:
                break
            current, score = cands[i], scores[i]
        chosen = build(*best_val[1])
        test = env.seeds("test", a.test)
        wins = sum(env.success(run_episode(env, chosen, s).metrics) >= 0.5 for s in test)
    result = {
        "seed": a.seed,
        "tree": to_text(chosen),
        "size": size(chosen),
        "heldout_success": wins / a.test,
        "test_levels": a.test,
        "evaluations": evaluations,
        "seconds": time.perf_counter() - start,
        "steps": log,
    }
    (a.out / f"greedy-seed-{a.seed}.json").write_text(json.dumps(result, indent=2) + "\n")
    print(json.dumps({k: v for k, v in result.items() if k != "steps"}))


if __name__ == "__main__":
    main()
