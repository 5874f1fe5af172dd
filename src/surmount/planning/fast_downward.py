"""Fast Downward, from the ``up-fast-downward`` wheel: the strong planner.

It runs as a subprocess on PDDL files we write (about 100-150 ms per call, nearly all process
start and the Python translator: measured-dependencies §5). The timeout is enforced by killing the
process group. Install with ``pip install 'surmount[fast-downward]'``.
"""

from __future__ import annotations

import dataclasses
import os
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from surmount.errors import MissingDependencyError, UnknownNameError
from surmount.planning.base import Planner, PlanResult, PlanStats, PlanStatus
from surmount.symbolic.pddl_io import domain_to_pddl, task_to_pddl
from surmount.symbolic.structs import Task

# (driver options before the files, planner options after them)
ALIASES = {
    "lama-first": (["--alias", "lama-first"], []),
    "gbf-ff": ([], ["--search", "lazy_greedy([ff()], preferred=[ff()])"]),
    "astar-lmcut": ([], ["--search", "astar(lmcut())"]),
}

_UNSOLVABLE = {10, 11}
_TIMEOUT = {21, 23, 24}


def fast_downward_script() -> Path:
    """Path of the ``fast-downward.py`` driver inside the installed wheel."""
    try:
        import up_fast_downward  # lazy: up_fast_downward
    except ImportError:
        raise MissingDependencyError("Fast Downward (up-fast-downward)", "fast-downward") from None
    script = Path(up_fast_downward.__file__).parent / "downward" / "fast-downward.py"
    if not script.is_file():
        raise MissingDependencyError(f"the Fast Downward driver ({script})", "fast-downward")
    return script


class FastDownwardPlanner(Planner):
    """Fast Downward with a named configuration (``lama-first`` by default)."""

    name = "fast-downward"

    def __init__(self, timeout_s: float = 30.0, config: str = "lama-first"):
        super().__init__(timeout_s)
        if config not in ALIASES:
            raise UnknownNameError("Fast Downward configuration", config, ALIASES)
        self.config = config
        self.script = fast_downward_script()

    def _solve(self, task: Task, timeout_s: float, start: float) -> PlanResult:
        with tempfile.TemporaryDirectory(prefix="surmount-fd-") as tmp:
            d, p = Path(tmp, "domain.pddl"), Path(tmp, "problem.pddl")
            d.write_text(domain_to_pddl(task.domain))
            p.write_text(task_to_pddl(task))
            result = self._run(d, p, Path(tmp), timeout_s, start)
        if not result.solved:
            return result
        ops = tuple(task.ground_operator(*line.strip("()").split()) for line in result.steps)
        return dataclasses.replace(result, plan=ops, steps=())

    def solve_files(
        self, domain: str | Path, problem: str | Path, timeout_s: float | None = None
    ) -> PlanResult:
        """Plan for PDDL files as they are, e.g. ADL that Surmount's reader does not take; the plan
        comes back as PDDL action lines (:attr:`PlanResult.steps`), not as our operators."""
        limit = self.timeout_s if timeout_s is None else float(timeout_s)
        start = time.perf_counter()
        with tempfile.TemporaryDirectory(prefix="surmount-fd-") as tmp:
            return self._run(Path(domain).resolve(), Path(problem).resolve(), Path(tmp), limit, start)

    def _run(self, domain: Path, problem: Path, tmp: Path, timeout_s: float, start: float) -> PlanResult:
        plan_file = tmp / "plan"
        before, after = ALIASES[self.config]
        cmd = [
            sys.executable,
            str(self.script),
            *before,
            "--plan-file",
            str(plan_file),
            str(domain),
            str(problem),
            *after,
        ]
        proc = subprocess.Popen(
            cmd,
            cwd=tmp,
            stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT,
            text=True,
            start_new_session=True,
        )
        try:
            out, _ = proc.communicate(timeout=max(0.0, timeout_s - (time.perf_counter() - start)))
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.communicate()
            return PlanResult(PlanStatus.TIMEOUT, (), self._stats(start), f"no plan within {timeout_s:g} s")
        stats = self._stats(start, _expanded(out))
        if proc.returncode == 0 and plan_file.is_file():
            return PlanResult(PlanStatus.SOLVED, (), stats, steps=_plan_lines(plan_file))
        if proc.returncode in _UNSOLVABLE:
            return PlanResult(PlanStatus.UNSOLVABLE, (), stats, "Fast Downward proved the task unsolvable")
        if proc.returncode in _TIMEOUT:
            return PlanResult(PlanStatus.TIMEOUT, (), stats, "Fast Downward ran out of time")
        tail = " | ".join(out.strip().splitlines()[-3:])
        return PlanResult(PlanStatus.ERROR, (), stats, f"Fast Downward exit code {proc.returncode}: {tail}")

    def _stats(self, start: float, expanded: int | None = None) -> PlanStats:
        return PlanStats(self.name, time.perf_counter() - start, expanded)


def _plan_lines(plan_file: Path) -> tuple[str, ...]:
    """The actions of a Fast Downward plan file, one ``(name arg ...)`` per line, comments left out."""
    lines = (line.strip() for line in plan_file.read_text().splitlines())
    return tuple(line for line in lines if line and not line.startswith(";"))


def _expanded(output: str) -> int | None:
    for line in output.splitlines():
        if "Expanded " in line and "state" in line:
            try:
                return int(line.split("Expanded ")[1].split()[0])
            except ValueError:
                return None
    return None
