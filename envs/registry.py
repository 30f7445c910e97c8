"""Environment names -> classes; ``make(name, **options)`` builds one.

Like gymnasium's ``envs/registration.py``, a name maps to an entry point
``"package.module:Class"``, imported when first built (in every worker). A built-in env is one
line in :data:`_ENVS`; an env of your own needs no registration: its entry point is its name
(``[env] name = "mypkg.envs:MyEnv"``). ``evobt check-env NAME`` checks either against the
interface.
"""

from __future__ import annotations

import importlib
from typing import Any

from evobt.bt.errors import did_you_mean
from evobt.envs.base import BTEnv

#: the one table of built-in environments: name -> entry point
_ENVS: dict[str, str] = {
    "platformer": "evobt.envs.platformer.env:PlatformerEnv",
    "fetch": "evobt.envs.fetch.env:FetchEnv",
}

#: the built-in environment names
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
        except Exception as e:  # the module itself fails: a syntax error, an error it raises
            raise ValueError(
                f"environment {name!r} cannot be imported: importing {module} raised "
                f"{type(e).__name__}: {e}"
            ) from None
        if not (isinstance(cls, type) and issubclass(cls, BTEnv)):
            raise ValueError(f"environment {name!r} is not a BTEnv subclass")
        return cls
    try:
        target = _ENVS[name]
    except KeyError:
        raise ValueError(
            f"unknown environment {name!r}: {did_you_mean(name, _ENVS, 'the environments')} "
            f"(available: {', '.join(_ENVS)})"
        ) from None
    module, cls = target.split(":")
    return getattr(importlib.import_module(module), cls)


def make(name: str, **options: Any) -> BTEnv:
    """Build environment ``name`` with ``options`` (each env documents its own)."""
    return env_class(name)(**options)
