"""The observed selection's rule (win-stay, lose-shift over the record; I's specificity for the
untried), the record as data, and early failure detection (:class:`StallWatch`)."""

import numpy as np
import pytest

from surmount.agent import AgentConfig, PlanningAgent
from surmount.envs import family
from surmount.errors import ValidationError
from surmount.executors import Executor, ExecutorRecord, ExecutorStatus, ObservedSelection, StallWatch
from surmount.novelties import apply_novelties
from surmount.planning import make_planner
from surmount.symbolic import Conjunction, State
from tests.families.pointrooms import register

register()


class Idle:
    def reset(self, world, operator):
        pass

    def act(self, world):
        return np.zeros(3)


def ex(name, initiation=None, pattern=()):
    return Executor(name, "move", Idle(), initiation=initiation, novelty_pattern=frozenset(pattern))


@pytest.fixture
def states(pickplace_task):
    at = pickplace_task.atom("at", "can", "pick")
    held = pickplace_task.atom("grasped", "can")
    return State(frozenset({at})), State(frozenset({at, held})), Conjunction(frozenset({at}))


def _names(rule, state, xs):
    return [x.name for x in rule.rank("move", state, xs)]


def test_untried_executors_go_most_specific_first_then_newest(states):
    s, _, at = states
    rule = ObservedSelection(ExecutorRecord())
    scripted, older, newer = ex("scripted"), ex("older", at), ex("newer", at)
    assert _names(rule, s, [scripted, older, newer]) == ["newer", "older", "scripted"]


def test_win_stay_lose_shift(states):
    s, _, at = states
    record = ExecutorRecord()
    rule = ObservedSelection(record)
    a, b, c = ex("a"), ex("b", at), ex("c", at)
    record.add("a", "move", s, True)
    assert _names(rule, s, [a, b, c]) == ["a", "c", "b"]  # the last success first, then the untried
    record.add("a", "move", s, False)
    assert _names(rule, s, [a, b, c]) == ["c", "b", "a"]  # a failure goes behind the untried
    record.add("c", "move", s, False)
    record.add("b", "move", s, False)
    assert _names(rule, s, [a, b, c]) == ["a", "c", "b"]  # all failed: the longest-ago failure first
    record.add("b", "move", s, True)
    assert _names(rule, s, [a, b, c])[0] == "b"


def test_the_record_is_kept_per_context_and_per_operator(states):
    s, held, _ = states
    record = ExecutorRecord()
    record.add("a", "move", s, False)
    assert record.last("a", "move", s).succeeded is False
    assert record.last("a", "move", held) is None  # another situation
    assert record.last("a", "drop", s) is None
    only_at = ExecutorRecord(context=lambda state: [lit for lit in state.literals() if "(at " in lit])
    only_at.add("a", "move", s, False)
    assert only_at.last("a", "move", held).succeeded is False  # the context drops (grasped can)


def test_exhausted_means_every_executor_failed_here_last(states):
    s, _, _ = states
    record = ExecutorRecord()
    a, b = ex("a"), ex("b")
    record.add("a", "move", s, False)
    assert not record.exhausted("move", s, [a, b])  # b untried
    record.add("b", "move", s, False)
    assert record.exhausted("move", s, [a, b])
    record.add("a", "move", s, True)
    assert not record.exhausted("move", s, [a, b])


def test_the_record_is_data_that_reloads(states):
    s, held, _ = states
    record = ExecutorRecord()
    record.add("a", "move", s, False)
    record.add("b", "move", held, True)
    again = ExecutorRecord()
    again.load(record.to_json())
    assert again.to_json() == record.to_json() and len(again) == 2
    assert again.last("b", "move", held).succeeded and again.last("b", "move", held).index == 1
    with pytest.raises(ValidationError, match="a record trial is"):
        again.load([["a", "move", []]])


def test_the_ranking_never_reads_novelty_tags(states):
    s, _, at = states
    rule = ObservedSelection(ExecutorRecord())
    plain = [ex("a", at), ex("b")]
    tagged = [ex("a", at, ["Pillar"]), ex("b", pattern=["Mirror", "Gate"])]
    assert _names(rule, s, plain) == _names(rule, s, tagged) == ["a", "b"]


def test_agent_config_refuses_an_unknown_selection():
    with pytest.raises(ValidationError, match="selection must be one of label, observed"):
        AgentConfig(selection="oracle")
    with pytest.raises(ValidationError, match="stall_steps must be >= 0"):
        AgentConfig(stall_steps=-1)


def _pillar_move(stall_steps: int):
    """The scripted *move* under Pillar, which pushes against the pillar until its cap (60 steps)."""
    fam = family("PointRooms")
    world = fam.world()
    apply_novelties(world, "Pillar", seed=0)
    world.reset(0)
    op, _ = PlanningAgent(world, fam.make_library(), make_planner()).reach("move")
    move = next(x for x in fam.make_library() if x.operator == "move")
    beta = world.expected_effects(op)
    watch = StallWatch(world, beta, stall_steps) if stall_steps else None
    return move.execute(world, op, beta, watch=watch)


def test_a_stalled_executor_fails_early_and_one_that_progresses_does_not():
    capped = _pillar_move(0)
    assert capped.status is ExecutorStatus.TIMED_OUT and capped.steps == 60
    stalled = _pillar_move(8)
    assert stalled.status is ExecutorStatus.FAILED and "no progress toward β for 8 steps" in stalled.reason
    assert stalled.steps < 20
    # without the novelty the same watch lets the executor reach β
    fam = family("PointRooms")
    world = fam.world()
    world.reset(0)
    op, _ = PlanningAgent(world, fam.make_library(), make_planner()).reach("move")
    beta = world.expected_effects(op)
    move = next(x for x in fam.make_library() if x.operator == "move")
    assert move.execute(world, op, beta, watch=StallWatch(world, beta, 2)).succeeded


def test_the_agent_records_every_executor_run():
    fam = family("PointRooms")
    world = fam.world()
    apply_novelties(world, "Mirror", seed=0)
    agent = PlanningAgent(world, fam.make_library(), make_planner(), AgentConfig(stall_steps=5))
    agent.run_episode(0, seed=0)
    trials = agent.record.to_json()
    assert [t[0] for t in trials] == ["pick/scripted", "move/scripted"]
    assert [t[3] for t in trials] == [True, False]


def test_an_executor_blamed_for_a_lost_fact_is_recorded_as_failed():
    """Under Slip *move* reaches β but loses the token: the monitor blames it (a causal link), and
    the record must say it failed, or the observed selection would keep it first (and an online
    learner would never find the agent out of executors)."""
    fam = family("PointRooms")
    world = fam.world()
    apply_novelties(world, "Slip", seed=0)
    agent = PlanningAgent(world, fam.make_library(), make_planner(), AgentConfig(selection="observed"))
    result = agent.run_episode(0, seed=0)
    (impasse,) = result.impasses
    assert impasse.check == "causal_link" and impasse.operator.name == "move"
    last = agent.record.last("move/scripted", "move", impasse.state_before)
    assert last is not None and not last.succeeded
    here = agent.library.applicable("move", impasse.state_before)
    assert agent.record.exhausted("move", impasse.state_before, here)
