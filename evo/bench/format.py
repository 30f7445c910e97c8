"""The report as Markdown tables (what ``evobt bench`` prints)."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from evobt.evo.bench.runner import format_runner_table
from evobt.evo.tables import markdown_table


def format_report(report: Mapping[str, Any]) -> str:
    """The report as Markdown tables (what ``evobt bench`` prints)."""
    workers = report["meta"]["workers"]
    parts = _header(report["meta"], report["runner"])
    parts += _environments(report["platformer"], report["fetch"])
    for env, g in report["generation"].items():
        parts += _generation(env, g, workers)
    parts += _cache(report["cache"])
    parts += _cost(report["cost"])
    parts += _profile(report["profile"])
    parts += [""]
    parts += _scaling(report["scaling"])
    parts += [""]
    parts += _targets(report["targets"])
    return "\n".join(parts)


def _header(m: Mapping[str, Any], runner: list[dict[str, float]]) -> list[str]:
    """The first line and the runner table."""
    ls, le = m["load_start"], m.get("load_end", m["load_start"])
    return [
        f"evobt bench{' --quick' if m['quick'] else ''}: {m['cpus']} CPUs, {m['workers']} "
        f"workers, config {m['config']}; load average {ls[0]:.2f} at start, {le[0]:.2f} at end"
        f"; {m.get('seconds', 0):.0f} s",
        "",
        "## BT ticks per second (same trees, same leaf outcomes)",
        format_runner_table(runner),
        "",
        "## Environments: physics steps per second, one core",
    ]


def _environments(p: Mapping[str, Any], f: Mapping[str, Any]) -> list[str]:
    """Steps per second under BT control against bare physics."""
    parts: list[str] = []
    parts.append(
        markdown_table(
            [
                "env",
                "steps/s under BT",
                "bare C steps, fresh scene",
                "overhead",
                "C steps inside the episodes",
                "overhead",
                "env.reset ms",
            ],
            [
                [
                    "platformer",
                    f"{p['bt_steps_per_s']:,.0f}",
                    f"{p['bare_steps_per_s']:,.0f}",
                    f"{p['overhead_ratio']:.2f}x",
                    f"{p['scene_steps_per_s']:,.0f}",
                    f"{p['scene_overhead_ratio']:.2f}x",
                    f"{p['env_reset_ms']:.2f} (world rebuild {p['reset_ms']:.2f})",
                ],
                [
                    "fetch",
                    f"{f['steps_per_s']:,.0f}",
                    f"{f['bare_steps_per_s']:,.0f}",
                    f"{f['overhead']:.2f}x",
                    f"{f['scene_steps_per_s']:,.0f}",
                    f"{f['scene_overhead']:.2f}x",
                    f"{f['reset_ms']:.2f}",
                ],
            ],
        )
    )
    return parts


def _generation(env: str, g: Mapping[str, Any], workers: int) -> list[str]:
    """One generation on every backend."""
    parts: list[str] = []
    parts += [
        "",
        f"## One generation, {env}: {g['tasks']} distinct trees of a generation-0 "
        f"population of {g['population']} x {g['train_episodes']} episodes "
        f"({g['steps']:,} physics steps); load {g['load_before'][0]:.2f} -> "
        f"{g['load_after'][0]:.2f}",
    ]
    rows = []
    for label, r in g.items():
        if not isinstance(r, dict) or label == "independent":
            continue
        rows.append(
            [
                label,
                f"{r['evals_per_s']:.1f}",
                f"{r['speedup']:.2f}",
                f"{r['efficiency']:.0%}",
                f"{r['cpu_efficiency']:.0%}",
                f"{r['projected_efficiency']:.0%}",
                f"{r['busy']:.0%}",
                f"{r['startup_s']:.2f}",
                f"{max(r['peak_mb']):.0f}",
                "yes" if r["same_results"] else "NO",
            ]
        )
    ind = g.get("independent")
    if ind:
        parts.append(
            f"Hardware ceiling: {workers} independent processes each "
            f"evaluating the whole generation at once take {ind['wall_s']:.2f} s each "
            f"(serial alone: {g['serial']['best_s']:.2f} s): at most "
            f"{ind['ceiling']:.0%} efficiency for any backend on this machine now."
        )
        parts.append("")
    parts.append(
        markdown_table(
            [
                "backend",
                "evals/s",
                "speedup",
                "efficiency (wall)",
                "CPU efficiency",
                "projected efficiency",
                "workers busy",
                "start-up s",
                "peak MiB/worker",
                "same fitness",
            ],
            rows,
        )
    )
    return parts


def _cache(c: Mapping[str, Any]) -> list[str]:
    """The fitness cache in a real run."""
    parts: list[str] = []
    parts += [
        "",
        f"## Fitness cache in a real run ({c['generations']:.0f} generations of "
        f"{c['population']:.0f}, {c['workers']:.0f} workers, {c['wall_s']:.1f} s)",
        markdown_table(
            [
                "evaluations run",
                "cache hits (evaluations saved)",
                "hit rate",
                "best fitness",
                "in maps s",
                "of which held-out s",
                "parent (serial) s",
            ],
            [
                [
                    f"{c['evaluations']:.0f}",
                    f"{c['cache_hits']:.0f}",
                    f"{c['hit_rate']:.0%}",
                    f"{c['best_fitness']:.2f}",
                    f"{c['map_s']:.1f}",
                    f"{c['heldout_map_s']:.1f} ({c['heldout_maps']:.0f} maps)",
                    f"{c['parent_s']:.1f}",
                ]
            ],
        ),
    ]
    return parts


def _cost(costs: Mapping[str, Any]) -> list[str]:
    """The cost of one episode."""
    parts: list[str] = []
    parts.append("")
    parts.append("## Cost of one episode (ms per episode, share of the episode's wall time)")
    rows = []
    for name, cb in costs.items():
        rows.append(
            [name, f"{cb['total_ms']:.2f}", f"{cb['ticks_per_episode']:.0f}"]
            + [
                f"{cb[k + '_ms']:.2f} ({cb[k + '_share']:.0%})"
                for k in ("physics", "env_glue", "leaves", "tree", "reset")
            ]
            + [f"{cb['us_per_tick']:.1f}", f"{cb['leaf_calls_per_tick']:.1f}"]
        )
    parts.append(
        markdown_table(
            [
                "episodes",
                "total",
                "ticks",
                "physics",
                "env glue",
                "leaves",
                "tree",
                "reset",
                "µs/tick",
                "leaf calls/tick",
            ],
            rows,
        )
    )
    return parts


def _profile(pr: Mapping[str, Any]) -> list[str]:
    """The profile's shares and top functions."""
    parts: list[str] = []
    parts += [
        "",
        "## cProfile of generation-0 fetch evaluations (share of profiled time)",
        markdown_table(list(pr["shares"]), [[f"{v:.0%}" for v in pr["shares"].values()]]),
        "",
        markdown_table(
            ["function (own time)", "s", "calls"],
            [[name, f"{s:.3f}", f"{calls:,}"] for name, s, calls in pr["top"]],
        ),
    ]
    return parts


def _scaling(scaling: Mapping[str, Any]) -> list[str]:
    """Cost against tree size and episode length."""
    parts: list[str] = []
    parts += [
        "## Scaling: tree size (fetch, random trees, one episode each)",
        markdown_table(
            ["nodes", "µs/tick", "tree µs/tick", "leaves µs/tick", "leaf calls/tick"],
            [
                [
                    f"{r['nodes']:.0f}",
                    f"{r['us_per_tick']:.1f}",
                    f"{r['tree_us_per_tick']:.2f}",
                    f"{r['leaves_us_per_tick']:.2f}",
                    f"{r['leaf_calls_per_tick']:.1f}",
                ]
                for r in scaling["tree_size"]
            ],
        ),
        "",
        "## Scaling: episode length (fetch, a tree that runs to the time limit)",
        markdown_table(
            ["max steps", "episode ms", "µs/step", "reset ms"],
            [
                [
                    f"{r['max_steps']:.0f}",
                    f"{r['episode_ms']:.2f}",
                    f"{r['us_per_step']:.2f}",
                    f"{r['reset_ms']:.2f}",
                ]
                for r in scaling["episode_length"]
            ],
        ),
    ]
    return parts


def _targets(targets: Mapping[str, Any]) -> list[str]:
    """The targets against the measurements."""
    parts: list[str] = []
    parts += [
        "## Targets",
        markdown_table(
            ["target", "measured", "wanted", "holds"],
            [
                [k, f"{v['value']:.2f}", v["target"], "yes" if v["ok"] else "NO"]
                for k, v in targets.items()
            ],
        ),
    ]
    return parts
