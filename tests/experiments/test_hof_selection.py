"""experiments/hof_selection.py: each run's champion against its hall of fame."""

from .scripts import ROOT, load_script

STUDY = ROOT / "results" / "reference" / "platformer_scouts_study"


def test_it_scores_the_champion_and_every_hall_of_fame_tree_of_each_run(monkeypatch, capsys):
    mod = load_script("hof_selection")
    seen = []

    def fake_score(job):
        seen.append(job)
        return (float(len(seen)), 0.5)

    class Inline:  # the pool, run in this process
        def __init__(self, workers):
            pass

        def __enter__(self):
            return self

        def __exit__(self, *exc):
            return False

        def map(self, fn, jobs, chunksize=1):
            return [fn(j) for j in jobs]

    monkeypatch.setattr(mod, "score", fake_score)
    monkeypatch.setattr(mod, "ProcessPoolExecutor", Inline)
    assert mod.main([str(STUDY), "--validation", "3", "--skip", "1", "--episodes", "4"]) == 0
    lines = capsys.readouterr().out.splitlines()
    runs = mod.run_dirs(STUDY)
    assert len(lines) == len(runs)
    first = runs[0]
    assert seen[0][:2] == (str(first), (first / "best.bt").read_text(encoding="utf-8"))
    assert len(seen) == sum(1 + len(mod.hall_of_fame(d)) for d in runs)
    assert all(j[2:] == (3, 1, 4) for j in seen)
    assert lines[0].startswith(f"{first.name}: champion validation 1, held-out 2-4 0.500")


def test_one_tree_is_scored_on_validation_and_new_held_out_levels():
    mod = load_script("hof_selection")
    run = mod.run_dirs(STUDY)[0]
    fitness, rate = mod.score((str(run), "move_right", 2, 1, 3))
    assert fitness > 0.0 and rate in (0.0, 0.5, 1.0)
