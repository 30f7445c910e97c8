"""experiments/bench_dask_chunks.py: each arm chunks as it says, and the backend's own rule
is back afterwards."""

import pytest
from evobt.evo import backends

from .scripts import load_script


class _Recorder(backends.SerialBackend):
    """Records the chunk size the module's rule gives each map (2 workers, 1 ms tasks)."""

    def __init__(self) -> None:
        self.sizes: list[int] = []

    def map(self, tasks, progress=None):
        self.sizes.append(backends.dask_chunk_size(len(tasks), 2, 0.001))
        return []


def test_each_arm_chunks_as_its_label_says_and_the_own_rule_comes_back():
    mod = load_script("bench_dask_chunks")
    own = backends.dask_chunk_size
    tasks = list(range(48))
    for label, per_worker in (("1 chunk per worker", 24), ("2 chunks per worker", 12)):
        rec = _Recorder()
        mod.timed_arm(rec, mod.ARMS[label], tasks, tasks, repeats=2)
        assert rec.sizes == [per_worker] * 4  # two warm-up maps, two timed
        assert backends.dask_chunk_size is own
    rec = _Recorder()
    mod.timed_arm(rec, mod.ARMS["the backend's rule"], tasks, tasks, repeats=1)
    assert rec.sizes == [own(48, 2, 0.001)] * 3

    class Broken(_Recorder):
        def map(self, tasks, progress=None):
            raise RuntimeError("worker died")

    with pytest.raises(RuntimeError):
        mod.timed_arm(Broken(), mod.ARMS["4 chunks per worker"], tasks, tasks, repeats=1)
    assert backends.dask_chunk_size is own
