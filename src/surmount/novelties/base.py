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

from surmount.errors import UnknownNameError, ValidationError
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
    breaks: ClassVar[tuple[str, ...] | None] = None
    """Operators this novelty is known to break (documentation and tests); ``()``: none on its own
    (it matters in a composition, as Driving's Mist does with Obstacle); None: not declared."""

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


class NoveltyRegistry:
    """Novelties keyed by (family, name): two families may each have an ``Obstacle``.

    A novelty registered without a family (``family = None``) belongs to every family. Looking a
    name up with a family finds that family's novelty (else a family-less one); without a family
    the name must be unambiguous.
    """

    ANY = "*"

    def __init__(self) -> None:
        self._by_family: dict[str, Registry[type[Novelty]]] = {}

    def _registry(self, family: str | None) -> Registry[type[Novelty]]:
        key = (family or self.ANY).lower()
        if key not in self._by_family:
            self._by_family[key] = Registry(f"{family} novelty" if family else "novelty")
        return self._by_family[key]

    def register(self, name: str, cls: type[Novelty], description: str = "") -> type[Novelty]:
        return self._registry(cls.family).register(name, cls, description)

    def unregister(self, name: str, family: str | None = None) -> None:
        """Forget a novelty of ``family`` (of every family without one): tests, plug-in reloads."""
        regs = [self._registry(family)] if family is not None else list(self._by_family.values())
        for reg in regs:
            reg._entries.pop(name.lower(), None)

    def families(self) -> list[str]:
        return [k for k in self._by_family if k != self.ANY.lower()]

    def get(self, name: str, family: str | None = None) -> type[Novelty]:
        """The novelty ``name`` of ``family`` (or of any family); a suggestion if unknown."""
        if family is not None:
            for reg in (self._registry(family), self._registry(None)):
                if name in reg:
                    return reg.get(name)
            raise UnknownNameError(f"{family} novelty", name, self.names(family))
        found = [reg.get(name) for reg in self._by_family.values() if name in reg]
        if len(found) > 1:
            owners = sorted(str(c.family) for c in found)
            raise ValidationError(
                f"novelty {name!r} exists in several families ({', '.join(owners)}); name the family (--env)"
            )
        if not found:
            raise UnknownNameError("novelty", name, self.names())
        return found[0]

    def names(self, family: str | None = None) -> list[str]:
        """Names of ``family``'s novelties (with the family-less ones), or of every novelty."""
        if family is not None:
            regs = [self._registry(family), self._registry(None)]
        else:
            regs = list(self._by_family.values())
        return list(dict.fromkeys(n for reg in regs for n in reg.names()))

    def description(self, name: str, family: str | None = None) -> str:
        cls = self.get(name, family)
        return self._registry(cls.family).description(name)

    def __contains__(self, name: object) -> bool:
        return any(name in reg for reg in self._by_family.values())

    def snapshot(self) -> dict[str, dict[str, Any]]:
        """The registry's entries, for :meth:`restore` (tests that register throw-away novelties)."""
        return {k: dict(r._entries) for k, r in self._by_family.items()}

    def restore(self, snapshot: dict[str, dict[str, Any]]) -> None:
        for k, reg in self._by_family.items():
            reg._entries = dict(snapshot.get(k, {}))


NOVELTIES = NoveltyRegistry()


def register_novelty(name: str, description: str = "", family: str | None = None):
    """Class decorator: register a :class:`Novelty` subclass under ``name`` (of ``family``; by
    default the class's own ``family`` attribute)."""

    def wrap(cls):
        if family is not None:
            cls.family = family
        cls.name = name
        cls.description = description or ((cls.__doc__ or "").strip().splitlines() or [""])[0]
        return NOVELTIES.register(name, cls, cls.description)

    return wrap


def family_novelties(family: str) -> list[str]:
    """The novelties of ``family`` (and those for any family), in registration order."""
    return NOVELTIES.names(family)
