"""The plan reward machine of PRM&ICM (prior-work-notes §6.4, §11 quirk 6, Q11 of §12).

At some resets (:func:`imagination_reset`: resets 0 and ``2^i + 2``) the agent plans from the
reset state to the task goal in its *learned* domain. The plan becomes a sequence of labels
``σ_1 … σ_N``: label ``k`` is the *partial state* step ``k`` leads to, the conjunction of that
operator's effects (its add effects true, its delete effects false), nothing else. As in the
original, labels that mention an atom of the ``required`` condition are dropped (there: the ones
naming ``grasped(can)``; the scripted pick before the operator MDP already made them true), and so
are operators without effects (an empty label holds everywhere).

Reward of a step, for the detected symbolic state ``s`` (:class:`PlanMachine`):

- ``required`` does not hold in ``s`` → ``violation_reward`` (−2), whatever the env says;
- else, with ``k`` the matched label, ``−1 + 0.8 · Σ_{j=1}^{k+1} j / Σ_{j=1}^{N} j`` ∈ (−1, −0.2],
  or ``−1`` when no label holds (and when there is no plan);
- the term joins the environment's reward by ``max`` (§6.1), except for the violation, which
  replaces it.

Which label matches: the original searched from ``current_state_index`` but never advanced it
(quirk 6), so the *first* label that holds, from label 0, always won: once an early label's
effect (a door unlocked) lasted, the reward stopped rising. ``monotonic=True`` (the default, Q11)
keeps a machine state ``u`` per episode, matches the *furthest* label ``k ≥ u`` that holds and sets
``u = k``: the machine never goes back, staying on label ``u`` keeps its reward, and leaving it for
nothing further gives −1. A step that violates ``required`` does not advance the machine.
``monotonic=False`` is the original.

HER (``her=True``, the original's ``--prm_her``): a relabelled goal has its own plan, hence its own
machine. :meth:`PlanRewardMachine.compute_term` reads each desired goal as a conjunction of
literals (``goal_conjunction``), builds the machine of each distinct conjunction with the
builder's ``machine_for_goal`` (cached by conjunction, not by vector: relabelled goals carry
continuous distances, but only a few distinct symbolic goals; the cache is cleared at the next
imagination), reads the symbolic state of each achieved goal with ``goal_state``, and evaluates
it *without history*: the machine
state of a relabelled trajectory is unknown, so the progress of a relabelled transition is that of
the furthest label its achieved state satisfies (monotonic) or of the first (original), from label
0. On the episode's own goal this is never below the online value (it can be above it after the
agent fell back from a later label). Without ``her`` the stored online values are used.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Protocol

import gymnasium as gym
import numpy as np

from surmount.envs.rewards import RewardTerm
from surmount.errors import ValidationError
from surmount.symbolic.atoms import Atom, Conjunction, State
from surmount.symbolic.structs import GroundOperator

Plan = Sequence[GroundOperator]
GOAL_MACHINES_CAP = 1024
"""At most this many relabelled-goal machines are cached (the oldest goes first)."""
NOTHING_REQUIRED: Conjunction[Atom] = Conjunction()
"""The empty condition (always holds): a machine that never gives the violation reward."""


class Label(Protocol):
    """What a machine label (and its ``required`` condition) is: a test on a state, and its text.
    A :class:`Conjunction` on symbolic states, or a grid label on grid states
    (:mod:`surmount.learning.imagination`)."""

    def holds(self, state: Any) -> bool: ...

    def literals(self) -> list[str]: ...


def imagination_reset(n: int) -> bool:
    """True for the resets at which the original re-plans (§6.4): 0 and ``2^i + 2`` (3, 4, 6, 10 …)."""
    if n < 0:
        raise ValidationError(f"reset number must be >= 0, got {n}")
    m = n - 2
    return n == 0 or (m >= 1 and m & (m - 1) == 0)


@dataclass(frozen=True)
class PlanMachineConfig:
    """Reward constants and switches of the plan reward machine (defaults: §6.4 with Q11's fix)."""

    monotonic: bool = True
    """Advance the machine state monotonically (Q11); False: the original's first match (quirk 6)."""
    step_reward: float = -1.0
    """Reward when no label holds (and without a plan)."""
    progress_weight: float = 0.8
    """Reward at full progress is ``step_reward + progress_weight``."""
    violation_reward: float = -2.0
    """Reward when the ``required`` condition (the held object grasped) does not hold."""
    her: bool = False
    """Recompute the term for relabelled goals (``--prm_her``); see the module docstring."""

    def __post_init__(self) -> None:
        if not self.violation_reward < self.step_reward:
            # The violation replaces the env reward while every other value joins it by max;
            # combine() tells them apart by value, so the violation must lie below the machine's range.
            raise ValidationError(
                f"PlanMachineConfig.violation_reward ({self.violation_reward}) must be below "
                f"step_reward ({self.step_reward})"
            )
        if self.progress_weight < 0:
            raise ValidationError(
                f"PlanMachineConfig.progress_weight must be >= 0, got {self.progress_weight}"
            )


@dataclass(frozen=True)
class PlanMachine:
    """A plan's label sequence and its progress-shaped reward; see the module docstring."""

    labels: tuple[Label, ...]
    required: Label = NOTHING_REQUIRED
    config: PlanMachineConfig = PlanMachineConfig()

    @classmethod
    def from_plan(
        cls,
        init: State,
        plan: Plan,
        required: Conjunction[Atom] = NOTHING_REQUIRED,
        config: PlanMachineConfig | None = None,
        ignore: frozenset[Atom] | None = None,
    ) -> PlanMachine:
        """The machine of ``plan`` from ``init``; each step must be applicable in turn.

        Labels that mention an atom of ``ignore`` are dropped (default: the atoms of ``required``,
        as the original dropped those naming ``grasped(can)``).
        """
        state, labels = init, []
        dropped = (required.positive | required.negative) if ignore is None else ignore
        for i, op in enumerate(plan):
            if not op.applicable(state):
                raise ValidationError(
                    f"plan step {i} {op} is not applicable: {op.precondition.unsatisfied(state)} fails"
                )
            state = op.apply(state)
            label = op.effects
            if label and not ((label.positive | label.negative) & dropped):
                labels.append(label)
        return cls(tuple(labels), required, config or PlanMachineConfig())

    def __len__(self) -> int:
        return len(self.labels)

    def progress(self, k: int) -> float:
        """``Σ_{j=1}^{k+1} j / Σ_{j=1}^{N} j`` for the 0-based label ``k`` (1.0 at the last label)."""
        n = len(self.labels)
        return (k + 1) * (k + 2) / (n * (n + 1))

    def reward_of(self, k: int | None) -> float:
        """The reward of matching label ``k`` (None: no label holds)."""
        c = self.config
        return c.step_reward if k is None else c.step_reward + c.progress_weight * self.progress(k)

    def match(self, state: State, start: int = 0) -> int | None:
        """The label matched in ``state`` from label ``start``: the furthest (monotonic) or first."""
        held = [k for k in range(start, len(self.labels)) if self.labels[k].holds(state)]
        if not held:
            return None
        return held[-1] if self.config.monotonic else held[0]

    def step(self, index: int, state: State) -> tuple[int, float]:
        """One online step from machine state ``index``: the new machine state and the reward."""
        if not self.required.holds(state):
            return index, self.config.violation_reward
        k = self.match(state, index if self.config.monotonic else 0)
        new_index = k if (k is not None and self.config.monotonic) else index
        return new_index, self.reward_of(k)

    def evaluate(self, state: State) -> float:
        """The reward of ``state`` without history (relabelled goals, HER)."""
        if not self.required.holds(state):
            return self.config.violation_reward
        return self.reward_of(self.match(state, 0))

    def ltl(self) -> str:
        """The label sequence as the original's LTL text, ``X(σ_1) && … && X(σ_N)`` (documentation)."""
        return " && ".join(f"X({' & '.join(label.literals())})" for label in self.labels)


class PlanRewardMachine(RewardTerm):
    """The plan reward machine as a reward term (``shaping/plan_machine``), joined by ``max``.

    Args:
        env: the environment (its reward so far is the task's sparse reward).
        required: a conjunction that must hold at every step, else ``violation_reward``; given by
            the builder (for Pick&Place move: the can grasped), as this module names no domain.
        config: reward constants and switches.
        ignore: atoms whose labels are dropped (default: those of ``required``).
        imagine: ``imagine(reset_state) -> plan or None``, the plan from a reset state to the task
            goal in the learned domain; called at the resets :func:`imagination_reset` picks.
            Without it the machine is whatever :meth:`set_machine` last set.
        machine_for_goal: for ``her``: the machine of a (relabelled) symbolic goal, or None
            (e.g. planned from the last imagined reset state to that goal).
        goal_state: for ``her``: the symbolic state an achieved goal vector describes.
        goal_conjunction: for ``her``: the conjunction a desired goal vector specifies
            (:func:`goal_decoders` builds both from a goal encoding).

    The current symbolic state is ``info["state"]`` when the environment reports it, else
    ``env.unwrapped.world.detect()``.
    """

    key = "shaping/plan_machine"

    def __init__(
        self,
        env: gym.Env,
        required: Conjunction[Atom] = NOTHING_REQUIRED,
        config: PlanMachineConfig | None = None,
        ignore: frozenset[Atom] | None = None,
        imagine: Callable[[State], Plan | None] | None = None,
        machine_for_goal: Callable[[Conjunction[Atom]], PlanMachine | None] | None = None,
        goal_state: Callable[[np.ndarray], State] | None = None,
        goal_conjunction: Callable[[np.ndarray], Conjunction[Atom]] | None = None,
    ):
        super().__init__(env)
        self.required, self.ignore = required, ignore
        self.config = config or PlanMachineConfig()
        if self.config.her and None in (machine_for_goal, goal_state, goal_conjunction):
            raise ValidationError(
                "PlanRewardMachine with her=True needs machine_for_goal, goal_state and "
                "goal_conjunction (the machine of a relabelled goal, the state of an achieved goal "
                "vector and the conjunction of a desired one; see goal_decoders)"
            )
        self.imagine = imagine
        self.machine_for_goal = machine_for_goal
        self.goal_state = goal_state
        self.goal_conjunction = goal_conjunction
        self.machine: PlanMachine | None = None
        self.index = 0
        self.resets = 0
        self._goal_machines: dict[Conjunction[Atom], PlanMachine | None] = {}

    def set_machine(self, machine: PlanMachine | None) -> None:
        """Use ``machine`` from now on (None: no plan, reward −1); forgets the goal machines."""
        self.machine = machine
        self.index = 0
        self._goal_machines.clear()

    def build(self, init: State, plan: Plan | None) -> PlanMachine | None:
        """The machine of ``plan`` from ``init`` with this wrapper's condition and config."""
        if plan is None:
            return None
        return PlanMachine.from_plan(init, plan, self.required, self.config, self.ignore)

    def reset(self, **kwargs: Any) -> tuple[Any, dict[str, Any]]:
        obs, info = self.env.reset(**kwargs)
        if self.imagine is not None and imagination_reset(self.resets):
            state = self._state(info)
            self.set_machine(self.build(state, self.imagine(state)))
        self.resets += 1
        self.index = 0
        return obs, info

    def _state(self, info: Mapping[str, Any]) -> State:
        state = info.get("state")
        if isinstance(state, State):
            return state
        return self.env.unwrapped.world.detect()  # type: ignore[attr-defined]

    def term(self, obs: Any, action: np.ndarray, info: dict[str, Any]) -> float:
        state = self._state(info)
        if self.machine is None:
            # No plan: −1 (§6.4), still −2 when the condition fails (the grasp check is separate).
            ok = self.required.holds(state)
            return self.config.step_reward if ok else self.config.violation_reward
        self.index, value = self.machine.step(self.index, state)
        info["plan_machine/index"] = self.index
        return value

    def combine(self, reward: float, value: float) -> float:
        # Every machine value is >= step_reward > violation_reward, so the test is unambiguous.
        return value if value <= self.config.violation_reward else max(reward, value)

    def combine_batch(self, reward: np.ndarray, value: np.ndarray) -> np.ndarray:
        violated = value <= np.float32(self.config.violation_reward)
        return np.where(violated, value, np.maximum(reward, value))

    # ------------------------------------------------------------------ batched, for HER

    def compute_term(self, achieved_goal: np.ndarray, desired_goal: np.ndarray, infos: Any) -> np.ndarray:
        """Stored values, or with ``her`` the history-free value under each goal's own machine."""
        if not self.config.her:
            return super().compute_term(achieved_goal, desired_goal, infos)
        achieved = np.asarray(achieved_goal, dtype=np.float32)
        desired = np.asarray(desired_goal, dtype=np.float32)
        flat_a = achieved.reshape(-1, achieved.shape[-1])
        flat_d = np.broadcast_to(desired, achieved.shape).reshape(-1, achieved.shape[-1])
        out = np.array(
            [self._relabelled(a, d) for a, d in zip(flat_a, flat_d, strict=True)], dtype=np.float32
        )
        return out.reshape(achieved.shape[:-1])

    def _relabelled(self, achieved: np.ndarray, desired: np.ndarray) -> float:
        assert self.goal_state and self.goal_conjunction
        return self._value(self.goal_state(achieved), self.goal_conjunction(desired))

    def _value(self, state: Any, goal: Conjunction[Atom]) -> float:
        """The history-free value of ``state`` under the (cached) machine of ``goal``."""
        assert self.machine_for_goal
        if goal not in self._goal_machines:
            if len(self._goal_machines) >= GOAL_MACHINES_CAP:
                self._goal_machines.pop(next(iter(self._goal_machines)))  # the oldest
            self._goal_machines[goal] = self.machine_for_goal(goal)
        machine = self._goal_machines[goal]
        if machine is None:
            ok = self.required.holds(state)
            return self.config.step_reward if ok else self.config.violation_reward
        return machine.evaluate(state)


def goal_decoders(
    encoding: Any, atoms: Mapping[str, Atom]
) -> tuple[Callable[[np.ndarray], State], Callable[[np.ndarray], Conjunction[Atom]]]:
    """``(goal_state, goal_conjunction)`` for a :class:`~surmount.goals.GoalEncoding`.

    ``atoms`` maps each encoding key to the ground atom it stands for. ``goal_state(achieved)``:
    the atoms whose predicate is true by the encoding's thresholds (the mask is ignored: an
    achieved goal carries every value). ``goal_conjunction(desired)``: the atoms the mask
    specifies, positive where true and negative where false.
    """
    missing = [k for k in encoding.keys if k not in atoms]
    if missing:
        raise ValidationError(f"goal_decoders: no atom given for encoding key(s) {', '.join(missing)}")
    ordered = [atoms[k] for k in encoding.keys]
    n = encoding.n

    def goal_state(achieved: np.ndarray) -> State:
        truth = encoding.truth(np.asarray(achieved, dtype=np.float32)[:n])
        return State(frozenset(a for a, t in zip(ordered, truth, strict=True) if t))

    def goal_conjunction(desired: np.ndarray) -> Conjunction[Atom]:
        d = np.asarray(desired, dtype=np.float32)
        truth, mask = encoding.truth(d[:n]), d[n:] > 0.5
        pairs = [(a, bool(t)) for a, t, m in zip(ordered, truth, mask, strict=True) if m]
        return Conjunction(frozenset(a for a, t in pairs if t), frozenset(a for a, t in pairs if not t))

    return goal_state, goal_conjunction
