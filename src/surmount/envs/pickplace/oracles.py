"""Scripted oracles of the Pick&Place novelties of the action path (issue 33).

An oracle knows the novelty: it is a reference that shows the novelty solvable by a control, never
the adaptation agent. Each is the pre-novelty executor library with every action corrected before it
is sent (:class:`CorrectedPolicy`), by the inverse of what the novelty does to it (as Driving's
:func:`~surmount.envs.driving.executors.oracle_library` is its scripted controller with other
settings). The paper's five layout novelties have theirs in ``benchmarks/oracles.py``.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from surmount.envs.pickplace.executors import scripted_library
from surmount.envs.pickplace.novelties import FAMILY, RotatedFrame, WeakController, carrying, rotate_z
from surmount.executors.base import Executor, ExecutorLibrary
from surmount.novelties.spec import NoveltySpec
from surmount.symbolic.structs import GroundOperator

Correction = Callable[[object, np.ndarray], np.ndarray]
"""``correction(world, action) -> action``: what the oracle sends instead of ``action``."""


def unrotate(world, action: np.ndarray) -> np.ndarray:
    """:class:`RotatedFrame`'s inverse: while carrying, the translation pre-rotated by -120°
    (the nominal angle: the oracle does not know the novelty's ± 1° draw)."""
    if not carrying(world):
        return action
    out = np.array(action, dtype=np.float64)
    out[:3] = rotate_z(out[:3], -math.radians(RotatedFrame.ANGLE_DEG))
    return out


def amplify(world, action: np.ndarray) -> np.ndarray:
    """:class:`WeakController`'s inverse: the translation times 5, scaled back along its own
    direction where a component would pass 1 (so that the arm still moves straight)."""
    out = np.array(action, dtype=np.float64)
    delta = out[:3] / WeakController.FACTOR
    peak = float(np.max(np.abs(delta)))
    out[:3] = delta / peak if peak > 1.0 else delta
    return out


def invert_gripper(world, action: np.ndarray) -> np.ndarray:
    """:class:`GripperInverted`'s inverse: the gripper command negated."""
    out = np.array(action, dtype=np.float64)
    out[3:] = -out[3:]
    return out


@dataclass(frozen=True)
class OracleCorrection:
    """How the oracle of one novelty differs from the pre-novelty executors."""

    correct: Correction
    patience: int = 1
    """The executors' step limits (each phase's and the executor's) times this: under
    :class:`WeakController` a full command reaches a fifth of the old range, so the oracle's
    saturated phases (the 0.5 m transport) take up to three times as many steps as the
    pre-novelty ones."""


ORACLE_CORRECTIONS: dict[str, OracleCorrection] = {
    "RotatedFrame": OracleCorrection(unrotate),
    "WeakController": OracleCorrection(amplify, patience=3),
    "GripperInverted": OracleCorrection(invert_gripper),
}
"""The correction of each novelty that has one; a spec's corrections apply in reverse order of
its novelties (the inverse of a composition)."""


class CorrectedPolicy:
    """A policy whose actions pass through ``corrections`` (in order) before they are sent."""

    def __init__(self, policy, corrections: Sequence[Correction]):
        self.policy, self.corrections = policy, tuple(corrections)

    def reset(self, world, operator: GroundOperator) -> None:
        self.policy.reset(world, operator)

    def act(self, world):
        action = self.policy.act(world)
        if action is None or not isinstance(action, np.ndarray):
            return action
        for correct in self.corrections:
            action = correct(world, action)
        return action


def oracle_corrections(spec: NoveltySpec | str) -> list[OracleCorrection]:
    """The corrections for a novelty spec such as ``RotatedFrame+GripperInverted`` (text is parsed
    in this family's registry); parts without one (the layout novelties) add none."""
    names = spec.names if isinstance(spec, NoveltySpec) else NoveltySpec.parse(spec, FAMILY).names
    return [ORACLE_CORRECTIONS[n] for n in reversed(names) if n in ORACLE_CORRECTIONS]


def oracle_library(spec: NoveltySpec | str, max_steps: int = 500) -> ExecutorLibrary:
    """The scripted oracle for a novelty spec: the pre-novelty executors, corrected (and, where a
    correction asks, with longer step limits)."""
    corrections = oracle_corrections(spec)
    patience = max((c.patience for c in corrections), default=1)
    executors = []
    for e in scripted_library(max_steps):
        limit = getattr(e.policy, "PHASE_LIMIT", None)
        if limit is not None:
            e.policy.PHASE_LIMIT = limit * patience  # this instance's phases only
        policy = CorrectedPolicy(e.policy, [c.correct for c in corrections])
        executors.append(
            Executor(
                e.name.replace("/scripted", "/oracle"), e.operator, policy, max_steps=e.max_steps * patience
            )
        )
    return ExecutorLibrary(executors)
