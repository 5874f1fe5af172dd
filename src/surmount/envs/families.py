"""Environment families for the agent CLI (``surmount run --env NAME``).

A family knows how to build its :class:`~surmount.world.World`, its pre-novelty executor library
and its simulator config. Gymnasium ids (``surmount/...``) are listed in :mod:`surmount.envs`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from surmount.registry import Registry


@dataclass(frozen=True)
class EnvFamily:
    name: str
    description: str
    config_cls: type
    make_world: Callable[[Any], Any]
    make_library: Callable[[], Any]
    initiation: Callable[[Any], Any]
    """I of a learned executor from the failure state (Q8 of §12)."""


def _pickplace_world(config):
    from surmount.envs.pickplace.world import PickPlaceWorld

    return PickPlaceWorld(config)


def _pickplace_library():
    from surmount.envs.pickplace.executors import scripted_library

    return scripted_library()


def _pickplace_initiation(state):
    from surmount.envs.pickplace.world import initiation_from_failure

    return initiation_from_failure(state)


def _pickplace_config_cls():
    from surmount.envs.pickplace.world import PickPlaceConfig

    return PickPlaceConfig


FAMILIES: Registry[EnvFamily] = Registry("environment")


def family(name: str) -> EnvFamily:
    """The family registered as ``name`` (case-insensitive), with a suggestion if unknown."""
    entry = FAMILIES.get(name)
    return entry() if callable(entry) and not isinstance(entry, EnvFamily) else entry


FAMILIES.register(
    "PickPlaceCan",
    lambda: EnvFamily(
        "PickPlaceCan",
        "RoboSuite Pick&Place Can, Kinova3 + OSC_POSITION, scripted pick/move/drop executors",
        _pickplace_config_cls(),
        _pickplace_world,
        _pickplace_library,
        _pickplace_initiation,
    ),
    "RoboSuite Pick&Place Can, Kinova3 + OSC_POSITION, scripted pick/move/drop executors",
)
