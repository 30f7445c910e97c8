"""Engine contracts that a planted bug once slipped past (issue 17): the fitness cache keys on
the episode seeds, ``population.seeded_share`` decides how many seeded individuals there are,
the elites' trees are in the next generation, and held-out seeds never meet training seeds."""

from __future__ import annotations

import pytest
from evobt.bt import parse, to_text
from evobt.evo.backends import SerialBackend
from evobt.evo.engine import Evolution
from evobt.evo.evaluation import (
    EnvSpec,
    EvalTask,
    EvaluationError,
    FitnessCache,
    evaluate_groups,
    evaluate_task,
    evaluate_trees,
)
from evobt.evo.genome import to_tree
from evobt.evo.seeding import planned_tree

from .helpers import toy_config


class Recording(SerialBackend):
    """A serial backend that keeps every task it was sent."""

    def __init__(self):
        self.tasks: list[EvalTask] = []

    def map(self, tasks, progress=None):
        self.tasks.extend(tasks)
        return super().map(tasks, progress)


TOY = EnvSpec.of("toy_env:ToyEnv", {})
# moves right until the first wall: how far it gets depends on the episode's walls (its seed)
WALL_BOUND = parse("(-> get_key open_door move)")


# --- the fitness cache ---------------------------------------------------------------------


def test_the_cache_never_answers_for_other_episode_seeds():
    cache, backend = FitnessCache(), Recording()
    (on_a,), _, _ = evaluate_trees([WALL_BOUND], [0, 1], TOY, backend, cache)
    (on_b,), evals, hits = evaluate_trees([WALL_BOUND], [5, 6], TOY, backend, cache)
    direct = evaluate_task(EvalTask(TOY, to_text(WALL_BOUND), (5, 6)))
    assert on_a.fitness != direct.fitness  # the seeds matter for this tree
    assert (evals, hits) == (1, 0)
    assert [t.seeds for t in backend.tasks] == [(0, 1), (5, 6)]
    assert on_b.fitness == direct.fitness and on_b.per_episode == direct.per_episode
    (again,), evals, hits = evaluate_trees([WALL_BOUND], [0, 1], TOY, backend, cache)
    assert (evals, hits) == (0, 1) and again.fitness == on_a.fitness


def test_groups_on_their_own_seeds_go_to_the_backend_in_one_map_and_score_as_one_by_one():
    other = parse("(-> move move)")
    groups = [([WALL_BOUND, other], [0, 1]), ([other, WALL_BOUND, other], [5, 6])]
    cache, calls = FitnessCache({}), []

    class Counting(Recording):
        def map(self, tasks, progress=None):
            calls.append(len(tasks))
            return super().map(tasks, progress)

    got, evals, hits = evaluate_groups(groups, TOY, Counting(), cache)
    assert calls == [4] and evals == [2, 2] and hits == 1  # the repeated tree is a hit
    for (trees, seeds), results in zip(groups, got, strict=True):
        alone, _e, _h = evaluate_trees(trees, seeds, TOY, Recording(), FitnessCache())
        assert [r.per_episode for r in results] == [r.per_episode for r in alone]
    _got, evals, hits = evaluate_groups(groups, TOY, Counting(), cache)
    assert calls == [4] and evals == [0, 0] and hits == 5  # all cached: no map at all


def test_with_rotating_seeds_every_fitness_is_that_of_the_generations_own_episodes(tmp_path):
    cfg = toy_config(generations=4, evaluation__seed_policy="rotate", selection__parsimony=0.0)
    evo = Evolution(cfg, backend=SerialBackend(), progress=False)
    evo.run()
    seeds = tuple(evo.train_seeds(evo.generation))
    assert seeds != tuple(evo.train_seeds(0))
    for ind in evo.population:
        expected = evaluate_task(EvalTask(evo.env_spec, to_text(to_tree(ind)), seeds))
        assert ind.task_fitness == expected.fitness
        assert ind.fitness.values[0] == expected.fitness


# --- seeding -------------------------------------------------------------------------------


@pytest.mark.parametrize(("share", "n_seeded"), [(0.0, 1), (0.25, 4), (0.5, 8), (1.0, 16)])
def test_seeded_share_decides_how_many_individuals_are_the_seed_and_its_mutants(share, n_seeded):
    cfg = toy_config(population__init="seeded", population__seeded_share=share)
    evo = Evolution(cfg, progress=False)
    mutants = set()
    mutate = evo.var.mutate

    def recording_mutate(g):
        child, op = mutate(g)
        mutants.add(to_text(to_tree(child)))
        return child, op

    evo.var.mutate = recording_mutate
    texts = [to_text(to_tree(g)) for g in evo.initial_population()]
    assert len(texts) == 16
    assert texts[0] == to_text(evo.seed_trees[0])
    assert all(t in mutants for t in texts[1:n_seeded])  # mutants of the seed tree
    assert not any(t in mutants for t in texts[n_seeded:])  # random genomes


# --- elitism -------------------------------------------------------------------------------


def test_the_elites_trees_and_scores_are_in_the_next_generation():
    cfg = toy_config(
        generations=5,
        selection__elites=3,
        variation__mutation_prob=1.0,
        variation__crossover_prob=1.0,
    )
    evo = Evolution(cfg, backend=SerialBackend(), progress=False)
    evo.run(0)
    for g in range(1, 6):
        ranked = sorted(evo.population, key=lambda i: i.fitness.values[0], reverse=True)
        elites = [(to_text(to_tree(i)), i.fitness.values) for i in ranked[:3]]
        evo.run(g)
        after = [(to_text(to_tree(i)), i.fitness.values) for i in evo.population]
        for elite in elites:
            assert elite in after, f"generation {g} lost the elite {elite}"


# --- held-out seeds ------------------------------------------------------------------------


ENVS = [
    {"name": "toy_env:ToyEnv"},
    {"name": "platformer"},
    {"name": "fetch", "scenario": "basic"},
]


@pytest.mark.parametrize("policy", ["fixed", "rotate"])
@pytest.mark.parametrize("env", ENVS, ids=lambda e: e["name"])
def test_the_engines_held_out_seeds_are_never_training_seeds(env, policy):
    cfg = toy_config(
        env=env,
        generations=100,
        evaluation__seed_policy=policy,
        evaluation__train_episodes=3,
        evaluation__test_episodes=5,
    )
    evo = Evolution(cfg, progress=False)
    held_out = set(evo.test_seeds)
    assert len(held_out) == 5
    for g in range(cfg["generations"] + 1):
        train = evo.train_seeds(g)
        assert len(set(train)) == 3
        assert not held_out & set(train), f"generation {g} trains on held-out seeds"


@pytest.mark.parametrize("policy", ["fixed", "rotate"])
def test_a_run_scores_the_held_out_seeds_only_for_the_held_out_column(policy):
    cfg = toy_config(generations=3, evaluation__seed_policy=policy)
    backend = Recording()
    evo = Evolution(cfg, backend=backend, progress=False)
    evo.run()
    held_out = tuple(evo.test_seeds)
    train = {tuple(evo.train_seeds(g)) for g in range(4)}
    used = {t.seeds for t in backend.tasks}
    assert held_out in used and used <= train | {held_out}
    assert not set(held_out) & {s for seeds in train for s in seeds}
    # the held-out column is the best tree's score on those seeds
    best = to_text(to_tree(evo.best()))
    assert evo.logbook[-1]["heldout_best"] == evaluate_task(EvalTask(TOY, best, held_out)).fitness


# --- survivors of mutation testing (docs/testing.md) -----------------------------------------


def test_an_evaluation_reports_its_episodes_steps_metrics_and_time():
    res = evaluate_task(EvalTask(TOY, to_text(WALL_BOUND), (0, 1, 2)))
    assert res.error is None and res.episodes == 3 and len(res.per_episode) == 3
    assert res.fitness == pytest.approx(sum(res.per_episode) / 3)
    # the toy env counts one physics step per tick: steps is the sum over the episodes
    assert res.steps == round(res.metrics["physics_steps"] * 3) > 0
    assert res.seconds > 0


def test_the_cache_counts_hits_and_misses_over_all_calls():
    cache, backend = FitnessCache(), Recording()
    evaluate_trees([WALL_BOUND, WALL_BOUND], [0], TOY, backend, cache)  # 1 miss, 1 duplicate
    evaluate_trees([WALL_BOUND], [0], TOY, backend, cache)  # 1 hit
    evaluate_trees([WALL_BOUND], [1], TOY, backend, cache)  # 1 miss
    assert (cache.hits, cache.misses, len(cache)) == (2, 2, 2)


def test_an_evaluation_error_names_the_tree_the_seeds_and_the_last_traceback_line():
    tb = 'Traceback (most recent call last):\n  File "x.py", line 1\nRuntimeError: jump exploded\n'
    err = EvaluationError("(-> a jump)", (3, 4), tb)
    assert (
        str(err)
        == "evaluation of tree (-> a jump) on seeds [3, 4] failed: RuntimeError: jump exploded"
    )
    assert str(EvaluationError("a", (1,), "  ")).endswith("failed: unknown error")


def test_plan_max_depth_bounds_the_planned_seed_tree():
    from toy_env import ToyEnv

    env = ToyEnv()
    assert to_text(planned_tree(env, 1)) == "(? at_goal (-> door_open move))"
    assert (
        to_text(planned_tree(env, 2))
        == "(? at_goal (-> (? door_open (-> has_key open_door)) move))"
    )
