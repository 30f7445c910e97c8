"""experiments/bench_new_trees.py: both kinds of map on both backends, the same fitnesses."""

import re

from .scripts import load_script


def test_the_new_trees_bench_times_both_kinds_of_map_on_both_backends(capsys):
    mod = load_script("bench_new_trees")
    eff = mod.main(["--rounds", "1", "--maps", "1", "--population", "8"])
    out = capsys.readouterr().out
    for name in ("serial", "process"):
        for kind in ("same", "new"):
            assert re.search(rf"{name}\s+{kind}: median \d+\.\d ms over 1 maps", out)
    assert set(eff) == {"same", "new"} and all(v > 0 for v in eff.values())
    assert "same fitnesses on both backends" in out
