"""The ``evobt`` command line: the parser of every command and the error policy.

Bad input never ends in a traceback: every user error is one message on stderr naming what was
wrong and where, and a non-zero exit (2 for bad input, 1 for a failed run). The commands live
in one module per group: :mod:`.run` (run, resume), :mod:`.trees` (show, vocab, eval, plan),
:mod:`.visual` (plot, replay, study), :mod:`.bench` (bench), :mod:`.checkenv` (check-env) and
:mod:`.analyze` (analyze).
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

from evobt.bt.errors import TreeError
from evobt.evo.cli.common import EXIT_BAD_INPUT, EXIT_FAILED, interrupted, stop_on_sigterm
from evobt.evo.inputs import UserError


def build_parser() -> argparse.ArgumentParser:
    """The ``evobt`` parser with every command."""
    from evobt.bt.version import __version__
    from evobt.evo.cli.analyze import add_commands as analyze_commands
    from evobt.evo.cli.bench import add_commands as bench_commands
    from evobt.evo.cli.checkenv import add_commands as check_env_commands
    from evobt.evo.cli.run import add_commands as run_commands
    from evobt.evo.cli.trees import add_commands as tree_commands
    from evobt.evo.cli.visual import add_commands as visual_commands

    p = argparse.ArgumentParser(
        prog="evobt", description="Evolve behaviour trees with genetic programming."
    )
    p.add_argument("--version", action="version", version=f"evobt {__version__}")
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for add_commands in (
        run_commands,
        tree_commands,
        visual_commands,
        bench_commands,
        check_env_commands,
        analyze_commands,
    ):
        add_commands(sub)
    return p


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``evobt`` console script."""
    from evobt.evo.config import ConfigError

    args = build_parser().parse_args(argv)
    stop_on_sigterm()
    try:
        return int(args.func(args) or 0)
    except KeyboardInterrupt as e:  # commands that can be continued say how themselves
        return interrupted(e, "nothing was left half-written")
    except (UserError, TreeError, ConfigError, FileNotFoundError, FileExistsError) as e:
        print(f"evobt: error: {_os_error(e)}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except ValueError as e:
        print(f"evobt: error: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except (PermissionError, IsADirectoryError, NotADirectoryError) as e:  # a path given
        print(f"evobt: error: {_os_error(e)}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except (OSError, ImportError) as e:  # disk full, dask unreachable or not installed, ...
        print(f"evobt: error: {_os_error(e)}", file=sys.stderr)
        return EXIT_FAILED


def _os_error(e: BaseException) -> str:
    """'<file>: <what>' of an OSError that names its file, else the error's own text."""
    if isinstance(e, OSError) and e.filename is not None and e.strerror:
        return f"{e.filename}: {e.strerror.lower()}"
    return str(e)


if __name__ == "__main__":
    sys.exit(main())
