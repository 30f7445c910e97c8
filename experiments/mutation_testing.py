"""Mutation testing of the modules where a silent bug costs most (issue 17); not part of CI.

mutmut imports the mutated code from ``mutants/`` (``./``, ``src/`` or ``source/`` under it),
so it cannot mutate our package-dir layout (``bt/`` installed as ``evobt.bt``) in place. This
script lays out a copy as ``src/evobt/{bt,evo,envs}`` plus ``tests/`` in a work folder, writes a
``[tool.mutmut]`` table for the chosen group, runs ``mutmut run`` under ``nice`` and prints a
Markdown table of the score per module (killed / (killed + survived); timeouts count as
killed, mutants no test reaches count as survived).

    pip install mutmut            # 3.x; tested with 3.10 on Python 3.11
    python experiments/mutation_testing.py runner evaluation seeding
    python experiments/mutation_testing.py --list                  # the groups
    python experiments/mutation_testing.py sensors --jobs 1 --work /tmp/evobt-mutants

Each group names the modules and the test folders whose tests may kill their mutants (mutmut
runs, per mutant, only the tests that reached the mutated function). ``mutmut results`` and
``mutmut show NAME`` in ``<work>/<group>`` list and show the surviving mutants afterwards.
"""

from __future__ import annotations

import argparse
import fnmatch
import json
import os
import re
import shutil
import subprocess
import sys
import time
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

#: mutant name patterns of a group that mutates only some functions of a module
ONLY: dict[str, list[str]] = {
    "platformer-fitness": [
        "evobt.envs.platformer.env.xǁPlatformerEnvǁmetrics__mutmut_*",
        "evobt.envs.platformer.env.xǁPlatformerEnvǁfitness__mutmut_*",
        "evobt.envs.platformer.env.xǁPlatformerEnvǁ_condition_leaves__mutmut_*",
    ],
    "sensors-jump": ["evobt.envs.platformer.sensors.xǁSensesǁ_predict_jump__mutmut_*"],
    "plan-search-edits": [
        "evobt.bt.plan_search.x__best_edit__mutmut_*",
        "evobt.bt.plan_search.x__greedy__mutmut_*",
    ],
    "fetch-fitness": [
        "evobt.envs.fetch.env.xǁFetchEnvǁmetrics__mutmut_*",
        "evobt.envs.fetch.env.xǁFetchEnvǁfitness__mutmut_*",
        "evobt.envs.fetch.env.xǁFetchEnvǁ_delivered__mutmut_*",
        "evobt.envs.fetch.env.xǁFetchEnvǁ_remaining_distance__mutmut_*",
    ],
}

# dask's threads do not survive the fork mutmut runs each mutant in: its test hangs there
NO_DASK = [
    "--deselect",
    "tests/evo/test_engine.py::test_same_config_and_seed_give_the_same_log_on_every_backend",
]

# the tests that send signals to runs and time them: under mutmut's load and coverage they fail
# unmutated (a Ctrl-C test saw its run finish first), and they never check the checkpoint's
# contents
NO_SIGNALS = "not ctrl_c and not kill and not sigterm"

#: the evo tests that use the operators (tests/evo whole: 106 s for the stats run, and about
#: as long per surviving mutant, since every engine test reaches the operators)
OPERATOR_TESTS = [
    "tests/evo/test_operators.py",
    "tests/evo/test_engine_contracts.py",
    "tests/evo/test_engine.py",
    "tests/evo/test_lexicase.py",
]
#: the evo tests that write, read or resume from checkpoints
CHECKPOINT_TESTS = [
    "tests/evo/test_checkpoint.py",
    "tests/evo/test_reliability.py",
    "tests/evo/test_engine.py",
    "tests/evo/test_cli.py",
    "tests/evo/test_cli_frontdoor.py",
]

#: the bt tests that write or read BT.CPP XML (tests/bt whole: the planning and simplify
#: property tests never reach the XML modules)
XML_TESTS = [
    "tests/bt/test_btcpp_xml.py",
    "tests/bt/test_btcpp_import.py",
    "tests/bt/test_btcpp_import_counts.py",
    "tests/bt/test_btcpp_import_errors.py",
    "tests/bt/test_btcpp_import_includes.py",
    "tests/bt/test_btcpp_import_traces.py",
    "tests/bt/test_btcpp_export_refusals.py",
    "tests/bt/test_btcpp_ports.py",
    "tests/bt/test_btcpp_traces.py",
    "tests/bt/test_formats_roundtrip.py",
    "tests/bt/test_give_up_after.py",
    "tests/bt/test_node_kinds.py",
]
#: the tests of the fetch env (its leaves are read by nothing else in tests/envs)
FETCH_TESTS = [
    "tests/envs/test_fetch_env.py",
    "tests/envs/test_fetch_fitness.py",
    "tests/envs/test_fetch_leaves.py",
    "tests/envs/test_fetch_doomed.py",
    "tests/envs/test_fetch_period_state.py",
    "tests/envs/test_fetch_determinism.py",
    "tests/envs/test_episode_metrics_pinned.py",
]

#: the tests of the platformer's senses and its jump prediction
JUMP_TESTS = [
    "tests/envs/test_platformer_sensors.py",
    "tests/envs/test_platformer_jump_prediction.py",
    "tests/envs/test_episode_metrics_pinned.py",
]

#: the look-ahead's property tests over many generated domains (1-2 min each under load,
#: per mutant): the group keeps its tests of one behaviour each
NO_BULK = ["-k", "not measured_random_set and not side_effect_domains and not monotone_domains"]

#: group -> (modules under the evobt/ copy, test paths, extra pytest arguments)
GROUPS: dict[str, tuple[list[str], list[str], list[str]]] = {
    "runner": (["bt/runner.py", "bt/runner_kinds.py"], ["tests/bt"], []),
    "simplify": (["bt/simplify.py"], ["tests/bt"], []),
    "planning": (["bt/planning.py"], ["tests/bt"], []),
    "xml": (["bt/btcpp_xml.py", "bt/btcpp_import.py", "bt/btcpp_names.py"], XML_TESTS, []),
    "xml-names": (["bt/btcpp_names.py"], XML_TESTS, []),  # the xml group's third module alone
    "plan-search": (["bt/plan_search.py"], ["tests/bt/test_planning_lookahead.py"], NO_BULK),
    # the edit search's two functions alone (the group's last survivors)
    "plan-search-edits": (["bt/plan_search.py"], ["tests/bt/test_planning_lookahead.py"], NO_BULK),
    "evaluation": (["evo/evaluation.py", "evo/seeding.py"], ["tests/evo"], NO_DASK),
    "operators": (["evo/operators.py"], OPERATOR_TESTS, NO_DASK),
    "checkpoint": (["evo/checkpoint.py"], CHECKPOINT_TESTS, [*NO_DASK, "-k", NO_SIGNALS]),
    "sensors": (["envs/platformer/sensors.py"], ["tests/envs"], []),
    # the jump prediction alone, on the tests that ask it (the sensors group's slowest part)
    "sensors-jump": (["envs/platformer/sensors.py"], JUMP_TESTS, []),
    "platformer-fitness": (["envs/platformer/env.py"], ["tests/envs"], []),
    "fetch-leaves": (["envs/fetch/leaves.py"], FETCH_TESTS, []),
    "fetch-fitness": (["envs/fetch/env.py"], FETCH_TESTS, []),
}

#: folders the tests read besides tests/ (scripts, configs, docs, the reference results)
ALSO_COPY = ("experiments", "docs", "results")

# never useful under mutation: ruff would lint the trampolined copy
IGNORE = ["--ignore=tests/test_style.py", "-p", "no:cacheprovider"]


def lay_out(work: Path, modules: list[str], tests: list[str], extra: list[str]) -> None:
    """``work`` as a project mutmut understands: evobt/{bt,evo,envs}, tests/, pyproject.toml."""
    if work.exists():
        shutil.rmtree(work)
    (work / "src" / "evobt").mkdir(parents=True)
    for pkg in ("bt", "evo", "envs"):
        shutil.copytree(
            ROOT / pkg, work / "src" / "evobt" / pkg, ignore=shutil.ignore_patterns("__pycache__")
        )
    for folder in ("tests", *ALSO_COPY):
        shutil.copytree(ROOT / folder, work / folder, ignore=shutil.ignore_patterns("__pycache__"))
    cfg = {
        "source_paths": ["src/"],
        "also_copy": list(ALSO_COPY),
        "only_mutate": [f"src/evobt/{m}" for m in modules],
        "pytest_add_cli_args": [*IGNORE, *extra],
        "pytest_add_cli_args_test_selection": tests,
        "use_git_change_detection": False,
    }
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    lines = [
        # tests read the version from here (tests/evo/test_version.py)
        "[project]",
        f"name = {json.dumps(project['name'])}",
        f"version = {json.dumps(project['version'])}",
        "",
        "[tool.pytest.ini_options]",
        'testpaths = ["tests"]',
        'addopts = "-ra --import-mode=importlib"',
        'markers = ["slow: longer end-to-end tests"]',
        "",
        "[tool.mutmut]",
        *(f"{k} = {json.dumps(v)}" for k, v in cfg.items()),
    ]
    (work / "pyproject.toml").write_text("\n".join(lines) + "\n")
    # mutmut copies only the files it mutates into mutants/; the others must be there too (else
    # they are imported from the installed evobt, which imports the unmutated modules), and
    # must not be there for the mutated ones (else mutmut takes them as already mutated)
    shutil.copytree(work / "src", work / "mutants" / "src")
    for m in modules:
        (work / "mutants" / "src" / "evobt" / m).unlink()


def mutmut(work: Path, *args: str, jobs: int | None = None) -> subprocess.CompletedProcess:
    env = dict(os.environ)
    # subprocesses that a test starts (the CLI, spawned workers) import the mutated copy too
    env["PYTHONPATH"] = str(work / "mutants" / "src") + os.pathsep + env.get("PYTHONPATH", "")
    cmd = ["nice", "-n", "10", sys.executable, "-m", "mutmut", *args]
    if jobs is not None:
        cmd += ["--max-children", str(jobs)]
    return subprocess.run(cmd, cwd=work, env=env, capture_output=True, text=True)


_RESULT = re.compile(r"^\s*(evobt\.\S+?)__mutmut_\d+: (\S+)", re.M)


def scores(results_text: str, patterns: list[str] | None = None) -> dict[str, dict[str, int]]:
    """Per module: how many mutants ended in each state (``mutmut results --all true``), of
    the mutants matching ``patterns`` (all: None)."""
    out: dict[str, dict[str, int]] = {}
    for name, state in _RESULT.findall(results_text):
        if patterns and not any(fnmatch.fnmatch(f"{name}__mutmut_1", p) for p in patterns):
            continue
        module = re.sub(r"\.x(ǁ|_).*", "", name)
        if patterns:
            module += " (" + ", ".join(p.rsplit("ǁ", 1)[-1].split("__")[0] for p in patterns) + ")"
        out.setdefault(module, {}).setdefault(state, 0)
        out[module][state] += 1
    return out


def table(rows: dict[str, dict[str, int]]) -> str:
    head = "| module | mutants | killed | survived | no tests | timeout | other | score |"
    lines = [head, "|---|---:|---:|---:|---:|---:|---:|---:|"]
    for module, c in sorted(rows.items()):
        killed, timeout = c.get("killed", 0), c.get("timeout", 0)
        survived, untested = c.get("survived", 0), c.get("no tests", 0) + c.get("no", 0)
        other = sum(c.values()) - killed - timeout - survived - untested
        denom = killed + timeout + survived + untested
        score = f"{100 * (killed + timeout) / denom:.0f}%" if denom else "-"
        lines.append(
            f"| {module} | {sum(c.values())} | {killed} | {survived} | {untested} | {timeout} | "
            f"{other} | {score} |"
        )
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("groups", nargs="*", help="module groups (see --list); default: all")
    ap.add_argument("--list", action="store_true", help="list the groups and exit")
    ap.add_argument("--work", type=Path, default=Path("/tmp/evobt-mutation"), help="work folder")
    ap.add_argument("--jobs", type=int, default=2, help="mutants tested at once (default 2)")
    args = ap.parse_args(argv)
    if args.list:
        for name, (mods, tests, _x) in GROUPS.items():
            print(f"{name:20s} {' '.join(mods)}  <- {' '.join(tests)}")
        return 0
    all_rows: dict[str, dict[str, int]] = {}
    for group in args.groups or list(GROUPS):
        modules, tests, extra = GROUPS[group]
        work = args.work / group
        lay_out(work, modules, tests, extra)
        t0 = time.perf_counter()
        run = mutmut(work, "run", *ONLY.get(group, []), jobs=args.jobs)
        (work / "run.log").write_text(run.stdout + run.stderr)
        if "not checked" in mutmut(work, "results").stdout:  # a first run sometimes stops early
            run = mutmut(work, "run", *ONLY.get(group, []), jobs=args.jobs)
            (work / "run-2.log").write_text(run.stdout + run.stderr)
        res = mutmut(work, "results", "--all", "true")
        patterns = ONLY.get(group)
        rows = scores(res.stdout, patterns)
        took = time.perf_counter() - t0
        print(f"## {group} ({took / 60:.1f} min)\n", flush=True)
        if not rows:
            print(run.stdout[-3000:], run.stderr[-3000:], sep="\n")
            continue
        print(table(rows) + "\n", flush=True)
        (work / "results.txt").write_text(res.stdout)
        all_rows.update(rows)
    if len(all_rows) > 1:
        print("## all\n\n" + table(all_rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
