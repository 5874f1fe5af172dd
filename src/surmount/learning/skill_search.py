"""Skill-parameter search (issue 11, stage 2): the same plan, a different motion.

A family exposes its scripted executor of an operator with parameters
(:class:`~surmount.envs.family.ParametrisedExecutor`: Pick&Place's *move* has its transport height,
two via-points on the workspace's 0.05 m grid or at a known area, and a release offset). The search
asks Optuna's TPE sampler (a maintained black-box optimiser) for one parameter set per episode of
the operator MDP and tells it the episode's fitness (:func:`fitness`): 1 when β held, otherwise
minus the unmet literals of β and the detector's distances to its positive atoms.

**Start-up: near the nominal motion (default).** The pre-novelty executor worked until the
novelty; a repair usually changes few of its parameters. The first ``startup_trials`` trials keep
each parameter at its default with probability ``keep`` and draw it uniformly otherwise
(``startup="sparse"``), so that a repair in one or two parameters is not drowned by random values
of the others (a needle such as the release offset over a hole: 3 % of uniform draws). An ``anchor`` moves
that nominal point: the unified agent anchors a via-point at a location where stage 1 saw the
operator have an effect no operator of its domain has (under Door+Elevated, the activate area). Optuna's TPE
sampler, the same sampler as before, takes over after them. ``startup="uniform"`` is Optuna's own
random start-up (the first version).

Optuna's trials are data (parameters and values), so a run saves them as JSON and a resumed search
re-adds them (the sampler's own random state is not restored: a resumed search differs from an
uninterrupted one after the resume point, which only affects which parameters are tried next).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from surmount.envs.family import ParametrisedExecutor, SkillParameter
from surmount.executors.watch import beta_distance
from surmount.symbolic.atoms import Atom, Conjunction

STARTUPS = ("sparse", "uniform")
"""How the search's first trials are drawn (see the module doc)."""

MAX_DISTANCE_TERM = 1.0
"""A distance counts at most this much (a blinded detector's placeholder distances are large)."""


def fitness(world: Any, beta: Conjunction[Atom], succeeded: bool) -> float:
    """1.0 on success; else −(unmet literals of β) − Σ the detector's distances to β's positive atoms."""
    if succeeded:
        return 1.0
    return -beta_distance(world, beta, MAX_DISTANCE_TERM)


def _distribution(p: SkillParameter):
    import optuna  # lazy: optuna

    if p.choices:
        return optuna.distributions.CategoricalDistribution(p.choices)
    return optuna.distributions.FloatDistribution(p.low, p.high, step=p.step or None)


class SkillSearch:
    """Optuna ask/tell over one :class:`ParametrisedExecutor`'s parameters (see the module doc)."""

    def __init__(
        self,
        spec: ParametrisedExecutor,
        seed: int,
        startup_trials: int = 5,
        startup: str = "sparse",
        keep: float = 0.5,
        anchor: Mapping[str, Any] | None = None,
        explore_every: int = 0,
    ):
        import optuna  # lazy: optuna

        if startup not in STARTUPS:
            raise ValueError(f"unknown search start-up {startup!r}; expected one of {', '.join(STARTUPS)}")
        optuna.logging.set_verbosity(optuna.logging.WARNING)
        self.spec, self.startup, self.startup_trials, self.keep = spec, startup, startup_trials, keep
        self.explore_every = explore_every
        """After the start-up, every ``explore_every``-th trial is a near-nominal draw (0: none)."""
        self.anchor = dict(anchor or {})
        """Nominal values that replace the defaults in the sparse start-up (a lead of stage 1)."""
        self._rng = np.random.default_rng(seed)
        sampler = optuna.samplers.TPESampler(seed=seed, n_startup_trials=startup_trials, multivariate=True)
        self.study = optuna.create_study(direction="maximize", sampler=sampler)
        self._trial: Any = None
        self.history: list[tuple[dict[str, Any], float]] = []

    def _near_nominal(self) -> dict[str, Any]:
        """Each parameter at its default with probability ``keep``, else drawn uniformly."""
        out: dict[str, Any] = {}
        for p in self.spec.parameters:
            if p.active_if is not None and out.get(p.active_if[0]) != p.active_if[1]:
                continue
            if p.active_if is None and self._rng.random() < self.keep:
                out[p.name] = self.anchor.get(p.name, p.default)
            elif p.choices:
                out[p.name] = p.choices[int(self._rng.integers(len(p.choices)))]
            elif p.step:
                n = int(round((p.high - p.low) / p.step))
                out[p.name] = round(p.low + p.step * int(self._rng.integers(n + 1)), 6)
            else:
                out[p.name] = float(self._rng.uniform(p.low, p.high))
        return out

    def ask(self) -> dict[str, Any]:
        """The next parameters to try (inactive ones at their defaults)."""
        n = len(self.history)
        late = self.explore_every > 0 and n >= self.startup_trials
        if self.startup == "sparse" and (
            n < self.startup_trials
            or (late and (n - self.startup_trials) % self.explore_every == self.explore_every - 1)
        ):
            self.study.enqueue_trial(self._near_nominal())
        self._trial = self.study.ask()
        params: dict[str, Any] = {}
        for p in self.spec.parameters:
            if p.active_if is not None and params.get(p.active_if[0]) != p.active_if[1]:
                params[p.name] = p.default
            elif p.choices:
                params[p.name] = self._trial.suggest_categorical(p.name, list(p.choices))
            else:
                params[p.name] = self._trial.suggest_float(p.name, p.low, p.high, step=p.step or None)
        return params

    def tell(self, params: Mapping[str, Any], value: float) -> None:
        if self._trial is not None:
            self.study.tell(self._trial, value)
            self._trial = None
        self.history.append((dict(params), float(value)))

    def best(self) -> tuple[dict[str, Any], float] | None:
        return max(self.history, key=lambda h: h[1]) if self.history else None

    def restore(self, history: list[tuple[dict[str, Any], float]]) -> None:
        """Re-add saved trials (``history`` as :attr:`history` holds it)."""
        import optuna  # lazy: optuna

        dists = {p.name: _distribution(p) for p in self.spec.parameters}
        for params, value in history:
            active = {k: v for k, v in params.items() if self._active(k, params)}
            trial = optuna.trial.create_trial(
                params=active, distributions={k: dists[k] for k in active}, value=value
            )
            self.study.add_trial(trial)
            self.history.append((dict(params), float(value)))

    def _active(self, name: str, params: Mapping[str, Any]) -> bool:
        p = next(q for q in self.spec.parameters if q.name == name)
        return p.active_if is None or params.get(p.active_if[0]) == p.active_if[1]


def as_json(params: Mapping[str, Any]) -> dict[str, Any]:
    """Parameters with numpy scalars as plain numbers, rounded to 6 decimals (for JSON)."""
    out = {k: (v.item() if isinstance(v, np.generic) else v) for k, v in params.items()}
    # grid values as written (0.35, not 0.35000000000000003)
    return {k: round(v, 6) if isinstance(v, float) else v for k, v in out.items()}
