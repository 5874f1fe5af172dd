"""The plan reward machine (§6.4) on hand-computed rewards, its wrapper on a tiny real env, HER."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
from gymnasium import spaces

from surmount.detection import PredicateRow, PredicateTable
from surmount.envs.rewards import terms
from surmount.errors import ValidationError
from surmount.learning.reward_machine import (
    PlanMachine,
    PlanMachineConfig,
    PlanRewardMachine,
    goal_decoders,
    imagination_reset,
)
from surmount.symbolic.atoms import Atom, Conjunction, Object, Predicate, State, Type, Variable
from surmount.symbolic.structs import LiftedOperator

# ---------------------------------------------------------------------- a tiny line domain

CELL = Type("cell")
CELLS = [Object(f"c{i}", CELL) for i in range(4)]
AT = Predicate("at", (CELL,))
HOLDING = Predicate("holding")
UNLOCKED = Predicate("unlocked")
_F, _T = Variable("?from", CELL), Variable("?to", CELL)
MOVE = LiftedOperator(
    "move",
    (_F, _T),
    Conjunction(frozenset({AT.lifted(_F)})),
    frozenset({AT.lifted(_T)}),
    frozenset({AT.lifted(_F)}),
)
GRASP = LiftedOperator("grasp", (), add_effects=frozenset({HOLDING.lifted()})).ground(())
UNLOCK = LiftedOperator("unlock", (), add_effects=frozenset({UNLOCKED.lifted()})).ground(())
HELD = Conjunction(frozenset({HOLDING()}))


def move(i: int, j: int):
    return MOVE.ground((CELLS[i], CELLS[j]))


def at(i: int, *extra: Atom) -> State:
    return State(frozenset({AT(CELLS[i]), *extra}))


def moves(start: int, goal: int) -> list:
    return [move(i, i + 1) for i in range(start, goal)]


# Progress of label k among N: (k+1)(k+2) / (N(N+1)); reward -1 + 0.8 progress.
R3 = (-1 + 0.8 * 1 / 6, -1 + 0.8 * 3 / 6, -0.2)  # N = 3: -0.8667, -0.6, -0.2
R2 = (-1 + 0.8 * 1 / 3, -0.2)  # N = 2


def test_labels_are_partial_states_and_required_atoms_are_dropped():
    m = PlanMachine.from_plan(at(0), [GRASP, *moves(0, 3)], HELD)
    # grasp's label mentions holding() (the required condition) and is dropped, as §6.4 drops grasped(can)
    assert len(m) == 3
    assert m.labels[0] == Conjunction(frozenset({AT(CELLS[1])}), frozenset({AT(CELLS[0])}))
    assert m.labels[2].literals() == ["(at c3)", "(not (at c2))"]
    assert m.ltl().startswith("X((at c1) & (not (at c0))) && X(")
    # an explicit ignore set replaces the default
    kept = PlanMachine.from_plan(at(0), [GRASP, *moves(0, 3)], HELD, ignore=frozenset({AT(CELLS[3])}))
    assert [label.literals() for label in kept.labels][:1] == [["(holding)"]] and len(kept) == 3


def test_a_plan_that_does_not_apply_is_rejected():
    with pytest.raises(ValidationError, match="not applicable"):
        PlanMachine.from_plan(at(0), [move(1, 2)])


def test_progress_rewards_on_a_scripted_trajectory_monotonic_and_original():
    plan = [GRASP, *moves(0, 3)]
    h = HOLDING()
    trajectory = [at(1, h), at(2, h), at(1, h), at(1), at(2, h), at(3, h)]
    expected = {
        # back to c1: the monotonic machine stays on label 1 and c1 is not label >= 1 -> -1;
        # the original finds label 0 again (it never advances, quirk 6)
        True: [R3[0], R3[1], -1.0, -2.0, R3[1], R3[2]],
        False: [R3[0], R3[1], R3[0], -2.0, R3[1], R3[2]],
    }
    for monotonic, want in expected.items():
        m = PlanMachine.from_plan(at(0), plan, HELD, PlanMachineConfig(monotonic=monotonic))
        index, got = 0, []
        for s in trajectory:
            index, r = m.step(index, s)
            got.append(r)
        assert got == pytest.approx(want), monotonic


def test_a_lasting_early_label_stalls_the_original_machine_only():
    plan = [UNLOCK, *moves(0, 2)]  # labels: unlocked, at c1, at c2
    u = UNLOCKED()
    trajectory = [at(0, u), at(1, u), at(2, u)]
    for monotonic, want in {True: list(R3), False: [R3[0]] * 3}.items():
        m = PlanMachine.from_plan(at(0), plan, config=PlanMachineConfig(monotonic=monotonic))
        index, got = 0, []
        for s in trajectory:
            index, r = m.step(index, s)
            got.append(r)
        assert got == pytest.approx(want), monotonic


def test_violation_does_not_advance_the_machine():
    m = PlanMachine.from_plan(at(0), moves(0, 3), HELD)
    index, r = m.step(0, at(2))  # at c2 but not holding
    assert (index, r) == (0, -2.0)
    assert m.step(0, at(1, HOLDING())) == (0, pytest.approx(R3[0]))


def test_config_and_schedule():
    with pytest.raises(ValidationError, match="violation_reward"):
        PlanMachineConfig(violation_reward=-1.0)
    assert [n for n in range(40) if imagination_reset(n)] == [0, 3, 4, 6, 10, 18, 34]


# ---------------------------------------------------------------------- the wrapper on a real env


class LineEnv(gym.Env):
    """A robot on cells c0..c3 holding an object; a[0] moves, a[1] grasps (>0.5) or releases (<-0.5).

    Sparse reward: +1000 when at c3 (terminates), else -1. Reports its symbolic state in
    ``info["state"]`` unless ``report_state=False`` (then the wrapper asks ``world.detect()``).
    """

    def __init__(self, report_state: bool = True, goal_conditioned: bool = False):
        self.action_space = spaces.Box(-1.0, 1.0, (2,), dtype=np.float32)
        box = spaces.Box(0.0, 1.0, (5,), dtype=np.float32)
        goal = spaces.Box(0.0, 1.0, (10,), dtype=np.float32)  # surmount.goals: [values, mask]
        self.observation_space = (
            spaces.Dict({"observation": box, "achieved_goal": goal, "desired_goal": goal})
            if goal_conditioned
            else box
        )
        self.report_state, self.goal_conditioned = report_state, goal_conditioned
        self.world = self  # the wrapper's fallback: env.unwrapped.world.detect()
        self.pos, self.held = 0, True

    def detect(self) -> State:
        return at(self.pos, *([HOLDING()] if self.held else []))

    def _vec(self) -> np.ndarray:
        v = np.zeros(5, dtype=np.float32)
        v[self.pos], v[4] = 1.0, float(self.held)
        return v

    def _obs(self):
        if not self.goal_conditioned:
            return self._vec()
        achieved = ENCODING.achieved(self._vec(), GOAL_C3)
        return {"observation": self._vec(), "achieved_goal": achieved, "desired_goal": GOAL_C3.copy()}

    def _info(self) -> dict:
        return {"state": self.detect()} if self.report_state else {}

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        self.pos, self.held = 0, True
        return self._obs(), self._info()

    def step(self, action):
        a = np.asarray(action)
        self.pos = int(np.clip(self.pos + (a[0] > 0.5) - (a[0] < -0.5), 0, 3))
        self.held = bool(a[1] > 0.5) or (self.held and not a[1] < -0.5)
        success = self.pos == 3
        return self._obs(), 1000.0 if success else -1.0, success, False, self._info()

    def compute_reward(self, achieved_goal, desired_goal, info):
        return ENCODING.compute_reward(achieved_goal, desired_goal, info)


KEYS = ("at_c0", "at_c1", "at_c2", "at_c3", "holding")
ENCODING = PredicateTable([PredicateRow(k) for k in KEYS]).goal_encoding()
ATOMS = {**{f"at_c{i}": AT(CELLS[i]) for i in range(4)}, "holding": HOLDING()}
GOAL_C3 = ENCODING.goal({"at_c3": True})

RIGHT, LEFT, RELEASE, GRASP_ACTION = [1.0, 0.0], [-1.0, 0.0], [0.0, -1.0], [0.0, 1.0]


def plan_to_c3(state: State) -> list:
    start = next(i for i in range(4) if AT(CELLS[i]) in state)
    return moves(start, 3)


@pytest.mark.parametrize("report_state", [True, False])
def test_wrapper_rewards_on_a_scripted_episode(report_state):
    env = PlanRewardMachine(LineEnv(report_state), HELD, imagine=plan_to_c3)
    env.reset(seed=0)
    assert env.machine is not None and len(env.machine) == 3
    actions = [RIGHT, RIGHT, LEFT, RELEASE, GRASP_ACTION, RIGHT, RIGHT]
    # the -2 replaces the env's -1 (not a max); the machine stays on label 1 (c1 again: -1);
    # at c3 the env's +1000 wins the max
    want = [R3[0], R3[1], -1.0, -2.0, -1.0, R3[1], 1000.0]
    got, values = [], []
    for a in actions:
        _, r, terminated, _, info = env.step(np.array(a, dtype=np.float32))
        got.append(r)
        values.append(info["rewards"]["shaping/plan_machine"])
    assert got == pytest.approx(want)
    assert values[-1] == pytest.approx(-0.2) and terminated
    assert terms(env) == ["shaping/plan_machine"]


def test_wrapper_imagines_on_the_logarithmic_schedule():
    calls = []

    def imagine(state):
        calls.append(state)
        return plan_to_c3(state)

    env = PlanRewardMachine(LineEnv(), HELD, imagine=imagine)
    for _ in range(7):
        env.reset()
    assert len(calls) == 4  # resets 0, 3, 4, 6


def test_no_plan_gives_minus_one():
    env = PlanRewardMachine(LineEnv(), HELD, imagine=lambda s: None)
    env.reset()
    assert env.step(np.array(RIGHT))[1] == -1.0
    assert env.step(np.array(RELEASE))[1] == -2.0


def machine_for_goal(goal: Conjunction) -> PlanMachine | None:
    """The machine of "at c_k": the moves from c0 (the reset cell) to c_k; none for other goals."""
    cells = [a.objects[0] for a in goal.positive if a.predicate == AT]
    return PlanMachine.from_plan(at(0), moves(0, CELLS.index(cells[0])), HELD) if cells else None


def test_goal_decoders_read_states_and_conjunctions():
    goal_state, goal_conjunction = goal_decoders(ENCODING, ATOMS)
    assert goal_state(ENCODING.achieved(LineEnv._vec(_line(2, 1)))) == at(2, HOLDING())
    desired = ENCODING.goal({"at_c2": True, "holding": False})
    assert goal_conjunction(desired) == Conjunction(frozenset({AT(CELLS[2])}), frozenset({HOLDING()}))
    with pytest.raises(ValidationError, match="no atom given"):
        goal_decoders(ENCODING, {"at_c0": AT(CELLS[0])})


def test_her_recomputes_progress_for_relabelled_goals():
    goal_state, goal_conjunction = goal_decoders(ENCODING, ATOMS)
    calls = []

    def counted(goal):
        calls.append(goal)
        return machine_for_goal(goal)

    env = PlanRewardMachine(
        LineEnv(goal_conditioned=True),
        HELD,
        PlanMachineConfig(her=True),
        imagine=plan_to_c3,
        machine_for_goal=counted,
        goal_state=goal_state,
        goal_conjunction=goal_conjunction,
    )
    env.reset()
    g = {i: ENCODING.goal({f"at_c{i}": True}) for i in range(4)}
    achieved = np.stack(
        [ENCODING.achieved(LineEnv._vec(_line(p, h))) for p, h in [(1, 1), (2, 1), (1, 0), (1, 1)]]
    )
    desired = np.stack([g[2], g[2], g[2], g[3]])
    rewards = env.compute_reward(achieved, desired, [{}] * 4)
    # goal c2: labels (c1, c2), N = 2; goal c3: N = 3; not holding: -2; reached goal: +1000 wins
    assert rewards == pytest.approx([R2[0], 1000.0, -2.0, R3[0]])
    assert len(calls) == 2  # one plan per distinct symbolic goal
    # without her the stored online values are used
    plain = PlanRewardMachine(LineEnv(goal_conditioned=True), HELD, imagine=plan_to_c3)
    infos = [{"rewards": {"shaping/plan_machine": v}} for v in (-0.5, -0.5, -2.0, -0.5)]
    assert plain.compute_reward(achieved, desired, infos) == pytest.approx([-0.5, 1000.0, -2.0, -0.5])


def test_her_needs_its_callables():
    with pytest.raises(ValidationError, match="machine_for_goal"):
        PlanRewardMachine(LineEnv(), HELD, PlanMachineConfig(her=True))


def _line(pos: int, held: int) -> LineEnv:
    e = LineEnv()
    e.pos, e.held = pos, bool(held)
    return e
