"""What the ``evobt`` commands share: exit codes, ``KEY=VALUE`` options, the environment flags."""

from __future__ import annotations

import argparse
import math
import sys
from collections.abc import Callable, Sequence
from typing import Any

from evobt.envs.base import BTEnv
from evobt.evo.inputs import UserError, make_env

EXIT_BAD_INPUT = 2
EXIT_FAILED = 1
EXIT_INTERRUPTED = 130  # 128 + SIGINT
EXIT_TERMINATED = 143  # 128 + SIGTERM


class Terminated(KeyboardInterrupt):
    """SIGTERM (``kill``, ``timeout``, batch schedulers), stopped like Ctrl-C."""


def _raise_terminated(signum: int, _frame: object) -> None:
    raise Terminated(f"signal {signum}")


def stop_on_sigterm() -> None:
    """Make SIGTERM stop this process the way Ctrl-C does (a :class:`Terminated`, which is a
    ``KeyboardInterrupt``): the run stops cleanly, its last checkpoint intact, and says how to
    resume. Call it in the main thread."""
    import signal
    import threading

    if threading.current_thread() is threading.main_thread() and hasattr(signal, "SIGTERM"):
        signal.signal(signal.SIGTERM, _raise_terminated)


def interrupted(e: KeyboardInterrupt, hint: str) -> int:
    """Print the one line of an interrupted command with ``hint``; its exit status."""
    what = "terminated (SIGTERM)" if isinstance(e, Terminated) else "interrupted"
    print(f"\nevobt: {what}; {hint}", file=sys.stderr)
    return EXIT_TERMINATED if isinstance(e, Terminated) else EXIT_INTERRUPTED


def parse_kv(items: Sequence[str], what: str) -> dict[str, Any]:
    """``KEY=VALUE`` items (values in TOML syntax; bare words are strings) as a dict."""
    from evobt.evo.config import parse_value

    out: dict[str, Any] = {}
    for item in items:
        if "=" not in item:
            raise UserError(f"{what} {item!r}: expected key=value")
        k, _, v = item.partition("=")
        out[k.strip()] = parse_value(v.strip())
    return out


def add_env_args(p: argparse.ArgumentParser, env_required: bool = True) -> None:
    """``--env``, ``--scenario`` and ``--env-opt KEY=VALUE``."""
    p.add_argument("--env", required=env_required, help="environment: fetch or platformer")
    add_env_options(p, help_text=True)


def add_env_options(p: argparse.ArgumentParser, help_text: bool = False) -> None:
    """``--scenario`` and ``--env-opt KEY=VALUE`` (for commands naming the env positionally)."""
    if not help_text:
        p.add_argument("--scenario")
        p.add_argument("--env-opt", action="append", default=[], metavar="KEY=VALUE")
        return
    p.add_argument("--scenario", help="fetch scenario (basic, battery, ...)")
    p.add_argument(
        "--env-opt",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="an environment option (repeatable), e.g. difficulty=2",
    )


def env_options(args: argparse.Namespace) -> dict[str, Any]:
    """The environment options of ``--env-opt`` and ``--scenario``."""
    opts = parse_kv(args.env_opt, "--env-opt")
    if args.scenario:
        opts["scenario"] = args.scenario
    return opts


def env_from_args(name: str, args: argparse.Namespace) -> BTEnv:
    """Environment ``name`` with the options of ``args``; option errors are user errors."""
    return make_env(name, env_options(args))


def echo(quiet: bool) -> Callable[[str], None] | None:
    """A printer of progress lines on stderr, or None when ``quiet``."""
    if quiet:
        return None
    return lambda msg: print(msg, file=sys.stderr, flush=True)


def positive(text: str) -> int:
    """argparse type: an integer >= 1."""
    v = int(text)
    if v < 1:
        raise argparse.ArgumentTypeError(f"must be >= 1, got {v}")
    return v


def finite(text: str) -> float:
    """argparse type: a finite number (no nan, no inf), at most 1e12 in size (a fitness)."""
    v = float(text)
    if not math.isfinite(v) or abs(v) > 1e12:
        raise argparse.ArgumentTypeError(f"must be a finite number of at most 1e12, got {text}")
    return v


def int_between(lo: int, hi: int) -> Callable[[str], int]:
    """argparse type: an integer in ``lo..hi``."""

    def check(text: str) -> int:
        v = int(text)
        if not lo <= v <= hi:
            raise argparse.ArgumentTypeError(f"must be in {lo}..{hi}, got {v}")
        return v

    check.__name__ = "int"  # argparse names the type in "invalid int value"
    return check
