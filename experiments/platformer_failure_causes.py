"""Why a platformer tree fails: each held-out level it does not finish, by how the episode
ended, and for a death, how its last flight began.

    python experiments/platformer_failure_causes.py TARGET [--episodes 500] [--skip 0]
        [--env-opt KEY=VALUE ...] [--json]

TARGET is a run folder (its best tree in its config's env) or a tree file or text, played
in the default config's env (difficulty 2, ``field = 3``, ``predictive = true``; ``--env-opt``
changes an option; the hand-written ``experiments/platformer_predictive.bt`` needs
``--env-opt field=5``). The levels are the held-out ones (``env.seeds("test", ...)``) from level
``skip + 1`` on. Each failure is one of: fell into a pit, met an enemy, stalled (no tile of
progress for ``stall_time``), out of time. A death in the air, or within ``RECENT_TICKS``
control periods (0.33 s; ``jump_lands_safe`` looks 0.3 s past a landing) of a landing, is put
down to that flight: a jump, split by what ``jump_lands_safe`` said on the ground just before
(with ``predictive = true``), or a walk off an edge. Any other death is "on the ground".
"""

from __future__ import annotations

import argparse
import collections
import json
import sys
from pathlib import Path

from evobt.bt import Node
from evobt.bt.errors import TreeError
from evobt.envs.base import BTEnv
from evobt.envs.episode import run_episode
from evobt.evo.analysis.replay import load_target
from evobt.evo.cli.common import parse_kv
from evobt.evo.config import ConfigError
from evobt.evo.inputs import UserError

DEFAULT_ENV = {"difficulty": 2, "field": 3, "predictive": True}  #: experiments/platformer.toml's
#: a death at most this many control periods (0.33 s) after a landing is the flight's
RECENT_TICKS = 5


def _env_and_tree(target: str, options: dict[str, object]) -> tuple[BTEnv, Node]:
    """A run folder's best tree in its env, or a tree (file or text) in the default config's
    env with ``options``."""
    if Path(target).is_dir():
        found = load_target(target, None, options)
    else:
        found = load_target(target, "platformer", {**DEFAULT_ENV, **options})
    return found.env, found.tree


#: per control period: (on the ground, what jump_lands_safe said there or None, vertical speed)
State = tuple[bool, bool | None, float]


def failures(
    env: BTEnv, tree: Node, seeds: list[int]
) -> tuple[collections.Counter[str], list[dict[str, object]]]:
    """(counts by kind, one record per failed level) of ``tree`` on levels ``seeds``."""
    leaves = env.leaves()
    predictive = "jump_lands_safe" in leaves
    counts: collections.Counter[str] = collections.Counter()
    records: list[dict[str, object]] = []
    for seed in seeds:
        hist: list[State] = []

        def record(e: BTEnv, hist: list[State] = hist) -> None:
            w = e.world
            safe = leaves["jump_lands_safe"]() if predictive and w.on_ground else None
            hist.append((w.on_ground, safe, w.player.velocity.y))

        # the state before the first tick too: a jump on the first tick has its take-off
        run_episode(env, tree, seed, on_reset=record, on_tick=lambda e, _r: record(e))
        w = env.world
        if w.completed:
            counts["finished"] += 1
            continue
        if w.dead:
            kind = "fell into a pit" if w.fell else "met an enemy"
            how = _last_flight(hist)
        else:
            kind = "stalled" if w.time < env.time_limit - 1e-9 else "out of time"
            how = ""
        counts[kind] += 1
        if how:
            counts[f"{kind}: {how}"] += 1
        records.append({"seed": seed, "kind": kind, "flight": how, "x": round(w.max_x, 1)})
    return counts, records


def _last_flight(hist: list[State]) -> str:
    """How the flight the episode ended in, or ended within RECENT_TICKS of, began: 'after a
    jump it called safe', 'after a jump it called unsafe', 'after a jump' (no prediction),
    'walked off an edge' (left the ground without upward speed; a jump a ceiling stops at once
    counts here too), 'in the air since the start'; else 'on the ground'."""
    i = len(hist) - 1
    if i < 0:
        return "on the ground"
    if hist[i][0]:  # on the ground at the end: did a flight end just before?
        while i >= 0 and hist[i][0]:
            i -= 1
        if i < 0 or len(hist) - 1 - i > RECENT_TICKS:
            return "on the ground"
    while i >= 0 and not hist[i][0]:
        i -= 1
    if i < 0:
        return "in the air since the start"
    if hist[i + 1][2] <= 0.0:  # left the ground without a jump's upward speed
        return "walked off an edge"
    safe = hist[i][1]
    if safe is None:
        return "after a jump"
    return "after a jump it called safe" if safe else "after a jump it called unsafe"


def _count(text: str) -> int:
    n = int(text)
    if n < 0:
        raise argparse.ArgumentTypeError(f"{text}: must be an integer >= 0")
    return n


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("target", help="a run folder, a tree file or a tree's text")
    ap.add_argument("--episodes", type=_count, default=500, help="held-out levels played")
    ap.add_argument("--skip", type=_count, default=0, help="held-out levels skipped first")
    ap.add_argument("--env-opt", action="append", default=[], metavar="KEY=VALUE")
    ap.add_argument("--json", action="store_true", help="print the counts and records as JSON")
    args = ap.parse_args(argv)
    try:
        env, tree = _env_and_tree(args.target, parse_kv(args.env_opt, "--env-opt"))
    except (UserError, TreeError, ConfigError, FileNotFoundError, ValueError) as e:
        ap.error(str(e))
    seeds = env.seeds("test", args.skip + args.episodes)[args.skip :]
    counts, records = failures(env, tree, seeds)
    if args.json:
        print(json.dumps({"counts": counts, "failures": records}, indent=1))
        return 0
    print(f"{args.target}: {len(seeds)} held-out levels from level {args.skip + 1}")
    for kind, n in sorted(counts.items(), key=lambda kv: (kv[0].split(":")[0], -kv[1])):
        print(f"  {n:4d}  {kind}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
