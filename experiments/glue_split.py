"""Where each environment's per-period glue goes, part by part, against its C physics steps.

``evobt bench``'s cost split gives the env glue of an episode as one number (the time in
``env.advance()`` minus Chipmunk's C steps timed inside the same episodes). This script splits
it: it plays the bench's trees (the platformer's mid-size tree, fetch's lecture tree) on
training seeds three times over, on the very same episodes (they are deterministic):

1. ``env.advance()`` timed alone: the glue as the bench measures it;
2. the parts of a control period timed one by one, through wrappers on the world's methods
   (each wrapper's own cost, the median of timed no-op calls, is taken off every call);
3. each C step timed (:func:`evobt.evo.bench.physics.episode_physics_seconds`).

Every number is per control period (tick), in µs, the minimum over ``--repeats`` runs of the
whole set, and also as a fraction of the C steps of the same period. ``rest`` is what the
named parts leave of (1): the env's own bookkeeping around them (stall and time checks,
battery, goal distances, the state reads written out in ``advance``). The stepping loop and
the rest are differences of separate passes, so noise can take them a little below 0.

    python experiments/glue_split.py [--levels 10] [--repeats 5] [--env both] [--json]
"""

from __future__ import annotations

import argparse
import json
import time
from collections.abc import Callable
from typing import Any

from evobt.bt import parse
from evobt.envs.base import BTEnv
from evobt.envs.episode import run_episode
from evobt.evo.bench.physics import PLATFORMER_MID_TREE, episode_physics_seconds, fetch_tree_text

_pc = time.perf_counter


def _noop(*_args: Any) -> None:
    return None


def _wrap(fn: Callable[..., Any], acc: list[float]) -> Callable[..., Any]:
    """``fn`` with each call's wall time added to ``acc[0]`` and the calls counted in
    ``acc[1]``."""

    def timed(*args: Any) -> Any:
        t0 = _pc()
        r = fn(*args)
        acc[0] += _pc() - t0
        acc[1] += 1
        return r

    return timed


def wrapper_cost_s(n: int = 4000) -> float:
    """What :func:`_wrap` adds to one call of a no-op, in s: the median of ``n`` calls, timed
    from outside as the wrapped parts are timed inside ``advance``."""
    acc = [0.0, 0]
    w = _wrap(_noop, acc)
    samples = []
    for _ in range(n):
        t0 = _pc()
        w(None)
        samples.append(_pc() - t0)
    samples.sort()
    t0 = _pc()
    for _ in range(n):
        _noop(None)
    plain = (_pc() - t0) / n
    return max(0.0, samples[n // 2] - plain)


class _Timed:
    """Stands in for an object with slots: ``name`` timed, every other attribute its own."""

    def __init__(self, obj: Any, name: str, acc: list[float]) -> None:
        self._obj = obj
        setattr(self, name, _wrap(getattr(obj, name), acc))

    def __getattr__(self, name: str) -> Any:
        return getattr(self._obj, name)


def _platformer_parts(env: BTEnv, parts: dict[str, list[float]]) -> None:
    """Wrap the parts of this episode's platformer world (after its reset)."""
    w = env.world  # type: ignore[attr-defined]
    w.stepper = _Timed(w.stepper, "run", parts["steps, with the stepping loop"])
    w._controls = _wrap(w._controls, parts["controls (impulse, take-off, fire)"])
    w._after_steps = _wrap(w._after_steps, parts["enemies (walk, turn, stomped out)"])
    w._after_move = _wrap(w._after_move, parts["fireballs, progress, falls, spawns"])


def _fetch_parts(env: BTEnv, parts: dict[str, list[float]]) -> None:
    """Wrap the parts of this episode's fetch world (after its reset)."""
    w = env.world  # type: ignore[attr-defined]
    w.stepper = _Timed(w.stepper, "run", parts["steps, with the stepping loop"])
    w.drive = _wrap(w.drive, parts["drive command"])


def split(env_name: str, levels: int = 10, repeats: int = 5) -> dict[str, Any]:
    """The glue split of ``env_name`` ("platformer" or "fetch"): per-tick µs of each part."""
    from evobt.envs.platformer import world as pworld

    if env_name == "platformer":
        from evobt.envs.platformer.env import PlatformerEnv

        env: BTEnv = PlatformerEnv()
        text = PLATFORMER_MID_TREE
        names = [
            "steps, with the stepping loop",
            "controls (impulse, take-off, fire)",
            "enemies (walk, turn, stomped out)",
            "fireballs, progress, falls, spawns",
            "player contacts (C callback per arbiter)",
            "sensor cell update",
        ]
        instrument = _platformer_parts
    elif env_name == "fetch":
        from evobt.envs.fetch.env import FetchEnv

        env = FetchEnv()
        text = fetch_tree_text("basic")
        names = [
            "steps, with the stepping loop",
            "drive command",
            "state read, goal and object distances",
        ]
        instrument = _fetch_parts
    else:
        raise ValueError(f"env {env_name!r}: choose platformer or fetch")
    tree = parse(text, env.vocabulary())
    seeds = env.seeds("train", levels)
    for s in seeds:  # levels, layouts and path fields cached outside the timing
        run_episode(env, tree, s)

    best: dict[str, float] = {}
    ticks = 0
    for _ in range(max(1, repeats)):
        # 1. advance timed alone
        adv = [0.0, 0]
        env.advance = _wrap(env.advance, adv)  # type: ignore[method-assign]
        plain = [run_episode(env, tree, s).metrics for s in seeds]
        del env.advance  # the class's method again
        ticks = adv[1]
        # 2. the parts; the wrappers' cost measured now (the machine's speed drifts)
        cost = wrapper_cost_s()
        parts: dict[str, list[float]] = {n: [0.0, 0] for n in names}
        real_each = pworld._EACH_ARBITER if env_name == "platformer" else None
        if real_each is not None:  # the per-env parts, wrapped once for the pass
            pworld._EACH_ARBITER = _wrap(
                real_each, parts["player contacts (C callback per arbiter)"]
            )
            env._senses = _Timed(env._senses, "update", parts["sensor cell update"])  # type: ignore[attr-defined]
        else:
            env._read_state = _wrap(  # type: ignore[attr-defined]
                env._read_state, parts["state read, goal and object distances"]
            )
        try:
            timed = [
                run_episode(env, tree, s, on_reset=lambda e, p=parts: instrument(e, p)).metrics
                for s in seeds
            ]
        finally:
            if real_each is not None:
                pworld._EACH_ARBITER = real_each
            if env_name == "platformer":
                env._senses = env._senses._obj  # type: ignore[attr-defined]
            else:
                del env._read_state  # type: ignore[attr-defined]
        if timed != plain:
            raise RuntimeError(f"{env_name}: the timed parts changed an episode's metrics")
        # 3. the C steps
        physics = sum(episode_physics_seconds(env, tree, s)[0] for s in seeds)
        row = {"advance": adv[0] - adv[1] * cost, "C steps": physics, "wrapper": cost}
        for n, (t, calls) in parts.items():
            row[n] = max(0.0, t - calls * cost)
        # the wrapped parts' own wrappers ran inside (2) only, so (1) is the clean total
        for k, v in row.items():
            best[k] = min(best.get(k, v), v)
    per_tick = {k: v / ticks * 1e6 for k, v in best.items() if k != "wrapper"}
    c_steps = per_tick["C steps"]
    loop = per_tick["steps, with the stepping loop"] - c_steps
    glue = per_tick["advance"] - c_steps
    named = sum(per_tick[n] for n in names)
    rows = [("C steps", c_steps), ("stepping loop (Python around the C steps)", loop)]
    rows += [(n, per_tick[n]) for n in names if n != "steps, with the stepping loop"]
    rows.append(("rest of advance()", per_tick["advance"] - named))
    return {
        "env": env_name,
        "ticks": ticks,
        "episodes": len(seeds),
        "wrapper_cost_us": best["wrapper"] * 1e6,
        "advance_us": per_tick["advance"],
        "glue_us": glue,
        "glue_over_physics": glue / c_steps if c_steps else float("inf"),
        "rows": [{"part": n, "us_per_tick": v, "of_physics": v / c_steps} for n, v in rows],
    }


def _print(r: dict[str, Any]) -> None:
    print(
        f"\n{r['env']}: {r['episodes']} episodes, {r['ticks']} ticks; advance() "
        f"{r['advance_us']:.2f} µs per tick, glue {r['glue_us']:.2f} µs = "
        f"{r['glue_over_physics']:.2f}x the C steps (wrapper cost {r['wrapper_cost_us']:.3f} µs)"
    )
    print(f"| {'part':<45} | µs per tick | x C steps |")
    print(f"|{'-' * 47}|-------------|-----------|")
    for row in r["rows"]:
        print(f"| {row['part']:<45} | {row['us_per_tick']:>11.2f} | {row['of_physics']:>9.2f} |")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--levels", type=int, default=10, help="training seeds per env (10)")
    ap.add_argument("--repeats", type=int, default=5, help="runs of the set; minimum kept (5)")
    ap.add_argument("--env", choices=("platformer", "fetch", "both"), default="both")
    ap.add_argument("--json", action="store_true", help="print the rows as JSON")
    a = ap.parse_args(argv)
    envs = ("platformer", "fetch") if a.env == "both" else (a.env,)
    results = [split(e, a.levels, a.repeats) for e in envs]
    if a.json:
        print(json.dumps(results, indent=1))
    else:
        for r in results:
            _print(r)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
