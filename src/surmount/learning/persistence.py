"""Checkpoints of SB3 learners: replay buffers and random-number states as data (``.npz``), not
pickles, and the model read back so that the run goes on exactly.

A replay buffer is saved as its numpy arrays (only the filled rows) and its counters; it is loaded
into a freshly built buffer of the same configuration. Object arrays (HER's per-step ``infos``) are
not saved: Surmount's rewards do not read them. (SB3's own ``save_replay_buffer`` pickles the
buffer, which STYLE habit 7 rules out.)
"""

from __future__ import annotations

import json
import os
import random
from pathlib import Path
from typing import Any

import numpy as np
import torch

_SCALARS = ("pos", "full")


def save_buffer(buffer, path: Path) -> None:
    """Save ``buffer``'s arrays (filled part) and counters to ``path`` (npz), atomically."""
    arrays: dict[str, np.ndarray] = {}
    size = int(buffer.buffer_size)
    filled = size if buffer.full else int(buffer.pos)
    for name, value in vars(buffer).items():
        if isinstance(value, np.ndarray) and value.dtype != object:
            arrays[name] = _head(value, size, filled)
        elif isinstance(value, dict) and value and all(isinstance(v, np.ndarray) for v in value.values()):
            for key, v in value.items():
                arrays[f"{name}/{key}"] = _head(v, size, filled)
    meta = {k: int(getattr(buffer, k)) for k in _SCALARS}
    meta["filled"] = filled
    arrays["__meta__"] = np.frombuffer(json.dumps(meta).encode(), dtype=np.uint8)
    _savez_atomic(path, arrays)


def _head(a: np.ndarray, size: int, filled: int) -> np.ndarray:
    return a[:filled] if a.ndim and a.shape[0] == size else a


def load_buffer(buffer, path: Path) -> None:
    """Fill a freshly built ``buffer`` with what :func:`save_buffer` wrote."""
    with np.load(path, allow_pickle=False) as data:
        meta = json.loads(bytes(data["__meta__"]).decode())
        for key in data.files:
            if key == "__meta__":
                continue
            name, _, sub = key.partition("/")
            target = getattr(buffer, name)
            if sub:
                target = target[sub]
            value = data[key]
            if target.ndim and value.shape != target.shape:
                target[: value.shape[0]] = value
            else:
                target[...] = value
        # SB3 has no public setter of a buffer's counters but its pickle (load_replay_buffer)
        buffer.pos, buffer.full = meta["pos"], bool(meta["full"])


def save_rng(path: Path, extra: dict[str, Any]) -> None:
    """Save the python, numpy and torch generators, and those of ``extra`` objects' ``np_random``."""
    states: dict[str, Any] = {
        "python": _jsonable(random.getstate()),
        "numpy": _jsonable(np.random.get_state()),
        "extra": {k: _generator(obj).bit_generator.state for k, obj in extra.items()},
    }
    arrays = {
        "torch": torch.get_rng_state().numpy(),
        "__json__": np.frombuffer(json.dumps(states).encode(), dtype=np.uint8),
    }
    _savez_atomic(path, arrays)


def load_rng(path: Path, extra: dict[str, Any]) -> None:
    """Restore what :func:`save_rng` wrote (``extra``: the same names, the objects to restore)."""
    with np.load(path, allow_pickle=False) as data:
        states = json.loads(bytes(data["__json__"]).decode())
        torch.set_rng_state(torch.from_numpy(data["torch"].copy()))
    random.setstate(_tuples(states["python"]))
    kind, keys, pos, has_gauss, cached = states["numpy"]
    np.random.set_state((kind, np.array(keys, dtype=np.uint32), pos, has_gauss, cached))
    for k, obj in extra.items():
        _generator(obj).bit_generator.state = states["extra"][k]


def _generator(obj) -> np.random.Generator:
    gen = getattr(obj, "np_random", obj)
    if not isinstance(gen, np.random.Generator):
        raise TypeError(f"{type(obj).__name__} has no numpy Generator")
    return gen


def _jsonable(x):
    if isinstance(x, np.ndarray):
        return x.tolist()
    if isinstance(x, tuple | list):
        return [_jsonable(v) for v in x]
    if isinstance(x, np.generic):
        return x.item()
    return x


def _tuples(x):
    return tuple(_tuples(v) for v in x) if isinstance(x, list) else x


def _savez_atomic(path: Path, arrays: dict[str, np.ndarray]) -> None:
    path = Path(path)
    tmp = path.with_name(f".{path.name}.tmp.npz")
    np.savez(tmp, **arrays)
    os.replace(tmp, path)


def load_model(cls: Any, path: Path, env: Any, **kwargs: Any) -> Any:
    """``cls.load(path, env=env, **kwargs)`` (an SB3 algorithm) for a run that goes on: SB3's load
    seeds ``env`` again for its next reset, which an uninterrupted run has no pending seed for
    (the generators' states are restored from :func:`save_rng`'s file instead)."""
    model = cls.load(path, env=env, **kwargs)
    vec = model.get_env()
    # SB3 has no public way to drop the seed its load leaves pending for the VecEnv's next reset
    vec._seeds = [None] * vec.num_envs
    return model


def new_episode(model: Any) -> None:
    """The next ``model.learn`` starts with a fresh episode (``set_env``'s ``force_reset``)."""
    model.set_env(model.get_env(), force_reset=True)
