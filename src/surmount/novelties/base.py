"""The novelty API: named, registered, seeded, reversible changes to a world.

A novelty changes a world when applied and undoes exactly that when reverted: it saves what it
changes (robosuite's "modders" habit, STYLE.md). Its random draws come from its own generator,
seeded at construction, so the same seed gives the same scene. Novelties compose
(``"Obstacle+Lightoff"``): they apply in order and revert in reverse order.

Each novelty belongs to one environment family (``family``); the registry lists them per family.
To add one, subclass :class:`Novelty` (or a family's helper class, e.g. Pick&Place's
:class:`~surmount.envs.pickplace.novelties.LayoutNovelty`) and register it; nothing in Surmount
needs editing::

    from surmount.envs.pickplace.novelties import LayoutNovelty
    from surmount.novelties import register_novelty

    @register_novelty("Narrow", "the drop bin moved 10 cm toward the robot", family="PickPlaceCan")
    class Narrow(LayoutNovelty):
        def change(self, layout):
            x, y, z = layout.bin2_pos
            return layout.replace(bin2_pos=(x - 0.10, y, z))
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from typing import Any, ClassVar

import numpy as np

from surmount.errors import ValidationError
from surmount.registry import Registry


class Novelty(ABC):
    """A reversible change to a world. Subclasses implement :meth:`_apply` and :meth:`_revert`."""

    name: ClassVar[str] = "novelty"
    description: ClassVar[str] = ""
    family: ClassVar[str | None] = None
    """The environment family it changes (None: any family whose world has what it touches)."""
    local: ClassVar[bool] = True
    """Local (one operator breaks: learn a skill) or global (learn a control), §IV-A; the given
    label of the paper's faithful dispatch (the unified agent finds the class by itself)."""
    breaks: ClassVar[tuple[str, ...]] = ()
    """Operators this novelty is known to break (documentation and tests)."""

    def __init__(self, seed: int | None = None):
        self.seed = seed
        self.rng = np.random.default_rng(seed)
        self.applied_to: Any = None

    def apply(self, world) -> None:
        """Change ``world``; saves what it changes so that :meth:`revert` restores it."""
        if self.applied_to is not None:
            raise ValidationError(f"novelty {self.name!r} is already applied")
        self._apply(world)
        self.applied_to = world

    def revert(self, world) -> None:
        """Undo :meth:`apply` exactly."""
        if self.applied_to is not world:
            raise ValidationError(f"novelty {self.name!r} is not applied to this world")
        self._revert(world)
        self.applied_to = None

    @abstractmethod
    def _apply(self, world) -> None: ...

    @abstractmethod
    def _revert(self, world) -> None: ...

    def state_dict(self) -> dict[str, Any]:
        """What a checkpoint needs to restore this novelty (its seed and generator state)."""
        return {"name": self.name, "seed": self.seed, "rng": self.rng.bit_generator.state}

    def __repr__(self) -> str:
        return f"{type(self).__name__}(seed={self.seed})"


NOVELTIES: Registry[type[Novelty]] = Registry("novelty")


def register_novelty(name: str, description: str = "", family: str | None = None):
    """Class decorator: register a :class:`Novelty` subclass under ``name`` (of ``family``; by
    default the class's own ``family`` attribute)."""

    def wrap(cls):
        if family is not None:
            cls.family = family
        return NOVELTIES.class_decorator(name, description)(cls)

    return wrap


def family_novelties(family: str) -> list[str]:
    """The novelties registered for ``family`` (and those for any family), in registration order."""
    key = family.lower()
    return [n for n in NOVELTIES.names() if (NOVELTIES.get(n).family or key).lower() == key]


def parse_novelty_spec(spec: str, family: str | None = None) -> list[type[Novelty]]:
    """``"Obstacle+Lightoff"`` -> the registered classes; unknown names get a suggestion, and with
    ``family`` a novelty of another family is refused."""
    names = [n.strip() for n in spec.split("+")]
    if not spec.strip() or any(not n for n in names):
        raise ValidationError(f"bad novelty spec {spec!r}: names joined with '+', e.g. Obstacle+Lightoff")
    classes = [NOVELTIES.get(n) for n in names]
    if len(set(classes)) != len(classes):
        raise ValidationError(f"novelty spec {spec!r} names a novelty twice")
    if family is not None:
        for cls in classes:
            if cls.family is not None and cls.family.lower() != family.lower():
                raise ValidationError(
                    f"novelty {cls.name!r} is of the {cls.family} family, not {family}; "
                    f"{family}'s novelties: {', '.join(family_novelties(family)) or 'none'}"
                )
    return classes


def make_novelties(spec: str, seed: int | None = None) -> list[Novelty]:
    """Instantiate a spec; each novelty gets its own generator, seeded from ``seed``."""
    seeds = np.random.SeedSequence(seed).spawn(len(parse_novelty_spec(spec))) if seed is not None else None
    return [
        cls(int(seeds[i].generate_state(1)[0]) if seeds is not None else None)
        for i, cls in enumerate(parse_novelty_spec(spec))
    ]


def apply_novelties(world, spec: str, seed: int | None = None) -> list[Novelty]:
    """Apply the novelties of ``spec`` to ``world`` in order; returns them (revert in reverse)."""
    novelties = make_novelties(spec, seed)
    for n in novelties:
        n.apply(world)
    return novelties


def revert_novelties(world, novelties: list[Novelty]) -> None:
    for n in reversed(novelties):
        n.revert(world)
