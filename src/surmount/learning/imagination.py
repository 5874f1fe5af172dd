"""Imagination: the agent's high-level model of PRM&ICM (prior-work-notes §3.5, §6.3, §6.4).

While it trains, the agent turns every detection into a grid state (:func:`grid_state`: the
detector's booleans as booleans, its distances in 5 cm cells), and each abstract transition into
learned operators (:class:`~surmount.learning.operators.LiftedOperatorLearner`; the domain starts
with none). At the resets of :func:`~surmount.learning.reward_machine.imagination_reset` it plans
from the reset state to its goal *in that learned domain* (the numeric A* of
:mod:`~surmount.learning.grid_search`, measured faster than the STRIPS compilation, Q14). The plan's
partial states (each step's effects, as :class:`GridLabel`) are the labels of a plan reward machine,
and :class:`~surmount.learning.grid_machine.GridPlanRewardMachine` is the reward term that steps it.

The goal and the condition that must hold at every step come from an :class:`ImaginationSpec`:
the family's own (Pick&Place *move*: the original's ``at(can, drop)`` within one cell with the can
grasped; ``¬grasped(can)`` is the −2 violation), or, for a family without one, the failed
operator's expected effects β, with ``required`` empty. Everything read is what the robot senses.

Saved as data (STYLE habit 7): the abstract transitions in the order they were learned from, as
JSON; loading replays them through a fresh learner, which is deterministic.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from surmount.detection import MAX_DISTANCE
from surmount.envs.family import ImaginationGoal
from surmount.io import atomic_write_text
from surmount.learning.grid import (
    GridConfig,
    GridDomain,
    GridState,
    GridTask,
    GroundGridOperator,
    NumericCondition,
)
from surmount.learning.grid_search import solve_grid_task
from surmount.learning.operators import Constraint, LearnerConfig, LiftedOperatorLearner
from surmount.planning.base import PlanStatus
from surmount.symbolic.atoms import Atom, Conjunction
from surmount.symbolic.structs import GroundOperator, Task

# ---------------------------------------------------------------------- grid states of a detector


def fluent_predicates(table: Any) -> frozenset[str]:
    """Predicates read as fluents: those with a distance (or graded value) in some row."""
    return frozenset(r.name for r in table.rows if r.has_distance)


def grid_state(
    detector: Any,
    config: GridConfig,
    recalled: Mapping[str, tuple[bool, float]] | None = None,
    readings: Any = None,
) -> GridState:
    """The grid state of a :class:`~surmount.detection.TableDetector`'s current reading (§3.5).

    Rows of a fluent predicate give a value in cells (a row of it without a distance: 0 or 1);
    the other rows are booleans, true or known false. ``recalled``: readings that replace the
    detector's for their keys (:meth:`Imagination.sense`: remembered landmarks while blinded);
    ``readings``: an earlier reading of the detector's instead of its current one.
    """
    readings = readings if readings is not None else detector.readings()
    fluents = fluent_predicates(detector.table)
    true, false, values = [], [], {}
    recalled = recalled or {}
    for atom, row, truth, value in zip(
        detector.atoms, detector.table.rows, readings.truth, readings.vector, strict=True
    ):
        if row.key in recalled:
            truth, value = recalled[row.key][0], min(float(recalled[row.key][1]), MAX_DISTANCE)
        if row.name in fluents:
            values[atom] = config.to_cells(float(value)) if row.has_distance else int(truth)
        elif truth:
            true.append(atom)
        else:
            false.append(atom)
    return GridState.of(true, false, values)


def signature(task: Task, table: Any) -> GridDomain:
    """The learned domain's signature (no operators: all are learned, §3.5)."""
    fluents = fluent_predicates(table)
    d = task.domain
    return GridDomain(
        f"{d.name}-imagined",
        d.types,
        tuple(p for p in d.predicates if p.name not in fluents),
        tuple(p for p in d.predicates if p.name in fluents),
        d.constants,
    )


# ---------------------------------------------------------------------- labels and the goal


@dataclass(frozen=True)
class GridLabel(Constraint):
    """A partial grid state: atoms that hold, atoms that do not, fluent values (a machine label;
    the same shape as the learner's failed-transition constraint)."""

    def holds(self, state: GridState) -> bool:
        return self.reached(state)

    def atoms(self) -> frozenset[Atom]:
        return self.true | self.false | frozenset(f for f, _ in self.values)

    def literals(self) -> list[str]:
        return (
            sorted(map(str, self.true))
            + sorted(f"(not {a})" for a in self.false)
            + sorted(f"(= {f} {v})" for f, v in self.values)
        )

    def __bool__(self) -> bool:
        return bool(self.true or self.false or self.values)


@dataclass(frozen=True)
class ImaginationSpec:
    """What imagination plans toward, what the machine requires, which objects are lifted."""

    goal: Conjunction[Atom] = field(default_factory=Conjunction)
    """Boolean goal literals."""
    distances: Mapping[Atom, tuple[float, float]] = field(default_factory=dict)
    """Fluent goals: the distance (metres) within ``[lo, hi)``."""
    required: GridLabel = GridLabel()
    """Must hold at every step, else the violation reward (Pick&Place *move*: the can grasped)."""
    generalisable: frozenset[str] = frozenset()
    """Objects the learner lifts to variables (§6.3; default: the failed operator's arguments)."""

    @classmethod
    def of(cls, goal: ImaginationGoal) -> ImaginationSpec:
        """The spec of a family's :class:`~surmount.envs.family.ImaginationGoal`."""
        return cls(goal.goal, dict(goal.distances), GridLabel(goal.required), goal.generalisable)

    def numeric_goal(self, config: GridConfig) -> frozenset[NumericCondition]:
        out = set()
        for f, (lo, hi) in self.distances.items():
            cells_lo = config.to_cells(lo)
            cells_hi = (
                config.max_cells if math.isinf(hi) else max(cells_lo, math.ceil(hi / config.cell_m) - 1)
            )
            out.add(NumericCondition(f, cells_lo, min(cells_hi, config.max_cells)))
        return frozenset(out)


def spec_from_expected_effects(
    beta: Conjunction[Atom], table: Any, operator: GroundOperator
) -> ImaginationSpec:
    """A family without its own spec: plan toward β. A distance atom that must hold becomes its
    fluent below the row's threshold (above it for a row that holds above); booleans stay literals;
    a distance atom that must *not* hold is left out (leaving an area is implied by reaching
    another, and a conjunction of ranges on fluents that one learned operator moves one at a time
    makes the search grow by the product). Nothing is required."""
    goal = goal_of_conjunction(beta, table)
    return replace(goal, generalisable=frozenset(o.name for o in operator.objects))


def goal_of_conjunction(conjunction: Conjunction[Atom], table: Any) -> ImaginationSpec:
    """The imagination goal of a conjunction, as :func:`spec_from_expected_effects` reads β
    (nothing required, nothing lifted: only ``goal`` and ``distances`` are set)."""
    by_key = {r.key: r for r in table.rows}
    fluents = fluent_predicates(table)
    distances: dict[Atom, tuple[float, float]] = {}
    pos: set[Atom] = set()
    neg: set[Atom] = set()
    pairs = [(a, True) for a in conjunction.positive] + [(a, False) for a in conjunction.negative]
    for atom, wanted in pairs:
        if atom.predicate.name not in fluents:
            (pos if wanted else neg).add(atom)
            continue
        row = by_key.get(_key(atom))
        if not wanted or row is None or not row.has_distance:
            continue
        distances[atom] = (0.0, row.threshold) if row.below else (row.threshold, math.inf)
    return ImaginationSpec(Conjunction(frozenset(pos), frozenset(neg)), distances)


def _key(atom: Atom) -> str:
    args = ",".join(o.name for o in atom.objects)
    return f"{atom.predicate.name}({args})" if atom.objects else atom.predicate.name


# ---------------------------------------------------------------------- the model


@dataclass
class Imagination:
    """Learns operators from abstract transitions and plans in them; see the module docstring."""

    task: Task
    spec: ImaginationSpec
    signature: GridDomain
    grid: GridConfig = GridConfig()
    learner_config: LearnerConfig = LearnerConfig()
    max_expanded: int = 300
    """Search budget of one imagined plan, in A* expansions (reproducible; see ``grid_astar``)."""
    timeout_s: float = 30.0
    """Safety time limit of one plan (the original's Metric-FF limit)."""
    landmarks: bool = False
    """Remember where the detector saw its static landmarks (``TableDetector.landmarks``) and,
    while it is blinded, read the rows it recalls from them (the gripper's distance to each area
    of Pick&Place, from its own pose, with the light off). False: the blinded reading alone, the
    original's (the light-on operator then has no location)."""
    history: list[tuple[GridState, GridState, int]] = field(default_factory=list)
    plans: int = 0
    """Imagined plans found so far."""
    memory: dict[str, list[float]] = field(default_factory=dict)
    """The landmarks seen so far (with ``landmarks``), by name."""

    def __post_init__(self) -> None:
        self.learner = LiftedOperatorLearner(self.signature, self.spec.generalisable, self.learner_config)
        self._state: GridState | None = None
        self._steps = 0
        self._dark: tuple[GridState, Any, dict[str, list[float]]] | None = None
        """The last blind reading (its state, readings and the robot's pose), for :meth:`sense`."""

    def sense(self, detector: Any) -> GridState:
        """The grid state of ``detector``'s reading now (:func:`grid_state`); with ``landmarks``,
        what it sees of them is remembered and, while it is blinded, recalled."""
        if not self.landmarks:
            return grid_state(detector, self.grid)
        if not detector.blinded():
            seen = detector.landmarks()
            fresh = any(k not in self.memory for k in seen)
            self.memory.update(seen)
            dark, self._dark = self._dark, None
            if fresh and dark is not None and self._state == dark[0]:
                # Hindsight: the state before this one was read blind, but the robot knew its own
                # pose then; with the landmarks now in sight, it knows where it was among them
                # (the light-on transition's state before: the gripper in the switch's area).
                self._state = grid_state(detector, self.grid, detector.recall(self.memory, dark[2]), dark[1])
            return grid_state(detector, self.grid)
        state = grid_state(detector, self.grid, detector.recall(self.memory) if self.memory else None)
        self._dark = (state, detector.readings(), detector.pose())
        return state

    def start(self, state: GridState) -> None:
        """A new episode starts in ``state`` (no transition across a reset)."""
        self._state, self._steps = state, 0

    def observe(self, state: GridState) -> list[str]:
        """One environment step ended in ``state``; the operators learned or changed."""
        self._steps += 1
        if self._state is None:
            self.start(state)
            return []
        if state == self._state:
            return []
        before, steps = self._state, self._steps
        self.history.append((before, state, steps))
        self._state, self._steps = state, 0
        return self.learner.observe(before, state, steps)

    def goal_task(self, state: GridState, goal: ImaginationSpec | None = None) -> GridTask:
        """The learned domain's task from ``state`` to the spec's goal (or ``goal``'s)."""
        goal = goal or self.spec
        return GridTask(
            self.learner.domain(),
            self.task.objects,
            state,
            goal.goal,
            goal.numeric_goal(self.grid),
            self.grid.max_cells,
        )

    def plan(
        self, state: GridState, goal: ImaginationSpec | None = None
    ) -> tuple[GroundGridOperator, ...] | None:
        """A plan from ``state`` to the spec's goal (or ``goal``'s) in the learned domain, or None."""
        task = self.goal_task(state, goal)
        if task.goal_reached(state):
            return ()
        result = solve_grid_task(task, timeout_s=self.timeout_s, max_expanded=self.max_expanded)
        if result.status != PlanStatus.SOLVED:
            return None
        self.plans += 1
        return result.plan

    def labels(self, state: GridState, plan: Sequence[GroundGridOperator]) -> tuple[GridLabel, ...]:
        """Each step's partial state (its effects, fluents at their new values); labels that
        mention an atom of ``spec.required`` are dropped, as the original dropped ``grasped(can)``."""
        dropped = self.spec.required.atoms()
        out = []
        for op in plan:
            state = op.apply(state, self.grid.max_cells)
            values = tuple(sorted((e.fluent, state.value(e.fluent)) for e in op.numeric_effects))  # type: ignore[arg-type, misc]
            label = GridLabel(op.add_effects, op.delete_effects, values)  # type: ignore[arg-type]
            if label and not label.atoms() & dropped:
                out.append(label)
        return tuple(out)

    # ------------------------------------------------------------------ persistence (data)

    def to_json(self) -> dict[str, Any]:
        return {
            "transitions": [[_state_json(b), _state_json(a), n] for b, a, n in self.history],
            "plans": self.plans,
            "landmarks": self.memory,
        }

    def load_json(self, data: Mapping[str, Any]) -> None:
        """Replace the model by the one learned from ``data``'s transitions (replayed in order)."""
        self.learner = LiftedOperatorLearner(self.signature, self.spec.generalisable, self.learner_config)
        self.history = []
        for b, a, n in data["transitions"]:
            before, after = _state_from(b, self.task), _state_from(a, self.task)
            self.history.append((before, after, int(n)))
            self.learner.observe(before, after, int(n))
        self.plans = int(data.get("plans", 0))
        self.memory = {k: [float(x) for x in v] for k, v in (data.get("landmarks") or {}).items()}
        self._state, self._steps = None, 0

    def save(self, path: Path) -> None:
        atomic_write_text(path, json.dumps(self.to_json()))

    def load(self, path: Path) -> None:
        self.load_json(json.loads(path.read_text()))

    def domain_pddl(self) -> str:
        """The learned domain as PDDL 2.1 text (numeric fluents, action costs)."""
        return self.learner.domain().to_pddl()


def _state_json(s: GridState) -> dict[str, Any]:
    return {
        "true": sorted(map(str, s.true)),
        "false": sorted(map(str, s.false)),
        "values": [[str(f), v] for f, v in s.values],
    }


def _atom(text: str, task: Task) -> Atom:
    name, *args = text.strip("()").split()
    return task.atom(name, *args)


def _state_from(d: Mapping[str, Any], task: Task) -> GridState:
    return GridState.of(
        (_atom(a, task) for a in d["true"]),
        (_atom(a, task) for a in d["false"]),
        {_atom(f, task): int(v) for f, v in d["values"]},
    )


def label_json(label: GridLabel) -> dict[str, Any]:
    return _state_json(GridState(label.true, label.false, label.values))


def label_from(d: Mapping[str, Any], task: Task) -> GridLabel:
    s = _state_from(d, task)
    return GridLabel(s.true, s.false, s.values)


def imagination_for(family: Any, world: Any, operator: GroundOperator, **kw: Any) -> Imagination:
    """The imagination of an agent adapting ``operator`` in ``world``: the family's spec when it
    has one (``EnvFamily.imagination``), else β's."""
    table = world.detector.table
    make = getattr(family, "imagination", None)
    goal = make(operator, world.task) if make is not None else None
    if goal is None:
        spec = spec_from_expected_effects(world.expected_effects(operator), table, operator)
    else:
        spec = ImaginationSpec.of(goal)
    return Imagination(world.task, spec, signature(world.task, table), **kw)
