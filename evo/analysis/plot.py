"""Fitness curves of one or several run folders (``evobt plot``).

Two panels share the x axis (generation, or cumulative fitness evaluations): the top panel
shows the best individual's training fitness (solid), the population's mean fitness (dashed)
and the held-out fitness of the best (dotted); the bottom panel shows the best tree's size
(solid) and the population's mean size (dashed). Colours are groups.

Runs are grouped by label: the ``name`` in each run's ``config.toml``, or the labels given
explicitly. A group of one run is drawn as its curves; a group of several runs as the median
over its runs with the interquartile range (25th-75th percentile) as a band.

Runs of different lengths: with ``align="common"`` (the default) a group is drawn over the x
range every one of its runs reached (longer runs are cut at the shortest, so each point is a
median over the same runs); with ``align="all"`` every x reached by at least one run is drawn,
as the median over the runs that reached it. On the evaluations axis each run is a step curve
(its value at x is the one of its last generation with at most x cumulative evaluations),
sampled at the union of its group's x values.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from evobt.evo.engine import LOG_FIELDS
from evobt.evo.runfolder import CONFIG, LOG, RunFolder

#: the x axes: log column and axis label
X_AXES = {
    "generation": ("generation", "generation"),
    "evaluations": ("total_evaluations", "fitness evaluations (cumulative, cache hits are free)"),
}
ALIGNS = ("common", "all")
_NEEDED = ("generation", "total_evaluations", "best_fitness", "mean_fitness", "best_size")


@dataclass(frozen=True)
class RunLog:
    """A run folder's log: its path, label (config name) and columns as float arrays."""

    path: Path
    label: str
    columns: dict[str, np.ndarray]

    @property
    def generations(self) -> int:
        return len(self.columns["generation"])


def load_run(run_dir: str | Path, label: str | None = None) -> RunLog:
    """Read a run folder's ``log.csv`` (and its config's name as the label, unless given).

    Raises FileNotFoundError or ValueError naming the folder and what is missing."""
    path = Path(run_dir)
    if not path.is_dir():
        raise FileNotFoundError(f"{path}: no such run folder")
    folder = RunFolder(path)
    folder.require(LOG, made_by=True, hint=True)
    rows = folder.read_log()  # a bad row: ValueError naming the file, line and column
    if not rows:
        raise ValueError(f"{path / LOG}: no generation logged yet")
    missing = [k for k in _NEEDED if k not in rows[0]]
    if missing:
        raise ValueError(
            f"{path / LOG}: lacks column(s) {', '.join(missing)}; expected the "
            f"columns {', '.join(LOG_FIELDS)}"
        )
    columns = {k: np.array([r.get(k, math.nan) for r in rows], dtype=float) for k in rows[0]}
    if label is None:
        label = _config_name(path)
    return RunLog(path=path, label=label, columns=columns)


def _config_name(path: Path) -> str:
    import tomllib

    cfg = path / CONFIG
    if cfg.is_file():
        try:
            name = tomllib.loads(cfg.read_text(encoding="utf-8")).get("name")
        except tomllib.TOMLDecodeError as e:
            raise ValueError(f"{cfg}: not valid TOML ({e})") from None
        if isinstance(name, str) and name:
            return name
    return path.name


def group_runs(runs: Sequence[RunLog]) -> dict[str, list[RunLog]]:
    """Runs by label, in the order labels first appear."""
    groups: dict[str, list[RunLog]] = {}
    for r in runs:
        groups.setdefault(r.label, []).append(r)
    return groups


@dataclass(frozen=True)
class Band:
    """A group's curve for one metric: x, median, 25th and 75th percentiles, run counts."""

    x: np.ndarray
    median: np.ndarray
    low: np.ndarray
    high: np.ndarray
    count: np.ndarray


def aggregate(
    runs: Sequence[RunLog], metric: str, x: str = "generation", align: str = "common"
) -> Band:
    """Median and interquartile range of ``metric`` over ``runs`` against x (see the module
    docstring for how runs of different lengths are aligned). NaN values are left out."""
    if x not in X_AXES:
        raise ValueError(f"x axis {x!r}: expected one of {', '.join(X_AXES)}")
    if align not in ALIGNS:
        raise ValueError(f"align {align!r}: expected one of {', '.join(ALIGNS)}")
    col = X_AXES[x][0]
    xs_per_run = [r.columns[col] for r in runs]
    grid = np.unique(np.concatenate(xs_per_run))
    if align == "common":
        lo = max(float(xr[0]) for xr in xs_per_run)
        hi = min(float(xr[-1]) for xr in xs_per_run)
        grid = grid[(grid >= lo) & (grid <= hi)]
    values = np.full((len(runs), len(grid)), np.nan)
    for k, (r, xr) in enumerate(zip(runs, xs_per_run, strict=True)):
        y = r.columns.get(metric)
        if y is None:
            continue
        pos = np.searchsorted(xr, grid, side="right") - 1  # last row with x_row <= x
        ok = (pos >= 0) & (grid <= xr[-1])
        values[k, ok] = y[pos[ok]]
    count = np.sum(~np.isnan(values), axis=0)
    keep = count > 0
    values, grid, count = values[:, keep], grid[keep], count[keep]
    if values.shape[1] == 0:
        empty = np.array([], dtype=float)
        return Band(empty, empty, empty, empty, count)
    med = np.nanmedian(values, axis=0)
    low = np.nanpercentile(values, 25, axis=0)
    high = np.nanpercentile(values, 75, axis=0)
    return Band(grid, med, low, high, count)


#: (metric, panel, legend text, line style)
_CURVES = (
    ("best_fitness", 0, "best (training)", "-"),
    ("mean_fitness", 0, "population mean", "--"),
    ("heldout_best", 0, "best on held-out episodes", ":"),
    ("best_size", 1, "best tree", "-"),
    ("size_mean", 1, "population mean", "--"),
)


def plot_runs(
    run_dirs: Sequence[str | Path],
    out_path: str | Path,
    *,
    labels: Sequence[str] | None = None,
    x: str = "generation",
    align: str = "common",
    title: str | None = None,
    threshold: float | None = None,
    references: Sequence[tuple[str, float]] = (),
) -> Path:
    """Draw the runs' curves (see the module docstring) and write them as a PNG.

    ``labels`` (one per run, in order) replaces the config names as the grouping key;
    ``threshold`` draws a horizontal line on the fitness panel, and so does each
    ``(label, fitness)`` of ``references`` (e.g. a hand-written tree's held-out fitness, from
    ``evobt eval``), labelled in the legend. Returns the path."""
    if not run_dirs:
        raise ValueError("no run folder given")
    if labels is not None and len(labels) != len(run_dirs):
        raise ValueError(
            f"{len(labels)} label(s) for {len(run_dirs)} run folder(s): give one --label per "
            "run folder, in the same order"
        )
    if x not in X_AXES:
        raise ValueError(f"x axis {x!r}: expected one of {', '.join(X_AXES)}")
    out = Path(out_path)
    if out.suffix.lower() not in (".png", ".pdf", ".svg"):
        raise ValueError(f"{out}: write the plot as .png, .pdf or .svg")
    runs = [load_run(d, None if labels is None else labels[i]) for i, d in enumerate(run_dirs)]
    groups = group_runs(runs)

    from matplotlib.figure import Figure

    fig = Figure(figsize=(9, 7.5), dpi=110, layout="constrained")
    ax_fit, ax_size = fig.subplots(2, 1, sharex=True, height_ratios=(3, 2))
    colours = [f"C{i % 10}" for i in range(len(groups))]
    _draw_curves(ax_fit, ax_size, groups, colours, x, align)
    if threshold is not None:
        ax_fit.axhline(threshold, color="0.4", lw=1, ls="-.")
    for k, (_text, value) in enumerate(references):
        ax_fit.axhline(value, color=_REF_COLOURS[k % len(_REF_COLOURS)], lw=1.4, ls=_REF_STYLE)
    _legends(fig, ax_fit, ax_size, runs, groups, colours, threshold, references)
    several = any(len(m) > 1 for m in groups.values())
    ax_fit.set_ylabel("task fitness (higher is better)")
    ax_size.set_ylabel("tree size (nodes)")
    ax_size.set_xlabel(X_AXES[x][1])
    for ax in (ax_fit, ax_size):
        ax.grid(True, alpha=0.3)
    if title is None:
        title = "fitness and tree size"
        if several:
            title += " (median over runs, band: interquartile range)"
    ax_fit.set_title(title, fontsize=11)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out)
    return out


_REF_COLOURS = ["0.15", "tab:purple", "tab:brown", "tab:pink", "tab:olive"]
_REF_STYLE = (0, (6, 2, 1, 2))


def _draw_curves(
    ax_fit: Any,
    ax_size: Any,
    groups: dict[str, list[RunLog]],
    colours: list[str],
    x: str,
    align: str,
) -> None:
    """Each group's median curves, with the interquartile band when it has several runs."""
    for colour, members in zip(colours, groups.values(), strict=True):
        for metric, panel, _text, style in _CURVES:
            band = aggregate(members, metric, x, align)
            if len(band.x) == 0:
                continue
            ax = (ax_fit, ax_size)[panel]
            steps = "steps-post" if x == "evaluations" else "default"
            lw = 1.8 if style == "-" else 1.3
            ax.plot(band.x, band.median, style, color=colour, lw=lw, drawstyle=steps)
            if len(members) > 1 and metric != "mean_fitness" and metric != "size_mean":
                ax.fill_between(
                    band.x,
                    band.low,
                    band.high,
                    color=colour,
                    alpha=0.18,
                    lw=0,
                    step="post" if x == "evaluations" else None,
                )


def _legends(
    fig: Any,
    ax_fit: Any,
    ax_size: Any,
    runs: list[RunLog],
    groups: dict[str, list[RunLog]],
    colours: list[str],
    threshold: float | None,
    references: Sequence[tuple[str, float]],
) -> None:
    """The config legend below the figure, the curve styles and reference lines on the
    panels."""
    from matplotlib.lines import Line2D

    group_handles = [
        Line2D([], [], color=c, lw=6, alpha=0.6, label=_group_text(lbl, len(m)))
        for c, (lbl, m) in zip(colours, groups.items(), strict=True)
    ]
    style_handles = [
        Line2D([], [], color="0.2", ls=style, label=text)
        for metric, panel, text, style in _CURVES
        if panel == 0 and any(not np.all(np.isnan(r.columns.get(metric, [np.nan]))) for r in runs)
    ]
    if threshold is not None:
        style_handles.append(Line2D([], [], color="0.4", ls="-.", label=f"threshold {threshold:g}"))
    for k, (text, value) in enumerate(references):
        style_handles.append(
            Line2D(
                [],
                [],
                color=_REF_COLOURS[k % len(_REF_COLOURS)],
                lw=1.4,
                ls=_REF_STYLE,
                label=f"{text} ({value:.4g})",
            )
        )
    # the configs go below the figure so they never cover a curve or the other legend
    fig.legend(
        handles=group_handles,
        loc="outside lower center",
        title="config",
        fontsize=9,
        ncols=min(3, len(group_handles)),
    )
    ax_fit.legend(handles=style_handles, loc="best", fontsize=9)
    ax_size.legend(
        handles=[Line2D([], [], color="0.2", ls=s, label=t) for _m, p, t, s in _CURVES if p == 1],
        loc="upper left",
        fontsize=9,
    )


def _group_text(label: str, n: int) -> str:
    return f"{label} ({n} runs)" if n > 1 else label
