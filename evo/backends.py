"""Where evaluations run: ``serial``, ``process`` (default: all cores) or ``dask``.

Every backend maps :func:`evobt.evo.evaluation.evaluate_task` over a list of tasks and returns
the results in task order, so the run is the same on every backend. ``progress`` (optional) is
called with the number of tasks just finished.

To add a backend: subclass :class:`Backend` and add one line to :data:`BACKENDS`; the config
key ``evaluation.backend`` and the ``--backend`` choices are derived from that table.
"""

from __future__ import annotations

import math
import multiprocessing
import os
import queue
import signal
import threading
import time
from abc import ABC, abstractmethod
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor
from typing import Any, ClassVar

from evobt.evo.evaluation import EnvSpec, EvalResult, EvalTask, evaluate_task

Progress = Callable[[int], None] | None


class Backend(ABC):
    """The interface of every backend: ``map`` tasks to results in task order, ``close``."""

    name: ClassVar[str] = ""
    workers: int = 1

    @abstractmethod
    def map(self, tasks: list[EvalTask], progress: Progress = None) -> list[EvalResult]:
        """Evaluate ``tasks``; the results in task order."""

    def close(self) -> None:  # noqa: B027 - a backend without workers has nothing to close
        """Release workers and connections (idempotent)."""

    # benchmarks measure each worker through one of these two (see evobt.evo.bench.generation)
    def on_workers(self, fn: Callable[[], Any]) -> list[Any] | None:
        """``fn()`` run once in every worker, or None when this backend cannot do that."""
        return None

    def worker_pids(self) -> list[int] | None:
        """The process ids of the workers on this machine, or None when not known."""
        return None

    def __enter__(self) -> Backend:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class SerialBackend(Backend):
    """Evaluate in this process, one task after the other."""

    name = "serial"
    workers = 1

    def on_workers(self, fn: Callable[[], Any]) -> list[Any]:
        return [fn()]

    def map(self, tasks: list[EvalTask], progress: Progress = None) -> list[EvalResult]:
        out = []
        for t in tasks:
            out.append(evaluate_task(t))
            if progress:
                progress(1)
        return out


#: how often (seconds) a worker checks that the process that started it is still alive
PARENT_POLL_SECONDS = 0.5


def worker_init(parent_pid: int) -> None:
    """The initializer of every evobt worker process (the process backend's and the study's
    pool): the worker exits when the process that started it dies, however it dies (SIGKILL
    included), and leaves Ctrl-C to that process, which stops the pool itself.

    A daemon thread polls (every :data:`PARENT_POLL_SECONDS`, on every platform) and ends the
    worker when that process is gone: by its parent pid, which changes when the parent dies
    (``fork`` and ``spawn``); under ``forkserver`` the worker's parent is the fork server, so
    it asks whether ``parent_pid`` still exists. (Linux's ``PR_SET_PDEATHSIG`` would be
    quicker, but it fires when the *thread* that started the worker ends, which kills the
    workers of a pool created in a short-lived thread.) With the workers gone the
    ``resource_tracker`` sees its pipe close and exits too."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # a terminal's Ctrl-C: the parent stops us
    watch = _parent_changed if os.getppid() == parent_pid else _process_gone
    if watch(parent_pid):  # the parent died before we got here
        os._exit(1)
    threading.Thread(target=_watch_parent, args=(parent_pid, watch), daemon=True).start()


def _parent_changed(parent_pid: int) -> bool:
    return os.getppid() != parent_pid


def _process_gone(pid: int) -> bool:
    try:
        os.kill(pid, 0)  # signal 0: only asks whether the process exists
    except ProcessLookupError:
        return True
    except PermissionError:  # it exists (as another user's)
        return False
    return False


def _watch_parent(parent_pid: int, gone: Callable[[int], bool]) -> None:
    while True:
        time.sleep(PARENT_POLL_SECONDS)
        if gone(parent_pid):
            os._exit(1)


def process_pool(workers: int, start_method: str = "spawn") -> ProcessPoolExecutor:
    """A pool of ``workers`` processes that exit with this process (see :func:`worker_init`)."""
    return ProcessPoolExecutor(
        max_workers=workers,
        mp_context=multiprocessing.get_context(start_method),
        initializer=worker_init,
        initargs=(os.getpid(),),
    )


def stop_pool(pool: ProcessPoolExecutor) -> None:
    """End ``pool`` now: queued work is cancelled and running workers are terminated (after
    an interrupt, a signal or a failure; the work in flight is lost, the checkpoint is not).
    Returns when the workers and the pool's manager thread have ended (at most about 10 s)."""
    procs = list((getattr(pool, "_processes", None) or {}).values())
    manager = getattr(pool, "_executor_manager_thread", None)
    pool.shutdown(wait=False, cancel_futures=True)
    for p in procs:
        if p.is_alive():
            p.terminate()
    for p in procs:
        p.join(timeout=5)
    # The pool's manager thread closes its wake-up pipe when it ends; at exit, Python 3.11's
    # concurrent.futures writes to that pipe without a lock, and a close racing that write
    # printed "OSError: Bad file descriptor" after a SIGTERM. Wait for the thread here.
    if manager is not None:
        manager.join(timeout=5)


class ProcessBackend(Backend):
    """A pool of worker processes on this machine, with an explicit start method; the
    workers exit when this process dies (:func:`worker_init`)."""

    name = "process"

    def __init__(self, workers: int = 0, start_method: str = "spawn") -> None:
        self.workers = workers or os.cpu_count() or 1
        self._pool = process_pool(self.workers, start_method)
        self._task_s = 0.0  # mean task duration of the last map (chunking only)

    def map(self, tasks: list[EvalTask], progress: Progress = None) -> list[EvalResult]:
        chunk = chunk_size(len(tasks), self.workers, self._task_s)
        out = []
        try:
            for r in self._pool.map(evaluate_task, tasks, chunksize=chunk):
                out.append(r)
                if progress:
                    progress(1)
        except BaseException:  # Ctrl-C, SIGTERM, a dead worker: do not wait for the rest
            stop_pool(self._pool)
            raise
        if out:
            self._task_s = sum(r.seconds for r in out) / len(out)
        return out

    def close(self) -> None:
        self._pool.shutdown(wait=True, cancel_futures=True)

    def worker_pids(self) -> list[int]:
        return list(self._pool._processes)  # the executor keeps no public list


#: a chunk should hold at least this much work (seconds): one round trip through the pool
#: costs a few hundred microseconds of this process's time
CHUNK_SECONDS = 0.02


def chunk_size(n_tasks: int, workers: int, task_seconds: float = 0.0) -> int:
    """Tasks per chunk for a pool of ``workers``: enough for ``CHUNK_SECONDS`` of work when
    tasks are known to take ``task_seconds`` each (0: unknown), but at most 1/8 of a worker's
    share (a worker may finish up to one chunk after the others), and at least 1. Chunking
    changes only the speed, never the results or their order."""
    share_cap = max(1, n_tasks // (workers * 8))
    if task_seconds <= 0.0:
        return max(1, n_tasks // (workers * 16))
    return max(1, min(share_cap, round(CHUNK_SECONDS / task_seconds)))


#: a dask chunk should hold at least this much work (seconds): a chunk costs a scheduler round
#: trip and the scheduler's and the worker's bookkeeping of a task, several milliseconds of CPU
#: in all on a loaded 2-core machine, against a few hundred microseconds for the process backend
DASK_CHUNK_SECONDS = 0.1


def dask_chunk_size(n_tasks: int, workers: int, task_seconds: float = 0.0) -> int:
    """Tasks per dask chunk: when tasks are known to take ``task_seconds`` each, a small map
    (at most 2 x :data:`DASK_CHUNK_SECONDS` of work per worker) goes as one chunk per worker,
    since a second chunk's round trip costs more than the imbalance it saves; a larger one in
    chunks of about :data:`DASK_CHUNK_SECONDS` of work (so at least two per worker, and a
    worker may finish at most one after the others); 1/8 of a worker's share while the task
    time is unknown (0); at least 1. Chunking changes only the speed, never the results or
    their order."""
    if task_seconds <= 0.0:
        return max(1, n_tasks // (workers * 8))
    share = -(-n_tasks // workers)
    if share * task_seconds <= 2 * DASK_CHUNK_SECONDS:
        return max(1, share)
    return max(1, round(DASK_CHUNK_SECONDS / task_seconds))


#: seconds between two looks at the dask workers alive (a scheduler round trip): workers that
#: join or come back later get an actor at the first map after the next look
DASK_WORKERS_SECONDS = 5.0


#: dask settings of the LocalCluster the dask backend starts (see :class:`DaskBackend`)
#: (the scheduler's worker-saturation stays at dask's 1.1: with "inf", every chunk sent ahead,
#: a fetch generation ran at a median 0.51 of the serial speed per worker against 0.77,
#: experiments/bench_dask_saturation.py, README)
LOCAL_CLUSTER_CONFIG: dict[str, Any] = {
    # the workers' statistical profiler samples the running task every 10 ms (CPU and GIL)
    "distributed.worker.profile.enabled": False,
}


class Evaluator:
    """The dask backend's actor, one per worker: it holds the env specs it was sent once
    (:meth:`load`) and evaluates chunks of packed tasks against them, in order."""

    def __init__(self) -> None:
        self._specs: dict[int, tuple[EnvSpec, ...]] = {}

    def load(self, key: int, specs: tuple[EnvSpec, ...]) -> None:
        """Keep ``specs`` under ``key`` for the chunks that name it."""
        self._specs[key] = specs

    def evaluate(self, key: int, items: list[tuple[int, str, tuple[int, ...]]]) -> list[EvalResult]:
        """:func:`evaluate_packed` of ``items`` against the specs loaded as ``key``."""
        return evaluate_packed(self._specs[key], items)


class DaskBackend(Backend):
    """Dask distributed: a running scheduler at ``address``, or a LocalCluster of ``workers``
    single-threaded worker processes when no address is given.

    Short evaluations (a platformer episode takes about 2 ms) are dominated by the cost of a
    task, so: tasks go in chunks sized from the mean task time of the previous map
    (:func:`dask_chunk_size`, as the process backend does), and the chunks go to one
    :class:`Evaluator` actor per worker, made on the first map: a call to an actor goes to its
    worker without the scheduler's task bookkeeping (a map of two chunks costs about 3 ms
    where two tasks cost about 17 ms). The env specs are sent to each actor once and chunks
    carry only (spec index, tree text, seeds). A thread of this process per actor takes the
    next chunk as its actor finishes one, which balances chunks of uneven length. When an
    actor's worker is lost, the chunks left go as dask tasks (the scheduler retries them on
    the workers left) and the next map makes new actors on the workers then alive. The
    LocalCluster's workers run without dask's sampling profiler; for a scheduler you start
    yourself, set ``DASK_DISTRIBUTED__WORKER__PROFILE__ENABLED=False`` in the workers'
    environment and start them with ``--nthreads 1`` (an actor runs in one thread of its
    worker, and evaluation holds the GIL: start more worker processes instead)."""

    name = "dask"

    def __init__(self, address: str = "", workers: int = 0) -> None:
        try:
            import dask
            from distributed import Client, LocalCluster
        except ImportError:  # pragma: no cover - depends on the install
            raise ImportError(
                "the dask backend needs dask distributed: pip install -e '.[distributed]' "
                "(or use --backend process)"
            ) from None
        self._cluster = None
        if address:
            self._client = Client(address)
        else:
            n = workers or os.cpu_count() or 1
            with dask.config.set(LOCAL_CLUSTER_CONFIG):
                self._cluster = LocalCluster(
                    n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None
                )
            # the workers are local: actor calls go straight to them, not through the scheduler
            self._client = Client(self._cluster, direct_to_workers=True)
        self.workers = max(1, len(self._client.scheduler_info().get("workers", {})))
        self._task_s = 0.0  # mean task duration of the last map (chunking only)
        self._specs: dict[tuple[EnvSpec, ...], Any] = {}  # specs -> their scattered future
        self._spec_keys: dict[tuple[EnvSpec, ...], int] = {}  # specs -> their key in actors
        self._actors: dict[str, Any] = {}  # worker address -> its Evaluator
        self._loaded: dict[str, set[int]] = {}  # worker address -> the spec keys its actor holds
        self._looked = -math.inf  # time.monotonic() of the last look at the workers
        self._threads: ThreadPoolExecutor | None = None  # one per actor: each drives its own
        self._thread_count = 0

    def _scattered(self, specs: tuple[EnvSpec, ...]) -> Any:
        """The future of ``specs`` on every worker (scattered on first use)."""
        fut = self._specs.get(specs)
        if fut is None:
            fut = self._client.scatter(specs, broadcast=True, hash=False)
            self._specs[specs] = fut
        return fut

    def _evaluators(self) -> list[tuple[str, Any]]:
        """(worker address, its :class:`Evaluator` actor) for every worker alive: the set of
        workers is looked up on the first map, after a lost actor, and then at most every
        :data:`DASK_WORKERS_SECONDS` (a scheduler round trip), so that workers that join or
        come back get actors of their own."""
        now = time.monotonic()
        if self._actors and now - self._looked < DASK_WORKERS_SECONDS:
            return list(self._actors.items())
        self._looked = now
        alive = list(self._client.scheduler_info().get("workers", {}))
        for a in [a for a in self._actors if a not in alive]:
            del self._actors[a]
            self._loaded.pop(a, None)
        new = [a for a in alive if a not in self._actors]
        futures = [
            self._client.submit(
                Evaluator, actor=True, workers=[a], allow_other_workers=False, pure=False
            )
            for a in new
        ]
        for a, f in zip(new, futures, strict=True):
            self._actors[a] = f.result()
            self._loaded[a] = set()
        self.workers = max(1, len(self._actors))
        if self._threads is None or self._thread_count < len(self._actors):
            if self._threads is not None:
                self._threads.shutdown()
            self._threads = ThreadPoolExecutor(self.workers, thread_name_prefix="evobt-dask")
            self._thread_count = self.workers
        return list(self._actors.items())

    def map(self, tasks: list[EvalTask], progress: Progress = None) -> list[EvalResult]:
        if not tasks:
            return []
        size = dask_chunk_size(len(tasks), self.workers, self._task_s)
        specs = tuple(dict.fromkeys(t.env for t in tasks))
        which = {spec: i for i, spec in enumerate(specs)}
        packed = [(which[t.env], t.tree_text, t.seeds) for t in tasks]
        chunks = [packed[i : i + size] for i in range(0, len(packed), size)]
        done: list[list[EvalResult] | None] = [None] * len(chunks)
        if not self._map_actors(specs, chunks, done, progress):
            self._looked = -math.inf  # a worker was lost: look again on the next map
            self._map_tasks(specs, chunks, done, progress)
        out = [r for results in done for r in results]  # type: ignore[union-attr]
        self._task_s = sum(r.seconds for r in out) / len(out)
        return out

    def _map_actors(
        self,
        specs: tuple[EnvSpec, ...],
        chunks: list[list[Any]],
        done: list[list[EvalResult] | None],
        progress: Progress,
    ) -> bool:
        """Evaluate ``chunks`` on the actors into ``done``; False when an actor failed (the
        chunks it held are left ``None``)."""
        actors = self._evaluators()
        if not actors:
            return False
        key = self._spec_keys.setdefault(specs, len(self._spec_keys))
        todo = iter(range(len(chunks)))
        lock = threading.Lock()
        finished: queue.SimpleQueue = queue.SimpleQueue()

        def drive(j: int) -> None:
            (address, actor), i = actors[j], None
            try:
                loaded = self._loaded[address]
                if key not in loaded:
                    actor.load(key, specs).result()
                    loaded.add(key)
                while True:
                    with lock:
                        i = next(todo, None)
                    if i is None:
                        break
                    finished.put((i, actor.evaluate(key, chunks[i]).result()))
                    i = None
            except Exception as exc:  # the worker or its connection is gone
                self._loaded[address] = set()
                finished.put((i, exc))
            finally:
                finished.put(None)  # this actor is done

        assert self._threads is not None
        for j in range(len(actors)):
            self._threads.submit(drive, j)
        running, ok = len(actors), True
        while running:
            item = finished.get()
            if item is None:
                running -= 1
            elif isinstance(item[1], Exception):
                ok = False
            else:
                done[item[0]] = item[1]
                if progress:
                    progress(len(item[1]))
        return ok

    def _map_tasks(
        self,
        specs: tuple[EnvSpec, ...],
        chunks: list[list[Any]],
        done: list[list[EvalResult] | None],
        progress: Progress,
    ) -> None:
        """Evaluate the chunks still ``None`` in ``done`` as dask tasks (the scheduler places
        and, when a worker is lost, retries them)."""
        from distributed import as_completed

        left = [i for i, results in enumerate(done) if results is None]
        if not left:
            return
        spec_future = self._scattered(specs)
        # pure=False: identical chunks must each run (and never collapse into one key)
        futures = self._client.map(
            evaluate_packed, [spec_future] * len(left), [chunks[i] for i in left], pure=False
        )
        index = {f.key: i for f, i in zip(futures, left, strict=True)}
        # with_results: each chunk's results come with its completion, not one gather each
        for f, results in as_completed(futures, with_results=True):
            done[index[f.key]] = results
            if progress:
                progress(len(results))

    def on_workers(self, fn: Callable[[], Any]) -> list[Any]:
        return list(self._client.run(fn).values())

    def close(self) -> None:
        if self._threads is not None:
            self._threads.shutdown()
            self._threads = None
        self._actors.clear()
        self._specs.clear()
        self._client.close()
        if self._cluster is not None:
            self._cluster.close()


def evaluate_packed(
    specs: tuple[EnvSpec, ...], items: list[tuple[int, str, tuple[int, ...]]]
) -> list[EvalResult]:
    """:func:`~evobt.evo.evaluation.evaluate_task` over tasks sent as (index into ``specs``,
    tree text, seeds), in order (one remote call per chunk)."""
    return [evaluate_task(EvalTask(specs[i], text, seeds)) for i, text, seeds in items]


#: backend name -> factory(workers, start_method, dask_address): the one list of backends
BACKENDS: dict[str, Callable[[int, str, str], Backend]] = {
    "serial": lambda workers, start_method, address: SerialBackend(),
    "process": lambda workers, start_method, address: ProcessBackend(workers, start_method),
    "dask": lambda workers, start_method, address: DaskBackend(address, workers),
}


def make_backend(
    name: str, *, workers: int = 0, start_method: str = "spawn", dask_address: str = ""
) -> Backend:
    """Build the backend called ``name`` (a key of :data:`BACKENDS`)."""
    try:
        factory = BACKENDS[name]
    except KeyError:
        raise ValueError(f"unknown backend {name!r}: expected {_or_list(list(BACKENDS))}") from None
    return factory(workers, start_method, dask_address)


def _or_list(names: list[str]) -> str:
    return ", ".join(names[:-1]) + " or " + names[-1] if len(names) > 1 else names[0]
