"""Faults and hostile inputs (issue 15): killed runs leave no process behind, SIGTERM stops a
run like Ctrl-C, checkpoints cannot run code, sizes and counts are bounded, run folders have
one writer. See docs/reliability.md for the table of what is covered."""

from __future__ import annotations

import os
import random
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from evobt.evo.checkpoint import load_checkpoint
from evobt.evo.engine import Evolution

from .helpers import log_without_time, run_toy

linux_only = pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="reads /proc")


def _stat(pid: int) -> tuple[str, int] | None:
    """(state, parent pid) of ``pid``, or None when it is gone."""
    try:
        text = Path(f"/proc/{pid}/stat").read_text()
    except (FileNotFoundError, ProcessLookupError):
        return None
    fields = text[text.rindex(")") + 2 :].split()
    return fields[0], int(fields[1])


def _descendants(pid: int) -> set[int]:
    """Every living process below ``pid``."""
    parents: dict[int, list[int]] = {}
    for p in Path("/proc").iterdir():
        if p.name.isdigit():
            st = _stat(int(p.name))
            if st is not None:
                parents.setdefault(st[1], []).append(int(p.name))
    out, todo = set(), [pid]
    while todo:
        for child in parents.get(todo.pop(), []):
            out.add(child)
            todo.append(child)
    return out


def _alive(pids: set[int]) -> set[int]:
    return {p for p in pids if (st := _stat(p)) is not None and st[0] != "Z"}


def _slow_config(tmp: Path, backend: str, generations: int = 6) -> Path:
    cfg = tmp / "slow.toml"
    cfg.write_text(
        f'name = "slow"\nseed = 3\ngenerations = {generations}\n[env]\nname = "toy_env:ToyEnv"\n'
        "delay = 0.002\n[population]\nsize = 16\n[evaluation]\n"
        f'backend = "{backend}"\nworkers = 2\ntest_episodes = 2\ntrain_episodes = 2\n'
    )
    return cfg


def _start(args: list[str]) -> subprocess.Popen:
    return subprocess.Popen(
        [sys.executable, "-m", "evobt.evo.cli", *args],
        env=os.environ.copy(),
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )


def _wait_for(pred, seconds: float = 90.0) -> bool:
    deadline = time.time() + seconds
    while time.time() < deadline:
        if pred():
            return True
        time.sleep(0.02)
    return False


def _generations_logged(out: Path) -> int:
    try:
        return len((out / "log.csv").read_text().splitlines()) - 1
    except FileNotFoundError:
        return 0


#: the kill test's random moments: (signal, seconds after the first generation is logged)
KILLS = [
    (sig, random.Random(15 + i).uniform(0.0, 1.0))
    for i, sig in enumerate([signal.SIGKILL, signal.SIGKILL, signal.SIGTERM, signal.SIGTERM])
]


@pytest.mark.slow
@linux_only
@pytest.mark.parametrize(("sig", "delay"), KILLS, ids=lambda v: getattr(v, "name", f"{v:.2f}s"))
def test_killing_a_process_backend_run_leaves_no_process_behind(tmp_path, sig, delay):
    out = tmp_path / "killed"
    proc = _start(["run", str(_slow_config(tmp_path, "process", 40)), "--out", str(out), "-q"])
    children: set[int] = set()
    try:

        def started() -> bool:
            children.update(_descendants(proc.pid))
            return _generations_logged(out) >= 1

        assert _wait_for(started), "the run logged no generation"
        time.sleep(delay)
        children.update(_descendants(proc.pid))
        assert len(children) >= 3, children  # two workers and the resource tracker
        proc.send_signal(sig)
        proc.wait(timeout=60)
        assert _wait_for(lambda: not _alive(children), 15), f"left behind: {_alive(children)}"
    finally:
        for p in _alive(children | {proc.pid}):
            os.kill(p, signal.SIGKILL)
    err = proc.stderr.read()
    assert _generations_logged(out) < 41, "the run finished before it was killed"
    if sig == signal.SIGTERM:
        assert proc.returncode == 143
        assert f"terminated (SIGTERM); continue with: evobt resume {out}" in err
        assert "Traceback" not in err


@pytest.mark.slow
@linux_only
def test_sigterm_stops_a_run_resumably_and_it_ends_like_the_run_left_alone(tmp_path):
    whole = run_toy(tmp_path, "whole", generations=6, env__delay=0.002)
    out = tmp_path / "stopped"
    proc = _start(["run", str(_slow_config(tmp_path, "serial")), "--out", str(out), "-q"])
    assert _wait_for(lambda: _generations_logged(out) >= 2)
    proc.send_signal(signal.SIGTERM)
    proc.wait(timeout=60)
    assert proc.returncode == 143, proc.stderr.read()
    assert _generations_logged(out) < 7, "the run finished before it was stopped"
    Evolution.resume(out, progress=False).run()
    assert log_without_time(out) == log_without_time(whole)


@pytest.mark.slow
@linux_only
def test_a_worker_killed_mid_run_gives_one_line_and_the_resume_command(tmp_path):
    out = tmp_path / "broken"
    proc = _start(["run", str(_slow_config(tmp_path, "process", 40)), "--out", str(out), "-q"])
    children: set[int] = set()
    try:
        assert _wait_for(lambda: _generations_logged(out) >= 1)
        children = _descendants(proc.pid)
        workers = [p for p in children if "spawn_main" in Path(f"/proc/{p}/cmdline").read_text()]
        assert workers
        os.kill(workers[0], signal.SIGKILL)
        proc.wait(timeout=60)
    finally:
        for p in _alive(children | {proc.pid}):
            os.kill(p, signal.SIGKILL)
    err = proc.stderr.read()
    assert proc.returncode == 1
    assert "Traceback" not in err
    assert (
        f"a worker process died (killed, or out of memory); the last checkpoint is intact: "
        f"continue with: evobt resume {out}" in err
    )


@pytest.mark.slow
@linux_only
def test_killing_a_study_leaves_no_process_behind(tmp_path):
    out = tmp_path / "study"
    cfg = _slow_config(tmp_path, "serial", 40)
    proc = _start(["study", str(cfg), "--seeds", "2", "--workers", "2", "--out", str(out), "-q"])
    children: set[int] = set()
    try:

        def started() -> bool:
            children.update(_descendants(proc.pid))
            return any(_generations_logged(d) >= 1 for d in out.glob("*/seed-*"))

        assert _wait_for(started), "no run of the study logged a generation"
        children.update(_descendants(proc.pid))
        assert len(children) >= 3, children
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=60)
        assert _wait_for(lambda: not _alive(children), 15), f"left behind: {_alive(children)}"
    finally:
        for p in _alive(children | {proc.pid}):
            os.kill(p, signal.SIGKILL)


# -- checkpoints hold plain data ------------------------------------------------------------


class _Exploit:
    """A pickle that creates a file when it is read."""

    def __init__(self, marker: Path) -> None:
        self.marker = marker

    def __reduce__(self):
        return (Path.touch, (self.marker,))


def _legacy_pickle(run_dir: Path) -> None:
    """Turn ``run_dir``'s checkpoint into the pickle an older evobt wrote."""
    import pickle

    from evobt.evo.evaluation import result_from_plain

    state = load_checkpoint(run_dir)
    state["cache"] = {(t, tuple(s)): result_from_plain(r) for t, s, r in state["cache"]}
    state["python_random"] = (
        state["python_random"][0],
        tuple(state["python_random"][1]),
        state["python_random"][2],
    )
    del state["config_sha256"]
    (run_dir / "checkpoint.pkl").write_bytes(pickle.dumps({**state, "version": 1}))
    (run_dir / "checkpoint.json").unlink()


def test_the_checkpoint_is_json_with_a_format_version_and_checksum(tmp_path):
    import hashlib
    import json

    d = run_toy(tmp_path, generations=2, selection__mode="nsga2")
    assert not (d / "checkpoint.pkl").exists()
    doc = json.loads((d / "checkpoint.json").read_text())
    assert doc["format"] == "evobt-checkpoint" and doc["version"] == 2
    body = json.dumps(doc["state"], sort_keys=True, separators=(",", ":"))
    assert doc["sha256"] == hashlib.sha256(body.encode()).hexdigest()
    state = load_checkpoint(d)
    assert state["generation"] == 2
    assert isinstance(state["cache"], list) and state["cache"]


def test_floats_round_trip_exactly_including_nan_infinities_and_signed_zero():
    import math
    import struct

    from evobt.evo.checkpoint import checkpoint_text, parse_checkpoint

    values = [0.1 + 0.2, -0.0, 5e-324, 1.7976931348623157e308, math.pi, 1 / 3, 2.0**60]
    special = [math.nan, math.inf, -math.inf]
    state = {"xs": values + special, "t": (1, (2.5, None)), "n": 10**30, "s": "é\u2028"}
    back = parse_checkpoint(checkpoint_text(state))
    bits = [struct.pack("<d", x) for x in back["xs"][: len(values)]]
    assert bits == [struct.pack("<d", x) for x in values]
    assert math.isnan(back["xs"][-3]) and back["xs"][-2:] == [math.inf, -math.inf]
    assert back["t"] == [1, [2.5, None]] and back["n"] == 10**30 and back["s"] == "é\u2028"


@pytest.mark.parametrize(
    ("edit", "message"),
    [
        (lambda t: t.replace('"generation":2', '"generation":1'), "sha256 does not match"),
        (lambda t: t.replace('"version":2', '"version":1'), "format version 1"),
        (lambda t: t[: len(t) // 2], "not JSON"),
        (lambda t: t.replace('"state":{', '"state":{"generation":0,'), "duplicate key"),
        (lambda t: t.replace('"generation":2', '"generation":NaN'), "NaN is not JSON"),
        (lambda t: '{"format":"evobt-checkpoint"}', "format version None"),
        (lambda t: "[]", "not an evobt checkpoint"),
    ],
)
def test_a_damaged_or_edited_checkpoint_is_refused_naming_the_file(tmp_path, edit, message):
    d = run_toy(tmp_path, generations=2)
    p = d / "checkpoint.json"
    p.write_text(edit(p.read_text()))
    with pytest.raises(ValueError, match=rf"checkpoint\.json: .*{message}"):
        Evolution.resume(d, progress=False)


def test_an_old_pickled_checkpoint_is_never_read_without_allow_pickle(tmp_path, capsys):
    import pickle

    from evobt.evo.cli.main import main

    d = run_toy(tmp_path, generations=1)
    marker = tmp_path / "pwned"
    (d / "checkpoint.json").unlink()
    (d / "checkpoint.pkl").write_bytes(pickle.dumps({"version": 1, "x": _Exploit(marker)}))
    assert main(["resume", str(d), "-q"]) == 2
    err = capsys.readouterr().err
    assert "can run code" in err and f"evobt resume --allow-pickle {d}" in err
    assert not marker.exists()


def test_study_never_unpickles_a_checkpoint_in_its_folder(tmp_path):
    import pickle

    from evobt.evo.analysis.study import run_study

    cfg = _slow_config(tmp_path, "serial", 2)
    marker = tmp_path / "pwned"
    run = tmp_path / "study" / "slow" / "seed-3"
    run.mkdir(parents=True)
    (run / "config.toml").write_text(cfg.read_text())
    (run / "checkpoint.pkl").write_bytes(pickle.dumps({"version": 1, "x": _Exploit(marker)}))
    with pytest.raises(ValueError, match="can run code"):
        run_study([cfg], 1, tmp_path / "study", workers=1)
    assert not marker.exists()


def test_an_old_pickle_resumes_with_allow_pickle_and_ends_like_the_run_left_alone(tmp_path):
    from evobt.evo.cli.main import main

    whole = run_toy(tmp_path, "whole", generations=4, selection__method="lexicase")
    part = run_toy(tmp_path, "part", generations=2, selection__method="lexicase")
    _legacy_pickle(part)
    assert main(["resume", str(part), "--allow-pickle", "-q", "--generations", "4"]) == 0
    assert log_without_time(part) == log_without_time(whole)
    assert (part / "checkpoint.json").is_file() and not (part / "checkpoint.pkl").exists()


def test_a_config_edited_after_the_start_is_refused_by_resume(tmp_path):
    d = run_toy(tmp_path, generations=1)
    cfg = d / "config.toml"
    cfg.write_text(cfg.read_text().replace("seed = 3", "seed = 4"))
    with pytest.raises(ValueError, match=r"config\.toml was changed after the run started"):
        Evolution.resume(d, progress=False)


def test_a_directory_named_like_the_checkpoint_is_reported_not_taken_for_none(tmp_path):
    d = run_toy(tmp_path, generations=1)
    (d / "checkpoint.json").unlink()
    (d / "checkpoint.json").mkdir()
    with pytest.raises(ValueError, match=r"checkpoint\.json: not a file"):
        Evolution.resume(d, progress=False)


def test_a_checkpoint_written_while_it_is_looked_for_is_read_not_called_a_non_file(
    tmp_path, monkeypatch
):
    # The race CI hit: a reader polls a running run's folder; the first checkpoint.json is
    # renamed into place between the reader's "is it a file?" and "does it exist?" checks.
    d = run_toy(tmp_path, generations=1)
    text = (d / "checkpoint.json").read_text()
    (d / "checkpoint.json").unlink()
    real_is_file = Path.is_file

    def appears_after_the_check(self):
        answer = real_is_file(self)
        if self.name == "checkpoint.json" and not answer:
            self.write_text(text)
        return answer

    monkeypatch.setattr(Path, "is_file", appears_after_the_check)
    try:
        state = load_checkpoint(d)
    except FileNotFoundError:
        return  # "not there yet" is a truthful answer for a file that did not exist
    assert state["generation"] == 1


# -- bounded memory and time ----------------------------------------------------------------


def test_a_huge_tree_is_refused_as_png_in_one_line_naming_its_size(tmp_path, capsys):
    from evobt.evo.cli.main import main

    tree = tmp_path / "huge.bt"
    tree.write_text("(-> " + " ".join(["object_in_gripper"] * 15_000) + ")")  # loads: < 20,000
    out = tmp_path / "huge.png"
    assert main(["show", str(tree), "--env", "fetch", "--format", "png", "-o", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "15001 nodes is too large to draw" in err
    assert not out.exists()


def test_a_wide_tree_is_drawn_shrunk_within_the_pixel_budget_or_refused(tmp_path, monkeypatch):
    from evobt.bt import draw, parse

    monkeypatch.setattr(draw, "MAX_PIXELS", 400_000)
    wide = parse("(-> " + " ".join(["a"] * 60) + ")")
    path = draw.draw_tree(wide, tmp_path / "wide.png")
    from PIL import Image

    w, h = Image.open(path).size
    assert w * h <= 400_000
    wider = parse("(-> " + " ".join(["a"] * 400) + ")")
    with pytest.raises(draw.DrawingTooLarge, match=r"401 nodes makes a \d+ x \d+ picture"):
        draw.draw_tree(wider, tmp_path / "wider.png")
    with pytest.raises(draw.DrawingTooLarge):  # replays paint through the same check
        draw.StatusPainter(draw.TreeDrawing(wider, scale=1.0))


@pytest.mark.parametrize(
    ("key", "value"),
    [
        ("population.size", "99999999999999999999"),
        ("population.size", "1000000"),
        ("evaluation.train_episodes", "100000000"),
        ("evaluation.test_episodes", "100000000"),
        ("generations", "1000000000"),
        ("variation.max_size", "10000000"),
        ("variation.max_depth", "100000"),
        ("selection.hall_of_fame", "1000000"),
        ("evaluation.workers", "100000"),
    ],
)
def test_sizes_episodes_and_counts_have_upper_bounds(key, value):
    from evobt.evo.config import ConfigError, resolve

    raw: dict = {"env": {"name": "fetch"}}
    table, _, last = key.rpartition(".")
    (raw.setdefault(table, {}) if table else raw)[last] = int(value)
    with pytest.raises(ConfigError, match=rf"'{key}' = {value}: expected an integer from"):
        resolve(raw)


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("(-> (repeat 1000000000000 (not a)) b)", "Repeat count 1000000000000 is over the limit"),
        ("(retry 1001 a)", "Retry count 1001 is over the limit of 1000"),
        ("(repeat " + "9" * 5000 + " a)", r"\(5000 digits\) is far too large"),
    ],
)
def test_repeat_and_retry_counts_are_capped_with_an_error_naming_the_place(text, message):
    from evobt.bt import parse
    from evobt.bt.errors import TreeError

    with pytest.raises(TreeError, match=rf"<text>:1:\d+: .*{message}"):
        parse(text, source="<text>")


def test_repeat_and_retry_counts_are_capped_in_every_format():
    from evobt.bt.nodes import GiveUpAfter, Leaf, Repeat, Retry

    for kind in (Repeat, Retry):
        kind(1000, Leaf("a"))
        with pytest.raises(ValueError, match="over the limit of 1000"):
            kind(1001, Leaf("a"))
    GiveUpAfter(5000, Leaf("a"))  # failures counted over an episode, never within one tick


# -- runs that can always be resumed; one writer per folder ---------------------------------


@pytest.mark.parametrize("file_name", ["my run.toml", "..toml", "-x.toml"])
def test_a_run_named_after_its_file_needs_a_valid_name(tmp_path, file_name):
    from evobt.evo.config import ConfigError, load_config

    cfg = tmp_path / file_name
    cfg.write_text('[env]\nname = "toy_env:ToyEnv"\n')
    with pytest.raises(ConfigError, match=r"the run is named after the file, but .* not a run"):
        load_config(cfg)


def test_config_file_mistakes_name_the_file(tmp_path):
    from evobt.evo.config import ConfigError, load_config

    with pytest.raises(ConfigError, match=rf"{tmp_path}: a folder, not a config file"):
        load_config(tmp_path)
    bad = tmp_path / "latin1.toml"
    bad.write_bytes('name = "caf\xe9"\n'.encode("latin-1"))
    with pytest.raises(ConfigError, match=r"latin1\.toml: not UTF-8 text"):
        load_config(bad)
    bom = tmp_path / "bom.toml"
    bom.write_bytes(b'\xef\xbb\xbfname = "bom"\n[env]\nname = "toy_env:ToyEnv"\n')
    assert load_config(bom)["name"] == "bom"


def test_non_finite_and_huge_weights_are_refused_by_every_env():
    from evobt.envs.registry import make

    for env, key in (("platformer", "distance"), ("fetch", "success")):
        for bad in (float("nan"), float("inf"), 1e308):
            with pytest.raises(ValueError, match="finite number of size at most 1e9"):
                make(env, weights={key: bad})


@pytest.mark.parametrize("bad", [float("nan"), float("inf"), -1e300])
def test_a_non_finite_fitness_stops_the_run_naming_the_tree(tmp_path, monkeypatch, bad):
    import toy_env
    from evobt.evo.evaluation import EvaluationError, _worker_env

    monkeypatch.setattr(toy_env.ToyEnv, "fitness", lambda self, metrics: bad)
    _worker_env.cache_clear()  # an env of this process made before the patch
    with pytest.raises(EvaluationError, match="non-finite|expected a finite number"):
        run_toy(tmp_path, generations=1)
    assert (tmp_path / "run" / "failed_tree.bt").is_file()


def test_two_runs_into_one_out_folder_never_share_it(tmp_path):
    from evobt.evo.runfolder import FolderBusy, RunFolder

    from .helpers import toy_config

    cfg = toy_config()
    out = tmp_path / "same"
    first = RunFolder.create(cfg, out)
    with pytest.raises(FolderBusy, match="another evobt process is writing this run folder"):
        RunFolder.create(cfg, out)
    first.unlock()
    with pytest.raises(FileExistsError, match="exists and is not empty"):
        RunFolder.create(cfg, out)


def test_runs_with_default_names_claim_distinct_folders(tmp_path):
    from evobt.evo.runfolder import RunFolder

    from .helpers import toy_config

    cfg = toy_config()
    folders = [RunFolder.create(cfg, None, tmp_path) for _ in range(3)]
    assert [f.path.name for f in folders] == ["toy", "toy-2", "toy-3"]


def test_a_second_resume_of_a_folder_in_use_is_refused(tmp_path):
    from evobt.evo.runfolder import FolderBusy

    d = run_toy(tmp_path, generations=1)
    first = Evolution.resume(d, progress=False)
    with pytest.raises(FolderBusy, match="another evobt process is writing"):
        Evolution.resume(d, progress=False)
    first.run(2)  # the lock ends with the run
    Evolution.resume(d, progress=False).run(3)


@pytest.mark.slow
@linux_only
def test_a_resume_while_the_run_goes_on_in_another_process_is_refused(tmp_path):
    out = tmp_path / "busy"
    proc = _start(["run", str(_slow_config(tmp_path, "serial", 40)), "--out", str(out), "-q"])
    try:
        assert _wait_for(lambda: _generations_logged(out) >= 1)
        second = subprocess.run(
            [sys.executable, "-m", "evobt.evo.cli", "resume", str(out), "-q"],
            capture_output=True,
            text=True,
            timeout=120,
        )
        assert second.returncode == 2
        assert "another evobt process is writing this run folder" in second.stderr
    finally:
        proc.kill()
        proc.wait()


def test_resume_without_a_checkpoint_next_to_a_log_says_so_and_keeps_the_log(tmp_path, capsys):
    from evobt.evo.cli.main import main

    d = run_toy(tmp_path, generations=3)
    (d / "checkpoint.json").unlink()
    log = (d / "log.csv").read_text()
    assert main(["resume", str(d), "-q"]) == 2
    err = capsys.readouterr().err
    assert "no checkpoint, but a log of 4 generation(s)" in err and "--restart" in err
    assert (d / "log.csv").read_text() == log
    assert main(["resume", str(d), "-q", "--restart"]) == 0


def test_resume_refuses_zero_generations(tmp_path, capsys):
    from evobt.evo.cli.main import main

    d = run_toy(tmp_path, generations=1)
    with pytest.raises(SystemExit):
        main(["resume", str(d), "--generations", "0"])
    assert "must be in 1..100000, got 0" in capsys.readouterr().err


def test_tree_files_accept_a_bom_and_refuse_duplicate_json_keys(tmp_path):
    from evobt.bt import load
    from evobt.bt.errors import TreeError

    for name, text in (("t.bt", "(-> a b)"), ("t.json", '{"type": "Leaf", "name": "a"}')):
        (tmp_path / name).write_bytes(b"\xef\xbb\xbf" + text.encode())
        load(tmp_path / name)
    (tmp_path / "d.json").write_text('{"type": "Leaf", "name": "a", "name": "b"}')
    with pytest.raises(TreeError, match=r"d\.json.*duplicate key 'name'"):
        load(tmp_path / "d.json")
    big = '{"type": "Repeat", "n": ' + "9" * 5000 + ', "child": {"type": "Leaf", "name": "a"}}'
    (tmp_path / "big.json").write_text(big)
    with pytest.raises(TreeError, match=r"big\.json: invalid JSON"):
        load(tmp_path / "big.json")


@pytest.mark.slow
@linux_only
@pytest.mark.parametrize("delay", [random.Random(8).uniform(0.0, 1.0) for _ in range(3)])
def test_ctrl_c_of_a_process_backend_run_prints_one_line_and_no_worker_traceback(tmp_path, delay):
    out = tmp_path / "ctrl-c"
    cfg = _slow_config(tmp_path, "process", 40)
    proc = subprocess.Popen(
        [sys.executable, "-m", "evobt.evo.cli", "run", str(cfg), "--out", str(out), "-q"],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,  # its own process group, as a terminal's foreground job
    )
    children: set[int] = set()
    try:
        assert _wait_for(lambda: _generations_logged(out) >= 1)
        children = _descendants(proc.pid)
        time.sleep(delay)
        os.killpg(proc.pid, signal.SIGINT)  # what Ctrl-C sends: the whole group
        proc.wait(timeout=60)
        assert _wait_for(lambda: not _alive(children), 15), f"left behind: {_alive(children)}"
    finally:
        for p in _alive(children | {proc.pid}):
            os.kill(p, signal.SIGKILL)
    err = proc.stderr.read()
    assert proc.returncode == 130
    assert "Traceback" not in err and "KeyboardInterrupt" not in err
    assert f"interrupted; continue with: evobt resume {out}" in err


def _claim(args) -> str:
    """In a child process: wait at the barrier, then try to claim the run folder."""
    barrier, cfg, out, root, results = args
    from evobt.evo.runfolder import RunFolder

    barrier.wait()
    try:
        folder = RunFolder.create(cfg, out, root)
    except FileExistsError as e:  # FolderBusy or "not empty"
        results.put(("refused", str(e)))
        return
    results.put(("claimed", str(folder.path)))
    time.sleep(0.2)  # hold the folder while the others try


@linux_only
@pytest.mark.parametrize("out", [True, False], ids=["same --out", "default names"])
def test_runs_started_at_the_same_moment_never_share_a_folder(tmp_path, out):
    import multiprocessing

    from .helpers import toy_config

    ctx = multiprocessing.get_context("fork")
    cfg = toy_config()
    for attempt in range(6):
        root = tmp_path / f"try{attempt}"
        target = root / "same" if out else None
        barrier, results = ctx.Barrier(4), ctx.Queue()
        procs = [
            ctx.Process(target=_claim, args=((barrier, cfg, target, root, results),))
            for _ in range(4)
        ]
        for p in procs:
            p.start()
        got = [results.get(timeout=60) for _ in procs]
        for p in procs:
            p.join(timeout=60)
        claimed = [path for what, path in got if what == "claimed"]
        if out:
            assert len(claimed) == 1, got
        else:
            assert len(set(claimed)) == len(claimed) == 4, got


def test_numpy_numbers_in_a_checkpoint_are_stored_as_plain_numbers():
    import numpy as np
    from evobt.evo.checkpoint import checkpoint_text, parse_checkpoint

    state = {"a": [np.float64(0.1), np.int64(7), np.float64("nan")], "b": (np.float32(0.5),)}
    back = parse_checkpoint(checkpoint_text(state))
    assert back["a"][:2] == [0.1, 7] and back["a"][2] != back["a"][2] and back["b"] == [0.5]
    with pytest.raises(TypeError, match="plain data only"):
        checkpoint_text({"x": object()})


def test_stopping_a_pool_waits_for_its_manager_thread_so_exit_writes_to_no_closed_pipe():
    # A run stopped by SIGTERM once printed Python 3.11's "OSError: Bad file descriptor" at
    # exit: concurrent.futures wrote to the manager thread's wake-up pipe as that thread
    # closed it. stop_pool returns only when that thread has ended, its pipe closed.
    from concurrent.futures import process as cf_process

    from evobt.evo.backends import process_pool, stop_pool

    pool = process_pool(2)
    futures = [pool.submit(time.sleep, 5) for _ in range(4)]
    assert _wait_for(lambda: any(f.running() for f in futures), 30)
    manager = pool._executor_manager_thread
    wakeup = cf_process._threads_wakeups[manager]
    stop_pool(pool)
    assert not manager.is_alive()
    assert wakeup._closed


def test_resume_of_a_run_killed_between_its_first_log_and_checkpoint_starts_it_again(
    tmp_path, capsys
):
    from evobt.evo.cli.main import main

    from .helpers import log_without_time

    whole = run_toy(tmp_path, "whole", generations=2)
    d = run_toy(tmp_path, generations=0)  # generation 0 logged, then its checkpoint
    (d / "checkpoint.json").unlink()  # as a kill between the two leaves it
    assert main(["resume", str(d), "-q", "--generations", "2"]) == 0
    assert "no checkpoint yet: starting it from generation 0" in capsys.readouterr().err
    assert log_without_time(d) == log_without_time(whole)


def test_a_resume_removes_the_temp_files_a_killed_write_left_and_nothing_else(tmp_path):
    d = run_toy(tmp_path, generations=1)
    stale = [d / ".checkpoint.json.k3j_9x0q", d / ".log.csv.abcdefgh", d / ".best.bt.0a1b2c3d"]
    for p in stale:
        p.write_text("half a file")
    kept = [d / ".notes.txt.abcdefgh", d / ".log.csv.short", d / "my.log.csv.abcdefgh"]
    for p in kept:
        p.write_text("the user's")
    Evolution.resume(d, progress=False).run(2)
    assert not [p for p in stale if p.exists()]
    assert all(p.read_text() == "the user's" for p in kept)


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["study", "x.toml", "--seeds", "100000000"], "--seeds: must be in 1..1000"),
        (["study", "x.toml", "--seeds", "2", "--workers", "99999"], "--workers: must be in 0"),
        (["resume", "x", "--workers", "5000"], "--workers: must be in 0..1024"),
        (["resume", "x", "--generations", "100000000"], "--generations: must be in 1..100000"),
        (["check-env", "fetch", "--episodes", "0"], "--episodes: must be in 1..100"),
        (["eval", "move", "--env", "fetch", "--episodes", "0"], "--episodes: must be in 1..100000"),
        (["study", "x.toml", "--seeds", "1", "--success-episodes", "-1"], "must be in 0..100000"),
        (["analyze", "x", "--env", "fetch", "--grid", "100000"], "--grid: must be in 2..200"),
        (["plan", "fetch", "--max-depth", "-1"], "--max-depth: must be in 1..50"),
    ],
)
def test_counts_given_on_the_command_line_have_bounds(args, message, capsys):
    from evobt.evo.cli.main import main

    with pytest.raises(SystemExit) as e:
        main(args)
    assert e.value.code == 2 and message in capsys.readouterr().err


def test_paths_that_cannot_be_read_or_written_name_the_file_and_exit_2(
    tmp_path, capsys, monkeypatch
):
    from pathlib import Path

    from evobt.evo.cli.main import main

    assert main(["show", "(-> a b)", "-o", str(tmp_path)]) == 2
    assert f"{tmp_path}: is a directory" in capsys.readouterr().err
    cfg = tmp_path / "locked.toml"
    cfg.write_text('name = "x"\n')
    real = Path.read_text

    def locked(self, *a, **k):
        if self.name == "locked.toml":
            raise PermissionError(13, "Permission denied", str(self))
        return real(self, *a, **k)

    monkeypatch.setattr(Path, "read_text", locked)
    assert main(["run", str(cfg), "-q"]) == 2
    assert f"{cfg}: cannot read the config file: Permission denied" in capsys.readouterr().err


def test_a_run_folders_config_that_is_not_utf8_is_named(tmp_path, capsys):
    from evobt.evo.cli.main import main

    d = run_toy(tmp_path, generations=0)
    with open(d / "config.toml", "ab") as f:
        f.write(b"\xff")
    assert main(["eval", str(d)]) == 2
    assert f"{d / 'config.toml'}: not UTF-8 text" in capsys.readouterr().err


@pytest.mark.parametrize(
    ("key", "value", "message"),
    [
        ("generation", "two", "generation 'two': expected an integer >= 0"),
        ("generation", -5, "generation -5: expected an integer >= 0"),
        ("population", [], "the population is empty"),
        ("total_evaluations", "x", "total_evaluations 'x': expected a number"),
    ],
)
def test_a_re_signed_checkpoint_with_impossible_values_is_refused_naming_the_file(
    tmp_path, key, value, message
):
    from evobt.evo.checkpoint import CheckpointError, load_checkpoint, save_checkpoint

    d = run_toy(tmp_path, generations=1)
    state = load_checkpoint(d)
    state[key] = value
    save_checkpoint(d, state)  # a valid checksum over the edited state
    with pytest.raises(CheckpointError, match=rf"checkpoint\.json: .*{re.escape(message)}"):
        Evolution.resume(d, progress=False)


def test_run_out_into_a_folder_that_is_no_run_folder_deletes_nothing(tmp_path, capsys):
    from evobt.evo.cli.main import main

    cfg = tmp_path / "c.toml"
    cfg.write_text('[env]\nname = "toy_env:ToyEnv"\n')
    user = tmp_path / "mine"
    user.mkdir()
    (user / "notes.txt").write_text("mine")
    (user / ".log.csv.20240105").write_text("a backup")  # looks like a temp file of ours
    assert main(["run", str(cfg), "--out", str(user), "-q"]) == 2
    assert "exists and is not empty" in capsys.readouterr().err
    assert (user / ".log.csv.20240105").read_text() == "a backup"


def test_a_missing_output_folder_is_named_with_the_file(tmp_path, capsys):
    from evobt.evo.cli.main import main

    out = tmp_path / "nodir" / "out.bt"
    assert main(["show", "(-> a b)", "-o", str(out)]) == 2
    assert f"{out}: no such file or directory" in capsys.readouterr().err


def test_options_that_do_not_fit_the_run_name_the_option(tmp_path, capsys):
    from evobt.evo.cli.main import main

    cfg = tmp_path / "c.toml"
    cfg.write_text('[env]\nname = "toy_env:ToyEnv"\n')
    assert main(["run", str(cfg), "--seed", "-5", "-q"]) == 2
    assert "--seed -5: expected an integer >= 0" in capsys.readouterr().err
    d = run_toy(tmp_path, generations=1)  # a serial run
    assert main(["resume", str(d), "--dask-address", "tcp://127.0.0.1:1", "-q"]) == 2
    err = capsys.readouterr().err
    assert "--dask-address is for the dask backend" in err and "'serial'" in err


def test_a_resume_with_nothing_to_run_says_so(tmp_path, capsys):
    from evobt.evo.cli.main import main

    d = run_toy(tmp_path, generations=3)
    log = (d / "log.csv").read_text()
    assert main(["resume", str(d), "--generations", "2", "-q"]) == 0
    assert "has 3 generations already (asked for 2): nothing to run" in capsys.readouterr().err
    assert (d / "log.csv").read_text() == log
