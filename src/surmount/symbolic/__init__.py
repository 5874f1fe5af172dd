"""The symbolic core: immutable PDDL values, grounding, PDDL I/O and task transformations.

Imports no simulator and no torch.
"""

from surmount.symbolic.atoms import (
    OBJECT,
    Atom,
    Conjunction,
    LiftedAtom,
    Object,
    Predicate,
    State,
    Type,
    Variable,
)
from surmount.symbolic.grounding import ground_task, static_predicates
from surmount.symbolic.pddl_io import (
    domain_to_pddl,
    parse_domain,
    parse_problem,
    read_domain,
    read_task,
    task_to_pddl,
    write_task,
)
from surmount.symbolic.structs import Domain, GroundOperator, LiftedOperator, Task
from surmount.symbolic.transforms import restrict

__all__ = [
    "OBJECT",
    "Atom",
    "Conjunction",
    "Domain",
    "GroundOperator",
    "LiftedAtom",
    "LiftedOperator",
    "Object",
    "Predicate",
    "State",
    "Task",
    "Type",
    "Variable",
    "domain_to_pddl",
    "ground_task",
    "parse_domain",
    "parse_problem",
    "read_domain",
    "read_task",
    "restrict",
    "static_predicates",
    "task_to_pddl",
    "write_task",
]
