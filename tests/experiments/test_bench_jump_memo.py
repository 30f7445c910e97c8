"""experiments/bench_jump_memo.py: both ways run, agree, and the memo computes fewer."""

import re

from .scripts import load_script


def test_the_memo_bench_plays_both_ways_and_reports_fewer_predictions(capsys):
    mod = load_script("bench_jump_memo")
    mod.main(["--neighbours", "6", "--levels", "1", "--repeat", "1"])
    out = capsys.readouterr().out
    assert "6 episodes (6 neighbours x 1 levels)" in out
    asked, computed = map(
        int, re.search(r"asked for (\d+), computed with the memo (\d+)", out).groups()
    )
    assert 0 < computed < asked
    assert re.search(r"ratio \d\.\d\d", out)
