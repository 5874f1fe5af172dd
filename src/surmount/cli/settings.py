"""``--set KEY=VALUE`` pairs: hyper-parameter overrides of ``adapt``, ``sequence`` and ``run --adapt``."""

from __future__ import annotations

import yaml

from surmount.errors import ConfigError


def set_overrides(pairs: list[str]) -> dict:
    """``--set`` pairs as a dict; a dotted key sets a key of a nested mapping
    (``residual_sac.gamma=0.9`` is ``residual_sac={gamma: 0.9}``), merged with the others."""

    out: dict = {}
    for pair in pairs:
        key, sep, value = pair.partition("=")
        path = [k.strip() for k in key.split(".")]
        if not sep or not all(path):
            raise ConfigError(f"--set takes KEY=VALUE (KEY.SUBKEY=VALUE for a nested one), got {pair!r}")
        nested: object = yaml.safe_load(value)
        for k in reversed(path[1:]):
            nested = {k: nested}
        merge_settings(out, {path[0]: nested}, where="--set ")
    return out


def merge_settings(base: dict, extra: dict, where: str = "") -> dict:
    """Merge ``extra`` into ``base`` (in place): nested mappings key by key, any other value
    replaced. A key set both as a value and as a mapping (``a=1 a.b=2``) is a :class:`ConfigError`."""

    for key, value in extra.items():
        old = base.get(key)
        if isinstance(old, dict) and isinstance(value, dict):
            merge_settings(old, value, f"{where}{key}.")
        elif isinstance(old, dict) != isinstance(value, dict) and key in base:
            raise ConfigError(
                f"{where}{key} is given both as a value and as a mapping of keys; give it one way"
            )
        else:
            base[key] = value
    return base
