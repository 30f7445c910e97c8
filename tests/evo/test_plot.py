import re
from pathlib import Path

import numpy as np
import pytest
from evobt.evo.analysis.plot import RunLog, aggregate, load_run, plot_runs
from evobt.evo.cli import main
from PIL import Image

from .helpers import run_toy


def synthetic(label, gens, evals, best):
    cols = {
        "generation": np.array(gens, float),
        "total_evaluations": np.array(evals, float),
        "best_fitness": np.array(best, float),
    }
    return RunLog(Path(label), label, cols)


@pytest.fixture(scope="module")
def toy_runs(tmp_path_factory):
    """Three tiny toy runs: two 'toy' runs of 1 and 2 generations, one 'other' run."""
    import sys

    here = str(Path(__file__).parent)
    sys.path.insert(0, here)  # the autouse fixture is function-scoped
    try:
        tmp = tmp_path_factory.mktemp("runs")
        a = run_toy(tmp, "a", generations=1, population__size=8)
        b = run_toy(tmp, "b", generations=2, population__size=8, seed=4)
        c = run_toy(tmp, "c", generations=1, population__size=8, name="other")
    finally:
        sys.path.remove(here)
    return a, b, c


def test_median_and_interquartile_band_over_runs():
    runs = [synthetic(f"r{i}", [0, 1], [10, 20], [v, v + 1]) for i, v in enumerate((1, 2, 3, 4))]
    band = aggregate(runs, "best_fitness")
    assert band.x.tolist() == [0, 1]
    assert band.median.tolist() == [2.5, 3.5]
    assert band.low.tolist() == [1.75, 2.75]
    assert band.high.tolist() == [3.25, 4.25]
    assert band.count.tolist() == [4, 4]


def test_runs_of_different_lengths_are_cut_to_the_common_range_or_kept():
    short = synthetic("s", [0, 1], [10, 20], [1, 2])
    long = synthetic("l", [0, 1, 2, 3], [10, 20, 30, 40], [3, 4, 5, 6])
    common = aggregate([short, long], "best_fitness")
    assert common.x.tolist() == [0, 1]
    assert common.median.tolist() == [2, 3]
    every = aggregate([short, long], "best_fitness", align="all")
    assert every.x.tolist() == [0, 1, 2, 3]
    assert every.median.tolist() == [2, 3, 5, 6]
    assert every.count.tolist() == [2, 2, 1, 1]


def test_evaluations_axis_is_a_step_curve_per_run():
    a = synthetic("a", [0, 1, 2], [10, 20, 30], [1, 2, 3])
    b = synthetic("b", [0, 1, 2], [10, 25, 40], [5, 6, 7])
    band = aggregate([a, b], "best_fitness", x="evaluations")
    # common range 10..30; b holds 5 until 25, then 6
    assert band.x.tolist() == [10, 20, 25, 30]
    assert band.median.tolist() == [3, 3.5, 4, 4.5]


def test_label_comes_from_the_config_name(toy_runs):
    a, _b, c = toy_runs
    assert load_run(a).label == "toy"
    assert load_run(c).label == "other"
    assert load_run(a, "mine").label == "mine"


def test_plot_of_runs_with_different_lengths_writes_a_png(toy_runs, tmp_path):
    assert load_run(toy_runs[0]).generations != load_run(toy_runs[1]).generations
    for x in ("generation", "evaluations"):
        out = plot_runs(toy_runs, tmp_path / f"{x}.png", x=x, threshold=10.0)
        w, h = Image.open(out).size
        assert w > 600 and h > 500


def test_plot_cli_with_labels_and_evaluations(toy_runs, tmp_path, capsys):
    out = tmp_path / "p.png"
    args = ["plot", *map(str, toy_runs), "-o", str(out), "--x", "evaluations"]
    assert main([*args, "--label", "x", "--label", "x", "--label", "y"]) == 0
    assert out.is_file()
    assert main([*args, "--label", "x"]) == 2
    assert "1 label(s) for 3 run folder(s)" in capsys.readouterr().err
    ref = ["--reference", "example tree=12.5", "--reference", "other=3"]
    assert main([*args, *ref]) == 0
    assert main([*args, "--reference", "12.5"]) == 2
    assert "expected LABEL=FITNESS" in capsys.readouterr().err


def test_bad_run_folders_give_one_clear_error(tmp_path, capsys):
    empty = tmp_path / "empty"
    empty.mkdir()
    header_only = tmp_path / "header"
    header_only.mkdir()
    (header_only / "log.csv").write_text("generation,best_fitness\n")
    no_cols = tmp_path / "nocols"
    no_cols.mkdir()
    (no_cols / "log.csv").write_text("generation,foo\n0,1\n")
    cases = [
        (tmp_path / "missing", "no such run folder"),
        (empty, "no log.csv; is this an evobt run folder"),
        (header_only, "no generation logged yet"),
        (no_cols, "lacks column(s) total_evaluations, best_fitness"),
    ]
    for folder, message in cases:
        assert main(["plot", str(folder), "-o", str(tmp_path / "x.png")]) == 2
        err = capsys.readouterr().err
        assert message in err, err
        assert "Traceback" not in err
    assert not (tmp_path / "x.png").exists()


def test_a_study_folder_given_to_plot_names_its_run_folders(toy_runs, capsys):
    root = toy_runs[0].parent
    assert main(["plot", str(root)]) == 2
    assert "It holds run folders" in capsys.readouterr().err


CELLS = r"log\.csv:3: \d+ cells, but the header names \d+ columns"


@pytest.mark.parametrize(
    ("edit", "message"),
    [
        (
            lambda rows: rows[:-1] + [rows[-1].rsplit(",", 2)[0]],
            r"log\.csv:3: \d+ cells, but the header names",
        ),
        (
            lambda rows: rows[:-1] + [rows[-1] + ",7,8"],
            r"log\.csv:3: \d+ cells, but the header names",
        ),
        (
            lambda rows: rows[:-1] + ["x," + rows[-1].split(",", 1)[1]],
            r"log\.csv:3: column '\w+' = 'x': expected a number",
        ),
    ],
    ids=["cells missing", "cells too many", "not a number"],
)
def test_a_log_edited_by_hand_is_refused_naming_its_line(tmp_path, capsys, edit, message):
    d = run_toy(tmp_path, generations=1)
    rows = (d / "log.csv").read_text().splitlines()
    (d / "log.csv").write_text("\n".join(edit(rows)) + "\n")
    assert main(["plot", str(d), "-o", str(tmp_path / "f.png")]) == 2
    assert re.search(message, capsys.readouterr().err)


def test_plot_and_study_refuse_thresholds_and_references_that_are_not_finite(tmp_path, capsys):
    d = run_toy(tmp_path, generations=1)
    out = str(tmp_path / "f.png")
    for flag in ("nan", "inf", "1e308"):
        with pytest.raises(SystemExit):
            main(["plot", str(d), "-o", out, "--threshold", flag])
        assert "--threshold: must be a finite number of at most 1e12" in capsys.readouterr().err
    assert main(["plot", str(d), "-o", out, "--reference", "tree=nan"]) == 2
    assert "expected LABEL=FITNESS with a finite FITNESS" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        main(["study", "x.toml", "--seeds", "1", "--threshold", "nan"])
    assert "--threshold: must be a finite number" in capsys.readouterr().err
