"""``evobt bench``: the performance report of :mod:`evobt.evo.bench`."""

from __future__ import annotations

import argparse
import json
import sys

from evobt.evo.inputs import UserError


def cmd_bench(args: argparse.Namespace) -> int:
    """Run every benchmark side by side and print the tables (or one JSON object)."""
    from evobt.evo.bench.format import format_report
    from evobt.evo.bench.report import run_report

    if args.workers < 0:
        raise UserError(f"--workers {args.workers}: expected 0 (all cores) or a positive count")
    cfg = None
    if args.config:
        from evobt.evo.config import load_config

        cfg = load_config(args.config)

    def say(msg: str) -> None:
        if not args.quiet:
            print(f"evobt bench: {msg}", file=sys.stderr, flush=True)

    report = run_report(quick=args.quick, cfg=cfg, workers=args.workers, progress=say)
    if args.json:
        print(json.dumps(report, indent=2))
    else:
        print(format_report(report))
    return 0


def add_commands(sub: argparse._SubParsersAction) -> None:
    """Add the ``bench`` command to the ``evobt`` parser."""
    b = sub.add_parser(
        "bench",
        help="performance report: BT runner, environments, backends, cache, cost model",
        description="Measure, side by side in one run: BT ticks/s against py_trees, physics "
        "steps/s under BT control against bare physics steps, evaluations/s of one generation on "
        "every backend, the fitness cache in a real run, and where an episode's time goes.",
    )
    b.add_argument("--quick", action="store_true", help="small sizes (well under a minute)")
    b.add_argument("--json", action="store_true", help="print one JSON object with all numbers")
    b.add_argument(
        "--config",
        help="GP config whose generation 0 and run are measured (default: the quickstart's "
        "values, see docs/performance.md)",
    )
    b.add_argument(
        "--workers", type=int, default=0, help="workers of the parallel backends (0: all cores)"
    )
    b.add_argument("-q", "--quiet", action="store_true", help="no progress lines on stderr")
    b.set_defaults(func=cmd_bench)
