"""experiments/bench_dask_saturation.py: each arm's settings reach the cluster and go away."""

import pytest
from evobt.evo import backends

from .scripts import load_script


def load():
    return load_script("bench_dask_saturation")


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
