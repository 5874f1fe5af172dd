"""Saving and loading executors of every kind: scripted, learned, nested (skills).

A saved executor is a folder with ``executor.json``; its ``type`` says who reads it back:

- ``scripted``: a family's pre-novelty executor, saved by reference (family and name);
- ``sequence``: a skill over options, each option's executor saved in ``options/<i>/``;
- ``parametrised``: a family's scripted executor with searched parameters (the family's
  ``parametrised`` entry rebuilds it from the saved parameter values);
- an adaptation agent's executor (the JSON names its ``agent``): a policy in the learning
  library's own format plus the sidecar (:func:`save_policy_executor`), read by the loader that
  ``surmount.learning`` registers.

``surmount run --executor DIR`` loads any of them.

**Another task's objects.** A run records the objects of the task its executor was learned in
(:func:`record_task_objects`: ``task_objects`` in ``executor.json``). Loaded into a task that lacks
some of them (the can's repair for the milk), each missing object is bound by analogy to the one
object of the same type that the new task has and the old one had not: the executor's I is read
relative to that object (``(at can pick)`` becomes ``(at milk pick)``), and its policy reads its
operator's arguments anyway. A missing object with no such partner, or several, is an error that
names them.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import Any

from surmount.errors import ValidationError
from surmount.executors.base import Executor
from surmount.executors.skills import SequencePolicy
from surmount.io import atomic_write_json
from surmount.symbolic.atoms import Conjunction, State
from surmount.symbolic.structs import Task

Loader = Callable[[Path, dict, Task, Any], Executor]
LOADERS: dict[str, Loader] = {}
Saver = Callable[[Executor, Path], None]
SAVERS: dict[str, Saver] = {}


def register_executor_type(kind: str, loader: Loader, saver: Saver | None = None) -> None:
    """Let :func:`load_executor` (and :func:`save_executor`) handle executors of ``kind``."""
    LOADERS[kind] = loader
    if saver is not None:
        SAVERS[kind] = saver


def executor_type(executor: Executor) -> str:
    return str(executor.meta.get("type") or ("agent" if "agent" in executor.meta else "scripted"))


def save_executor(executor: Executor, path: str | Path) -> None:
    """Write ``executor`` to the folder ``path`` (see the module docstring)."""
    path = Path(path)
    kind = executor_type(executor)
    if kind not in SAVERS:
        raise ValidationError(
            f"cannot save executor {executor.name!r} of type {kind!r}; savable: {sorted(SAVERS)}"
        )
    path.mkdir(parents=True, exist_ok=True)
    SAVERS[kind](executor, path)


def load_executor(path: str | Path, task: Task, family: Any) -> Executor:
    """Read back an executor saved by :func:`save_executor` or by an adaptation run (learned in
    ``task`` or, through :func:`bind_objects`, in a task of other objects of the same types)."""
    p = Path(path)
    if not (p / "executor.json").exists():
        raise ValidationError(f"no saved executor at {p} (expected {p / 'executor.json'})")
    meta = json.loads((p / "executor.json").read_text())
    kind = meta.get("type") or ("agent" if "agent" in meta else None)
    if kind not in LOADERS:
        raise ValidationError(
            f"{p / 'executor.json'}: unknown executor type {kind!r}; known: {sorted(LOADERS)}"
        )
    binding = bind_objects(meta.get("task_objects") or {}, task, where=str(p))
    executor = LOADERS[kind](p, meta, BoundTask(task, binding) if binding else task, family)  # type: ignore[arg-type]
    executor.meta["path"] = str(p)  # where it was read from: a warm start reads its other parts
    if binding:
        executor.meta["bound"] = binding
    return executor


def record_task_objects(path: str | Path, task: Task) -> None:
    """Add the objects of ``task`` (name: type), where the executor saved in ``path`` was learned,
    to its ``executor.json``: what :func:`load_executor` binds another task's objects by."""
    p = Path(path) / "executor.json"
    meta = json.loads(p.read_text())
    meta["task_objects"] = {o.name: o.type.name for o in task.all_objects}
    atomic_write_json(p, meta)


def bind_objects(saved: dict[str, str], task: Task, where: str = "executor") -> dict[str, str]:
    """The new task's partner of each object of ``saved`` (name: type) that ``task`` lacks: the one
    object of the same type that ``task`` has and ``saved`` had not (see the module docstring)."""
    names = {o.name for o in task.all_objects}
    binding: dict[str, str] = {}
    for name, type_name in sorted(saved.items()):
        if name in names:
            continue
        taken = set(saved) | set(binding.values())
        partners = sorted(o.name for o in task.all_objects if o.type.name == type_name and o.name not in taken)
        if len(partners) != 1:
            found = f"several ({', '.join(partners)})" if partners else "none"
            raise ValidationError(
                f"{where}: learned with object {name!r} ({type_name}), which this task lacks; an executor "
                f"carries over when the task has one new object of that type in its place, it has {found}"
            )
        binding[name] = partners[0]
    return binding


class BoundTask:
    """``task`` read through ``binding`` (old object name -> new): what a loader builds a carried
    executor's I and operators from. Everything else is the task's own."""

    def __init__(self, task: Task, binding: dict[str, str]):
        self._task, self._binding = task, binding

    def object(self, name: str) -> Any:
        return self._task.object(self._binding.get(name, name))

    def atom(self, predicate: str, *object_names: str) -> Any:
        return self._task.atom(predicate, *(self._binding.get(n, n) for n in object_names))

    def ground_operator(self, name: str, *object_names: str) -> Any:
        return self._task.ground_operator(name, *(self._binding.get(n, n) for n in object_names))

    def __getattr__(self, name: str) -> Any:
        return getattr(self._task, name)


def _common(executor: Executor) -> dict[str, Any]:
    return {
        "name": executor.name,
        "operator": executor.operator,
        "kind": executor.kind,
        "max_steps": executor.max_steps,
        "initiation": executor.initiation.literals() if executor.initiation is not None else None,
        "novelty_pattern": sorted(executor.novelty_pattern),
    }


def state_from_literals(literals: Iterable[str], task: Task) -> State:
    """``["(at can pick)", ...]`` -> a :class:`State` of ``task``."""
    return State(frozenset(task.atom(*lit.strip("()").split()) for lit in literals))


def initiation_from_literals(literals: list[str] | None, task: Task) -> Conjunction | None:
    """An executor's saved initiation condition (literals, ``(not ...)`` for negative ones)."""
    if literals is None:
        return None
    pos = [lit for lit in literals if not lit.startswith("(not ")]
    neg = [lit[5:-1] for lit in literals if lit.startswith("(not ")]
    return Conjunction(state_from_literals(pos, task).atoms, state_from_literals(neg, task).atoms)


def save_policy_executor(path: Path, policy: Any, sidecar: dict[str, Any]) -> None:
    """A learned executor's folder: its network in the learning library's own format
    (``policy.pth``, written by ``policy.save``: SB3's) and the JSON sidecar of what it was
    trained for (STYLE habit 7)."""
    path = Path(path)
    path.mkdir(parents=True, exist_ok=True)
    policy.save(str(path / "policy.pth"))
    atomic_write_json(path / "executor.json", sidecar)


def load_policy_executor(
    path: Path, policy_class: Callable[[dict[str, Any]], Any]
) -> tuple[dict[str, Any], Any]:
    """What :func:`save_policy_executor` wrote: the sidecar and the network, read on the CPU by
    the class that ``policy_class(sidecar)`` names (its ``load``)."""
    meta = json.loads((Path(path) / "executor.json").read_text())
    return meta, policy_class(meta).load(str(Path(path) / "policy.pth"), device="cpu")


def _save_scripted(executor: Executor, path: Path) -> None:
    atomic_write_json(path / "executor.json", {"type": "scripted", **_common(executor)})


def _load_scripted(path: Path, meta: dict, task: Task, family: Any) -> Executor:
    for x in family.make_library():
        if x.name == meta["name"]:
            return x
    raise ValidationError(f"{path}: family {family.name} has no scripted executor {meta['name']!r}")


def _save_sequence(executor: Executor, path: Path) -> None:
    policy = executor.policy
    assert isinstance(policy, SequencePolicy)
    options = []
    for i, (x, op) in enumerate(policy.options):
        save_executor(x, path / "options" / str(i))
        options.append({"operator": str(op), "path": f"options/{i}"})
    atomic_write_json(path / "executor.json", {"type": "sequence", **_common(executor), "options": options})


def _load_sequence(path: Path, meta: dict, task: Task, family: Any) -> Executor:
    options = [
        (
            load_executor(path / o["path"], task, family),
            task.ground_operator(*o["operator"].strip("()").split()),
        )
        for o in meta["options"]
    ]
    return Executor(
        meta["name"],
        meta["operator"],
        SequencePolicy(options),
        max_steps=meta["max_steps"],
        initiation=initiation_from_literals(meta.get("initiation"), task),
        novelty_pattern=frozenset(meta.get("novelty_pattern", ())),
        kind=meta.get("kind", "skill"),
        meta={"type": "sequence"},
    )


def _save_parametrised(executor: Executor, path: Path) -> None:
    meta = {"type": "parametrised", **_common(executor), "params": executor.meta["params"]}
    atomic_write_json(path / "executor.json", meta)


def _load_parametrised(path: Path, meta: dict, task: Task, family: Any) -> Executor:
    spec = family.parametrised.get(meta["operator"])
    if spec is None:
        raise ValidationError(
            f"{path}: family {family.name} has no parametrised executor of {meta['operator']!r}"
        )
    base = spec.make(meta["name"], meta["params"])
    return Executor(
        meta["name"],
        meta["operator"],
        base.policy,
        max_steps=meta["max_steps"],
        initiation=initiation_from_literals(meta.get("initiation"), task),
        novelty_pattern=frozenset(meta.get("novelty_pattern", ())),
        kind=meta.get("kind", "control"),
        meta={"type": "parametrised", "params": meta["params"]},
    )


register_executor_type("scripted", _load_scripted, _save_scripted)
register_executor_type("sequence", _load_sequence, _save_sequence)
register_executor_type("parametrised", _load_parametrised, _save_parametrised)
