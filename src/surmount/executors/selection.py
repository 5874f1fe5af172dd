"""Choosing among an operator's executors from what the agent observed, not from the novelty's label.

The paper's rule (§5.2, :meth:`ExecutorLibrary.candidates`) ranks the executors whose I holds by
the overlap of their novelty pattern with the novelty the agent is *told* (Q7: a supplied label).
A deployed robot is told nothing. :class:`ObservedSelection` ranks them from two things it has:

- **I**, as learned: an executor learned at an impasse holds the literals of the state it failed
  in (``EnvFamily.initiation``), so where I is more specific it was made for situations like this one;
- **the record** of this run (:class:`ExecutorRecord`): each executor's outcomes, keyed by the
  *context* of the state it started in (the family's stable literals; by default the whole
  detected state).

The rule is win-stay, lose-shift: an executor whose last try here succeeded is tried first (the
most recent success first); then those not yet tried here (the most specific I first, then the
newest); then those whose last try here failed, the longest ago first, since the world may have
changed back since. A novelty that comes or goes without notice shows as a failure of the executor
that served until then, and the next episode starts with another; within an episode the agent
tries the next candidate from where it is (:class:`~surmount.agent.PlanningAgent`).

Nothing here reads a novelty's name, class or parameters, nor an executor's ``novelty_pattern``.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from typing import Any

from surmount.errors import ValidationError
from surmount.executors.base import Executor
from surmount.symbolic.atoms import Conjunction, State

SELECTIONS = ("label", "observed")
"""``label``: the paper's rule, by the novelty the agent is told (§5.2); ``observed``:
:class:`ObservedSelection`."""



def check_selection(value: str, field: str = "selection") -> None:
    """Refuse a selection rule that is not one of :data:`SELECTIONS`, in one line."""
    if value not in SELECTIONS:
        raise ValidationError(f"{field} must be one of {', '.join(SELECTIONS)}, got {value!r}")


Context = frozenset[str]
ContextFn = Callable[[State], Iterable[str]]


def whole_state(state: State) -> list[str]:
    """The default context of a state: every literal the detector reports."""
    return state.literals()


def record_context(family: Any) -> ContextFn:
    """The context of a state for the record: the family's stable literals, those a learned
    executor's I is made of (``EnvFamily.initiation``), not the detector's fleeting readings."""

    def context(state: State) -> list[str]:
        conjunction = family.initiation(state)
        return state.literals() if conjunction is None else conjunction.literals()

    return context


@dataclass(frozen=True)
class Trial:
    """One executor run the agent observed: which executor, for which operator, where it started
    (the context of the state), whether it succeeded, and when (its index in the record)."""

    executor: str
    operator: str
    context: Context
    succeeded: bool
    index: int

    def to_json(self) -> list[Any]:
        return [self.executor, self.operator, sorted(self.context), self.succeeded]


class ExecutorRecord:
    """The outcomes of every executor run in this run, as data (:meth:`to_json`/:meth:`load`).

    ``context`` maps a detected state to the literals that say where an executor started; give the
    family's stable ones (``lambda s: fam.initiation(s).literals()``) where the detector also
    reports fleeting readings.
    """

    def __init__(self, context: ContextFn | None = None):
        self._context = context or whole_state
        self.trials: list[Trial] = []
        self._last: dict[tuple[str, str, Context], Trial] = {}

    def context(self, state: State) -> Context:
        return frozenset(self._context(state))

    def add(self, executor: str, operator: str, state: State, succeeded: bool) -> Trial:
        """Record a run of ``executor`` for ``operator`` that started in ``state``."""
        return self._add(executor, operator, self.context(state), succeeded)

    def _add(self, executor: str, operator: str, context: Context, succeeded: bool) -> Trial:
        trial = Trial(executor, operator, context, bool(succeeded), len(self.trials))
        self.trials.append(trial)
        self._last[(executor, operator, context)] = trial
        return trial

    def last(self, executor: str, operator: str, state: State) -> Trial | None:
        """The last run of ``executor`` for ``operator`` in the context of ``state`` (None: never)."""
        return self._last.get((executor, operator, self.context(state)))

    def exhausted(self, operator: str, state: State, executors: Sequence[Executor]) -> bool:
        """Whether every one of ``executors`` failed on its last try for ``operator`` here: nothing
        the agent has is left to try (an online learner then adapts)."""
        lasts = [self.last(x.name, operator, state) for x in executors]
        return all(t is not None and not t.succeeded for t in lasts)

    def to_json(self, start: int = 0) -> list[list[Any]]:
        """The trials from index ``start`` on, as JSON lists (:meth:`load` reads them back)."""
        return [t.to_json() for t in self.trials[start:]]

    def load(self, rows: Iterable[Sequence[Any]]) -> None:
        """Append trials written by :meth:`to_json` (a resumed run's record)."""
        for row in rows:
            if len(row) != 4:
                raise ValidationError(
                    f"a record trial is [executor, operator, context, succeeded], got {row!r}"
                )
            executor, operator, context, succeeded = row
            self._add(str(executor), str(operator), frozenset(map(str, context)), bool(succeeded))

    def __len__(self) -> int:
        return len(self.trials)


def specificity(executor: Executor) -> int:
    """How many literals its I names (0: applicable everywhere, or an I that is not a conjunction)."""
    i = executor.initiation
    return len(i) if isinstance(i, Conjunction) else 0


class ObservedSelection:
    """Ranks an operator's applicable executors from I and the record (module docstring)."""

    name = "observed"

    def __init__(self, record: ExecutorRecord):
        self.record = record

    def rank(self, operator: str, state: State, candidates: Sequence[Executor]) -> list[Executor]:
        """``candidates`` (executors of ``operator`` whose I holds in ``state``), best first."""
        return sorted(candidates, key=lambda x: self._key(operator, state, x))

    def _key(self, operator: str, state: State, x: Executor) -> tuple[int, ...]:
        last = self.record.last(x.name, operator, state)
        if last is None:
            return (1, -specificity(x), -x.order)
        if last.succeeded:
            return (0, -last.index)
        return (2, last.index, -specificity(x), -x.order)
