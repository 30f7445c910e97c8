"""What users hand evobt, turned into objects: environments and trees, with their errors.

The one home of :class:`UserError` and of "build the environment and wrap its error", shared
by the engine (which reports a :class:`~evobt.evo.config.ConfigError` naming the ``[env]``
table) and the application layer (which reports a :class:`UserError` naming the environment).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from evobt.bt.nodes import Node
from evobt.bt.vocabulary import Vocabulary
from evobt.envs.base import BTEnv


class UserError(Exception):
    """A mistake in the command line or its inputs; printed without a traceback."""


def make_env(
    name: str,
    options: Mapping[str, Any],
    *,
    error: type[Exception] = UserError,
    label: str | None = None,
) -> BTEnv:
    """Environment ``name`` built with ``options``; an option error (TypeError/ValueError)
    becomes ``error(f"{label}: {message}")``, ``label`` defaulting to ``environment 'name'``,
    and so does any other error of its constructor (an environment of the user's own), with
    the error's type named."""
    from evobt.envs.registry import make

    where = label or f"environment {name!r}"
    try:
        return make(name, **options)
    except (TypeError, ValueError) as e:  # said once: the registry's errors name the env
        raise error(str(e) if repr(name) in str(e) else f"{where}: {e}") from None
    except Exception as e:
        raise error(f"{where}: its constructor raised {type(e).__name__}: {e}") from None


def load_tree(arg: str, vocabulary: Vocabulary | None = None, tree_id: str | None = None) -> Node:
    """A tree from a file (text, JSON or XML by suffix or content) or from literal text;
    ``tree_id`` picks the ``<BehaviorTree>`` of an XML file."""
    from evobt.bt.formats import load

    return load(arg, vocabulary, tree_id=tree_id)
