"""experiments/bench_jump_prediction.py: the flight prediction of two revisions, timed."""

import shutil

import pytest

from .scripts import ROOT, load_script

pytestmark = pytest.mark.skipif(
    shutil.which("git") is None or not (ROOT / ".git").exists(), reason="needs the git checkout"
)


def test_it_records_asked_states_and_compares_the_answers_of_two_revisions(capsys):
    mod = load_script("bench_jump_prediction")
    assert mod.main(["HEAD", "--levels", "3", "--rounds", "1"]) == 0
    out = capsys.readouterr().out
    assert "recorded states (3 levels)" in out and "new / old:" in out
    assert "the same answer on every state" in out
    senses, states = mod.record(2)
    assert states and all(isinstance(s.velocity_x(), float) for s in states)
    _, answers = mod.predict_all(senses, states, mod.sensors.Senses._predict_jump)
    assert len(answers) == len(states) and set(answers) <= {True, False}
