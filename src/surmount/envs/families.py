"""Transitional alias of :mod:`surmount.envs.family` (removed once every caller moved)."""

from surmount.envs.family import FAMILIES, EnvFamily, family

__all__ = ["FAMILIES", "EnvFamily", "family"]
