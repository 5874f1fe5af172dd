"""Plug-ins: modules that register novelties, agents or planners when imported.

A plug-in is named by a module name (``my_novelties``, found on ``sys.path`` or in the current
directory) or by a path to a ``.py`` file. :func:`load_plugins` imports them and returns a
:class:`PluginSpec` for each: where it was found, as absolute paths, so that a sweep's worker
processes and Ray tasks (which start in another directory, with another ``sys.path``) import the
same modules with :func:`import_plugins` before they look a novelty up by name.
"""

from __future__ import annotations

import importlib
import importlib.util
import sys
import traceback
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

from surmount.errors import ValidationError

ACCEPTED = "--plugin takes a module name (on sys.path or in the current directory) or a path to a .py file"


@dataclass(frozen=True)
class PluginSpec:
    """One plug-in module: its name and the file it was loaded from (``None``: an installed module)."""

    module: str
    path: str | None = None
    """Absolute path of a ``.py`` file loaded by path, or of the directory added to ``sys.path``."""
    by_file: bool = False


_LOADED: list[PluginSpec] = []


def load_plugins(refs: Iterable[str]) -> tuple[PluginSpec, ...]:
    """Import each plug-in (a module name or a ``.py`` path); raises :class:`ValidationError`."""
    specs = tuple(_resolve(ref.strip()) for ref in refs if ref.strip())
    import_plugins(specs)
    _LOADED.extend(s for s in specs if s not in _LOADED)
    return specs


def loaded_plugins() -> tuple[PluginSpec, ...]:
    """Every plug-in this process loaded, for the worker processes it starts."""
    return tuple(_LOADED)


def import_plugins(specs: Iterable[PluginSpec]) -> None:
    """Import plug-ins resolved by :func:`load_plugins` (again, in a worker); already imported: skipped."""
    for spec in specs:
        if spec.module in sys.modules:
            continue
        try:
            if spec.by_file:
                _import_file(spec.module, Path(spec.path or ""))
            else:
                if spec.path and spec.path not in sys.path:
                    sys.path.insert(0, spec.path)
                importlib.import_module(spec.module)
        except Exception as e:  # an error inside the plug-in: one line that names it, at file:line
            line = _plugin_line(e)
            if line is not None:
                raise ValidationError(f"plugin {line}: {type(e).__name__}: {e}") from None
            if isinstance(e, ImportError):
                raise ValidationError(f"cannot import plugin module {spec.module!r}: {e}") from None
            where = spec.path if spec.by_file else spec.module
            raise ValidationError(f"plugin {where}: {type(e).__name__}: {e}") from None


def _plugin_line(error: BaseException) -> str | None:
    """``file:line`` of the plug-in's own line that raised ``error`` (the deepest line of the
    first file the import ran, past importlib's frames), or of a syntax error; None if none."""
    if isinstance(error, SyntaxError) and error.filename:
        return f"{error.filename}:{error.lineno}"
    machinery = (__file__, importlib.__file__)
    # walk_tb, not extract_tb: the pddl parser may leave sys.tracebacklimit at 0 behind it
    frames = [
        (frame.f_code.co_filename, line)
        for frame, line in traceback.walk_tb(error.__traceback__)
        if frame.f_code.co_filename not in machinery and not frame.f_code.co_filename.startswith("<frozen")
    ]
    if not frames:
        return None
    plugin = frames[0][0]
    last = [line for name, line in frames if name == plugin][-1]
    return f"{plugin}:{last}"


def _resolve(ref: str) -> PluginSpec:
    """Where ``ref`` is: a ``.py`` file, a module on ``sys.path``, or a module in the current directory."""
    if ref.endswith(".py") or "/" in ref or "\\" in ref:
        path = Path(ref).expanduser().resolve()
        if path.is_dir():
            raise ValidationError(
                f"cannot import plugin {ref!r}: it is a directory, not a .py file ({ACCEPTED})"
            )
        if not path.is_file() or path.suffix != ".py":
            raise ValidationError(f"cannot import plugin {ref!r}: no such .py file ({ACCEPTED})")
        return PluginSpec(path.stem, str(path), by_file=True)
    try:
        found = importlib.util.find_spec(ref)
    except (ImportError, ValueError):
        found = None
    if found is not None:
        return PluginSpec(ref)
    cwd = Path.cwd()
    top = ref.split(".")[0]
    if (cwd / f"{top}.py").is_file() or (cwd / top / "__init__.py").is_file():
        return PluginSpec(ref, str(cwd))
    raise ValidationError(f"cannot import plugin module {ref!r}: No module named {ref!r} ({ACCEPTED})")


def _import_file(name: str, path: Path) -> None:
    if not path.is_file():
        raise ImportError(f"no such file {path}")
    spec = importlib.util.spec_from_file_location(name, path)
    if spec is None or spec.loader is None:
        raise ImportError(f"{path} is not a Python module")
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    try:
        spec.loader.exec_module(module)
    except BaseException:
        sys.modules.pop(name, None)
        raise
