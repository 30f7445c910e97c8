"""Environment names -> classes; ``make(name, **options)`` builds one."""

from __future__ import annotations

import importlib
from typing import Any

from evobt.bt.errors import did_you_mean
from evobt.envs.base import BTEnv

_ENVS: dict[str, str] = {
    "platformer": "evobt.envs.platformer.env:PlatformerEnv",
    "fetch": "evobt.envs.fetch.env:FetchEnv",
}

ENV_NAMES: tuple[str, ...] = tuple(_ENVS)


def env_class(name: str) -> type[BTEnv]:
    """The class of environment ``name``: a built-in name, or ``"package.module:Class"`` for
    an environment of your own (a :class:`BTEnv` subclass importable in every worker)."""
    if ":" in name and name not in _ENVS:
        module, _, cls_name = name.partition(":")
        try:
            cls = getattr(importlib.import_module(module), cls_name)
        except (ImportError, AttributeError) as e:
            raise ValueError(f"environment {name!r} cannot be imported: {e}") from None
        if not (isinstance(cls, type) and issubclass(cls, BTEnv)):
            raise ValueError(f"environment {name!r} is not a BTEnv subclass")
        return cls
    try:
        target = _ENVS[name]
    except KeyError:
        raise ValueError(
            f"unknown environment {name!r}: {did_you_mean(name, _ENVS)} "
            f"(available: {', '.join(_ENVS)})"
        ) from None
    module, cls = target.split(":")
    return getattr(importlib.import_module(module), cls)


def make(name: str, **options: Any) -> BTEnv:
    """Build environment ``name`` with ``options`` (each env documents its own)."""
    return env_class(name)(**options)
