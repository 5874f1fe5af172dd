"""Novelties: named, registered, seeded, reversible changes to a world, each of one family.

This package is the generic API only; a family's novelties live with the family
(e.g. :mod:`surmount.envs.pickplace.novelties`) and register themselves when ``surmount.envs`` is
imported.
"""

from surmount.novelties.base import (
    NOVELTIES,
    Novelty,
    apply_novelties,
    family_novelties,
    make_novelties,
    parse_novelty_spec,
    register_novelty,
    revert_novelties,
)

__all__ = [
    "NOVELTIES",
    "Novelty",
    "apply_novelties",
    "family_novelties",
    "make_novelties",
    "parse_novelty_spec",
    "register_novelty",
    "revert_novelties",
]
