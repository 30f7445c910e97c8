"""The ``evobt`` command line: run, resume, show, vocab, eval, plan.

Bad input never ends in a traceback: every user error is one message on stderr naming what was
wrong and where, and a non-zero exit (2 for bad input, 1 for a failed run).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from evobt.bt.errors import TreeError
from evobt.bt.nodes import Node
from evobt.bt.vocabulary import Vocabulary

EXIT_BAD_INPUT = 2
TABLE_METRICS = 7
EXIT_FAILED = 1


class UserError(Exception):
    """A mistake in the command line or its inputs; printed without a traceback."""


# -- helpers ---------------------------------------------------------------------------------


def _parse_kv(items: Sequence[str], what: str) -> dict[str, Any]:
    from evobt.evo.config import _parse_value

    out: dict[str, Any] = {}
    for item in items:
        if "=" not in item:
            raise UserError(f"{what} {item!r}: expected key=value")
        k, _, v = item.partition("=")
        out[k.strip()] = _parse_value(v.strip())
    return out


def _env(name: str, options: dict[str, Any]):
    from evobt.envs.registry import make

    try:
        return make(name, **options)
    except (TypeError, ValueError) as e:
        raise UserError(f"environment {name!r}: {e}") from None


def load_tree(arg: str, vocabulary: Vocabulary | None = None) -> Node:
    """A tree from a file (text, JSON or XML by suffix or content) or from literal text."""
    from evobt.bt.formats import load

    return load(arg, vocabulary)


def _env_args(p: argparse.ArgumentParser, env_required: bool = True) -> None:
    p.add_argument("--env", required=env_required, help="environment: fetch or platformer")
    p.add_argument("--scenario", help="fetch scenario (basic, battery, ...)")
    p.add_argument(
        "--env-opt",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="an environment option (repeatable), e.g. difficulty=2",
    )


def _env_options(args: argparse.Namespace) -> dict[str, Any]:
    opts = _parse_kv(args.env_opt, "--env-opt")
    if args.scenario:
        opts["scenario"] = args.scenario
    return opts


# -- commands --------------------------------------------------------------------------------


def cmd_run(args: argparse.Namespace) -> int:
    from evobt.evo import runfolder
    from evobt.evo.config import load_config
    from evobt.evo.engine import Evolution

    overrides = list(args.set)
    if args.seed is not None:
        overrides.append(f"seed={args.seed}")
    if args.workers is not None:
        overrides.append(f"evaluation.workers={args.workers}")
    if args.backend:
        overrides.append(f'evaluation.backend="{args.backend}"')
    if args.dask_address:
        overrides.append(f'evaluation.dask_address="{args.dask_address}"')
    if args.generations is not None:
        overrides.append(f"generations={args.generations}")
    cfg = load_config(args.config, overrides)
    evo = Evolution(cfg, Path("."), echo=_echo(args.quiet))  # validates before making a folder
    run_dir = runfolder.new_run_dir(cfg, args.out, args.results)
    evo.run_dir = run_dir
    print(f"evobt: run folder {run_dir}", file=sys.stderr)
    return _finish(evo, None)


def cmd_resume(args: argparse.Namespace) -> int:
    from evobt.evo.engine import Evolution

    run_dir = Path(args.run_dir)
    if not run_dir.is_dir():
        raise UserError(f"{run_dir}: no such run folder")
    evo = Evolution.resume(run_dir, echo=_echo(args.quiet))
    if args.workers is not None:
        evo.cfg["evaluation"]["workers"] = args.workers
    if args.backend:
        evo.cfg["evaluation"]["backend"] = args.backend
    if args.dask_address:
        evo.cfg["evaluation"]["dask_address"] = args.dask_address
    if evo.generation < 0:
        print(
            f"evobt: {run_dir} has no checkpoint yet: starting it from generation 0",
            file=sys.stderr,
        )
    else:
        print(f"evobt: resuming {run_dir} after generation {evo.generation}", file=sys.stderr)
    return _finish(evo, args.generations)


def _finish(evo: Any, generations: int | None) -> int:
    from evobt.evo.evaluation import EvaluationError

    try:
        evo.run(generations)
    except EvaluationError as e:
        print(
            f"evobt: {e}\n  the tree is saved in {evo.run_dir / 'failed_tree.bt'}, the "
            f"traceback in {evo.run_dir / 'failure.txt'}; the last checkpoint is intact",
            file=sys.stderr,
        )
        return EXIT_FAILED
    except KeyboardInterrupt:
        print(f"\nevobt: interrupted; continue with: evobt resume {evo.run_dir}", file=sys.stderr)
        return 130
    best = evo.run_dir / "best.bt"
    print(
        f"evobt: done. Results in {evo.run_dir}/ (log.csv, best.bt, best_simplified.bt, best.json, "
        f"best.xml, hall_of_fame.csv, checkpoint.pkl)",
        file=sys.stderr,
    )
    print(best.read_text(encoding="utf-8").strip())
    return 0


def _echo(quiet: bool):
    if quiet:
        return None
    return lambda msg: print(msg, file=sys.stderr, flush=True)


def cmd_show(args: argparse.Namespace) -> int:
    vocab = _env(args.env, _env_options(args)).vocabulary() if args.env else None
    tree = load_tree(args.tree, vocab)
    if args.format == "png":
        from evobt.bt.draw import draw_tree

        out = args.output or "tree.png"
        draw_tree(tree, out, vocabulary=vocab)
        print(out)
        return 0
    from evobt.bt.formats import dump

    text = dump(tree, args.format, vocab)
    if args.output:
        Path(args.output).write_text(text if text.endswith("\n") else text + "\n")
    else:
        print(text.rstrip("\n"))
    return 0


def cmd_vocab(args: argparse.Namespace) -> int:
    env = _env(args.env_name, _env_options(args))
    vocab = env.vocabulary()
    if args.json:
        print(json.dumps(vocab.to_dict(), indent=2))
        return 0
    print(f"conditions ({len(vocab.conditions)}):")
    for c in vocab.conditions:
        print(f"  {c}")
    print(f"actions ({len(vocab.actions)}):")
    for a in vocab.actions:
        print(f"  {a}")
    return 0


def _success(metrics: dict[str, float]) -> float:
    for key in ("success", "completed"):
        if key in metrics:
            return float(metrics[key])
    return float("nan")


def cmd_eval(args: argparse.Namespace) -> int:
    from evobt.envs.episode import run_episode

    if args.episodes < 1:
        raise UserError(f"--episodes {args.episodes}: expected at least 1")
    env = _env(args.env, _env_options(args))
    tree = load_tree(args.tree, env.vocabulary())
    seeds = [args.seed] if args.seed is not None else env.seeds(args.levels, args.episodes)
    start = time.perf_counter()
    episodes = []
    for s in seeds:
        res = run_episode(env, tree, s)
        episodes.append({"seed": s, "fitness": res.fitness, **res.metrics})
    seconds = time.perf_counter() - start
    n = len(episodes)
    keys = [k for k in episodes[0] if k != "seed"]
    mean = {k: sum(float(e[k]) for e in episodes) / n for k in keys}
    summary = {
        "env": args.env,
        "tree": args.tree,
        "levels": args.levels if args.seed is None else "seed",
        "fitness": mean["fitness"],
        "success_rate": sum(_success(e) for e in episodes) / n,
        "episodes": n,
        "steps": int(sum(float(e.get("physics_steps", 0)) for e in episodes)),
        "seconds": seconds,
        "mean": mean,
        "per_episode": episodes,
    }
    if args.json:
        print(json.dumps(summary, indent=2))
        return 0
    # the table shows the first metrics; --json has them all
    cols = ["seed", "fitness"] + [k for k in keys if k != "fitness"][:TABLE_METRICS]
    print("  ".join(f"{c[:12]:>12}" for c in cols))
    for e in episodes:
        print("  ".join(_cell(e[c]) for c in cols))
    print("  ".join(["        mean"] + [_cell(mean[c]) for c in cols[1:]]))
    print(
        f"fitness {summary['fitness']:.3f}  success rate {summary['success_rate']:.2f}  "
        f"episodes {n}  steps {summary['steps']}  {seconds:.2f}s"
    )
    return 0


def _cell(v: Any) -> str:
    if isinstance(v, float):
        return f"{v:12.3f}"
    return f"{v!s:>12}"


def cmd_plan(args: argparse.Namespace) -> int:
    from evobt.bt import planning

    env = _env(args.env_name, _env_options(args))
    goals = args.goal or env.goals()
    vocab = env.vocabulary()
    unknown = [g for g in goals if not vocab.is_condition(g)]
    if unknown:
        from evobt.bt.errors import did_you_mean

        raise UserError(
            "; ".join(
                f"goal {g!r} is not a condition of {args.env_name}: "
                f"{did_you_mean(g, vocab.conditions)}"
                for g in unknown
            )
        )
    from evobt.bt.formats import dump

    try:
        tree = planning.plan(
            goals, env.action_models(), max_depth=args.max_depth, form=args.form, conditions=vocab
        )
    except planning.ConflictError as e:
        print(f"evobt: {e}\n  the tree without the conflicting alternatives:", file=sys.stderr)
        print(dump(e.tree, args.format, vocab).rstrip("\n"))
        return EXIT_FAILED
    print(dump(tree, args.format, vocab).rstrip("\n"))
    return 0


# -- parser ----------------------------------------------------------------------------------


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="evobt", description="Evolve behaviour trees with genetic programming."
    )
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")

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
    r.add_argument("--backend", choices=["serial", "process", "dask"])
    r.add_argument("--dask-address", help="dask scheduler, e.g. tcp://host:8786")
    r.add_argument("--generations", type=int, help="generations after the initial one")
    r.add_argument("--out", help="run folder (new or empty); default results/<name>")
    r.add_argument("--results", default="results", help="folder for run folders")
    r.add_argument("-q", "--quiet", action="store_true", help="no per-generation lines")
    r.set_defaults(func=cmd_run)

    rs = sub.add_parser("resume", help="continue a run from its last checkpoint")
    rs.add_argument("run_dir")
    rs.add_argument("--generations", type=int, help="total generations to reach")
    rs.add_argument("--workers", type=int)
    rs.add_argument("--backend", choices=["serial", "process", "dask"])
    rs.add_argument("--dask-address")
    rs.add_argument("-q", "--quiet", action="store_true")
    rs.set_defaults(func=cmd_resume)

    s = sub.add_parser("show", help="print a tree as text, ASCII, JSON, XML, DOT or PNG")
    s.add_argument("tree", help="a tree file (.bt, .json, .xml) or tree text")
    s.add_argument(
        "--format", default="ascii", choices=["text", "ascii", "json", "xml", "dot", "png"]
    )
    s.add_argument("-o", "--output", help="write to this file instead of stdout")
    _env_args(s, env_required=False)
    s.set_defaults(func=cmd_show)

    v = sub.add_parser("vocab", help="list an environment's conditions and actions")
    v.add_argument("env_name", metavar="ENV")
    v.add_argument("--json", action="store_true")
    v.add_argument("--scenario")
    v.add_argument("--env-opt", action="append", default=[], metavar="KEY=VALUE")
    v.set_defaults(func=cmd_vocab)

    e = sub.add_parser("eval", help="run a tree in an environment and print its metrics")
    e.add_argument("tree", help="a tree file or tree text")
    _env_args(e)
    e.add_argument(
        "--levels",
        choices=["train", "test"],
        default="test",
        help="training or held-out episodes (default: test)",
    )
    e.add_argument("--episodes", type=int, default=10)
    e.add_argument("--seed", type=int, help="one episode with this seed")
    e.add_argument("--json", action="store_true")
    e.set_defaults(func=cmd_eval)

    pl = sub.add_parser("plan", help="backward-chain a tree from an environment's goals")
    pl.add_argument("env_name", metavar="ENV")
    pl.add_argument("--goal", action="append", help="goal condition (repeatable)")
    pl.add_argument("--max-depth", type=int, default=6)
    pl.add_argument(
        "--form",
        default="explicit",
        choices=["explicit", "implicit"],
        help="full backward-chained tree, or the two-level implicit-sequence form",
    )
    pl.add_argument("--format", default="ascii", choices=["text", "ascii", "json", "xml", "dot"])
    pl.add_argument("--scenario")
    pl.add_argument("--env-opt", action="append", default=[], metavar="KEY=VALUE")
    pl.set_defaults(func=cmd_plan)

    from evobt.evo import cli_bench, cli_visual

    cli_visual.add_commands(sub)
    cli_bench.add_commands(sub)
    return p


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``evobt`` console script."""
    from evobt.evo.config import ConfigError

    args = build_parser().parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except (UserError, TreeError, ConfigError, FileNotFoundError, FileExistsError) as e:
        print(f"evobt: error: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except ValueError as e:
        print(f"evobt: error: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except (OSError, ImportError) as e:  # unreadable files, dask unreachable or not installed
        print(f"evobt: error: {e}", file=sys.stderr)
        return EXIT_FAILED


if __name__ == "__main__":
    sys.exit(main())
