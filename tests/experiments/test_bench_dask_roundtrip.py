"""experiments/bench_dask_roundtrip.py: one task per worker per map, the median round trip,
and efficiency as work over round trip."""

from .scripts import load_script


class _Client:
    """A client whose maps take a fixed 10 ms beyond their work, run in this process."""

    def __init__(self) -> None:
        self.maps: list[list[float]] = []

    def map(self, fn, args, pure=True):
        assert pure is False  # identical tasks must each run
        self.maps.append(list(args))
        return [fn(a) for a in args]

    def gather(self, results):
        return results


def test_each_map_is_one_task_per_worker_and_efficiency_is_work_over_round_trip():
    mod = load_script("bench_dask_roundtrip")
    client = _Client()
    rt = mod.round_trip(client, 3, 0.002, rounds=4)
    assert client.maps == [[0.002] * 3] * 4
    assert 0.002 <= rt < 0.5  # the tasks run one after another here
    client = _Client()
    table = mod.rows(client, 2, rounds=1)
    assert [w for w, _, _ in table] == list(mod.WORK)
    for work, rt, eff in table:
        assert rt >= 2 * work and (eff == 0.0 if work == 0 else abs(eff - work / rt) < 1e-12)


class _Future:
    def __init__(self, value=None) -> None:
        self.value = value

    def result(self):
        return self.value


class _Actor:
    """An Evaluator-like actor that records its calls."""

    def __init__(self) -> None:
        self.calls: list[tuple] = []

    def load(self, key, specs):
        self.calls.append(("load", key, specs))
        return _Future()

    def evaluate(self, key, items):
        self.calls.append(("evaluate", key, tuple(items)))
        return _Future([])


def test_actor_round_trip_loads_an_empty_spec_once_then_calls_every_actor_each_round():
    mod = load_script("bench_dask_roundtrip")
    actors = [_Actor(), _Actor()]
    rt = mod.actor_round_trip(actors, rounds=3)
    assert 0.0 <= rt < 0.5
    for a in actors:
        assert a.calls == [("load", -1, ())] + [("evaluate", -1, ())] * 3
