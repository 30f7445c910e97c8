"""``evobt bench`` (registered by :mod:`evobt.evo.cli`)."""

from __future__ import annotations

import argparse


def add_commands(sub: argparse._SubParsersAction) -> None:
    """Add the ``bench`` command to the ``evobt`` parser."""
