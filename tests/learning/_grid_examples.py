"""Small hand-built grid domains shared by the learning tests."""

from __future__ import annotations

from surmount.learning.grid import (
    DECREASE,
    GridDomain,
    GridOperator,
    GridState,
    GridTask,
    NumericCondition,
    NumericEffect,
)
from surmount.symbolic.atoms import OBJECT, Conjunction, Object, Predicate, Type, Variable

OBJ, LOC, GRIP, DOOR = (
    Type("obj", OBJECT),
    Type("location", OBJECT),
    Type("gripper", OBJECT),
    Type("door", OBJECT),
)
CAN, PICK, DROP, ACTIVATE = (
    Object("can", OBJ),
    Object("pick", LOC),
    Object("drop", LOC),
    Object("activate", LOC),
)
GRIPPER, DOOR_OBJ = Object("gripper", GRIP), Object("door", DOOR)
AT_GRIPPER = Predicate("at_gripper", (GRIP, LOC))
AT = Predicate("at", (OBJ, LOC))
GRASPED = Predicate("grasped", (OBJ,))
LOCKED = Predicate("locked", (DOOR,))
SIGNATURE = GridDomain(
    "pickplace", (OBJ, LOC, GRIP, DOOR), (GRASPED, LOCKED), (AT_GRIPPER, AT), (PICK, DROP, ACTIVATE)
)


def pickplace_task(
    max_cells: int = 6, gripper_cells: int = 3, can_cells: int = 4, unit_costs: bool = True
) -> GridTask:
    """Reach the can (at_gripper pick -> 0), grasp, carry it to 1 cell from drop."""
    g, o = Variable("?g", GRIP), Variable("?o", OBJ)
    c = (1, 1, 1) if unit_costs else (10, 20, 10)
    ops = (
        GridOperator(
            "reach",
            (g,),
            numeric_effects=frozenset({NumericEffect(AT_GRIPPER.lifted(g, PICK), DECREASE)}),
            cost=c[0],
        ),
        GridOperator(
            "grasp",
            (g, o),
            Conjunction(frozenset(), frozenset({GRASPED.lifted(o)})),
            frozenset({NumericCondition.eq(AT_GRIPPER.lifted(g, PICK), 0)}),
            frozenset({GRASPED.lifted(o)}),
            cost=c[1],
        ),
        GridOperator(
            "carry",
            (o,),
            Conjunction(frozenset({GRASPED.lifted(o)})),
            numeric_effects=frozenset({NumericEffect(AT.lifted(o, DROP), DECREASE)}),
            cost=c[2],
        ),
    )
    domain = SIGNATURE.with_operators(ops)
    init = GridState.of(
        (), {GRASPED(CAN)}, {AT_GRIPPER(GRIPPER, PICK): gripper_cells, AT(CAN, DROP): can_cells}
    )
    goal = Conjunction(frozenset({GRASPED(CAN)}))
    return GridTask(
        domain, (CAN, GRIPPER), init, goal, frozenset({NumericCondition.eq(AT(CAN, DROP), 1)}), max_cells
    )
