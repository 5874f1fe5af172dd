"""The Pick&Place detector d: simulator state -> symbolic state (prior-work-notes §3.2-3.3).

It computes all 16 grounded predicates from one pass over the simulator state, in two forms: the
boolean :class:`State` the planner reads, and the 16-dim vector (distance in metres where the
predicate has one, else 0/1; sorted-key order of §3.3) that goal-conditioned learners read. With
the light off the detector is blinded: ``at``, ``at_gripper``, ``grasped``, ``over`` and
``open(door)`` read False (distance ``MAX_DISTANCE``) and ``locked(door)`` reads True.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from surmount.detection import PredicateRow, PredicateTable, TableDetector
from surmount.envs.pickplace.geometry import OBJECTS, drop_cells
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


def task_objects(task: Task) -> tuple[Object, ...]:
    """The objects the task moves: the subjects of its goal's ``at`` (the can: ``(at can drop)``),
    the domain's constant first (the first object a config names), then the problem's by name."""
    placed = {a.objects[0] for a in task.goal.positive if a.predicate.name == "at"}
    objects = tuple(o for o in (*task.domain.constants, *task.objects) if o in placed)
    if not objects:
        raise ValidationError(f"the task's goal places no object at an area: {task.goal}")
    return objects


def task_object(task: Task) -> Object:
    """The first object the task moves (the only one of a one-object task; :func:`task_objects`)."""
    return task_objects(task)[0]


def area_radii(n_objects: int = 1) -> dict[str, float]:
    """Each area's radius (m): the four of §3.2 and, with two or more objects, bin 2's cells."""
    return {**AREA_RADIUS, **{k: r for k, (_, r) in drop_cells(n_objects).items()}}


def _area(name: str, subject: str, area: str, radius: float) -> PredicateRow:
    return PredicateRow(name, (subject, area), radius, below=True, has_distance=True, maskable=True)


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


ELONGATED = 1.15
"""Length over width of an object's footprint from which the fingers close across its narrow axis."""
UPRIGHT, SLOPED = 0.8, 0.5
"""Share of its footprint's length that an object keeps along an axis throughout the fingers' band
(:func:`grip_axis`): from ``UPRIGHT`` its faces there are upright, below ``SLOPED`` they slope (the
milk carton's gable top: 2.4 cm of 4 down to 0.1 cm across its ridge, 4 cm along it)."""


def grip_axis(footprint: tuple[float, float], band: np.ndarray) -> int | None:
    """The object's own horizontal axis (0: x, 1: y) that the fingers close along; None: any.

    An elongated footprint (:data:`ELONGATED`) is gripped across its narrow axis. Otherwise, where
    the fingers hold it (``band``: its slices' lengths along x and y, one row per height), along
    the axis whose faces are upright when the other's slope (a gable top, a wedge): fingers
    closing on a slope slide up it and hold nothing. A round object (the can) has no such axis."""
    x, y = footprint
    long, short = max(x, y), min(x, y)
    if short > 0.0 and long / short >= ELONGATED:
        return 1 if x >= y else 0
    if short <= 0.0 or len(band) == 0:
        return None
    kept = band.min(axis=0) / np.array([x, y])
    if kept.max() >= UPRIGHT and kept.min() < SLOPED:
        return int(kept.argmax())
    return None


def rest_limit(bottom: float, base_margin: float) -> float:
    """Height above a bin's base below which the object's position counts as resting in it (or,
    above the pick bin, not yet picked up): ``base_margin``, or more for an object whose bottom
    (m below its position, negative) would otherwise stand less than :data:`PICKED_UP_BOTTOM`
    above the base."""
    return max(base_margin, PICKED_UP_BOTTOM - bottom)


def predicate_table(objects: str | Sequence[str] = OBJECTS[0]) -> PredicateTable:
    """The detector's grounded predicates for a task that moves ``objects`` (PDDL object names; one
    name: the 16 of §3.3). Two or more objects add bin 2's cells (:func:`area_radii`), each
    object's rows and ``holding(gripper)``: one of them is picked up."""
    objs = (objects,) if isinstance(objects, str) else tuple(objects)
    radii = area_radii(len(objs))
    obj_areas = ("drop", "pick", *(a for a in radii if a not in AREA_RADIUS))
    # ``goal``: the plan's vocabulary and the lasting scene conditions; fleeting readings (over,
    # at_grab_level, contacts, dropped_off) are left free. ``maskable``: blinded with the light off.
    rows = [
        *(_area("at", o, a, radii[a]) for o in objs for a in obj_areas),
        *(_area("at_gripper", "gripper", a, r) for a, r in radii.items()),
        PredicateRow("door_collision", goal=False),
        PredicateRow("dropped_off", goal=False),
        PredicateRow("light_off"),
        PredicateRow("locked", ("door",), maskable=True, masked_truth=True),
        PredicateRow("open", ("door",), DOOR_OPEN_FRACTION, has_distance=True, maskable=True),
        PredicateRow("open", ("gripper",)),
    ]
    for o in objs:
        rows += [
            PredicateRow(
                "at_grab_level", ("gripper", o), GRAB_LEVEL_Z, below=True, has_distance=True, goal=False
            ),
            PredicateRow("grasped", (o,), maskable=True),
            PredicateRow(
                "over", ("gripper", o), OVER_XY, below=True, has_distance=True, maskable=True, goal=False
            ),
            PredicateRow("picked_up", (o,)),
        ]
    if len(objs) > 1:  # one object: picked_up(obj) alone already rules out a second pick
        rows.append(PredicateRow("holding", ("gripper",)))
    # §3.3: sorted keys; index 0, at(can,drop), is the predicate of the original HyGOAL reward.
    return PredicateTable(sorted(rows, key=lambda r: r.key))


TABLE = predicate_table()
"""The table of the default object (the can); the keys of another object's name that object."""
KEYS = TABLE.keys


def goal_encoding(
    mode: str = "mask",
    reward_success: float = SUCCESS_REWARD,
    reward_step: float = STEP_REWARD,
    obj: str | Sequence[str] = OBJECTS[0],
) -> GoalEncoding:
    """The symbolic goal encoding over the predicates of ``obj`` (one object: the 16 of §3.3; see
    :mod:`surmount.goals`)."""
    return predicate_table(obj).goal_encoding(mode, reward_success, reward_step)


@dataclass(frozen=True)
class ObjectGeometry:
    """What the detector and the scripted executors know of one task object (world frame, m)."""

    body: int
    """Its root body's id in the simulator (its position is that body's)."""
    geoms: frozenset[int]
    bottom: float
    """Its extent along z below (negative) and above its position (the can: -0.040, 0.040)."""
    top: float
    grasp_dz: float
    """Height of its grasp point above its position (0.0 for the can; :func:`grasp_offset`)."""
    picked_above: float
    rest_above: float
    footprint: tuple[float, float] = (0.0, 0.0)
    """Its lengths along its own x and y axes (the can: 0.064, 0.064; cereal: 0.100, 0.030)."""
    grip_axis: int | None = None
    """Its own horizontal axis that the fingers close along (:func:`grip_axis`; None: any)."""


class PickPlaceDetector(TableDetector):
    """Computes the predicates of §3.2 from a :class:`SurmountPickPlace` simulator, for the objects
    that ``task`` moves (:func:`task_objects`; the simulator's ``object_types``)."""

    def __init__(self, env, task: Task):
        self.env = env
        self.objects = tuple(o.name for o in task_objects(task))
        """The PDDL names of the task's objects (the can's task: ``("can",)``)."""
        self.obj = self.objects[0]
        """The first of them (the can: ``can``)."""
        self.area_radius = area_radii(len(self.objects))
        self.table = predicate_table(self.objects)
        self.predicates = frozenset(r.name for r in self.table.rows)
        """The predicates it reads (one object: not ``holding``)."""
        super().__init__(task)
        self.bind()

    def bind(self) -> None:
        """Look up simulator ids once (call again after the model is rebuilt)."""
        env = self.env
        m = env.sim.model
        # From robosuite's gripper model (its finger pads and the bodies holding them), so that
        # every arm with a parallel gripper works, not only Kinova3's Robotiq 85.
        fingers = read_fingers(env)
        self.geometry = {o: self._geometry(o, fingers.palm_m) for o in self.objects}
        """Each task object's body, geoms and heights, by PDDL name."""
        first = self.geometry[self.obj]
        self.object_body, self.object_geoms = first.body, first.geoms
        self.object_bottom, self.object_top = first.bottom, first.top
        """The first object's extent along z below and above its position (m; the can: -0.040, 0.040)."""
        self.left_pad, self.right_pad = fingers.left_pads, fingers.right_pads
        self.left_finger, self.right_finger = fingers.left_body, fingers.right_body
        self.open_gap_m = fingers.open_gap_m
        """Finger distance above which ``open(gripper)`` holds (0.13 m on Kinova3)."""
        self.grasp_dz = first.grasp_dz
        """Height of the first object's grasp point above its position (0.0 for the can)."""
        self.door_geoms = frozenset(m.geom_name2id(g) for g in env.door.contact_geoms)
        self._geom_owner = {g: o for o, geo in self.geometry.items() for g in geo.geoms}
        self._obj_rows = {(r.args[1], r.args[0]) for r in self.table.rows if r.name == "at"}
        self.invalidate()

    def _geometry(self, name: str, palm_m: float) -> ObjectGeometry:
        env = self.env
        bottom, top = env.target_z_extent(name)
        grasp_dz = grasp_offset(top, palm_m)
        footprint = env.target_footprint(name)
        # where the fingers hold it: from the grasp point up to the palm (or the reach), below its top
        band = np.arange(grasp_dz, min(grasp_dz + min(palm_m, GRASP_TOP_REACH), top - 0.002), 0.005)
        return ObjectGeometry(
            body=env.target_body_ids[name],
            geoms=frozenset(env.target_geom_id_sets[name]),
            bottom=bottom,
            top=top,
            grasp_dz=grasp_dz,
            picked_above=rest_limit(bottom, PICKED_UP_ABOVE_BIN1),
            rest_above=rest_limit(bottom, DROPPED_BELOW),
            footprint=footprint,
            grip_axis=grip_axis(footprint, env.target_slice_extents(name, band)),
        )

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
            out[f"at_gripper(gripper,{area})"] = (d < self.area_radius[area], d)
        return out

    def area_positions(self) -> dict[str, np.ndarray]:
        env = self.env
        bin2 = np.asarray(env.bin2_pos)
        cells = {k: bin2 + np.array(offset) for k, (offset, _) in drop_cells(len(self.objects)).items()}
        return {
            "pick": np.asarray(env.bin1_pos),
            "drop": bin2,
            "activate": env.activate_pos,
            "lightswitch": env.lightswitch_pos,
            **cells,
        }

    # ----------------------------------------------------------------------------- compute

    def compute(self) -> Mapping[str, tuple[bool, float]]:
        env = self.env
        eef = env.eef_pos
        areas = self.area_positions()
        d_eef = {k: float(np.linalg.norm(eef - p)) for k, p in areas.items()}
        held, door_collision = self.touched()
        aperture = env.door_aperture()
        locked = bool(env.door_locked)
        door_open = (not locked) and aperture > DOOR_OPEN_FRACTION
        gripper_open = self.finger_gap() > self.open_gap_m
        values: dict[str, tuple[bool, float]] = {
            f"at_gripper(gripper,{a})": (d < self.area_radius[a], d) for a, d in d_eef.items()
        }
        picked_any = False
        for name in self.objects:
            obj_values = self._object_values(name, areas, eef, name in held)
            picked_any |= obj_values[f"picked_up({name})"][0]
            values.update(obj_values)
        if len(self.objects) > 1:
            values["holding(gripper)"] = (picked_any, float(picked_any))
        dropped = self._dropped_off(eef)
        return {
            **values,
            "door_collision": (door_collision, float(door_collision)),
            "dropped_off": (dropped, float(dropped)),
            "light_off": (not env.light_on, float(not env.light_on)),
            "locked(door)": (locked and not door_open, float(locked and not door_open)),
            "open(door)": (door_open, aperture),
            "open(gripper)": (gripper_open, float(gripper_open)),
        }

    def _object_values(
        self, name: str, areas: Mapping[str, np.ndarray], eef: np.ndarray, grasped: bool
    ) -> dict[str, tuple[bool, float]]:
        """The rows of object ``name``: where it is, where the gripper is to it, held or not."""
        env, geo = self.env, self.geometry[name]
        obj = env.sim.data.body_xpos[geo.body]
        d_obj = {a: float(np.linalg.norm(obj - areas[a])) for a in areas if (a, name) in self._obj_rows}
        xy = float(np.linalg.norm(eef[:2] - obj[:2]))
        dz = abs(float(eef[2] - (obj[2] + geo.grasp_dz)))
        # Above the bin the object is over (§3.2 uses bin 1 everywhere, which makes a can resting
        # in the raised bin of Elevated read as picked up).
        floor_z = env.bin2_pos[2] if self._over_bin2(obj) else env.bin1_pos[2]
        picked = float(obj[2]) > floor_z + geo.picked_above
        return {
            **{f"at({name},{a})": (d < self.area_radius[a], d) for a, d in d_obj.items()},
            f"at_grab_level(gripper,{name})": (dz < GRAB_LEVEL_Z, dz),
            f"grasped({name})": (grasped, float(grasped)),
            f"over(gripper,{name})": (xy < OVER_XY, xy),
            f"picked_up({name})": (picked, float(picked)),
        }

    def finger_gap(self) -> float:
        """Distance between the gripper's fingers (m)."""
        x = self.env.sim.data.body_xpos
        return float(np.linalg.norm(x[self.left_finger] - x[self.right_finger]))

    def contacts(self, name: str | None = None) -> tuple[bool, bool]:
        """(both finger pads touch object ``name``, default: any task object; a pad touches the
        door), unmasked."""
        held, door = self.touched()
        return (bool(held) if name is None else name in held), door

    def touched(self) -> tuple[frozenset[str], bool]:
        """(the task objects both finger pads touch, a pad touches the door), unmasked."""
        data = self.env.sim.data
        left: set[str] = set()
        right: set[str] = set()
        door = False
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
            owner = self._geom_owner.get(other)
            if owner is not None:
                (left if pad in self.left_pad else right).add(owner)
            elif other in self.door_geoms:
                door = True
        return frozenset(left & right), door

    def _over_bin2(self, obj: np.ndarray) -> bool:
        half = np.asarray(self.env.bin_size[:2]) / 2
        centre = np.asarray(self.env.bin2_pos[:2])
        return bool(np.all(np.abs(obj[:2] - centre) < half))

    def _dropped_off(self, eef: np.ndarray) -> bool:
        # robosuite's _check_success logic on the whole bin-2 footprint (its quadrant dividers are
        # removed in this scene): every object inside bin 2 and the gripper away from it.
        env = self.env
        for geo in self.geometry.values():
            obj = env.sim.data.body_xpos[geo.body]
            inside = self._over_bin2(obj) and env.bin2_pos[2] < obj[2] < env.bin2_pos[2] + geo.rest_above
            far = 1.0 - np.tanh(10.0 * float(np.linalg.norm(eef - obj))) < 0.6
            if not (inside and far):
                return False
        return True
