"""Experiment configuration: TOML files, defaults, validation and ``--set`` overrides.

A config is a nested dict. :data:`SCHEMA` gives every key, its type, default and the allowed
values; :func:`load_config` merges a TOML file over the defaults, applies ``key=value``
overrides and validates. Errors name the file, the key, the value and what is expected. The
``[env]`` table is passed to the environment's constructor, which validates its own options.

The engine reads a resolved config through :func:`typed`: frozen dataclasses built from
:data:`SCHEMA` (one class per table, one field per key, in schema order), e.g.
``conf.population.size``. A key added to :data:`SCHEMA` is a field of its table from then on.
The dict stays the serialised form (``config.toml`` of a run folder, ``--set`` overrides).
"""

from __future__ import annotations

import copy
import dataclasses
import math
import re
import tomllib
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from types import MappingProxyType
from typing import Any

from evobt.bt.errors import did_you_mean
from evobt.envs.registry import ENV_NAMES
from evobt.evo.backends import BACKENDS
from evobt.evo.operators import MUTATIONS, OFF_BY_DEFAULT
from evobt.evo.selection import SELECTIONS

#: how the greedy learner screens a step's neighbours (``learner.screen``; :mod:`evobt.evo.engine`)
SCREENS = ("first", "failures", "contrast")


class ConfigError(ValueError):
    """A config file or override is wrong: names the source, the key and what is expected."""


@dataclass(frozen=True)
class Key:
    """One config key: its type, default, and a check with a human description."""

    type: type | tuple[type, ...]
    default: Any
    expected: str
    choices: tuple[Any, ...] | None = None
    minimum: float | None = None
    maximum: float | None = None

    def check(self, value: Any) -> bool:
        types = self.type if isinstance(self.type, tuple) else (self.type,)
        if isinstance(value, bool) and bool not in types:
            return False
        if float in types and isinstance(value, int) and not isinstance(value, bool):
            value = float(value)
        if isinstance(value, float) and not math.isfinite(value):
            return False
        if not isinstance(value, types):
            return False
        if isinstance(value, list) and not all(isinstance(v, str) for v in value):
            return False
        if self.choices is not None and value not in self.choices:
            return False
        if self.minimum is not None and value < self.minimum:
            return False
        return not (self.maximum is not None and value > self.maximum)


def one_of(names: Iterable[str]) -> str:
    """``'a', 'b' or 'c'``: the expected-value text of a choice key."""
    quoted = [f"'{n}'" for n in names]
    return quoted[0] if len(quoted) == 1 else ", ".join(quoted[:-1]) + " or " + quoted[-1]


def _choice(default: str, names: Iterable[str], expected: str | None = None) -> Key:
    names = tuple(names)
    return Key(str, default, expected or one_of(names), choices=names)


# The registries these keys accept: declared once, in the module that implements them.
MUTATION_OPERATORS: tuple[str, ...] = tuple(MUTATIONS)

SCHEMA: dict[str, Any] = {
    "name": Key(str, "", "a run name (letters, digits, ., - and _); empty: the config's file name"),
    "seed": Key(int, 1, "an integer >= 0 (below 2**63)", minimum=0, maximum=2**63 - 1),
    "generations": Key(int, 20, "an integer from 1 to 100000", minimum=1, maximum=100_000),
    "env": {
        "name": Key(
            str,
            "fetch",
            f"an environment name: {', '.join(sorted(ENV_NAMES))}, or 'package.module:Class' "
            "for your own BTEnv",
        ),
    },
    "learner": {
        "kind": Key(
            str,
            "gp",
            "'gp' (genetic programming) or 'greedy' (greedy growth of a decision list)",
            choices=("gp", "greedy"),
        ),
        "beam": Key(
            int,
            3,
            "an integer from 1 to 1000 (greedy: trees kept per step)",
            minimum=1,
            maximum=1000,
        ),
        "max_rules": Key(
            int,
            6,
            "an integer from 1 to 100 (greedy: rules in front of the default)",
            minimum=1,
            maximum=100,
        ),
        "last_rule": Key(
            bool,
            False,
            "true or false (greedy: new rules also go just before the default, not only in front)",
        ),
        "refine": Key(
            bool,
            False,
            "true or false (greedy: also split a rule in two, 'a only when lit, else b')",
        ),
        "refine_scope": Key(
            str,
            "all",
            "'all' or 'best_after_scouts' (greedy, with refine: the rule splits are offered "
            "for every beam tree in every climb, or only for the beam's best tree in the climbs "
            "after the scouts; with scouts = 0, in every climb)",
            choices=("all", "best_after_scouts"),
        ),
        "reorder": Key(
            bool,
            False,
            "true or false (greedy: also move a rule to another place in the list)",
        ),
        "swap": Key(
            str,
            "off",
            "'off', 'scouts' or 'all' (greedy: also replace one literal of a rule by another, "
            "in the scouting climbs' steps or in every step)",
            choices=("off", "scouts", "all"),
        ),
        "max_conditions": Key(
            int, 3, "an integer from 1 to 3 (greedy: literals per rule)", minimum=1, maximum=3
        ),
        "restarts": Key(
            bool,
            False,
            "true or false (greedy: a stuck climb, see patience, starts again from a new "
            "first population; needs seed_policy 'fixed' or 'by_seed')",
        ),
        "patience": Key(
            int,
            2,
            "an integer from 1 to 1000 (greedy, with restarts: steps without a better best "
            "tree before a new climb)",
            minimum=1,
            maximum=1000,
        ),
        "restart_levels": Key(
            bool,
            False,
            "true or false (greedy, with restarts and seed_policy 'by_seed': each new climb "
            "trains on new levels, a block of its own)",
        ),
        "restart_from": Key(
            str,
            "init",
            "'init' or 'champion' (greedy, with restart_levels: a new climb starts from a new "
            "first population as population.init says, or from the champion so far and the "
            "stuck climb's beam, on the new climb's levels)",
            choices=("init", "champion"),
        ),
        "beam_on": Key(
            str,
            "training",
            "'training' or 'validation' (greedy: the beam is the best behaviours by training "
            "objective, or of the max(beam, validation_candidates) best, the best on the "
            "validation levels)",
            choices=("training", "validation"),
        ),
        "patience_on": Key(
            str,
            "training",
            "'training' or 'validation' (greedy, with restarts: a climb is stuck when its best "
            "training objective, or the validation champion, has not grown for patience steps)",
            choices=("training", "validation"),
        ),
        "scouts": Key(
            int,
            0,
            "an integer from 0 to 1000 (greedy, with restarts and restart_levels: the first "
            "scouts climbs each start from a new first population as population.init says "
            "and end after at most scout_steps steps; the climbs after them start as "
            "restart_from says; 0: off)",
            minimum=0,
            maximum=1000,
        ),
        "scout_steps": Key(
            int,
            3,
            "an integer from 1 to 1000 (greedy, with scouts: steps of a scouting climb)",
            minimum=1,
            maximum=1000,
        ),
        "scout_beam": Key(
            int,
            0,
            "an integer from 0 to 1000 (greedy, with scouts: the behaviours each step of a "
            "scouting climb grows, instead of beam; 0: beam)",
            minimum=0,
            maximum=1000,
        ),
        "climb_episodes": Key(
            int,
            0,
            "an integer from 0 to 10000 (greedy, with scouts: training episodes of each climb "
            "after the scouts, a block of that size; 0: evaluation.train_episodes)",
            minimum=0,
            maximum=10_000,
        ),
        "polish_steps": Key(
            int,
            0,
            "an integer from 0 to 1000 (greedy, with restart_levels and validation episodes: "
            "the run's last "
            "polish_steps steps are a climb of their own from the champion alone, on "
            "polish_episodes training levels of their own, its neighbours with the rule "
            "splits and moves (refine, reorder); no restarts in it; 0: off)",
            minimum=0,
            maximum=1000,
        ),
        "polish_episodes": Key(
            int,
            200,
            "an integer from 1 to 10000 (greedy, with polish_steps: training episodes of the "
            "polishing climb)",
            minimum=1,
            maximum=10_000,
        ),
        "screen_episodes": Key(
            int,
            0,
            "an integer from 0 to 10000 (greedy: every neighbour is first scored on this many "
            "of the step's training episodes, and only the best screen_keep on all; 0: off)",
            minimum=0,
            maximum=10_000,
        ),
        "screen_keep": Key(
            int,
            50,
            "an integer from 1 to 100000 (greedy: neighbours scored on all training episodes)",
            minimum=1,
            maximum=100_000,
        ),
        "screen": Key(
            str,
            "first",
            "'first', 'failures' or 'contrast' (greedy: screen on the first screen_episodes "
            "training episodes, or each beam tree's neighbours on the episodes it scored worst "
            "on, ranked by their gain there; 'contrast': on half as many of its worst and the "
            "first of the others, ranked by their gain on both; 'failures' and 'contrast' need "
            "seed_policy 'fixed' or 'by_seed')",
            choices=SCREENS,
        ),
        "polish_screen": Key(
            str,
            "screen",
            "'screen', 'first', 'failures' or 'contrast' (greedy, with polish_steps: how the "
            "polishing climb screens its neighbours; 'screen': as learner.screen says)",
            choices=("screen", *SCREENS),
        ),
        "polish_screen_episodes": Key(
            int,
            0,
            "an integer from 0 to 10000 (greedy, with polish_steps: episodes each neighbour "
            "is screened on in the polishing climb; 0: learner.screen_episodes, 0 there too: "
            "no screening)",
            minimum=0,
            maximum=10_000,
        ),
    },
    "population": {
        "size": Key(int, 40, "an integer from 4 to 100000", minimum=4, maximum=100_000),
        "init": Key(
            str,
            "random",
            "'random', 'rules', 'seeded' or 'actions'",
            choices=("random", "rules", "seeded", "actions"),
        ),
        "seeded_share": Key(float, 0.25, "a number between 0 and 1", minimum=0.0, maximum=1.0),
        "seed_trees": Key(
            list,
            ["plan"],
            "a list of 'plan' (the backward-chained tree) and "
            'tree files, e.g. ["plan", "experiments/platformer_example.bt"]',
        ),
        "keep_planned": Key(bool, False, "true or false (keep the seed trees in every generation)"),
        "init_min_depth": Key(int, 2, "an integer from 1 to 30", minimum=1, maximum=30),
        "init_max_depth": Key(int, 4, "an integer from 1 to 30", minimum=1, maximum=30),
        "plan_max_depth": Key(int, 6, "an integer from 1 to 50", minimum=1, maximum=50),
    },
    "evaluation": {
        "train_episodes": Key(int, 3, "an integer from 1 to 10000", minimum=1, maximum=10_000),
        "test_episodes": Key(int, 10, "an integer from 0 to 100000", minimum=0, maximum=100_000),
        "validation_episodes": Key(
            int,
            0,
            "an integer from 0 to 100000 (0: no validation; the run's best tree is the last "
            "generation's)",
            minimum=0,
            maximum=100_000,
        ),
        "validation_candidates": Key(
            int,
            3,
            "an integer from 1 to 1000 (trees of each generation scored on validation)",
            minimum=1,
            maximum=1000,
        ),
        "seed_policy": Key(
            str,
            "fixed",
            "'fixed', 'rotate' or 'by_seed'",
            choices=("fixed", "rotate", "by_seed"),
        ),
        "backend": _choice("process", BACKENDS),
        "workers": Key(int, 0, "an integer from 0 to 1024 (0: all cores)", minimum=0, maximum=1024),
        "dask_address": Key(str, "", "a scheduler address like tcp://host:8786, or empty"),
        "start_method": Key(
            str, "spawn", "'spawn', 'forkserver' or 'fork'", choices=("spawn", "forkserver", "fork")
        ),
    },
    "selection": {
        "mode": Key(
            str,
            "single",
            "'single' (fitness - parsimony*size) or 'nsga2'",
            choices=("single", "nsga2"),
        ),
        "method": _choice("tournament", SELECTIONS),
        "tournament_size": Key(int, 3, "an integer from 2 to 100000", minimum=2, maximum=100_000),
        "elites": Key(int, 2, "an integer from 0 to 100000", minimum=0, maximum=100_000),
        "parsimony": Key(
            float,
            0.01,
            "a number >= 0 (at most 1e6; fitness cost per node)",
            minimum=0.0,
            maximum=1e6,
        ),
        "parsimony_size": Key(
            float,
            1.4,
            "a number in [1, 2] (double tournament's size tournament)",
            minimum=1.0,
            maximum=2.0,
        ),
        "hall_of_fame": Key(int, 10, "an integer from 1 to 10000", minimum=1, maximum=10_000),
    },
    "variation": {
        "crossover_prob": Key(float, 0.5, "a number between 0 and 1", minimum=0.0, maximum=1.0),
        "mutation_prob": Key(float, 0.5, "a number between 0 and 1", minimum=0.0, maximum=1.0),
        "max_depth": Key(int, 8, "an integer from 2 to 100", minimum=2, maximum=100),
        "max_size": Key(int, 60, "an integer from 3 to 10000", minimum=3, maximum=10_000),
        "inverter": Key(bool, True, "true or false (offer (not x) to GP)"),
        "give_up_after": Key(
            int,
            0,
            "an integer >= 0, at most 1000000 (K >= 1 offers (give-up-after K x) to GP; 0: off)",
            minimum=0,
            maximum=1_000_000,
        ),
        "guard_search": Key(
            int,
            0,
            "an integer >= 0, at most 100000 (guard neighbours of the best tree tried per "
            "generation; 0: off)",
            minimum=0,
            maximum=100_000,
        ),
        "mutation_weights": {
            name: Key(
                float,
                0.0 if name in OFF_BY_DEFAULT else 1.0,
                "a number >= 0 (at most 1e6)",
                minimum=0.0,
                maximum=1e6,
            )
            for name in MUTATION_OPERATORS
        },
    },
}


def defaults(schema: Mapping[str, Any] = SCHEMA) -> dict[str, Any]:
    """The config made of every default value."""
    out: dict[str, Any] = {}
    for k, v in schema.items():
        out[k] = defaults(v) if isinstance(v, Mapping) else copy.deepcopy(v.default)
    return out


def _merge(base: dict[str, Any], new: Mapping[str, Any]) -> None:
    for k, v in new.items():
        if isinstance(v, Mapping) and isinstance(base.get(k), dict):
            _merge(base[k], v)
        else:
            base[k] = copy.deepcopy(v)


def _validate(cfg: Mapping[str, Any], schema: Mapping[str, Any], prefix: str, source: str) -> None:
    for k, v in cfg.items():
        dotted = f"{prefix}{k}"
        if dotted == "env" and isinstance(v, Mapping):
            name = v.get("name", "fetch")
            spec = schema["env"]["name"]
            if not spec.check(name):
                raise ConfigError(f"{source}: key 'env.name' = {name!r}: expected {spec.expected}")
            continue
        if k not in schema:
            hint = did_you_mean(k, schema, "the keys of the table")
            raise ConfigError(
                f"{source}: unknown key '{dotted}': {hint} (valid keys here: {', '.join(schema)})"
            )
        spec = schema[k]
        if isinstance(spec, Mapping):
            if not isinstance(v, Mapping):
                raise ConfigError(f"{source}: key '{dotted}' must be a table [{dotted}], got {v!r}")
            _validate(v, spec, dotted + ".", source)
        elif not spec.check(v):
            raise ConfigError(f"{source}: key '{dotted}' = {v!r}: expected {spec.expected}")


def parse_value(text: str) -> Any:
    """A ``--set`` / ``--env-opt`` value in TOML syntax; a bare word is a string."""
    try:
        return tomllib.loads(f"v = {text}")["v"]
    except tomllib.TOMLDecodeError:
        return text  # a bare word is a string


def apply_override(cfg: dict[str, Any], assignment: str) -> None:
    """Apply one ``dotted.key=value`` override (value in TOML syntax; bare words are strings;
    an inline table is merged into the table it names, as a config file's table is, except
    ``env={...}``, which replaces the environment and its options)."""
    if "=" not in assignment:
        raise ConfigError(
            f"--set {assignment!r}: expected key=value, e.g. --set population.size=60"
        )
    key, _, raw = assignment.partition("=")
    key = key.strip()
    parts = key.split(".")
    node = cfg
    for p in parts[:-1]:
        node.setdefault(p, {})
        if not isinstance(node[p], dict):
            raise ConfigError(f"--set {key}: '{p}' is not a table")
        node = node[p]
    value = parse_value(raw.strip())
    old = node.get(parts[-1])
    if isinstance(value, dict) and isinstance(old, dict) and key != "env":
        _merge(old, value)  # as a table of a config file: the keys it leaves out keep theirs
    else:  # env={...} names the environment and its options: another env's options go
        node[parts[-1]] = value


_RUN_NAME = re.compile(r"[A-Za-z0-9_][A-Za-z0-9_.\-]*\Z")


def check_consistency(cfg: Mapping[str, Any], source: str) -> None:
    """Checks that involve several keys, and the run name."""
    if cfg["name"] and not _RUN_NAME.match(cfg["name"]):
        raise ConfigError(
            f"{source}: key 'name' = {cfg['name']!r}: expected letters, digits, "
            "'.', '-' and '_' (it names the run folder)"
        )
    pop = cfg["population"]
    if pop["init_min_depth"] > pop["init_max_depth"]:
        raise ConfigError(
            f"{source}: population.init_min_depth = {pop['init_min_depth']} is larger than "
            f"population.init_max_depth = {pop['init_max_depth']}"
        )
    var = cfg["variation"]
    if pop["init_min_depth"] > var["max_size"]:
        raise ConfigError(
            f"{source}: population.init_min_depth = {pop['init_min_depth']} cannot fit in "
            f"variation.max_size = {var['max_size']} nodes (a tree of depth d has at least d)"
        )
    if pop["init_max_depth"] > var["max_depth"]:
        raise ConfigError(
            f"{source}: population.init_max_depth = {pop['init_max_depth']} exceeds "
            f"variation.max_depth = {var['max_depth']}"
        )
    if pop["init"] == "seeded" and not pop["seed_trees"]:
        raise ConfigError(
            f"{source}: population.init = 'seeded' needs at least one entry in "
            'population.seed_trees (e.g. ["plan"])'
        )
    sel = cfg["selection"]
    if sel["elites"] >= pop["size"]:
        raise ConfigError(
            f"{source}: selection.elites = {sel['elites']} must be smaller than "
            f"population.size = {pop['size']}"
        )
    if sel["mode"] == "nsga2" and pop["size"] % 4:
        raise ConfigError(
            f"{source}: population.size = {pop['size']}: NSGA-II mode needs a multiple of 4"
        )
    if sel["mode"] == "nsga2" and var["guard_search"]:
        raise ConfigError(
            f"{source}: variation.guard_search = {var['guard_search']} works with "
            "selection.mode = 'single' only (set it to 0 for NSGA-II)"
        )
    if not any(var["mutation_weights"].values()) and var["mutation_prob"] > 0:
        raise ConfigError(
            f"{source}: variation.mutation_weights are all 0 but variation.mutation_prob > 0"
        )
    ev = cfg["evaluation"]
    learner = cfg["learner"]
    if learner["kind"] == "greedy" and sel["mode"] == "nsga2":
        raise ConfigError(
            f"{source}: learner.kind = 'greedy' works with selection.mode = 'single' only"
        )
    if learner["kind"] == "greedy" and learner["restarts"] and ev["seed_policy"] == "rotate":
        raise ConfigError(
            f"{source}: learner.restarts = true needs evaluation.seed_policy = 'fixed' or "
            "'by_seed' (with 'rotate' every step has new episodes to score, so none is stuck)"
        )
    greedy = learner["kind"] == "greedy"
    if (
        greedy
        and learner["restart_levels"]
        and not (learner["restarts"] and ev["seed_policy"] == "by_seed")
    ):
        raise ConfigError(
            f"{source}: learner.restart_levels = true needs learner.restarts = true and "
            "evaluation.seed_policy = 'by_seed' (it gives each new climb new training levels)"
        )
    if greedy and learner["restart_from"] == "champion" and not learner["restart_levels"]:
        raise ConfigError(
            f"{source}: learner.restart_from = 'champion' needs learner.restart_levels = true "
            "(on the same levels the champion would climb the same way again)"
        )
    if greedy and learner["refine_scope"] != "all" and not learner["refine"]:
        raise ConfigError(
            f"{source}: learner.refine_scope = {learner['refine_scope']!r} needs "
            "learner.refine = true (it says where the rule splits are offered), or "
            "learner.refine_scope = 'all'"
        )
    if greedy and learner["beam_on"] == "validation" and not ev["validation_episodes"]:
        raise ConfigError(
            f"{source}: learner.beam_on = 'validation' needs evaluation.validation_episodes "
            "> 0 (the beam is chosen on the validation levels)"
        )
    if (
        greedy
        and learner["patience_on"] == "validation"
        and not (learner["restarts"] and ev["validation_episodes"])
    ):
        raise ConfigError(
            f"{source}: learner.patience_on = 'validation' needs learner.restarts = true and "
            "evaluation.validation_episodes > 0 (a climb is stuck when the champion on the "
            "validation levels has not grown)"
        )
    if greedy and learner["scouts"] and not (learner["restarts"] and learner["restart_levels"]):
        raise ConfigError(
            f"{source}: learner.scouts = {learner['scouts']} needs learner.restarts = true and "
            "learner.restart_levels = true (each scouting climb trains on levels of its own), "
            "or learner.scouts = 0"
        )
    if greedy and learner["climb_episodes"] and not learner["scouts"]:
        raise ConfigError(
            f"{source}: learner.climb_episodes = {learner['climb_episodes']} needs "
            "learner.scouts > 0 (it sizes the training levels of the climbs after the scouts), "
            "or learner.climb_episodes = 0"
        )
    if greedy and learner["swap"] == "scouts" and not learner["scouts"]:
        raise ConfigError(
            f"{source}: learner.swap = 'scouts' needs learner.scouts > 0 (it offers the swaps "
            "in the scouting climbs), or learner.swap = 'all' or 'off'"
        )
    if greedy and learner["scout_beam"] and not learner["scouts"]:
        raise ConfigError(
            f"{source}: learner.scout_beam = {learner['scout_beam']} needs learner.scouts > 0 "
            "(it sets the beam of the scouting climbs), or learner.scout_beam = 0"
        )
    if greedy and learner["polish_steps"] and not learner["restart_levels"]:
        raise ConfigError(
            f"{source}: learner.polish_steps = {learner['polish_steps']} needs "
            "learner.restart_levels = true (the polishing climb trains on levels of its own), "
            "or learner.polish_steps = 0"
        )
    if greedy and learner["polish_steps"] and not ev["validation_episodes"]:
        raise ConfigError(
            f"{source}: learner.polish_steps = {learner['polish_steps']} needs "
            "evaluation.validation_episodes > 0 (the polished trees are scored on more levels "
            "than the others: only the validation levels compare them), or "
            "learner.polish_steps = 0"
        )
    if greedy and learner["polish_steps"] and learner["polish_steps"] >= cfg["generations"]:
        raise ConfigError(
            f"{source}: learner.polish_steps = {learner['polish_steps']} must be smaller than "
            f"generations = {cfg['generations']} (the polish is the run's last steps, after a "
            "climb to start from), or 0: off"
        )
    polish_screen, polish_n = learner["polish_screen"], learner["polish_screen_episodes"]
    for key, value, default in (("polish_screen", polish_screen, "screen"),
                                ("polish_screen_episodes", polish_n, 0)):  # fmt: skip
        if greedy and value != default and not learner["polish_steps"]:
            raise ConfigError(
                f"{source}: learner.{key} = {value!r} needs learner.polish_steps > 0 (it says "
                f"how the polishing climb screens), or learner.{key} = {default!r}"
            )
    screen = learner["screen_episodes"]
    if greedy and polish_screen != "screen" and not (polish_n or screen):
        raise ConfigError(
            f"{source}: learner.polish_screen = {polish_screen!r} needs "
            "learner.polish_screen_episodes > 0 or learner.screen_episodes > 0 (screening on), "
            "or learner.polish_screen = 'screen'"
        )
    # the screening's levels are some of the step's: fewer than every level a climb plays
    polish_name = "polish_screen_episodes" if polish_n else "screen_episodes"
    for name, n, key, levels, used, otherwise in (
        ("screen_episodes", screen, "learner.climb_episodes", learner["climb_episodes"],
         learner["climb_episodes"], " (or learner.climb_episodes = 0)"),
        (polish_name, polish_n or screen, "learner.polish_episodes", learner["polish_episodes"],
         learner["polish_steps"], ""),
        ("screen_episodes", screen, "evaluation.train_episodes", ev["train_episodes"], True,
         " (or 0: off)"),
    ):  # fmt: skip
        if greedy and n and used and n >= levels:
            raise ConfigError(
                f"{source}: learner.{name} = {n} must be smaller than {key} = {levels}{otherwise}"
            )
    # (polish_screen needs no such check: polish_steps needs restarts, which refuse rotate)
    if greedy and learner["screen"] in ("failures", "contrast") and ev["seed_policy"] == "rotate":
        raise ConfigError(
            f"{source}: learner.screen = {learner['screen']!r} needs evaluation.seed_policy = "
            "'fixed' or 'by_seed' (with 'rotate' the beam's scores are on last step's episodes)"
        )
    if ev["dask_address"] and ev["backend"] != "dask":
        raise ConfigError(
            f"{source}: evaluation.dask_address is set but evaluation.backend = "
            f"{ev['backend']!r}; use backend = 'dask'"
        )


def resolve(
    raw: Mapping[str, Any], overrides: Iterable[str] = (), *, source: str = "<config>"
) -> dict[str, Any]:
    """Defaults, then ``raw``, then overrides; validated."""
    cfg = defaults()
    _validate(raw, SCHEMA, "", source)
    _merge(cfg, raw)
    for o in overrides:
        apply_override(cfg, o)
    _validate(cfg, SCHEMA, "", source if not overrides else f"{source} (with --set)")
    check_consistency(cfg, source)
    return cfg


def read_toml(path: str | Path) -> dict[str, Any]:
    """Read a TOML file; syntax errors name the file and line."""
    p = Path(path)
    if p.is_dir():
        raise ConfigError(f"{p}: a folder, not a config file (expected a .toml file)")
    if not p.is_file():
        raise ConfigError(f"{p}: no such config file")
    try:
        return tomllib.loads(p.read_text(encoding="utf-8-sig"))  # a UTF-8 BOM is accepted
    except UnicodeDecodeError as e:
        raise ConfigError(f"{p}: not UTF-8 text ({e})") from None
    except tomllib.TOMLDecodeError as e:
        raise ConfigError(f"{p}: invalid TOML: {e}") from None
    except OSError as e:  # unreadable: permissions, a FIFO's error, ...
        raise ConfigError(f"{p}: cannot read the config file: {e.strerror or e}") from None


def load_config(path: str | Path, overrides: Iterable[str] = ()) -> dict[str, Any]:
    """Load, merge over defaults, apply overrides and validate a config file."""
    cfg = resolve(read_toml(path), list(overrides), source=str(path))
    if not cfg["name"]:
        stem = Path(path).stem
        if not _RUN_NAME.match(stem):
            raise ConfigError(
                f"{path}: the run is named after the file, but {stem!r} is not a run name "
                "(letters, digits, '.', '-' and '_', not starting with '.' or '-'): rename the "
                'file or set name = "..." in it'
            )
        cfg["name"] = stem
    return cfg


def env_options(cfg: Mapping[str, Any]) -> dict[str, Any]:
    """The ``[env]`` table without ``name``: the environment's constructor options."""
    return {k: v for k, v in cfg["env"].items() if k != "name"}


def to_toml(cfg: Mapping[str, Any]) -> str:
    """Write a resolved config back as TOML (tables after plain keys)."""
    lines: list[str] = []

    def value(v: Any) -> str:
        if isinstance(v, bool):
            return "true" if v else "false"
        if isinstance(v, str):
            return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
        if isinstance(v, (int, float)):
            return repr(v)
        if isinstance(v, (list, tuple)):
            return "[" + ", ".join(value(x) for x in v) + "]"
        if isinstance(v, Mapping):
            return "{ " + ", ".join(f"{k} = {value(x)}" for k, x in v.items()) + " }"
        raise TypeError(f"cannot write {v!r} as TOML")

    def table(prefix: str, t: Mapping[str, Any]) -> None:
        plain = {k: v for k, v in t.items() if not isinstance(v, Mapping)}
        sub = {k: v for k, v in t.items() if isinstance(v, Mapping)}
        if prefix:
            lines.append(f"\n[{prefix}]")
        for k, v in plain.items():
            lines.append(f"{k} = {value(v)}")
        for k, v in sub.items():
            table(f"{prefix}.{k}" if prefix else k, v)

    table("", cfg)
    return "\n".join(lines).lstrip("\n") + "\n"


# -- the typed view ----------------------------------------------------------------------------


@dataclass(frozen=True)
class EnvConfig:
    """The ``[env]`` table: the environment's name and its constructor options."""

    name: str
    options: Mapping[str, Any]


def _field_type(key: Key) -> Any:
    if isinstance(key.type, tuple):
        return Any
    return tuple[str, ...] if key.type is list else key.type


def _table_class(name: str, table: Mapping[str, Any]) -> type:
    """A frozen dataclass with one field per key of ``table`` (sub-tables: their own class;
    the ``[env]`` table: :class:`EnvConfig`)."""
    fields: list[tuple[str, Any]] = []
    for k, v in table.items():
        if not name and k == "env":
            fields.append((k, EnvConfig))
        elif isinstance(v, Mapping):
            fields.append((k, _table_class(f"{name}_{k}".lstrip("_"), v)))
        else:
            fields.append((k, _field_type(v)))
    title = "".join(part.title() for part in name.split("_"))
    return dataclasses.make_dataclass(f"{title}Config", fields, frozen=True)


#: the class of a typed config: one field per key of :data:`SCHEMA`, one class per table
Config = _table_class("", SCHEMA)


def _build(cls: type, table: Mapping[str, Any], schema: Mapping[str, Any]) -> Any:
    values: dict[str, Any] = {}
    for f in dataclasses.fields(cls):
        spec, v = schema[f.name], table[f.name]
        if f.type is EnvConfig:
            values[f.name] = EnvConfig(v["name"], MappingProxyType(env_options(table)))
        elif isinstance(spec, Mapping):
            values[f.name] = _build(f.type, v, spec)
        else:
            values[f.name] = tuple(v) if isinstance(v, list) else v
    return cls(**values)


def typed(cfg: Mapping[str, Any]) -> Any:
    """The resolved config ``cfg`` as frozen dataclasses (see the module docstring), e.g.
    ``typed(cfg).selection.tournament_size``."""
    return _build(Config, cfg, SCHEMA)
