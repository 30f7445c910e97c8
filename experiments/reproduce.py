"""Regenerate a reference result of results/reference/ into a new folder and compare the two.

    python experiments/reproduce.py                  # list the reproducible results
    python experiments/reproduce.py quickstart       # regenerate one, compare with the committed
    python experiments/reproduce.py quickstart --out /tmp/qs
    python experiments/reproduce.py --compare quickstart /tmp/qs   # compare only, run nothing

Every result is regenerated into a new folder (default ``results/reproduced/NAME``, or
``NAME-2``, ``-3``... when that exists) and never into ``results/reference/``, unless you ask
for it with ``--into-reference``: then, after the run, its files replace the committed ones.

The comparison reads each committed file of the entry and its regenerated twin. CSV files
must be equal up to their time columns (``wall_seconds`` and other ``*_seconds``); text files
(trees, JSON, Markdown) must be equal, after the output folder's path is replaced by
the reference folder's; run configs must resolve to the same values (a key added to the
schema since takes its default); images (PNG, GIF) are compared byte for byte and only
reported, because another matplotlib or Pillow may encode the same picture differently. The script
exits 0 when every compared file agrees, 1 when one differs and 2 for bad input.

One table, :data:`REFERENCES`, lists what can be reproduced: to add a reference result, add
an entry (its commands, in ``evobt`` argument form with ``{out}`` for the new folder and
``{ref}`` for the committed one, and an estimate of its cost).
"""

from __future__ import annotations

import argparse
import csv
import io
import shutil
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
REFERENCE = Path("results/reference")
REPRODUCED = Path("results/reproduced")
IMAGES = (".png", ".gif", ".pdf", ".svg")


@dataclass(frozen=True)
class Reference:
    """One reproducible reference result."""

    #: what it is, one line
    about: str
    #: its file or folder, relative to results/reference/
    path: str
    #: ``evobt`` argument lists, run in order from the repository root; ``{out}`` is the new
    #: folder (where ``path`` is regenerated), ``{ref}`` the committed ``path``,
    #: ``{reference}`` results/reference/ itself
    commands: tuple[tuple[str, ...], ...]
    #: its cost, when the committed logs cannot tell it (they can for runs and studies)
    cost: str = ""
    #: ``path`` is one file (written as ``{out}/<its name>``) rather than a folder
    single_file: bool = False
    #: the commands write into ``{out}`` without making it (run and study make their own)
    make_out: bool = False


def _study(name: str, threshold: str) -> Reference:
    configs = [f"{{ref}}/{name}_{init}/seed-1/config.toml" for init in ("seeded", "random")]
    return Reference(
        about=f"fetch {name.split('_')[1]} study: seeded vs random, 5 seeds each",
        path=f"{name}_study",
        commands=(
            ("study", *configs, "--seeds", "5", "--threshold", threshold, "--workers", "2")
            + ("--out", "{out}", "-q"),
        ),
    )


#: the settings of experiments/platformer.toml before new climbs from the champion
_BEFORE_CHAMPION = ("learner.restart_from=init", "evaluation.validation_episodes=30")


#: the settings of experiments/platformer.toml before its scouting climbs
_BEFORE_SCOUTS = ("generations=12", "learner.scouts=0")


#: the settings of experiments/platformer.toml before its polishing step
_BEFORE_POLISH = (
    "learner.polish_steps=0",
    "learner.polish_screen=screen",
    "learner.polish_screen_episodes=0",
)


#: the settings of experiments/platformer.toml before its 6 scouts of beam 1 (3 of beam 2,
#: 11 steps)
_BEFORE_SCOUTS6 = ("generations=11", "learner.scouts=3", "learner.scout_beam=0")


#: the polish's screen since it became the default (16 worst and 16 other levels)
_POLISH_CONTRAST = ("learner.polish_screen=contrast", "learner.polish_screen_episodes=32")


def _platformer_default(
    about: str,
    path: str,
    seeds: int,
    sets: tuple[str, ...],
    cost: str,
    *,
    before_scouts: bool = True,
    before_polish: bool = True,
    before_scouts6: bool = True,
) -> Reference:
    """A study of experiments/platformer.toml with ``--set`` overrides; one made before the
    config had scouting climbs (``before_scouts``), its polishing step (``before_polish``) or
    its 6 scouts of beam 1 (``before_scouts6``) turns them off first."""
    sets = (*_BEFORE_SCOUTS, *sets) if before_scouts else sets
    sets = (*_BEFORE_POLISH, *sets) if before_polish else sets
    sets = (*_BEFORE_SCOUTS6, *sets) if before_scouts6 else sets
    overrides = tuple(x for s in sets for x in ("--set", s))
    return Reference(
        about=about,
        path=path,
        commands=(
            ("study", "experiments/platformer.toml", "--seeds", str(seeds), "--workers", "2")
            + ("--threshold", "2500", *overrides, "--out", "{out}", "-q"),
        ),
        cost=cost,
    )


def _regions() -> Reference:
    from evobt.envs.fetch.scenarios import BATTERY_GUARDED_TREE, LECTURE_TREE

    common = ("--env", "fetch", "--scenario", "battery", "--grid", "12")
    evolved = "{reference}/fetch_battery_study/fetch_battery_seeded/seed-2/best.bt"
    return Reference(
        about="fetch battery regions of attraction: planned, guarded and an evolved tree",
        path="fetch_regions",
        commands=(
            ("analyze", LECTURE_TREE, *common, "--title", "planned tree")
            + ("-o", "{out}/battery_planned.png"),
            ("analyze", BATTERY_GUARDED_TREE, *common, "--title", "planned tree behind the guard")
            + ("-o", "{out}/battery_guarded.png"),
            ("analyze", evolved, *common, "--title", "evolved (fetch_battery_seeded, seed 2)")
            + ("-o", "{out}/battery_evolved.png"),
        ),
        cost="about 2 s a picture",
        make_out=True,
    )


#: the reproducible reference results, by name
REFERENCES: dict[str, Reference] = {
    "quickstart": Reference(
        about="the quickstart run: fetch basic from random trees",
        path="quickstart",
        commands=(("run", "{ref}/config.toml", "--out", "{out}", "-q"),),
    ),
    "fetch_battery_study": _study("fetch_battery", "160"),
    "fetch_blocked_study": _study("fetch_blocked", "160"),
    "platformer": Reference(
        about="platformer from random trees (40 generations x 100 trees)",
        path="platformer",
        commands=(("run", "{ref}/config.toml", "--out", "{out}", "-q"),),
    ),
    "platformer_from_example": Reference(
        about="platformer seeded with experiments/platformer_example.bt",
        path="platformer_from_example",
        commands=(("run", "{ref}/config.toml", "--out", "{out}", "-q"),),
    ),
    "platformer_fitness": Reference(
        about="the platformer fitness plot, drawn from the two committed platformer runs",
        path="platformer_fitness.png",
        single_file=True,
        commands=(
            ("plot", "{reference}/platformer", "{reference}/platformer_from_example")
            + ("--reference", "hand-written example (held-out)=1867.1")
            + ("--title", "platformer, difficulty 2: evolved from random vs from the example tree")
            + ("-o", "{out}/platformer_fitness.png"),
        ),
        cost="a few seconds",
    ),
    "fetch_replay": Reference(
        about="the README's GIF: the committed quickstart tree at work",
        path="fetch_replay.gif",
        single_file=True,
        commands=(
            ("replay", "{reference}/quickstart", "-o", "{out}/fetch_replay.gif", "--every", "2"),
        ),
        cost="about 10 s",
    ),
    "platformer_replay": Reference(
        about="the platformer replay GIF: the committed seeded run's best tree at work",
        path="platformer_replay.gif",
        single_file=True,
        commands=(
            ("replay", "{reference}/platformer_from_example")
            + ("-o", "{out}/platformer_replay.gif", "--every", "6"),
        ),
        cost="about 20 s",
    ),
    "fetch_regions": _regions(),
    "platformer_study": Reference(
        about="platformer, GP from random trees: experiments/platformer_gp.toml, 10 seeds",
        path="platformer_study",
        commands=(
            ("study", "experiments/platformer_gp.toml", "--seeds", "10", "--workers", "2")
            + ("--set", "name=platformer")
            + ("--threshold", "2500", "--reference", "experiments/platformer_example.bt")
            + ("--out", "{out}", "-q"),
        ),
        cost="about 50-75 min on 2 cores",
    ),
    "platformer_champion_study": _platformer_default(
        "the platformer default, the greedy learner from the actions, screened where its "
        "trees fail, new climbs from the champion chosen on 200 validation levels: "
        "experiments/platformer.toml, 10 seeds",
        "platformer_champion_study",
        10,
        ("learner.restart_from=champion", "evaluation.validation_episodes=200")
        + ("name=platformer_champion_v200",),
        "about 50 min on 2 cores",
    ),
    "platformer_scouts_study": _platformer_default(
        "the platformer default: the greedy learner's first 9 steps as 3 scouting climbs of 3 "
        "steps from the actions, each on levels of its own, then climbs from the champion, "
        "11 steps: experiments/platformer.toml, 10 seeds",
        "platformer_scouts_study",
        10,
        ("generations=11", "learner.scouts=3", "learner.scout_steps=3", "name=platformer_scouts"),
        "about 35 min on 2 cores",
        before_scouts=False,
    ),
    "platformer_scouts4_study": _platformer_default(
        "the platformer default with 4 scouting climbs of 3 steps (learner.scouts = 4), 12 "
        "steps: 10 seeds",
        "platformer_scouts4_study",
        10,
        ("generations=12", "learner.scouts=4", "learner.scout_steps=3", "name=platformer_scouts4"),
        "about 40 min on 2 cores",
        before_scouts=False,
    ),
    "platformer_scouts_reorder_ablation": _platformer_default(
        "the platformer default's ablation: rules also moved (learner.reorder = true) with "
        "the scouting climbs, 5 seeds",
        "platformer_scouts_reorder_ablation",
        5,
        ("learner.reorder=true", "name=platformer_scouts_reorder"),
        "about 20 min on 2 cores",
        before_scouts=False,
    ),
    "platformer_scouts12_ablation": _platformer_default(
        "the platformer default's ablation: a 12th step (3 refinement steps after the scouts "
        "instead of 2), 10 seeds",
        "platformer_scouts12_ablation",
        10,
        ("generations=12", "name=platformer_scouts12"),
        "about 40 min on 2 cores",
        before_scouts=False,
    ),
    "platformer_climb60_ablation": _platformer_default(
        "the platformer default's ablation: the climbs after the scouts train on 60 levels "
        "instead of 20 (learner.climb_episodes = 60), 10 seeds",
        "platformer_climb60_ablation",
        10,
        ("learner.climb_episodes=60", "name=platformer_climb60"),
        "about 45 min on 2 cores",
        before_scouts=False,
    ),
    "platformer_climb60_refine_ablation": _platformer_default(
        "the platformer default's ablation: the climbs after the scouts train on 60 levels and "
        "the beam's best tree is also split (learner.climb_episodes = 60, refine = true, "
        "refine_scope = 'best_after_scouts'), 10 seeds",
        "platformer_climb60_refine_ablation",
        10,
        (
            "learner.climb_episodes=60",
            "learner.refine=true",
            "learner.refine_scope=best_after_scouts",
            "name=platformer_climb60_refine",
        ),
        "about 50 min on 2 cores",
        before_scouts=False,
    ),
    "platformer_polish_ablation": _platformer_default(
        "the platformer default's ablation: its 11th step polishes the champion alone on 200 "
        "levels of its own, with the rule splits and moves (learner.polish_steps = 1), 10 seeds",
        "platformer_polish_ablation",
        10,
        ("learner.polish_steps=1",),
        "about 30 min on 2 cores",
        before_scouts=False,
    ),
    "platformer_polish_contrast_study": _platformer_default(
        "the platformer default before its 6 scouts of beam 1: 3 scouting climbs, climbs from "
        "the champion, and an 11th step that polishes the champion alone on 200 levels of its "
        "own, its neighbours screened on 16 of the champion's worst levels and 16 of its others "
        "(learner.polish_steps = 1, polish_screen = 'contrast', polish_screen_episodes = 32), "
        "10 seeds",
        "platformer_polish_contrast_study",
        10,
        ("learner.polish_steps=1", *_POLISH_CONTRAST, "name=platformer_polish_contrast_ablation"),
        "about 75 min on 2 cores",
        before_scouts=False,
        before_polish=False,
    ),
    "platformer_scouts6_study": _platformer_default(
        "the platformer default: 6 scouting climbs of 3 steps, each growing its best "
        "behaviour (learner.scouts = 6, scout_beam = 1), climbs from the champion, and a 20th "
        "step that polishes the champion: experiments/platformer.toml, 10 seeds",
        "platformer_scouts6_study",
        10,
        ("name=platformer_scouts6_study",),
        "about 75 min on 2 cores",
        before_scouts=False,
        before_polish=False,
        before_scouts6=False,
    ),
    "platformer_polish2_ablation": _platformer_default(
        "the platformer default's ablation: its last 2 steps polish the champion (the 10th "
        "step's climb from the champion replaced by a first polishing step; "
        "learner.polish_steps = 2), 10 seeds",
        "platformer_polish2_ablation",
        10,
        ("learner.polish_steps=2", *_POLISH_CONTRAST, "name=platformer_polish2_ablation"),
        "about 100 min on 2 cores",
        before_scouts=False,
        before_polish=False,
    ),
    "platformer_vc10_ablation": _platformer_default(
        "the platformer default's ablation: the 10 best distinct trees of each step scored "
        "on the validation levels instead of 3 (evaluation.validation_candidates = 10), "
        "10 seeds",
        "platformer_vc10_ablation",
        10,
        (
            "evaluation.validation_candidates=10",
            "name=platformer_vc10_ablation",
        ),
        "about 75 min on 2 cores",
        before_scouts=False,
        before_polish=False,
    ),
    "platformer_scouts6_beam1_pilot": _platformer_default(
        "a pilot of the platformer default with 6 scouting climbs that grow 1 behaviour a "
        "step (learner.scouts = 6, scout_beam = 1; 20 steps), seeds 6-10",
        "platformer_scouts6_beam1_pilot",
        5,
        (
            "seed=6",
            "generations=20",
            "learner.scouts=6",
            "learner.scout_beam=1",
            "name=platformer_scouts6_beam1_pilot",
        ),
        "about 35 min on 2 cores",
        before_scouts=False,
        before_polish=False,
    ),
    "platformer_v400_p400_ablation": _platformer_default(
        "the platformer default's ablation: 400 validation levels instead of 200 and a polish "
        "on 400 levels of its own instead of 200 (evaluation.validation_episodes = 400, "
        "learner.polish_episodes = 400), 10 seeds",
        "platformer_v400_p400_ablation",
        10,
        (
            "evaluation.validation_episodes=400",
            "learner.polish_episodes=400",
            "name=platformer_v400_p400_ablation",
        ),
        "about 75 min on 2 cores",
        before_scouts=False,
        before_polish=False,
    ),
    "platformer_screen6_ablation": _platformer_default(
        "the platformer default's ablation: neighbours screened on their tree's 6 worst "
        "training levels instead of 4 (learner.screen_episodes = 6), 5 seeds",
        "platformer_screen6_ablation",
        5,
        ("learner.screen_episodes=6", "name=platformer_screen6"),
        "about 40 min on 2 cores",
        before_scouts=False,
    ),
    "platformer_scout_steps4_ablation": _platformer_default(
        "the platformer default's ablation: scouting climbs of 4 steps (learner.scout_steps "
        "= 4), 12 steps, 5 seeds",
        "platformer_scout_steps4_ablation",
        5,
        ("generations=12", "learner.scout_steps=4", "name=platformer_scout_steps4"),
        "about 20 min on 2 cores",
        before_scouts=False,
    ),
    "platformer_v200_ablation": _platformer_default(
        "the platformer default's ablation: new climbs from the actions, the champion chosen "
        "on 200 validation levels, 5 seeds",
        "platformer_v200_ablation",
        5,
        ("learner.restart_from=init", "evaluation.validation_episodes=200", "name=platformer_v200"),
        "about 35 min on 2 cores",
    ),
    "platformer_patience_on_ablation": _platformer_default(
        "the platformer default's ablation: a climb is stuck when the validation champion "
        "stops growing (learner.patience_on = 'validation'), 5 seeds",
        "platformer_patience_on_ablation",
        5,
        ("learner.patience_on=validation", "name=platformer_vpatience"),
        "about 45 min on 2 cores",
    ),
    "platformer_reorder_ablation": _platformer_default(
        "the platformer default's ablation: rules also moved (learner.reorder = true), 5 seeds",
        "platformer_reorder_ablation",
        5,
        ("learner.reorder=true", "name=platformer_reorder"),
        "about 45 min on 2 cores",
    ),
    "platformer_beam_on_ablation": _platformer_default(
        "the platformer default's ablation: the beam chosen on the validation levels of the "
        "6 best by training (learner.beam_on = 'validation'), 5 seeds",
        "platformer_beam_on_ablation",
        5,
        ("learner.beam_on=validation", "evaluation.validation_candidates=6")
        + ("name=platformer_vbeam",),
        "about 45 min on 2 cores",
    ),
    "platformer_train40_ablation": _platformer_default(
        "the platformer default's ablation: 40 training levels instead of 20, 5 seeds",
        "platformer_train40_ablation",
        5,
        ("evaluation.train_episodes=40", "name=platformer_train40"),
        "about 35 min on 2 cores",
    ),
    "platformer_failures_study": _platformer_default(
        "the greedy learner from the actions, screened where its trees fail, new climbs from "
        "the actions, the champion chosen on 30 validation levels: 10 seeds",
        "platformer_failures_study",
        10,
        ("learner.screen=failures", *_BEFORE_CHAMPION, "name=platformer_failures"),
        "about 75 min on 2 cores (before the jump memo)",
    ),
    "platformer_default_study": _platformer_default(
        "the greedy learner from the actions with last_rule, screened on the first levels "
        "(the platformer default before screen = 'failures'): 10 seeds",
        "platformer_default_study",
        10,
        ("learner.screen=first", *_BEFORE_CHAMPION),
        "about 60 min on 2 cores",
    ),
    "platformer_greedy_actions_study": Reference(
        about="the greedy learner from the actions, 12 steps: "
        "experiments/platformer_greedy_actions.toml, 10 seeds",
        path="platformer_greedy_actions_study",
        commands=(
            (
                "study",
                "experiments/platformer_greedy_actions.toml",
                "--seeds",
                "10",
                "--workers",
                "2",
            )
            + ("--threshold", "2500", "--out", "{out}", "-q"),
        ),
        cost="about 45 min on 2 cores",
    ),
    "platformer_greedy_study": Reference(
        about="the greedy learner from random decision lists: "
        "experiments/platformer_greedy.toml, 10 seeds",
        path="platformer_greedy_study",
        commands=(
            ("study", "experiments/platformer_greedy.toml", "--seeds", "10", "--workers", "2")
            + ("--set", "name=platformer", "--threshold", "2500")  # no --reference: field 3
            + ("--out", "{out}", "-q"),
        ),
        cost="about 80 min on 2 cores",
    ),
}


class UsageError(Exception):
    """Bad input: printed as one line, exit status 2."""


def new_folder(name: str, base: Path = REPRODUCED) -> Path:
    """``base/name``, or ``base/name-2``, ``-3``... : the first that does not exist."""
    out, k = base / name, 2
    while out.exists():
        out, k = base / f"{name}-{k}", k + 1
    return out


def under_reference(path: Path) -> bool:
    """Whether ``path`` is results/reference/ or inside it."""
    ref = (ROOT / REFERENCE).resolve()
    p = (ROOT / path).resolve()
    return p == ref or ref in p.parents


def commands(entry: Reference, out: Path) -> list[list[str]]:
    """The ``evobt`` argument lists of ``entry`` with the folders filled in."""
    fields = {"out": str(out), "ref": str(REFERENCE / entry.path), "reference": str(REFERENCE)}
    return [[arg.format(**fields) for arg in cmd] for cmd in entry.commands]


def _csv_rows(text: str) -> list[dict[str, str]]:
    rows = list(csv.DictReader(io.StringIO(text)))
    return [{k: v for k, v in r.items() if not (k or "").endswith("seconds")} for r in rows]


def compare_file(ref: Path, new: Path, out: Path, ref_root: Path) -> str | None:
    """None when ``new`` agrees with the committed ``ref``, else what differs (one line)."""
    if not new.exists():
        return "missing"
    if ref.suffix in IMAGES:
        a, b = ref.read_bytes(), new.read_bytes()
        return None if a == b else f"image bytes differ ({len(a)} vs {len(b)} bytes)"
    if ref.name == "config.toml":
        return _compare_configs(ref, new)
    a = ref.read_text()
    b = new.read_text().replace(str(out), str(ref_root))
    if ref.suffix == ".csv":
        ra, rb = _csv_rows(a), _csv_rows(b)
        if len(ra) != len(rb):
            return f"{len(ra)} rows committed, {len(rb)} regenerated"
        for i, (x, y) in enumerate(zip(ra, rb, strict=True)):
            cols = [k for k in x.keys() | y.keys() if x.get(k) != y.get(k)]
            if cols:
                first = sorted(cols)[0]
                return (
                    f"row {i + 1} differs in {', '.join(sorted(cols))} "
                    f"({first}: {x.get(first)!r} vs {y.get(first)!r})"
                )
        return None
    if a == b:
        return None
    la, lb = a.splitlines(), b.splitlines()
    for i, (x, y) in enumerate(zip(la, lb)):  # noqa: B905 - lengths may differ
        if x != y:
            return f"line {i + 1} differs: {x.strip()[:60]!r} vs {y.strip()[:60]!r}"
    return f"{len(la)} lines committed, {len(lb)} regenerated"


def _compare_configs(ref: Path, new: Path) -> str | None:
    """Run configs agree when they resolve to the same values (keys added to the schema since
    the reference was made take their defaults)."""
    from evobt.evo.config import load_config

    a, b = _flat(load_config(ref)), _flat(load_config(new))
    keys = sorted(k for k in a.keys() | b.keys() if a.get(k) != b.get(k))
    if not keys:
        return None
    return "resolved keys differ: " + ", ".join(f"{k} ({a.get(k)!r} vs {b.get(k)!r})" for k in keys)


def _flat(table: dict, prefix: str = "") -> dict:
    out = {}
    for k, v in table.items():
        if isinstance(v, dict):
            out.update(_flat(v, f"{prefix}{k}."))
        else:
            out[prefix + k] = v
    return out


def compare(entry: Reference, out: Path) -> list[tuple[str, str | None]]:
    """(file, difference or None) for every committed file of ``entry``, against ``out``."""
    ref = REFERENCE / entry.path
    if entry.single_file:
        return [(ref.name, compare_file(ref, out / ref.name, out, ref))]
    files = sorted(p for p in ref.rglob("*") if p.is_file())
    return [
        (str(p.relative_to(ref)), compare_file(p, out / p.relative_to(ref), out, ref))
        for p in files
    ]


def report(results: list[tuple[str, str | None]]) -> bool:
    """Print the comparison; True when every non-image file agrees."""
    ok = True
    for name, diff in results:
        image = Path(name).suffix in IMAGES
        if diff is not None and not image:
            ok = False
        mark = "same" if diff is None else ("note" if image else "DIFFERS")
        print(f"  {mark:8s}{name}" + ("" if diff is None else f": {diff}"))
    return ok


def run(entry: Reference, out: Path) -> None:
    """Run ``entry``'s commands into ``out`` (raises CalledProcessError on a failed one)."""
    if entry.single_file or entry.make_out:
        out.mkdir(parents=True, exist_ok=True)
    for cmd in commands(entry, out):
        print("$ evobt " + " ".join(cmd), flush=True)
        subprocess.run([sys.executable, "-m", "evobt.evo.cli", *cmd], cwd=ROOT, check=True)


def cost(entry: Reference) -> str:
    """``entry.cost``, else the generation time its committed logs recorded."""
    if entry.cost:
        return entry.cost
    logs = sorted((ROOT / REFERENCE / entry.path).rglob("log.csv"))
    seconds = sum(float(r["wall_seconds"]) for p in logs for r in csv.DictReader(p.open()))
    runs = f" over {len(logs)} runs" if len(logs) > 1 else ""
    return f"the committed logs record {seconds:.0f} s of generations{runs}"


def listing() -> str:
    lines = ["reproducible reference results (python experiments/reproduce.py NAME):"]
    for name, e in REFERENCES.items():
        lines.append(f"  {name}: {e.about}\n      results/reference/{e.path}; {cost(e)}")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("name", nargs="?", help="a reference result; none: list them")
    p.add_argument("--out", type=Path, help="the new folder (default results/reproduced/NAME)")
    p.add_argument(
        "--into-reference",
        action="store_true",
        help="after the run, replace the committed files in results/reference/ by the new ones",
    )
    p.add_argument("--compare", type=Path, metavar="DIR", help="compare DIR only; run nothing")
    args = p.parse_args(argv)
    try:
        if args.name is None:
            print(listing())
            return 0
        if args.name not in REFERENCES:
            raise UsageError(f"unknown reference result {args.name!r}\n{listing()}")
        entry = REFERENCES[args.name]
        if args.compare is not None:
            out = args.compare
            if not out.is_dir():
                raise UsageError(f"{out}: no such folder")
        else:
            out = args.out or new_folder(args.name)
            if under_reference(out):
                raise UsageError(
                    f"{out} is inside {REFERENCE}/: pass --into-reference to replace the "
                    "committed result (the run goes to a new folder first)"
                )
            if out.exists() and any(out.iterdir()):
                raise UsageError(f"{out} exists and is not empty: name a new folder")
            try:
                run(entry, out)
            except subprocess.CalledProcessError as e:
                print(f"reproduce: a command failed (exit {e.returncode})", file=sys.stderr)
                return 1
        print(f"{args.name}: {out} against {REFERENCE / entry.path}")
        ok = report(compare(entry, out))
        if args.into_reference:
            _replace_reference(entry, out)
        print("reproduced" if ok else "NOT reproduced: see DIFFERS above")
        return 0 if ok else 1
    except UsageError as e:
        print(f"reproduce: {e}", file=sys.stderr)
        return 2


def _replace_reference(entry: Reference, out: Path) -> None:
    ref = REFERENCE / entry.path
    if entry.single_file:
        shutil.copyfile(out / ref.name, ref)
    else:
        for p in sorted(q for q in ref.rglob("*") if q.is_file()):
            new = out / p.relative_to(ref)
            if new.exists() and p.suffix in IMAGES:
                shutil.copyfile(new, p)
            elif new.exists():
                text = new.read_bytes().replace(str(out).encode(), str(ref).encode())
                p.write_bytes(text)
    print(f"replaced the committed files of {ref} by those of {out}")


if __name__ == "__main__":
    sys.exit(main())
