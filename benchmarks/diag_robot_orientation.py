"""Why Sawyer's pre-novelty pick fails: the end effector's orientation drift, and holding it.

Runs the pre-novelty agent (scripted executors) on ``--episodes`` episodes (seeds 100 000 + i) of
one robot and reports the success rate, the failed operators and how far the gripper's orientation
has turned from its reset orientation by the end of each episode. ``--hold`` runs the arm with
robosuite's OSC_POSE controller instead of OSC_POSITION and turns the executors' 4-D actions into
7-D ones whose rotation part steers back to the reset orientation (``full``) or only to the reset
tilt of the gripper axis, leaving yaw free (``tilt``). That is an experiment, not a feature: the
agent's action space stays the 4-D one of §2.1.

    python benchmarks/diag_robot_orientation.py --robot Sawyer --episodes 20
    python benchmarks/diag_robot_orientation.py --robot Sawyer --episodes 10 --hold full
    python benchmarks/diag_robot_orientation.py --robot Sawyer --solve-start

``--solve-start`` prints the start pose of ``surmount.envs.pickplace.world.START_QPOS``: the
joint angles that put the end effector ``START_HEIGHT`` high over the pick bin's centre with the
gripper turned as in robosuite's own pose of that robot (damped least squares on MuJoCo's site
Jacobian, from that pose). The episodes run from the robot's start pose as the world sets it.
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np
from scipy.spatial.transform import Rotation

from surmount.agent import PlanningAgent
from surmount.config import from_dict
from surmount.envs.family import family
from surmount.planning import make_planner

ROTATION_SCALE = 0.5
"""OSC_POSE's output_max for rotation (rad per unit action), robosuite's default."""
START_HEIGHT = 1.0
"""Height (m, world frame) of the solved start pose's end effector."""


def solve_start(world, iterations: int = 300) -> np.ndarray:
    """Joint angles with the end effector ``START_HEIGHT`` over the pick bin's centre and the
    orientation of robosuite's own start pose of the robot (see the module docstring)."""
    import mujoco

    env = world.env
    robot = env.robots[0]
    m, d = env.sim.model._model, env.sim.data._data
    joints, dofs = np.array(robot._ref_joint_pos_indexes), np.array(robot._ref_joint_vel_indexes)
    site = robot.eef_site_id["right"]
    d.qpos[joints] = robot.robot_model.init_qpos
    mujoco.mj_forward(m, d)
    reference = d.site_xmat[site].reshape(3, 3).copy()
    target = np.array([float(env.bin1_pos[0]), float(env.bin1_pos[1]), START_HEIGHT])
    jp, jr = np.zeros((3, m.nv)), np.zeros((3, m.nv))
    for _ in range(iterations):
        mujoco.mj_forward(m, d)
        rotation = Rotation.from_matrix(reference @ d.site_xmat[site].reshape(3, 3).T).as_rotvec()
        error = np.concatenate([target - d.site_xpos[site], rotation])
        mujoco.mj_jacSite(m, d, jp, jr, site)
        jac = np.vstack([jp[:, dofs], jr[:, dofs]])
        d.qpos[joints] += 0.5 * jac.T @ np.linalg.solve(jac @ jac.T + 1e-4 * np.eye(6), error)
    if np.abs(error).max() > 1e-4:
        raise RuntimeError(f"no start pose found: residual {np.abs(error).max():.2g}")
    q = d.qpos[joints].copy()
    world.reset(0)
    return q


def _orientation(world) -> np.ndarray:
    site = world.env.robots[0].eef_site_id["right"]
    return world.env.sim.data.site_xmat[site].reshape(3, 3).copy()


def _hold(world, reference: np.ndarray, mode: str) -> np.ndarray:
    """Axis-angle rotation (world frame) that brings the gripper back toward ``reference``."""
    current = _orientation(world)
    if mode == "full":
        return Rotation.from_matrix(reference @ current.T).as_rotvec()
    z0, z = reference[:, 2], current[:, 2]
    axis = np.cross(z, z0)
    s = float(np.linalg.norm(axis))
    return axis / s * np.arctan2(s, float(z @ z0)) if s > 1e-9 else np.zeros(3)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--robot", default="Sawyer")
    p.add_argument("--episodes", type=int, default=20)
    p.add_argument("--hold", choices=("none", "full", "tilt"), default="none")
    p.add_argument("--solve-start", action="store_true", help="print the solved start pose and stop")
    p.add_argument(
        "--start", choices=("world", "robosuite"), default="world", help="START_QPOS's pose or robosuite's"
    )
    args = p.parse_args()

    fam = family("PickPlaceCan")
    controller = "OSC_POSITION" if args.hold == "none" else "OSC_POSE"
    world = fam.make_world(
        from_dict(fam.config_cls, {"robot": args.robot, "controller": controller}, where="world"), None
    )
    if args.solve_start:
        q = solve_start(world)
        world.close()
        print(json.dumps({"robot": args.robot, "start_qpos": [round(float(x), 4) for x in q]}))
        return
    if args.start == "robosuite":
        world.env.robots[0].init_qpos = world.env.robots[0].robot_model.init_qpos
    step, reset = world.step, world.reset
    reference: dict[str, np.ndarray] = {}

    def held_reset(seed=None):
        reset(seed)
        reference["R"] = _orientation(world)

    def held_step(action):
        action = np.asarray(action, dtype=np.float64)
        if args.hold != "none" and action.shape[0] == 4:
            rot = np.clip(_hold(world, reference["R"], args.hold) / ROTATION_SCALE, -1.0, 1.0)
            action = np.concatenate([action[:3], rot, action[3:]])
        step(action)

    world.reset, world.step = held_reset, held_step  # type: ignore[method-assign]
    agent = PlanningAgent(world, fam.make_library(), make_planner())
    start, failed, drift = time.perf_counter(), {}, []
    for i in range(args.episodes):
        r = agent.run_episode(i, seed=100_000 + i)
        if not r.success:
            failed[i] = str(r.impasses[0].operator) if r.impasses else r.reason
        drift.append(
            float(np.degrees(Rotation.from_matrix(reference["R"] @ _orientation(world).T).magnitude()))
        )
    world.close()
    print(
        json.dumps(
            {
                "robot": args.robot,
                "controller": controller,
                "hold": args.hold,
                "start": args.start,
                "episodes": args.episodes,
                "success_rate": round(1 - len(failed) / args.episodes, 3),
                "failed": failed,
                "orientation_drift_deg": {
                    "mean": round(float(np.mean(drift)), 1),
                    "max": round(max(drift), 1),
                },
                "wall_s": round(time.perf_counter() - start, 1),
            }
        )
    )


if __name__ == "__main__":
    main()
