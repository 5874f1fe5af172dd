"""Small file helpers: output paths checked before the work, atomic writes (nothing is
half-written) and JSON lines."""

from __future__ import annotations

import json
import os
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import numpy as np

from surmount.errors import ValidationError


def unreadable_file(path: str | Path) -> str | None:
    """Why ``path`` cannot be read as a file (``"no such file"``, ``"is a directory, not a
    file"``), or None when it can."""
    p = Path(path)
    if p.is_dir():
        return "is a directory, not a file"
    return None if p.is_file() else "no such file"


def check_output_file(path: str | Path, option: str = "--out", suffix: str | None = None) -> Path:
    """``path`` as a file about to be written, checked before any work is done: a
    :class:`ValidationError` (one line) when it has not ``suffix``, is a directory, or lies where
    nothing can be written. Writability is probed (a temporary file created and removed in the
    nearest folder that exists): permission bits do not tell it for root or for ``/proc``."""
    p = Path(path)
    if p.is_dir():
        example = f", e.g. {p / ('out' + suffix)}" if suffix else ""
        raise ValidationError(f"{option} {p} is a directory; give a file path{example}")
    if suffix is not None and p.suffix.lower() != suffix:
        raise ValidationError(f"{option} must be a {suffix} file, got {str(path)!r}")
    folder = p.parent
    while not folder.exists() and folder != folder.parent:
        folder = folder.parent
    if not folder.is_dir():
        raise ValidationError(f"{option} {p}: {folder} is not a directory")
    try:
        fd, probe = tempfile.mkstemp(prefix=".surmount-probe-", dir=folder)
    except OSError as e:
        raise ValidationError(
            f"{option} {p}: cannot create a file in {folder} ({e.strerror or e}); give a path in a writable folder"
        ) from None
    os.close(fd)
    os.unlink(probe)
    return p


@contextmanager
def atomic_output(path: str | Path) -> Iterator[Path]:
    """A temporary path beside ``path`` (same suffix, for writers that read the format from it),
    renamed to ``path`` when the block ends and removed when it raises."""
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    fd, name = tempfile.mkstemp(prefix=f".{p.name}.", suffix=p.suffix, dir=p.parent)
    os.close(fd)
    tmp = Path(name)
    try:
        yield tmp
        os.replace(tmp, p)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def atomic_write_text(path: str | Path, text: str) -> None:
    """Write ``text`` to ``path`` via a temporary file and a rename, so a kill never leaves half a file."""
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{p.name}.", dir=p.parent)
    try:
        with os.fdopen(fd, "w") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, p)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def atomic_write_json(path: str | Path, data: Any) -> None:
    atomic_write_text(path, json.dumps(data, indent=2, sort_keys=False, default=_default) + "\n")


def _default(o: Any) -> Any:
    if isinstance(o, np.generic):
        return o.item()
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, Path):
        return str(o)
    raise TypeError(f"not JSON serialisable: {type(o).__name__}")


class JsonLines:
    """Append-only JSON-lines file; each record is flushed so a kill loses at most one line."""

    def __init__(self, path: str | Path, mode: str = "a"):
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._f = open(self.path, mode)  # noqa: SIM115 - kept open for the run

    def write(self, record: dict[str, Any]) -> None:
        self._f.write(json.dumps(record, default=_default) + "\n")
        self._f.flush()

    def close(self) -> None:
        self._f.close()

    def __enter__(self) -> JsonLines:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def read_jsonl(path: str | Path) -> list[dict[str, Any]]:
    """Read a JSON-lines file, ignoring a truncated last line (a killed writer)."""
    out = []
    for line in Path(path).read_text().splitlines():
        try:
            out.append(json.loads(line))
        except json.JSONDecodeError:
            continue
    return out
