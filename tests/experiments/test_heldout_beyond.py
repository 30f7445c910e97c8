"""experiments/heldout_beyond.py: a study's runs on the held-out levels after those it played."""

import pytest

from .scripts import ROOT, load_script

STUDY = ROOT / "results" / "reference" / "platformer_scouts_study"


def load():
    return load_script("heldout_beyond")


def test_each_run_plays_the_held_out_levels_after_the_skipped_ones(monkeypatch):
    mod = load()
    (run, *_) = mod.run_dirs(STUDY)
    assert run.is_dir() and (run / "best.bt").is_file()
    played = []
    real = mod.run_episode

    def spy(env, tree, seed):
        played.append(seed)
        return real(env, tree, seed)

    monkeypatch.setattr(mod, "run_episode", spy)
    rate = mod.beyond(run, 2, 5)
    target = mod.load_target(str(run))
    assert played == target.env.seeds("test", 5)[2:]  # levels 3 to 5 of the held-out split
    assert rate.episodes == 3 and 0 <= rate.successes <= 3


def test_it_prints_each_runs_rate_the_median_and_the_pooled_interval(capsys):
    mod = load()
    assert mod.main([str(STUDY), "--skip", "1", "--episodes", "2"]) == 0
    out = capsys.readouterr().out
    assert "levels 2-2, 10 runs: " in out and "median" in out and "pooled" in out


def test_bad_arguments_say_what_is_wrong(tmp_path, capsys):
    mod = load()
    assert mod.main([str(tmp_path)]) == 2
    assert "no runs.csv" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        mod.main([str(STUDY), "--skip", "5", "--episodes", "5"])
    assert "--skip 5 must be" in capsys.readouterr().err
