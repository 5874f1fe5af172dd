"""A detector declared as a table: each grounded predicate once, everything else derived.

A :class:`PredicateTable` lists a family's grounded predicates in vector order, each with its form
(a boolean, or a distance with the threshold below which it holds, or a value above which it
holds), whether a blinded sensor (the light off, a mist) masks it and to what, and whether a
symbolic goal may name it. The detector's vector order, the light-off masks and the goal encoding
(:mod:`surmount.goals`) all derive from the table, so a reorder cannot misalign them.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from surmount.errors import UnknownNameError, ValidationError
from surmount.goals import STEP_REWARD, SUCCESS_REWARD, GoalEncoding, PredicateSpec
from surmount.symbolic.atoms import Atom, State
from surmount.symbolic.structs import Task

MAX_DISTANCE = 10.0


@dataclass(frozen=True)
class PredicateRow:
    """One grounded predicate of a detector."""

    name: str
    args: tuple[str, ...] = ()
    threshold: float = 0.5
    """Holds when ``value < threshold`` (``below``) or ``value > threshold``."""
    below: bool = False
    has_distance: bool = False
    """The vector holds a distance (metres) or another graded value, not 0/1."""
    maskable: bool = False
    """A blinded detector reads ``masked_truth`` (and the matching value) for it."""
    masked_truth: bool = False
    goal: bool = True
    """A symbolic goal may name it."""

    @property
    def key(self) -> str:
        return f"{self.name}({','.join(self.args)})" if self.args else self.name

    def masked_value(self) -> float:
        if self.masked_truth:
            return 0.0 if self.below else 1.0
        return MAX_DISTANCE if self.below else 0.0

    def spec(self) -> PredicateSpec:
        return PredicateSpec(self.key, self.threshold, self.below, self.has_distance)


@dataclass(frozen=True)
class Readings:
    """One detection: truth values and the vector, in the table's order."""

    truth: tuple[bool, ...]
    vector: np.ndarray


class PredicateTable:
    """The rows of a detector, in vector order; see the module docstring."""

    def __init__(self, rows: Sequence[PredicateRow]):
        self.rows = tuple(rows)
        self.keys = tuple(r.key for r in self.rows)
        if len(set(self.keys)) != len(self.keys):
            raise ValidationError(f"a predicate table names a predicate twice: {self.keys}")
        self._index = {k: i for i, k in enumerate(self.keys)}
        self.masked = tuple(i for i, r in enumerate(self.rows) if r.maskable)

    def __len__(self) -> int:
        return len(self.rows)

    def index(self, key: str) -> int:
        try:
            return self._index[key]
        except KeyError:
            raise UnknownNameError("predicate", key, self.keys) from None

    def specs(self) -> tuple[PredicateSpec, ...]:
        return tuple(r.spec() for r in self.rows)

    def goal_encoding(
        self, mode: str = "mask", reward_success: float = SUCCESS_REWARD, reward_step: float = STEP_REWARD
    ):
        return GoalEncoding(self.specs(), mode=mode, reward_success=reward_success, reward_step=reward_step)

    def atoms(self, task: Task) -> tuple[Atom, ...]:
        return tuple(task.atom(r.name, *r.args) for r in self.rows)

    def goal_keys(self, names: Iterable[str] | None = None) -> tuple[str, ...]:
        """Keys a goal may name (optionally only of the predicate ``names``)."""
        allowed = None if names is None else set(names)
        return tuple(r.key for r in self.rows if r.goal and (allowed is None or r.name in allowed))

    def readings(self, values: Mapping[str, tuple[bool, float]], blinded: bool = False) -> Readings:
        """Truth and vector from ``{key: (truth, value)}`` (every key once), masked if ``blinded``."""
        if set(values) != set(self.keys):
            missing, extra = set(self.keys) - set(values), set(values) - set(self.keys)
            raise ValidationError(f"detector readings: missing {sorted(missing)}, unknown {sorted(extra)}")
        truth = [bool(values[k][0]) for k in self.keys]
        vec = np.array([min(float(values[k][1]), MAX_DISTANCE) for k in self.keys], dtype=np.float32)
        if blinded:
            for i in self.masked:
                truth[i] = self.rows[i].masked_truth
                vec[i] = self.rows[i].masked_value()
        return Readings(tuple(truth), vec)


class TableDetector:
    """A detector over a :class:`PredicateTable`: ``compute()`` gives ``{key: (truth, value)}``.

    Subclasses implement :meth:`compute` and :meth:`blinded`; states, vectors and goal literals
    follow from the table. Readings are cached on :meth:`cache_key` (e.g. the simulator time).
    """

    table: PredicateTable

    def __init__(self, task: Task):
        self.task = task
        self.atoms = self.table.atoms(task)
        self.key_of: dict[Atom, str] = dict(zip(self.atoms, self.table.keys, strict=True))
        self._cache_key: object = None
        self._cache: Readings | None = None

    def compute(self) -> Mapping[str, tuple[bool, float]]:
        raise NotImplementedError

    def blinded(self) -> bool:
        return False

    def landmarks(self) -> dict[str, list[float]]:
        """Where the static landmarks are, as the robot sees them now (none while blinded).

        A robot that has seen a landmark can remember it: :meth:`recall` then gives, while it is
        blinded, the rows it can still compute from its own body's pose. Default: no landmarks."""
        return {}

    def pose(self) -> dict[str, list[float]]:
        """The robot's own pose as it senses it blind (proprioception). Default: none."""
        return {}

    def recall(
        self, landmarks: Mapping[str, Sequence[float]], pose: Mapping[str, Sequence[float]] | None = None
    ) -> dict[str, tuple[bool, float]]:
        """``{key: (truth, value)}`` of the rows computed from the robot's pose (:meth:`pose`;
        None: now) and ``landmarks`` (remembered positions from :meth:`landmarks`), for use while
        blinded. Default: none."""
        return {}

    def cache_key(self) -> object:
        return None

    def readings(self) -> Readings:
        key = self.cache_key()
        if key is None or key != self._cache_key or self._cache is None:
            self._cache = self.table.readings(self.compute(), self.blinded())
            self._cache_key = key
        return self._cache

    def detect(self) -> State:
        r = self.readings()
        return State(frozenset(a for a, t in zip(self.atoms, r.truth, strict=True) if t))

    def vector(self) -> np.ndarray:
        return self.readings().vector

    def invalidate(self) -> None:
        self._cache_key, self._cache = None, None
