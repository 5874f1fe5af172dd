"""The Pick&Place detector d: simulator state -> symbolic state (prior-work-notes §3.2-3.3).

It computes all 16 grounded predicates from one pass over the simulator state, in two forms: the
boolean :class:`State` the planner reads, and the 16-dim vector (distance in metres where the
predicate has one, else 0/1; sorted-key order of §3.3) that goal-conditioned learners read. With
the light off the detector is blinded: ``at``, ``at_gripper``, ``grasped``, ``over`` and
``open(door)`` read False (distance ``MAX_DISTANCE``) and ``locked(door)`` reads True.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from surmount.detection import PredicateRow, PredicateTable, TableDetector
from surmount.envs.pickplace.gripper import read_fingers
from surmount.goals import STEP_REWARD, SUCCESS_REWARD, GoalEncoding
from surmount.symbolic.structs import Task

AREA_RADIUS = {"pick": 0.3, "drop": 0.15, "activate": 0.15, "lightswitch": 0.1}
OVER_XY = 0.02
GRAB_LEVEL_Z = 0.005
PICKED_UP_ABOVE_BIN1 = 0.10
DOOR_OPEN_FRACTION = 0.10


def _area(name: str, subject: str, area: str) -> PredicateRow:
    return PredicateRow(
        name, (subject, area), AREA_RADIUS[area], below=True, has_distance=True, maskable=True
    )


# §3.3: sorted keys; index 0, at(can,drop), is the predicate of the original HyGOAL reward.
# ``goal``: the plan's vocabulary and the lasting scene conditions; fleeting readings (over,
# at_grab_level, contacts, dropped_off) are left free. ``maskable``: blinded with the light off.
TABLE = PredicateTable(
    (
        _area("at", "can", "drop"),
        _area("at", "can", "pick"),
        PredicateRow(
            "at_grab_level", ("gripper", "can"), GRAB_LEVEL_Z, below=True, has_distance=True, goal=False
        ),
        _area("at_gripper", "gripper", "activate"),
        _area("at_gripper", "gripper", "drop"),
        _area("at_gripper", "gripper", "lightswitch"),
        _area("at_gripper", "gripper", "pick"),
        PredicateRow("door_collision", goal=False),
        PredicateRow("dropped_off", goal=False),
        PredicateRow("grasped", ("can",), maskable=True),
        PredicateRow("light_off"),
        PredicateRow("locked", ("door",), maskable=True, masked_truth=True),
        PredicateRow("open", ("door",), DOOR_OPEN_FRACTION, has_distance=True, maskable=True),
        PredicateRow("open", ("gripper",)),
        PredicateRow(
            "over", ("gripper", "can"), OVER_XY, below=True, has_distance=True, maskable=True, goal=False
        ),
        PredicateRow("picked_up", ("can",)),
    )
)
KEYS = TABLE.keys


def goal_encoding(
    mode: str = "mask", reward_success: float = SUCCESS_REWARD, reward_step: float = STEP_REWARD
) -> GoalEncoding:
    """The symbolic goal encoding over the 16 predicates (see :mod:`surmount.goals`)."""
    return TABLE.goal_encoding(mode, reward_success, reward_step)


class PickPlaceDetector(TableDetector):
    """Computes the predicates of §3.2 from a :class:`SurmountPickPlace` simulator."""

    table = TABLE

    def __init__(self, env, task: Task):
        self.env = env
        super().__init__(task)
        self.bind()

    def bind(self) -> None:
        """Look up simulator ids once (call again after the model is rebuilt)."""
        env = self.env
        m = env.sim.model
        self.can_body = env.obj_body_id["Can"]
        self.can_geoms = frozenset(env.obj_geom_id["Can"])
        # From robosuite's gripper model (its finger pads and the bodies holding them), so that
        # every arm with a parallel gripper works, not only Kinova3's Robotiq 85.

        fingers = read_fingers(env)
        self.left_pad, self.right_pad = fingers.left_pads, fingers.right_pads
        self.left_finger, self.right_finger = fingers.left_body, fingers.right_body
        self.open_gap_m = fingers.open_gap_m
        """Finger distance above which ``open(gripper)`` holds (0.13 m on Kinova3)."""
        self.door_geoms = frozenset(m.geom_name2id(g) for g in env.door.contact_geoms)
        self.invalidate()

    # ----------------------------------------------------------------------------- public

    def cache_key(self) -> object:
        env = self.env
        return (id(env.sim.data), env.sim.data.time, env.light_on, env.door_locked, env.door_removed)

    def blinded(self) -> bool:
        return not self.env.light_on

    def goal_literals(self, conj) -> dict[str, bool | float]:
        """A conjunction as goal literals ``{key: truth or distance}`` for :mod:`surmount.goals`.

        A negated area literal of a subject that the goal places at another area means "at the
        distance between the two areas" (the original's goal vectors, §5.4): ``¬at_gripper(pick)``
        with ``at_gripper(drop)`` is the pick area's distance from the drop area.
        """
        areas = self.area_positions()
        there = {
            a.objects[0].name: a.objects[1].name
            for a in conj.positive
            if a.predicate.name in ("at", "at_gripper")
        }
        out: dict[str, bool | float] = {self.key_of[a]: True for a in conj.positive if a in self.key_of}
        for a in conj.negative:
            if a not in self.key_of:
                continue
            value: bool | float = False
            if a.predicate.name in ("at", "at_gripper") and a.objects[0].name in there:
                value = float(np.linalg.norm(areas[a.objects[1].name] - areas[there[a.objects[0].name]]))
            out[self.key_of[a]] = value
        return out

    def landmarks(self) -> dict[str, list[float]]:
        """The four areas' centres, as seen with the light on (the areas do not move)."""
        if self.blinded():
            return {}
        return {k: [float(x) for x in p] for k, p in self.area_positions().items()}

    def pose(self) -> dict[str, list[float]]:
        """The gripper's position, from the arm's joints (it needs no light)."""
        return {"gripper": [float(x) for x in self.env.eef_pos]}

    def recall(
        self, landmarks: Mapping[str, Sequence[float]], pose: Mapping[str, Sequence[float]] | None = None
    ) -> dict[str, tuple[bool, float]]:
        """The gripper's distance to each remembered area, from its own pose (proprioception:
        the arm's joints give it in the dark); the can's are not, since the camera finds it."""
        eef = np.asarray((pose or self.pose())["gripper"])
        out: dict[str, tuple[bool, float]] = {}
        for area, centre in landmarks.items():
            d = float(np.linalg.norm(eef - np.asarray(centre)))
            out[f"at_gripper(gripper,{area})"] = (d < AREA_RADIUS[area], d)
        return out

    def area_positions(self) -> dict[str, np.ndarray]:
        env = self.env
        return {
            "pick": np.asarray(env.bin1_pos),
            "drop": np.asarray(env.bin2_pos),
            "activate": env.activate_pos,
            "lightswitch": env.lightswitch_pos,
        }

    # ----------------------------------------------------------------------------- compute

    def compute(self) -> Mapping[str, tuple[bool, float]]:
        env = self.env
        data = env.sim.data
        can = data.body_xpos[self.can_body]
        eef = env.eef_pos
        areas = self.area_positions()
        d_can = {k: float(np.linalg.norm(can - p)) for k, p in areas.items() if k in ("pick", "drop")}
        d_eef = {k: float(np.linalg.norm(eef - p)) for k, p in areas.items()}
        grasped, door_collision = self.contacts()
        xy = float(np.linalg.norm(eef[:2] - can[:2]))
        dz = abs(float(eef[2] - can[2]))
        aperture = env.door_aperture()
        locked = bool(env.door_locked)
        door_open = (not locked) and aperture > DOOR_OPEN_FRACTION
        # Above the bin the can is over (§3.2 uses bin 1 everywhere, which makes a can resting in
        # the raised bin of Elevated read as picked up).
        floor_z = env.bin2_pos[2] if self._over_bin2(can) else env.bin1_pos[2]
        picked = float(can[2]) > floor_z + PICKED_UP_ABOVE_BIN1
        dropped = self._dropped_off(can, eef)
        gripper_open = self.finger_gap() > self.open_gap_m
        values: dict[str, tuple[bool, float]] = {
            f"{p}({s},{a})": (d[a] < AREA_RADIUS[a], d[a])
            for p, s, d in (("at", "can", d_can), ("at_gripper", "gripper", d_eef))
            for a in d
        }
        return {
            **values,
            "at_grab_level(gripper,can)": (dz < GRAB_LEVEL_Z, dz),
            "door_collision": (door_collision, float(door_collision)),
            "dropped_off": (dropped, float(dropped)),
            "grasped(can)": (grasped, float(grasped)),
            "light_off": (not env.light_on, float(not env.light_on)),
            "locked(door)": (locked and not door_open, float(locked and not door_open)),
            "open(door)": (door_open, aperture),
            "open(gripper)": (gripper_open, float(gripper_open)),
            "over(gripper,can)": (xy < OVER_XY, xy),
            "picked_up(can)": (picked, float(picked)),
        }

    def finger_gap(self) -> float:
        """Distance between the gripper's fingers (m)."""
        x = self.env.sim.data.body_xpos
        return float(np.linalg.norm(x[self.left_finger] - x[self.right_finger]))

    def contacts(self) -> tuple[bool, bool]:
        """(both finger pads touch the can, a pad touches the door), unmasked."""
        return self._contacts(self.env.sim.data)

    def _contacts(self, data) -> tuple[bool, bool]:
        left = right = door = False
        for i in range(data.ncon):
            c = data.contact[i]
            g1, g2 = c.geom1, c.geom2
            pad = (
                g1
                if (g1 in self.left_pad or g1 in self.right_pad)
                else g2
                if (g2 in self.left_pad or g2 in self.right_pad)
                else None
            )
            if pad is None:
                continue
            other = g2 if pad == g1 else g1
            if other in self.can_geoms:
                left |= pad in self.left_pad
                right |= pad in self.right_pad
            elif other in self.door_geoms:
                door = True
        return left and right, door

    def _over_bin2(self, can: np.ndarray) -> bool:
        half = np.asarray(self.env.bin_size[:2]) / 2
        centre = np.asarray(self.env.bin2_pos[:2])
        return bool(np.all(np.abs(can[:2] - centre) < half))

    def _dropped_off(self, can: np.ndarray, eef: np.ndarray) -> bool:
        # robosuite's _check_success logic on the whole bin-2 footprint (its quadrant dividers are
        # removed in this scene): can inside bin 2 and the gripper away from it.
        env = self.env
        inside = self._over_bin2(can) and env.bin2_pos[2] < can[2] < env.bin2_pos[2] + 0.1
        far = 1.0 - np.tanh(10.0 * float(np.linalg.norm(eef - can))) < 0.6
        return inside and far
