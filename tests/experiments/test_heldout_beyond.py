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


def test_blocks_give_each_blocks_median_over_the_runs_and_their_mean(monkeypatch, capsys):
    mod = load()
    # level k of the held-out split is completed by run r when k <= r (runs 1-10; levels 1-4)
    runs = {d: r for r, d in enumerate(mod.run_dirs(STUDY), start=1)}

    def outcomes(run_dir, skip, episodes):
        return [k <= runs[run_dir] for k in range(skip + 1, episodes + 1)]

    monkeypatch.setattr(mod, "outcomes", outcomes)
    assert mod.main([str(STUDY), "--episodes", "4", "--blocks", "2"]) == 0
    out = capsys.readouterr().out
    # levels 1-2: run 1 completes 1 of 2, the others 2 (median 1); levels 3-4: run 1 and 2 none,
    # run 3 one, the others both (median 1)
    assert "levels 1-2, 10 runs: median 1.000 [1.000, 1.000]" in out
    assert "levels 3-4, 10 runs: median 1.000 [0.625, 1.000]" in out
    assert "mean of the 2 blocks' medians 1.000" in out


def test_bad_arguments_say_what_is_wrong(tmp_path, capsys):
    mod = load()
    assert mod.main([str(tmp_path)]) == 2
    assert "no runs.csv" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        mod.main([str(STUDY), "--skip", "5", "--episodes", "5"])
    assert "--skip 5 must be" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        mod.main([str(STUDY), "--episodes", "5", "--blocks", "6"])
    assert "--blocks 6 must be" in capsys.readouterr().err
