"""Read recorded transitions (JSON lines) for the operator learners.

Two line formats are accepted, one object per line:

* the agent's :class:`~surmount.agent.transitions.Transition` records:
  ``{"state_before": ["(at can pick)", ...], "operator": "(pick can pick gripper)", "state_after": [...], ...}``
* the looser one, for actions the domain does not know:
  ``{"state_before": [...], "action": "pick", "arguments": ["can", "pick", "gripper"], "state_after": [...]}``

Objects are resolved against a task when one is given (an unknown object is an error), else
typed from the predicate slots of a base domain they fill, else left untyped. Every error names
the file and the line.
"""

from __future__ import annotations

import json
from collections import defaultdict
from collections.abc import Iterable
from pathlib import Path

from surmount.errors import SurmountError, UnknownNameError, ValidationError
from surmount.io import unreadable_file
from surmount.learning.strips_learner import ObservedTransition
from surmount.symbolic.atoms import OBJECT, Atom, Object, Predicate, State, Type
from surmount.symbolic.structs import Domain, Task


class TraceError(SurmountError):
    """A trace file that cannot be read: names the file, the line and the reason."""

    def __init__(self, reason: str, path: str, line: int | None = None):
        self.reason, self.path, self.line = reason, path, line
        super().__init__(f"{path}{f':{line}' if line else ''}: {reason}")


def read_observations(
    paths: str | Path | Iterable[str | Path], *, domain: Domain | None = None, task: Task | None = None
) -> list[ObservedTransition]:
    """Every transition of the JSON-lines files ``paths``, in order."""
    paths = [paths] if isinstance(paths, (str, Path)) else list(paths)
    raw: list[tuple[str, int, dict]] = []
    for path in paths:
        p = Path(path)
        problem = unreadable_file(p)
        if problem is not None:
            raise TraceError(problem, str(path))
        for i, line in enumerate(p.read_text().splitlines(), 1):
            if line.strip():
                raw.append((str(path), i, _parse_line(line, str(path), i)))
    if task is not None:
        domain = task.domain
    resolver = _Resolver(raw, domain, task)
    return [resolver.observation(path, line, rec) for path, line, rec in raw]


def _parse_line(line: str, path: str, i: int) -> dict:
    try:
        rec = json.loads(line)
    except json.JSONDecodeError as e:
        raise TraceError(f"not a JSON object ({e.msg} at column {e.colno})", path, i) from None
    if not isinstance(rec, dict):
        raise TraceError("not a JSON object", path, i)
    for key in ("state_before", "state_after"):
        if not isinstance(rec.get(key), list) or not all(isinstance(x, str) for x in rec[key]):
            raise TraceError(f'{key!r} must be a list of literals such as "(at can pick)"', path, i)
    if "operator" in rec:
        if not isinstance(rec["operator"], str) or not rec["operator"].strip("() "):
            raise TraceError("'operator' must be text such as \"(pick can pick gripper)\"", path, i)
        name, *args = rec["operator"].strip().strip("()").split()
        rec["action"], rec["arguments"] = name, args
    elif not isinstance(rec.get("action"), str) or not isinstance(rec.get("arguments", []), list):
        raise TraceError("needs 'operator' (\"(name args)\") or 'action' with 'arguments'", path, i)
    rec.setdefault("arguments", [])
    return rec


def _split(literal: str) -> list[str]:
    return literal.strip().strip("()").lower().split()


class _Resolver:
    """Names -> typed objects and predicates, from a task, a domain, or the traces themselves."""

    def __init__(self, raw: list[tuple[str, int, dict]], domain: Domain | None, task: Task | None):
        self.domain, self.task = domain, task
        self.objects: dict[str, Object] = {}
        self.predicates: dict[str, Predicate] = {}
        if task is not None:
            self.objects = {o.name: o for o in task.all_objects}
        elif domain is not None:
            self.objects = {c.name: c for c in domain.constants} | self._infer_types(raw, domain)

    def _infer_types(self, raw, domain: Domain) -> dict[str, Object]:
        slot_types: dict[str, list[Type]] = defaultdict(list)
        for path, line, rec in raw:
            for lit in (*rec["state_before"], *rec["state_after"]):
                name, *args = _split(lit)
                pred = self._domain_predicate(name, path, line)
                if len(args) != pred.arity:
                    raise TraceError(
                        f"{lit} has {len(args)} argument(s); {name!r} takes {pred.arity}", path, line
                    )
                for a, t in zip(args, pred.types, strict=True):
                    slot_types[a].append(t)
            op = {o.name: o for o in domain.operators}.get(rec["action"].lower())
            if op is not None and len(op.parameters) == len(rec["arguments"]):
                for a, p in zip(rec["arguments"], op.parameters, strict=True):
                    slot_types[a.lower()].append(p.type)
            for a in rec["arguments"]:
                slot_types.setdefault(a.lower(), [])
        out = {}
        for name, types in slot_types.items():
            if name not in self.objects:
                out[name] = Object(name, _most_specific(name, types))
        return out

    def _domain_predicate(self, name: str, path: str, line: int) -> Predicate:
        assert self.domain is not None
        try:
            return self.domain.predicate(name)
        except UnknownNameError as e:
            raise TraceError(str(e), path, line) from None

    def object(self, name: str, path: str, line: int) -> Object:
        name = name.lower()
        if name in self.objects:
            return self.objects[name]
        if self.task is not None or self.domain is not None:
            raise TraceError(str(UnknownNameError("object", name, self.objects)), path, line)
        self.objects[name] = Object(name, OBJECT)
        return self.objects[name]

    def atom(self, literal: str, path: str, line: int) -> Atom:
        name, *args = _split(literal) or [""]
        if not name:
            raise TraceError(f"empty literal {literal!r}", path, line)
        objs = tuple(self.object(a, path, line) for a in args)
        if self.domain is not None:
            pred = self._domain_predicate(name, path, line)
        else:
            pred = self.predicates.setdefault(name, Predicate(name, tuple(OBJECT for _ in objs)))
        try:
            return pred(*objs)
        except ValidationError as e:
            raise TraceError(str(e), path, line) from None

    def observation(self, path: str, line: int, rec: dict) -> ObservedTransition:
        try:
            return ObservedTransition(
                State(frozenset(self.atom(x, path, line) for x in rec["state_before"])),
                rec["action"].lower(),
                tuple(self.object(a, path, line) for a in rec["arguments"]),
                State(frozenset(self.atom(x, path, line) for x in rec["state_after"])),
                int(rec.get("steps", 0)),
                bool(rec.get("succeeded", True)),
            )
        except ValidationError as e:
            raise TraceError(str(e), path, line) from None


def _most_specific(name: str, types: list[Type]) -> Type:
    if not types:
        return OBJECT
    best = types[0]
    for t in types[1:]:
        if t.is_subtype_of(best):
            best = t
        elif not best.is_subtype_of(t):
            raise ValidationError(f"object {name!r} fills slots of unrelated types {best} and {t}")
    return best
