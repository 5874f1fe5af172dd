"""Oracle solutions: scripted reference policies that *know* each novelty.

They are not agents: they prove that each novelty is physically solvable in our simulator and give
the upper bound in plots. Each one picks the can with the scripted pick, follows waypoints that
respect the novelty (around the cylinder, through the hole, via the switch...), releases the can
and waits for it to settle. Success is the task goal as the detector sees it.
"""

from __future__ import annotations

import numpy as np

from surmount.envs.pickplace.executors import CLOSE, OPEN, PickPolicy, goto
from surmount.executors import Executor

SAFE_Z = 1.05
DEBUG = False


def _waypoints(world, novelties: set[str]) -> tuple[list[np.ndarray], float]:
    """Transport waypoints (eef positions) and the release height, for the active novelties."""
    lay = world.env.layout
    bin2 = np.array(lay.bin2_pos)
    z = SAFE_Z + (0.12 if "elevated" in novelties else 0.0)
    target = np.array([bin2[0], bin2[1], z])
    release_z = bin2[2] + 0.12
    if "hole" in novelties:
        hole = np.array(lay.plate_pos[:2]) + np.array([0.11, 0.0])
        target = np.array([hole[0], hole[1], z])
        release_z = lay.plate_pos[2] + 0.03 + 0.075  # can bottom just above the plate
    points: list[np.ndarray] = []
    if "lightoff" in novelties:
        points.append(np.array(world.area_position("lightswitch")))
    if "door" in novelties:
        points.append(np.array(world.area_position("activate")))
    if "obstacle" in novelties:
        cyl = np.array(lay.cylinder_pos[:2])
        # Around the robot's side of the cylinder (on the far side the arm itself would hit it),
        # low enough (1.0 m) to pass under the light switch without toggling it.
        low = z - 0.05
        points += [
            np.array([cyl[0] - 0.12, cyl[1] - 0.10, low]),
            np.array([cyl[0] - 0.12, cyl[1] + 0.10, low]),
        ]
    points += [target, np.array([target[0], target[1], release_z])]
    return points, release_z


def run_oracle_episode(world, novelties: list[str], seed: int, max_steps: int = 1000) -> bool:
    """One oracle episode from ``world.reset(seed)``; True when the task goal holds at the end."""
    world.reset(seed)
    names = {n.lower() for n in novelties}
    pick_op = world.task.ground_operator("pick", "can", "pick", "gripper")
    pick = Executor("pick/oracle", "pick", PickPolicy(), max_steps=400)
    if not pick.execute(world, pick_op, world.expected_effects(pick_op)).succeeded:
        return False
    lift = np.array([*world.sensors().eef[:2], SAFE_Z + (0.12 if "elevated" in names else 0.0)])
    points, _ = _waypoints(world, names)
    for point in [lift, *points]:
        if not _reach(world, point, CLOSE, max_steps):
            if DEBUG:
                print("oracle: could not reach", point.round(3), "eef", world.sensors().eef.round(3))
            return False
    for _ in range(40):  # release and let the can settle
        if world.time_up:
            break
        world.step(goto(world.sensors().eef, world.sensors().eef, OPEN))
        if world.task.goal_reached(world.detect()) and not world.sensors().grasped and _settled(world):
            return True
    return world.task.goal_reached(world.detect())


def _reach(world, point: np.ndarray, gripper: float, max_steps: int, tol: float = 0.012) -> bool:
    for _ in range(300):
        if world.time_up or world.steps >= max_steps:
            return False
        eef = world.sensors().eef
        if np.linalg.norm(eef - point) < tol:
            return True
        world.step(goto(eef, point, gripper, max_speed=0.5))
    return False


def _settled(world) -> bool:
    return (
        float(np.abs(world.env.sim.data.get_body_xvelp("Can_main")).max()) < 0.05
        if hasattr(world.env.sim.data, "get_body_xvelp")
        else True
    )
