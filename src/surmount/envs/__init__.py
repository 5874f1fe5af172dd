"""Environment families, registered by name; their Gymnasium ids under the ``surmount/`` namespace.

Registration is cheap: a family's factory (and its simulator) is imported only when the family is
first asked for. The operator MDP of every family is :mod:`surmount.envs.operator_mdp`.
"""

from __future__ import annotations

import gymnasium as gym

from surmount.envs.driving.family import register as _register_driving
from surmount.envs.family import EnvFamily, family, family_names, register_family
from surmount.envs.pickplace import novelties as _pickplace_novelties  # noqa: F401  (registers the five)
from surmount.envs.pickplace.family import CLI_OPTIONS as _PICKPLACE_OPTIONS
from surmount.envs.pickplace.family import NAME as _PICKPLACE
from surmount.envs.pickplace.family import make_family as _make_pickplace

ENTRY = "surmount.envs.operator_mdp:make_env"

DEFAULT_FAMILY = _PICKPLACE
"""The family a command or a config uses when it names none: Pick&Place, the paper's domain."""

register_family(
    _PICKPLACE,
    _make_pickplace,
    "RoboSuite Pick&Place Can, Kinova3 + OSC_POSITION, scripted pick/move/drop executors",
    _PICKPLACE_OPTIONS,
)
_register_driving()  # cheap: MetaDrive is imported when a driving world is built (the `driving` extra)


def environments() -> dict[str, tuple[dict, str]]:
    """Every family's Gymnasium ids: id -> (kwargs of the entry point, description)."""
    out: dict[str, tuple[dict, str]] = {}
    for name in family_names():
        out.update(family(name).gym_ids)
    return out


def register_envs() -> None:
    """Register every family's ``surmount/...`` Gymnasium environments (idempotent)."""
    for env_id, (kwargs, _) in environments().items():
        if env_id not in gym.registry:
            gym.register(env_id, entry_point=ENTRY, kwargs=kwargs, disable_env_checker=True)


def environment_ids() -> list[str]:
    return list(environments())


__all__ = [
    "DEFAULT_FAMILY",
    "EnvFamily",
    "environment_ids",
    "environments",
    "family",
    "family_names",
    "register_family",
    "register_envs",
]
