"""experiments/bench_versions.py: two revisions of the code timed side by side."""

import shutil

import pytest

from .scripts import ROOT, load_script

pytestmark = pytest.mark.skipif(
    shutil.which("git") is None or not (ROOT / ".git").exists(), reason="needs the git checkout"
)


def test_a_revision_and_the_working_tree_play_the_same_episodes(capsys):
    mod = load_script("bench_versions")
    assert mod.main(["HEAD", "--rounds", "1", "--levels", "1", "--repeats", "1"]) == 0
    out = capsys.readouterr().out
    assert "platformer new / old:" in out and "fetch      new / old:" in out
    assert "the episodes' metrics are the same in both versions" in out


def test_versions_whose_episodes_differ_are_reported_and_fail(monkeypatch, capsys):
    mod = load_script("bench_versions")

    def worker(path, levels, repeats, code=None):
        m = "[1.0]" if path.name == "old" else "[2.0]"
        return {e: {"ms_per_episode": 1.0, "metrics": m} for e in ("platformer", "fetch")}

    monkeypatch.setattr(mod, "run_worker", worker)
    assert mod.main(["HEAD", "--rounds", "1"]) == 1
    assert "platformer the episodes' metrics differ" in capsys.readouterr().out


@pytest.mark.slow
def test_dask_mode_times_both_backends_maps_of_a_revision_and_the_working_tree(capsys):
    pytest.importorskip("distributed")
    mod = load_script("bench_versions")
    assert mod.main(["HEAD", "--dask", "--rounds", "1", "--maps", "1"]) == 0
    out = capsys.readouterr().out
    assert "dask       new / old:" in out and "process    new / old:" in out
    assert "ms per map" in out
    assert "the maps' fitnesses are the same in both versions" in out
