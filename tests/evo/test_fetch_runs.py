"""End-to-end GP runs on the real fetch world (small, but real physics)."""

from pathlib import Path

from evobt.evo import runfolder
from evobt.evo.config import load_config
from evobt.evo.engine import Evolution

from .helpers import log_without_time

QUICKSTART = Path(__file__).parents[2] / "experiments" / "quickstart.toml"


def run_quickstart(tmp: Path, out: str, *overrides: str) -> Path:
    cfg = load_config(QUICKSTART, list(overrides))
    d = runfolder.new_run_dir(cfg, tmp / out)
    Evolution(cfg, d, progress=False).run()
    return d


def test_quickstart_config_learns_a_better_tree_than_its_generation_0(tmp_path):
    d = run_quickstart(
        tmp_path, "qs", "generations=12", "evaluation.workers=2", "evaluation.test_episodes=5"
    )
    rows = runfolder.read_log(d)
    assert rows[-1]["best_fitness"] > rows[0]["best_fitness"]
    assert rows[-1]["heldout_best"] > rows[0]["heldout_best"]


def test_fetch_runs_are_identical_on_serial_and_process_backends(tmp_path):
    small = (
        "generations=2",
        "population.size=12",
        "evaluation.train_episodes=2",
        "evaluation.test_episodes=2",
    )
    serial = run_quickstart(tmp_path, "serial", *small, 'evaluation.backend="serial"')
    process = run_quickstart(
        tmp_path, "process", *small, 'evaluation.backend="process"', "evaluation.workers=2"
    )
    assert log_without_time(serial) == log_without_time(process)
    assert (serial / "best.bt").read_text() == (process / "best.bt").read_text()
