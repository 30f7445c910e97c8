"""plan(lookahead=True): the bounded search over the action models (bt/plan_search.py) closes
misses of backward chaining and leaves every tree without misses unchanged."""

import importlib.util
import itertools
import pathlib

import pytest
from evobt import bt
from evobt.bt import plan_search
from evobt.bt.planning import ActionTemplate as A
from evobt.bt.planning import chain, plan
from evobt.bt.strips import StripsWorld, run_tree, shortest_plan
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

ROOT = pathlib.Path(__file__).parents[2]


def _load(name, path):
    spec = importlib.util.spec_from_file_location(name, path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


_domains = _load("planning_domains", pathlib.Path(__file__).with_name("planning_domains.py"))
_misses_script = _load("planning_misses", ROOT / "experiments" / "planning_misses.py")

FACTS = [f"f{i}" for i in range(5)]
SETTINGS = settings(
    max_examples=80, deadline=None, derandomize=True, suppress_health_check=list(HealthCheck)
)
LAMPS = [
    A("move_to_lamp_1", post=("robot_near_lamp_1",), breaks=("robot_near_lamp_2",)),
    A("turn_lamp_1_on", pre=("robot_near_lamp_1",), post=("room_is_not_dark",)),
    A("move_to_lamp_2", post=("robot_near_lamp_2",), breaks=("robot_near_lamp_1",)),
    A("turn_lamp_2_on", pre=("robot_near_lamp_2",), post=("room_is_not_dark",)),
]


def all_states(conditions):
    for bits in itertools.product((False, True), repeat=len(conditions)):
        yield {c for c, b in zip(conditions, bits, strict=True) if b}


def missed(tree, acts, goals, conditions=FACTS):
    """(status name, state) for every solvable state from which ticking ``tree`` in the STRIPS
    world (RUNNING and SUCCESS actions) does not reach SUCCESS; asserts it never claims
    SUCCESS from an unsolvable state."""
    out = []
    for init in all_states(conditions):
        exists = shortest_plan(acts, init, goals) is not None
        for status in (bt.RUNNING, bt.SUCCESS):
            world = StripsWorld(acts, init, conditions=conditions, action_status=status)
            result, states = run_tree(tree, world, max_ticks=100)
            if result is bt.SUCCESS:
                assert exists and set(goals) <= states[-1]
            elif exists:
                out.append((status.name, frozenset(init)))
    return out


def both(goals, acts, **options):
    """The trees with and without look-ahead (unresolved conflicts: the safe trees)."""
    on = chain(goals, acts, **options).tree
    off = chain(goals, acts, lookahead=False, **options).tree
    return on, off


# --- the lecture's trees are unchanged ------------------------------------------------------


@pytest.mark.parametrize(
    "actions, goals, depth",
    [
        (_domains.ROOM, ["agent_has_passed"], 10),
        (_domains.FOOD, ["not_hungry", "not_freezing"], 1),
        (_domains.FOOD, ["not_hungry", "not_freezing"], 10),
        (_domains.FETCH, ["object_at_goal"], 10),
        (_domains.BURGLAR, ["camera_sees_burglar", "burglar_cannot_see_camera"], 10),
        (_domains.BURGLAR[:2], ["camera_sees_burglar", "burglar_cannot_see_camera"], 10),
        (_domains.DOOR_IMPLICIT, ["agent_has_passed"], 10),
        (LAMPS, ["room_is_not_dark"], 10),
    ],
)
def test_lecture_trees_are_unchanged_by_the_lookahead(actions, goals, depth):
    on, off = both(goals, actions, max_depth=depth)
    assert bt.to_text(on) == bt.to_text(off)
    conditions = _domains.conditions_of(actions)
    if len(conditions) <= 6:  # the larger ones: test_planning_strips.py, every state
        assert missed(on, actions, goals, conditions) == []


# --- fixed examples, one per kind of edit (each missed before) ------------------------------


def test_choice_among_alternatives_fetch_pays_the_agent_first():
    goals = ["object_at_goal", "in_safe_area"]
    on, off = both(goals, _domains.FETCH)
    top_on, top_off = on.children[0].children, off.children[0].children
    assert top_on[1:] == top_off[:0:-1]  # the two alternatives of object_at_goal, swapped
    assert on.children[1:] == off.children[1:]


def test_the_documented_shop_example():
    shop = [
        A("walk_to_shop", post=("has_bread",), breaks=("at_home",)),
        A("order_delivery", pre=("has_phone",), post=("has_bread",)),
        A("walk_home", pre=("path_home_open",), post=("at_home",)),
    ]
    goals = ["has_bread", "at_home"]
    on, off = both(goals, shop)
    home = ("(? at_home (-> path_home_open walk_home))",)
    assert bt.to_text(off) == (
        f"(-> (? has_bread walk_to_shop (-> has_phone order_delivery)) {home[0]})"
    )
    assert bt.to_text(on) == (
        f"(-> (? has_bread (-> has_phone order_delivery) walk_to_shop) {home[0]})"
    )
    conditions = _domains.conditions_of(shop)
    assert ("RUNNING", frozenset({"at_home", "has_phone"})) in missed(off, shop, goals, conditions)
    assert missed(on, shop, goals, conditions) == []


#: f0 holds; a plan reaches f1 only by breaking f0 (a3 or a2), then restores it with a1
UNDO_FIRST = [
    A("a0", ("f3", "f2"), ("f3",), ("f1", "f2")),
    A("a1", ("f4", "f1"), ("f0", "f1"), ("f2",)),
    A("a2", ("f4",), ("f2", "f1"), ("f0", "f3")),
    A("a3", ("f0",), ("f4",), ("f0", "f2")),
    A("a4", ("f3", "f4"), ("f0", "f1"), ("f2",)),
    A("a5", ("f2",), ("f4", "f2"), ()),
]


def test_goal_order_with_pruning_fixes_a_goal_that_must_be_undone_first():
    acts = UNDO_FIRST
    goals = ["f1", "f0"]
    on, off = both(goals, acts, max_depth=5, conditions=FACTS)
    assert len(missed(off, acts, goals)) == 10
    assert missed(on, acts, goals) == []
    assert [k.children[0].name for k in on.children] == ["f1", "f0"]
    assert [k.children[0].name for k in off.children] == ["f0", "f1"]


def test_subgoal_insertion_achieves_a_condition_before_its_support_is_broken():
    # a1 (for f2) breaks f5, the support of f0 that f1 needs: achieve f0 before a1
    acts = [
        A("a0", ("f5",), ("f0",)),
        A("a1", ("f4",), ("f4", "f2"), ("f1", "f5")),
        A("a2", ("f0", "f4"), ("f1",)),
    ]
    goals = ["f1", "f2"]
    facts = [f"f{i}" for i in range(6)]
    on, off = both(goals, acts, max_depth=6, conditions=facts)
    assert missed(off, acts, goals, facts) != []
    assert missed(on, acts, goals, facts) == []
    assert bt.to_text(on) == (
        "(-> (? f2 (-> (? f0 (-> f5 a0)) (? f4 (-> f4 a1)) a1)) "
        "(? f1 (-> (? f0 (-> f5 a0)) (? f4 (-> f4 a1)) a2)))"
    )


def test_subgoal_in_the_goal_sequence_where_every_goal_order_must_undo_a_goal():
    """From {f0, f2, f5} every plan falsifies a goal that holds, whatever the goal order
    (experiments/planning_misses.py); the look-ahead secures the subgoal f3 first (its
    action a3 breaks f0, which comes later), so no condition secured to the left is undone."""
    acts = [
        A("a0", ("f3", "f5"), ("f4",)),
        A("a1", ("f4",), ("f1", "f0"), ("f4",)),
        A("a2", ("f1", "f3"), ("f4",), ("f0",)),
        A("a3", ("f5", "f2"), ("f3", "f2"), ("f0",)),
        A("a4", (), ("f3", "f1"), ("f0", "f2")),
        A("a5", (), ("f3",), ("f0",)),
    ]
    goals = ["f5", "f4", "f0"]
    facts = [f"f{i}" for i in range(6)]
    on, off = both(goals, acts, max_depth=6, conditions=facts)
    hard = {"f0", "f2", "f5"}
    assert ("RUNNING", frozenset(hard)) in missed(off, acts, goals, facts)
    assert not _misses_script.serializable(acts, hard, goals)
    assert missed(on, acts, goals, facts) == []
    secured = [k.name if isinstance(k, bt.Leaf) else k.children[0].name for k in on.children]
    assert secured == ["f3", "f5", "f0", "f4"]


def test_lookahead_gives_up_beyond_its_state_bound(monkeypatch):
    goals = ["object_at_goal", "in_safe_area"]
    monkeypatch.setattr(plan_search, "MAX_STATES", 100)
    assert plan(goals, _domains.FETCH) == plan(goals, _domains.FETCH, lookahead=False)


def test_implicit_form_is_left_alone():
    goals = ["agent_has_passed"]
    acts = _domains.DOOR_IMPLICIT
    assert plan(goals, acts, form="implicit") == plan(goals, acts, form="implicit", lookahead=False)


def test_lookahead_tree_is_identical_across_calls():
    goals = ["object_at_goal", "in_safe_area"]
    assert bt.to_text(plan(goals, _domains.FETCH)) == bt.to_text(plan(goals, _domains.FETCH))


# --- random domains with side effects -------------------------------------------------------


def domains(breaks: bool):
    subset = st.lists(st.sampled_from(FACTS), unique=True, max_size=2)
    action = st.tuples(
        subset,
        st.lists(st.sampled_from(FACTS), unique=True, min_size=1, max_size=2),
        subset if breaks else st.just([]),
    )

    @st.composite
    def build(draw):
        raw = draw(st.lists(action, min_size=1, max_size=6))
        acts = [
            A(f"a{i}", tuple(pre), tuple(post), tuple(b for b in br if b not in post))
            for i, (pre, post, br) in enumerate(raw)
        ]
        goals = draw(st.lists(st.sampled_from(FACTS), unique=True, min_size=1, max_size=3))
        return acts, goals

    return build()


@SETTINGS
@given(domains(breaks=True))
def test_side_effect_domains_lookahead_never_misses_more_and_changes_only_missing_trees(case):
    acts, goals = case
    on, off = both(goals, acts, max_depth=len(FACTS), conditions=FACTS)
    missed_off = missed(off, acts, goals)
    missed_on = missed(on, acts, goals)
    assert len(missed_on) <= len(missed_off)
    if not missed_off:
        assert on == off


@settings(max_examples=60, deadline=None, derandomize=True)
@given(domains(breaks=False))
def test_monotone_domains_trees_are_unchanged(case):
    acts, goals = case
    on, off = both(goals, acts, max_depth=len(FACTS), conditions=FACTS)
    assert on == off


def test_measured_random_set_has_no_miss_left():
    """experiments/planning_misses.py, 6-fact domains (docs/planning.md)."""
    for k, status in enumerate((bt.RUNNING, bt.SUCCESS)):
        off = _misses_script.random_set(False, status, 400, 8, k)
        on = _misses_script.random_set(True, status, 400, 8, k)
        assert (off["solvable"], off["missed"], off["unserializable"]) == [
            (1657, 6, 2),
            (1707, 9, 0),
        ][k]
        assert (on["solvable"], on["missed"]) == (off["solvable"], 0)


# -- the look-ahead's reachability and its reports (mutation-testing survivors) -------------

#: a domain with dead ends: once `f0` is lost nothing brings it back, and the goal needs it
DEAD_ENDS = [
    A("lose_f0", post=("f2",), breaks=("f0",)),
    A("make_f1", pre=("f0",), post=("f1",)),
    A("reach_goal", pre=("f1",), post=("goal",)),
]


def _dead_end_model():
    conds = ["f0", "f1", "f2", "goal"]
    model = plan_search._Model(DEAD_ENDS, conds, ["goal"])
    return model, plan_search._initial_states(model.n)


def _reachable(model, inits):
    seen, todo = set(inits), list(inits)
    while todo:
        for t in model.successors(todo.pop()):
            if t not in seen:
                seen.add(t)
                todo.append(t)
    return seen


def test_solvable_states_are_exactly_those_with_a_way_to_the_goal():
    model, inits = _dead_end_model()
    good = plan_search._solvable(model, inits)
    reach = _reachable(model, inits)

    def has_way(s):
        seen, todo = {s}, [s]
        while todo:
            u = todo.pop()
            if u & model.goal == model.goal:
                return True
            for t in model.successors(u):
                if t not in seen:
                    seen.add(t)
                    todo.append(t)
        return False

    assert good == {s for s in reach if has_way(s)}
    assert good != reach  # the dead ends are left out
    assert any(s & model.goal != model.goal for s in good)  # and not only goal states kept


def test_solvable_gives_up_only_beyond_max_states(monkeypatch):
    model, every = _dead_end_model()
    start = [model.mask(["f0"])]  # one start: the search itself finds the other states
    reach = len(_reachable(model, start))
    assert reach > 1
    monkeypatch.setattr(plan_search, "MAX_STATES", reach)
    assert plan_search._solvable(model, start) is not None
    monkeypatch.setattr(plan_search, "MAX_STATES", reach - 1)
    assert plan_search._solvable(model, start) is None
    # every state a start (all 16 facts' combinations): the bound is on the starts too
    monkeypatch.setattr(plan_search, "MAX_STATES", len(every))
    assert plan_search._solvable(model, every) is not None
    monkeypatch.setattr(plan_search, "MAX_STATES", len(every) - 1)
    assert plan_search._solvable(model, every) is None


def test_improve_reports_no_misses_as_zero_and_a_given_up_search_as_minus_one(monkeypatch):
    from evobt.bt import planning

    roots, _ = planning._planned(["room_is_not_dark"], LAMPS, 6, None, lookahead=False)
    domain = planning._domain(LAMPS)
    got = plan_search.improve(roots, domain.actions, sorted(domain.conditions))
    assert got[0] is roots and got[1:] == (0, 0)
    monkeypatch.setattr(plan_search, "MAX_STATES", 2)
    got = plan_search.improve(roots, domain.actions, sorted(domain.conditions))
    assert got[0] is roots and got[1:] == (-1, -1)


# -- the start states and the goal orders (mutation testing found these unpinned) ----------


def test_every_start_state_is_tried_up_to_12_conditions_and_a_fixed_sample_beyond():
    assert plan_search.FULL_FACTS == 12
    assert plan_search._initial_states(3) == list(range(8))
    assert plan_search._initial_states(12) == list(range(4096))
    sample = plan_search._initial_states(20)
    assert sample == plan_search._initial_states(20)  # seeded: the same every time
    assert sample != plan_search._initial_states(21)[: len(sample)]  # ... by the number
    assert sample == sorted(set(sample)) and all(0 <= s < 1 << 20 for s in sample)
    assert 4000 < len(sample) <= plan_search.SAMPLE_STATES  # 4096 draws, a few alike


def test_goal_orders_are_every_other_order_of_two_to_four_goals_each_resolved_anew():
    from types import SimpleNamespace as NS

    def goals(n):
        return [NS(cond=f"g{i}", ways=[], resolved=0) for i in range(n)]

    def resolve(g):
        g.resolved += 1

    def orders(raw, skip):
        return [[g.cond for g in o] for o in plan_search._goal_orders(raw, resolve, skip)]

    assert orders(goals(1), []) == []  # one goal: no other order
    two = goals(2)
    assert orders(two, ["g0", "g1"]) == [["g1", "g0"]]
    assert all(g.resolved == 0 for g in two)  # copies are resolved, not the structure
    got = list(plan_search._goal_orders(two, resolve, []))
    assert [g.resolved for o in got for g in o] == [1, 1, 1, 1]
    assert got[0][0] is not got[1][1]  # each order its own copy
    four = orders(goals(4), ["g0", "g1", "g2", "g3"])
    assert len(four) == 23 and ["g3", "g2", "g1", "g0"] in four  # every order after the skip
    assert plan_search.MAX_GOAL_ORDERS == 4
    assert orders(goals(5), []) == []  # 5 goals: 120 orders, not tried


def test_each_evaluation_spends_its_states_and_the_cost_of_building_the_tree():
    from types import SimpleNamespace as NS

    ev = NS(misses=lambda states: [s for s in states if s % 2])
    budget = plan_search._Budget(100)
    assert budget.misses(ev, [1, 2, 3]) == [1, 3]
    assert budget.left == 100 - 3 - plan_search.EVAL_COST
    budget.misses(ev, [])
    assert budget.left == 100 - 3 - 2 * plan_search.EVAL_COST


def test_reaching_the_goal_ticks_until_the_tree_stops_and_a_loop_is_a_miss():
    from types import SimpleNamespace as NS

    model, _ = _dead_end_model()  # bits: f0 1, f1 2, f2 4, goal 8
    acts = {a.name: a for a in DEAD_ENDS}

    def cond(c, *ways):
        return NS(cond=c, ways=list(ways))

    def way(action, *pres):
        return NS(action=acts[action], pres=list(pres))

    # goal <- reach_goal needs f1 <- make_f1 needs f0 (no way to f0)
    chain_ = plan_search._Evaluator(
        model, [cond("goal", way("reach_goal", cond("f1", way("make_f1", cond("f0")))))]
    )
    memo = {}
    assert chain_.reaches(0b0001, False, memo) is True  # f0: make_f1, reach_goal, done
    assert memo == {0b0001: True, 0b0011: True, 0b1011: True}  # each state ticked from
    assert chain_.reaches(0b0000, False, memo) is False  # nothing brings f0
    assert memo[0b0000] is False
    assert chain_.reaches(0b0001, True, {}) is True
    assert chain_.misses([0b0000, 0b0001, 0b0011, 0b1000]) == [0b0000]
    # goal <- lose_f0, which never makes the goal: in one instant tick the way succeeds, but
    # ticked until it stops the tree runs the same action forever
    loop = plan_search._Evaluator(model, [cond("goal", way("lose_f0"))])
    memo = {}
    assert loop.reaches(0b0100, False, memo) is False
    assert memo == {0b0100: False}
    assert loop.reaches(0b0100, True, {}) is True
    assert loop.misses([0b0100, 0b1000]) == [0b0100]  # a miss: both must reach the goal
    # no goals: nothing to do, reached from everywhere
    assert plan_search._Evaluator(model, []).reaches(0b0000, False, {}) is True


def test_improve_reports_the_misses_before_and_after_and_other_orders_only_with_raw():
    import copy

    from evobt.bt import planning

    def planned():
        roots, _ = planning._planned(["f1", "f0"], UNDO_FIRST, 5, FACTS, lookahead=False)
        return roots

    domain = planning._domain(UNDO_FIRST)
    conds = sorted(domain.conditions)
    roots = planned()
    model = plan_search._Model(domain.actions, conds, ["f1", "f0"])
    good = plan_search._solvable(model, plan_search._initial_states(model.n))
    inits = [s for s in plan_search._initial_states(model.n) if s in good]
    before = len(plan_search._Evaluator(model, copy.deepcopy(roots)).misses(inits))
    assert before > 0
    # without raw, or without resolve, the edits start from the given order only
    for raw, resolve in ((None, None), (None, lambda g: planning._resolve(g, []))):
        got = plan_search.improve(planned(), domain.actions, conds, raw, resolve)
        assert got[1] == before and 0 <= got[2] < before
    # with both, the other goal orders too: the one the look-ahead keeps leaves no miss
    raw_roots = [planning._new_cond(g, 1, frozenset(), domain, 5) for g in ("f1", "f0")]
    budget = [planning.MAX_NODES]
    for r in raw_roots:
        planning._expand_all(r, domain, 5, budget)
    got = plan_search.improve(
        planned(), domain.actions, conds, raw_roots, lambda g: planning._resolve(g, [])
    )
    assert got[1:] == (before, 0)


# --- the edit lists of the look-ahead's search, pinned on a small structure -----------------


def _structure():
    """Goals [A, B]: A by x (pres C, D; x breaks B) or by y; C by u; D has no way; B by z."""
    from evobt.bt.planning import _Cond, _Way

    x, y, u, z = A("x", ("C", "D"), ("A",), ("B",)), A("y", (), ("A",)), A("u", (), ("C",)), A("z")
    c = _Cond("C", 1, frozenset({"A"}), [_Way(u, [])])
    d = _Cond("D", 1, frozenset({"A"}))
    a = _Cond("A", 0, frozenset(), [_Way(x, [c, d]), _Way(y, [])])
    b = _Cond("B", 0, frozenset(), [_Way(z, [])])
    return [a, b]


def _render(conds):
    return " ".join(
        c.cond + "[" + ",".join(f"{w.action.name}({_render(w.pres)})" for w in c.ways) + "]"
        for c in conds
    )


def _applied(goals, edits):
    """Each edit as (kind, the structure it makes), the structure restored after each."""
    lists = plan_search._lists(goals)
    saved = [list(xs) for xs in lists]
    out = []
    for kind, apply in edits:
        apply()
        out.append((kind, _render(goals)))
        plan_search._restore(lists, saved)
    return out


#: every single edit of _structure(), in the search's order: the goal Sequence's move (B
#: before A would let x undo B: A keeps only y), A's alternatives moved and dropped, A's
#: pres moved, then the subgoal insertions (a condition with ways, never into a list that
#: holds it or under itself), in the goal Sequence never last
EDITS = [
    (1, "B[z()] A[y()]"),
    (0, "A[y(),x(C[u()] D[])] B[z()]"),
    (2, "A[y()] B[z()]"),
    (2, "A[x(C[u()] D[])] B[z()]"),
    (0, "A[x(D[] C[u()]),y()] B[z()]"),
    (3, "A[x(B[z()] C[u()] D[]),y()] B[z()]"),
    (3, "A[x(C[u()] B[z()] D[]),y()] B[z()]"),
    (3, "A[x(C[u()] D[] B[z()]),y()] B[z()]"),
    (3, "A[x(C[u()] D[]),y(C[u()])] B[z()]"),
    (3, "A[x(C[u()] D[]),y(B[z()])] B[z()]"),
    (3, "A[x(C[u(B[z()])] D[]),y()] B[z()]"),
    (3, "A[x(C[u()] D[]),y()] B[z(A[x(C[u()] D[]),y()])]"),
    (3, "A[x(C[u()] D[]),y()] B[z(C[u()])]"),
    (3, "C[u()] A[x(C[u()] D[]),y()] B[z()]"),
    (3, "A[x(C[u()] D[]),y()] C[u()] B[z()]"),
]


def test_the_edits_are_every_move_drop_and_subgoal_insertion_in_a_fixed_order():
    goals = _structure()
    before = _render(goals)
    assert _applied(goals, plan_search._edits(goals)) == EDITS
    assert _render(goals) == before
    assert _applied(goals, plan_search._edits(goals, False)) == EDITS[:5]
    assert _applied(goals, plan_search._edits(goals, True)) == EDITS[5:]


def test_an_inserted_subgoal_is_a_copy_that_shares_the_action_models():
    goals = _structure()
    insert = plan_search._edits(goals, True)[-1][1]
    insert()
    copy_, original = goals[1], goals[0].ways[0].pres[0]
    assert copy_.cond == original.cond == "C" and copy_ is not original
    assert copy_.ways is not original.ways and copy_.ways[0] is not original.ways[0]
    assert copy_.ways[0].action is original.ways[0].action


# --- the look-ahead's work budget, spent to the unit -----------------------------------------


def _undo_first_search():
    """The UNDO_FIRST plan as the look-ahead searches it: its evaluator, start states and
    the states it misses."""
    return _search(["f1", "f0"], UNDO_FIRST)


class _Counted(plan_search._Budget):
    """A budget that also records each evaluation: whether on the missed states, and the
    work spent after it."""

    def __init__(self, work, missed):
        super().__init__(work)
        self.calls, self._missed, self._start = [], missed, work

    def misses(self, ev, states):
        out = super().misses(ev, states)
        self.calls.append((states is self._missed, self._start - self.left))
        return out


def test_the_best_edit_stops_when_the_budget_is_spent_and_keeps_what_it_found():
    ev, inits, missed = _undo_first_search()
    assert missed
    full = _Counted(10**9, missed)
    best = plan_search._best_edit(ev, inits, missed, full, 1)  # the single insertions
    # one insertion repairs a missed state: its candidate alone is also scored on every start
    # state, and candidates come after it
    on_all = [i for i, (on_missed, _) in enumerate(full.calls) if not on_missed]
    assert best is not None and len(on_all) == 1 and on_all[0] + 1 < len(full.calls)
    found, spent = on_all[0], full.calls[on_all[0]][1]
    saved = [list(xs) for xs in plan_search._lists(ev.goals)]
    for work, evaluations in ((spent, found + 1), (spent + 1, found + 2)):
        budget = _Counted(work, missed)
        assert plan_search._best_edit(ev, inits, missed, budget, 1) == best
        assert len(budget.calls) == evaluations  # none once nothing is left, one while 1 is
        assert [list(xs) for xs in plan_search._lists(ev.goals)] == saved  # edits undone
    nothing = _Counted(0, missed)
    assert plan_search._best_edit(ev, inits, missed, nothing, 1) is None
    assert nothing.calls == []


# --- the pair stage and the last unit of work ------------------------------------------------


def _search(goals, acts):
    """A domain's backward-chained plan (no look-ahead) as the look-ahead searches it: its
    evaluator, the solvable start states and the states it misses (conditions ``FACTS``)."""
    from evobt.bt import planning

    roots, _ = planning._planned(goals, acts, 5, FACTS, lookahead=False)
    domain = planning._domain(acts)
    model = plan_search._Model(domain.actions, FACTS, goals)
    good = plan_search._solvable(model, plan_search._initial_states(model.n))
    inits = [s for s in plan_search._initial_states(model.n) if s in good]
    ev = plan_search._Evaluator(model, roots)
    return ev, inits, ev.misses(inits)


def _raw(goals, acts):
    """The domain's goal structure before conflict resolution, as the planner hands it to
    the look-ahead (``raw``), and the resolution ``improve`` applies to each goal order."""
    from evobt.bt import planning

    domain = planning._domain(acts)
    raw = [planning._new_cond(g, 1, frozenset(), domain, 5) for g in goals]
    for r in raw:
        planning._expand_all(r, domain, 5, [planning.MAX_NODES])
    return raw, lambda g: planning._resolve(g, [])


#: f4's ways in the planned order a1, a2, a3 miss 2 start states; no single move, drop or
#: insertion lowers that, the pair "a2 first, then a3 first" leaves none (found by a search
#: over random 5-fact domains)
PAIR = [
    A("a0", ("f1", "f2"), ("f2", "f0"), ("f1", "f3")),
    A("a1", ("f0",), ("f2", "f4"), ("f3", "f0")),
    A("a2", (), ("f3", "f4"), ("f0",)),
    A("a3", ("f0", "f1"), ("f4",), ()),
]
PAIR_PLANNED = "f4[a1(f0[a0(f1[] f2[a1(f0[])])]),a2(),a3(f0[] f1[])] f0[a0(f1[] f2[a1(f0[])])]"
PAIR_REPAIRED = "f4[a3(f0[] f1[]),a2(),a1(f0[a0(f1[] f2[a1(f0[])])])] f0[a0(f1[] f2[a1(f0[])])]"


def test_a_pair_of_edits_repairs_what_no_single_edit_does():
    ev, inits, missing = _search(["f0", "f4"], PAIR)
    assert _render(ev.goals) == PAIR_PLANNED and len(missing) == 2
    for stage in (0, 1):
        assert plan_search._best_edit(ev, inits, missing, plan_search._Budget(10**9), stage) is None
    counted = _Counted(10**9, missing)
    best = plan_search._best_edit(ev, inits, missing, counted, 2)
    assert _render(ev.goals) == PAIR_PLANNED  # every candidate undone
    # edit 1 (a2 before a1), then edit 2 of the edits of that structure (a3 to the front)
    assert best == [1, 2]
    singles = len(plan_search._edits(ev.goals, False))
    assert singles == 10
    # every first edit with every second edit of the structure it made, each on the missed
    # states; the repairs also on every start state
    lists = plan_search._lists(ev.goals)
    saved = [list(xs) for xs in lists]
    pairs = 0
    for _, apply in plan_search._edits(ev.goals, False):
        apply()
        pairs += len(plan_search._edits(ev.goals, False))
        plan_search._restore(lists, saved)
    assert [m for m, _ in counted.calls].count(True) == pairs == 82
    assert [m for m, _ in counted.calls].count(False) >= 1  # the repairs, on every start state
    left = plan_search._greedy(ev, inits, missing, plan_search._Budget(10**9))
    assert left == [] and _render(ev.goals) == PAIR_REPAIRED
    got = plan_search.improve(_search(["f0", "f4"], PAIR)[0].goals, PAIR, FACTS)
    assert got[1:] == (2, 0) and _render(got[0]) == PAIR_REPAIRED
    on, off = both(["f0", "f4"], PAIR, max_depth=5, conditions=FACTS)
    assert len(missed(off, PAIR, ["f0", "f4"])) == 4 and missed(on, PAIR, ["f0", "f4"]) == []


#: round 1 moves a rule and misses 2 of 4 start states; in round 2 the very first edit
#: lowers that again (found by a search over random 5-fact domains)
TWO_ROUNDS = [
    A("a0", (), ("f4", "f3"), ("f0",)),
    A("a1", ("f0", "f2"), ("f0", "f3"), ()),
    A("a2", ("f0",), ("f4", "f1"), ("f2",)),
]


def test_the_greedy_search_runs_another_round_while_one_unit_of_work_is_left():
    goals = ["f1", "f0", "f3"]
    ev, inits, missed = _search(goals, TWO_ROUNDS)
    assert len(missed) == 4
    unlimited = plan_search._Budget(10**9)
    assert plan_search._best_edit(ev, inits, missed, unlimited, 0) == [4]
    round_1 = 10**9 - unlimited.left
    # the round spends exactly round_1: with nothing left it is the last; with one unit
    # left, the next round still evaluates its first edit, which repairs the 2 left
    for work, left in ((round_1, 2), (round_1 + 1, 0), (10**9, 0)):
        ev, inits, missed = _search(goals, TWO_ROUNDS)
        assert len(plan_search._greedy(ev, inits, missed, plan_search._Budget(work))) == left


def test_the_pair_stage_stops_when_the_budget_is_spent_and_keeps_the_pair_it_found():
    ev, inits, missing = _search(["f0", "f4"], PAIR)
    full = _Counted(10**9, missing)
    assert plan_search._best_edit(ev, inits, missing, full, 2) == [1, 2]
    # a pair that repairs is scored on every start state too; the first is the best (later
    # ones tie), and candidates come after it
    found = next(i for i, (on_missed, _) in enumerate(full.calls) if not on_missed)
    assert found + 1 < len(full.calls)
    spent = full.calls[found][1]
    # with one unit left, one more candidate is scored in full: on every start state too
    # when it repairs a missed one
    one_more = found + 2 if full.calls[found + 2][0] else found + 3
    for work, evaluations in ((spent, found + 1), (spent + 1, one_more)):
        budget = _Counted(work, missing)
        # spent inside the second edits' loop: it stops there, and keeps the pair
        assert plan_search._best_edit(ev, inits, missing, budget, 2) == [1, 2]
        assert len(budget.calls) == evaluations
        assert _render(ev.goals) == PAIR_PLANNED


def test_a_plan_the_ticks_reach_but_one_instant_tick_does_not_is_a_miss():
    # C by x, which needs P and Q; q (for Q) breaks P. Ticked with RUNNING actions the tree
    # gets P, then Q, then P again, then C; in one tick with SUCCESS actions it gets P and Q
    # and finds P gone when x is checked: a miss (the tree relies on its actions' timing)
    from evobt.bt.planning import _Cond, _Way

    x, p, q = A("x", ("P", "Q"), ("C",)), A("p", (), ("P",)), A("q", (), ("Q",), ("P",))
    goal = _Cond(
        "C",
        0,
        frozenset(),
        [
            _Way(
                x,
                [
                    _Cond("P", 1, frozenset({"C"}), [_Way(p, [])]),
                    _Cond("Q", 1, frozenset({"C"}), [_Way(q, [])]),
                ],
            )
        ],
    )
    model = plan_search._Model([x, p, q], ["C", "P", "Q"], ["C"])
    ev = plan_search._Evaluator(model, [goal])
    assert ev.reaches(0, False, {}) is True
    assert ev.reaches(0, True, {}) is False
    assert ev.misses([0]) == [0]
    assert ev.misses([model.mask(["P", "Q"])]) == []  # x at once, either way


def test_improve_tries_the_next_goal_order_while_one_unit_of_work_is_left(monkeypatch):
    from evobt.bt import planning

    actions = planning._domain(UNDO_FIRST).actions
    # the work the given order's search spends, replayed as improve runs it
    ev, inits, missed = _search(["f1", "f0"], UNDO_FIRST)
    before = len(missed)
    budget = plan_search._Budget(10**9)
    first = len(plan_search._greedy(ev, inits, budget.misses(ev, inits), budget))
    spent = 10**9 - budget.left
    assert 0 < first < before
    # with nothing left after it, the given order's result; with one unit, the next order,
    # which leaves no miss
    for work, left in ((spent, first), (spent + 1, 0)):
        monkeypatch.setattr(plan_search, "MAX_WORK", work)
        roots = _search(["f1", "f0"], UNDO_FIRST)[0].goals
        got = plan_search.improve(roots, actions, FACTS, *_raw(["f1", "f0"], UNDO_FIRST))
        assert got[1:] == (before, left)


#: two goal orders whose searches end with as many misses left (found by a search over
#: random 5-fact domains)
TIE = [
    A("a0", ("f0",), ("f1", "f4"), ("f3", "f0")),
    A("a1", ("f3",), ("f0",), ("f4", "f1")),
    A("a2", ("f4",), ("f2",), ("f0",)),
    A("a3", ("f2", "f0"), ("f1", "f0"), ()),
]


def test_of_the_starts_that_leave_fewest_misses_improve_keeps_the_first():
    from evobt.bt import planning

    goals = ["f2", "f1", "f4"]
    # every start's search, replayed as improve runs them (one budget for all)
    ev, inits, _ = _search(goals, TIE)
    raw, resolve = _raw(goals, TIE)
    budget = plan_search._Budget(plan_search.MAX_WORK)
    ends = []
    for start in [ev.goals, *plan_search._goal_orders(raw, resolve, goals)]:
        ev = plan_search._Evaluator(ev.model, start)
        left = plan_search._greedy(ev, inits, budget.misses(ev, inits), budget)
        ends.append((len(left), _render(start)))
    fewest = min(n for n, _ in ends)
    tied = [text for n, text in ends if n == fewest]
    assert fewest > 0 and len(tied) >= 2 and tied[0] != tied[-1]
    roots = _search(goals, TIE)[0].goals
    got = plan_search.improve(roots, planning._domain(TIE).actions, FACTS, *_raw(goals, TIE))
    assert got[2] == fewest and _render(got[0]) == tied[0]
