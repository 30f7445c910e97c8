"""The GP loop: initial population, evaluation, selection, variation, logging, checkpoints.

One :class:`Evolution` runs in a run folder (:class:`evobt.evo.runfolder.RunFolder`). After
every generation it hands the folder the log, the best tree, the hall of fame and the state for
an atomic checkpoint, so a run
killed at any moment resumes (:meth:`Evolution.resume`) losing at most the generation in flight,
and ends with the same log and best tree as the run left alone.

Single-objective mode maximises ``task fitness - parsimony * size``; selection is a tournament
(or DEAP's double tournament, which adds a size tournament) with elitism. ``nsga2`` mode keeps
(task fitness, size) as two objectives and yields a Pareto front.
"""

from __future__ import annotations

import dataclasses
import math
import random
import statistics
import time
from collections.abc import Callable
from itertools import islice
from pathlib import Path
from typing import Any

from deap import creator, tools
from evobt.bt.nodes import Leaf, Node, size
from evobt.bt.text import parse, to_text
from evobt.envs.base import BTEnv
from evobt.evo.backends import Backend, make_backend
from evobt.evo.checkpoint import (
    CHECKPOINT,
    CheckpointError,
    JsonText,
    config_digest,
    config_digests,
    json_list,
    json_text,
)
from evobt.evo.config import ConfigError, env_options, typed
from evobt.evo.evaluation import (
    EnvSpec,
    EvaluationError,
    FitnessCache,
    evaluate_groups,
    evaluate_trees,
    result_from_plain,
    result_to_plain,
)
from evobt.evo.genome import make_pset, to_tree
from evobt.evo.greedy import join, neighbours, split
from evobt.evo.guard_search import guard_neighbours
from evobt.evo.inputs import make_env
from evobt.evo.operators import Limits, Variation, genome_ok
from evobt.evo.progress import progress_bar
from evobt.evo.rng import deap_uses
from evobt.evo.runfolder import GenerationRecord, RunFolder
from evobt.evo.seeding import plan_guards, seed_tree
from evobt.evo.selection import select

LOG_FIELDS = (
    "generation",
    "evaluations",
    "total_evaluations",
    "cache_hits",
    "episodes",
    "best_fitness",
    "best_objective",
    "mean_fitness",
    "median_fitness",
    "std_fitness",
    "size_min",
    "size_mean",
    "size_max",
    "best_size",
    "heldout_best",
    "wall_seconds",
)
#: extra log columns of a run with validation episodes: the champion's validation fitness,
#: size and held-out fitness
CHAMPION_FIELDS = ("validation_best", "champion_size", "champion_heldout")


def build_env(cfg: dict[str, Any]) -> BTEnv:
    """The configured environment; its option errors become config errors naming env keys."""
    name = cfg["env"]["name"]
    return make_env(name, env_options(cfg), error=ConfigError, label=f"[env] {name}")


class Evolution:
    """A GP run of a resolved config, writing into a run folder (``run_dir``; None: no files,
    or set :attr:`folder` later)."""

    def __init__(
        self,
        cfg: dict[str, Any],
        run_dir: str | Path | None = None,
        *,
        backend: Backend | None = None,
        progress: bool | None = None,
        echo: Callable[[str], None] | None = None,
        load_seeds: bool = True,
    ) -> None:
        self.cfg = cfg  # the resolved config as a dict (what config.toml holds)
        self.conf = typed(cfg)  # the same, read-only and typed
        conf = self.conf
        self.folder: RunFolder | None = None if run_dir is None else RunFolder(run_dir)
        self.env = build_env(cfg)
        self.vocabulary = self.env.vocabulary()
        self.env_spec = EnvSpec.of(conf.env.name, conf.env.options)
        var_cfg = conf.variation
        self.limits = Limits(var_cfg.max_size, var_cfg.max_depth)
        self.multi = conf.selection.mode == "nsga2"
        self.cls = creator.EvobtIndividualMO if self.multi else creator.EvobtIndividual
        self.pset = make_pset(
            self.vocabulary, inverter=var_cfg.inverter, give_up_after=var_cfg.give_up_after
        )
        self.rng = random.Random(conf.seed)
        self.var = Variation(
            self.pset,
            self.vocabulary,
            self.limits,
            self.cls,
            dataclasses.asdict(var_cfg.mutation_weights),
            self.rng,
            guards=plan_guards(self.env, conf.population.plan_max_depth, self.limits),
        )
        self._own_backend = backend is None
        self.backend = backend
        self.progress = progress
        self.echo = echo or (lambda _msg: None)
        self.cache = FitnessCache()
        # (the cache they are of, the checkpoint texts of its first entries): _cache_text
        self._cache_texts: tuple[FitnessCache | None, list[str]] = (None, [])
        self.logbook = tools.Logbook()
        self.logbook.header = self._log_fields()
        self.hof = tools.HallOfFame(conf.selection.hall_of_fame, similar=_same_tree)
        self.pareto = tools.ParetoFront(similar=_same_tree) if self.multi else None
        self.population: list[Any] = []
        self.generation = -1
        self.total_evaluations = 0
        self.validation_evaluations = 0
        self.wall_seconds = 0.0
        self.seed_trees: list[Node] = []
        pop_cfg = conf.population
        if load_seeds and (pop_cfg.init == "seeded" or pop_cfg.keep_planned):
            self.seed_trees = self._load_seeds()
        test_k = conf.evaluation.test_episodes
        self.test_seeds = self.env.seeds("test", test_k) if test_k else []
        self.validation_seeds = self._validation_seeds(conf.evaluation.validation_episodes)
        #: the tree with the best validation objective so far: (text, objective, fitness)
        self.champion: tuple[str, float, float] | None = None
        self._climb_now = 0  # the greedy climb of the generation being recorded
        #: the greedy climb that polishes the champion (learner.polish_steps), once begun
        self.polish_climb: int | None = None

    def _validation_seeds(self, n: int) -> list[int]:
        if not n:
            return []
        try:
            return self.env.seeds("validation", n)
        except ValueError as e:
            raise ConfigError(
                f"evaluation.validation_episodes = {n}: the environment has no validation "
                f"seeds ({e}); set it to 0"
            ) from None

    def _log_fields(self) -> list[str]:
        extra = [*CHAMPION_FIELDS] if self.conf.evaluation.validation_episodes else []
        if self.conf.learner.kind == "greedy":
            extra.append("climb")  # which climb of the greedy learner (restarts count up)
        return [*LOG_FIELDS[:-1], *extra, LOG_FIELDS[-1]]

    def _load_seeds(self) -> list[Node]:
        """The seed trees as genomes see them (composites of more than four children nested),
        each checked against the validity rules and limits; errors name the entry."""
        pop_cfg = self.conf.population
        out = []
        for spec in pop_cfg.seed_trees:
            try:
                genome = self.var.genome(seed_tree(self.env, spec, pop_cfg.plan_max_depth))
            except ValueError as e:  # TreeError, PlanningError, a kind GP does not use
                raise ConfigError(f"population.seed_trees entry {spec!r}: {e}") from None
            if not genome_ok(genome, self.vocabulary, self.limits):
                raise ConfigError(
                    f"population.seed_trees entry {spec!r}: the tree ({len(genome)} nodes, "
                    f"depth {genome.height + 1}) breaks variation.max_size = "
                    f"{self.limits.max_size} or variation.max_depth = {self.limits.max_depth}, "
                    "or the validity rules (at least one action; no Sequence ending in a "
                    "condition)"
                )
            out.append(to_tree(genome))
        return out

    def set_evaluation(self, **values: Any) -> None:
        """Change where evaluations run (``workers``, ``backend``, ``dask_address`` of the
        ``[evaluation]`` table; these never change the results), e.g. for a resumed run."""
        self.cfg["evaluation"].update(values)
        self.conf = typed(self.cfg)

    @property
    def run_dir(self) -> Path:
        """The run folder's path."""
        if self.folder is None:
            raise RuntimeError("this run writes no files: it has no run folder")
        return self.folder.path

    # -- public -----------------------------------------------------------------------------

    def run(self, generations: int | None = None) -> Path | None:
        """Run (or continue) until ``generations`` generations after the initial one are done
        (default: the config's). Returns the run folder's path (None without a folder)."""
        total = self.conf.generations if generations is None else generations
        lc = self.conf.learner
        if lc.kind == "greedy" and lc.polish_steps and total > self.conf.generations:
            raise ConfigError(
                f"{total} generations: a run with learner.polish_steps = {lc.polish_steps} "
                f"polishes in the last steps of its generations = {self.conf.generations} and "
                "ends there (start a new run with more generations)"
            )
        if self.folder is not None:
            self.folder.lock()  # one writer per run folder, for the life of the run
        if total > self.conf.generations:  # a run continued past its config's generations:
            self.cfg["generations"] = total  # its config says so, so that a kill before the
            self.conf = typed(self.cfg)  # end and a plain resume still go on to ``total``
            if self.folder is not None:
                self.folder.set_generations(total)
        if self.backend is None:
            ev = self.conf.evaluation
            self.backend = make_backend(
                ev.backend,
                workers=ev.workers,
                start_method=ev.start_method,
                dask_address=ev.dask_address,
            )
        try:
            with deap_uses(self.rng):
                if self.generation < 0:
                    self._initialise()
                while self.generation < total:
                    self._next_generation()
        except EvaluationError as e:
            if self.folder is not None:
                self.folder.save_failure(e)
            raise
        finally:
            if self._own_backend and self.backend is not None:
                self.backend.close()
                self.backend = None
            if self.folder is not None:
                self.folder.unlock()
        return self.folder.path if self.folder is not None else None

    @classmethod
    def resume(cls, run_dir: str | Path, *, allow_pickle: bool = False, **kw: Any) -> Evolution:
        """The run of ``run_dir`` as its last checkpoint left it; a run killed before its first
        checkpoint starts again from generation 0. A pickled checkpoint of an older evobt is
        read only with ``allow_pickle`` (see :mod:`evobt.evo.checkpoint`)."""
        folder = RunFolder(run_dir)
        cfg = folder.read_config()
        folder.lock()  # a second resume (or a run still going) is refused here
        if not folder.has_checkpoint():
            evo = cls(cfg, None, **kw)
            evo.folder = folder
            return evo
        evo = cls(cfg, None, load_seeds=False, **kw)
        evo.folder = folder
        state = folder.load_checkpoint(allow_pickle=allow_pickle)
        path = Path(run_dir) / CHECKPOINT
        digest = state.get("config_sha256")
        if digest is not None and digest not in config_digests(cfg):
            raise CheckpointError(
                f"{Path(run_dir) / 'config.toml'} was changed after the run started (it no "
                f"longer matches {path}): put back the original, or start a new run"
            )
        try:
            evo._restore(state)
        except (KeyError, TypeError, ValueError, IndexError) as e:
            raise CheckpointError(
                f"{path}: incomplete or from another evobt version ({type(e).__name__}: {e})"
            ) from None
        return evo

    # -- generations ------------------------------------------------------------------------

    def train_seeds(self, generation: int, climb: int | None = None) -> list[int]:
        """The training episode seeds of ``generation``: the same every generation with
        ``seed_policy = "fixed"``, new ones with ``"rotate"``, and with ``"by_seed"`` the same
        every generation, a block of its own for each run seed (modulo the env's seed range).
        With ``learner.restart_levels`` each greedy climb (``climb``, default: the one under
        way) has a block of its own, 1000 blocks after the last climb's; with
        ``learner.climb_episodes`` the climbs after the scouts have blocks of that size, and
        the polishing climb (``learner.polish_steps``) has blocks of ``polish_episodes``."""
        k = self.conf.evaluation.train_episodes
        policy = self.conf.evaluation.seed_policy
        if policy == "fixed":
            return self.env.seeds("train", k)
        lc = self.conf.learner
        if policy == "by_seed" and lc.restart_levels:
            c = self._climb() if climb is None else climb
            if c == self.polish_climb:
                k = lc.polish_episodes
            elif lc.climb_episodes and lc.kind == "greedy" and c >= lc.scouts:
                k = lc.climb_episodes
            block = (self.conf.seed + 1000 * c) % max(1, self.env.seed_range // k)
        elif policy == "rotate":
            block = generation
        else:
            block = self.conf.seed % max(1, self.env.seed_range // k)
        return self.env.seeds("train", k * (block + 1))[k * block :]

    def initial_population(self) -> list[Any]:
        """Generation 0, bred but not evaluated: the seed trees and their mutants (``init =
        "seeded"``), then ramped half-and-half random genomes, or random decision lists with
        ``init = "rules"``; with ``init = "actions"`` each action alone (the empty decision
        list, where the greedy learner of Colledanchise et al. starts), then random decision
        lists up to ``population.size``. Reseeds the run's generator from the config, so every
        call gives the same population."""
        with deap_uses(self.rng):
            self.rng.seed(self.conf.seed)
            return self._breed_first()

    def _breed_first(self, restart: bool = False) -> list[Any]:
        """A first population drawn with the run's generator where it stands (a greedy
        restart draws a new one: with ``init = "actions"``, random decision lists only, as the
        actions alone would climb the same way again; with ``learner.restart_levels`` the
        actions again, as the new climb's levels differ)."""
        with deap_uses(self.rng):
            pop_cfg = self.conf.population
            n = pop_cfg.size
            population: list[Any] = []
            init = pop_cfg.init
            if restart and init == "actions" and not self.conf.learner.restart_levels:
                init = "rules"
            if init == "actions":
                population.extend(
                    self.cls(self.var.genome(Leaf(a))) for a in self.vocabulary.actions
                )
            if init == "seeded":
                n_seeded = max(len(self.seed_trees), round(pop_cfg.seeded_share * n))
                genomes = [self.var.genome(t) for t in self.seed_trees]
                population.extend(self.cls(g) for g in genomes)
                while len(population) < n_seeded:  # mutants, round-robin over the seed trees
                    g = self.cls(genomes[len(population) % len(genomes)])
                    for _ in range(self.rng.randint(1, 3)):
                        g, _op = self.var.mutate(g)
                    population.append(g)
            lo, hi = pop_cfg.init_min_depth, pop_cfg.init_max_depth
            while len(population) < n:
                if init in ("rules", "actions"):
                    population.append(self.var.random_rules())
                else:
                    population.append(self.var.random_genome(lo, hi))
        return population

    def _initialise(self) -> None:
        population = self.initial_population()
        n = self.conf.population.size
        self.generation = 0
        start = time.perf_counter()
        evals, hits = self._evaluate(population, 0)
        if self.multi:
            population = tools.selNSGA2(population, n)
        self.population = population
        self._record(evals, hits, time.perf_counter() - start)

    def _next_generation(self) -> None:
        if self.conf.learner.kind == "greedy":
            self._greedy_step()
            return
        start = time.perf_counter()
        g = self.generation + 1
        n = self.conf.population.size
        sel = self.conf.selection
        if self.multi:
            parents = tools.selTournamentDCD(self.population, n)
            offspring = self._keep_seeds(self._vary(parents), [])
            pool = self.population + offspring
            if self.conf.evaluation.seed_policy == "rotate":
                for ind in pool:  # new seeds: parents are measured again, on the same footing
                    del ind.fitness.values
            evals, hits = self._evaluate(pool, g)
            nxt = tools.selNSGA2(pool, n)
        else:
            elites = [self.cls(e) for e in tools.selBest(self.population, sel.elites)]
            for e, src in zip(elites, tools.selBest(self.population, sel.elites), strict=True):
                e.fitness.values = src.fitness.values
                e.cases = src.cases
            parents = select(sel.method, self.population, n - len(elites), sel, self.rng)
            offspring = self._keep_seeds(self._vary(parents), elites)
            nxt = elites + offspring
            if self.conf.evaluation.seed_policy == "rotate":
                for ind in nxt:  # new seeds: every fitness must be measured again
                    del ind.fitness.values
            evals, hits = self._evaluate(nxt, g)
            if self.conf.variation.guard_search:
                e2, h2 = self._guard_search(nxt, g)
                evals, hits = evals + e2, hits + h2
        self.population = nxt
        self.generation = g
        self._record(evals, hits, time.perf_counter() - start)

    def _greedy_step(self) -> None:
        """One step of the greedy learner (:mod:`evobt.evo.greedy`): every neighbour of the
        ``beam`` best trees (of distinct per-episode scores, so that the beam does not hold one
        behaviour written several ways), optionally screened on the first ``screen_episodes``
        training episodes; the next population is the beam and the neighbours scored on all.
        With ``restarts``, a stuck step (:meth:`_stuck`), or a scouting climb's last
        (:meth:`_scouted`), is followed, in the same generation, by a new climb from a new
        first population. With ``polish_steps``, the step ``polish_steps`` before the last
        is followed by the polishing climb, from the champion alone (:meth:`_polishing`)."""
        start = time.perf_counter()
        g = self.generation + 1
        lc = self.conf.learner
        polishing = self._polishing()
        width = self._beam_width()
        if lc.beam_on == "validation":
            beam, e0, h0 = self._validation_beam(width)
        else:
            beam, e0, h0 = self._beam(width), 0, 0
        seeds = self.train_seeds(g)
        candidates, parents = self._greedy_candidates(beam)
        candidates, evals, hits, episodes = self._screen(candidates, parents, beam, seeds, g)
        nxt = beam + candidates
        if self.conf.evaluation.seed_policy == "rotate":
            for ind in beam:  # new seeds: the beam is measured again, on the same footing
                del ind.fitness.values
        e2, h2 = self._evaluate(nxt, g)
        evals, hits = evals + e2, hits + h2
        episodes += e2 * len(seeds)
        climb = self._climb()
        scored = evals
        # the beam's validation scores count in this step, after the stuck test's "scored"
        evals, hits = evals + e0, hits + h0
        episodes += e0 * len(self.validation_seeds)
        # with patience_on = "validation" the champion sees this step's trees before the
        # stuck test, which asks whether they made a new one
        champion_seen = lc.restarts and lc.patience_on == "validation"
        if champion_seen:
            e4, h4 = self._update_champion(nxt)
            evals, hits = evals + e4, hits + h4
            episodes += e4 * len(self.validation_seeds)
        polish_next = bool(lc.polish_steps) and g == self.conf.generations - lc.polish_steps
        restart = not polishing and (
            polish_next or (lc.restarts and (self._stuck(nxt, scored) or self._scouted()))
        )
        if restart:
            # start a new climb from a new first population; the hall of fame and the
            # champion see this step's trees first (its scores are spent, and counted)
            self.hof.update(nxt)
            if self.validation_seeds and not champion_seen:
                e4, h4 = self._update_champion(nxt)
                evals, hits = evals + e4, hits + h4
                episodes += e4 * len(self.validation_seeds)
            # a scout's successor while it is a scout starts afresh, after them restart_from
            if polish_next:
                self.polish_climb = climb + 1
                nxt = [self.cls(self.var.genome(self._champion_tree()))]
            elif lc.restart_from == "champion" and climb + 1 >= lc.scouts:
                nxt = self._champion_start(nxt)
            else:
                nxt = self._breed_first(restart=True)
            e3, h3 = self._evaluate(nxt, g, climb=climb + 1)
            new_levels = len(self.train_seeds(g, climb + 1))
            evals, hits, episodes = evals + e3, hits + h3, episodes + e3 * new_levels
            climb += 1
        self.population = nxt
        self._climb_now = climb
        self.generation = g
        self._record(
            evals,
            hits,
            time.perf_counter() - start,
            episodes=episodes,
            champion_seen=champion_seen and not restart,
        )

    def _champion_start(self, stuck: list[Any]) -> list[Any]:
        """A new climb's first population with ``learner.restart_from = "champion"``: the
        champion so far (without validation episodes, the hall of fame's best), then the
        ``beam`` best behaviours of the stuck climb's last step, other trees than it, unscored
        (the new climb has new levels)."""
        width = self.conf.learner.beam
        best = self._champion_tree()
        text = to_text(best)
        # distinct behaviours have distinct texts: of width + 1, at most one is the champion's;
        # self.cls makes new individuals, their fitness not yet valid
        others = [self.cls(i) for i in self._beam(width + 1, stuck) if to_text(to_tree(i)) != text]
        return [self.cls(self.var.genome(best)), *others[:width]]

    def _champion_tree(self) -> Node:
        """The champion so far; without validation episodes, the hall of fame's best."""
        return parse(self.champion[0]) if self.champion is not None else to_tree(self.hof[0])

    def _beam_width(self) -> int:
        """The behaviours the step under way grows: 1 in the polishing climb,
        ``learner.scout_beam`` in a scouting climb where it is set, else ``learner.beam``."""
        lc = self.conf.learner
        if self._polishing():
            return 1
        if lc.scout_beam and self._climb() < lc.scouts:
            return lc.scout_beam
        return lc.beam

    def _polishing(self) -> bool:
        """Whether the climb under way polishes the champion (``learner.polish_steps``): one
        tree in the beam, its neighbours with the rule splits and moves, on
        ``polish_episodes`` levels of its own, and no restart."""
        return self.polish_climb is not None and self._climb() == self.polish_climb

    def _beam(self, width: int, population: list[Any] | None = None) -> list[Any]:
        """Copies of the ``width`` best trees of distinct behaviours (trees that score alike on
        every training episode play alike), their scores kept; of ``population``, default the
        current one."""
        beam: list[Any] = []
        behaviours = set()
        pop = self.population if population is None else population
        for ind in tools.selBest(pop, len(pop)):
            key = tuple(ind.cases)
            if key in behaviours:
                continue
            behaviours.add(key)
            c = self.cls(ind)
            c.fitness.values, c.cases, c.task_fitness = (
                ind.fitness.values,
                ind.cases,
                ind.task_fitness,
            )
            beam.append(c)
            if len(beam) == width:
                break
        return beam

    def _validation_beam(self, width: int) -> tuple[list[Any], int, int]:
        """With ``learner.beam_on = "validation"``: of the max(``width``,
        ``validation_candidates``) best behaviours by training objective (:meth:`_beam`), the
        ``width`` best by validation objective (ties: the better by training), in that order;
        the champion sees them too. Returns them with the evaluations and cache hits spent
        (most are hits: the champion scored the same trees the step before)."""
        k = max(width, self.conf.evaluation.validation_candidates)
        pool = self._beam(k)
        objectives, evals, hits = self._validate([to_tree(i) for i in pool])
        order = sorted(range(len(pool)), key=lambda i: -objectives[i])
        return [pool[i] for i in order[:width]], evals, hits

    def _greedy_candidates(self, beam: list[Any]) -> tuple[list[Any], list[int]]:
        """Every neighbour of the beam's trees, once, not a beam tree, within the limits; and
        for each, the index of the beam tree it is a neighbour of (the first one). In the
        polishing climb (:meth:`_polishing`), with the rule splits and moves; with the swaps
        where ``learner.swap`` says."""
        lc = self.conf.learner
        # the neighbours' flat form: genomes nest Fallbacks of more than four children
        seen = {to_text(join(*split(to_tree(p)))) for p in beam}
        candidates, parents = [], []
        after_scouts = self._climb() >= lc.scouts
        polishing = self._polishing()
        for k, p in enumerate(beam):
            refine = polishing or (
                lc.refine and (lc.refine_scope == "all" or (k == 0 and after_scouts))
            )  # "best_after_scouts": the beam's best tree, once the scouting climbs are over
            for tree in neighbours(
                to_tree(p),
                self.vocabulary,
                max_rules=lc.max_rules,
                last_rule=lc.last_rule,
                refine=refine,
                reorder=lc.reorder or polishing,
                swap=lc.swap == "all" or (lc.swap == "scouts" and not after_scouts),
                max_conditions=lc.max_conditions,
                inverter=self.var.inverter,
            ):
                text = to_text(tree)
                if text in seen:
                    continue
                seen.add(text)
                genome = self.cls(self.var.genome(tree))
                if genome_ok(genome, self.vocabulary, self.limits):
                    candidates.append(genome)
                    parents.append(k)
        return candidates, parents

    def _screen(
        self, candidates: list[Any], parents: list[int], beam: list[Any], seeds: list[int], g: int
    ) -> tuple[list[Any], int, int, int]:
        """The best ``screen_keep`` candidates by :meth:`_screen_scores`, in their order (all
        of them when screening is off or they are few); returns them with the evaluations,
        cache hits and episodes spent."""
        lc = self.conf.learner
        if not self._screening()[1] or len(candidates) <= lc.screen_keep:
            return candidates, 0, 0, 0
        score, evals, hits, episodes = self._screen_scores(candidates, parents, beam, seeds, g)
        self.total_evaluations += evals
        # sorted is stable: ties keep the neighbours' order
        order = sorted(range(len(candidates)), key=lambda i: -score[i])
        kept = [candidates[i] for i in sorted(order[: lc.screen_keep])]
        return kept, evals, hits, episodes

    def _screening(self) -> tuple[str, int]:
        """The screen of the step under way and its episodes per neighbour: ``learner.screen``
        and ``screen_episodes``, or in the polishing climb ``polish_screen`` and
        ``polish_screen_episodes`` where they are set."""
        lc = self.conf.learner
        if not self._polishing():
            return lc.screen, lc.screen_episodes
        kind = lc.screen if lc.polish_screen == "screen" else lc.polish_screen
        return kind, lc.polish_screen_episodes or lc.screen_episodes

    def _screen_scores(
        self, candidates: list[Any], parents: list[int], beam: list[Any], seeds: list[int], g: int
    ) -> tuple[list[float], int, int, int]:
        """Each candidate's screening score, and the evaluations, cache hits and episodes.

        The screen and its size ``n`` are :meth:`_screening`'s. ``"first"``: its objective
        (mean fitness minus parsimony) on the first ``n`` of ``seeds``. ``"failures"``: the
        neighbours of each beam tree (``parents[i]`` indexes ``beam``) are scored on the ``n``
        training episodes that tree scored worst on (ties: the earlier episode), the situations
        where it fails, and a candidate's score is its gain over its beam tree's objective
        there (a neighbour of two beam trees goes with the first). ``"contrast"``: the same
        on the tree's ``n // 2`` worst episodes and the first ``n - n // 2`` of the others in
        their order, so that an edit that fixes failures but breaks wins loses its gain."""
        kind, n = self._screening()
        cost = self.conf.selection.parsimony
        # per beam tree: the episodes its neighbours are screened on, and the objective there
        # that their scores are taken from (0: the plain objective)
        where: list[tuple[int, ...]] = [tuple(range(n))] * len(beam)
        offset = [0.0] * len(beam)
        # every beam tree's scores are on this step's seeds (rotate is refused); were one not,
        # gains and plain objectives would share a ranking: all go on the first episodes then
        if kind != "first" and all(len(p.cases) == len(seeds) for p in beam):
            n_worst = n if kind == "failures" else n // 2
            for k, p in enumerate(beam):
                worst = sorted(range(len(seeds)), key=lambda e: (p.cases[e], e))
                others = sorted(worst[n_worst:])[: n - n_worst]
                where[k] = tuple(sorted(worst[:n_worst] + others))
                offset[k] = sum(p.cases[e] for e in where[k]) / len(where[k]) - cost * len(p)
        groups: dict[tuple[int, ...], list[int]] = {}
        for i, k in enumerate(parents):
            groups.setdefault(where[k], []).append(i)
        batches = [
            ([to_tree(candidates[i]) for i in members], [seeds[e] for e in episodes_at])
            for episodes_at, members in groups.items()
        ]
        with progress_bar(len(candidates), f"screen {g}", self.progress, None) as bar:
            # every beam tree's neighbours in one map: one round trip to the workers a step
            results, evals, hits = evaluate_groups(
                batches, self.env_spec, self.backend, self.cache, bar.update
            )
        score = [0.0] * len(candidates)
        for members, group in zip(groups.values(), results, strict=True):
            for i, r in zip(members, group, strict=True):
                score[i] = r.fitness - cost * len(candidates[i]) - offset[parents[i]]
        episodes = sum(e * len(screen) for e, (_trees, screen) in zip(evals, batches, strict=True))
        return score, sum(evals), hits, episodes

    def _climb(self) -> int:
        """The greedy climb the last logged step belongs to (0 before any restart)."""
        return int(self.logbook[-1].get("climb", 0)) if len(self.logbook) else 0

    def _scouted(self) -> bool:
        """Whether a scouting climb (one of the first ``learner.scouts``) has taken its
        ``scout_steps`` steps, this one included: the rows logged in the climb are its start
        and its steps before this one."""
        climb = self._climb()
        if climb >= self.conf.learner.scouts:
            return False
        rows = sum(1 for r in self.logbook if r.get("climb", 0) == climb)
        return rows >= self.conf.learner.scout_steps

    def _stuck(self, population: list[Any], evals: int) -> bool:
        """Whether a greedy climb is stuck: nothing new was scored, or its best objective has
        not grown for ``learner.patience`` steps (this one included). With ``patience_on =
        "validation"``, the validation champion's objective instead (over all climbs; the
        champion has seen ``population``): a climb that finds no better tree on the
        validation levels is stuck, however well it does on its training levels."""
        if not evals:
            return True
        climb = self._climb()
        rows = [r for r in self.logbook if r.get("climb", 0) == climb]
        if self.conf.learner.patience_on == "validation":
            cost = self.conf.selection.parsimony
            history = [r["validation_best"] - cost * r["champion_size"] for r in rows]
            history.append(self.champion[1])
        else:
            history = [r["best_objective"] for r in rows]
            history.append(max(i.fitness.values[0] for i in population))
        k = self.conf.learner.patience
        return len(history) > k and max(history[-k:]) <= history[-k - 1]

    def _guard_search(self, population: list[Any], generation: int) -> tuple[int, int]:
        """:mod:`evobt.evo.guard_search` on the best tree: its best guard neighbour replaces
        the worst tree when it beats the best (in place; returns evaluations and cache hits)."""
        best = tools.selBest(population, 1)[0]
        trees = guard_neighbours(
            to_tree(best),
            self.env.vocabulary(),
            inverter=self.var.inverter,
            rng=self.rng,
            k=self.conf.variation.guard_search,
        )
        genomes = [self.var.genome(t) for t in trees]
        tried = [
            self.cls(g) for g in genomes if genome_ok(g, self.env.vocabulary(), self.var.limits)
        ]
        if not tried:
            return 0, 0
        evals, hits = self._evaluate(tried, generation)
        top = tools.selBest(tried, 1)[0]
        if top.fitness.values[0] > best.fitness.values[0]:
            worst = min(range(len(population)), key=lambda j: population[j].fitness.values[0])
            population[worst] = top
        return evals, hits

    def _keep_seeds(self, offspring: list[Any], elites: list[Any]) -> list[Any]:
        """With ``keep_planned``, seed trees missing from the next generation replace the last
        offspring."""
        if not self.conf.population.keep_planned:
            return offspring
        present = {to_text(to_tree(i)) for i in elites + offspring}
        missing = [t for t in self.seed_trees if to_text(t) not in present]
        for j, tree in enumerate(missing[: len(offspring)]):
            offspring[-1 - j] = self.var.genome(tree)
        return offspring

    def _vary(self, parents: list[Any]) -> list[Any]:
        vc = self.conf.variation
        off = []
        for p in parents:
            c = self.cls(p)
            c.fitness.values = p.fitness.values
            c.cases = p.cases
            off.append(c)
        for i in range(1, len(off), 2):
            if self.rng.random() < vc.crossover_prob:
                a, b = self.var.crossover(off[i - 1], off[i])
                if list(a) != list(off[i - 1]):
                    off[i - 1] = a
                if list(b) != list(off[i]):
                    off[i] = b
        for i in range(len(off)):
            if self.rng.random() < vc.mutation_prob:
                m, _op = self.var.mutate(off[i])
                if list(m) != list(off[i]):
                    off[i] = m
        return off

    def _evaluate(
        self, population: list[Any], generation: int, climb: int | None = None
    ) -> tuple[int, int]:
        todo = [ind for ind in population if not ind.fitness.valid]
        trees = [to_tree(ind) for ind in todo]
        seeds = self.train_seeds(generation, climb)
        best = self.logbook[-1]["best_fitness"] if len(self.logbook) else None
        with progress_bar(
            len(trees), f"gen {generation}/{self.conf.generations}", self.progress, best
        ) as bar:
            results, evals, hits = evaluate_trees(
                trees, seeds, self.env_spec, self.backend, self.cache, bar.update
            )
        parsimony = self.conf.selection.parsimony
        for ind, res in zip(todo, results, strict=True):
            ind.task_fitness = res.fitness
            ind.cases = res.per_episode
            if self.multi:
                ind.fitness.values = (res.fitness, float(len(ind)))
            else:
                ind.fitness.values = (res.fitness - parsimony * len(ind),)
        for ind in population:  # clones of evaluated parents keep their task fitness
            if not hasattr(ind, "task_fitness"):
                ind.task_fitness = self._task_of(ind)
        self.total_evaluations += evals
        return evals, hits

    def _task_of(self, ind: Any) -> float:
        if self.multi:
            return ind.fitness.values[0]
        return ind.fitness.values[0] + self.conf.selection.parsimony * len(ind)

    def best(self) -> Any:
        """The best individual of the current population (by task fitness in nsga2 mode,
        ties broken by size)."""
        if self.multi:
            return max(self.population, key=lambda i: (i.fitness.values[0], -len(i)))
        return tools.selBest(self.population, 1)[0]

    def _record(
        self,
        evals: int,
        hits: int,
        seconds: float,
        episodes: int | None = None,
        champion_seen: bool = False,
    ) -> None:
        """Log the generation just made, write its record and checkpoint. With validation
        episodes, the champion sees the population first (unless ``champion_seen``: it has,
        and those evaluations are in ``evals``)."""
        self.hof.update(self.population)
        if self.pareto is not None:
            self.pareto.update(self.population)
        best = self.best()
        best_tree = to_tree(best)
        if self.conf.learner.kind == "greedy" and not self.validation_seeds:
            best_tree = to_tree(self.hof[0])  # the best of all climbs, not of the last one
        heldout = self._heldout(best_tree)
        champion_row: dict[str, float] = {}
        if episodes is None:
            episodes = evals * self.conf.evaluation.train_episodes
        if self.validation_seeds:
            if not champion_seen:
                v_evals, v_hits = self._update_champion()
                evals, hits = evals + v_evals, hits + v_hits
                episodes += v_evals * len(self.validation_seeds)
            text, _objective, v_fitness = self.champion
            best_tree = parse(text)
            champion_row = {
                "validation_best": v_fitness,
                "champion_size": float(size(best_tree)),
                "champion_heldout": self._heldout(best_tree),
            }
        self.wall_seconds += seconds
        tasks = [self._task_of(i) for i in self.population]
        sizes = [len(i) for i in self.population]
        row = {
            "generation": self.generation,
            "evaluations": evals,
            "total_evaluations": self.total_evaluations,
            "cache_hits": hits,
            "episodes": episodes,
            "best_fitness": self._task_of(best),
            "best_objective": float("nan") if self.multi else best.fitness.values[0],
            "mean_fitness": statistics.fmean(tasks),
            "median_fitness": statistics.median(tasks),
            "std_fitness": statistics.pstdev(tasks),
            "size_min": min(sizes),
            "size_mean": statistics.fmean(sizes),
            "size_max": max(sizes),
            "best_size": len(best),
            "heldout_best": heldout,
            **champion_row,
            **({"climb": self._climb_now} if self.conf.learner.kind == "greedy" else {}),
            "wall_seconds": round(seconds, 3),
        }
        self.logbook.record(**row)
        if self.folder is not None:
            self.folder.write_generation(self._generation_record(best_tree))
            self.folder.save_checkpoint(self._state())
        self.echo(
            f"gen {self.generation:3d}  best {row['best_fitness']:.3f}  held-out "
            f"{'-' if math.isnan(heldout) else f'{heldout:.3f}'}  size {len(best)}  "
            f"evals {evals} (+{hits} cached)  {seconds:.1f}s"
        )

    def _heldout(self, tree: Node) -> float:
        """Mean fitness of ``tree`` on the held-out episodes (NaN without any)."""
        if not self.test_seeds:
            return float("nan")
        (res,), _e, _h = evaluate_trees(
            [tree], self.test_seeds, self.env_spec, self.backend, self.cache
        )
        return res.fitness

    def _update_champion(self, population: list[Any] | None = None) -> tuple[int, int]:
        """Score this generation's best ``validation_candidates`` distinct trees on the
        validation episodes; the champion is the best validation objective so far (task fitness
        minus the size cost in single mode, task fitness in nsga2 mode). These evaluations
        count in the run's budget. Returns (evaluations, cache hits). ``population``: another
        than the current one (a greedy step's, before a restart replaces it)."""
        k = self.conf.evaluation.validation_candidates
        pop = self.population if population is None else population
        if self.multi:
            ranked = sorted(pop, key=lambda i: (-self._task_of(i), len(i)))
        else:
            ranked = tools.selBest(pop, len(pop))
        picked: dict[str, Node] = {}
        for ind in ranked:
            tree = to_tree(ind)
            picked.setdefault(to_text(tree), tree)
            if len(picked) == k:
                break
        _objectives, evals, hits = self._validate(list(picked.values()))
        return evals, hits

    def _validate(self, trees: list[Node]) -> tuple[list[float], int, int]:
        """Score ``trees`` on the validation episodes and make the best of them the champion
        if it beats the champion (of equals, the first). Returns their validation objectives (task
        fitness minus the size cost in single mode), the evaluations (counted in the run's
        budget) and the cache hits."""
        results, evals, hits = evaluate_trees(
            trees, self.validation_seeds, self.env_spec, self.backend, self.cache
        )
        cost = 0.0 if self.multi else self.conf.selection.parsimony
        objectives = []
        for tree, res in zip(trees, results, strict=True):
            objective = res.fitness - cost * size(tree)
            objectives.append(objective)
            if self.champion is None or objective > self.champion[1]:
                self.champion = (to_text(tree), objective, res.fitness)
        self.total_evaluations += evals
        self.validation_evaluations += evals
        return objectives, evals, hits

    def _generation_record(self, best_tree: Node) -> GenerationRecord:
        def ranked(inds: list[Any]) -> list[dict[str, Any]]:
            return [
                {
                    "rank": i + 1,
                    "fitness": self._task_of(ind),
                    "objective": float("nan") if self.multi else ind.fitness.values[0],
                    "size": len(ind),
                    "tree": to_text(to_tree(ind)),
                }
                for i, ind in enumerate(inds)
            ]

        return GenerationRecord(
            log=list(self.logbook),
            log_fields=list(self.logbook.header),
            best_tree=best_tree,
            vocabulary=self.vocabulary,
            hall_of_fame=ranked(list(self.hof)),
            pareto=ranked(list(self.pareto)) if self.pareto is not None else None,
        )

    # -- checkpoint -------------------------------------------------------------------------

    def _state(self) -> dict[str, Any]:
        def pack(inds: list[Any]) -> list[tuple[str, tuple[float, ...], float, float | None]]:
            # NSGA-II's tournament reads the crowding distance the last selection assigned
            return [
                (
                    to_text(to_tree(i)),
                    tuple(i.fitness.values),
                    i.task_fitness,
                    getattr(i.fitness, "crowding_dist", None),
                    tuple(getattr(i, "cases", ())),
                )
                for i in inds
            ]

        return {
            "generation": self.generation,
            "population": pack(self.population),
            "hall_of_fame": pack(list(self.hof)),
            "pareto": pack(list(self.pareto)) if self.pareto is not None else None,
            "logbook": list(self.logbook),
            "cache": self._cache_text(),
            "cache_counts": (self.cache.hits, self.cache.misses),
            "total_evaluations": self.total_evaluations,
            "wall_seconds": self.wall_seconds,
            "seed_trees": [to_text(t) for t in self.seed_trees],
            "champion": self.champion,
            "polish_climb": self.polish_climb,
            "validation_evaluations": self.validation_evaluations,
            "python_random": self.rng.getstate(),
            "config_sha256": config_digest(self.cfg),
        }

    def _cache_text(self) -> JsonText:
        """The checkpoint text of the cache: the entries' texts are kept, so that only the
        entries new since the last checkpoint are encoded (the cache only grows, in order)."""
        of, texts = self._cache_texts
        entries = self.cache.entries
        if of is not self.cache or len(texts) > len(entries):  # another cache: start again
            texts = []
            self._cache_texts = (self.cache, texts)
        for (text, seeds), res in islice(entries.items(), len(texts), None):
            texts.append(json_text([text, list(seeds), result_to_plain(res)]))
        return json_list(texts)

    def _restore(self, state: dict[str, Any]) -> None:
        def unpack(items: list[tuple[Any, ...]]) -> list[Any]:
            out = []
            for text, values, task, *rest in items:
                ind = self.var.genome(parse(text))
                ind.fitness.values = values
                ind.task_fitness = task
                if rest and rest[0] is not None:
                    ind.fitness.crowding_dist = rest[0]
                ind.cases = tuple(rest[1]) if len(rest) > 1 else ()
                out.append(ind)
            return out

        generation = state["generation"]
        if isinstance(generation, bool) or not isinstance(generation, int) or generation < 0:
            raise ValueError(f"generation {generation!r}: expected an integer >= 0")
        if not state["population"]:
            raise ValueError("the population is empty")
        for key in ("total_evaluations", "wall_seconds"):
            v = state[key]
            if isinstance(v, bool) or not isinstance(v, (int, float)):
                raise ValueError(f"{key} {v!r}: expected a number")
        self.generation = generation
        self.population = unpack(state["population"])
        self.hof.items = unpack(state["hall_of_fame"])
        self.hof.keys = [i.fitness for i in reversed(self.hof.items)]
        if self.pareto is not None and state["pareto"] is not None:
            self.pareto.items = unpack(state["pareto"])
            self.pareto.keys = [i.fitness for i in reversed(self.pareto.items)]
        self.logbook = tools.Logbook()
        self.logbook.header = self._log_fields()
        for row in state["logbook"]:
            self.logbook.record(**row)
        self.cache = FitnessCache(
            {(str(t), tuple(int(x) for x in s)): result_from_plain(r) for t, s, r in state["cache"]}
        )
        self.cache.hits, self.cache.misses = state["cache_counts"]
        self.total_evaluations = state["total_evaluations"]
        self.wall_seconds = state["wall_seconds"]
        # checkpoints written before seed_trees existed hold the single planned tree as "plan"
        seeds = state.get("seed_trees", [state["plan"]] if state.get("plan") else [])
        self.seed_trees = [parse(t) for t in seeds]
        champion = state.get("champion")
        self.champion = tuple(champion) if champion is not None else None
        self.validation_evaluations = state.get("validation_evaluations", 0)
        self.polish_climb = state.get("polish_climb")
        version, internal, gauss = state["python_random"]
        self.rng.setstate((version, tuple(internal), gauss))


def _same_tree(a: Any, b: Any) -> bool:
    return len(a) == len(b) and to_text(to_tree(a)) == to_text(to_tree(b))
