"""The fingers of a robosuite parallel gripper, read from the gripper's own model.

robosuite names the contact geoms of each finger (``important_geoms``: ``left_fingerpad``,
``right_fingerpad``); the finger bodies are the bodies that hold those pads, and how far apart they
are when the gripper is open or closed is measured on a scratch copy of the simulator state, driven
by the gripper's own actuators. So Kinova3 (Robotiq 85), Panda, Sawyer (Rethink) and the other
robosuite arms with a two-finger gripper all read the same way, and a gripper that is not a parallel
gripper (Jaco's three fingers) is refused with the reason.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass

import numpy as np

from surmount.errors import ValidationError

OPEN_FRACTION = 0.84
"""``open(gripper)`` holds past this fraction of the finger travel, from closed to open: 0.130 m
between the Robotiq 85's inner fingers of Kinova3 (the threshold it always had)."""
SETTLE_SUBSTEPS = 300
"""MuJoCo steps (0.6 s at 2 ms) for the fingers to reach an actuator target on the scratch copy."""


@dataclass(frozen=True)
class Fingers:
    """The simulator ids of a parallel gripper's two fingers and its open threshold."""

    left_pads: frozenset[int]
    right_pads: frozenset[int]
    left_body: int
    right_body: int
    open_gap_m: float
    """Distance between the finger bodies above which ``open(gripper)`` holds."""
    palm_m: float = float("inf")
    """Height of the palm above the end effector (m), the gripper pointing down as at a reset: the
    lowest point of the collision geoms on the bodies that carry both fingers (Kinova3's Robotiq 85:
    5.3 cm; Panda's hand: 2.1 cm; inf: none)."""


def check_parallel_gripper(robot: str) -> None:
    """Refuse, before any simulator is built, a robot whose default gripper is not a parallel
    two-finger gripper (from robosuite's robot and gripper models alone)."""
    from robosuite.models.grippers import gripper_factory  # lazy: robosuite
    from robosuite.models.robots.robot_model import REGISTERED_ROBOTS  # lazy: robosuite

    gripper = gripper_factory(REGISTERED_ROBOTS[robot]().default_gripper["right"])
    holder = {g.get("name"): b.get("name") for b in gripper.worldbody.iter("body") for g in b.findall("geom")}
    pads = gripper.important_geoms
    _check_pads(robot, gripper, [{holder.get(g) for g in pads.get(side) or ()} for side in _PADS])


def read_fingers(env) -> Fingers:
    """Read the fingers of ``env.robots[0]``'s right gripper; refuses a non-parallel gripper."""
    robot = env.robots[0]
    gripper = robot.gripper["right"]
    m = env.sim.model
    pads = gripper.important_geoms
    left, right = (frozenset(m.geom_name2id(g) for g in pads.get(side) or ()) for side in _PADS)
    bodies = [{int(m.geom_bodyid[g]) for g in side} for side in (left, right)]
    _check_pads(robot.name, gripper, bodies)
    (left_body,), (right_body,) = bodies
    closed, opened = (_settled_gap(env, gripper, left_body, right_body, a) for a in (1.0, -1.0))
    if not opened > closed:
        raise ValidationError(
            f"robot {robot.name}: its gripper {type(gripper).__name__} does not open its fingers apart"
        )
    palm = _palm_height(env, gripper, left_body, right_body)
    return Fingers(left, right, left_body, right_body, closed + OPEN_FRACTION * (opened - closed), palm)


def _palm_height(env, gripper, left_body: int, right_body: int) -> float:
    """The lowest point, above the end effector, of the collision geoms on the gripper's bodies
    that carry both fingers (their common ancestors up to the gripper's root), from MuJoCo's
    bounding boxes in the current pose."""
    m, d = env.sim.model, env.sim.data
    model = m._model
    root = m.body_name2id(gripper.root_body)

    def carriers(body: int) -> set[int]:
        out = set()
        while body > 0:
            out.add(body)
            if body == root:
                break
            body = int(model.body_parentid[body])
        return out

    palm = carriers(left_body) & carriers(right_body)
    corners = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], dtype=float)
    lowest = float("inf")
    for g in range(model.ngeom):
        if model.geom_bodyid[g] in palm and (model.geom_contype[g] or model.geom_conaffinity[g]):
            box = model.geom_aabb[g][:3] + corners * model.geom_aabb[g][3:]
            z = d.geom_xpos[g][2] + box @ d.geom_xmat[g].reshape(3, 3)[2]
            lowest = min(lowest, float(z.min()))
    return lowest - float(env.eef_pos[2])


_PADS = ("left_fingerpad", "right_fingerpad")


def _check_pads(robot: str, gripper, bodies: list[set]) -> None:
    """One body holds each finger's pads: a parallel gripper."""
    if not all(bodies):
        why = "names no finger pads"
    elif any(len(b) != 1 for b in bodies):
        why = "has more than two fingers"
    else:
        return
    raise ValidationError(
        f"robot {robot}: its gripper {type(gripper).__name__} {why}; "
        "a parallel two-finger gripper is needed (e.g. Kinova3, Panda, Sawyer)"
    )


def _settled_gap(env, gripper, left_body: int, right_body: int, action: float) -> float:
    """Finger distance once the gripper has fully obeyed ``action`` (-1 open, 1 close), measured on
    a scratch MjData so that the episode's state is untouched; the arm is held where it is."""
    import mujoco  # lazy: mujoco

    robot = env.robots[0]
    m = env.sim.model
    model = m._model
    data = mujoco.MjData(model)
    data.qpos[:] = env.sim.data.qpos
    actuators = robot._ref_joint_gripper_actuator_indexes["right"]
    data.ctrl[actuators] = _actuator_target(gripper, m.actuator_ctrlrange[actuators], action)
    arm = np.asarray(robot._ref_joint_pos_indexes)
    arm_qpos = np.array(data.qpos[arm])
    arm_dofs = np.asarray(robot._ref_joint_vel_indexes)
    for _ in range(SETTLE_SUBSTEPS):
        mujoco.mj_step(model, data)
        data.qpos[arm], data.qvel[arm_dofs] = arm_qpos, 0.0
    mujoco.mj_kinematics(model, data)
    return float(np.linalg.norm(data.xpos[left_body] - data.xpos[right_body]))


def _actuator_target(gripper, ctrl_range: np.ndarray, action: float) -> np.ndarray:
    """The actuator controls robosuite applies once ``action`` has been held (its grippers ramp
    ``current_action`` toward ±1; a copy is ramped so the real gripper's state is untouched)."""
    scratch = copy.copy(gripper)
    scratch.current_action = np.zeros(len(ctrl_range))
    for _ in range(20):
        normalised = np.asarray(scratch.format_action(np.array([action] * gripper.dof)), dtype=float)
    lo, hi = ctrl_range[:, 0], ctrl_range[:, 1]
    return 0.5 * (hi + lo) + 0.5 * (hi - lo) * normalised
