"""experiments/reproduce.py: the table of reference results, the comparison, the safe default."""

import shutil
from pathlib import Path

import pytest
from evobt.evo.cli.main import build_parser

from .scripts import ROOT, load_script


def _load():
    return load_script("reproduce")


rep = _load()


@pytest.mark.parametrize("name", list(rep.REFERENCES))
def test_every_entry_names_a_committed_result_and_valid_commands(name):
    entry = rep.REFERENCES[name]
    assert (ROOT / rep.REFERENCE / entry.path).exists()
    for cmd in rep.commands(entry, Path("/tmp/x")):
        build_parser().parse_args(cmd)  # exits on a wrong command line


@pytest.mark.parametrize("name", list(rep.REFERENCES))
def test_a_study_entrys_reference_tree_plays_in_its_configs_environment(name):
    # evobt study refuses, before any run, a --reference with leaves the env lacks
    from evobt.bt import load
    from evobt.evo.analysis.study import RunSpec, check_reference

    for cmd in rep.commands(rep.REFERENCES[name], Path("/tmp/x")):
        args = build_parser().parse_args(cmd)
        if cmd[0] != "study" or not getattr(args, "reference", None):
            continue
        spec = RunSpec(str(ROOT / args.configs[0]), (), "/tmp/x", "x", 1)
        check_reference(load(ROOT / args.reference), spec, args.set or [])


@pytest.mark.parametrize("name", list(rep.REFERENCES))
def test_a_study_entrys_command_makes_the_configs_of_its_committed_runs(name):
    # a changed default in experiments/*.toml must not leave an entry that no longer
    # reproduces its committed result: each run's config.toml resolves to what the entry's
    # command would run (a schema key added since takes its default on both sides)
    from evobt.evo.analysis.study import plan_study
    from evobt.evo.config import load_config

    entry, checked = rep.REFERENCES[name], 0
    for cmd in rep.commands(entry, Path("/tmp/x")):
        args = build_parser().parse_args(cmd)
        if cmd[0] != "study":
            continue
        overrides = list(args.set or []) + (
            [f"generations={args.generations}"] if args.generations is not None else []
        )
        configs = [str(ROOT / c) for c in args.configs]
        for spec in plan_study(configs, args.seeds, "/tmp/x", overrides):
            committed = ROOT / rep.REFERENCE / entry.path / spec.label / f"seed-{spec.seed}"
            if not (committed / "config.toml").is_file():
                continue
            want = rep._flat(load_config(spec.config, list(spec.overrides)))
            got = rep._flat(load_config(committed / "config.toml"))
            want.pop("evaluation.backend"), got.pop("evaluation.backend")
            diff = sorted(k for k in want.keys() | got.keys() if want.get(k) != got.get(k))
            assert not diff, f"{committed}: {[(k, got.get(k), want.get(k)) for k in diff]}"
            checked += 1
    if any(c[0] == "study" for c in rep.commands(entry, Path("/tmp/x"))):
        assert checked, f"{name}: no committed run folder matches the study's runs"


def test_the_default_folder_is_new_and_outside_the_reference(tmp_path):
    (tmp_path / "quickstart").mkdir()
    assert rep.new_folder("quickstart", tmp_path) == tmp_path / "quickstart-2"
    assert not rep.under_reference(rep.new_folder("quickstart"))
    assert rep.under_reference(Path("results/reference/quickstart"))


def test_it_refuses_to_write_into_the_reference(capsys):
    assert rep.main(["quickstart", "--out", "results/reference/quickstart"]) == 2
    assert "--into-reference" in capsys.readouterr().err
    assert rep.main(["no_such_result"]) == 2


def test_a_copy_agrees_up_to_time_columns_and_a_change_is_named(tmp_path):
    entry = rep.REFERENCES["quickstart"]
    out = tmp_path / "qs"
    shutil.copytree(ROOT / rep.REFERENCE / entry.path, out)
    log = out / "log.csv"
    lines = log.read_text().splitlines()
    head = lines[0].split(",")
    row = lines[1].split(",")
    row[head.index("wall_seconds")] = "999.0"  # time columns do not count
    lines[1] = ",".join(row)
    log.write_text("\n".join(lines) + "\n")
    assert all(diff is None for _, diff in rep.compare(entry, out))
    row[head.index("best_fitness")] = "1.5"
    lines[1] = ",".join(row)
    log.write_text("\n".join(lines) + "\n")
    diffs = dict(rep.compare(entry, out))
    assert "best_fitness" in diffs["log.csv"]
    (out / "best.bt").unlink()
    assert rep.compare(entry, out) and dict(rep.compare(entry, out))["best.bt"] == "missing"
    assert rep.main(["quickstart", "--compare", str(out)]) == 1


def test_a_cheap_entry_end_to_end(tmp_path, capsys):
    assert rep.main(["platformer_fitness", "--out", str(tmp_path / "p")]) == 0
    assert (tmp_path / "p" / "platformer_fitness.png").stat().st_size > 0
    assert "platformer_fitness.png" in capsys.readouterr().out


def test_the_listing_names_every_entry(capsys):
    assert rep.main([]) == 0
    out = capsys.readouterr().out
    assert all(name in out for name in rep.REFERENCES)
