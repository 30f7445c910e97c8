"""``evobt show``, ``vocab``, ``eval`` and ``plan``: trees and environments without evolution."""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import Any

from evobt.envs.agents import AGENTS, make_agent
from evobt.evo.cli.common import (
    EXIT_FAILED,
    add_env_args,
    add_env_options,
    env_from_args,
    env_options,
    int_between,
    parse_kv,
)
from evobt.evo.inputs import UserError, load_tree

TABLE_METRICS = 7
#: ``show`` formats that read XML leaves with ports: views (ports not shown) and XML (kept)
VIEWS_AND_XML = ("ascii", "dot", "andor", "png", "xml")


def cmd_show(args: argparse.Namespace) -> int:
    """Print (or write) a tree in one of the formats, or draw it as a PNG."""
    vocab = env_from_args(args.env, args).vocabulary() if args.env else None
    if args.format in VIEWS_AND_XML:  # BT.CPP leaves with ports: shown, or kept in XML
        from evobt.bt.btcpp_xml import to_xml
        from evobt.bt.formats import load_xml_tree

        doc = load_xml_tree(args.tree, vocab, tree_id=args.tree_id)
        if args.format == "xml":
            # ports only from an XML input (the one format that has them)
            ports = doc.ports if doc.ports else None
            return _write(args, to_xml(doc.tree, vocab, ports=ports, model=doc.model))
        tree = doc.tree
    else:  # text and JSON would drop ports: refused there
        tree = load_tree(args.tree, vocab, tree_id=args.tree_id)
    if args.format == "png":
        from evobt.bt.draw import draw_tree

        out = args.output or "tree.png"
        draw_tree(tree, out, vocabulary=vocab)
        print(out)
        return 0
    from evobt.bt.formats import dump

    return _write(args, dump(tree, args.format, vocab))


def _write(args: argparse.Namespace, text: str) -> int:
    if args.output:
        Path(args.output).write_text(text if text.endswith("\n") else text + "\n")
    else:
        print(text.rstrip("\n"))
    return 0


def cmd_vocab(args: argparse.Namespace) -> int:
    """List an environment's conditions and actions."""
    vocab = env_from_args(args.env_name, args).vocabulary()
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


def cmd_eval(args: argparse.Namespace) -> int:
    """Run a tree for some episodes and print its metrics (a table, or JSON)."""
    from evobt.envs.episode import EpisodeResult, run_episode

    if (args.tree is None) == (args.agent is None):
        raise UserError(
            "eval: give either a TREE or --agent NAME (not both); a TREE may be a run folder"
        )
    run_dir = args.tree is not None and _is_dir(args.tree)
    if run_dir:  # a run folder: its best tree in the environment of its config, as in replay
        from evobt.evo.analysis.replay import load_target

        target = load_target(args.tree, args.env, env_options(args))
        env, tree = target.env, target.tree
        args.env = f"{target.env.name} (from {Path(args.tree) / 'config.toml'})"
    elif args.env is None:
        raise UserError("eval: give the environment with --env (fetch, platformer, ...)")
    else:
        env = env_from_args(args.env, args)
    if args.agent is not None:
        try:
            agent = make_agent(args.agent, env, **parse_kv(args.agent_opt, "--agent-opt"))
        except ValueError as e:
            raise UserError(f"--agent {args.agent}: {e}") from None
        play = agent.run_episode
    else:
        if not run_dir:
            tree = load_tree(args.tree, env.vocabulary())

        def play(seed: int) -> EpisodeResult:
            return run_episode(env, tree, seed)

    seeds = [args.seed] if args.seed is not None else env.seeds(args.levels, args.episodes)
    start = time.perf_counter()
    episodes = []
    for s in seeds:
        res = play(s)
        episodes.append({"seed": s, "fitness": res.fitness, **res.metrics})
    seconds = time.perf_counter() - start
    n = len(episodes)
    keys = [k for k in episodes[0] if k != "seed"]
    mean = {k: sum(float(e[k]) for e in episodes) / n for k in keys}
    summary = {
        "env": args.env,
        "tree": args.tree,
        "agent": args.agent,
        "levels": args.levels if args.seed is None else "seed",
        "fitness": mean["fitness"],
        "success_rate": sum(env.success(e) for e in episodes) / n,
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


def _is_dir(arg: str) -> bool:
    """Whether ``arg`` names a folder (False for tree text too long to be a file name)."""
    try:
        return Path(arg).is_dir()
    except OSError:
        return False


def _cell(v: Any) -> str:
    if isinstance(v, float):
        return f"{v:12.3f}"
    return f"{v!s:>12}"


def cmd_plan(args: argparse.Namespace) -> int:
    """Backward-chain a tree from the environment's goals (or ``--goal``)."""
    from evobt.bt import planning

    env = env_from_args(args.env_name, args)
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
            goals,
            env.action_models(),
            max_depth=args.max_depth,
            form=args.form,
            conditions=vocab,
            doomed_after=args.doomed_after,
            lookahead=not args.no_lookahead,
        )
    except planning.ConflictError as e:
        print(f"evobt: {e}\n  the tree without the conflicting alternatives:", file=sys.stderr)
        print(dump(e.tree, args.format, vocab).rstrip("\n"))
        return EXIT_FAILED
    except planning.PlanningError as e:  # the Python API's wording, in command-line terms
        raise UserError(str(e).replace("form='explicit'", "--form explicit")) from None
    print(dump(tree, args.format, vocab).rstrip("\n"))
    return 0


def add_commands(sub: argparse._SubParsersAction) -> None:
    """Add ``show``, ``vocab``, ``eval`` and ``plan`` to the ``evobt`` parser."""
    from evobt.bt.formats import DUMP_FORMATS

    text_formats = list(DUMP_FORMATS)
    s = sub.add_parser("show", help="print a tree as text, ASCII, JSON, XML, DOT or PNG")
    s.add_argument("tree", help="a tree file (.bt, .json, .xml) or tree text")
    s.add_argument("--format", default="ascii", choices=[*text_formats, "png"])
    s.add_argument("-o", "--output", help="write to this file instead of stdout")
    s.add_argument(
        "--tree-id",
        metavar="ID",
        help="the <BehaviorTree ID> to read from an XML file with several (default: its "
        "main_tree_to_execute, else its only top-level tree)",
    )
    add_env_args(s, env_required=False)
    s.set_defaults(func=cmd_show)

    v = sub.add_parser("vocab", help="list an environment's conditions and actions")
    v.add_argument("env_name", metavar="ENV")
    v.add_argument("--json", action="store_true")
    add_env_options(v)
    v.set_defaults(func=cmd_vocab)

    e = sub.add_parser(
        "eval", help="run a tree (or a search agent) in an environment and print its metrics"
    )
    e.add_argument(
        "tree",
        nargs="?",
        metavar="TREE|RUN_DIR",
        help="a tree file or tree text, or a run folder (its best tree in its config's env)",
    )
    e.add_argument(
        "--agent",
        choices=sorted(AGENTS),
        help="play with a built-in agent instead of a tree (lookahead: the platformer's "
        "look-ahead search, the ceiling)",
    )
    e.add_argument(
        "--agent-opt",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="agent option, e.g. depth=8 (lookahead: depth, repeat, beam)",
    )
    add_env_args(e, env_required=False)
    e.add_argument(
        "--levels",
        choices=["train", "test"],
        default="test",
        help="training or held-out episodes (default: test)",
    )
    e.add_argument("--episodes", type=int_between(1, 100_000), default=10, help="1..100000")
    e.add_argument("--seed", type=int, help="one episode with this seed")
    e.add_argument("--json", action="store_true")
    e.set_defaults(func=cmd_eval)

    pl = sub.add_parser("plan", help="backward-chain a tree from an environment's goals")
    pl.add_argument("env_name", metavar="ENV")
    pl.add_argument("--goal", action="append", help="goal condition (repeatable)")
    pl.add_argument("--max-depth", type=int_between(1, 50), default=6, help="1..50 (6)")
    pl.add_argument(
        "--form",
        default="explicit",
        choices=["explicit", "implicit"],
        help="full backward-chained tree, or the two-level implicit-sequence form",
    )
    pl.add_argument(
        "--doomed-after",
        type=int,
        metavar="K",
        help="wrap each alternative but the last in (give-up-after K ...): a sub-plan that "
        "fails K times in an episode is abandoned for the next",
    )
    pl.add_argument(
        "--no-lookahead",
        action="store_true",
        help="plain backward chaining: no search over the action models where the tree "
        "misses plans (docs/planning.md)",
    )
    pl.add_argument("--format", default="ascii", choices=text_formats)
    add_env_options(pl)
    pl.set_defaults(func=cmd_plan)
