"""A small named registry with "did you mean" errors, shared by planners, novelties and agents."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from typing import Generic, TypeVar

from surmount.errors import UnknownNameError, ValidationError

T = TypeVar("T")


class Registry(Generic[T]):
    """Maps names to entries (classes or factories). Lookup is case-insensitive."""

    def __init__(self, kind: str):
        self.kind = kind
        self._entries: dict[str, T] = {}
        self._descriptions: dict[str, str] = {}

    def register(self, name: str, entry: T, description: str = "", *, replace: bool = False) -> T:
        """Register ``entry`` under ``name``; re-registering a name needs ``replace=True``."""
        key = name.lower()
        if key in self._entries and not replace and self._entries[key] is not entry:
            raise ValidationError(f"{self.kind} {name!r} is already registered")
        self._entries[key] = entry
        self._names = {**getattr(self, "_names", {}), key: name}
        self._descriptions[key] = description
        return entry

    def class_decorator(self, name: str, description: str = "") -> Callable[[T], T]:
        """Class decorator: register the class under ``name`` and set its ``name`` and
        ``description`` (default: the first line of its docstring)."""

        def wrap(cls: T) -> T:
            cls.name = name  # type: ignore[attr-defined]
            cls.description = description or ((cls.__doc__ or "").strip().splitlines() or [""])[0]  # type: ignore[attr-defined]
            return self.register(name, cls, cls.description)  # type: ignore[attr-defined]

        return wrap

    def get(self, name: str) -> T:
        """Return the entry for ``name`` or raise :class:`UnknownNameError` with a suggestion."""
        try:
            return self._entries[name.lower()]
        except KeyError:
            raise UnknownNameError(self.kind, name, self.names()) from None

    def names(self) -> list[str]:
        """Registered names, in registration order, as they were spelled."""
        return [self._names[k] for k in self._entries]

    def description(self, name: str) -> str:
        self.get(name)
        return self._descriptions[name.lower()]

    def __contains__(self, name: object) -> bool:
        return isinstance(name, str) and name.lower() in self._entries

    def __iter__(self) -> Iterator[str]:
        return iter(self.names())

    def __len__(self) -> int:
        return len(self._entries)
