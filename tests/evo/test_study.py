import csv
import math
from pathlib import Path

import pytest
from evobt.evo.analysis.study import RunRow, plan_study, run_study, summarise, to_markdown
from evobt.evo.cli import main

from .helpers import log_without_time

CONFIG = """
name = "{name}"
seed = {seed}
generations = {generations}
[env]
name = "toy_env:ToyEnv"
[population]
size = {size}
[evaluation]
backend = "process"
train_episodes = 1
test_episodes = 2
"""


def write_config(folder, name, seed=5, generations=1, size=8):
    path = folder / f"{name}.toml"
    path.write_text(CONFIG.format(name=name, seed=seed, generations=generations, size=size))
    return path


def row(label, to_threshold, best=1.0):
    return RunRow(label, 0, "x", 1, 10.0, to_threshold, best, best, 3.0, 0.1)


def test_plan_gives_seed_plus_i_and_serial_evaluation(tmp_path):
    cfg = write_config(tmp_path, "a", seed=7)
    specs = plan_study([cfg], 3, tmp_path / "study")
    assert [s.seed for s in specs] == [7, 8, 9]
    assert [s.run_dir for s in specs] == [
        str(tmp_path / "study" / "a" / f"seed-{i}") for i in (7, 8, 9)
    ]
    assert all('evaluation.backend="serial"' in s.overrides for s in specs)


def test_median_evaluations_to_threshold_counts_unreached_runs_as_late():
    rows = [row("a", 10.0), row("a", 30.0), row("a", math.nan), row("b", 5.0), row("b", math.nan)]
    rows += [row("b", math.nan)]
    s = {r["config"]: r for r in summarise(rows, 1.0)}
    assert s["a"]["median_evaluations_to_threshold"] == 30.0
    assert s["a"]["reached"] == 2
    assert math.isnan(s["b"]["median_evaluations_to_threshold"])  # 2 of 3 never reached it
    md = to_markdown(summarise(rows, 1.0), 1.0)
    assert "| `a` | 3 | 30 (2/3)" in md
    assert "| `b` | 3 | not reached (1/3)" in md


def test_study_writes_runs_plots_and_tables_and_continues(tmp_path, capsys):
    a = write_config(tmp_path, "small", size=8)
    b = write_config(tmp_path, "bigger", size=12)
    out = tmp_path / "study"
    args = ["study", str(a), str(b), "--seeds", "2", "--out", str(out), "--workers", "1"]
    assert main([*args, "--threshold", "5"]) == 0
    printed = capsys.readouterr().out
    assert "`small`" in printed and "`bigger`" in printed
    for name in (
        "fitness_generation.png",
        "fitness_evaluations.png",
        "runs.csv",
        "summary.csv",
        "summary.md",
        "study.json",
    ):
        assert (out / name).is_file(), name
    with open(out / "runs.csv", newline="") as f:
        runs = list(csv.DictReader(f))
    assert [(r["label"], r["seed"]) for r in runs] == [
        ("small", "5"),
        ("small", "6"),
        ("bigger", "5"),
        ("bigger", "6"),
    ]
    with open(out / "summary.csv", newline="") as f:
        summary = list(csv.DictReader(f))
    assert [s["config"] for s in summary] == ["small", "bigger"]
    assert all(s["runs"] == "2" and s["generations"] == "1" for s in summary)
    first = log_without_time(out / "small" / "seed-5")
    # running the study again with more generations continues the runs from their checkpoints
    assert main([*args, "--generations", "2", "-q"]) == 0
    again = log_without_time(out / "small" / "seed-5")
    assert again[: len(first)] == first and len(again) == len(first) + 1


def test_parallel_study_gives_the_same_runs_as_a_serial_one(tmp_path):
    cfg = write_config(tmp_path, "toy", size=8)
    serial = run_study([cfg], 2, tmp_path / "serial", workers=1)
    parallel = run_study([cfg], 2, tmp_path / "parallel", workers=2)
    for s, p in zip(serial.runs, parallel.runs, strict=True):
        assert Path(p.run_dir).parent.parent.name == "parallel"
        assert log_without_time(Path(s.run_dir)) == log_without_time(Path(p.run_dir))
        best = [(Path(r.run_dir) / "best.bt").read_text() for r in (s, p)]
        assert best[0] == best[1]


@pytest.mark.parametrize(
    ("setup", "message"),
    [
        ("missing", "no such config file"),
        ("duplicate", "are both named 'dup'"),
    ],
)
def test_bad_study_inputs_give_clear_errors(tmp_path, capsys, setup, message):
    if setup == "missing":
        configs = [str(tmp_path / "nope.toml")]
    else:
        (tmp_path / "x").mkdir()
        configs = [str(write_config(tmp_path, "dup")), str(write_config(tmp_path / "x", "dup"))]
    assert main(["study", *configs, "--seeds", "1", "--out", str(tmp_path / "s")]) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err


def test_zero_seeds_is_refused(tmp_path):
    with pytest.raises(SystemExit) as e:
        main(["study", "a.toml", "--seeds", "0"])
    assert e.value.code == 2


def test_a_reference_tree_of_another_env_is_refused_before_any_run(tmp_path, capsys):
    cfg = write_config(tmp_path, "ref")
    out = tmp_path / "s"
    args = ["study", str(cfg), "--seeds", "1", "--out", str(out), "--success-episodes", "2"]
    assert main([*args, "--reference", "(-> enemy_in_cell_13 move)"]) == 2
    err = capsys.readouterr().err
    assert "--reference: leaf 'enemy_in_cell_13'" in err and "Traceback" not in err
    assert not (out / "ref").exists()  # refused before the runs, not after them


def _study_args(cfg, out, *more):
    return ["study", str(cfg), "--seeds", "1", "--out", str(out), "--workers", "1", "-q", *more]


def test_a_study_killed_in_a_runs_first_generation_continues_when_run_again(tmp_path):
    from evobt.evo.runfolder import RunFolder

    cfg = write_config(tmp_path, "toy", size=8, generations=2)
    assert main(_study_args(cfg, tmp_path / "whole")) == 0
    out = tmp_path / "killed"
    assert main(_study_args(cfg, out)) == 0
    run = out / "toy" / "seed-5"
    # as a kill leaves it in generation 0: the config written, the first checkpoint not yet
    # (first with nothing else, then with generation 0 logged)
    for keep in ((), ("log.csv", "best.bt")):
        for p in run.iterdir():
            if p.name not in ("config.toml", ".evobt.lock", *keep):
                p.unlink()
        if keep:
            (run / "log.csv").write_text(
                "\n".join((run / "log.csv").read_text().splitlines()[:2]) + "\n"
            )
        assert RunFolder(run).in_first_generation()
        assert main(_study_args(cfg, out)) == 0
        assert log_without_time(run) == log_without_time(tmp_path / "whole" / "toy" / "seed-5")


def test_a_study_run_again_with_other_settings_is_refused_naming_the_folder(tmp_path, capsys):
    cfg = write_config(tmp_path, "toy", size=8)
    out = tmp_path / "study"
    assert main(_study_args(cfg, out)) == 0
    record = (out / "study.json").read_text()
    capsys.readouterr()
    assert main(_study_args(cfg, out, "--set", "population.size=12")) == 2
    assert (out / "study.json").read_text() == record  # what the message points to, kept
    err = capsys.readouterr().err
    assert f"{out / 'toy' / 'seed-5'} holds a run of other settings" in err
    assert "--set population.size=12" in err and "study.json" in err
    assert main(_study_args(cfg, out, "--generations", "2")) == 0  # more generations: continued


def test_a_damaged_best_tree_in_a_study_names_its_file(tmp_path, capsys):
    cfg = write_config(tmp_path, "toy", size=8)
    out = tmp_path / "study"
    assert main(_study_args(cfg, out)) == 0
    (out / "toy" / "seed-5" / "best.bt").write_text("(-> a\n")
    capsys.readouterr()
    assert main(_study_args(cfg, out)) == 2
    assert f"{out / 'toy' / 'seed-5' / 'best.bt'}:2:1" in capsys.readouterr().err
