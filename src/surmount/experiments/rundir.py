"""A run directory: what one adaptation run leaves on disk, written atomically.

``config.yaml`` (the resolved config), ``meta.json`` (git commit, package versions, host, and
the agent's every setting, its defaults included),
``events.jsonl``, ``results.csv`` (one row per evaluation), ``tensorboard/eval``, ``checkpoints/``,
``executor/`` (the learned executor) and, once finished, ``summary.json``. ``surmount table`` and
``surmount plot`` read run directories only.

A saved config is read back through its dataclass, so a field added since the run started takes its
default and the run still resumes; any other difference is refused.
"""

from __future__ import annotations

import csv
import io
import json
import os
import platform
import subprocess
import time
from collections.abc import Iterable
from importlib import metadata
from pathlib import Path
from typing import Any

from surmount.agent import EventLog
from surmount.config import dump_yaml, from_dict, load_yaml, to_dict
from surmount.errors import ConfigError
from surmount.experiments.evaluator import CSV_COLUMNS, Evaluation
from surmount.io import atomic_write_json, atomic_write_text

TENSORBOARD_KEYS = ("success_rate", "operator_success_rate", "mean_reward", "mean_episode_length")


def check_saved_config(saved: Path, config: Any, what: str = "run") -> None:
    """Refuse ``config`` if ``saved`` (a YAML config of the same dataclass) differs from it."""
    if not saved.exists():
        return
    old = to_dict(from_dict(type(config), load_yaml(saved)))
    new = to_dict(config)
    if old != new:
        diff = next(k for k in sorted(set(old) | set(new)) if old.get(k) != new.get(k))
        raise ConfigError(
            f"{saved.parent} holds a {what} with a different config ({diff}: {old.get(diff)!r} there, "
            f"{new.get(diff)!r} now); use another --out"
        )


class RunDir:
    """The directory of one adaptation run; see the module docstring."""

    def __init__(self, path: str | Path):
        self.path = Path(path)

    @property
    def checkpoints(self) -> Path:
        return self.path / "checkpoints"

    @property
    def executor(self) -> Path:
        """Where the learned executor is saved when the run finishes."""
        return self.path / "executor"

    @property
    def progress(self) -> Path:
        return self.path / "progress.json"

    def status(self) -> str:
        """``finished``, ``partial`` (has a checkpoint or a config) or ``new``."""
        if (self.path / "summary.json").exists():
            return "finished"
        if (self.checkpoints / "latest").exists() or (self.path / "config.yaml").exists():
            return "partial"
        return "new"

    def open(self, config: Any, extend: bool = False) -> dict[str, Any] | None:
        """Claim the directory for ``config``: the summary if this run already finished, else None
        after writing ``config.yaml`` (and ``meta.json`` the first time). A different saved config
        is a :class:`ConfigError`.

        ``extend``: ``config`` may raise the saved ``max_steps`` (and differ in nothing else); a
        finished run that did not stop at convergence is then reopened, to go on from its last
        checkpoint to the new cap (see :meth:`extend`)."""
        saved = self.path / "config.yaml"
        if saved.exists():
            if extend:
                self.extend(saved, config)
            else:
                self._refuse_a_raised_cap(saved, config)
            check_saved_config(saved, config)
            summary = self.summary()
            if summary is not None:
                return summary
        self.path.mkdir(parents=True, exist_ok=True)
        dump_yaml(config, saved)
        if not (self.path / "meta.json").exists():
            meta = run_metadata()
            resolved = getattr(config, "agent_config", None)
            if callable(resolved):  # every setting, defaults included: a default may change later
                meta["agent_config"] = to_dict(resolved())
            fields = getattr(config, "protocol_fields", None)
            if callable(fields):  # the protocol, defaults included (eval_fallback's changed once)
                meta["protocol"] = {**fields(), "env": getattr(config, "env", None)}
            atomic_write_json(self.path / "meta.json", meta)
        return None

    def _refuse_a_raised_cap(self, saved: Path, config: Any) -> None:
        """Without ``--extend``, a config that only raises the saved ``max_steps`` is refused with
        the way to do it (or, for a run that stopped at convergence, with why it need not be)."""
        old = to_dict(from_dict(type(config), load_yaml(saved)))
        new = to_dict(config)
        if "max_steps" not in old or _differences(old, new) != ["max_steps"]:
            return  # check_saved_config names the difference
        if new["max_steps"] <= old["max_steps"]:
            return
        self._refuse_a_converged_run(old, new)
        raise ConfigError(
            f"{self.path} holds this run with max_steps {old['max_steps']}; to raise it to "
            f"{new['max_steps']}, rerun with --extend (it goes on from its last checkpoint), or use another --out"
        )

    def _refuse_a_converged_run(self, old: dict[str, Any], new: dict[str, Any]) -> None:
        """A finished run that stopped at convergence: a larger cap would train no further."""
        summary = self.summary()
        if summary is None or not summary.get("converged") or not old.get("stop_at_convergence", True):
            return
        raise ConfigError(
            f"{self.path} converged at {summary.get('T_adapt')} steps (success "
            f"{float(summary.get('success_post', 0.0)):.2f}), under its max_steps {old['max_steps']}: there is "
            f"nothing to extend; use another --out for a run with max_steps {new['max_steps']}"
        )

    def extend(self, saved: Path, config: Any) -> None:
        """Raise the saved cap to ``config.max_steps`` (refused in one line when anything else
        differs, when the cap would not rise, when the run stopped at convergence, or when a
        finished run kept no checkpoint to go on from); a finished run's summary is removed, so
        the run resumes."""
        old = to_dict(from_dict(type(config), load_yaml(saved)))
        new = to_dict(config)
        others = [k for k in _differences(old, new) if k != "max_steps"]
        if others:
            k = others[0]
            raise ConfigError(
                f"--extend changes max_steps only; {saved.parent} differs in {k} "
                f"({old.get(k)!r} there, {new.get(k)!r} now)"
            )
        if new["max_steps"] == old["max_steps"]:
            return
        if new["max_steps"] < old["max_steps"]:
            raise ConfigError(
                f"--extend raises max_steps; {saved.parent} has {old['max_steps']}, got {new['max_steps']}"
            )
        self._refuse_a_converged_run(old, new)
        kept = (self.checkpoints / "latest").exists() or (self.checkpoints / "old").exists()
        if self.summary() is not None and not kept:
            raise ConfigError(f"cannot extend {saved.parent}: it has no checkpoint to go on from (removed?)")
        dump_yaml(config, saved)  # first: a kill now leaves a partial run with the new cap
        (self.path / "summary.json").unlink(missing_ok=True)
        events = self.events()
        events.emit("extended", max_steps_before=old["max_steps"], max_steps=new["max_steps"])
        events.close()

    def events(self) -> EventLog:
        """The run's event log (appended to across resumes)."""
        return EventLog(self.path / "events.jsonl", run=self.path.name)

    def has_events(self) -> bool:
        """Whether an earlier process (a killed run, ``--extend``) wrote to the event log: a
        process that goes on in this directory marks where its events start (event ``restart``)."""
        log = self.path / "events.jsonl"
        return log.exists() and log.stat().st_size > 0

    def write_results(self, evaluations: Iterable[Evaluation]) -> None:
        """Rewrite ``results.csv`` with ``evaluations`` (after a resume: those of the checkpoint)."""
        buf = io.StringIO()
        writer = csv.DictWriter(buf, fieldnames=CSV_COLUMNS, lineterminator="\n")
        writer.writeheader()
        for ev in evaluations:
            writer.writerow(ev.row())
        atomic_write_text(self.path / "results.csv", buf.getvalue())

    def log_tensorboard(self, ev: Evaluation) -> None:
        """Add ``ev`` to the TensorBoard scalars ``eval/*`` at its step count."""
        try:
            from torch.utils.tensorboard import SummaryWriter  # lazy: torch
        except ImportError:  # pragma: no cover - tensorboard is a dependency
            return
        with SummaryWriter(str(self.path / "tensorboard" / "eval")) as w:
            for key in TENSORBOARD_KEYS:
                w.add_scalar(f"eval/{key}", getattr(ev, key), ev.steps)

    def summary(self) -> dict[str, Any] | None:
        p = self.path / "summary.json"
        return json.loads(p.read_text()) if p.exists() else None

    def write_summary(self, summary: dict[str, Any]) -> None:
        """Mark the run finished (written last: a run without it is resumed)."""
        atomic_write_json(self.path / "summary.json", summary)


def _differences(old: dict[str, Any], new: dict[str, Any]) -> list[str]:
    """The top-level keys whose values differ, sorted."""
    return sorted(k for k in set(old) | set(new) if old.get(k) != new.get(k))


def status(out: str | Path) -> str:
    """``finished``, ``partial`` or ``new``: see :meth:`RunDir.status`."""
    return RunDir(out).status()


def run_metadata() -> dict[str, Any]:
    """Git commit, package versions, host: recorded with every run (STYLE habit 6)."""

    def version(pkg: str) -> str | None:
        try:
            return metadata.version(pkg)
        except metadata.PackageNotFoundError:
            return None

    root = Path(__file__).resolve().parents[3]
    try:
        commit = _git(["rev-parse", "HEAD"], root) or None
        dirty = bool(_git(["status", "--porcelain", "--untracked-files=no"], root))
    except (OSError, subprocess.SubprocessError):
        commit, dirty = None, None
    return {
        "git_commit": commit,
        "git_dirty": dirty,
        "packages": {p: version(p) for p in RECORDED_PACKAGES},
        "python": platform.python_version(),
        "host": platform.node(),
        "platform": platform.platform(),
        "cpus": os.cpu_count(),
        "started": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
    }


RECORDED_PACKAGES = (
    "surmount",
    "torch",
    "stable-baselines3",
    "gymnasium",
    "robosuite",
    "mujoco",
    "numpy",
    "pddl",
    "pyperplan",
    "ray",
)


def _git(args: list[str], root: Path) -> str:
    return subprocess.run(["git", *args], cwd=root, capture_output=True, text=True, timeout=5).stdout.strip()
