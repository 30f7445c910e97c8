"""learner.kind = "greedy": the decision-list neighbourhood and the engine's greedy steps."""

from dataclasses import replace

import pytest
from evobt.bt import Fallback, Inverter, Leaf, Sequence, Vocabulary, parse, to_text
from evobt.evo import runfolder
from evobt.evo.checkpoint import load_checkpoint
from evobt.evo.config import ConfigError
from evobt.evo.engine import Evolution
from evobt.evo.genome import make_pset, to_tree
from evobt.evo.greedy import join, neighbours, rule_parts, split
from evobt.evo.operators import is_valid
from hypothesis import given, settings
from hypothesis import strategies as st

from .helpers import log_without_time, run_toy, spy_evaluations, toy_config

VOCAB = Vocabulary(["c1", "c2", "c3"], ["a1", "a2"])


def texts(trees):
    return [to_text(t) for t in trees]


def test_the_neighbours_of_an_action_are_every_one_rule_list_and_the_other_actions():
    got = texts(neighbours(Leaf("a1"), VOCAB, max_rules=3, max_conditions=3))
    rules = [
        to_text(Fallback((Sequence((lit, Leaf(a))), Leaf("a1"))))
        for c in VOCAB.conditions
        for lit in (Leaf(c), Inverter(Leaf(c)))
        for a in VOCAB.actions
    ]
    assert got == [*rules, "a2"]


def test_a_rule_gains_or_loses_a_literal_changes_its_action_or_goes():
    tree = parse("(? (-> c1 (not c2) a1) a2)")
    got = set(texts(neighbours(tree, VOCAB, max_rules=1, max_conditions=3)))
    assert "(? (-> c1 (not c2) c3 a1) a2)" in got  # one more literal
    assert "(? (-> c1 (not c2) (not c3) a1) a2)" in got
    assert "(? (-> (not c2) a1) a2)" in got and "(? (-> c1 a1) a2)" in got  # one dropped
    assert "(? (-> c1 (not c2) a2) a2)" in got  # another action
    assert "a2" in got  # the rule removed
    assert "(? (-> c1 (not c2) a1) a1)" in got  # another default
    assert not any(t.startswith("(? (-> c3") for t in got)  # max_rules = 1: no new rule
    assert to_text(tree) not in got


def test_the_limits_and_the_inverter_switch_bound_the_neighbourhood():
    tree = parse("(? (-> c1 c2 a1) a2)")
    got = texts(neighbours(tree, VOCAB, max_rules=3, max_conditions=2, inverter=False))
    assert not any("not" in t for t in got)
    assert not any("(-> c1 c2 c3" in t for t in got)  # two literals already
    assert "(? (-> c3 a1) (-> c1 c2 a1) a2)" in got  # a new rule in front


def test_nested_fallbacks_read_as_one_decision_list_as_genomes_nest_them():
    rules = tuple(Sequence((Leaf(c), Leaf("a1"))) for c in ("c1", "c2", "c3")) * 2
    tree = join(rules, Leaf("a2"))
    from deap import creator
    from evobt.evo.genome import from_tree

    nested = to_tree(from_tree(tree, make_pset(VOCAB), creator.EvobtIndividual))
    assert nested != tree  # the genome nests a Fallback of seven children
    assert split(nested) == (rules, Leaf("a2"))


def test_refine_splits_a_rule_or_the_default_into_a_guarded_action_and_another_behind_it():
    tree = parse("(? (-> c1 a1) a2)")
    plain = set(texts(neighbours(tree, VOCAB, max_rules=3, max_conditions=3)))
    got = set(texts(neighbours(tree, VOCAB, max_rules=3, max_conditions=3, refine=True)))
    assert plain < got
    new = got - plain
    assert "(? (-> c1 c2 a1) (-> c1 a2) a2)" in new  # a1 only when c2, else a2
    assert "(? (-> c1 (not c3) a1) (-> c1 a2) a2)" in new
    assert "(? (-> c1 a1) (-> c2 a2) a1)" in new  # the default a2 only when c2, else a1
    assert all(len(split(parse(t))[0]) == 2 for t in new)
    assert "(? (-> c1 c1 a1) (-> c1 a2) a2)" not in new  # a literal the rule has
    # no room for one more rule, or for one more literal: no splits
    assert set(texts(neighbours(tree, VOCAB, max_rules=1, max_conditions=3, refine=True))) == (
        set(texts(neighbours(tree, VOCAB, max_rules=1, max_conditions=3)))
    )
    narrow = set(texts(neighbours(tree, VOCAB, max_rules=3, max_conditions=1, refine=True)))
    assert "(? (-> c1 c2 a1) (-> c1 a2) a2)" not in narrow
    assert "(? (-> c1 a1) (-> c2 a2) a1)" in narrow


def test_refine_leaves_a_default_that_is_not_an_action_alone():
    tree = parse("(? (-> c1 a1) (-> c2 a2))")  # a random tree: the default is a Sequence
    plain = set(texts(neighbours(tree, VOCAB, max_rules=3, max_conditions=3)))
    got = set(texts(neighbours(tree, VOCAB, max_rules=3, max_conditions=3, refine=True)))
    assert "(? (-> c1 a1) (-> c2 c3 a2) a1)" not in got
    assert all(t.endswith("(-> c2 a2))") for t in got - plain)  # only the rule was split


def test_a_rule_of_another_shape_is_kept_and_only_ever_removed():
    tree = parse("(? (-> (? c1 c2) a1) a2)")
    assert rule_parts(split(tree)[0][0], VOCAB) is None
    got = texts(neighbours(tree, VOCAB, max_rules=1, max_conditions=3))
    assert all("(? c1 c2)" in t for t in got if t not in ("a1", "a2"))
    assert "a2" in got


literal = st.builds(
    lambda c, neg: Inverter(Leaf(c)) if neg else Leaf(c),
    st.sampled_from(VOCAB.conditions),
    st.booleans(),
)
rule = st.builds(
    lambda lits, a: Sequence((*lits, Leaf(a))) if lits else Leaf(a),
    st.lists(literal, max_size=3, unique_by=lambda n: to_text(n).replace("(not ", "")),
    st.sampled_from(VOCAB.actions),
)
decision_list = st.builds(
    lambda rules, d: join(tuple(rules), Leaf(d)),
    st.lists(rule, max_size=4),
    st.sampled_from(VOCAB.actions),
)


@settings(max_examples=60, deadline=None)
@given(decision_list, st.booleans(), st.booleans())
def test_every_neighbour_is_a_valid_tree_one_edit_away_and_listed_once(tree, refine, reorder):
    got = neighbours(tree, VOCAB, max_rules=4, max_conditions=3, refine=refine, reorder=reorder)
    assert len(set(texts(got))) == len(got)
    assert to_text(tree) not in texts(got)
    rules, _default = split(tree)
    for t in got:
        assert is_valid(t, VOCAB)
        assert abs(len(split(t)[0]) - len(rules)) <= 1


def test_reorder_moves_each_rule_to_every_other_place_and_adds_only_those_at_the_end():
    tree = parse("(? (-> c1 a1) (-> c2 a2) (-> (not c3) a1) a2)")
    plain = texts(neighbours(tree, VOCAB, max_rules=3, max_conditions=3))
    moved = texts(neighbours(tree, VOCAB, max_rules=3, max_conditions=3, reorder=True))
    assert moved[: len(plain)] == plain  # the other edits first, in their order
    a, b, c = "(-> c1 a1)", "(-> c2 a2)", "(-> (not c3) a1)"
    orders = [(b, a, c), (b, c, a), (a, c, b), (c, a, b)]  # 3! - 1 orders but (c, b, a)
    assert moved[len(plain) :] == [f"(? {x} {y} {z} a2)" for x, y, z in orders]
    assert not set(moved[len(plain) :]) & set(plain)
    one = parse("(? (-> c1 a1) a2)")  # one rule: nowhere to move it
    assert texts(neighbours(one, VOCAB, max_rules=3, max_conditions=3, reorder=True)) == texts(
        neighbours(one, VOCAB, max_rules=3, max_conditions=3)
    )


def test_swap_replaces_each_literal_of_a_rule_by_every_other_and_adds_only_those_at_the_end():
    tree = parse("(? (-> c1 (not c2) a1) (-> c3 a2) a2)")
    plain = texts(neighbours(tree, VOCAB, max_rules=2, max_conditions=3))
    swapped = texts(neighbours(tree, VOCAB, max_rules=2, max_conditions=3, swap=True))
    assert swapped[: len(plain)] == plain  # the other edits first, in their order
    assert swapped[len(plain) :] == [
        "(? (-> (not c1) (not c2) a1) (-> c3 a2) a2)",  # c1: its negation, or c3 either way
        "(? (-> c3 (not c2) a1) (-> c3 a2) a2)",
        "(? (-> (not c3) (not c2) a1) (-> c3 a2) a2)",
        "(? (-> c1 c2 a1) (-> c3 a2) a2)",  # (not c2): c2, or c3 either way
        "(? (-> c1 c3 a1) (-> c3 a2) a2)",
        "(? (-> c1 (not c3) a1) (-> c3 a2) a2)",
        "(? (-> c1 (not c2) a1) (-> c1 a2) a2)",  # c3: every other literal
        "(? (-> c1 (not c2) a1) (-> (not c1) a2) a2)",
        "(? (-> c1 (not c2) a1) (-> c2 a2) a2)",
        "(? (-> c1 (not c2) a1) (-> (not c2) a2) a2)",
        "(? (-> c1 (not c2) a1) (-> (not c3) a2) a2)",
    ]
    bare = parse("(? a1 a2)")  # a rule without literals has none to swap
    assert texts(neighbours(bare, VOCAB, max_rules=2, max_conditions=3, swap=True)) == texts(
        neighbours(bare, VOCAB, max_rules=2, max_conditions=3)
    )


@settings(max_examples=60, deadline=None)
@given(decision_list)
def test_a_swap_keeps_the_rules_their_actions_and_the_count_of_their_literals(tree):
    plain = set(texts(neighbours(tree, VOCAB, max_rules=4, max_conditions=3)))
    got = neighbours(tree, VOCAB, max_rules=4, max_conditions=3, swap=True)
    assert len(set(texts(got))) == len(got)
    rules, default = split(tree)
    for t in got:
        if to_text(t) in plain:
            continue
        new_rules, new_default = split(t)
        assert new_default == default and len(new_rules) == len(rules)
        changed = [
            (rule_parts(a, VOCAB), rule_parts(b, VOCAB))
            for a, b in zip(rules, new_rules, strict=True)
            if a != b
        ]
        assert len(changed) == 1
        (old_lits, old_action), (new_lits, new_action) = changed[0]
        assert new_action == old_action and len(new_lits) == len(old_lits)
        (j,) = [k for k, (a, b) in enumerate(zip(old_lits, new_lits, strict=True)) if a != b]
        # the new literal tests a condition no other literal of the rule tests
        assert new_lits[j][0] not in {c for c, _neg in new_lits[:j] + new_lits[j + 1 :]}


def test_swap_scouts_offers_the_swaps_in_the_scouting_climbs_only_and_all_in_every_climb():
    def swaps_by_climb(swap):
        """(climb, the step's candidates that only a swap makes) for each step of 6."""
        evo = Evolution(toy_config(**scouting(learner__swap=swap)), None, progress=False)
        lc = evo.conf.learner
        limits = {
            "max_rules": lc.max_rules,
            "max_conditions": lc.max_conditions,
            "last_rule": lc.last_rule,
            "inverter": evo.var.inverter,
        }
        seen = []
        candidates = evo._greedy_candidates

        def spy(beam):
            got, parents = candidates(beam)
            plain, swapped = set(), set()
            for p in beam:
                plain |= set(texts(neighbours(to_tree(p), evo.vocabulary, **limits)))
                swapped |= set(texts(neighbours(to_tree(p), evo.vocabulary, **limits, swap=True)))
            fresh = {to_text(to_tree(i)) for i in got} - plain
            assert fresh <= swapped
            seen.append((evo._climb(), fresh))
            return got, parents

        evo._greedy_candidates = spy
        evo.run(6)
        return seen

    scouts = swaps_by_climb("scouts")
    assert any(fresh for c, fresh in scouts if c < 2)  # 2 scouts
    assert not any(fresh for c, fresh in scouts if c >= 2)
    assert any(fresh for c, fresh in swaps_by_climb("all") if c >= 2)
    assert not any(fresh for _c, fresh in swaps_by_climb("off"))


def test_with_reorder_a_greedy_step_tries_its_beam_trees_with_a_rule_moved():
    tree_text = "(? (-> {c0} {a0}) (-> {c1} {a1}) {a0})"
    moved_text = "(? (-> {c1} {a1}) (-> {c0} {a0}) {a0})"

    def candidates(reorder):
        over = greedy(population__size=4, seed=1, learner__reorder=reorder)
        evo = Evolution(toy_config(**over), None, progress=False)
        c, a = evo.vocabulary.conditions, evo.vocabulary.actions
        names = {"c0": c[0], "c1": c[1], "a0": a[0], "a1": a[1]}
        beam = [evo.cls(evo.var.genome(parse(tree_text.format(**names))))]
        got, _parents = evo._greedy_candidates(beam)
        return {to_text(to_tree(i)) for i in got}, moved_text.format(**names)

    got, moved = candidates(True)
    assert moved in got
    got, moved = candidates(False)
    assert moved not in got


# -- the engine -----------------------------------------------------------------------------


def greedy(**over):
    return {"learner__kind": "greedy", "learner__beam": 2, **over}


def test_a_greedy_run_never_loses_its_best_and_its_beam_holds_distinct_behaviours(tmp_path):
    cfg = toy_config(**greedy(evaluation__seed_policy="by_seed"), population__size=4, seed=1)
    evo = Evolution(cfg, None, progress=False)
    evo.run(0)
    best = [evo.best().fitness.values[0]]
    for g in (1, 2, 3):
        ranked = sorted(evo.population, key=lambda i: -i.fitness.values[0])
        k = min(2, len({tuple(i.cases) for i in ranked}))
        evo.run(g)
        beam = evo.population[:k]  # the next population: the beam, then the neighbours
        assert to_text(to_tree(beam[0])) == to_text(to_tree(ranked[0]))
        assert len({tuple(i.cases) for i in beam}) == k  # not one behaviour written twice
        best.append(evo.best().fitness.values[0])
    assert best == sorted(best)
    assert best[-1] > best[0]


def test_greedy_runs_are_the_same_on_every_backend_and_resume_like_left_alone(tmp_path):
    over = greedy(evaluation__seed_policy="by_seed", population__size=4, seed=1)
    serial = run_toy(tmp_path, "serial", **over)
    process = run_toy(
        tmp_path, "process", **over, evaluation__backend="process", evaluation__workers=2
    )
    assert log_without_time(serial) == log_without_time(process)
    part = run_toy(tmp_path, "part", generations=1, **over)
    assert load_checkpoint(part)["generation"] == 1
    Evolution.resume(part, progress=False).run()
    assert log_without_time(part) == log_without_time(serial)
    assert (part / "best.bt").read_text() == (serial / "best.bt").read_text()


def test_screening_scores_every_neighbour_on_a_few_episodes_and_the_best_on_all(tmp_path):
    cfg = toy_config(
        **greedy(learner__screen_episodes=1, learner__screen_keep=5),
        evaluation__train_episodes=3,
    )
    evo = Evolution(cfg, None, progress=False)
    evo.run(0)
    n_neigh = len(
        {
            to_text(t)
            for i in sorted(evo.population, key=lambda i: -i.fitness.values[0])[:2]
            for t in neighbours(to_tree(i), evo.vocabulary, max_rules=6, max_conditions=3)
        }
    )
    evo.run(1)
    assert len(evo.population) == 2 + 5
    row = evo.logbook[-1]
    # every neighbour once on one episode, the five kept on three (none repeat a cached one)
    assert row["episodes"] == pytest.approx(n_neigh * 1 + 5 * 3, abs=2 * 3)


def failure_screening_run(screen="failures", keep=5, parsimony=0.01, n=2):
    """A greedy toy run after generation 0 whose two beam trees say they scored unevenly on
    the five training levels (the toy world scores a tree alike on every level)."""
    cfg = toy_config(
        **greedy(learner__screen_episodes=n, learner__screen_keep=keep, learner__screen=screen),
        selection__parsimony=parsimony,
        evaluation__train_episodes=5,
        evaluation__seed_policy="by_seed",
        seed=2,
    )
    evo = Evolution(cfg, None, progress=False)
    evo.run(0)
    beam = evo._beam(2)
    assert len(beam) == 2
    # worst levels: 3 and 1 for the first tree, 0 and 2 (tied with 4, which comes later) for
    # the second; the first tree's are far better than the second's
    beam[0].cases = (30.0, 25.0, 40.0, 20.0, 35.0)
    beam[1].cases = (-1.0, 2.0, 0.0, 9.0, 0.0)
    evo._beam = lambda width: beam
    return evo, beam


@pytest.mark.parametrize("screen", ["first", "failures", "contrast"])
def test_failure_screening_scores_each_beam_trees_neighbours_where_it_did_worst(
    monkeypatch, screen
):
    evo, beam = failure_screening_run(screen)
    seeds = evo.train_seeds(1)
    calls = []
    spy_evaluations(
        monkeypatch,
        lambda trees, ep_seeds, e: calls.append(([to_text(t) for t in trees], ep_seeds, e)),
    )
    evo.run(1)
    row, train = evo.logbook[-1], [c for c in calls if set(c[1]) <= set(seeds)]
    assert row["evaluations"] == sum(e for *_, e in train)  # every group's screening counted
    assert row["episodes"] == sum(e * len(s) for _, s, e in train)
    screens = [c[:2] for c in calls if len(c[1]) == 2 and set(c[1]) <= set(seeds)]
    if screen == "first":
        assert [s for _, s in screens] == [seeds[:2]]
        return
    first, second = (
        {to_text(t) for t in neighbours(to_tree(p), evo.vocabulary, max_rules=6, max_conditions=3)}
        for p in beam
    )
    # "contrast": each tree's worst level, then the first of the others
    where = {"failures": [[1, 3], [0, 2]], "contrast": [[0, 3], [0, 1]]}[screen]
    assert [s for _, s in screens] == [[seeds[e] for e in w] for w in where]
    assert set(screens[0][0]) <= first and set(screens[1][0]) <= second - first


def test_a_contrast_screen_of_odd_size_takes_the_fewer_from_the_worst(monkeypatch):
    evo, beam = failure_screening_run("contrast", n=3)
    beam[0].cases = (40.0, 35.0, 30.0, 25.0, 20.0)  # worst last: 4, then 3
    seeds = evo.train_seeds(1)
    screens = []

    def spy(trees, ep_seeds, _evals):
        if len(ep_seeds) == 3:
            screens.append([seeds.index(s) for s in ep_seeds])

    spy_evaluations(monkeypatch, spy)
    evo.run(1)
    # 3 // 2 = 1 worst level and the first 2 others: the first tree's 4, 0 and 1; the
    # second's 0 (its worst), 1 and 2
    assert screens == [[0, 1, 4], [0, 1, 2]]


@pytest.mark.parametrize(
    ("screen", "worst"),
    [("failures", {0: [1, 3], 1: [0, 2]}), ("contrast", {0: [0, 3], 1: [0, 1]})],
)
def test_failure_screening_keeps_the_neighbours_that_gain_most_where_their_tree_failed(
    screen, worst
):
    from evobt.evo.backends import SerialBackend
    from evobt.evo.evaluation import evaluate_trees

    evo, beam = failure_screening_run(screen, keep=4, parsimony=4.0)
    assert len(beam[0]) != len(beam[1])  # each tree's size counts in its gain
    evo.backend = SerialBackend()  # run() closed its own
    seeds = evo.train_seeds(1)
    candidates, parents = evo._greedy_candidates(beam)
    cost = evo.conf.selection.parsimony
    gain = []
    for c, k in zip(candidates, parents, strict=True):
        (r,), _, _ = evaluate_trees(
            [to_tree(c)], [seeds[e] for e in worst[k]], evo.env_spec, evo.backend, evo.cache
        )
        before = sum(beam[k].cases[e] for e in worst[k]) / 2 - cost * len(beam[k])
        gain.append(r.fitness - cost * len(c) - before)
    score, *_ = evo._screen_scores(candidates, parents, beam, seeds, 1)
    assert score == pytest.approx(gain, abs=1e-9)
    kept, *_ = evo._screen(candidates, parents, beam, seeds, 1)
    top = sorted(range(len(candidates)), key=lambda i: -gain[i])[:4]
    assert [to_text(to_tree(c)) for c in kept] == [
        to_text(to_tree(candidates[i])) for i in sorted(top)
    ]
    if screen == "failures":
        assert {parents[i] for i in top} == {1}  # the gain, not the score: the worse tree's


def test_by_seed_gives_each_run_seed_its_own_fixed_training_levels():
    a = Evolution(toy_config(evaluation__seed_policy="by_seed"), None, progress=False)
    b = Evolution(toy_config(evaluation__seed_policy="by_seed", seed=4), None, progress=False)
    assert a.train_seeds(0) == a.train_seeds(5)
    assert set(a.train_seeds(0)).isdisjoint(b.train_seeds(0))


@pytest.mark.parametrize(
    ("over", "message"),
    [
        ({"learner__kind": "greedy2"}, r"learner.kind.*'gp' .*or 'greedy'"),
        ({"learner__beam": 0}, r"learner.beam.*from 1 to 1000"),
        (
            {"learner__kind": "greedy", "learner__screen_episodes": 2},
            r"learner.screen_episodes = 2 must be smaller than evaluation.train_episodes = 2",
        ),
        (
            {
                "learner__kind": "greedy",
                "learner__screen": "failures",
                "learner__screen_episodes": 1,
                "evaluation__seed_policy": "rotate",
            },
            r"learner.screen = 'failures' needs evaluation.seed_policy = 'fixed' or 'by_seed'",
        ),
        ({"learner__screen": "worst"}, r"learner.screen.*'first', 'failures' or 'contrast'"),
        (
            {"learner__kind": "greedy", "selection__mode": "nsga2"},
            r"learner.kind = 'greedy' works with selection.mode = 'single' only",
        ),
        ({"evaluation__seed_policy": "per_run"}, r"'fixed', 'rotate' or 'by_seed'"),
    ],
)
def test_bad_learner_options_name_the_key_and_what_would_be_right(over, message):
    with pytest.raises(ConfigError, match=message):
        toy_config(**over)


def test_a_run_started_before_the_learner_table_existed_still_resumes(tmp_path):
    import tomllib

    from evobt.evo.checkpoint import config_digest, save_checkpoint
    from evobt.evo.config import to_toml

    whole = run_toy(tmp_path, "whole", generations=3)
    part = run_toy(tmp_path, "part", generations=1)
    older = tomllib.loads((part / "config.toml").read_text())
    del older["learner"]  # what an older evobt wrote, and digested
    del older["variation"]["mutation_weights"]["refine"]  # added later still
    (part / "config.toml").write_text(to_toml(older))
    state = load_checkpoint(part)
    state["config_sha256"] = config_digest(older)
    save_checkpoint(part, state)
    Evolution.resume(part, progress=False).run(3)
    assert log_without_time(part) == log_without_time(whole)
    assert runfolder.read_log(part)[-1]["generation"] == 3


#: the [learner] keys added after the table, in the order they came (each evobt before one
#: of them wrote none of it and those after)
LATER_LEARNER_KEYS = [
    ("learner", "refine"),
    ("learner", "restart_levels"),
    ("learner", "screen"),
    ("learner", "restart_from"),
    ("learner", "patience_on"),
    ("learner", "reorder"),
    ("learner", "beam_on"),
    ("learner", "scouts"),
    ("learner", "scout_steps"),
    ("learner", "refine_scope"),
    ("learner", "climb_episodes"),
    ("learner", "polish_steps"),
    ("learner", "polish_episodes"),
    ("learner", "polish_screen"),
    ("learner", "polish_screen_episodes"),
    ("learner", "scout_beam"),
    ("learner", "swap"),
]


@pytest.mark.parametrize(
    "missing", [LATER_LEARNER_KEYS[k:] for k in range(len(LATER_LEARNER_KEYS))]
)
@pytest.mark.parametrize("kind", ["gp", "greedy"])
def test_a_run_started_before_refine_restart_levels_and_screen_existed_still_resumes(
    tmp_path, kind, missing
):
    import tomllib

    from evobt.evo.checkpoint import config_digest, save_checkpoint
    from evobt.evo.config import to_toml

    over = {} if kind == "gp" else greedy()
    whole = run_toy(tmp_path, "whole", generations=3, **over)
    part = run_toy(tmp_path, "part", generations=1, **over)
    older = tomllib.loads((part / "config.toml").read_text())
    for table, key in missing:
        del older[table][key]
    if ("learner", "refine") in missing:  # they came together
        del older["variation"]["mutation_weights"]["refine"]
    (part / "config.toml").write_text(to_toml(older))
    state = load_checkpoint(part)
    state["config_sha256"] = config_digest(older)
    save_checkpoint(part, state)
    Evolution.resume(part, progress=False).run(3)
    assert log_without_time(part) == log_without_time(whole)


def test_a_stuck_greedy_run_restarts_from_a_new_population_and_keeps_its_champion():
    over = greedy(population__size=4, seed=2, evaluation__validation_episodes=2)
    still = Evolution(toy_config(**over), None, progress=False)
    still.run(3)
    assert still.logbook[-1]["evaluations"] == 0  # stuck: the last step scored nothing new
    evo = Evolution(toy_config(**over, learner__restarts=True), None, progress=False)
    evo.run(3)
    assert all(row["evaluations"] > 0 for row in evo.logbook)
    first = {to_text(to_tree(i)) for i in evo.initial_population()}
    assert {to_text(to_tree(i)) for i in evo.population} != first
    assert evo.champion[1] >= still.champion[1]


def test_init_actions_starts_from_each_action_alone_then_random_decision_lists():
    evo = Evolution(toy_config(**greedy(population__init="actions")), None, progress=False)
    actions = list(evo.vocabulary.actions)
    first = [to_text(to_tree(i)) for i in evo.initial_population()]
    assert first[: len(actions)] == actions
    assert len(first) == 16
    for t in first[len(actions) :]:
        assert rule_parts(split(parse(t))[0][0], evo.vocabulary) is not None  # a decision list


def test_a_restart_after_init_actions_climbs_from_random_lists_not_the_actions_again():
    over = greedy(population__size=4, population__init="actions", seed=2, learner__patience=1)
    evo = Evolution(toy_config(**over, learner__restarts=True), None, progress=False)
    evo.run(6)
    assert evo.logbook[-1]["climb"] >= 1
    restart = evo._breed_first(restart=True)
    actions = set(evo.vocabulary.actions)
    assert not any(to_text(to_tree(i)) in actions for i in restart)


def restart_levels(**over):
    """A greedy run whose climbs restart often (patience 1), each on levels of its own."""
    return greedy(
        **{
            "seed": 2,
            "learner__restarts": True,
            "learner__patience": 1,
            "learner__restart_levels": True,
            "evaluation__seed_policy": "by_seed",
            **over,
        }
    )


def test_with_restart_levels_each_climb_trains_on_a_block_of_levels_of_its_own(tmp_path):
    over = restart_levels(population__size=4, population__init="actions")
    evo = Evolution(toy_config(**over), None, progress=False)
    evo.run(6)
    climbs = sorted({r["climb"] for r in evo.logbook})
    assert len(climbs) >= 2
    blocks = [tuple(evo.train_seeds(6, c)) for c in climbs]
    assert len(set(blocks)) == len(blocks)  # new levels for every climb
    assert all(set(a).isdisjoint(b) for a, b in zip(blocks, blocks[1:], strict=False))
    assert evo.train_seeds(6) == list(blocks[-1])  # the climb under way, from the log
    actions = [to_text(to_tree(i)) for i in evo._breed_first(restart=True)][:4]
    assert actions == list(evo.vocabulary.actions)[:4]  # new levels: the actions climb again
    plain = Evolution(toy_config(**{**over, "learner__restart_levels": False}), None)
    assert plain.train_seeds(6, 1) == plain.train_seeds(6, 0)
    # the run resumes like left alone, levels and all
    whole = run_toy(tmp_path, "whole", generations=6, **over)
    part = run_toy(tmp_path, "part", generations=2, **over)
    Evolution.resume(part, progress=False).run(6)
    assert log_without_time(part) == log_without_time(whole)


def test_a_restart_population_is_scored_on_the_new_climbs_levels():
    from evobt.evo.backends import SerialBackend
    from evobt.evo.evaluation import FitnessCache, evaluate_trees

    over = restart_levels(  # the plan and its mutants: trees whose scores differ by level
        population__size=12, population__init="seeded", population__seeded_share=0.5
    )
    evo = Evolution(toy_config(**over), None, progress=False)
    for g in range(1, 9):
        evo.run(g)
        if evo.logbook[-1]["climb"] != evo.logbook[-2]["climb"]:
            break  # this step ended with a restart: the population is the new climb's
    else:
        pytest.fail("no restart in 8 steps")
    trees = [to_tree(i) for i in evo.population]

    def cases_on(seeds):
        results, _, _ = evaluate_trees(trees, seeds, evo.env_spec, SerialBackend(), FitnessCache())
        return [r.per_episode for r in results]

    new = cases_on(evo.train_seeds(g))  # the new climb's levels, the climb read from the log
    assert new != cases_on(evo.train_seeds(g, evo.logbook[-2]["climb"]))  # levels that differ
    assert [tuple(i.cases) for i in evo.population] == new


def test_failure_screening_across_new_climbs_resumes_like_left_alone(tmp_path):
    over = restart_levels(
        population__size=12,
        population__init="seeded",
        population__seeded_share=0.5,
        learner__screen="failures",
        learner__screen_episodes=1,
        learner__screen_keep=5,
        evaluation__train_episodes=3,
    )
    whole = run_toy(tmp_path, "whole", generations=6, **over)
    assert len({r["climb"] for r in log_without_time(whole)}) >= 2
    part = run_toy(tmp_path, "part", generations=2, **over)
    Evolution.resume(part, progress=False).run(6)
    assert log_without_time(part) == log_without_time(whole)


def assert_resumes_like_left_alone(tmp_path, over, climbs=2):
    """A run of ``over`` stopped after 2 of 6 steps and resumed equals it left alone (its
    log and best tree), across at least ``climbs`` climbs."""
    whole = run_toy(tmp_path, "whole", generations=6, **over)
    assert len({r["climb"] for r in log_without_time(whole)}) >= climbs
    part = run_toy(tmp_path, "part", generations=2, **over)
    Evolution.resume(part, progress=False).run(6)
    assert log_without_time(part) == log_without_time(whole)
    assert (part / "best.bt").read_text() == (whole / "best.bt").read_text()


def champion_restarts(**over):
    """restart_levels with restart_from = "champion", climbs from the plan and its mutants."""
    over = {"evaluation__validation_episodes": 2, **over}
    return restart_levels(
        population__size=12,
        population__init="seeded",
        population__seeded_share=0.5,
        learner__restart_from="champion",
        **over,
    )


def test_restart_from_champion_climbs_on_from_the_champion_and_the_stuck_beam():
    evo = Evolution(toy_config(**champion_restarts()), None, progress=False)
    seen = {}
    start = evo._champion_start

    def spy(stuck):
        seen["stuck"] = [to_text(to_tree(i)) for i in evo._beam(len(stuck), stuck)]
        seen["champion"] = evo.champion[0]
        return start(stuck)

    evo._champion_start = spy
    for g in range(1, 9):
        evo.run(g)
        if evo.logbook[-1]["climb"] != evo.logbook[-2]["climb"]:
            break
    else:
        pytest.fail("no restart in 8 steps")
    first = [to_text(to_tree(i)) for i in evo.population]
    # the champion (chosen on validation levels just before), then the beam's other trees
    assert first[0] == seen["champion"]
    assert first[1:] == [t for t in seen["stuck"] if t != seen["champion"]][: len(first) - 1]
    assert len(first) == 1 + evo.conf.learner.beam
    # scored anew on the new climb's levels (not the stuck climb's scores carried over)
    from evobt.evo.backends import SerialBackend
    from evobt.evo.evaluation import FitnessCache, evaluate_trees

    trees = [to_tree(i) for i in evo.population]
    results, _, _ = evaluate_trees(
        trees, evo.train_seeds(g), evo.env_spec, SerialBackend(), FitnessCache()
    )
    assert [tuple(i.cases) for i in evo.population] == [r.per_episode for r in results]
    old, _, _ = evaluate_trees(
        trees,
        evo.train_seeds(g, evo.logbook[-2]["climb"]),
        evo.env_spec,
        SerialBackend(),
        FitnessCache(),
    )
    assert [r.per_episode for r in old] != [r.per_episode for r in results]
    assert not set(first[1:]) & {to_text(to_tree(i)) for i in evo._breed_first(restart=True)}


def test_restart_from_champion_resumes_like_left_alone(tmp_path):
    assert_resumes_like_left_alone(tmp_path, champion_restarts())


def test_restart_from_champion_starts_from_the_validation_champion_not_the_training_best():
    evo = Evolution(toy_config(**champion_restarts()), None, progress=False)
    evo.run(2)
    worst = to_text(to_tree(min(evo.population, key=lambda i: i.fitness.values[0])))
    assert worst != to_text(to_tree(evo.hof[0]))
    evo.champion = (worst, 0.0, 0.0)  # the champion is whatever did best on validation
    assert to_text(to_tree(evo._champion_start(evo.population)[0])) == worst
    plain = Evolution(
        toy_config(**champion_restarts(evaluation__validation_episodes=0)), None, progress=False
    )
    plain.run(2)
    first = plain._champion_start(plain.population)  # no validation: the hall of fame's best
    assert to_text(to_tree(first[0])) == to_text(to_tree(plain.hof[0]))


def test_restart_from_champion_needs_restart_levels():
    with pytest.raises(ConfigError, match="learner.restart_from = 'champion' needs"):
        toy_config(**greedy(learner__restart_from="champion"))
    with pytest.raises(ConfigError, match=r"learner.restart_from.*'init' or 'champion'"):
        toy_config(**greedy(learner__restart_from="best"))


@pytest.mark.parametrize(
    "over",
    [
        {"learner__restart_levels": True, "evaluation__seed_policy": "by_seed"},
        {"learner__restart_levels": True, "learner__restarts": True},
    ],
)
def test_restart_levels_need_restarts_and_by_seed_levels(over):
    with pytest.raises(ConfigError, match="learner.restart_levels = true needs"):
        toy_config(**greedy(**over))


def test_restarts_refuse_rotating_seeds():
    with pytest.raises(ConfigError, match="learner.restarts = true needs evaluation.seed_policy"):
        toy_config(**greedy(learner__restarts=True, evaluation__seed_policy="rotate"))


def test_a_climb_whose_best_stops_growing_for_patience_steps_restarts_and_is_logged():
    over = greedy(population__size=4, seed=1, learner__restarts=True, learner__patience=1)
    evo = Evolution(toy_config(**over), None, progress=False)
    evo.run(6)
    rows = list(evo.logbook)
    climbs = [r["climb"] for r in rows]
    assert climbs[0] == 0 and climbs[-1] >= 1
    assert all(b - a in (0, 1) for a, b in zip(climbs, climbs[1:], strict=False))
    for c in set(climbs):  # within a climb the best never gets worse
        best = [r["best_objective"] for r in rows if r["climb"] == c]
        assert best == sorted(best)


@pytest.mark.parametrize(("patience", "stuck"), [(1, True), (2, True), (3, False)])
def test_stuck_means_no_better_best_for_patience_steps(patience, stuck):
    evo = Evolution(
        toy_config(**greedy(learner__restarts=True, learner__patience=patience)),
        None,
        progress=False,
    )
    evo.run(0)
    evo.logbook.clear()
    for g, best in enumerate((1.0, 2.0, 2.0)):
        evo.logbook.record(generation=g, best_objective=best, climb=0)
    evo.population[0].fitness.values = (2.0,)
    for ind in evo.population[1:]:
        ind.fitness.values = (0.0,)
    assert evo._stuck(evo.population, evals=10) is stuck
    assert evo._stuck(evo.population, evals=0)  # nothing new scored: always stuck


def test_gp_logs_have_no_climb_column(tmp_path):
    d = run_toy(tmp_path, generations=1)
    assert "climb" not in (d / "log.csv").read_text().splitlines()[0]


def test_a_beam_tree_of_many_rules_is_never_tried_again_as_a_neighbour():
    from collections import Counter

    from evobt.evo.evaluation import cache_key_text
    from evobt.evo.greedy import make_rule

    over = greedy(population__size=4, variation__max_size=60, variation__max_depth=10)
    evo = Evolution(toy_config(**over), None, progress=False)
    evo.run(0)
    from evobt.evo.backends import make_backend

    evo.backend = make_backend("serial")
    c, a = evo.vocabulary.conditions, evo.vocabulary.actions
    rules = tuple(make_rule(((c[i], False),), a[i]) for i in range(4))
    b = join(rules, Leaf(a[1]))  # five children: the genome nests them
    a_tree = join((make_rule(((c[0], True),), a[2]), *rules), Leaf(a[1]))  # b and one rule
    pop = [evo.cls(evo.var.genome(t)) for t in (a_tree, b)]
    evo._evaluate(pop, 0)
    evo.population = pop
    pop[0].cases = (0.0, 0.0)  # two behaviours: both are in the beam
    evo._greedy_step()
    counts = Counter(cache_key_text(to_tree(i)) for i in evo.population)
    assert max(counts.values()) == 1


def test_without_validation_a_restarted_run_keeps_the_best_tree_of_all_climbs(tmp_path):
    over = greedy(population__size=4, seed=1, learner__restarts=True, learner__patience=1)
    d = run_toy(tmp_path, "r", generations=8, **over)
    rows = runfolder.read_log(d)
    assert rows[-1]["climb"] >= 1
    state = load_checkpoint(d)
    assert (d / "best.bt").read_text().strip() == to_text(parse(state["hall_of_fame"][0][0]))


def test_last_rule_also_inserts_each_new_rule_just_before_the_default():
    tree = parse("(? (-> c1 a1) a2)")
    plain = set(texts(neighbours(tree, VOCAB, max_rules=3, max_conditions=3)))
    both = set(texts(neighbours(tree, VOCAB, max_rules=3, max_conditions=3, last_rule=True)))
    assert "(? (-> c1 a1) (-> (not c3) a1) a2)" in both - plain
    assert "(? (-> (not c3) a1) (-> c1 a1) a2)" in plain & both
    # every literal and action once more, but (-> c1 a1) twice is one list at either end
    assert len(both - plain) == 3 * 2 * 2 - 1


def test_the_champion_sees_a_stuck_steps_trees_before_a_restart_replaces_them():
    over = greedy(
        population__size=4,
        seed=1,
        learner__restarts=True,
        learner__patience=1,
        evaluation__validation_episodes=2,
    )
    evo = Evolution(toy_config(**over), None, progress=False)
    calls = []
    champion, breed = evo._update_champion, evo._breed_first

    def spy_champion(population=None):
        calls.append("step" if population is not None else "record")
        return champion(population)

    def spy_breed(**kw):
        calls.append("breed")
        return breed(**kw)

    evo._update_champion, evo._breed_first = spy_champion, spy_breed
    evo.run(6)
    restarts = [i for i, c in enumerate(calls) if c == "breed" and i > 0]
    assert restarts  # the run restarted at least once
    assert all(calls[i - 1] == "step" for i in restarts)


# -- patience_on = "validation": a climb is stuck when the champion stops growing -------------


def validation_patience(**over):
    return champion_restarts(learner__patience_on="validation", **over)


@pytest.mark.parametrize(("patience", "stuck"), [(1, True), (2, True), (3, False)])
def test_with_patience_on_validation_a_climb_is_stuck_when_the_champion_stops_growing(
    patience, stuck
):
    evo = Evolution(
        toy_config(**validation_patience(learner__patience=patience)), None, progress=False
    )
    evo.run(0)
    cost = evo.conf.selection.parsimony
    evo.logbook.clear()
    # the training best grows every step; the champion's objective grew once, then not for
    # two steps (its fitness still grew, with its size: the objective is what counts)
    rows = ((1.0, 5.0, 4.0), (2.0, 6.0, 4.0), (3.0, 6.0, 9.0))
    for g, (train, champion, n) in enumerate(rows):
        evo.logbook.record(
            generation=g,
            best_objective=train,
            validation_best=champion + cost * n,
            champion_size=n,
            climb=0,
        )
    assert cost > 0
    evo.champion = ("a1", 6.0, 6.0 + cost * 4)
    for ind in evo.population:
        ind.fitness.values = (4.0,)
    assert evo._stuck(evo.population, evals=10) is stuck
    evo.champion = ("a1", 6.5, 6.5 + cost * 4)  # this step made a new champion
    assert not evo._stuck(evo.population, evals=10)
    assert evo._stuck(evo.population, evals=0)  # nothing new scored: always stuck
    # the same history read on training objectives: they grew, so not stuck
    evo.conf = replace(evo.conf, learner=replace(evo.conf.learner, patience_on="training"))
    evo.champion = ("a1", 6.0, 6.0 + cost * 4)
    assert not evo._stuck(evo.population, evals=10)


def test_with_patience_on_validation_each_step_scores_its_validation_candidates_once():
    evo = Evolution(toy_config(**validation_patience()), None, progress=False)
    calls = []
    champion = evo._update_champion

    def spy(population=None):
        calls.append(len(evo.logbook))  # the step under way: the rows logged before it
        return champion(population)

    evo._update_champion = spy
    evo.run(6)
    restarts = {
        r["generation"]
        for r, before in zip(list(evo.logbook)[1:], evo.logbook, strict=False)
        if r["climb"] != before["climb"]
    }
    assert restarts  # the run restarted at least once
    # the stuck test's call, and after a restart the new climb's population's, only
    assert calls.count(0) == 1  # the first population
    for g in range(1, 7):
        assert calls.count(g) == (2 if g in restarts else 1), (g, calls)


def test_with_patience_on_validation_the_run_resumes_like_left_alone(tmp_path):
    assert_resumes_like_left_alone(tmp_path, validation_patience())


@pytest.mark.parametrize(
    ("over", "message"),
    [
        ({"learner__restarts": True}, "learner.patience_on = 'validation' needs"),
        ({"evaluation__validation_episodes": 2}, "learner.patience_on = 'validation' needs"),
        ({"learner__patience_on": "held_out"}, r"learner.patience_on.*'training' or 'validation'"),
    ],
)
def test_bad_patience_on_names_the_key_and_what_it_needs(over, message):
    with pytest.raises(ConfigError, match=message):
        toy_config(**{**greedy(learner__patience_on="validation"), **over})
    toy_config(**validation_patience())  # restarts and validation levels: fine


# -- beam_on = "validation": the beam is chosen on the validation levels -----------------------


def validation_beam(**over):
    return champion_restarts(learner__beam_on="validation", **over)


def test_with_beam_on_validation_the_beam_is_the_best_on_validation_of_the_best_by_training():
    from evobt.bt import size
    from evobt.evo.backends import SerialBackend
    from evobt.evo.evaluation import FitnessCache, evaluate_trees

    over = validation_beam(learner__beam=2, evaluation__validation_candidates=4)
    evo = Evolution(toy_config(**over), None, progress=False)
    evo.run(2)
    evo.backend = SerialBackend()  # the run closed its own
    # training objectives that rank the population the other way round from validation
    cost = evo.conf.selection.parsimony
    trees = [to_tree(i) for i in evo.population]
    on_validation, _, _ = evaluate_trees(
        trees, evo.validation_seeds, evo.env_spec, SerialBackend(), FitnessCache()
    )
    for ind, tree, res in zip(evo.population, trees, on_validation, strict=True):
        ind.fitness.values = (-(res.fitness - cost * size(tree)),)
    pool = evo._beam(4)  # the 4 best behaviours by training objective
    results, _, _ = evaluate_trees(
        [to_tree(i) for i in pool],
        evo.validation_seeds,
        evo.env_spec,
        SerialBackend(),
        FitnessCache(),
    )
    score = {}
    for ind, res in zip(pool, results, strict=True):
        tree = to_tree(ind)
        score[to_text(tree)] = res.fitness - cost * size(tree)
    beam, _evals, _hits = evo._validation_beam(2)
    got = [to_text(to_tree(i)) for i in beam]
    assert set(got) <= set(score) and len(got) == 2
    assert [score[t] for t in got] == sorted((score[t] for t in got), reverse=True)
    assert min(score[t] for t in got) >= max(v for t, v in score.items() if t not in got)
    assert got != [to_text(to_tree(i)) for i in pool[:2]]  # not the best two by training
    assert evo.champion[1] >= max(score.values())  # the champion saw them too
    # the beam keeps the training scores the step's screening ranks against
    by_text = {to_text(to_tree(i)): i for i in pool}
    assert [tuple(i.cases) for i in beam] == [tuple(by_text[t].cases) for t in got]


def test_with_beam_on_validation_the_run_resumes_like_left_alone(tmp_path):
    assert_resumes_like_left_alone(tmp_path, validation_beam(), climbs=1)


def test_beam_on_validation_needs_validation_episodes():
    with pytest.raises(ConfigError, match="learner.beam_on = 'validation' needs"):
        toy_config(**greedy(learner__beam_on="validation"))
    with pytest.raises(ConfigError, match=r"learner.beam_on.*'training' or 'validation'"):
        toy_config(**greedy(learner__beam_on="test"))


@pytest.mark.parametrize(
    "over",
    [
        {},
        {"learner__patience_on": "validation"},
        {"learner__beam_on": "validation", "evaluation__validation_candidates": 4},
        {"learner__patience_on": "validation", "learner__beam_on": "validation"},
        {"learner__reorder": True, "learner__patience": 2},
        {"learner__scouts": 2, "learner__scout_steps": 2, "learner__patience": 3},
    ],
    ids=["default", "patience_on", "beam_on", "both", "reorder", "scouts"],
)
def test_every_evaluation_and_episode_of_a_greedy_run_is_logged_once(over):
    evo = Evolution(toy_config(**champion_restarts(**over)), None, progress=False)
    evo.run(6)
    rows = list(evo.logbook)
    assert len({r["climb"] for r in rows}) >= 2  # restart steps are in it
    assert sum(r["evaluations"] for r in rows) == evo.total_evaluations
    train = evo.total_evaluations - evo.validation_evaluations
    validation = evo.validation_evaluations * len(evo.validation_seeds)
    assert sum(r["episodes"] for r in rows) == train * len(evo.train_seeds(0)) + validation


# -- scouts: the first climbs start from the first population and end after scout_steps -----


def scouting(**over):
    """champion_restarts (climbs from the plan and its mutants, which improve for 4 steps on
    these levels) with 2 scouting climbs of 2 steps; patience 3."""
    return champion_restarts(
        **{"learner__scouts": 2, "learner__scout_steps": 2, "learner__patience": 3, **over}
    )


def spy_starts(evo):
    """Where each new climb of ``evo`` starts, in order: ("init" or "champion", the climb
    under way when it was asked for)."""
    starts = []
    first, champion = evo._breed_first, evo._champion_start

    def spy_first(restart=False):
        starts.append(("init", evo._climb()))
        return first(restart=restart)

    def spy_champion(stuck):
        starts.append(("champion", evo._climb()))
        return champion(stuck)

    evo._breed_first, evo._champion_start = spy_first, spy_champion
    return starts


def test_scouting_climbs_take_scout_steps_each_then_climbs_go_on_from_the_champion():
    evo = Evolution(toy_config(**scouting()), None, progress=False)
    starts = spy_starts(evo)
    evo.run(6)
    # two scouts of 2 steps each (the last step's row is the next climb's first)
    assert [r["climb"] for r in evo.logbook][:5] == [0, 0, 1, 1, 2]
    # the second scout starts from a new first population, the third climb from the champion
    assert starts[:3] == [("init", 0), ("init", 0), ("champion", 1)]


def test_a_stuck_scout_ends_early_and_still_counts_as_a_scout():
    evo = Evolution(toy_config(**scouting(learner__patience=1, learner__scout_steps=4)), None)
    spied = spy_starts(evo)
    evo.run(8)
    starts = [kind for kind, _climb in spied]
    climbs = [r["climb"] for r in evo.logbook]
    scout_rows = [climbs.count(c) for c in (0, 1)]
    assert max(scout_rows) < 4  # both scouts stuck before their 4 steps
    assert starts[:3] == ["init", "init", "champion"]  # still only 2 scouts


def test_without_scouts_the_first_climb_goes_on_while_it_improves():
    evo = Evolution(toy_config(**scouting(learner__scouts=0)), None, progress=False)
    evo.run(6)
    assert [r["climb"] for r in evo.logbook][:4] == [0, 0, 0, 0]


def test_a_run_with_scouts_resumes_like_left_alone(tmp_path):
    assert_resumes_like_left_alone(tmp_path, scouting(), climbs=3)


def test_scouts_grow_scout_beam_behaviours_and_the_climbs_after_them_beam():
    conf = scouting(learner__scout_beam=1, learner__beam=2)
    evo = Evolution(toy_config(**conf), None, progress=False)
    widths = []
    candidates = evo._greedy_candidates

    def spy(beam):
        widths.append((evo._climb(), len(beam)))
        return candidates(beam)

    evo._greedy_candidates = spy
    evo.run(6)
    assert [w for c, w in widths if c < 2] == [1, 1, 1, 1]  # 2 scouts of 2 steps
    assert {w for c, w in widths if c >= 2} == {2}
    # the same run with scout_beam = 0 grows 2 behaviours in the scouts too
    plain = Evolution(toy_config(**scouting(learner__beam=2)), None, progress=False)
    plain.run(6)
    assert plain.total_evaluations > evo.total_evaluations


def test_a_run_with_a_scout_beam_resumes_like_left_alone(tmp_path):
    assert_resumes_like_left_alone(tmp_path, scouting(learner__scout_beam=1), climbs=3)


def test_a_run_with_swaps_in_its_scouts_resumes_like_left_alone(tmp_path):
    assert_resumes_like_left_alone(tmp_path, scouting(learner__swap="scouts"), climbs=3)


@pytest.mark.parametrize(
    ("over", "message"),
    [
        (greedy(learner__scouts=2), "learner.scouts = 2 needs learner.restarts = true and "),
        (
            greedy(learner__scouts=2, learner__restarts=True, evaluation__seed_policy="by_seed"),
            "learner.scouts = 2 needs learner.restarts = true and learner.restart_levels",
        ),
        (scouting(learner__scouts=-1), r"learner.scouts.*integer from 0 to 1000"),
        (scouting(learner__scout_steps=0), r"learner.scout_steps.*integer from 1 to 1000"),
        (
            scouting(learner__scouts=0, learner__scout_beam=1),
            r"learner.scout_beam = 1 needs learner.scouts > 0 .*or learner.scout_beam = 0",
        ),
        (scouting(learner__scout_beam=-1), r"learner.scout_beam.*integer from 0 to 1000"),
        (
            scouting(learner__scouts=0, learner__swap="scouts"),
            r"learner.swap = 'scouts' needs learner.scouts > 0 .*or learner.swap = 'all' or 'off'",
        ),
        (scouting(learner__swap="yes"), r"learner.swap.*'off', 'scouts' or 'all'"),
    ],
    ids=[
        "without_restarts",
        "without_restart_levels",
        "negative",
        "no_steps",
        "scout_beam_without_scouts",
        "negative_scout_beam",
        "swap_scouts_without_scouts",
        "swap_not_a_choice",
    ],
)
def test_bad_scouts_name_the_key_and_what_they_need(over, message):
    with pytest.raises(ConfigError, match=message):
        toy_config(**over)


# -- refine_scope: the rule splits only for the beam's best tree, after the scouts ----------


def spy_refine(evo):
    """Per greedy step of ``evo``: (the climb under way, for each beam tree whether its
    neighbours included the rule splits)."""
    import evobt.evo.engine as engine_module

    calls: list[tuple[int, list[bool]]] = []
    real = engine_module.neighbours
    step = evo._greedy_candidates

    def spy_step(beam):
        calls.append((evo._climb(), []))
        return step(beam)

    def spy_neighbours(tree, vocabulary, **kw):
        calls[-1][1].append(kw["refine"])
        return real(tree, vocabulary, **kw)

    evo._greedy_candidates = spy_step
    return calls, spy_neighbours


def test_best_after_scouts_offers_the_rule_splits_only_for_the_beams_best_after_the_scouts(
    monkeypatch,
):
    import evobt.evo.engine as engine_module

    over = scouting(learner__refine=True, learner__refine_scope="best_after_scouts")
    evo = Evolution(toy_config(**over), None, progress=False)
    calls, spy = spy_refine(evo)
    monkeypatch.setattr(engine_module, "neighbours", spy)
    evo.run(6)
    scouting_steps = [flags for climb, flags in calls if climb < 2]
    later = [flags for climb, flags in calls if climb >= 2]
    assert scouting_steps and later
    assert all(not any(flags) for flags in scouting_steps)
    assert all(flags[0] and not any(flags[1:]) for flags in later)
    assert any(len(flags) > 1 for flags in later)  # a beam of more than one tree was seen


def test_refine_scope_all_offers_the_rule_splits_for_every_beam_tree_in_every_climb(
    monkeypatch,
):
    import evobt.evo.engine as engine_module

    evo = Evolution(toy_config(**scouting(learner__refine=True)), None, progress=False)
    calls, spy = spy_refine(evo)
    monkeypatch.setattr(engine_module, "neighbours", spy)
    evo.run(4)
    assert calls and all(all(flags) for _climb, flags in calls)


def test_a_run_with_refine_after_the_scouts_resumes_like_left_alone(tmp_path):
    over = scouting(learner__refine=True, learner__refine_scope="best_after_scouts")
    assert_resumes_like_left_alone(tmp_path, over, climbs=3)


@pytest.mark.parametrize(
    ("over", "message"),
    [
        (
            scouting(learner__refine_scope="best_after_scouts"),
            "learner.refine_scope = 'best_after_scouts' needs learner.refine = true",
        ),
        (
            scouting(learner__refine=True, learner__refine_scope="scouts"),
            r"learner.refine_scope.*'all' or 'best_after_scouts'",
        ),
    ],
    ids=["without_refine", "unknown"],
)
def test_bad_refine_scope_names_the_key_and_what_it_needs(over, message):
    with pytest.raises(ConfigError, match=message):
        toy_config(**over)


# -- climb_episodes: the climbs after the scouts train on more levels ------------------------


def test_the_climbs_after_the_scouts_train_on_climb_episodes_levels_of_their_own():
    evo = Evolution(toy_config(**scouting(learner__climb_episodes=5)), None, progress=False)
    evo.run(6)
    climbs = sorted({r["climb"] for r in evo.logbook})
    assert climbs[-1] >= 2  # the scouts (climbs 0 and 1) and at least one after them
    sizes = {c: len(evo.train_seeds(0, c)) for c in climbs}
    train = evo.conf.evaluation.train_episodes
    assert sizes == {c: (train if c < 2 else 5) for c in climbs}
    levels = [set(evo.train_seeds(0, c)) for c in climbs]
    assert all(not (a & b) for i, a in enumerate(levels) for b in levels[i + 1 :])
    last = evo.population[0]
    assert len(last.cases) == 5  # scored on the climb's 5 levels


@pytest.mark.parametrize("climb_episodes", [0, 5])
def test_every_episode_of_a_run_with_scouts_is_logged_as_played(monkeypatch, climb_episodes):
    played = []

    def counting(trees, seeds, evals):
        if seeds != evo.test_seeds:  # the held-out column is reporting, not budget
            played.append(evals * len(seeds))

    spy_evaluations(monkeypatch, counting)
    over = scouting(learner__climb_episodes=climb_episodes)
    evo = Evolution(toy_config(**over), None, progress=False)
    evo.run(6)
    assert len({r["climb"] for r in evo.logbook}) >= 3
    assert sum(r["episodes"] for r in evo.logbook) == sum(played)


def test_a_run_with_climb_episodes_resumes_like_left_alone(tmp_path):
    assert_resumes_like_left_alone(tmp_path, scouting(learner__climb_episodes=5), climbs=3)


@pytest.mark.parametrize(
    ("over", "message"),
    [
        (
            restart_levels(learner__climb_episodes=10),
            "learner.climb_episodes = 10 needs learner.scouts > 0",
        ),
        (
            scouting(
                learner__climb_episodes=4,
                learner__screen_episodes=4,
                evaluation__train_episodes=6,
            ),
            "learner.screen_episodes = 4 must be smaller than learner.climb_episodes = 4",
        ),
        (scouting(learner__climb_episodes=-1), r"learner.climb_episodes.*integer from 0"),
    ],
    ids=["without_scouts", "screen_not_smaller", "negative"],
)
def test_bad_climb_episodes_name_the_key_and_what_they_need(over, message):
    with pytest.raises(ConfigError, match=message):
        toy_config(**over)


def test_climb_episodes_leaves_a_gp_run_as_it_was():
    over = {
        "evaluation__seed_policy": "by_seed",
        "learner__restart_levels": True,
        "learner__restarts": True,
    }
    plain = Evolution(toy_config(**over), None, progress=False)
    plain.run(3)
    evo = Evolution(toy_config(**over, learner__climb_episodes=5), None, progress=False)
    evo.run(3)
    assert len(evo.train_seeds(1)) == evo.conf.evaluation.train_episodes
    strip = [{k: v for k, v in r.items() if k != "wall_seconds"} for r in evo.logbook]
    assert strip == [{k: v for k, v in r.items() if k != "wall_seconds"} for r in plain.logbook]


# -- polish_steps: the run's last steps polish the champion on many levels ------------------


def polishing(**over):
    """scouting over 6 steps, the last 2 a polishing climb on 5 levels of its own."""
    return scouting(
        **{
            "generations": 6,
            "learner__polish_steps": 2,
            "learner__polish_episodes": 5,
            **over,
        }
    )


def test_the_last_polish_steps_climb_from_the_champion_alone_on_levels_of_their_own():
    evo = Evolution(toy_config(**polishing()), None, progress=False)
    calls = []
    real = evo._greedy_candidates

    def spy(beam):
        calls.append((evo.generation + 1, [to_text(to_tree(i)) for i in beam], evo._polishing()))
        return real(beam)

    evo._greedy_candidates = spy
    evo.run(4)
    champion = evo.champion[0]
    assert [to_text(to_tree(i)) for i in evo.population] == [champion]  # the champion alone
    assert len(evo.population[0].cases) == 5  # scored on the polishing climb's 5 levels
    evo.run(6)
    climbs = [r["climb"] for r in evo.logbook]
    assert evo.polish_climb == climbs[4] > climbs[3]  # begun after step 4 ...
    assert climbs[4:] == [evo.polish_climb] * 3  # ... and never restarted
    assert [c[2] for c in calls] == [False] * 4 + [True, True]
    assert calls[4][1] == [champion]  # the beam is the champion alone, then one tree
    assert len(calls[5][1]) == 1
    levels = set(evo.train_seeds(0, evo.polish_climb))
    assert len(levels) == 5
    assert all(levels.isdisjoint(evo.train_seeds(0, c)) for c in set(climbs[:4]))


def test_a_polishing_step_tries_the_rule_splits_and_moves():
    evo = Evolution(toy_config(**polishing()), None, progress=False)
    evo.run(3)  # the polishing climb not yet begun
    assert evo.polish_climb is None
    beam = evo._beam(1)
    tree = to_tree(beam[0])
    plain, _ = evo._greedy_candidates(beam)
    evo.polish_climb = evo._climb()  # as if the climb under way were the polishing one
    polished, _ = evo._greedy_candidates(beam)
    lc = evo.conf.learner
    wanted = neighbours(
        tree,
        evo.vocabulary,
        max_rules=lc.max_rules,
        max_conditions=lc.max_conditions,
        last_rule=lc.last_rule,
        refine=True,
        reorder=True,
        inverter=evo.var.inverter,
    )
    texts = {to_text(to_tree(i)) for i in polished}
    assert len(polished) > len(plain)
    assert {to_text(to_tree(i)) for i in plain} < texts
    assert texts <= {to_text(t) for t in wanted}


def test_every_episode_of_a_polished_run_is_logged_as_played(monkeypatch):
    played = []

    def counting(trees, seeds, evals):
        if seeds != evo.test_seeds:
            played.append(evals * len(seeds))

    spy_evaluations(monkeypatch, counting)
    evo = Evolution(toy_config(**polishing()), None, progress=False)
    evo.run()
    assert evo.polish_climb is not None
    assert sum(r["episodes"] for r in evo.logbook) == sum(played)


@pytest.mark.parametrize("screen_episodes", [1, 0])  # 0: only the polish screens
def test_the_polishing_climb_screens_as_polish_screen_says_and_the_others_as_screen(
    monkeypatch, screen_episodes
):
    over = polishing(
        learner__screen="failures",
        learner__screen_episodes=screen_episodes,
        learner__screen_keep=3,
        learner__polish_screen="contrast",
        learner__polish_screen_episodes=4,
    )
    evo = Evolution(toy_config(**over), None, progress=False)
    screens, played = [], []
    real = evo._screen_scores

    def spy(candidates, parents, beam, seeds, g):
        if evo._polishing():  # the toy scores alike everywhere: say the last levels were worst
            for p in beam:
                p.cases = tuple(float(len(seeds) - e) for e in range(len(seeds)))
        played.clear()
        out = real(candidates, parents, beam, seeds, g)
        where = {tuple(seeds.index(s) for s in ep) for ep in played}
        screens.append((g, evo._polishing(), evo._screening(), out[1], out[3], where))
        return out

    evo._screen_scores = spy
    spy_evaluations(monkeypatch, lambda trees, seeds, evals: played.append(seeds))
    evo.run()
    assert evo.polish_climb is not None
    # the polish (the last two steps) on 4 of their 5 levels, the 2 worst and the first 2
    # others; the steps before on each beam tree's worst level, or not screened
    before = [(g, False, ("failures", 1)) for g in range(1, 5)] if screen_episodes else []
    assert [s[:3] for s in screens] == before + [(g, True, ("contrast", 4)) for g in (5, 6)]
    assert all(episodes == evals * n for _, _, (_, n), evals, episodes, _ in screens)
    screened = {polishing for _, polishing, _, evals, *_ in screens if evals}
    assert screened == ({False, True} if screen_episodes else {True})
    assert all(where <= {(0, 1, 3, 4)} for _, polishing, *_, where in screens if polishing)
    assert any(where for _, polishing, *_, where in screens if polishing)


@pytest.mark.parametrize("stop", [3, 4, 5])  # before, as and after the polishing climb begins
@pytest.mark.parametrize("polish_screen", ["screen", "contrast"])
def test_a_polished_run_resumes_like_left_alone(tmp_path, stop, polish_screen):
    over = {"learner__screen_episodes": 1, "learner__screen_keep": 3}
    cfg = toy_config(**polishing(learner__polish_screen=polish_screen, **over))
    runs = {}
    for name, generations in (("whole", None), ("part", stop)):
        runfolder.new_run_dir(cfg, tmp_path / name)
        runs[name] = Evolution(cfg, tmp_path / name, progress=False)
        runs[name].run(generations)
    Evolution.resume(tmp_path / "part", progress=False).run()
    assert runs["whole"].polish_climb is not None
    assert log_without_time(tmp_path / "part") == log_without_time(tmp_path / "whole")
    best = [(tmp_path / name / "best.bt").read_text() for name in runs]
    assert best[0] == best[1]


@pytest.mark.parametrize(
    ("over", "message"),
    [
        (
            greedy(learner__polish_steps=1),
            "learner.polish_steps = 1 needs learner.restart_levels = true",
        ),
        (
            polishing(learner__polish_steps=6),
            "learner.polish_steps = 6 must be smaller than generations = 6",
        ),
        (
            polishing(learner__polish_episodes=1, learner__screen_episodes=1),
            "learner.screen_episodes = 1 must be smaller than learner.polish_episodes = 1",
        ),
        (polishing(learner__polish_episodes=0), r"learner.polish_episodes.*integer from 1"),
        (
            polishing(learner__polish_screen_episodes=5, learner__screen_episodes=1),
            "learner.polish_screen_episodes = 5 must be smaller than learner.polish_episodes = 5",
        ),
        (
            polishing(learner__polish_screen="contrast"),
            "learner.polish_screen = 'contrast' needs learner.polish_screen_episodes > 0 or",
        ),
        (
            greedy(learner__polish_screen="contrast"),
            "learner.polish_screen = 'contrast' needs learner.polish_steps > 0",
        ),
        (
            greedy(learner__polish_screen_episodes=3),
            "learner.polish_screen_episodes = 3 needs learner.polish_steps > 0",
        ),
        (
            polishing(learner__polish_screen="worst"),
            r"learner.polish_screen.*'screen', 'first', 'failures' or 'contrast'",
        ),
        (
            polishing(learner__polish_screen="contrast", evaluation__seed_policy="rotate"),
            "learner.restarts = true needs evaluation.seed_policy = 'fixed' or",
        ),
        (
            polishing(evaluation__validation_episodes=0),
            "learner.polish_steps = 2 needs evaluation.validation_episodes > 0",
        ),
    ],
    ids=[
        "without_restart_levels",
        "whole_run",
        "screen_not_smaller",
        "no_levels",
        "polish_screen_not_smaller",
        "polish_screen_without_screening",
        "polish_screen_without_polish",
        "polish_screen_episodes_without_polish",
        "polish_screen_unknown",
        "polish_screen_rotate",
        "no_validation",
    ],
)
def test_bad_polish_options_name_the_key_and_what_they_need(over, message):
    with pytest.raises(ConfigError, match=message):
        toy_config(**over)


def test_the_polish_screen_size_alone_bounds_the_polish_when_set():
    # the other steps' screen may be as large as the polish's levels when the polish has its own
    over = {"learner__screen_episodes": 4, "evaluation__train_episodes": 5}
    toy_config(**polishing(learner__polish_episodes=4, learner__polish_screen_episodes=2, **over))
    with pytest.raises(ConfigError, match="learner.screen_episodes = 4 must be smaller than lea"):
        toy_config(**polishing(learner__polish_episodes=4, **over))


def test_a_polished_run_ends_at_its_generations_and_refuses_more():
    evo = Evolution(toy_config(**polishing(generations=3, learner__polish_steps=2)), None)
    evo.run()
    with pytest.raises(ConfigError, match="4 generations: a run with learner.polish_steps = 2"):
        evo.run(4)
    assert evo.generation == 3
