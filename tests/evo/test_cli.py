import json
import subprocess
import sys

import pytest
from evobt.evo.cli import main


def run_cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "evobt.evo.cli", *args], capture_output=True, text=True, timeout=120
    )


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["show", "(-> a (? b c)"], "1:14: unexpected end of text"),
        (["show", "(-> a"], "never closed"),
        (["run", "no_such.toml"], "no such config file"),
        (["vocab", "fetchh"], "did you mean 'fetch'"),
        (["resume", "no_such_dir"], "no such run folder"),
    ],
)
def test_bad_input_gives_one_clear_line_and_no_traceback(args, message, capsys):
    assert main(args) == 2
    err = capsys.readouterr().err
    assert message in err
    assert "Traceback" not in err


def test_bad_config_key_is_reported_by_the_console_script(tmp_path):
    cfg = tmp_path / "c.toml"
    cfg.write_text('[env]\nname = "toy_env:ToyEnv"\n[selection]\ntournament = 3\n')
    proc = run_cli("run", str(cfg), "--out", str(tmp_path / "r"))
    assert proc.returncode == 2
    assert "unknown key 'selection.tournament'" in proc.stderr
    assert "Traceback" not in proc.stderr
    assert not (tmp_path / "r").exists(), "no run folder for a config that cannot run"


def test_run_then_resume_from_the_command_line(tmp_path):
    cfg = tmp_path / "c.toml"
    cfg.write_text(
        'seed = 2\ngenerations = 2\n[env]\nname = "toy_env:ToyEnv"\n'
        '[population]\nsize = 8\n[evaluation]\nbackend = "serial"\n'
        "test_episodes = 1\ntrain_episodes = 1\n"
    )
    out = tmp_path / "r"
    proc = run_cli("run", str(cfg), "--out", str(out), "-q")
    assert proc.returncode == 0, proc.stderr
    assert "Results in" in proc.stderr
    proc = run_cli("resume", str(out), "--generations", "4", "-q")
    assert proc.returncode == 0, proc.stderr
    assert len((out / "log.csv").read_text().strip().splitlines()) == 1 + 5
    proc = run_cli("run", str(cfg), "--out", str(out))
    assert proc.returncode == 2 and "evobt resume" in proc.stderr


def test_failed_evaluation_exits_1_and_says_where_the_tree_is(tmp_path):
    cfg = tmp_path / "c.toml"
    cfg.write_text(
        'generations = 3\n[env]\nname = "toy_env:ToyEnv"\nfail_on = "jump"\n'
        '[population]\nsize = 40\n[evaluation]\nbackend = "serial"\n'
    )
    proc = run_cli("run", str(cfg), "--out", str(tmp_path / "r"), "-q")
    assert proc.returncode == 1
    assert "jump exploded" in proc.stderr and "failed_tree.bt" in proc.stderr
    assert "Traceback" not in proc.stderr


def test_vocab_json_lists_conditions_and_actions(capsys):
    assert main(["vocab", "toy_env:ToyEnv", "--json"]) == 0
    vocab = json.loads(capsys.readouterr().out)
    assert vocab["conditions"][0] == "at_goal" and "move" in vocab["actions"]


def test_eval_json_has_the_shared_keys(capsys):
    assert (
        main(
            [
                "eval",
                "(-> get_key open_door move)",
                "--env",
                "toy_env:ToyEnv",
                "--episodes",
                "3",
                "--json",
            ]
        )
        == 0
    )
    out = json.loads(capsys.readouterr().out)
    for key in ("fitness", "success_rate", "episodes", "steps", "seconds"):
        assert key in out
    assert out["episodes"] == 3


def test_plan_prints_the_backward_chained_tree(capsys):
    assert main(["plan", "toy_env:ToyEnv", "--format", "text"]) == 0
    assert capsys.readouterr().out.strip() == (
        "(? at_goal (-> (? door_open (-> (? has_key get_key) open_door)) move))"
    )
    assert main(["plan", "toy_env:ToyEnv", "--goal", "at_gaol"]) == 2
    assert "did you mean 'at_goal'" in capsys.readouterr().err


def test_out_pointing_at_a_file_is_refused(tmp_path, capsys):
    f = tmp_path / "afile"
    f.write_text("x")
    cfg = tmp_path / "c.toml"
    cfg.write_text('[env]\nname = "toy_env:ToyEnv"\n[evaluation]\nbackend = "serial"\n')
    assert main(["run", str(cfg), "--out", str(f), "-q"]) == 2
    assert "is a file" in capsys.readouterr().err


def test_check_env_passes_a_built_in_env_and_names_what_a_plug_in_lacks(capsys):
    from evobt.evo.cli import main

    assert main(["check-env", "fetch", "--episodes", "1"]) == 0
    assert "fetch: OK" in capsys.readouterr().out
    assert main(["check-env", "toy_env:ToyEnv", "--episodes", "1"]) == 1
    out = capsys.readouterr().out
    assert "step: NotImplementedError" in out and "1 problem(s)" in out
    assert main(["check-env", "fetchh"]) == 2
    assert "did you mean 'fetch'" in capsys.readouterr().err


@pytest.mark.parametrize(
    ("source", "message"),
    [
        ("class X(:\n    pass\n", "importing bad_env_mod raised SyntaxError"),
        ('raise RuntimeError("boom")\n', "importing bad_env_mod raised RuntimeError: boom"),
        (
            "from evobt.envs.fetch.env import FetchEnv\nclass X(FetchEnv):\n"
            '    def __init__(self):\n        raise KeyError("setting")\n',
            "its constructor raised KeyError: 'setting'",
        ),
    ],
    ids=["syntax error", "error at import", "error in the constructor"],
)
def test_an_env_of_ones_own_that_fails_to_load_is_one_line_not_a_traceback(
    tmp_path, monkeypatch, capsys, source, message
):
    from evobt.evo.cli import main

    (tmp_path / "bad_env_mod.py").write_text(source)
    monkeypatch.syspath_prepend(str(tmp_path))
    # check-env reports an error of the constructor as a problem of the env (exit 1)
    commands = ["vocab"] if "constructor" in message else ["check-env", "vocab"]
    for command in commands:
        monkeypatch.delitem(sys.modules, "bad_env_mod", raising=False)
        assert main([command, "bad_env_mod:X"]) == 2
        err = capsys.readouterr().err
        assert message in err and "'bad_env_mod:X'" in err and "Traceback" not in err


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["eval", "--agent", "lookahead", "--env", "fetch"], "plays the platformer"),
        (["eval", "--agent", "lookahead", "--env", "platformer", "--agent-opt", "dep=3"], "dep"),
        (
            ["eval", "--agent", "lookahead", "--env", "platformer", "--agent-opt", "depth=0"],
            "1..50",
        ),
        (["eval", "run_right", "--agent", "lookahead", "--env", "platformer"], "not both"),
        (["eval", "--env", "platformer"], "either a TREE or --agent"),
    ],
)
def test_bad_agent_input_names_what_is_wrong(args, message, capsys):
    assert main(args) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err


def test_eval_of_the_lookahead_agent_reports_the_keys_of_a_tree(capsys):
    common = ["--env", "platformer", "--env-opt", "level_length=40", "--episodes", "2", "--json"]
    assert main(["eval", "--agent", "lookahead", *common]) == 0
    agent = json.loads(capsys.readouterr().out)
    assert main(["eval", "run_right", *common]) == 0
    tree = json.loads(capsys.readouterr().out)
    assert agent.keys() == tree.keys() and agent["agent"] == "lookahead"
    assert agent["per_episode"][0].keys() == tree["per_episode"][0].keys()
    assert agent["success_rate"] >= tree["success_rate"]


def test_user_errors_of_the_application_layer_are_one_line_under_python_m(tmp_path):
    # UserError used to live in cli.py, which replay.py imported back: under
    # `python -m evobt.evo.cli` that was a second class, and the error a traceback
    proc = run_cli("replay", str(tmp_path), "--env", "fetch")
    assert proc.returncode == 2
    assert proc.stderr.startswith("evobt: error: ") and "Traceback" not in proc.stderr
    assert "is a run folder: its config.toml sets the environment" in proc.stderr


def test_run_takes_a_dask_address_verbatim_quotes_and_backslashes_included(tmp_path, monkeypatch):
    from evobt.evo.cli import main
    from evobt.evo.engine import Evolution

    seen = {}

    class Stop(Exception):
        pass

    def built(self, cfg, *args, **kw):
        seen["address"] = cfg["evaluation"]["dask_address"]
        raise Stop

    monkeypatch.setattr(Evolution, "__init__", built)
    cfg = tmp_path / "c.toml"
    cfg.write_text('[env]\nname = "toy_env:ToyEnv"\n')
    address = 'tcp://h"o\\st:8786'
    with pytest.raises(Stop):
        main(["run", str(cfg), "--backend", "dask", "--dask-address", address, "-q"])
    assert seen["address"] == address


def test_an_unknown_environment_or_agent_is_named_once_with_what_there_is(capsys):
    from evobt.evo.cli import main

    assert main(["vocab", "nope"]) == 2
    err = capsys.readouterr().err.strip()
    assert err == (
        "evobt: error: unknown environment 'nope': no close match in the environments "
        "(available: platformer, fetch)"
    )
    from evobt.envs.agents import make_agent
    from evobt.envs.platformer.env import PlatformerEnv

    with pytest.raises(ValueError, match="'zzz': no close match in the agents"):
        make_agent("zzz", PlatformerEnv())
