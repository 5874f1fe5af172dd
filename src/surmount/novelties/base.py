"""The novelty API: named, registered, seeded, reversible changes to a world.

A novelty changes a world when applied and undoes exactly that when reverted: it saves what it
changes (robosuite's "modders" habit, STYLE.md). Its random draws come from its own generator,
seeded at construction, so the same seed gives the same scene. Novelties compose
(``"Obstacle+Lightoff"``): they apply in order and revert in reverse order.

To add one, subclass :class:`Novelty` (or :class:`LayoutNovelty` for Pick&Place props) and
register it; nothing in Surmount needs editing::

    from surmount.novelties import LayoutNovelty, register_novelty

    @register_novelty("Narrow", "the drop bin moved 10 cm toward the robot")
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
    local: ClassVar[bool] = True
    """Local (one operator breaks: learn a skill) or global (learn a control), §IV-A; a given label."""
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


class LayoutNovelty(Novelty):
    """A Pick&Place novelty expressed as a change of the scene layout (props, bin, door, light)."""

    def change(self, layout):  # pragma: no cover - abstract in spirit
        raise NotImplementedError

    def _apply(self, world) -> None:
        self._saved = world.env.layout
        world.env.set_layout(self.change(self._saved))

    def _revert(self, world) -> None:
        world.env.set_layout(self._saved)


class MJCFNovelty(Novelty):
    """A novelty that edits the MJCF model (adds or changes objects): :meth:`edit` receives the
    robosuite task model before compilation; applying and reverting recompile the simulator."""

    def edit(self, model) -> None:  # pragma: no cover - abstract in spirit
        raise NotImplementedError

    def _apply(self, world) -> None:
        world.env.model_editors.append(self.edit)
        world.rebuild()

    def _revert(self, world) -> None:
        world.env.model_editors.remove(self.edit)
        world.rebuild()


NOVELTIES: Registry[type[Novelty]] = Registry("novelty")


def register_novelty(name: str, description: str = ""):
    """Class decorator: register a :class:`Novelty` subclass under ``name``."""

    return NOVELTIES.class_decorator(name, description)


def parse_novelty_spec(spec: str) -> list[type[Novelty]]:
    """``"Obstacle+Lightoff"`` -> the registered classes; unknown names get a suggestion."""
    names = [n.strip() for n in spec.split("+")]
    if not spec.strip() or any(not n for n in names):
        raise ValidationError(f"bad novelty spec {spec!r}: names joined with '+', e.g. Obstacle+Lightoff")
    classes = [NOVELTIES.get(n) for n in names]
    if len(set(classes)) != len(classes):
        raise ValidationError(f"novelty spec {spec!r} names a novelty twice")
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
