"""The novelty spec: which registered novelties a run applies, parsed once where it enters.

A spec is written ``"Obstacle+Lightoff"`` (names joined with ``+``, applied in that order and
reverted in reverse order). :meth:`NoveltySpec.parse` looks each name up in a family's registry
once, at the edge (the CLI, a config file, a sweep's grid); from there on the configs carry the
value, and ``str(spec)`` gives the canonical text back (the registry's spelling), which is what
``config.yaml``, ``meta.json`` and ``summary.json`` hold. The empty spec is "no novelty".
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np

from surmount.errors import ConfigError, ValidationError
from surmount.novelties.base import NOVELTIES, Novelty


@dataclass(frozen=True)
class NoveltySpec:
    """The names of one family's registered novelties, in the order they apply; see the module
    docstring. Made by :meth:`parse`; ``NoveltySpec()`` is no novelty (and is falsy)."""

    names: tuple[str, ...] = ()

    SEPARATOR: ClassVar[str] = "+"

    def __post_init__(self) -> None:  # well formed even when built directly
        if any(not n or n != n.strip() or self.SEPARATOR in n for n in self.names):
            raise ValidationError(f"bad novelty names {self.names!r}: each a registered name, without '+'")
        if len({n.lower() for n in self.names}) != len(self.names):
            raise ValidationError(f"novelty spec {str(self)!r} names a novelty twice")

    @classmethod
    def parse(cls, text: str, family: str | None = None) -> NoveltySpec:
        """``"Obstacle+Lightoff"`` -> the spec of ``family``'s novelties (without a family, the names
        must be unambiguous). A blank text, an empty name, an unknown name (with a suggestion and
        the accepted names) or a name given twice is a one-line :class:`ValidationError`."""
        return cls(tuple(c.name for c in _lookup(text, family)))

    @classmethod
    def coerce(cls, value: Any, family: str | None, where: str = "novelty") -> NoveltySpec:
        """A config field's value as a spec: text parsed, None the empty spec, a spec as it is (its
        names looked up in ``family``: one made for another family is refused here, not in a run)."""
        if isinstance(value, NoveltySpec):
            value.classes(family)
            return value
        if value is None:
            return cls()
        if not isinstance(value, str):
            raise ConfigError(f"{where}: expected novelty names joined with '+', got {value!r}")
        return cls.parse(value, family)

    def __str__(self) -> str:
        return self.SEPARATOR.join(self.names)

    def __bool__(self) -> bool:
        return bool(self.names)

    @property
    def patterns(self) -> frozenset[str]:
        """The names as a set: the novelty pattern an agent is told (Q7 of §12: a supplied label)."""
        return frozenset(self.names)

    def to_config(self) -> str | None:
        """What a saved config holds: the canonical text, or null for no novelty."""
        return str(self) or None

    def classes(self, family: str | None = None) -> list[type[Novelty]]:
        """The registered classes of the names, in order."""
        return [NOVELTIES.get(n, family) for n in self.names]


def _lookup(text: str, family: str | None) -> list[type[Novelty]]:
    if not text.strip():
        raise ValidationError(
            f"empty novelty spec {text!r}: give one or more novelty names joined with '+' (see `surmount novelties`)"
        )
    names = [n.strip() for n in text.split(NoveltySpec.SEPARATOR)]
    if any(not n for n in names):
        raise ValidationError(f"bad novelty spec {text!r}: names joined with '+', e.g. Obstacle+Lightoff")
    classes = [NOVELTIES.get(n, family) for n in names]
    if len(set(classes)) != len(classes):
        raise ValidationError(f"novelty spec {text!r} names a novelty twice")
    return classes


def parse_novelty_spec(spec: str, family: str | None = None) -> list[type[Novelty]]:
    """``"Obstacle+Lightoff"`` -> the registered classes of ``family`` (or, without one, the
    unambiguous ones); unknown names get a suggestion."""
    return _lookup(spec, family)


def make_novelties(
    spec: NoveltySpec | str, seed: int | None = None, family: str | None = None
) -> list[Novelty]:
    """Instantiate a spec (text is parsed); each novelty gets its own generator, seeded from ``seed``."""
    classes = spec.classes(family) if isinstance(spec, NoveltySpec) else _lookup(spec, family)
    seeds = np.random.SeedSequence(seed).spawn(len(classes)) if seed is not None else None
    return [
        cls(int(seeds[i].generate_state(1)[0]) if seeds is not None else None)
        for i, cls in enumerate(classes)
    ]


def apply_novelties(
    world, spec: NoveltySpec | str, seed: int | None = None, family: str | None = None
) -> list[Novelty]:
    """Apply the novelties of ``spec`` to ``world`` in order; returns them (revert in reverse).

    The family is ``family`` or the world's ``family_name``; the spec's names are looked up there.
    """
    novelties = make_novelties(spec, seed, family or getattr(world, "family_name", None))
    for n in novelties:
        n.apply(world)
    return novelties


def revert_novelties(world, novelties: list[Novelty]) -> None:
    for n in reversed(novelties):
        n.revert(world)
