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
    args = p.parse_args()

    fam = family("PickPlaceCan")
    controller = "OSC_POSITION" if args.hold == "none" else "OSC_POSE"
    world = fam.make_world(
        from_dict(fam.config_cls, {"robot": args.robot, "controller": controller}, where="world"), None
    )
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
