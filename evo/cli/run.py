"""``evobt run`` and ``evobt resume``: start a run from a config, continue one from its folder."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from evobt.evo.cli.common import EXIT_FAILED, echo, int_between, interrupted
from evobt.evo.inputs import UserError


def cmd_run(args: argparse.Namespace) -> int:
    """Run an experiment from a TOML config into a new run folder."""
    from evobt.evo.config import load_config
    from evobt.evo.engine import Evolution
    from evobt.evo.runfolder import RunFolder

    _check_shortcuts(args)
    overrides = list(args.set)
    if args.seed is not None:
        overrides.append(f"seed={args.seed}")
    if args.workers is not None:
        overrides.append(f"evaluation.workers={args.workers}")
    if args.backend:
        overrides.append(f"evaluation.backend={json.dumps(args.backend)}")
    if args.dask_address:  # a JSON string is a TOML string: quotes and backslashes escaped
        overrides.append(f"evaluation.dask_address={json.dumps(args.dask_address)}")
    if args.generations is not None:
        overrides.append(f"generations={args.generations}")
    cfg = load_config(args.config, overrides)
    evo = Evolution(cfg, echo=echo(args.quiet))  # validates before making a folder
    evo.folder = RunFolder.create(cfg, args.out, args.results)
    print(f"evobt: run folder {evo.run_dir}", file=sys.stderr)
    return _finish(evo, None)


def _check_shortcuts(args: argparse.Namespace) -> None:
    """Errors of ``--workers`` and ``--generations`` name the option, not ``--set``."""
    if args.workers is not None and args.workers < 0:
        raise UserError(f"--workers {args.workers}: expected an integer >= 0 (0: all cores)")
    if getattr(args, "generations", None) is not None and args.generations < 1:
        raise UserError(f"--generations {args.generations}: expected an integer >= 1")
    if getattr(args, "seed", None) is not None and args.seed < 0:
        raise UserError(f"--seed {args.seed}: expected an integer >= 0")


def cmd_resume(args: argparse.Namespace) -> int:
    """Continue a run from its last checkpoint."""
    from evobt.evo.engine import Evolution
    from evobt.evo.runfolder import RunFolder

    _check_shortcuts(args)
    run_dir = Path(args.run_dir)
    if not run_dir.is_dir():
        raise UserError(f"{run_dir}: no such run folder")
    folder = RunFolder(run_dir)
    if not folder.has_checkpoint() and not folder.in_first_generation() and not args.restart:
        n = folder.logged_generations()
        raise UserError(
            f"{run_dir}: no checkpoint, but a log of {n} generation(s): the run cannot be "
            f"continued. Run it into a new folder: evobt run {run_dir / 'config.toml'} --out "
            f"NEW_DIR (for a reference result: python experiments/reproduce.py NAME), or start "
            f"it again from generation 0 in place with 'evobt resume --restart {run_dir}' "
            f"(overwrites its log and best trees)"
        )
    evo = Evolution.resume(run_dir, echo=echo(args.quiet), allow_pickle=args.allow_pickle)
    if args.workers is not None:
        evo.set_evaluation(workers=args.workers)
    if args.backend:
        evo.set_evaluation(backend=args.backend)
    if args.dask_address:
        if evo.cfg["evaluation"]["backend"] != "dask":
            raise UserError(
                f"--dask-address is for the dask backend; this run evaluates with "
                f"{evo.cfg['evaluation']['backend']!r}: add --backend dask"
            )
        evo.set_evaluation(dask_address=args.dask_address)
    if evo.generation < 0:
        print(
            f"evobt: {run_dir} has no checkpoint yet: starting it from generation 0",
            file=sys.stderr,
        )
    else:
        print(f"evobt: resuming {run_dir} after generation {evo.generation}", file=sys.stderr)
        target = evo.conf.generations if args.generations is None else args.generations
        if target <= evo.generation:
            print(
                f"evobt: {run_dir} has {evo.generation} generations already (asked for "
                f"{target}): nothing to run; --generations N continues it to N",
                file=sys.stderr,
            )
    return _finish(evo, args.generations)


def _finish(evo: Any, generations: int | None) -> int:
    from concurrent.futures.process import BrokenProcessPool

    from evobt.evo.evaluation import EvaluationError

    d = evo.run_dir
    try:
        evo.run(generations)
    except EvaluationError as e:
        print(
            f"evobt: {e}\n  the tree is saved in {d / 'failed_tree.bt'}, the "
            f"traceback in {d / 'failure.txt'}; the last checkpoint is intact",
            file=sys.stderr,
        )
        return EXIT_FAILED
    except KeyboardInterrupt as e:  # Ctrl-C or SIGTERM
        return interrupted(e, f"continue with: evobt resume {d}")
    except BrokenProcessPool:
        print(
            "evobt: a worker process died (killed, or out of memory); the last checkpoint is "
            f"intact: continue with: evobt resume {d}",
            file=sys.stderr,
        )
        return EXIT_FAILED
    print(
        f"evobt: done. Results in {d}/ (log.csv, best.bt, best_simplified.bt, best.json, "
        f"best.xml, hall_of_fame.csv, checkpoint.json)",
        file=sys.stderr,
    )
    print(evo.folder.best_text().strip())
    return 0


def add_commands(sub: argparse._SubParsersAction) -> None:
    """Add ``run`` and ``resume`` to the ``evobt`` parser."""
    from evobt.evo.backends import BACKENDS

    r = sub.add_parser("run", help="run an evolution experiment from a TOML config")
    r.add_argument("config", help="experiment config, e.g. experiments/quickstart.toml")
    r.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="override a config key (repeatable), e.g. population.size=60",
    )
    r.add_argument("--seed", type=int, help="random seed (overrides the config)")
    r.add_argument("--workers", type=int, help="worker processes (0: all cores)")
    r.add_argument("--backend", choices=list(BACKENDS))
    r.add_argument("--dask-address", help="dask scheduler, e.g. tcp://host:8786")
    r.add_argument("--generations", type=int, help="generations after the initial one")
    r.add_argument("--out", help="run folder (new or empty); default results/<name>")
    r.add_argument("--results", default="results", help="folder for run folders")
    r.add_argument("-q", "--quiet", action="store_true", help="no per-generation lines")
    r.set_defaults(func=cmd_run)

    rs = sub.add_parser("resume", help="continue a run from its last checkpoint")
    rs.add_argument("run_dir")
    rs.add_argument(
        "--generations", type=int_between(1, 100_000), help="total generations to reach (1..100000)"
    )
    rs.add_argument("--workers", type=int_between(0, 1024), help="0..1024 (0: all cores)")
    rs.add_argument("--backend", choices=list(BACKENDS))
    rs.add_argument("--dask-address")
    rs.add_argument("-q", "--quiet", action="store_true")
    rs.add_argument(
        "--allow-pickle",
        action="store_true",
        help="read an older evobt's checkpoint.pkl (a pickle can run code: only a file you "
        "trust); the next checkpoint is written as checkpoint.json",
    )
    rs.add_argument(
        "--restart",
        action="store_true",
        help="a run folder whose checkpoint is missing: start it again from generation 0, "
        "overwriting its log",
    )
    rs.set_defaults(func=cmd_resume)
