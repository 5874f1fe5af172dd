"""Novelties: named, registered, seeded, reversible changes to a world, each of one family.

This package is the generic API only; a family's novelties live with the family
(e.g. :mod:`surmount.envs.pickplace.novelties`) and register themselves when ``surmount.envs`` is
imported.

``LayoutNovelty`` and ``MJCFNovelty``, Pick&Place's helper classes, lived here before they moved
to :mod:`surmount.envs.pickplace.novelties`; the old names still resolve, with a
:class:`DeprecationWarning`, and import the family only when asked for.
"""

import importlib
import warnings
from typing import TYPE_CHECKING

from surmount.novelties.base import NOVELTIES, Novelty, family_novelties, register_novelty
from surmount.novelties.spec import (
    NoveltySpec,
    apply_novelties,
    make_novelties,
    parse_novelty_spec,
    revert_novelties,
)

__all__ = [
    "NOVELTIES",
    "Novelty",
    "NoveltySpec",
    "apply_novelties",
    "family_novelties",
    "make_novelties",
    "parse_novelty_spec",
    "register_novelty",
    "revert_novelties",
]

_MOVED = {
    "LayoutNovelty": "surmount.envs.pickplace.novelties",
    "MJCFNovelty": "surmount.envs.pickplace.novelties",
}
"""Names that moved out of this package -> the module that has them now."""

if not TYPE_CHECKING:  # mypy keeps checking this module's names; a plug-in gets the shim

    def __getattr__(name: str):
        """The moved names (PEP 562): imported from their new module, lazily (the family's module
        imports this package), with a warning, the first time, that says where they are now."""
        if name not in _MOVED:
            raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
        warnings.warn(
            f"surmount.novelties.{name} has moved: import it from {_MOVED[name]} "
            "(the old name will be removed in a later release)",
            DeprecationWarning,
            stacklevel=2,
        )
        value = getattr(importlib.import_module(_MOVED[name]), name)
        globals()[name] = value  # once: ``from ... import`` asks twice (hasattr, then getattr)
        return value
