"""evo/checkpoint.py's own contracts, pinned by mutation testing (docs/testing.md): what each
refusal says, and what reading an old pickled checkpoint keeps. The end-to-end checkpoint tests
(resume, damage, races) are in test_reliability.py."""

from __future__ import annotations

import math
import pickle
from pathlib import Path

import pytest
from evobt.evo.checkpoint import (
    CheckpointError,
    checkpoint_text,
    load_checkpoint,
    parse_checkpoint,
)
from evobt.evo.evaluation import EvalResult, result_to_plain
from hypothesis import given, settings
from hypothesis import strategies as st

INTACT = "the run folder's other files are intact, but this run cannot be resumed from it"


def test_a_refused_checkpoint_says_the_other_files_are_intact_and_it_cannot_resume():
    with pytest.raises(CheckpointError) as e:
        parse_checkpoint("[]", "run/checkpoint.json")
    assert str(e.value) == f"run/checkpoint.json: not an evobt checkpoint; {INTACT}"


def test_a_bad_float_tag_is_refused_naming_the_tag():
    text = checkpoint_text({"x": math.nan}).replace('"nan"', '"nope"')
    with pytest.raises(CheckpointError, match=r"not JSON: bad \$float value 'nope'"):
        parse_checkpoint(text)


def test_non_string_keys_and_non_plain_values_are_refused_naming_them():
    # a NaN sends the entry through to_plain, which checks every key
    with pytest.raises(TypeError, match="checkpoint keys must be strings, got 1"):
        checkpoint_text({"x": {1: math.nan}})
    with pytest.raises(TypeError, match="a checkpoint holds plain data only, got object"):
        checkpoint_text({"x": object()})


@pytest.mark.parametrize("value", [{1: 2.0}, [{"a": {3: "b"}}], ({"k": [{2: 1}]},)])
def test_a_nested_key_that_is_not_text_is_refused_without_a_nan_too(value):
    # plain JSON data takes the fast path, whose encoder would write the key 1 as "1"
    with pytest.raises(TypeError, match="checkpoint keys must be strings, got [123]"):
        checkpoint_text({"x": value})


plain = st.recursive(
    st.none() | st.booleans() | st.integers() | st.floats() | st.text(max_size=5),
    lambda inner: st.lists(inner, max_size=4) | st.dictionaries(st.text(max_size=3), inner),
    max_leaves=12,
)


@settings(max_examples=200, deadline=None)
@given(st.lists(plain, max_size=6))
def test_a_list_written_from_its_items_texts_is_the_list_written_whole(items):
    from evobt.evo.checkpoint import json_list, json_text

    whole = checkpoint_text({"cache": items})
    assert checkpoint_text({"cache": json_list([json_text(i) for i in items])}) == whole


def test_text_keys_that_look_like_numbers_are_kept():
    state = {"x": {"1": [1.5, {"true": "null"}], "-2": ["3", "NaN"]}}
    assert parse_checkpoint(checkpoint_text(state)) == state


def _write_pickle(run_dir: Path, state: object) -> None:
    run_dir.mkdir(exist_ok=True)
    (run_dir / "checkpoint.pkl").write_bytes(pickle.dumps(state))


def test_the_pickle_refusal_says_why_and_how_to_go_on(tmp_path):
    _write_pickle(tmp_path, {"version": 1})
    with pytest.raises(CheckpointError) as e:
        load_checkpoint(tmp_path)
    path = tmp_path / "checkpoint.pkl"
    assert str(e.value) == (
        f"{path}: a checkpoint in the pickle format of an older evobt, which can run code when "
        "read, so evobt does not read it. If you trust this file (you made it), continue "
        f"with: evobt resume --allow-pickle {tmp_path} (the next checkpoint is written as "
        "checkpoint.json)"
    )


def test_an_allowed_pickle_that_is_a_directory_or_damaged_is_refused_naming_it(tmp_path):
    (tmp_path / "checkpoint.pkl").mkdir()
    with pytest.raises(CheckpointError, match=r"checkpoint\.pkl: not a file; this run cannot"):
        load_checkpoint(tmp_path, allow_pickle=True)
    (tmp_path / "checkpoint.pkl").rmdir()
    (tmp_path / "checkpoint.pkl").write_bytes(b"not a pickle")
    with pytest.raises(CheckpointError) as e:
        load_checkpoint(tmp_path, allow_pickle=True)
    assert str(e.value).startswith(f"{tmp_path / 'checkpoint.pkl'}: damaged checkpoint (")
    assert "UnpicklingError: " in str(e.value) and str(e.value).endswith(f"; {INTACT}")


@pytest.mark.parametrize(("state", "found"), [({"version": 2}, "2"), ([1], "None")])
def test_an_allowed_pickle_of_another_version_is_refused_naming_the_version(tmp_path, state, found):
    _write_pickle(tmp_path, state)
    with pytest.raises(CheckpointError) as e:
        load_checkpoint(tmp_path, allow_pickle=True)
    path = tmp_path / "checkpoint.pkl"
    assert str(e.value) == f"{path}: not an evobt checkpoint of version 1 (found {found})"


def test_an_old_pickles_fitness_cache_is_carried_over_as_plain_data(tmp_path):
    res = EvalResult(fitness=1.5, per_episode=(1.0, 2.0), episodes=2, steps=10)
    _write_pickle(tmp_path, {"version": 1, "cache": {("(-> a b)", (3, 4)): res}, "g": 7})
    state = load_checkpoint(tmp_path, allow_pickle=True)
    assert state["cache"] == [["(-> a b)", [3, 4], result_to_plain(res)]]
    assert state["g"] == 7
    _write_pickle(tmp_path, {"version": 1, "g": 7})  # no cache at all: an empty one
    assert load_checkpoint(tmp_path, allow_pickle=True)["cache"] == []


def test_the_exact_refusals_of_a_damaged_or_edited_checkpoint():
    good = checkpoint_text({"generation": 2})
    cases = {
        good.replace('"generation":2', '"generation":1'): (
            "damaged or edited checkpoint (its sha256 does not match its contents)"
        ),
        '{"format":"evobt-checkpoint","version":2,"sha256":"0"}': "damaged checkpoint (no state)",
    }
    for text, what in cases.items():
        with pytest.raises(CheckpointError) as e:
            parse_checkpoint(text, "d/checkpoint.json")
        assert str(e.value) == f"d/checkpoint.json: {what}; {INTACT}"


def test_a_top_level_key_that_is_not_text_is_refused_naming_it():
    with pytest.raises(TypeError, match="checkpoint keys must be strings, got 1"):
        checkpoint_text({1: 2})


def test_loading_names_the_folder_when_there_is_no_checkpoint_and_the_file_when_damaged(
    tmp_path,
):
    with pytest.raises(FileNotFoundError) as e:
        load_checkpoint(tmp_path)
    assert str(e.value) == f"{tmp_path}: no checkpoint.json"
    (tmp_path / "checkpoint.json").write_text("{")
    with pytest.raises(CheckpointError, match=rf"^{tmp_path / 'checkpoint.json'}: damaged"):
        load_checkpoint(tmp_path)


def test_a_fifo_named_like_the_checkpoint_is_refused_without_hanging(tmp_path):
    import os
    import threading

    fifo = tmp_path / "checkpoint.json"
    os.mkfifo(fifo)
    got: list[BaseException] = []
    reader = threading.Thread(target=lambda: _catch(got, tmp_path), daemon=True)
    reader.start()
    reader.join(10)
    if reader.is_alive():  # it blocks in open(): let it go, then fail
        os.close(os.open(fifo, os.O_WRONLY | os.O_NONBLOCK))
        reader.join(5)
        pytest.fail("load_checkpoint hung opening a FIFO")
    assert len(got) == 1 and isinstance(got[0], CheckpointError)
    assert str(got[0]) == f"{fifo}: not a file; this run cannot be resumed from it"


def _catch(got: list[BaseException], run_dir: Path) -> None:
    try:
        load_checkpoint(run_dir)
    except BaseException as e:  # noqa: BLE001 - the test inspects what was raised
        got.append(e)


def test_write_atomic_writes_text_and_bytes_through_a_hidden_temp_file_in_the_same_folder(
    tmp_path, monkeypatch
):
    import os

    from evobt.evo.checkpoint import write_atomic

    seen: list[list[str]] = []
    real_fsync = os.fsync

    def fsync(fd: int) -> None:
        seen.append(sorted(p.name for p in tmp_path.iterdir()))
        real_fsync(fd)

    monkeypatch.setattr(os, "fsync", fsync)
    write_atomic(tmp_path / "a.txt", "é")
    write_atomic(tmp_path / "b.bin", b"\x00\xff")
    assert (tmp_path / "a.txt").read_text(encoding="utf-8") == "é"
    assert (tmp_path / "b.bin").read_bytes() == b"\x00\xff"
    # while written, each was a dot-file named after its target, next to it
    assert [n[0].split(".")[1] for n in seen] == ["a", "b"]
    assert seen[0][0].startswith(".a.txt.") and seen[1][-1] == "a.txt"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.txt", "b.bin"]


def test_the_config_digest_ignores_only_generations_and_the_free_evaluation_keys():
    from evobt.evo.checkpoint import config_digest
    from evobt.evo.config import resolve

    base = resolve({})
    digest = config_digest(base)

    def changed(section: str | None, key: str, value: object) -> str:
        cfg = {k: dict(v) if isinstance(v, dict) else v for k, v in base.items()}
        (cfg if section is None else cfg[section])[key] = value
        return config_digest(cfg)

    assert changed(None, "generations", base["generations"] + 5) == digest
    assert changed("evaluation", "workers", 7) == digest
    assert changed("evaluation", "backend", "process") == digest
    assert changed("evaluation", "train_episodes", base["evaluation"]["train_episodes"] + 1) != (
        digest
    )
    assert changed(None, "seed", base["seed"] + 1) != digest


def test_write_atomic_makes_shared_readable_files_and_cleans_up_after_a_failed_rename(
    tmp_path, monkeypatch
):
    import os
    import stat

    from evobt.evo.checkpoint import write_atomic

    target = tmp_path / "checkpoint.json"
    write_atomic(target, "old")
    assert stat.S_IMODE(target.stat().st_mode) == 0o644

    def no_rename(src: str, dst: str) -> None:
        raise OSError("disk gone")

    monkeypatch.setattr(os, "replace", no_rename)
    with pytest.raises(OSError, match="disk gone"):
        write_atomic(target, "new")
    assert [p.name for p in tmp_path.iterdir()] == ["checkpoint.json"]  # no temp file left
    assert target.read_text() == "old"


def test_a_run_writes_its_cache_from_kept_texts_exactly_as_encoded_whole(tmp_path):
    from evobt.evo.engine import Evolution

    from .helpers import run_toy

    run = run_toy(tmp_path, "run", generations=2)
    text = (run / "checkpoint.json").read_text()
    state = parse_checkpoint(text)
    assert text == checkpoint_text(state)  # the kept texts are the canonical encoding
    evo = Evolution.resume(run, progress=False)  # a new cache object, texts made anew
    evo.run(4)
    again = load_checkpoint(run)
    assert len(again["cache"]) == len(evo.cache.entries) > len(state["cache"])
    assert again["cache"][: len(state["cache"])] == state["cache"]
