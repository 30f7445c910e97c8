"""The dask backend's chunking, actors, fallback to tasks and result order (issue 16)."""

from __future__ import annotations

import math
import os
import signal
import time

import pytest
from evobt.evo.backends import (
    DASK_CHUNK_SECONDS,
    LOCAL_CLUSTER_CONFIG,
    SerialBackend,
    dask_chunk_size,
    evaluate_packed,
)
from evobt.evo.evaluation import EnvSpec, EvalTask


def test_dask_chunks_amortise_the_task_cost_one_per_worker_on_a_small_map():
    assert dask_chunk_size(48, 2) == 3  # unknown task cost: 1/8 of a worker's share
    assert dask_chunk_size(0, 2) == 1
    assert dask_chunk_size(1, 4, 0.001) == 1
    # a small map (up to 2 x DASK_CHUNK_SECONDS of work per worker): one chunk per worker
    assert dask_chunk_size(48, 2, 0.003) == 24
    assert dask_chunk_size(49, 2, 0.003) == 25
    assert dask_chunk_size(10, 3, 2 * DASK_CHUNK_SECONDS / 4) == 4  # 4 each: just small
    # a larger one: chunks of about DASK_CHUNK_SECONDS of work, at least two per worker
    assert dask_chunk_size(10, 3, 2 * DASK_CHUNK_SECONDS / 3.9) == 2  # 4 each: just large
    assert dask_chunk_size(400, 2, 0.003) == round(DASK_CHUNK_SECONDS / 0.003)
    assert dask_chunk_size(140, 2, 0.003) == 33  # 70 each: 0.21 s, three chunks
    assert dask_chunk_size(10_000, 2, 0.001) == round(DASK_CHUNK_SECONDS / 0.001)
    assert dask_chunk_size(64, 2, 1.0) == 1  # long tasks: one each


def test_local_cluster_hands_out_chunks_as_workers_free_up_and_skips_the_profiler():
    # every chunk sent ahead (worker-saturation inf) left one worker with most of them
    assert "distributed.scheduler.worker-saturation" not in LOCAL_CLUSTER_CONFIG
    assert LOCAL_CLUSTER_CONFIG["distributed.worker.profile.enabled"] is False


def _tasks() -> list[EvalTask]:
    fetch = EnvSpec.of("fetch", {"max_steps": 120})
    plat = EnvSpec.of("platformer", {"level_length": 40, "time_limit": 4.0})
    out = [
        EvalTask(fetch, "move_to_object", (0, 1)),
        EvalTask(plat, "run_right", (0, 1)),
        EvalTask(fetch, "(-> move_to_object grasp_object move_to_goal)", (0, 1)),
        EvalTask(plat, "(? (-> on_ground jump_right) run_right)", (0, 1)),
        EvalTask(fetch, "(? object_at_goal move_to_goal)", (2,)),
        EvalTask(plat, "idle", (3,)),
    ]
    return [*out, *out[:2]]  # mixed specs and repeated tasks


def _outcomes(results: list) -> list[tuple]:
    """What a map's results say, in order (times left out)."""
    return [(r.fitness, r.per_episode, r.metrics) for r in results]


def test_packed_chunks_evaluate_like_tasks():
    tasks = _tasks()
    specs = tuple(dict.fromkeys(t.env for t in tasks))
    packed = [(specs.index(t.env), t.tree_text, t.seeds) for t in tasks]
    want = [r.fitness for r in SerialBackend().map(tasks)]
    assert [r.fitness for r in evaluate_packed(specs, packed)] == want


@pytest.mark.slow
def test_dask_backend_returns_serial_results_in_order_on_every_map():
    pytest.importorskip("distributed")
    from evobt.evo.backends import DaskBackend

    tasks = _tasks()
    want = _outcomes(SerialBackend().map(tasks))
    with DaskBackend(workers=2) as b:
        for _ in range(2):  # the second map chunks by the first's task times
            got = b.map(tasks)
            assert _outcomes(got) == want
            assert all(r.error is None for r in got)
        assert b._task_s > 0.0
        assert len(b._spec_keys) == 1  # the specs went to each actor once
        assert list(b._loaded.values()) == [{0}, {0}]
        assert b._specs == {}  # and no task ran: nothing was scattered
        seen: list[int] = []
        b.map(tasks[:3], progress=seen.append)
        assert sum(seen) == 3
        assert b.map([]) == []


class _Done:
    def result(self) -> None:
        return None


class _LostActor:
    """An actor whose worker is lost after it took its first chunk."""

    def load(self, *args: object) -> _Done:
        return _Done()

    def evaluate(self, *args: object) -> None:
        raise OSError("Unable to contact Actor's worker")


@pytest.fixture
def warm_dask():
    """A dask backend of 2 workers after one map of :func:`_tasks`, the tasks, and what the
    serial backend makes of them."""
    pytest.importorskip("distributed")
    from evobt.evo.backends import DaskBackend

    tasks = _tasks()
    with DaskBackend(workers=2) as b:
        b.map(tasks)
        yield b, tasks, _outcomes(SerialBackend().map(tasks))


@pytest.mark.slow
def test_dask_backend_falls_back_to_tasks_when_an_actor_is_lost_and_makes_new_ones(warm_dask):
    b, tasks, want = warm_dask
    lost, kept = list(b._actors)
    b._actors[lost] = _LostActor()
    b._loaded[lost] = set()
    seen: list[int] = []
    got = b.map(tasks, progress=seen.append)
    assert _outcomes(got) == want
    assert sum(seen) == len(tasks)  # every task counted once, whoever ran it
    assert len(b._specs) == 1  # the lost chunk went as a task
    assert b._looked == -math.inf  # the workers are looked at again on the next map
    del b._actors[lost]  # as if its worker had come back under the same address
    got = b.map(tasks)
    assert _outcomes(got) == want
    assert set(b._actors) == {lost, kept}  # a new actor for the worker without one


@pytest.mark.slow
def test_dask_backend_survives_a_killed_worker_and_uses_it_again_once_it_is_back(warm_dask):
    b, tasks, want = warm_dask
    os.kill(b.on_workers(os.getpid)[0], signal.SIGKILL)  # its nanny starts a new one
    got = b.map(tasks)
    assert _outcomes(got) == want
    deadline = time.monotonic() + 60
    while len(b._actors) < 2 and time.monotonic() < deadline:
        time.sleep(0.5)
        b._looked = -math.inf  # look now, not DASK_WORKERS_SECONDS later
        got = b.map(tasks)
        assert _outcomes(got) == want
    assert len(b._actors) == 2 and b.workers == 2
