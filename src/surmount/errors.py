"""The typed error hierarchy.

Outcomes (a plan that does not exist, an executor that fails) are statuses, never exceptions.
Exceptions are for misuse: a wrong name, file, key or value. Each says what was wrong and what
would be accepted, in one line, so that the CLI can print it and exit with code 2.
"""

from __future__ import annotations

import difflib
from collections.abc import Iterable


class SurmountError(Exception):
    """Base class of every error Surmount raises on purpose."""


class ValidationError(SurmountError, ValueError):
    """A value that cannot be accepted (a domain that does not type-check, a bad number...)."""


class UnknownNameError(SurmountError, KeyError):
    """A name that is not registered; the message lists what is and suggests the closest."""

    def __init__(self, kind: str, name: str, known: Iterable[str]):
        self.kind = kind
        self.name = name
        self.known = sorted(known)
        super().__init__(self.__str__())

    def __str__(self) -> str:
        return f"unknown {self.kind} {self.name!r}{did_you_mean(self.name, self.known)} Known: {', '.join(self.known) or '(none)'}"


class ConfigError(SurmountError, ValueError):
    """A configuration key or value that is not accepted."""


class PDDLError(SurmountError):
    """A PDDL file that cannot be read: names the file, the line and the reason."""

    def __init__(self, reason: str, path: str | None = None, line: int | None = None):
        self.reason = reason
        self.path = path
        self.line = line
        where = path or "<string>"
        if line is not None:
            where += f":{line}"
        super().__init__(f"{where}: {reason}")


class MissingDependencyError(SurmountError, ImportError):
    """An optional dependency is missing; the message names the extra that installs it."""

    def __init__(self, what: str, extra: str):
        super().__init__(f"{what} is not installed; install it with: pip install 'surmount[{extra}]'")


def did_you_mean(name: str, known: Iterable[str]) -> str:
    """Return ``"; did you mean 'X'?"`` for the closest known name, or an empty string."""
    lowered = {k.lower(): k for k in known}
    close = difflib.get_close_matches(name.lower(), list(lowered), n=1, cutoff=0.5)
    return f"; did you mean {lowered[close[0]]!r}?" if close else "."
