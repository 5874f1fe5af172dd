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
from surmount.envs.pickplace.geometry import OBJECTS
from surmount.envs.pickplace.gripper import read_fingers
from surmount.errors import ValidationError
from surmount.goals import STEP_REWARD, SUCCESS_REWARD, GoalEncoding
from surmount.symbolic.structs import Object, Task

AREA_RADIUS = {"pick": 0.3, "drop": 0.15, "activate": 0.15, "lightswitch": 0.1}
OVER_XY = 0.02
GRAB_LEVEL_Z = 0.005
PICKED_UP_ABOVE_BIN1 = 0.10
DROPPED_BELOW = 0.10
"""``dropped_off``: the object's position less than this above bin 2's base (robosuite's test)."""
DOOR_OPEN_FRACTION = 0.10


def task_object(task: Task) -> Object:
    """The object the task moves: the subject of its goal's ``at`` (the can: ``(at can drop)``)."""
    for atom in sorted(task.goal.positive, key=str):
        if atom.predicate.name == "at":
            return atom.objects[0]
    raise ValidationError(f"the task's goal places no object at an area: {task.goal}")


def _area(name: str, subject: str, area: str) -> PredicateRow:
    return PredicateRow(
        name, (subject, area), AREA_RADIUS[area], below=True, has_distance=True, maskable=True
    )


GRASP_TOP_REACH = 0.045
"""How far above the grasp point an object's top may stand between the fingers (m): the can's top
stands 4.0 cm above its position, where every arm grasps it; Kinova3's Robotiq 85 has its inner
knuckles 4.0 cm and its palm 5.3 cm above that point. A taller object (milk: its top 8.3 cm above
its position; cereal: 7.5 cm) is grasped this far below its top, or with its top at the palm where
the palm is lower (Panda's, 2.1 cm; :func:`grasp_offset`)."""
PICKED_UP_BOTTOM = 0.05
"""``picked_up`` also needs the object's bottom this far above the pick bin's base (its floor is
2 cm above it): for a tall object the 10 cm of :data:`PICKED_UP_ABOVE_BIN1` on its centre is
nearly its resting height (the cereal box rests with its centre 9.5 cm above the base)."""


def grasp_offset(top: float, palm: float = float("inf")) -> float:
    """Height of the grasp point above the object's position (m), from its top (m above it) and the
    gripper's palm (m above the end effector): the object's position itself (0.0: the can, bread),
    unless its top would then stand more than :data:`GRASP_TOP_REACH` above the grasp (milk,
    cereal); then its top stands that far above the grasp, or at the palm if the palm is lower.

    (The can on Panda stays at 0.0: its top reaches past Panda's palm, which stops the descent
    about 1 cm high, and the pick closes there, as it always did.)"""
    if top <= GRASP_TOP_REACH:
        return 0.0
    return top - min(GRASP_TOP_REACH, palm)


def rest_limit(bottom: float, base_margin: float) -> float:
    """Height above a bin's base below which the object's position counts as resting in it (or,
    above the pick bin, not yet picked up): ``base_margin``, or more for an object whose bottom
    (m below its position, negative) would otherwise stand less than :data:`PICKED_UP_BOTTOM`
    above the base."""
    return max(base_margin, PICKED_UP_BOTTOM - bottom)


def predicate_table(obj: str = OBJECTS[0]) -> PredicateTable:
    """The detector's 16 grounded predicates for a task that moves ``obj`` (a PDDL object name)."""
    # §3.3: sorted keys; index 0, at(can,drop), is the predicate of the original HyGOAL reward.
    # ``goal``: the plan's vocabulary and the lasting scene conditions; fleeting readings (over,
    # at_grab_level, contacts, dropped_off) are left free. ``maskable``: blinded with the light off.
    return PredicateTable(
        (
            _area("at", obj, "drop"),
            _area("at", obj, "pick"),
            PredicateRow(
                "at_grab_level", ("gripper", obj), GRAB_LEVEL_Z, below=True, has_distance=True, goal=False
            ),
            _area("at_gripper", "gripper", "activate"),
            _area("at_gripper", "gripper", "drop"),
            _area("at_gripper", "gripper", "lightswitch"),
            _area("at_gripper", "gripper", "pick"),
            PredicateRow("door_collision", goal=False),
            PredicateRow("dropped_off", goal=False),
            PredicateRow("grasped", (obj,), maskable=True),
            PredicateRow("light_off"),
            PredicateRow("locked", ("door",), maskable=True, masked_truth=True),
            PredicateRow("open", ("door",), DOOR_OPEN_FRACTION, has_distance=True, maskable=True),
            PredicateRow("open", ("gripper",)),
            PredicateRow(
                "over", ("gripper", obj), OVER_XY, below=True, has_distance=True, maskable=True, goal=False
            ),
            PredicateRow("picked_up", (obj,)),
        )
    )


TABLE = predicate_table()
"""The table of the default object (the can); the keys of another object's name that object."""
KEYS = TABLE.keys


def goal_encoding(
    mode: str = "mask",
    reward_success: float = SUCCESS_REWARD,
    reward_step: float = STEP_REWARD,
    obj: str = OBJECTS[0],
) -> GoalEncoding:
    """The symbolic goal encoding over the 16 predicates of ``obj`` (see :mod:`surmount.goals`)."""
    return predicate_table(obj).goal_encoding(mode, reward_success, reward_step)


class PickPlaceDetector(TableDetector):
    """Computes the predicates of §3.2 from a :class:`SurmountPickPlace` simulator, for the object
    that ``task`` moves (:func:`task_object`; the simulator's ``object_type``)."""

    def __init__(self, env, task: Task):
        self.env = env
        self.obj = task_object(task).name
        """The PDDL name of the object (the can: ``can``)."""
        self.table = predicate_table(self.obj)
        super().__init__(task)
        self.bind()

    def bind(self) -> None:
        """Look up simulator ids once (call again after the model is rebuilt)."""
        env = self.env
        m = env.sim.model
        self.object_body = env.target_body_id
        self.object_geoms = frozenset(env.target_geom_ids)
        self.object_bottom, self.object_top = env.target_z_extent()
        """The object's extent along z below and above its position (m; the can: -0.040, 0.040)."""
        self._picked_above = rest_limit(self.object_bottom, PICKED_UP_ABOVE_BIN1)
        self._rest_above = rest_limit(self.object_bottom, DROPPED_BELOW)
        # From robosuite's gripper model (its finger pads and the bodies holding them), so that
        # every arm with a parallel gripper works, not only Kinova3's Robotiq 85.

        fingers = read_fingers(env)
        self.left_pad, self.right_pad = fingers.left_pads, fingers.right_pads
        self.left_finger, self.right_finger = fingers.left_body, fingers.right_body
        self.open_gap_m = fingers.open_gap_m
        """Finger distance above which ``open(gripper)`` holds (0.13 m on Kinova3)."""
        self.grasp_dz = grasp_offset(self.object_top, fingers.palm_m)
        """Height of the grasp point above the object's position (0.0 for the can)."""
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
        obj, sym = data.body_xpos[self.object_body], self.obj
        eef = env.eef_pos
        areas = self.area_positions()
        d_obj = {k: float(np.linalg.norm(obj - p)) for k, p in areas.items() if k in ("pick", "drop")}
        d_eef = {k: float(np.linalg.norm(eef - p)) for k, p in areas.items()}
        grasped, door_collision = self.contacts()
        xy = float(np.linalg.norm(eef[:2] - obj[:2]))
        dz = abs(float(eef[2] - (obj[2] + self.grasp_dz)))
        aperture = env.door_aperture()
        locked = bool(env.door_locked)
        door_open = (not locked) and aperture > DOOR_OPEN_FRACTION
        # Above the bin the object is over (§3.2 uses bin 1 everywhere, which makes a can resting
        # in the raised bin of Elevated read as picked up).
        floor_z = env.bin2_pos[2] if self._over_bin2(obj) else env.bin1_pos[2]
        picked = float(obj[2]) > floor_z + self._picked_above
        dropped = self._dropped_off(obj, eef)
        gripper_open = self.finger_gap() > self.open_gap_m
        values: dict[str, tuple[bool, float]] = {
            f"{p}({s},{a})": (d[a] < AREA_RADIUS[a], d[a])
            for p, s, d in (("at", sym, d_obj), ("at_gripper", "gripper", d_eef))
            for a in d
        }
        return {
            **values,
            f"at_grab_level(gripper,{sym})": (dz < GRAB_LEVEL_Z, dz),
            "door_collision": (door_collision, float(door_collision)),
            "dropped_off": (dropped, float(dropped)),
            f"grasped({sym})": (grasped, float(grasped)),
            "light_off": (not env.light_on, float(not env.light_on)),
            "locked(door)": (locked and not door_open, float(locked and not door_open)),
            "open(door)": (door_open, aperture),
            "open(gripper)": (gripper_open, float(gripper_open)),
            f"over(gripper,{sym})": (xy < OVER_XY, xy),
            f"picked_up({sym})": (picked, float(picked)),
        }

    def finger_gap(self) -> float:
        """Distance between the gripper's fingers (m)."""
        x = self.env.sim.data.body_xpos
        return float(np.linalg.norm(x[self.left_finger] - x[self.right_finger]))

    def contacts(self) -> tuple[bool, bool]:
        """(both finger pads touch the object, a pad touches the door), unmasked."""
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
            if other in self.object_geoms:
                left |= pad in self.left_pad
                right |= pad in self.right_pad
            elif other in self.door_geoms:
                door = True
        return left and right, door

    def _over_bin2(self, obj: np.ndarray) -> bool:
        half = np.asarray(self.env.bin_size[:2]) / 2
        centre = np.asarray(self.env.bin2_pos[:2])
        return bool(np.all(np.abs(obj[:2] - centre) < half))

    def _dropped_off(self, obj: np.ndarray, eef: np.ndarray) -> bool:
        # robosuite's _check_success logic on the whole bin-2 footprint (its quadrant dividers are
        # removed in this scene): the object inside bin 2 and the gripper away from it.
        env = self.env
        inside = self._over_bin2(obj) and env.bin2_pos[2] < obj[2] < env.bin2_pos[2] + self._rest_above
        far = 1.0 - np.tanh(10.0 * float(np.linalg.norm(eef - obj))) < 0.6
        return inside and far
