"""``evobt plot``, ``replay`` and ``study``: the commands of :mod:`evobt.evo.analysis`."""

from __future__ import annotations

import argparse
import math
import sys
from concurrent.futures.process import BrokenProcessPool
from pathlib import Path

from evobt.evo.cli.common import (
    EXIT_FAILED,
    add_env_args,
    env_options,
    finite,
    int_between,
    interrupted,
    positive,
)
from evobt.evo.cli.common import echo as common_echo
from evobt.evo.inputs import UserError, load_tree


def cmd_plot(args: argparse.Namespace) -> int:
    """Draw fitness and size curves of run folders into a PNG."""
    from evobt.evo.analysis.plot import plot_runs

    missing = [d for d in args.run_dirs if not Path(d).is_dir()]
    if missing:
        raise UserError(f"no such run folder: {', '.join(missing)}")
    out = args.output or "fitness.png"
    path = plot_runs(
        args.run_dirs,
        out,
        labels=args.label or None,
        x=args.x,
        align=args.align,
        title=args.title,
        threshold=args.threshold,
        references=[_reference(r) for r in args.reference],
    )
    print(path)
    return 0


def _reference(text: str) -> tuple[str, float]:
    label, sep, value = text.rpartition("=")
    try:
        if not sep or not label.strip():
            raise ValueError
        v = float(value)
        if not math.isfinite(v) or abs(v) > 1e12:
            raise ValueError
        return label.strip(), v
    except ValueError:
        raise UserError(
            f"--reference {text!r}: expected LABEL=FITNESS with a finite FITNESS, e.g. "
            "'example tree=2710.3'"
        ) from None


def cmd_replay(args: argparse.Namespace) -> int:
    """Replay one episode of a run's best tree (or any tree) as a GIF and/or a live window."""
    from evobt.evo.analysis.replay import LiveView, episode_seed, load_target, real_time_fps, replay

    if args.seed is not None and args.level is not None:
        raise UserError("give --seed or --level, not both")
    target = load_target(args.target, args.env, env_options(args))
    seed = episode_seed(target.env, args.seed, args.level, args.split)
    out = None if args.show and not args.output else (args.output or target.default_gif)
    if out is not None and Path(out).suffix.lower() != ".gif":
        raise UserError(f"{out}: a replay is written as a GIF; use a .gif file name")
    view = None
    if args.show:
        try:
            view = LiveView(args.fps or real_time_fps(target.env, args.every))
        except RuntimeError as e:
            raise UserError(str(e)) from None
    result = replay(
        target.tree,
        target.env,
        seed,
        out,
        every=args.every,
        fps=args.fps,
        world_size=(args.width, args.height),
        tree_scale=args.tree_scale,
        title=target.label,
        on_frame=view,
    )
    print(
        f"evobt: seed {seed}: {result.ticks} ticks, fitness {result.fitness:.3f}, "
        f"{result.frames} frames",
        file=sys.stderr,
    )
    if result.path is not None:
        print(result.path)
    if view is not None:
        view.close()
    return 0


def cmd_study(args: argparse.Namespace) -> int:
    """Run configs for several seeds each and compare them."""
    from evobt.evo.analysis.study import run_study

    overrides = list(args.set)
    if args.generations is not None:
        overrides.append(f"generations={args.generations}")
    out = args.out or str(
        Path(args.results) / ("study-" + "-vs-".join(Path(c).stem for c in args.configs))
    )
    echo = common_echo(args.quiet)
    if echo:
        echo(f"evobt: study folder {out}")
    if args.success_episodes < 0:
        raise UserError(f"--success-episodes {args.success_episodes}: expected 0 or more")
    reference = load_tree(args.reference) if args.reference else None
    again = "run the same 'evobt study' command again to continue (its runs resume)"
    try:
        result = run_study(
            args.configs,
            args.seeds,
            out,
            threshold=args.threshold,
            workers=args.workers,
            overrides=overrides,
            echo=echo,
            success_episodes=args.success_episodes,
            reference=reference,
        )
    except KeyboardInterrupt as e:  # Ctrl-C or SIGTERM
        return interrupted(e, again)
    except BrokenProcessPool:
        print(f"evobt: a worker process died (killed, or out of memory); {again}", file=sys.stderr)
        return EXIT_FAILED
    print((result.out_dir / "summary.md").read_text(encoding="utf-8").rstrip())
    print(f"evobt: wrote {', '.join(str(p) for p in result.files)}", file=sys.stderr)
    return 0


def add_commands(sub: argparse._SubParsersAction) -> None:
    """Add ``plot``, ``replay`` and ``study`` to the ``evobt`` parser."""
    _add_plot(sub)
    _add_replay(sub)
    _add_study(sub)


def _add_plot(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "plot",
        help="plot fitness and tree size of run folders (median and IQR per config)",
        description="Best, mean and held-out fitness and tree size of one or more run "
        "folders. Runs with the same label (config name, or --label) are drawn as the "
        "median with an interquartile band.",
    )
    p.add_argument("run_dirs", nargs="+", metavar="RUN_DIR")
    p.add_argument("-o", "--output", help="image file (.png, .pdf, .svg); default fitness.png")
    p.add_argument("--x", choices=["generation", "evaluations"], default="generation")
    p.add_argument(
        "--label",
        action="append",
        default=[],
        help="group label of each RUN_DIR, in order (repeat once per run folder); "
        "default: the config name",
    )
    p.add_argument(
        "--align",
        choices=["common", "all"],
        default="common",
        help="runs of different lengths: draw the x range all runs of a group reached "
        "(common) or every x some run reached (all)",
    )
    p.add_argument("--threshold", type=finite, help="draw a reference fitness line")
    p.add_argument(
        "--reference",
        action="append",
        default=[],
        metavar="LABEL=FITNESS",
        help="a labelled horizontal fitness line (repeatable), e.g. a hand-written tree's "
        "held-out fitness from 'evobt eval'",
    )
    p.add_argument("--title")
    p.set_defaults(func=cmd_plot)


def _add_replay(sub: argparse._SubParsersAction) -> None:
    r = sub.add_parser(
        "replay",
        help="one episode of a run's best tree (or any tree) as a GIF",
        description="The world on the left, the tree on the right with the nodes ticked in "
        "each frame coloured by their status (green success, red failure, orange running, "
        "grey not ticked).",
    )
    r.add_argument("target", metavar="RUN_DIR|TREE", help="a run folder, a tree file or text")
    add_env_args(r, env_required=False)
    g = r.add_mutually_exclusive_group()
    g.add_argument("--seed", type=int, help="episode seed")
    g.add_argument("--level", type=int, help="the L-th episode (0-based) of --split (default: 0)")
    r.add_argument("--split", choices=["test", "train"], default="test")
    r.add_argument("-o", "--output", help="GIF file; default RUN_DIR/replay.gif or ./replay.gif")
    r.add_argument("--show", action="store_true", help="show a live window (needs a display)")
    r.add_argument("--fps", type=float, help="frames per second (default: real time)")
    r.add_argument("--every", type=positive, default=1, help="a frame every K ticks")
    frame = int_between(16, 4096)  # and the frames' memory is bounded (replay.MAX_REPLAY_PIXELS)
    r.add_argument("--width", type=frame, default=480, help="world frame width (px, 16..4096)")
    r.add_argument("--height", type=frame, default=270, help="world frame height (px, 16..4096)")
    r.add_argument(
        "--tree-scale",
        type=float,
        help="scale of the tree drawing (1: 13 px text); default: fit the frame, at least 0.6",
    )
    r.set_defaults(func=cmd_replay)


def _add_study(sub: argparse._SubParsersAction) -> None:
    s = sub.add_parser(
        "study",
        help="run configs for N seeds each and compare them (plots and tables)",
        description="Runs every CONFIG for --seeds seeds (seed = config seed + i) in a "
        "process pool of whole runs, then writes comparison plots, runs.csv, summary.csv and "
        "summary.md into the study folder.",
    )
    s.add_argument("configs", nargs="+", metavar="CONFIG")
    s.add_argument(
        "--seeds", type=int_between(1, 1000), required=True, help="runs per config (1..1000)"
    )
    s.add_argument("--out", help="study folder; default results/study-<configs>")
    s.add_argument("--results", default="results", help="parent of the default study folder")
    s.add_argument("--threshold", type=finite, help="training fitness for 'evaluations to reach'")
    s.add_argument(
        "--workers", type=int_between(0, 1024), default=0, help="parallel runs (0: all cores)"
    )
    s.add_argument("--generations", type=int, help="generations per run (overrides configs)")
    s.add_argument(
        "--success-episodes",
        type=int_between(0, 100_000),
        default=100,
        help="held-out episodes each run's best tree plays for its success rate (0: none; "
        "default 100)",
    )
    s.add_argument(
        "--reference",
        metavar="TREE",
        help="a tree to compare with: its held-out success and how many runs beat it",
    )
    s.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="override a config key in every config (repeatable)",
    )
    s.add_argument("-q", "--quiet", action="store_true")
    s.set_defaults(func=cmd_study)
