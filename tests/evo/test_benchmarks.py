"""Smoke tests of the benchmark code behind ``evobt bench``: tiny sizes, no timed assertions."""

from __future__ import annotations

import json
import random

import pytest
from evobt.bt import parse, size
from evobt.envs.fetch.env import FetchEnv
from evobt.envs.platformer.env import PlatformerEnv
from evobt.evo import bench as B
from evobt.evo import runfolder
from evobt.evo.backends import SerialBackend
from evobt.evo.config import resolve
from evobt.evo.engine import Evolution
from evobt.evo.evaluation import cache_key_text


def tiny_fetch_config(init="random", **evaluation):
    ev = {"train_episodes": 1, "test_episodes": 0, "backend": "serial", **evaluation}
    return resolve(
        {
            "name": "tiny",
            "seed": 5,
            "generations": 1,
            "env": {"name": "fetch", "scenario": "basic", "max_steps": 120},
            "population": {"size": 6, "init": init, "seeded_share": 0.5},
            "evaluation": ev,
        }
    )


def test_random_tree_has_exactly_the_asked_size_and_is_seeded():
    for n in (1, 2, 7, 40):
        assert size(B.random_tree(random.Random(n), n)) == n
    assert B.random_tree(random.Random(1), 20) == B.random_tree(random.Random(1), 20)
    with pytest.raises(ValueError, match="n_nodes"):
        B.random_tree(random.Random(0), 0)


def test_runner_rows_compare_the_same_trees():
    pytest.importorskip("py_trees")
    rows = B.bench_runner(quick=True, sizes=(5, 9), n_trees=1)
    assert [r["nodes"] for r in rows] == [5, 9]
    for r in rows:
        assert r["speedup"] == pytest.approx(r["py_trees_us"] / r["runner_us"])
    assert "| 9 |" in B.format_runner_table(rows)


class RecordingBackend(SerialBackend):
    def __init__(self):
        self.tasks = []

    def map(self, tasks, progress=None):
        self.tasks.extend(tasks)
        return super().map(tasks, progress)


@pytest.mark.parametrize("init", ["random", "seeded"])
def test_generation_tasks_are_the_engines_generation_zero(tmp_path, init):
    cfg = tiny_fetch_config(init)
    rec = RecordingBackend()
    run_dir = runfolder.new_run_dir(cfg, tmp_path / "run")
    evo = Evolution(cfg, run_dir, backend=rec, progress=False)
    evo.run(0)
    tasks = B.generation_tasks(cfg)
    assert tasks == rec.tasks
    assert B.generation_tasks(cfg) == tasks  # same config, same tasks
    if init == "seeded":  # the planned tree and its mutants are benchmarked too
        planned = cache_key_text(evo.seed_trees[0])
        assert planned in {t.tree_text for t in tasks}


def test_the_greedy_screen_map_is_the_platformer_defaults_screen_of_its_beam_tree():
    from evobt.evo.config import load_config
    from evobt.evo.genome import to_tree

    cfg = load_config("experiments/platformer.toml", ["evaluation.backend=serial"])
    evo = Evolution(cfg, progress=False)
    assert evo.env_spec == B.greedy_screen_tasks(B.GREEDY_BEAM_TREES[0], limit=1)[0].env
    for text in B.GREEDY_BEAM_TREES:
        beam = [evo.cls(evo.var.genome(parse(text, evo.vocabulary)))]
        candidates, _parents = evo._greedy_candidates(beam)
        tasks = B.greedy_screen_tasks(text)
        assert [t.tree_text for t in tasks] == list(
            dict.fromkeys(cache_key_text(to_tree(c)) for c in candidates)
        )
        assert {len(t.seeds) for t in tasks} == {cfg["learner"]["screen_episodes"]}
    assert len(B.greedy_screen_tasks(B.GREEDY_BEAM_TREES[0], limit=5)) == 5


def test_bench_generation_reports_every_backend_and_identical_results():
    tasks = B.generation_tasks(tiny_fetch_config())[:2]
    out = B.bench_generation(tasks, workers=1, repeats=1, backends=("serial", "process"))
    assert out["tasks"] == 2 and out["episodes"] == 2
    for label in ("serial", "process-1"):
        row = out[label]
        assert row["same_results"] is True
        assert row["evals_per_s"] > 0 and row["cpu_s"] >= 0
        assert len(row["peak_mb"]) == 1 and row["peak_mb"][0] > 1
        assert row["efficiency"] == pytest.approx(row["speedup"])
    with pytest.raises(ValueError, match="unknown backend"):
        B.bench_generation(tasks, backends=("gpu",))
    with pytest.raises(ValueError, match="at least one task"):
        B.bench_generation([], backends=("serial",))


def test_bench_generation_times_a_new_generation_with_its_code_compiled_anew(monkeypatch):
    import evobt.bt.runner_kinds as kinds
    import evobt.evo.backends as backends

    cfg = tiny_fetch_config()
    tasks = B.generation_tasks(cfg)[:2]
    timed = B.generation_tasks(cfg, seed=cfg["seed"] + 1)[:3]
    assert {t.tree_text for t in timed} != {t.tree_text for t in tasks}
    seen, cleared = [], []
    real_eval, real_clear = backends.evaluate_task, kinds.clear_code_cache

    def evaluate(task):
        seen.append(task.tree_text)
        return real_eval(task)

    def clear():
        cleared.append(len(seen))
        real_clear()

    monkeypatch.setattr(backends, "evaluate_task", evaluate)
    monkeypatch.setattr(kinds, "clear_code_cache", clear)
    out = B.bench_generation(tasks, workers=1, repeats=2, backends=("serial",), timed_tasks=timed)
    assert out["tasks"] == 3 and out["episodes"] == 3  # the timed generation's
    assert out["serial"]["evals_per_s"] == pytest.approx(3 / out["serial"]["best_s"])
    texts = [t.tree_text for t in tasks]
    later = [t.tree_text for t in timed]
    assert seen == (texts + later) * 2  # each round: warm on tasks, then the timed map
    assert cleared == [0, 2, 5, 7]  # forgotten before each round and each timed map
    assert out["serial"]["same_results"] is True
    # a timed tree met in the warm-up map is not timed as new
    again = B.bench_generation(
        tasks, workers=1, repeats=1, backends=("serial",), timed_tasks=[*tasks[:1], *timed]
    )
    assert again["tasks"] == 3
    with pytest.raises(ValueError, match="every timed task's tree is in the warm-up map"):
        B.bench_generation(tasks, workers=1, repeats=1, backends=("serial",), timed_tasks=tasks)
    # the ceiling's passes forget the compiled code before each timed pass too
    cleared.clear()
    pid, wall, cpu = B.generation._serial_pass(tasks, 0.0, timed)
    assert cleared and wall > 0 and cpu >= 0


def test_bench_cache_reads_the_runs_log():
    cfg = tiny_fetch_config()
    c = B.bench_cache(cfg, generations=2, backend=SerialBackend())
    assert c["generations"] == 2
    # generation 0 scores every individual: run or found in the cache
    assert c["first_generation_evaluations"] <= cfg["population"]["size"]
    assert c["evaluations"] >= c["first_generation_evaluations"] >= 1
    assert c["hit_rate"] == pytest.approx(c["cache_hits"] / (c["cache_hits"] + c["evaluations"]))


@pytest.mark.parametrize("env_cls", [FetchEnv, PlatformerEnv])
def test_episode_cost_parts_add_up_and_replay_the_same_episode(env_cls):
    env = env_cls()
    tree = parse(
        B.fetch_tree_text("basic") if env_cls is FetchEnv else B.PLATFORMER_MID_TREE,
        env.vocabulary(),
    )
    seed = env.seeds("train", 1)[0]
    original = env.leaves()
    c = B.episode_cost(env, tree, seed)  # raises if the replayed episode differs
    assert c["steps"] > 0 and c["ticks"] > 0 and c["leaf_calls"] >= c["ticks"]
    for k in ("reset", "tree", "leaves", "physics", "env_glue"):
        assert c[k] >= 0
    assert env.leaves() is original  # the recorders are gone again
    br = B.cost_breakdown(env, [tree], [seed])
    assert br["steps_per_episode"] == c["steps"] and br["episodes"] == 1


def test_scaling_and_profile_rows():
    env = FetchEnv(max_steps=80)
    rows = B.tree_size_scaling(env, sizes=(3, 9), n_trees=1)
    assert [r["nodes"] for r in rows] == [3, 9]
    lengths = B.episode_length_scaling((40, 80))
    assert [r["steps"] for r in lengths] == [40, 80]
    prof = B.profile_evaluations(B.generation_tasks(tiny_fetch_config())[:1], top=3)
    assert sum(prof["shares"].values()) == pytest.approx(1.0)
    assert prof["shares"]["physics"] > 0 and len(prof["top"]) == 3


def test_format_report_and_targets_from_a_tiny_report():
    pytest.importorskip("py_trees")
    cfg = tiny_fetch_config()
    tasks = B.generation_tasks(cfg)[:2]
    env = FetchEnv(max_steps=80)
    tree = parse(B.fetch_tree_text("basic"), env.vocabulary())
    gen = B.bench_generation(tasks, workers=1, repeats=1, backends=("serial",))
    gen.update(population=6, train_episodes=1)
    report = {
        "meta": {"quick": True, "cpus": 2, "workers": 1, "load_start": [0, 0, 0], "config": "x"},
        "runner": B.bench_runner(quick=True, sizes=(5,), n_trees=1),
        "platformer": B.bench_platformer(quick=True, n_levels=1),
        "fetch": B.bench_fetch(quick=True, n_seeds=1),
        "generation": {"fetch": gen},
        "cache": B.bench_cache(cfg, generations=1, backend=SerialBackend()),
        "cost": {"fetch": B.cost_breakdown(env, [tree], [0])},
        "profile": B.profile_evaluations(tasks[:1], top=2),
        "scaling": {
            "tree_size": B.tree_size_scaling(env, sizes=(3,), n_trees=1),
            "episode_length": B.episode_length_scaling((40,)),
        },
    }
    report["targets"] = B.targets(report)
    assert set(report["targets"]) == {
        "runner_speedup",
        "platformer_glue_overhead",
        "fetch_glue_overhead",
        "platformer_glue_overhead_in_scene",
        "fetch_glue_overhead_in_scene",
    }
    text = B.format_report(report)
    for heading in ("BT ticks per second", "One generation, fetch", "Fitness cache", "Targets"):
        assert heading in text
    json.dumps(report)  # --json prints it as one object


def test_cli_bench_rejects_negative_workers(capsys):
    from evobt.evo.cli import main

    assert main(["bench", "--workers", "-1"]) == 2
    assert "--workers -1" in capsys.readouterr().err


def test_chunk_size_bounds_the_tail_and_amortises_round_trips():
    from evobt.evo.backends import CHUNK_SECONDS, chunk_size

    assert chunk_size(62, 2) == 1  # unknown task cost: small chunks
    assert chunk_size(1000, 2) == 31
    assert chunk_size(0, 4) == 1
    # tiny tasks: enough work per chunk, but never more than 1/8 of a worker's share
    assert chunk_size(48, 2, 0.003) == 3
    assert chunk_size(10_000, 2, 0.001) == round(CHUNK_SECONDS / 0.001)
    assert chunk_size(64, 2, 1.0) == 1  # long tasks: one each


def test_independent_passes_report_time_per_pass():
    tasks = B.generation_tasks(tiny_fetch_config())[:1]
    ind = B.independent_passes(tasks, 2, min_s=0.01)
    # whether both passes got their own process depends on start-up timing: reported only
    assert isinstance(ind["distinct"], bool) and ind["wall_s"] > 0 and ind["cpu_s"] >= 0
