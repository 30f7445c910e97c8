"""experiments/platformer_ladder.py: how the ladder table writes a median, and its columns."""

import pytest

from .scripts import load_script


@pytest.mark.parametrize(
    "m, text", [(0.895, "0.895"), (0.93, "0.93"), (0.7, "0.70"), (0.5 * (0.89 + 0.9), "0.895")]
)
def test_a_median_between_two_hundredths_keeps_its_third_decimal(m, text):
    assert load_script("platformer_ladder").median_text(m) == text


def test_each_learner_config_gets_its_own_ladder_column():
    mod = load_script("platformer_ladder")

    def cfg(init="actions", predictive=True, **learner):
        return {"population": {"init": init}, "env": {"predictive": predictive}, "learner": learner}

    assert mod.config_kind(cfg("random", False)) == "random"
    assert mod.config_kind(cfg("seeded")) == "seeded+predictive"
    assert mod.config_kind(cfg("random", kind="greedy")) == "greedy+predictive"
    old = cfg(kind="greedy", scouts=3, scout_beam=0, polish_steps=1)
    new = cfg(kind="greedy", scouts=6, scout_beam=1, polish_steps=1)
    assert mod.config_kind(old) == "greedy-actions-scouts-polish+predictive"
    assert mod.config_kind(new) == "greedy-actions-scouts-beam1-polish+predictive"
    assert mod.config_kind(cfg(kind="greedy", scout_beam=1)) == "greedy-actions+predictive"
    assert {mod.config_kind(old), mod.config_kind(new)} <= set(mod.LABELS)
