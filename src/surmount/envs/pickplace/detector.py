"""The Pick&Place detector d: simulator state -> symbolic state (prior-work-notes §3.2-3.3).

It computes all 16 grounded predicates from one pass over the simulator state, in two forms: the
boolean :class:`State` the planner reads, and the 16-dim vector (distance in metres where the
predicate has one, else 0/1; sorted-key order of §3.3) that goal-conditioned learners read. With
the light off the detector is blinded: ``at``, ``at_gripper``, ``grasped``, ``over`` and
``open(door)`` read False (distance ``MAX_DISTANCE``) and ``locked(door)`` reads True.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from surmount.goals import GoalEncoding, PredicateSpec
from surmount.symbolic.structs import Atom, State, Task

MAX_DISTANCE = 10.0
AREA_RADIUS = {"pick": 0.3, "drop": 0.15, "activate": 0.15, "lightswitch": 0.1}
OVER_XY = 0.02
GRAB_LEVEL_Z = 0.005
OPEN_GRIPPER_M = 0.13  # distance between the inner finger bodies
PICKED_UP_ABOVE_BIN1 = 0.10
DOOR_OPEN_FRACTION = 0.10

# §3.3: sorted keys; index 0 is at(can,drop). (name, args, has a distance form)
PREDICATES: tuple[tuple[str, tuple[str, ...], bool], ...] = (
    ("at", ("can", "drop"), True),
    ("at", ("can", "pick"), True),
    ("at_grab_level", ("gripper", "can"), True),
    ("at_gripper", ("gripper", "activate"), True),
    ("at_gripper", ("gripper", "drop"), True),
    ("at_gripper", ("gripper", "lightswitch"), True),
    ("at_gripper", ("gripper", "pick"), True),
    ("door_collision", (), False),
    ("dropped_off", (), False),
    ("grasped", ("can",), False),
    ("light_off", (), False),
    ("locked", ("door",), False),
    ("open", ("door",), True),
    ("open", ("gripper",), False),
    ("over", ("gripper", "can"), True),
    ("picked_up", ("can",), False),
)
KEYS = tuple(f"{n}({','.join(a)})" if a else n for n, a, _ in PREDICATES)
# Predicates the light-off masking blinds (§3.2), as indices into PREDICATES.
MASKED = tuple(
    i
    for i, (n, a, _) in enumerate(PREDICATES)
    if n in ("at", "at_gripper", "grasped", "over") or (n, a) == ("open", ("door",))
)
LOCKED_INDEX = KEYS.index("locked(door)")


def _spec(name: str, args: tuple[str, ...], has_distance: bool) -> PredicateSpec:
    key = f"{name}({','.join(args)})" if args else name
    if name == "at":
        return PredicateSpec(key, AREA_RADIUS[args[1]], True, True)
    if name == "at_gripper":
        return PredicateSpec(key, AREA_RADIUS[args[1]], True, True)
    if name == "at_grab_level":
        return PredicateSpec(key, GRAB_LEVEL_Z, True, True)
    if name == "over":
        return PredicateSpec(key, OVER_XY, True, True)
    if (name, args) == ("open", ("door",)):
        return PredicateSpec(key, DOOR_OPEN_FRACTION, False, True)
    return PredicateSpec(key, 0.5, False, False)


SPECS: tuple[PredicateSpec, ...] = tuple(_spec(*p) for p in PREDICATES)


def goal_encoding(
    mode: str = "mask", reward_success: float = 1000.0, reward_step: float = -1.0
) -> GoalEncoding:
    """The symbolic goal encoding over the 16 predicates (see :mod:`surmount.goals`)."""
    return GoalEncoding(SPECS, mode=mode, reward_success=reward_success, reward_step=reward_step)


@dataclass(frozen=True)
class Readings:
    """One detection: truth values and the distance-form vector, index-aligned with PREDICATES."""

    truth: tuple[bool, ...]
    vector: np.ndarray


class PickPlaceDetector:
    """Computes the predicates of §3.2 from a :class:`SurmountPickPlace` simulator."""

    def __init__(self, env, task: Task):
        self.env = env
        self.atoms: tuple[Atom, ...] = tuple(task.atom(n, *a) for n, a, _ in PREDICATES)
        self.key_of: dict[Atom, str] = dict(zip(self.atoms, KEYS, strict=True))
        self._cache_key: tuple | None = None
        self._cache: Readings | None = None
        self.bind()

    def bind(self) -> None:
        """Look up simulator ids once (call again after the model is rebuilt)."""
        env = self.env
        m = env.sim.model
        gripper = env.robots[0].gripper["right"]
        self.can_body = env.obj_body_id["Can"]
        self.can_geoms = frozenset(env.obj_geom_id["Can"])
        pads = gripper.important_geoms
        self.left_pad = frozenset(m.geom_name2id(g) for g in pads["left_fingerpad"])
        self.right_pad = frozenset(m.geom_name2id(g) for g in pads["right_fingerpad"])
        prefix = gripper.naming_prefix
        self.left_finger = m.body_name2id(prefix + "left_inner_finger")
        self.right_finger = m.body_name2id(prefix + "right_inner_finger")
        self.door_geoms = frozenset(m.geom_name2id(g) for g in env.door.contact_geoms)
        self._cache_key = None

    # ----------------------------------------------------------------------------- public

    def detect(self) -> State:
        """The boolean symbolic state (closed world: the atoms that hold)."""
        r = self.readings()
        return State(frozenset(a for a, t in zip(self.atoms, r.truth, strict=True) if t))

    def vector(self) -> np.ndarray:
        """The 16-dim distance-form vector (float32), in §3.3 order."""
        return self.readings().vector

    def readings(self) -> Readings:
        env = self.env
        key = (id(env.sim.data), env.sim.data.time, env.light_on, env.door_locked, env.door_removed)
        if key != self._cache_key:
            self._cache = self._compute()
            self._cache_key = key
        assert self._cache is not None
        return self._cache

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

    def area_positions(self) -> dict[str, np.ndarray]:
        env = self.env
        return {
            "pick": np.asarray(env.bin1_pos),
            "drop": np.asarray(env.bin2_pos),
            "activate": env.activate_pos,
            "lightswitch": env.lightswitch_pos,
        }

    # ----------------------------------------------------------------------------- compute

    def _compute(self) -> Readings:
        env = self.env
        data = env.sim.data
        can = data.body_xpos[self.can_body]
        eef = env.eef_pos
        areas = self.area_positions()
        d_can = {k: float(np.linalg.norm(can - p)) for k, p in areas.items() if k in ("pick", "drop")}
        d_eef = {k: float(np.linalg.norm(eef - p)) for k, p in areas.items()}
        grasped, door_collision = self._contacts(data)
        xy = float(np.linalg.norm(eef[:2] - can[:2]))
        dz = abs(float(eef[2] - can[2]))
        finger_gap = float(
            np.linalg.norm(data.body_xpos[self.left_finger] - data.body_xpos[self.right_finger])
        )
        aperture = env.door_aperture()
        locked = bool(env.door_locked)
        door_open = (not locked) and aperture > DOOR_OPEN_FRACTION
        # Above the bin the can is over (§3.2 uses bin 1 everywhere, which makes a can resting in
        # the raised bin of Elevated read as picked up).
        floor_z = env.bin2_pos[2] if self._over_bin2(can) else env.bin1_pos[2]
        picked = float(can[2]) > floor_z + PICKED_UP_ABOVE_BIN1
        dropped = self._dropped_off(can, eef)
        values = [
            (d_can["drop"] < AREA_RADIUS["drop"], d_can["drop"]),
            (d_can["pick"] < AREA_RADIUS["pick"], d_can["pick"]),
            (dz < GRAB_LEVEL_Z, dz),
            (d_eef["activate"] < AREA_RADIUS["activate"], d_eef["activate"]),
            (d_eef["drop"] < AREA_RADIUS["drop"], d_eef["drop"]),
            (d_eef["lightswitch"] < AREA_RADIUS["lightswitch"], d_eef["lightswitch"]),
            (d_eef["pick"] < AREA_RADIUS["pick"], d_eef["pick"]),
            (door_collision, float(door_collision)),
            (dropped, float(dropped)),
            (grasped, float(grasped)),
            (not env.light_on, float(not env.light_on)),
            (locked and not door_open, float(locked and not door_open)),
            (door_open, aperture),
            (finger_gap > OPEN_GRIPPER_M, float(finger_gap > OPEN_GRIPPER_M)),
            (xy < OVER_XY, xy),
            (picked, float(picked)),
        ]
        truth = [t for t, _ in values]
        vec = np.array([min(v, MAX_DISTANCE) for _, v in values], dtype=np.float32)
        if not env.light_on:
            for i in MASKED:
                truth[i] = False
                vec[i] = MAX_DISTANCE if SPECS[i].below else 0.0
            truth[LOCKED_INDEX] = True
            vec[LOCKED_INDEX] = 1.0
        return Readings(tuple(truth), vec)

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
