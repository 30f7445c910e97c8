"""Parallel, Repeat and Retry run as in BehaviorTree.CPP 4.x.

Parallel follows BT.CPP's ParallelNode (parallel_node.cpp): children are ticked in order and
the node decides as soon as the threshold is reached or out of reach (later children are not
ticked), children that finished are not ticked again until the node finishes, and when it
finishes it halts its children still RUNNING at once. Repeat/Retry run each iteration as a
fresh run of the child, as the N copies they are exported to."""

import pytest
from evobt.bt import FAILURE, RUNNING, SUCCESS, Runner, parse


class Script:
    """Scripted leaves: per name a list of statuses, one per call (the last one repeats)."""

    def __init__(self, **results):
        self.results = {k: list(v) if isinstance(v, list) else [v] for k, v in results.items()}
        self.calls = dict.fromkeys(results, 0)
        self.log: list[str] = []

    def leaf(self, name):
        def fn():
            self.log.append(name)
            seq = self.results[name]
            self.calls[name] += 1
            return seq[min(self.calls[name] - 1, len(seq) - 1)]

        fn.halt = lambda: self.log.append(f"halt:{name}")
        return fn


@pytest.fixture(params=[False, True], ids=["compiled", "traced"])
def run(request):
    def make(text, **results):
        tree = parse(text)
        script = Script(**results)
        leaves = {n: script.leaf(n) for n in results}
        return Runner(tree, leaves, trace=request.param), script

    return make


def test_parallel_decides_as_soon_as_the_threshold_is_reached(run):
    r, s = run("(par 1 c0 a4)", c0=SUCCESS, a4=RUNNING)
    assert r.tick() is SUCCESS
    assert s.log == ["c0"]  # a4 is never ticked


def test_parallel_fails_as_soon_as_success_is_out_of_reach(run):
    r, s = run("(par 2 a b c)", a=FAILURE, b=FAILURE, c=SUCCESS)
    assert r.tick() is FAILURE
    assert s.log == ["a", "b"]


def test_finished_parallel_halts_its_running_children_in_the_same_tick(run):
    r, s = run("(par 2 a2 a3)", a2=RUNNING, a3=FAILURE)
    assert r.tick() is FAILURE
    assert s.log == ["a2", "a3", "halt:a2"]
    assert r.last_halted == [1]
    s.log.clear()
    assert r.tick() is FAILURE
    assert s.log == ["a2", "a3", "halt:a2"]


def test_children_that_finished_are_not_ticked_again_while_running(run):
    r, s = run("(par 2 a b)", a=SUCCESS, b=[RUNNING, RUNNING, SUCCESS])
    assert r.tick() is RUNNING and s.log == ["a", "b"]
    s.log.clear()
    assert r.tick() is RUNNING and s.log == ["b"]
    s.log.clear()
    assert r.tick() is SUCCESS and s.log == ["b"]
    s.log.clear()
    # finished: the next tick starts afresh and ticks every child again
    assert r.tick() is SUCCESS and s.log == ["a", "b"]


def test_children_that_failed_or_succeeded_are_not_ticked_again_while_running(run):
    # a failure within the limit and a later success are both remembered, each in its own
    # child's slot: neither child is ticked again (nor counted twice) until the node finishes
    r, s = run("(par 2 a b c)", a=[FAILURE, SUCCESS], b=[RUNNING, SUCCESS], c=RUNNING)
    assert r.tick() is RUNNING and s.log == ["a", "b", "c"]
    s.log.clear()
    assert r.tick() is RUNNING and s.log == ["b", "c"]
    s.log.clear()
    assert r.tick() is RUNNING and s.log == ["c"]


def test_preempted_parallel_forgets_its_finished_children(run):
    r, s = run("(? c (par 2 a b))", c=[FAILURE, SUCCESS, FAILURE], a=SUCCESS, b=RUNNING)
    assert r.tick() is RUNNING and s.log == ["c", "a", "b"]
    s.log.clear()
    assert r.tick() is SUCCESS and s.log == ["c", "halt:b"]
    s.log.clear()
    assert r.tick() is RUNNING and s.log == ["c", "a", "b"]


def test_parallel_of_one_child_is_that_child(run):
    for status in (SUCCESS, FAILURE, RUNNING):
        r, s = run("(par 1 a)", a=status)
        assert r.tick() is status


def test_each_repeat_iteration_is_a_fresh_run_of_the_child(run):
    # iteration 1 ends with a3 (RUNNING since the last tick) preempted by a1: BT.CPP, running
    # the exported copies, halts a3 before iteration 2 starts the child afresh
    r, s = run("(repeat 2 (? a1 a3))", a1=[FAILURE, SUCCESS, FAILURE], a3=RUNNING)
    assert r.tick() is RUNNING and s.log == ["a1", "a3"]
    s.log.clear()
    assert r.tick() is RUNNING
    assert s.log == ["a1", "halt:a3", "a1", "a3"]
    assert r.last_halted == [3]


def test_each_retry_iteration_halts_what_the_failed_attempt_left_running(run):
    r, s = run("(retry 2 (-> a1 a3))", a1=[SUCCESS, FAILURE, SUCCESS], a3=RUNNING)
    assert r.tick() is RUNNING and s.log == ["a1", "a3"]
    s.log.clear()
    assert r.tick() is RUNNING
    assert s.log == ["a1", "halt:a3", "a1", "a3"]
