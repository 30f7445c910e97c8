"""``evobt check-env module:Class``: check a plug-in environment against the BTEnv interface."""

from __future__ import annotations

import argparse

from evobt.evo.cli.common import EXIT_FAILED, add_env_options, env_options, int_between
from evobt.evo.inputs import UserError


def cmd_check_env(args: argparse.Namespace) -> int:
    """Build the environment and run :func:`evobt.envs.checker.check_env` on it."""
    from evobt.envs.checker import check_env
    from evobt.envs.registry import env_class

    try:
        cls = env_class(args.env_name)
    except ValueError as e:
        raise UserError(str(e)) from None
    problems = check_env(cls, env_options(args), episodes=args.episodes)
    for p in problems:
        print(f"evobt: check-env: {p}")
    if problems:
        print(f"{args.env_name}: {len(problems)} problem(s)")
        return EXIT_FAILED
    print(f"{args.env_name}: OK (the BTEnv interface, {args.episodes} episode(s) per check)")
    return 0


def add_commands(sub: argparse._SubParsersAction) -> None:
    """Add ``check-env`` to the ``evobt`` parser."""
    c = sub.add_parser(
        "check-env",
        help="check an environment (e.g. your own package.module:Class) against the interface",
        description="Builds the environment and checks what evobt relies on: vocabulary and "
        "leaves, seed ranges, reset/advance/step signatures, metrics and fitness, "
        "determinism of an episode, action models and goals, render.",
    )
    c.add_argument("env_name", metavar="ENV", help="fetch, platformer or package.module:Class")
    c.add_argument(
        "--episodes", type=int_between(1, 100), default=2, help="episodes per check (1..100)"
    )
    add_env_options(c)
    c.set_defaults(func=cmd_check_env)
