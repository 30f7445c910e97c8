"""The interface every evobt world shares (platformer, fetch).

Two faces on one object:

* gymnasium-style: ``reset(seed=...) -> (obs, info)`` and
  ``step(action) -> (obs, reward, terminated, truncated, info)`` where ``action`` is an index
  into (or a name from) :meth:`BTEnv.vocabulary` ``.actions`` and lasts one control period;
* BT-facing: :meth:`BTEnv.leaves` gives a callable per leaf name, bound to this env's live
  state. Conditions read the state; actions set the control for the current control period and
  return a Status. :meth:`BTEnv.advance` then simulates one control period (a fixed number of
  fixed physics steps) and says whether the episode is over.

An episode is run by :func:`evobt.envs.episode.run_episode`. Metrics are plain floats in a dict;
:meth:`BTEnv.fitness` maps them to one number (higher is better).

What every environment shares lives here, once: the train and held-out seed ranges
(:meth:`BTEnv.seeds`), option and fitness-weight validation (:meth:`BTEnv.check_options`,
:meth:`BTEnv.check_weights`), the gymnasium action lookup (:meth:`BTEnv.action_name`), the
success metric (:meth:`BTEnv.success`), and the physics hooks benchmarks time
(:meth:`BTEnv.physics_stepper`, :meth:`BTEnv.bare_physics`). Each environment keeps its own
wording of these errors in :attr:`BTEnv.errors`. :func:`evobt.envs.checker.check_env` checks
a new environment against this interface.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from numbers import Integral
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np
from evobt.bt.planning import ActionTemplate
from evobt.bt.status import Status
from evobt.bt.vocabulary import Vocabulary

if TYPE_CHECKING:
    from evobt.envs.stepping import Stepper

LeafFn = Callable[[], "Status | bool"]


#: the largest size of a fitness weight (larger ones overflow the run's statistics)
MAX_WEIGHT = 1e9


@dataclass(frozen=True)
class StateAxis:
    """One axis of initial states an environment offers for region-of-attraction analysis
    (``evobt analyze``): its name, axis label, default range, and how to read and set it on the
    live env (``set`` is called after ``reset``; it raises ValueError for a value it cannot
    place, e.g. a robot position inside a wall)."""

    name: str
    label: str
    lo: float
    hi: float
    get: Callable[[], float]
    set: Callable[[float], None]


class BTEnv(ABC):
    """Base class of evobt environments. Subclasses set ``name`` and implement the methods."""

    name: ClassVar[str] = ""
    #: physics steps per second (the fixed step is 1 / physics_hz)
    physics_hz: ClassVar[float] = 60.0
    #: physics steps per control period (one BT tick per control period)
    steps_per_tick: ClassVar[int] = 4
    #: the metric that is 1.0 for a solved episode and 0.0 otherwise ("" : unknown; then
    #: :meth:`success` looks for ``success`` or ``completed``)
    success_metric: ClassVar[str] = ""
    #: the first seed of each split; a split holds ``seed_range`` seeds
    seed_bases: ClassVar[Mapping[str, int]] = {
        "train": 0,
        "test": 1_000_000,
        "validation": 2_000_000,
    }
    seed_range: ClassVar[int] = 1_000_000
    #: the texts of the shared checks' errors (str.format fields in braces)
    errors: ClassVar[Mapping[str, str]] = {
        "split": "unknown seed split {split!r}; valid splits: train, test, validation",
        "count": "number of seeds must be an int in 0..{limit}, got {n!r}",
        "options": "unknown {env} option(s) {names}; valid options: {valid}",
        "weights_table": "{env} option 'weights' must be a table, got {weights!r}",
        "weights_keys": "unknown {env} weight(s) {names}; valid weights: {valid}",
        "weight_value": "{env} weight {key!r} must be a finite number of size at most 1e9, "
        "got {value!r}",
        "action_name": "unknown {env} action {action!r}; valid: {valid}",
        "action_index": "action index {action!r} out of range 0..{last}",
    }

    # -- what a tree sees and does --------------------------------------------------------

    @abstractmethod
    def vocabulary(self) -> Vocabulary:
        """Condition and action names offered to trees (depends on the options)."""

    @abstractmethod
    def action_models(self) -> list[ActionTemplate]:
        """Pre/post/breaks of the actions, for backward chaining."""

    @abstractmethod
    def goals(self) -> list[str]:
        """Goal conditions the planner starts from."""

    @abstractmethod
    def leaves(self) -> Mapping[str, LeafFn]:
        """Leaf name -> callable bound to this env (valid across resets)."""

    # -- episodes -------------------------------------------------------------------------

    def seeds(self, split: str, n: int) -> list[int]:
        """``n`` episode seeds from the ``"train"``, ``"test"`` (held out: for reporting only) or
        ``"validation"`` (for choosing among trees, e.g. the run's champion) range (disjoint
        ranges: see :attr:`seed_bases`)."""
        if split not in self.seed_bases:
            raise ValueError(self._error("split", split=split))
        limit = self.seed_range
        if isinstance(n, bool) or not isinstance(n, int) or not 0 <= n <= limit:
            raise ValueError(self._error("count", n=n, limit=limit))
        base = self.seed_bases[split]
        return list(range(base, base + n))

    # -- shared checks ----------------------------------------------------------------------

    def check_options(self, given: Iterable[str], valid: Iterable[str]) -> None:
        """Raise ValueError naming the options of ``given`` that are not ``valid``."""
        valid = tuple(valid)
        unknown = [k for k in given if k not in valid]
        if unknown:
            raise ValueError(self._error("options", unknown, valid))

    def check_weights(
        self, weights: Any, defaults: Mapping[str, float], *, finite: bool = True
    ) -> dict[str, float]:
        """``defaults`` with the entries of ``weights`` (a table of numbers, None: none)
        replaced; raises ValueError naming a key that is unknown or a value that is not a
        number (``finite``: nor infinite nor NaN, nor larger than :data:`MAX_WEIGHT` in size,
        which keeps every fitness and its statistics finite)."""
        out = dict(defaults)
        if weights is None:
            return out
        if not isinstance(weights, Mapping):
            raise ValueError(self._error("weights_table", weights=weights))
        unknown = [k for k in weights if k not in defaults]
        if unknown:
            raise ValueError(self._error("weights_keys", unknown, tuple(defaults)))
        for k, v in weights.items():
            ok = not isinstance(v, bool) and isinstance(v, (int, float))
            if not ok or (finite and not (math.isfinite(v) and abs(v) <= MAX_WEIGHT)):
                raise ValueError(self._error("weight_value", key=k, value=v))
            out[k] = float(v)
        return out

    def action_name(self, action: int | str) -> str:
        """The action of a gymnasium ``step``: an index into, or a name from,
        ``vocabulary().actions``; raises ValueError naming the valid range or names."""
        acts = tuple(self.vocabulary().actions)
        if isinstance(action, str) and action in acts:
            return action
        if isinstance(action, Integral) and not isinstance(action, bool):
            if not 0 <= action < len(acts):
                raise ValueError(self._error("action_index", (), acts, action=action))
            return acts[int(action)]
        raise ValueError(self._error("action_name", (), acts, action=action))

    def _error(
        self, kind: str, names: Iterable[str] = (), valid: Iterable[str] = (), **fields: Any
    ) -> str:
        """The env's wording (:attr:`errors`) of error ``kind``; the templates pick among
        the fields: ``names`` quoted / as a sorted list / sorted and bare, ``valid`` joined /
        as a list / as a sorted list, ``last`` (the last valid index), and ``fields``."""
        names, valid = list(names), list(valid)
        return self.errors[kind].format(
            env=self.name,
            names=", ".join(map(repr, names)),
            names_list=sorted(set(names)),
            names_bare=", ".join(sorted(names)),
            valid=", ".join(valid),
            valid_list=valid,
            valid_sorted=sorted(valid),
            last=len(valid) - 1,
            **fields,
        )

    # -- initial states, for analysis -------------------------------------------------------

    def state_axes(self) -> dict[str, StateAxis]:
        """The initial-state axes this env offers, by name, bound to its live state (after
        :meth:`reset`); none by default. ``evobt analyze`` runs a tree from a grid over two of
        them, so a new environment is analysed without touching the CLI."""
        return {}

    # -- physics, for benchmarks -------------------------------------------------------------

    def physics_stepper(self) -> Stepper | None:
        """The :class:`~evobt.envs.stepping.Stepper` of the current episode's physics (after
        :meth:`reset`), or any object whose ``c_step(handle, dt)`` attribute is called once per
        physics step: benchmarks replace it to time each step inside episodes. None when the
        env has no physics to time."""
        return None

    def bare_physics(self, seed: int) -> Callable[[int], None] | None:
        """A fresh copy of episode ``seed``'s scene, built now, and a function that advances
        its physics ``n`` steps with no control or sensing (the floor benchmarks compare BT
        control against); None when the env has no physics to offer."""
        return None

    @abstractmethod
    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[Any, dict[str, Any]]:
        """Rebuild the world for episode ``seed``; returns (observation, info)."""

    @abstractmethod
    def advance(self) -> bool:
        """Simulate one control period with the current controls; True when the episode ended."""

    @abstractmethod
    def step(self, action: int | str) -> tuple[Any, float, bool, bool, dict[str, Any]]:
        """gymnasium step: apply ``action`` for one control period."""

    @abstractmethod
    def metrics(self) -> dict[str, float]:
        """Metrics of the current (or just ended) episode."""

    @abstractmethod
    def fitness(self, metrics: Mapping[str, float]) -> float:
        """Task fitness of one episode's metrics (higher is better; no tree-size term)."""

    def success(self, metrics: Mapping[str, float]) -> float:
        """1.0 when the episode of ``metrics`` solved the task, else 0.0 (NaN: not known)."""
        keys = (self.success_metric,) if self.success_metric else ("success", "completed")
        for key in keys:
            if key in metrics:
                return float(metrics[key])
        return float("nan")

    @abstractmethod
    def render(self, width: int = 480, height: int = 270) -> np.ndarray:
        """Headless RGB frame of the current state, shape (height, width, 3), uint8."""
