"""Halts within a tick and the Runner's public state, pinned where mutation testing found
them unguarded (docs/testing.md): a Repeat/Retry halts what its last iteration left RUNNING
before the next one; a Parallel or a Repeat/Retry halts only inside its own subtree; halts at
the end of a tick still happen when some happened within it; ``last_halted`` is in preorder;
``ticks``, ``last_trace``, ``reset`` and the leaf errors. Most cases run on both runner
paths."""

from __future__ import annotations

import pytest
from evobt.bt import Runner, Status, parse

S, F, R = Status.SUCCESS, Status.FAILURE, Status.RUNNING


def run(text, scripts, ticks, trace):
    """Events per tick: ``name`` for a tick of a leaf, ``halt name`` for a halt; each leaf
    returns the next status of its script on every call (within a tick too), then its last."""
    events: list[str] = []
    calls = dict.fromkeys(scripts, 0)

    def leaf(name):
        def fn():
            events.append(name)
            calls[name] += 1
            script = scripts[name]
            return script[min(calls[name], len(script)) - 1]  # the last status from then on

        if name.startswith("a"):
            fn.halt = lambda: events.append(f"halt {name}")
        return fn

    conditions = [n for n in scripts if n.startswith("c")]
    runner = Runner(parse(text), {n: leaf(n) for n in scripts}, conditions=conditions, trace=trace)
    out = []
    for _ in range(ticks):
        events.clear()
        status = runner.tick()
        out.append((status, list(events)))
    return out


@pytest.mark.parametrize("trace", [False, True])
def test_retry_halts_what_the_failed_attempt_left_running_before_the_next(trace):
    # tick 2: attempt 1 fails at c0 while a0 still runs from tick 1; attempt 2 starts a0 afresh
    ticks = run("(retry 2 (-> c0 a0))", {"c0": [S, F, S], "a0": [R, R]}, 2, trace)
    assert ticks == [(R, ["c0", "a0"]), (R, ["c0", "halt a0", "c0", "a0"])]


@pytest.mark.parametrize("trace", [False, True])
def test_repeat_halts_what_the_last_iteration_left_running_before_the_next(trace):
    ticks = run("(repeat 2 (? c0 a0))", {"c0": [F, S, F], "a0": [R, R]}, 2, trace)
    assert ticks == [(R, ["c0", "a0"]), (R, ["c0", "halt a0", "c0", "a0"])]


@pytest.mark.parametrize("trace", [False, True])
@pytest.mark.parametrize(
    ("inner", "c0"),
    [("(par 1 c0 a1)", [S]), ("(repeat 2 c0)", [S]), ("(retry 2 (not c0))", [S, F])],
)
def test_a_node_halting_its_subtree_leaves_the_sibling_before_it_running(trace, inner, c0):
    # a0 (preorder index 1) sits just before the inner node (index 2), which halts within the
    # tick and succeeds: its halt range starts after itself
    text = f"(par 2 a0 {inner})"
    ticks = run(text, {"a0": [R], "c0": c0, "a1": [R]}, 1, trace)
    status, events = ticks[0]
    assert "halt a0" not in events, (text, events)


@pytest.mark.parametrize("trace", [False, True])
def test_a_halt_range_ends_with_its_subtree(trace):
    # the inner Parallel (index 1, size 3) finishes in tick 2 and halts a3; a0 (index 4) comes
    # right after it and runs on
    scripts = {"a1": [R, S], "a3": [R], "a0": [R], "a2": [R]}
    ticks = run("(par 3 (par 1 a1 a3) a0 a2)", scripts, 2, trace)
    assert ticks[1] == (R, ["a1", "halt a3", "a0", "a2"])


@pytest.mark.parametrize("trace", [False, True])
def test_halts_at_the_end_of_a_tick_happen_also_when_a_parallel_halted_within_it(trace):
    scripts = {"c0": [F, S], "a0": [R], "a1": [R, S], "a3": [R], "a2": [R]}
    ticks = run("(par 3 (? c0 a0) (par 1 a1 a3) a2)", scripts, 2, trace)
    assert ticks[1] == (R, ["c0", "a1", "halt a3", "a2", "halt a0"])


# --- the Runner's public state ---------------------------------------------------------------


def leaves(**statuses):
    out = {}
    for name, status in statuses.items():
        out[name] = (lambda s=status: s) if name.startswith("c") else _action(status)
    return out


def _action(status):
    def fn():
        return status

    fn.halt = lambda: None
    return fn


@pytest.mark.parametrize("trace", [False, True])
def test_halted_nodes_are_listed_in_preorder_and_cleared_by_a_tick_without_halts(trace):
    # the memory Sequence (index 2) is appended after its running child a0 (index 3)
    calls = {"c0": [S, F, F]}

    def c0():
        return calls["c0"].pop(0)

    runner = Runner(
        parse("(-> c0 (->* a0 a1))"),
        {"c0": c0, **leaves(a0=R, a1=R)},
        conditions=["c0"],
        trace=trace,
    )
    assert runner.last_halted == [] and runner.last_trace == [] and runner.ticks == 0
    assert runner.tree == parse("(-> c0 (->* a0 a1))")
    runner.tick()
    assert runner.last_halted == [] and runner.ticks == 1
    runner.tick()
    assert runner.last_halted == [2, 3] and runner.ticks == 2
    runner.tick()
    assert runner.last_halted == [] and runner.ticks == 3


def test_reset_lists_what_it_halted_and_clears_the_trace():
    runner = Runner(parse("(par 2 a0 a1)"), leaves(a0=R, a1=R), trace=True)
    runner.tick()
    assert [i for i, _s in runner.last_trace] == [1, 2, 0]
    runner.tick()
    assert [i for i, _s in runner.last_trace] == [1, 2, 0]  # this tick's only
    runner.reset()
    assert runner.last_halted == [0, 1, 2] and runner.last_trace == []  # with the Parallel


def test_tracing_is_off_by_default():
    runner = Runner(parse("(-> c0 a0)"), leaves(c0=S, a0=R), conditions=["c0"])
    runner.tick()
    assert runner.last_trace == []


@pytest.mark.parametrize("trace", [False, True])
def test_leaf_errors_name_the_leaf_on_both_paths(trace):
    from evobt.bt import TreeError
    from evobt.bt.runner import ConditionRunningError, LeafResultError

    def make(fns):
        return Runner(parse("(-> c0 a0)"), fns, conditions=["c0"], trace=trace)

    with pytest.raises(TreeError, match="no callable for leaf 'a0'") as e:
        make({"c0": lambda: S})
    assert e.value.source == "runner"
    with pytest.raises(TypeError, match="leaf 'a0' maps to 3, which is not callable"):
        make({"c0": lambda: S, "a0": 3})
    running = make({"c0": lambda: R, "a0": lambda: S})
    with pytest.raises(
        ConditionRunningError,
        match=r"^condition 'c0' returned RUNNING; conditions must return SUCCESS/FAILURE "
        r"\(or True/False\)$",
    ):
        running.tick()
    for bad in ({"c0": lambda: None, "a0": lambda: S}, {"c0": lambda: S, "a0": lambda: "go"}):
        name = "c0" if bad["c0"]() is None else "a0"
        with pytest.raises(LeafResultError, match=f"leaf '{name}' returned"):
            make(bad).tick()


def test_a_failure_count_is_set_only_on_a_give_up_after_node():
    runner = Runner(
        parse("(? (give-up-after 2 (-> c0 a0)) a0)"),
        {"c0": lambda: F, "a0": lambda: S},
        conditions=["c0"],
    )
    runner.set_failure_count(1, 1)
    assert runner.failure_counts == {1: 1}
    with pytest.raises(KeyError, match="node 2 is not a give-up-after node"):
        runner.set_failure_count(2, 1)
