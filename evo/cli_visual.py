"""``evobt plot``, ``evobt replay`` and ``evobt study`` (registered by :mod:`evobt.evo.cli`)."""

from __future__ import annotations

import argparse


def add_commands(sub: argparse._SubParsersAction) -> None:
    """Add the visual commands to the ``evobt`` parser."""
