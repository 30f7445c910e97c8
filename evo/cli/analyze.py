"""``evobt analyze``: a tree's region of attraction over two initial-state axes, as a picture
(:mod:`evobt.evo.analysis.portrait`) or JSON."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from evobt.evo.cli.common import add_env_args, env_from_args, int_between
from evobt.evo.inputs import UserError, load_tree


def cmd_analyze(args: argparse.Namespace) -> int:
    """Run the tree from a grid of initial states; draw where each run ends (or print JSON)."""
    from evobt.evo.analysis.portrait import draw_region, region

    if args.output and not args.json and Path(args.output).suffix.lower() != ".png":
        raise UserError(f"{args.output}: the region is drawn as a PNG; use a .png file name")
    env = env_from_args(args.env, args)
    tree = load_tree(args.tree, env.vocabulary())
    offered = list(env.state_axes())
    if len(offered) < 2:
        raise UserError(f"{args.env} offers no initial-state axes to analyse (state_axes)")
    axes = args.axes.split(",") if args.axes else offered[:2]
    if len(set(axes)) != len(axes):
        raise UserError(
            f"--axes {args.axes}: name two different axes (offered: {', '.join(offered)})"
        )
    seed = args.seed if args.seed is not None else env.seeds("test", 1)[0]
    try:
        result = region(env, tree, seed, axes, args.grid)
    except ValueError as e:
        raise UserError(f"--axes {','.join(axes)}: {e}") from None
    if args.json:
        print(json.dumps(result))
        return 0
    out = draw_region(result, args.output or "region.png", title=args.title or str(args.tree))
    print(out)
    return 0


def add_commands(sub: argparse._SubParsersAction) -> None:
    """Add ``analyze`` to the ``evobt`` parser."""
    a = sub.add_parser(
        "analyze", help="region of attraction: run a tree from a grid of initial states"
    )
    a.add_argument("tree", help="a tree file or tree text")
    add_env_args(a)
    a.add_argument("-o", "--output", help="PNG to write (default region.png)")
    a.add_argument(
        "--grid", type=int_between(2, 200), default=12, help="grid points per axis (2..200; 12)"
    )
    a.add_argument(
        "--axes",
        help="two initial-state axes, e.g. x,y (default: the env's first two; fetch: "
        "charger_distance,battery)",
    )
    a.add_argument("--seed", type=int, help="episode seed (default: the first held-out seed)")
    a.add_argument("--title", help="picture title (default: the tree argument)")
    a.add_argument("--json", action="store_true", help="print the grid and outcomes as JSON")
    a.set_defaults(func=cmd_analyze)
