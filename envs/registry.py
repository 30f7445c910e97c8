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
    """The class of environment ``name``; unknown names get a clear error."""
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
