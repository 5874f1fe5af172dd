"""The reward term of PRM&ICM's imagination (prior-work-notes §6.4) and its goal vectors for HER.

:class:`GridPlanRewardMachine` is the plan reward machine on grid states: it feeds every detection
to an :class:`~surmount.learning.imagination.Imagination` and, at the resets of
:func:`~surmount.learning.reward_machine.imagination_reset`, follows the plan the imagination
finds in its learned domain. :class:`GoalGrid` reads the goal encoding's vectors as grid states
and goal conjunctions, for the machines of relabelled goals (``--prm_her``).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from typing import Any

import numpy as np

from surmount.errors import ValidationError
from surmount.learning.grid import GridConfig, GridState, GroundGridOperator
from surmount.learning.imagination import (
    Imagination,
    _state_from,
    _state_json,
    fluent_predicates,
    goal_of_conjunction,
    label_from,
    label_json,
)
from surmount.learning.reward_machine import PlanMachine, PlanMachineConfig, PlanRewardMachine
from surmount.symbolic.atoms import Atom, Conjunction
from surmount.symbolic.structs import Task


class GridPlanRewardMachine(PlanRewardMachine):
    """The plan reward machine on grid states, its plans imagined in the learned domain (§6.4).

    Every step feeds the detection to the :class:`Imagination` (the learner sees every abstract
    transition); at the resets of ``imagination_reset`` it plans from the reset state and the
    machine follows the new plan (no plan: −1 per step, −2 when ``required`` fails).
    """

    def __init__(
        self,
        env: Any,
        imagination: Imagination,
        detector: Callable[[], Any],
        config: PlanMachineConfig | None = None,
        goals: GoalGrid | None = None,
    ):
        her = config is not None and config.her
        if her and goals is None:
            raise ValidationError(
                "GridPlanRewardMachine with her=True needs goals (a GoalGrid of the goal encoding)"
            )
        super().__init__(
            env,
            required=imagination.spec.required,  # type: ignore[arg-type]
            config=config,
            ignore=imagination.spec.required.atoms(),
            imagine=self._imagine,  # type: ignore[arg-type]
            machine_for_goal=self._machine_for_goal if her else None,
            goal_state=goals.state_of if goals is not None else None,  # type: ignore[arg-type]
            goal_conjunction=goals.conjunction_of if goals is not None else None,
        )
        self.imagination = imagination
        self.goals = goals
        self._detector = detector
        self._step_state: GridState | None = None
        self.imagined_from: GridState | None = None
        """The reset state of the last imagination: relabelled goals are planned from there."""

    def _imagine(self, state: GridState) -> tuple[GroundGridOperator, ...] | None:
        self.imagined_from = state
        return self.imagination.plan(state)

    def _machine_for_goal(self, goal: Conjunction[Atom]) -> PlanMachine | None:
        """The machine of a relabelled goal: a plan from the last imagined reset state to it in
        the learned domain (its distance atoms as fluent ranges, as for β:
        :func:`spec_from_expected_effects`)."""
        if self.imagined_from is None:
            return None
        spec = goal_of_conjunction(goal, self._detector().table)
        return self.build(self.imagined_from, self.imagination.plan(self.imagined_from, spec))

    def compute_term(self, achieved_goal: Any, desired_goal: Any, infos: Any) -> Any:
        """With ``her``: :meth:`PlanRewardMachine.compute_term`'s values, computed once per
        distinct (achieved grid state, desired conjunction) of the batch (a few of them among
        hundreds of samples)."""
        if not self.config.her:
            return super().compute_term(achieved_goal, desired_goal, infos)
        assert self.goals is not None
        achieved = np.asarray(achieved_goal, dtype=np.float32)
        flat_a = achieved.reshape(-1, achieved.shape[-1])
        flat_d = np.broadcast_to(np.asarray(desired_goal, dtype=np.float32), achieved.shape).reshape(
            -1, achieved.shape[-1]
        )
        keys = np.concatenate([self.goals.achieved_keys(flat_a), self.goals.desired_keys(flat_d)], axis=1)
        rows, inverse = np.unique(keys, axis=0, return_inverse=True)
        values = np.array([self._value_of_key(r) for r in rows], dtype=np.float32)
        return values[np.asarray(inverse).ravel()].reshape(achieved.shape[:-1])

    def _value_of_key(self, row: np.ndarray) -> float:
        assert self.goals is not None
        n = self.goals.n
        return self._value(self.goals.state(row[:n]), self.goals.conjunction(row[n:]))

    def _state(self, info: Mapping[str, Any]) -> GridState:  # type: ignore[override]
        if self._step_state is not None:  # read once per step (term), used twice
            return self._step_state
        return self.imagination.sense(self._detector())

    def build(self, init: Any, plan: Any) -> PlanMachine | None:
        if plan is None:
            return None
        labels = self.imagination.labels(init, plan)
        return PlanMachine(labels, self.required, self.config)  # type: ignore[arg-type]

    def reset(self, **kwargs: Any) -> tuple[Any, dict[str, Any]]:
        obs, info = super().reset(**kwargs)
        self.imagination.start(self._state(info))
        return obs, info

    def term(self, obs: Any, action: Any, info: dict[str, Any]) -> float:
        self._step_state = self.imagination.sense(self._detector())
        try:
            self.imagination.observe(self._step_state)
            return super().term(obs, action, info)
        finally:
            self._step_state = None

    # ------------------------------------------------------------------ persistence

    def to_json(self) -> dict[str, Any]:
        m, start = self.machine, self.imagined_from
        return {
            "resets": self.resets,
            "machine": None if m is None else [label_json(x) for x in m.labels],  # type: ignore[arg-type]
            "imagined_from": None if start is None else _state_json(start),
        }

    def load_json(self, data: Mapping[str, Any], task: Task) -> None:
        self.resets = int(data["resets"])
        labels = data["machine"]
        machine = None
        if labels is not None:
            machine = PlanMachine(tuple(label_from(x, task) for x in labels), self.required, self.config)  # type: ignore[arg-type]
        self.set_machine(machine)
        start = data.get("imagined_from")
        self.imagined_from = None if start is None else _state_from(start, task)


class GoalGrid:
    """Goal vectors of a table detector's goal encoding (:mod:`surmount.goals`) read as grid
    states and goal conjunctions, for the machine of relabelled goals (``--prm_her``).

    An achieved goal is the detector's vector: its grid state is what :func:`grid_state` gives
    for that reading (the encoding's thresholds decide truth, distances become cells). A desired
    goal is the conjunction of the literals its mask names (as :func:`goal_decoders`). Keys: the
    same, as integer rows, so that a batch is decoded once per distinct row.
    """

    def __init__(self, encoding: Any, table: Any, atoms: Sequence[Atom], grid: GridConfig):
        keys = tuple(r.key for r in table.rows)
        if tuple(encoding.keys) != keys or len(atoms) != len(keys):
            raise ValidationError("GoalGrid: the goal encoding, the detector table and the atoms must agree")
        self.encoding, self.atoms, self.grid = encoding, tuple(atoms), grid
        self.n = len(keys)
        fluents = fluent_predicates(table)
        self.fluent = np.array([r.name in fluents for r in table.rows])
        self.cells = self.fluent & np.array([r.has_distance for r in table.rows])

    def achieved_keys(self, achieved: np.ndarray) -> np.ndarray:
        """(N, n) integers: cells of the distance fluents, truth (0/1) of every other row."""
        values = np.asarray(achieved, dtype=np.float32)[:, : self.n]
        truth = self.encoding.truth(values).astype(np.int64)
        # float64 as grid_state's float(value) // cell_m
        cells = np.clip(values.astype(np.float64) // self.grid.cell_m, 0, self.grid.max_cells)
        return np.where(self.cells, cells.astype(np.int64), truth)

    def desired_keys(self, desired: np.ndarray) -> np.ndarray:
        """(N, 2n) integers: the truth of each row and whether the mask names it."""
        d = np.asarray(desired, dtype=np.float32)
        truth = self.encoding.truth(d[:, : self.n]).astype(np.int64)
        return np.concatenate([truth, (d[:, self.n :] > 0.5).astype(np.int64)], axis=1)

    def state(self, key: np.ndarray) -> GridState:
        true, false, values = [], [], {}
        for atom, fluent, v in zip(self.atoms, self.fluent, key, strict=True):
            if fluent:
                values[atom] = int(v)
            elif v:
                true.append(atom)
            else:
                false.append(atom)
        return GridState.of(true, false, values)

    def conjunction(self, key: np.ndarray) -> Conjunction[Atom]:
        truth, mask = key[: self.n], key[self.n :]
        pos = frozenset(a for a, t, m in zip(self.atoms, truth, mask, strict=True) if m and t)
        neg = frozenset(a for a, t, m in zip(self.atoms, truth, mask, strict=True) if m and not t)
        return Conjunction(pos, neg)

    def state_of(self, achieved: np.ndarray) -> GridState:
        """The grid state of one achieved goal vector."""
        return self.state(self.achieved_keys(np.asarray(achieved)[None])[0])

    def conjunction_of(self, desired: np.ndarray) -> Conjunction[Atom]:
        """The conjunction of one desired goal vector."""
        return self.conjunction(self.desired_keys(np.asarray(desired)[None])[0])
