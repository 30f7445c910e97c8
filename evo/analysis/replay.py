"""One episode of a tree as an animated GIF (``evobt replay``): the world and the tree at work.

Each frame shows the world (``env.render``) on the left and the tree on the right, where the
nodes ticked in that tick are filled by the status they returned (green success, red failure,
orange running) and the nodes not ticked are grey; the edges between ticked nodes are dark.
The header names the tick, the root's status and the episode. Under the world, a legend says
what its colours are (:func:`world_legend`: the built-in envs' ``render.LEGEND``); the final
frame states how the episode ended (:func:`end_status`: "goal reached at t=12.3 s", "battery
empty", "time limit"...) over the world.

Frames: one every ``every`` ticks, starting with the first tick, plus the last tick when it is
not already one of them; so an episode of ``T`` ticks gives :func:`frame_count` ``(T, every)``
= ``ceil(T / every)``, plus one when ``every`` does not divide ``T - 1``. The tree is laid out
and drawn once; each frame only recolours it.
"""

from __future__ import annotations

import importlib
import os
import sys
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from evobt.bt.draw import (
    DEFAULT_WRAP,
    NOT_TICKED,
    STATUS_FILL,
    StatusPainter,
    TreeDrawing,
    fit_scale,
    font,
)
from evobt.bt.nodes import Node
from evobt.bt.status import Status
from evobt.envs.base import BTEnv
from PIL import Image, ImageDraw

BACKGROUND = (250, 250, 250)
_HEADER_H = 30
_LEGEND_H = 26
_PAD = 10
_KEY_ROW = 18  # one row of the world legend
_BANNER_H = 26  # the end status's row under the world

#: one legend entry: (label, colour, shape); shape "disc", "box" or "bar"
LegendItem = tuple[str, tuple[int, int, int], str]


def world_legend(env: BTEnv) -> tuple[LegendItem, ...]:
    """What the colours of ``env.render`` mean: ``LEGEND`` of the ``render`` module beside the
    env's module, for the built-in envs (``evobt.envs.<name>``); empty for any other env."""
    package = type(env).__module__.rpartition(".")[0]
    if not package.startswith("evobt.envs."):
        return ()
    try:
        module = importlib.import_module(package + ".render")
    except ModuleNotFoundError:
        return ()
    return tuple(getattr(module, "LEGEND", ()))


def end_status(env: BTEnv, metrics: Mapping[str, float]) -> str:
    """How an episode ended, in words, from its metrics: for fetch "goal reached at t=12.3 s"
    (``success``), "battery empty at t=..." or "time limit ..."; for the platformer "flag
    reached", "player died", "time limit" or "stalled"; "episode over" for other envs."""
    m = metrics
    if "delivered" in m and "required" in m:  # fetch
        t = m["time"]
        if m["success"] >= 1.0:
            got = f"{m['delivered']:.0f}/{m['required']:.0f} delivered"
            return f"goal reached at t={t:.1f} s ({got})"
        if m["battery"] <= 0.0:
            return f"battery empty at t={t:.1f} s, away from the charger"
        if t >= m["time_limit"] - 1e-9:
            return f"timeout: time limit of {m['time_limit']:g} s reached"
        return f"episode over at t={t:.1f} s"
    if "completed" in m and "sim_time" in m:  # platformer
        t = m["sim_time"]
        if m["completed"] >= 1.0:
            return f"flag reached at t={t:.1f} s"
        if m["deaths"] >= 1.0:
            return f"player died at t={t:.1f} s"
        limit = getattr(env, "time_limit", None)
        if limit is not None and t >= limit - 1e-9:
            return f"timeout: time limit of {limit:g} s reached"
        stall = getattr(env, "stall_time", None)
        if stall is not None:
            return f"stalled at t={t:.1f} s: no progress for {stall:g} s"
        return f"episode over at t={t:.1f} s"
    return "episode over"


def frame_ticks(total_ticks: int, every: int) -> list[int]:
    """The ticks (1-based) that get a frame in an episode of ``total_ticks`` ticks."""
    if every < 1:
        raise ValueError(f"every must be >= 1, got {every}")
    ticks = list(range(1, total_ticks + 1, every))
    if total_ticks >= 1 and ticks[-1] != total_ticks:
        ticks.append(total_ticks)
    return ticks


def frame_count(total_ticks: int, every: int) -> int:
    """How many frames :func:`replay` writes for an episode of ``total_ticks`` ticks."""
    return len(frame_ticks(total_ticks, every))


@dataclass(frozen=True)
class ReplayResult:
    """What a replay did: the GIF path (None when not written), frame and tick counts, the
    episode's seed, metrics, task fitness and end status (:func:`end_status`)."""

    path: Path | None
    frames: int
    ticks: int
    seed: int
    metrics: dict[str, float]
    fitness: float
    status: str = ""


class FrameComposer:
    """Lays a world frame and the recoloured tree out with a header and a legend.

    The tree goes beside the world, or below it when that draws a wide tree larger; it is
    scaled to fit (at most 1.2, at least ``min_tree_scale`` so labels stay legible: a big
    tree makes a big frame), unless ``tree_scale`` fixes the scale."""

    def __init__(
        self,
        tree: Node,
        env: BTEnv,
        world_size: tuple[int, int] = (480, 270),
        *,
        tree_scale: float | None = None,
        min_tree_scale: float = 0.6,
    ) -> None:
        self.world_size = world_size
        ww, wh = world_size
        vocab = env.vocabulary()
        beside = fit_scale(tree, vocab, 900, max(560, wh), 1.2, 0.0, DEFAULT_WRAP)
        below = fit_scale(tree, vocab, max(1400, ww), 560, 1.2, 0.0, DEFAULT_WRAP)
        self.stacked = below > 1.25 * beside
        fitted = max(min_tree_scale, below if self.stacked else beside)
        scale = fitted if tree_scale is None else tree_scale
        drawing = TreeDrawing(tree, vocab, scale, DEFAULT_WRAP)
        self.painter = StatusPainter(drawing, background=BACKGROUND)
        tw, th = drawing.size
        self.key = world_legend(env)
        key_rows = _key_rows(self.key, ww)
        kh = _BANNER_H + _KEY_ROW * len(key_rows) + (4 if key_rows else 0)
        if self.stacked:
            width = _PAD + max(ww, tw) + _PAD
            self.size = (width, _HEADER_H + wh + kh + _PAD + th + _LEGEND_H)
            self.world_at = ((width - ww) // 2, _HEADER_H)
            self.tree_at = ((width - tw) // 2, _HEADER_H + wh + kh + _PAD)
            legend_x = _PAD
        else:
            body_h = max(wh + kh, th)
            self.size = (_PAD + ww + _PAD + max(tw, 360) + _PAD, _HEADER_H + body_h + _LEGEND_H)
            self.world_at = (_PAD, _HEADER_H + (body_h - wh - kh) // 2)
            self.tree_at = (_PAD + ww + _PAD, _HEADER_H + (body_h - th) // 2)
            legend_x = self.tree_at[0]
        self.background = Image.new("RGB", self.size, BACKGROUND)
        draw = ImageDraw.Draw(self.background)
        self._draw_legend(draw, legend_x)
        self._draw_key(draw, key_rows, self.world_at[0], self.world_at[1] + wh + _BANNER_H + 4)

    def _draw_key(
        self, draw: ImageDraw.ImageDraw, rows: list[list[LegendItem]], x0: int, y: int
    ) -> None:
        """The world legend: a swatch and a label per item, rows under the world."""
        f = font(11)
        for row in rows:
            x = x0
            for text, colour, shape in row:
                box = (x, y + 2, x + 12, y + 14)
                if shape == "disc":
                    draw.ellipse(box, fill=colour, outline=(60, 60, 60))
                elif shape == "bar":
                    draw.rectangle((x - 2, y + 5, x + 14, y + 11), outline=(0, 0, 0))
                    draw.rectangle((x - 1, y + 6, x + 13, y + 10), fill=colour)
                else:
                    draw.rectangle(box, fill=colour, outline=(60, 60, 60))
                draw.text((x + 17, y + 8), text, fill=(30, 30, 30), font=f, anchor="lm")
                x += _key_width(text, f)
            y += _KEY_ROW

    def _draw_legend(self, draw: ImageDraw.ImageDraw, x: int) -> None:
        f = font(12)
        y = self.size[1] - _LEGEND_H + 6
        items = [
            (STATUS_FILL[Status.SUCCESS], "success"),
            (STATUS_FILL[Status.FAILURE], "failure"),
            (STATUS_FILL[Status.RUNNING], "running"),
            (NOT_TICKED, "not ticked"),
        ]
        for colour, text in items:
            draw.rectangle((x, y, x + 14, y + 14), fill=colour, outline=(60, 60, 60))
            draw.text((x + 19, y + 7), text, fill=(30, 30, 30), font=f, anchor="lm")
            x += 30 + round(f.getlength(text))

    def compose(
        self,
        world: np.ndarray,
        trace: list[tuple[int, Status]],
        header: str,
        banner: str = "",
    ) -> Image.Image:
        """One frame: ``world`` (H x W x 3 uint8), the tree coloured by ``trace``, ``header``;
        ``banner`` (the end status) written in the row under the world when given."""
        img = self.background.copy()
        frame = Image.fromarray(np.ascontiguousarray(world[..., :3]).astype(np.uint8), "RGB")
        if frame.size != self.world_size:
            frame = frame.resize(self.world_size)
        img.paste(frame, self.world_at)
        img.paste(self.painter.paint(trace), self.tree_at)
        draw = ImageDraw.Draw(img)
        draw.text((_PAD, _HEADER_H // 2), header, fill=(20, 20, 20), font=font(15), anchor="lm")
        if banner:
            (x, y), (ww, wh) = self.world_at, self.world_size
            draw.rectangle((x, y + wh + 2, x + ww - 1, y + wh + _BANNER_H - 1), fill=(20, 20, 20))
            draw.text(
                (x + ww // 2, y + wh + 1 + _BANNER_H // 2),
                f"end: {banner}",
                fill=(255, 255, 255),
                font=font(15),
                anchor="mm",
            )
        return img


def _key_width(text: str, f: Any) -> int:
    return 17 + round(f.getlength(text)) + 12


def _key_rows(items: tuple[LegendItem, ...], width: int) -> list[list[LegendItem]]:
    """``items`` in rows no wider than ``width`` pixels (an item wider than that alone)."""
    f = font(11)
    rows: list[list[LegendItem]] = []
    used = width
    for item in items:
        w = _key_width(item[0], f)
        if used + w > width and (not rows or rows[-1]):
            rows.append([])
            used = 0
        rows[-1].append(item)
        used += w
    return rows


def _check_replay_args(
    out_path: str | Path | None, every: int, fps: float | None, tree_scale: float | None
) -> Path | None:
    """The GIF path (None: no file); ValueError naming a bad argument."""
    if every < 1:
        raise ValueError(f"--every must be >= 1, got {every}")
    if fps is not None and not 0 < fps <= 100:
        raise ValueError(f"--fps must be in (0, 100], got {fps}")
    path = None if out_path is None else Path(out_path)
    if path is not None and path.suffix.lower() != ".gif":
        raise ValueError(f"{path}: a replay is written as a GIF; use a .gif file name")
    if tree_scale is not None and not 0 < tree_scale <= 4:
        raise ValueError(f"--tree-scale must be in (0, 4], got {tree_scale}")
    return path


def _root_status(trace: list[tuple[int, Status]]) -> str:
    for i, s in trace:
        if i == 0:
            return s.name
    return "-"


#: the most pixels of frames a replay keeps for its GIF (3 bytes each: about 3 GB)
MAX_REPLAY_PIXELS = 1_000_000_000


def replay(
    tree: Node,
    env: BTEnv,
    seed: int,
    out_path: str | Path | None = "replay.gif",
    *,
    every: int = 1,
    fps: float | None = None,
    world_size: tuple[int, int] = (480, 270),
    tree_scale: float | None = None,
    title: str = "",
    on_frame: Callable[[Image.Image], None] | None = None,
) -> ReplayResult:
    """Run one episode of ``tree`` in ``env`` with seed ``seed`` and write it as a GIF.

    ``every``: a frame every K ticks (plus the last tick). ``fps``: frames per second of the
    GIF (default: the episode's real time, ``ticks per second / every``, within 1..50); the
    last frame is held for 2 s. ``on_frame`` receives each frame as it is made (live view).
    ``tree_scale``: the tree's drawing scale (default: fit, see :class:`FrameComposer`).
    ``out_path`` None: no file. Deterministic: the same inputs give the same frames.
    """
    from evobt.envs.episode import run_episode

    path = _check_replay_args(out_path, every, fps, tree_scale)
    composer = FrameComposer(tree, env, world_size, tree_scale=tree_scale)
    frames: list[Image.Image] = []
    state: dict[str, Any] = {"tick": 0, "last": [], "framed": 0, "made": 0}
    where = f"{title}  seed {seed}" if title else f"seed {seed}"

    def header(tick: int, trace: list[tuple[int, Status]], end: str = "") -> str:
        return f"tick {tick:4d}   root {_root_status(trace):8s}  {where}{end}"

    def keep(frame: Image.Image) -> None:
        state["made"] += 1
        if path is None:  # no GIF (a live view only): only the last frame is kept
            frames[:] = [frame]
        else:
            frames.append(frame)
        kept = len(frames) * frame.size[0] * frame.size[1]
        if kept > MAX_REPLAY_PIXELS:
            raise ValueError(
                f"the replay's frames would take more than {MAX_REPLAY_PIXELS // 10**6:,} Mpx "
                f"of memory ({len(frames)} frames of {frame.size[0]} x {frame.size[1]} px so "
                f"far, all kept until the GIF is written): take a frame every more ticks "
                f"(--every, now {every}) or a smaller --width/--height"
            )
        if on_frame is not None:
            on_frame(frame)

    def on_tick(e: BTEnv, runner: Any) -> None:
        state["tick"] += 1
        t = state["tick"]
        trace = list(runner.last_trace)
        state["last"] = trace
        if (t - 1) % every == 0:
            keep(composer.compose(e.render(*world_size), trace, header(t, trace)))
            state["framed"] = t

    result = run_episode(env, tree, seed, trace=True, on_tick=on_tick)
    ticks = state["tick"]
    end = f"   end: fitness {result.fitness:.3f}"
    status = end_status(env, result.metrics)
    last = state["last"]
    if ticks and state["framed"] != ticks:
        keep(composer.compose(env.render(*world_size), last, header(ticks, last, end), status))
    elif frames:  # the last tick already has a frame: redo it with the end note
        frames[-1] = composer.compose(
            env.render(*world_size), last, header(ticks, last, end), status
        )
    if path is not None and frames:
        write_gif(frames, path, real_time_fps(env, every) if fps is None else fps)
    return ReplayResult(
        path=path if frames else None,
        frames=state["made"],
        ticks=ticks,
        seed=seed,
        metrics=dict(result.metrics),
        fitness=result.fitness,
        status=status,
    )


def write_gif(frames: list[Image.Image], path: Path, fps: float) -> None:
    """Write ``frames`` as a looping GIF at ``fps``, holding the last frame for 2 s."""
    ms = max(20, round(1000 / fps))
    durations = [ms] * (len(frames) - 1) + [max(ms, 2000)]
    path.parent.mkdir(parents=True, exist_ok=True)
    indexed = shared_palette(frames)
    indexed[0].save(
        path,
        save_all=True,
        append_images=indexed[1:],
        duration=durations,
        loop=0,
        optimize=False,
    )


def shared_palette(frames: list[Image.Image], samples: int = 5) -> list[Image.Image]:
    """The frames mapped, without dithering, onto one 256-colour palette made from a few of
    them: steady colours across frames, and an order of magnitude faster than letting the GIF
    writer quantise every frame on its own."""
    at = dict.fromkeys(round(k * (len(frames) - 1) / max(1, samples - 1)) for k in range(samples))
    picks = [frames[i] for i in at]  # short episodes: fewer distinct samples
    w, h = picks[0].size
    montage = Image.new("RGB", (w, h * len(picks)))
    for k, f in enumerate(picks):
        montage.paste(f, (0, h * k))
    palette = montage.quantize(256, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE)
    return [f.quantize(palette=palette, dither=Image.Dither.NONE) for f in frames]


# -- inputs ------------------------------------------------------------------------------------


@dataclass(frozen=True)
class ReplayTarget:
    """What to replay: the tree, its environment, and a label for the header."""

    tree: Node
    env: BTEnv
    label: str
    default_gif: Path


def load_target(
    target: str,
    env_name: str | None = None,
    env_options: Mapping[str, Any] | None = None,
) -> ReplayTarget:
    """A run folder (its ``best.bt`` in its configured env; ``env_options`` override the
    config's) or a tree (file or text) in ``env_name``. Raises ValueError/FileNotFoundError
    naming what is wrong."""
    from evobt.evo.inputs import UserError, load_tree, make_env

    p = Path(target)
    opts = dict(env_options or {})
    if p.is_dir():
        from evobt.evo.config import env_options as config_env_options
        from evobt.evo.runfolder import CONFIG, RunFolder

        if env_name:
            raise UserError(
                f"{p} is a run folder: its config.toml sets the environment; drop --env "
                "(use --env-opt KEY=VALUE to change an option)"
            )
        folder = RunFolder(p)
        folder.require(CONFIG, hint=True)
        cfg = folder.read_config()
        best = p / "best.bt"
        if not best.is_file():
            raise FileNotFoundError(
                f"{p}: no best.bt; the run has not finished a generation yet (or this is not "
                "an evobt run folder)"
            )
        name = cfg["env"]["name"]
        env = make_env(name, {**config_env_options(cfg), **opts})
        tree = load_tree(str(best), env.vocabulary())
        return ReplayTarget(tree, env, f"{cfg['name']} best", p / "replay.gif")
    if not env_name:
        raise UserError(
            f"{target!r} is not a run folder: give the environment of the tree with --env "
            "(fetch or platformer)"
        )
    env = make_env(env_name, opts)
    tree = load_tree(target, env.vocabulary())
    return ReplayTarget(tree, env, p.stem if p.is_file() else "tree", Path("replay.gif"))


def episode_seed(env: BTEnv, seed: int | None, level: int | None, split: str = "test") -> int:
    """The episode seed: ``seed`` itself, or the ``level``-th (0-based) seed of ``split``
    (default: the first held-out level)."""
    if seed is not None and level is not None:
        raise ValueError("give --seed or --level, not both")
    if seed is not None:
        return seed
    k = 0 if level is None else level
    if k < 0:
        raise ValueError(f"--level must be >= 0, got {k}")
    return env.seeds(split, k + 1)[k]


# -- live window --------------------------------------------------------------------------------


def has_display() -> bool:
    """Whether a window can be opened (an X11 or Wayland display on Linux; always elsewhere)."""
    if sys.platform.startswith("linux") or "bsd" in sys.platform:
        return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))
    return True


class LiveView:
    """A matplotlib window that shows frames as they come, at ``fps``."""

    def __init__(self, fps: float) -> None:
        if not has_display():
            raise RuntimeError(
                "--show needs a display, and none is set (DISPLAY / WAYLAND_DISPLAY are empty); "
                "write a GIF with -o FILE.gif instead"
            )
        import matplotlib.pyplot as plt

        if plt.get_backend().lower() in ("agg", "pdf", "svg", "ps", "cairo", "template"):
            raise RuntimeError(
                f"--show needs an interactive matplotlib backend, but the backend is "
                f"{plt.get_backend()!r} (set MPLBACKEND=TkAgg or QtAgg, or install tkinter)"
            )
        self.plt = plt
        self.interval = 1.0 / fps
        self.fig, self.ax = plt.subplots()
        self.fig.canvas.manager.set_window_title("evobt replay")
        self.ax.set_axis_off()
        self.image: Any = None

    def __call__(self, frame: Image.Image) -> None:
        arr = np.asarray(frame)
        if self.image is None:
            self.image = self.ax.imshow(arr)
            self.fig.set_size_inches(arr.shape[1] / 100, arr.shape[0] / 100)
            self.fig.tight_layout(pad=0)
        else:
            self.image.set_data(arr)
        self.plt.pause(self.interval)

    def close(self) -> None:
        self.plt.show()  # keep the last frame up until the user closes the window


def real_time_fps(env: BTEnv, every: int) -> float:
    """Frames per second at which a replay runs at the episode's real time."""
    return min(50.0, max(1.0, env.physics_hz / env.steps_per_tick / every))
