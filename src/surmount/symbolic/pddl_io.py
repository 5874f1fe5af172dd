"""Read and write PDDL with the maintained ``pddl`` package (AI-Planning).

Supported: STRIPS with typing, constants, negative preconditions and goals, equality-free
conjunctive conditions and ``(increase (total-cost) c)`` action costs. Anything else is rejected
with the file, line and reason: ADL (disjunction, implication, quantifiers, conditional effects) as
:class:`UnsupportedADLError`, which a caller may hand, as the files are, to a planner that takes
ADL (Fast Downward); temporal PDDL and numeric fluents as :class:`~surmount.errors.PDDLError`.
A syntax error says what is wrong: an empty file, or a missing ``)`` and where the unclosed ``(``
opened (:mod:`~surmount.symbolic.pddl_text`). The conversion to and from the package's objects is
:mod:`~surmount.symbolic.pddl_raw`, imported when a file is first read or written.
"""

from __future__ import annotations

from pathlib import Path

from surmount.errors import PDDLError, SurmountError
from surmount.io import unreadable_file
from surmount.symbolic.pddl_text import UnsupportedADLError, line_of, locate
from surmount.symbolic.structs import Domain, Task

__all__ = [
    "UnsupportedADLError",
    "domain_to_pddl",
    "parse_domain",
    "parse_problem",
    "read_domain",
    "read_task",
    "task_to_pddl",
    "write_task",
]

# ---------------------------------------------------------------------------------------- reading


def read_domain(path: str | Path) -> Domain:
    """Parse a domain file; a malformed or unsupported file raises :class:`PDDLError`."""
    text = _read_text(path)
    return parse_domain(text, source=str(path))


def read_task(domain: Domain | str | Path, problem_path: str | Path) -> Task:
    """Parse a problem file against a domain (a :class:`Domain` or a domain file)."""
    if not isinstance(domain, Domain):
        domain = read_domain(domain)
    return parse_problem(_read_text(problem_path), domain, source=str(problem_path))


def _read_text(path: str | Path) -> str:
    problem = unreadable_file(path)
    if problem is not None:
        raise PDDLError(problem, str(path))
    return Path(path).read_text()


def parse_domain(text: str, source: str | None = None) -> Domain:
    """Parse domain text into a validated :class:`Domain`."""
    from surmount.symbolic import pddl_raw  # lazy: pddl

    raw = pddl_raw.parse(text, 0, source)
    try:
        return pddl_raw.DomainReader(raw).domain()
    except PDDLError as e:
        raise locate(e, text, source) from None
    except SurmountError as e:
        raise PDDLError(str(e), source, line_of(text, str(e))) from None


def parse_problem(text: str, domain: Domain, source: str | None = None) -> Task:
    """Parse problem text into a validated :class:`Task` over ``domain``."""
    from surmount.symbolic import pddl_raw  # lazy: pddl

    raw = pddl_raw.parse(text, 1, source)
    if raw.domain_name.lower() != domain.name:
        raise PDDLError(f"problem is for domain {raw.domain_name!r}, not {domain.name!r}", source, 1)
    try:
        return pddl_raw.task_from_raw(raw, domain, source, text)
    except PDDLError as e:
        raise locate(e, text, source) from None
    except SurmountError as e:
        raise PDDLError(str(e), source, line_of(text, str(e))) from None


# ---------------------------------------------------------------------------------------- writing


def domain_to_pddl(domain: Domain) -> str:
    """Format a domain as PDDL text with the ``pddl`` package's formatter."""
    from surmount.symbolic import pddl_raw  # lazy: pddl

    return pddl_raw.format_domain(domain)


def task_to_pddl(task: Task) -> str:
    """Format a task's problem as PDDL text (objects, init, goal; a cost metric if used)."""
    from surmount.symbolic import pddl_raw  # lazy: pddl

    return pddl_raw.format_task(task)


def write_task(task: Task, domain_path: str | Path, problem_path: str | Path) -> None:
    """Write a task as a domain file and a problem file."""
    Path(domain_path).write_text(domain_to_pddl(task.domain))
    Path(problem_path).write_text(task_to_pddl(task))
