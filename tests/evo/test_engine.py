import math
import os
import signal
import subprocess
import sys
import time

import pytest
from evobt.bt import parse, size, to_text
from evobt.evo import runfolder
from evobt.evo.checkpoint import load_checkpoint
from evobt.evo.config import ConfigError
from evobt.evo.engine import Evolution
from evobt.evo.evaluation import EvaluationError

from .helpers import log_without_time, run_toy, toy_config


def test_run_folder_holds_config_log_best_tree_hall_of_fame_and_checkpoint(tmp_path):
    d = run_toy(tmp_path)
    for name in ("config.toml", "log.csv", "best.bt", "hall_of_fame.csv", "checkpoint.json"):
        assert (d / name).is_file(), name
    rows = runfolder.read_log(d)
    assert [r["generation"] for r in rows] == [0, 1, 2, 3, 4]
    best = parse((d / "best.bt").read_text())  # the best tree is readable text
    simpler = parse((d / "best_simplified.bt").read_text())
    assert size(simpler) <= size(best)
    assert not math.isnan(rows[-1]["heldout_best"])


def test_elitism_keeps_the_best_fitness_from_getting_worse(tmp_path):
    d = run_toy(tmp_path, generations=8, variation__mutation_prob=1.0)
    best = [r["best_objective"] for r in runfolder.read_log(d)]
    assert all(b2 >= b1 for b1, b2 in zip(best, best[1:], strict=False))


def test_same_config_and_seed_give_the_same_log_on_every_backend(tmp_path):
    serial = run_toy(tmp_path, "serial")
    process = run_toy(tmp_path, "process", evaluation__backend="process", evaluation__workers=2)
    dask = run_toy(tmp_path, "dask", evaluation__backend="dask", evaluation__workers=2)
    assert log_without_time(serial) == log_without_time(process) == log_without_time(dask)
    assert (serial / "best.bt").read_text() == (dask / "best.bt").read_text()


@pytest.mark.parametrize("start_method", ["fork", "forkserver", "spawn"])
def test_the_process_backend_runs_with_every_start_method_the_config_accepts(
    tmp_path, start_method
):
    serial = run_toy(tmp_path, "serial", generations=2)
    process = run_toy(
        tmp_path,
        start_method,
        generations=2,
        evaluation__backend="process",
        evaluation__workers=2,
        evaluation__start_method=start_method,
    )
    assert log_without_time(process) == log_without_time(serial)


def test_another_seed_gives_another_run(tmp_path):
    a = run_toy(tmp_path, "a")
    b = run_toy(tmp_path, "b", seed=4)
    assert log_without_time(a) != log_without_time(b)


def test_resume_from_a_checkpoint_ends_like_the_run_left_alone(tmp_path):
    whole = run_toy(tmp_path, "whole", generations=6)
    part = run_toy(tmp_path, "part", generations=2)
    assert load_checkpoint(part)["generation"] == 2
    Evolution.resume(part, progress=False).run(6)
    assert log_without_time(part) == log_without_time(whole)
    assert (part / "best.bt").read_text() == (whole / "best.bt").read_text()
    assert (part / "hall_of_fame.csv").read_text() == (whole / "hall_of_fame.csv").read_text()


def test_resume_after_sigkill_ends_like_the_run_left_alone(tmp_path):
    whole = run_toy(tmp_path, "whole", generations=6, env__delay=0.002)
    cfg_path = tmp_path / "slow.toml"
    cfg_path.write_text(
        'name = "slow"\nseed = 3\ngenerations = 6\n[env]\nname = "toy_env:ToyEnv"\n'
        'delay = 0.002\n[population]\nsize = 16\n[evaluation]\nbackend = "serial"\n'
        "test_episodes = 2\ntrain_episodes = 2\n"
    )
    out = tmp_path / "killed"
    proc = subprocess.Popen(
        [sys.executable, "-m", "evobt.evo.cli", "run", str(cfg_path), "--out", str(out), "-q"],
        env=os.environ.copy(),
        stderr=subprocess.DEVNULL,
        stdout=subprocess.DEVNULL,
    )
    deadline = time.time() + 60
    while time.time() < deadline:
        try:
            if load_checkpoint(out)["generation"] >= 2:
                break
        except (FileNotFoundError, EOFError):
            pass
        time.sleep(0.01)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    assert load_checkpoint(out)["generation"] < 6, "the run finished before it was killed"
    Evolution.resume(out, progress=False).run()
    assert log_without_time(out) == log_without_time(whole)
    assert (out / "best.bt").read_text() == (whole / "best.bt").read_text()


def test_fixed_seeds_let_the_cache_skip_repeated_trees(tmp_path):
    cfg = toy_config(generations=6)
    d = runfolder.new_run_dir(cfg, tmp_path / "c")
    evo = Evolution(cfg, d, progress=False)
    calls = []
    from evobt.evo.backends import SerialBackend

    class Counting(SerialBackend):
        def map(self, tasks, progress=None):
            calls.extend((t.tree_text, t.seeds) for t in tasks)
            return super().map(tasks, progress)

    evo.backend = Counting()
    evo.run()
    rows = runfolder.read_log(d)
    assert sum(r["cache_hits"] for r in rows) > 0
    # a tree is never sent twice for the same seeds: the cache answered instead
    assert len(calls) == len(set(calls)) == len(evo.cache.entries)
    assert sum(r["evaluations"] for r in rows) <= len(calls)


def test_an_exception_in_an_evaluation_stops_the_run_naming_the_tree(tmp_path):
    ok = run_toy(tmp_path, "ok", generations=1)
    assert ok.is_dir()
    cfg = toy_config(env__fail_on="jump", generations=3)
    d = runfolder.new_run_dir(cfg, tmp_path / "bad")
    with pytest.raises(EvaluationError) as info:
        Evolution(cfg, d, progress=False).run()
    assert "jump" in info.value.tree_text
    assert "jump exploded" in str(info.value)
    saved = (d / "failed_tree.bt").read_text()
    assert "jump" in saved
    assert "jump exploded" in (d / "failure.txt").read_text()


def test_run_folder_is_never_silently_overwritten(tmp_path):
    cfg = toy_config()
    a = runfolder.new_run_dir(cfg, None, tmp_path)
    b = runfolder.new_run_dir(cfg, None, tmp_path)
    assert a != b and a.name == "toy" and b.name == "toy-2"
    (a / "x").write_text("keep")
    with pytest.raises(FileExistsError, match="resume"):
        runfolder.new_run_dir(cfg, a)


def test_seeded_population_starts_with_the_planned_tree(tmp_path):
    d = run_toy(tmp_path, generations=0, population__init="seeded")
    state = load_checkpoint(d)
    assert state["seed_trees"] == [
        "(? at_goal (-> (? door_open (-> (? has_key get_key) open_door)) move))"
    ]
    texts = [t for t, *_ in state["population"]]
    assert state["seed_trees"][0] in texts
    # the plan reaches the goal area, which random trees of generation 0 rarely do
    assert runfolder.read_log(d)[0]["best_fitness"] > 10


def test_keep_planned_keeps_the_plan_in_every_generation(tmp_path):
    d = run_toy(
        tmp_path,
        generations=4,
        population__init="seeded",
        population__keep_planned=True,
        selection__elites=0,
    )
    state = load_checkpoint(d)
    texts = [t for t, *_ in state["population"]]
    assert state["seed_trees"][0] in texts


def test_seed_trees_from_files_join_the_first_population(tmp_path):
    tree = tmp_path / "mine.bt"
    tree.write_text("(-> get_key open_door (? wall_ahead move) jump)\n")
    d = run_toy(
        tmp_path,
        generations=0,
        population__init="seeded",
        population__seed_trees=["plan", str(tree)],
        population__seeded_share=0.5,
    )
    texts = [t for t, *_ in load_checkpoint(d)["population"]]
    assert "(-> get_key open_door (? wall_ahead move) jump)" in texts
    assert load_checkpoint(d)["seed_trees"][1] == texts[1]


def test_a_bad_seed_tree_is_a_config_error_naming_the_key_and_the_leaf(tmp_path):
    tree = tmp_path / "bad.bt"
    tree.write_text("(-> get_kye move)\n")
    with pytest.raises(
        ConfigError,
        match=r"population.seed_trees entry .*bad.bt:1:5: unknown leaf "
        r"'get_kye': did you mean 'get_key'",
    ):
        run_toy(tmp_path, population__init="seeded", population__seed_trees=[str(tree)])


def test_nsga2_mode_writes_a_pareto_front_of_fitness_against_size(tmp_path):
    d = run_toy(tmp_path, generations=3, selection__mode="nsga2")
    lines = (d / "pareto.csv").read_text().strip().splitlines()
    assert lines[0].startswith("rank,fitness")
    rows = [line.split(",") for line in lines[1:]]
    sizes = [int(r[3]) for r in rows]
    fits = [float(r[1]) for r in rows]
    # along a Pareto front a bigger tree must be strictly fitter
    pairs = sorted(zip(sizes, fits, strict=True))
    assert all(f2 > f1 for (s1, f1), (s2, f2) in zip(pairs, pairs[1:], strict=False) if s2 > s1)


def test_nsga2_runs_resume_like_the_run_left_alone(tmp_path):
    whole = run_toy(tmp_path, "whole", generations=5, selection__mode="nsga2")
    part = run_toy(tmp_path, "part", generations=2, selection__mode="nsga2")
    Evolution.resume(part, progress=False).run(5)
    assert log_without_time(part) == log_without_time(whole)
    assert (part / "pareto.csv").read_text() == (whole / "pareto.csv").read_text()


def test_rotating_seeds_remeasure_nsga2_parents_too(tmp_path):
    fixed = run_toy(tmp_path, "fixed", generations=3, selection__mode="nsga2")
    rotate = run_toy(
        tmp_path, "rotate", generations=3, selection__mode="nsga2", evaluation__seed_policy="rotate"
    )
    size = 16
    rows = runfolder.read_log(rotate)
    # parents and offspring are all scored on the new seeds (duplicates are cache hits)
    assert all(r["evaluations"] + r["cache_hits"] == 2 * size for r in rows[1:])
    assert any(r["evaluations"] + r["cache_hits"] < 2 * size for r in runfolder.read_log(fixed)[1:])


def test_a_seed_tree_over_the_limits_is_a_config_error(tmp_path):
    with pytest.raises(ConfigError, match=r"seed_trees entry 'plan'.*max_size = 5"):
        run_toy(tmp_path, population__init="seeded", variation__max_size=5)
    bad = tmp_path / "cond_last.bt"
    bad.write_text("(-> move at_goal)\n")
    with pytest.raises(ConfigError, match="no Sequence ending in a condition"):
        run_toy(tmp_path, population__init="seeded", population__seed_trees=[str(bad)])


def test_keep_planned_recognises_a_wide_seed_tree_in_the_population(tmp_path):
    wide = tmp_path / "wide.bt"
    wide.write_text("(-> get_key open_door move move jump)\n")
    d = run_toy(
        tmp_path,
        generations=3,
        population__init="seeded",
        population__seed_trees=[str(wide)],
        population__keep_planned=True,
    )
    texts = [t for t, *_ in load_checkpoint(d)["population"]]
    assert texts.count("(-> get_key open_door move (-> move jump))") >= 1


def test_resume_of_a_run_killed_before_its_first_checkpoint_starts_over(tmp_path):
    whole = run_toy(tmp_path, "whole", generations=2)
    cfg = toy_config(generations=2)
    d = runfolder.new_run_dir(cfg, tmp_path / "early")  # config.toml, no checkpoint yet
    Evolution.resume(d, progress=False).run()
    assert log_without_time(d) == log_without_time(whole)


@pytest.mark.parametrize("content", [b"", b"garbage", b"\x80\x04]\x94.", b"\x80\x04}\x94."])
def test_a_damaged_checkpoint_is_reported_naming_the_file(tmp_path, content):
    d = run_toy(tmp_path, generations=1)
    (d / "checkpoint.json").write_bytes(content)
    with pytest.raises(ValueError, match=r"checkpoint\.json"):
        Evolution.resume(d, progress=False)


def test_run_files_are_readable_by_others(tmp_path):
    d = run_toy(tmp_path, generations=0)
    assert (d / "log.csv").stat().st_mode & 0o044 == 0o044


def test_the_engine_offers_the_planned_tree_of_each_achievable_condition_as_a_guard(tmp_path):
    evo = Evolution(toy_config(), tmp_path / "g")
    texts = [to_text(g) for g in evo.var.guards]
    assert texts == [
        "(? at_goal (-> (? door_open (-> (? has_key get_key) open_door)) move))",
        "(? has_key get_key)",
        "(? door_open (-> (? has_key get_key) open_door))",
    ]


def test_run_folder_check_names_the_missing_file_and_the_runs_inside(tmp_path):
    from evobt.evo.runfolder import LOG, RunFolder

    (tmp_path / "study" / "run-1").mkdir(parents=True)
    (tmp_path / "study" / "run-1" / LOG).write_text("generation\n")
    with pytest.raises(FileNotFoundError) as e:
        RunFolder(tmp_path / "study").require(LOG, made_by=True, hint=True)
    msg = str(e.value)
    assert "no log.csv; is this an evobt run folder (made by 'evobt run')?" in msg
    assert "run-1" in msg


def test_an_evolution_without_a_folder_runs_and_writes_nothing(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    cfg = toy_config(generations=1)
    evo = Evolution(cfg, progress=False)
    assert evo.run() is None
    assert evo.generation == 1 and list(tmp_path.iterdir()) == []


def test_a_run_continued_past_its_generations_says_so_in_its_config_and_a_kill_keeps_it(
    tmp_path, monkeypatch
):
    import tomllib

    whole = run_toy(tmp_path, "whole", generations=6)
    d = run_toy(tmp_path, "part", generations=4)  # the config's 4
    real = Evolution._next_generation

    def killed_at_5(self):
        if self.generation == 5:
            raise KeyboardInterrupt
        real(self)

    monkeypatch.setattr(Evolution, "_next_generation", killed_at_5)
    with pytest.raises(KeyboardInterrupt):
        Evolution.resume(d, progress=False).run(6)  # resume --generations 6, then a kill
    monkeypatch.setattr(Evolution, "_next_generation", real)
    assert tomllib.loads((d / "config.toml").read_text())["generations"] == 6
    Evolution.resume(d, progress=False).run()  # a plain resume goes on to 6
    assert log_without_time(d) == log_without_time(whole)
