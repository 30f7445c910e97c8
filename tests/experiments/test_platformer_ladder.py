"""experiments/platformer_ladder.py: how the ladder table writes a median."""

import pytest

from .scripts import load_script


@pytest.mark.parametrize(
    "m, text", [(0.895, "0.895"), (0.93, "0.93"), (0.7, "0.70"), (0.5 * (0.89 + 0.9), "0.895")]
)
def test_a_median_between_two_hundredths_keeps_its_third_decimal(m, text):
    assert load_script("platformer_ladder").median_text(m) == text
