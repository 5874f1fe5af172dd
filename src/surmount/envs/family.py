"""The environment family: the one seam between the generic code and a domain.

Everything the agent, the learners, the harness and the CLI need to know about a domain comes from
its :class:`EnvFamily`: how to build its world and its scripted executors, the predicates a goal or
an initiation condition may name, the goal encoding, per-operator action constraints (the gripper
lock of Pick&Place's *move*), the reward constants, the novelty order of a sequence, its Gymnasium
ids and the simulator options the CLI offers. Nothing in ``agent/``, ``experiments/``, ``learning/``
or ``cli/`` names a domain.

A family registers itself with :func:`register_family`, lazily: the factory runs (and imports the
simulator) only when the family is first asked for::
    register_family("PointRooms", make_point_rooms_family, "a 2-D point robot between rooms")
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field, fields
from typing import Any

import numpy as np

from surmount.config import from_dict, to_dict
from surmount.goals import STEP_REWARD, SUCCESS_REWARD
from surmount.registry import Registry
from surmount.symbolic.atoms import Atom, Conjunction, State
from surmount.symbolic.structs import GroundOperator, Task


@dataclass(frozen=True)
class RewardConstants:
    """The sparse reward of the operator MDPs (§6.1: +1000 on success, -1 a step)."""

    success: float = SUCCESS_REWARD
    step: float = STEP_REWARD


@dataclass(frozen=True)
class ImaginationGoal:
    """What PRM&ICM's imagination plans toward for one operator, in the family's symbols (§3.5,
    §6.4); :mod:`surmount.learning.imagination` reads it into its grid spec, so the family imports
    no learner."""

    goal: Conjunction[Atom] = field(default_factory=Conjunction)
    """Boolean goal literals."""
    distances: Mapping[Atom, tuple[float, float]] = field(default_factory=dict)
    """Fluent goals: the distance (metres) within ``[lo, hi)``."""
    required: frozenset[Atom] = frozenset()
    """Atoms that must hold at every step, else the violation reward (Pick&Place *move*: the can
    grasped)."""
    generalisable: frozenset[str] = frozenset()
    """Objects the learner lifts to variables (§6.3)."""


@dataclass(frozen=True)
class CliOption:
    """A world-config field the CLI offers as ``--NAME`` (e.g. ``--robot``)."""

    field: str
    """The field of the family's config dataclass."""
    choices: tuple[str, ...] = ()
    """Accepted values (empty: any)."""
    help: str = ""
    many: bool = False
    """The flag takes a comma-separated list (``--objects can,milk``), given to the field as a list
    (each item one of ``choices``; the family's config validates them)."""


@dataclass(frozen=True)
class SkillParameter:
    """One searchable parameter of a scripted executor (skill-parameter search, issue 11 stage 2).

    Numeric (``low``..``high`` on a grid of ``step``; ``step=0``: continuous) or, with ``choices``,
    categorical. ``default`` is the value of the pre-novelty executor."""

    name: str
    default: Any
    low: float = 0.0
    high: float = 0.0
    step: float = 0.0
    choices: tuple[Any, ...] = ()
    active_if: tuple[str, Any] | None = None
    """Only searched when another parameter has this value (e.g. a via-point's x when ``via="grid"``)."""


@dataclass(frozen=True)
class ParametrisedExecutor:
    """A family's scripted executor of one operator, exposed with its parameters.

    ``make(name, params)`` builds the executor for ``{parameter name: value}`` (missing names take
    their defaults), so that the defaults give the pre-novelty behaviour exactly."""

    operator: str
    parameters: tuple[SkillParameter, ...]
    make: Callable[[str, Mapping[str, Any]], Any]
    control_parameters: tuple[SkillParameter, ...] = ()
    """Numeric parameters that only a per-step control sets (its policy's ``retune``), never the
    search: settings that help at one moment of a task and hurt at others, such as steering."""

    def defaults(self) -> dict[str, Any]:
        return {p.name: p.default for p in (*self.parameters, *self.control_parameters)}


def _nothing_held(operator: str) -> Mapping[int, float]:
    return {}


@dataclass(frozen=True)
class EnvFamily:
    """What a domain supplies to the generic code; see the module docstring."""

    name: str
    description: str
    config_cls: type
    """Frozen dataclass of the simulator settings (``world`` in run configs)."""
    make_world: Callable[..., Any]
    """``make_world(config, seed=None) -> World``."""
    make_library: Callable[[], Any]
    """The pre-novelty :class:`~surmount.executors.ExecutorLibrary` (scripted executors)."""
    initiation: Callable[[State], Conjunction[Atom]]
    """I of a learned executor from the failure state (Q8 of §12)."""
    goal_encoding: Callable[..., Any]
    """``goal_encoding(mode="mask", reward_success=..., reward_step=...) -> GoalEncoding``."""
    goal_predicates: tuple[str, ...] = ()
    """Predicate names a symbolic goal may name (the plan's vocabulary, lasting conditions)."""
    held_actions: Callable[[str], Mapping[int, float]] = _nothing_held
    """Per lifted operator name, the action components a learned policy does not control and
    their fixed values (Pick&Place's *move*: ``{3: 0.0}``, the gripper holds the can, §2.1)."""
    rewards: RewardConstants = RewardConstants()
    novelty_order: tuple[str, ...] = ()
    """The family's novelties in the order of a novelty sequence and of tables."""
    gym_ids: Mapping[str, tuple[dict[str, Any], str]] = field(default_factory=dict)
    """Gymnasium id -> (kwargs of :func:`surmount.envs.operator_mdp.make_env`, description)."""
    cli_options: tuple[CliOption, ...] = ()
    raw_goal: Callable[[Any, GroundOperator], tuple[np.ndarray, np.ndarray]] | None = None
    """(achieved, desired) raw-state goal of an operator, for the ``her`` baseline."""
    raw_goal_radius: float = 0.15
    raw_goal_dim: int = 3
    env_success: Callable[[Any, GroundOperator, State], bool | None] | None = None
    """The family's own success test of an operator (the original's ReachWrapper for *move*),
    used by learners with ``success="env"``; None where it has none (β then decides)."""
    default_operator: str | None = None
    """The operator whose MDP the ``...-Move-v0``-style ids and examples use."""
    parametrised: Mapping[str, ParametrisedExecutor] = field(default_factory=dict)
    """Per lifted operator, its scripted executor with searchable parameters (may be empty)."""
    imagination: Callable[[GroundOperator, Task], ImaginationGoal | None] | None = None
    """PRM&ICM's imagination goal of an operator (``imagination(operator, task)``; None, or a
    family without it: the operator's expected effects β)."""
    skill_options: Callable[[str], Sequence[Any]] | None = None
    """The executors a learned skill of a lifted operator chooses among (its options, seed §IV-A;
    ``skill_options(operator) -> [Executor]``, each run for the failed ground operator); None: the
    family has no learned skills."""
    one_world_per_process: bool = False
    """The simulator allows one world per process (MetaDrive's engine): an adaptation agent then
    trains in the harness's world, lent to it, instead of building its own."""

    def image_settings(self, size: tuple[int, int] | None = None) -> dict[str, Any]:
        """The world settings that make its :meth:`render` work (``render=True``) and give it
        ``size`` (width, height; ``image_size``), where the family's config has those fields: a
        family whose pictures need no renderer (Driving's matplotlib map) has no ``render``."""
        names = {f.name for f in fields(self.config_cls)}
        wanted: dict[str, Any] = {"render": True}
        if size is not None:
            wanted["image_size"] = [int(size[0]), int(size[1])]
        return {k: v for k, v in wanted.items() if k in names}

    def world(self, config: Any = None, seed: int | None = None, **overrides: Any) -> Any:
        """A world from a config dataclass, a dict of settings, or the defaults."""
        return self.make_world(self.config(config, **overrides), seed)

    def config(self, config: Any = None, **overrides: Any) -> Any:
        """The family's config from a dataclass, a dict or None, with ``overrides`` applied."""
        if isinstance(config, self.config_cls) and not overrides:
            return config
        base = to_dict(config) if isinstance(config, self.config_cls) else dict(config or {})
        return from_dict(self.config_cls, {**base, **overrides}, where="world")


FAMILIES: Registry[Callable[[], EnvFamily]] = Registry("environment")
_BUILT: dict[str, EnvFamily] = {}
_CLI_OPTIONS: dict[str, tuple[CliOption, ...]] = {}


def register_family(
    name: str,
    factory: Callable[[], EnvFamily],
    description: str = "",
    cli_options: tuple[CliOption, ...] = (),
) -> None:
    """Register a family under ``name``; ``factory`` builds it on first use. ``cli_options`` are
    declared here too, so that the CLI offers them without building the family."""
    FAMILIES.register(name, factory, description)
    _CLI_OPTIONS[name.lower()] = tuple(cli_options)


def family_cli_options(name: str) -> tuple[CliOption, ...]:
    """The CLI options of the family registered as ``name`` (without building it)."""
    FAMILIES.get(name)
    return _CLI_OPTIONS.get(name.lower(), ())


def family(name: str) -> EnvFamily:
    """The family registered as ``name`` (case-insensitive), with a suggestion if unknown."""
    factory = FAMILIES.get(name)
    key = name.lower()
    if key not in _BUILT:
        _BUILT[key] = factory()
    return _BUILT[key]


def family_names() -> list[str]:
    return FAMILIES.names()
