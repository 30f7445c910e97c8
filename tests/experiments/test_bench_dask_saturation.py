"""experiments/bench_dask_saturation.py: each arm's settings reach the cluster and go away."""

import importlib.util
from pathlib import Path

import pytest
from evobt.evo import backends

ROOT = Path(__file__).resolve().parents[2]


def load():
    path = ROOT / "experiments" / "bench_dask_saturation.py"
    spec = importlib.util.spec_from_file_location("bench_dask_saturation", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_an_arm_starts_its_cluster_with_its_settings_and_puts_the_plain_ones_back(monkeypatch):
    mod = load()
    seen = []

    class Fake(backends.SerialBackend):
        def __init__(self, workers=0):
            seen.append((workers, dict(backends.LOCAL_CLUSTER_CONFIG)))

    monkeypatch.setattr(backends, "DaskBackend", Fake)
    plain = backends.LOCAL_CLUSTER_CONFIG
    times = mod.arm([], mod.ARMS["inf"], maps=3, workers=2)
    assert len(times) == 3
    assert seen[0][0] == 2
    assert seen[0][1]["distributed.scheduler.worker-saturation"] == float("inf")
    assert backends.LOCAL_CLUSTER_CONFIG is plain
    mod.arm([], mod.ARMS["default"], maps=1, workers=2)
    assert "distributed.scheduler.worker-saturation" not in seen[1][1]

    class Broken(Fake):
        def map(self, tasks, progress=None):
            raise RuntimeError("worker died")

    monkeypatch.setattr(backends, "DaskBackend", Broken)
    with pytest.raises(RuntimeError):
        mod.arm([], mod.ARMS["inf"], maps=1, workers=2)
    assert backends.LOCAL_CLUSTER_CONFIG is plain
