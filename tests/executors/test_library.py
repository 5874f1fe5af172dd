import numpy as np
import pytest

from surmount.errors import ValidationError
from surmount.executors import Executor, ExecutorLibrary, ExecutorStatus
from surmount.symbolic import Conjunction, State


class Idle:
    def reset(self, world, operator):
        pass

    def act(self, world):
        return np.zeros(4)


def ex(name, pattern=(), initiation=None):
    return Executor(name, "move", Idle(), novelty_pattern=frozenset(pattern), initiation=initiation)


def test_selection_prefers_overlap_then_generality_then_order(pickplace_task):
    lib = ExecutorLibrary(
        [ex("base"), ex("hole", ["Hole"]), ex("hole+door", ["Hole", "Door"]), ex("door", ["Door"])]
    )
    s = pickplace_task.init
    assert [x.name for x in lib.candidates("move", s, frozenset({"Door"}))] == [
        "door",
        "hole+door",
        "base",
        "hole",
    ]
    assert [x.name for x in lib.candidates("move", s)] == ["base", "hole", "door", "hole+door"]


def test_initiation_filters(pickplace_task):
    at_drop = pickplace_task.atom("at", "can", "drop")
    lib = ExecutorLibrary([ex("only-at-drop", initiation=Conjunction(frozenset({at_drop}))), ex("any")])
    assert [x.name for x in lib.candidates("move", pickplace_task.init)] == ["any"]
    assert [x.name for x in lib.candidates("move", State(frozenset({at_drop})))] == ["only-at-drop", "any"]


def test_duplicate_and_bad_values():
    lib = ExecutorLibrary([ex("a")])
    with pytest.raises(ValidationError, match="already in the library"):
        lib.add(ex("a"))
    with pytest.raises(ValidationError, match="max_steps"):
        Executor("b", "move", Idle(), max_steps=0)


class CountingWorld:
    """A tiny fake world: the expected effect appears after ``k`` steps."""

    def __init__(self, task, k, horizon=1000):
        self.task, self.k, self.horizon, self.n = task, k, horizon, 0
        self.atom = task.atom("at_gripper", "gripper", "drop")

    def detect(self):
        return State(frozenset({self.atom})) if self.n >= self.k else State()

    def step(self, action):
        self.n += 1

    @property
    def time_up(self):
        return self.n >= self.horizon

    @property
    def steps(self):
        return self.n


def test_executor_stops_as_soon_as_beta_holds(pickplace_task):
    op = pickplace_task.ground_operator("move", "pick", "drop", "gripper")
    beta = Conjunction(frozenset({pickplace_task.atom("at_gripper", "gripper", "drop")}))
    world = CountingWorld(pickplace_task, k=7)
    r = Executor("x", "move", Idle(), max_steps=50).execute(world, op, beta)
    assert r.status is ExecutorStatus.SUCCEEDED and r.steps == 7 and world.n == 7
    r = Executor("x", "move", Idle(), max_steps=5).execute(CountingWorld(pickplace_task, k=7), op, beta)
    assert r.status is ExecutorStatus.TIMED_OUT and r.steps == 5
    r = Executor("x", "move", Idle(), max_steps=50).execute(
        CountingWorld(pickplace_task, k=7, horizon=3), op, beta
    )
    assert r.status is ExecutorStatus.TIMED_OUT and r.reason == "episode time limit"
