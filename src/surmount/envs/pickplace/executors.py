"""Scripted executors for pick, move and drop (prior-work-notes §2.4, §5.1).

They are P-controllers on privileged positions, as the original scripted Pick and Drop were; the
original MOVE (Reach) was a learned policy, replaced here by a scripted straight-line transport so
that the pre-novelty agent needs no training. Their termination is β (the executor stops as soon
as the operator's expected effects hold); each policy only says how to move.
"""

from __future__ import annotations

import numpy as np

from surmount.envs.family import ParametrisedExecutor, SkillParameter
from surmount.envs.pickplace.geometry import target_area
from surmount.executors.base import Executor, ExecutorLibrary
from surmount.symbolic.structs import GroundOperator

OPEN, CLOSE = -1.0, 1.0
TRANSPORT_Z = 1.05
"""End-effector height of the transport: the held can's bottom clears the bin walls (0.9 m) and a
plate over bin 2 (0.95 m), but not the walls of a raised bin (1.05 m). Every object of robosuite's
PickPlace, grasped at its grasp point, clears the walls too (its bottom at 0.96-1.01 m)."""
MAX_SPEED = 0.6
"""Largest action component during transport (1.0 is 5 cm per step with OSC_POSITION)."""
STALL_M = 0.005
"""A move that gives up on a stall (the searched one) does so when its end effector moved less than
this over its ``stall_steps``: blocked (a plate, a wall), it would only run out its phase limit."""
STALL_STEPS = 15
YAW_TOLERANCE = np.radians(5.0)
"""The pick descends onto an object once its fingers close within this of the object's
grip axis (``world.object_grip_yaw``); a round one (the can) has none and is not turned."""
MAX_TURN = 0.15
"""Largest turn of the gripper's goal orientation per step (rad) while the pick aligns it."""
DESCEND_Z = {"drop": 0.12, "pick": 0.15}
"""Approach height above a bin's base for a move that ends at a bin (or a cell of bin 2: the
drop's); other areas: their centre."""


def goto(
    eef: np.ndarray, target: np.ndarray, gripper: float, gain: float = 10.0, max_speed: float = 1.0
) -> np.ndarray:
    """A P-control action toward ``target`` along a straight line (the delta vector is scaled, not clipped per axis)."""
    delta = (np.asarray(target, dtype=float) - eef) * gain
    peak = float(np.max(np.abs(delta)))
    if peak > max_speed:
        delta *= max_speed / peak
    return np.array([*delta, gripper])


class PickPolicy:
    """Open, hover over the object, descend to grab level, close until grasped, lift (§2.4).

    The object is the operator's first argument; heights are relative to its grasp point
    (``world.object_grasp_dz`` above its position, from its geometry: the can's centre). Its generic parameters (the search space
    :data:`PICK_PARAMETERS`; the defaults are the pre-novelty pick, step for step): the hover
    height and speed, the alignment tolerances that end the approach, the descent speed, the grasp
    height (relative to the grasp point) and its tolerance, the closing steps, and the lift's
    height and speed."""

    PHASE_LIMIT = 200

    def __init__(
        self,
        hover_dz: float = 0.10,
        approach_speed: float = 0.8,
        align_xy: float = 0.01,
        align_z: float = 0.02,
        descend_speed: float = 0.5,
        grasp_dz: float = 0.0,
        grasp_tolerance: float = 0.005,
        close_steps: int = 8,
        lift_z: float = TRANSPORT_Z,
        lift_speed: float = 0.5,
    ):
        self.hover_dz, self.approach_speed = hover_dz, approach_speed
        self.align_xy, self.align_z = align_xy, align_z
        self.descend_speed, self.grasp_dz, self.grasp_tolerance = descend_speed, grasp_dz, grasp_tolerance
        self.close_steps, self.lift_z, self.lift_speed = close_steps, lift_z, lift_speed

    def reset(self, world, operator: GroundOperator) -> None:
        self.phase, self.t = "approach", 0
        self._obj = operator.objects[0].name
        self._grasp_dz = float(world.object_grasp_dz(self._obj))
        self._turns = bool(getattr(world, "can_turn_gripper", False))

    def _next(self, phase: str) -> None:
        self.phase, self.t = phase, 0

    def _yaw_error(self, world) -> float:
        """How far (rad, in (-pi/2, pi/2]) the fingers' closing axis is from the object's grip
        axis; 0.0 for a round object or a world that cannot turn the gripper."""
        if not self._turns:
            return 0.0
        grip = world.object_grip_yaw(self._obj)
        if grip is None:
            return 0.0
        return float((grip - world.finger_yaw() + np.pi / 2) % np.pi - np.pi / 2)

    def _align(self, world) -> bool:
        """Turn the gripper toward the object's narrow axis (this step); whether it is there."""
        error = self._yaw_error(world)
        if error:
            world.turn_gripper(float(np.clip(error, -MAX_TURN, MAX_TURN)))
        return abs(error) < YAW_TOLERANCE

    def act(self, world):
        s = world.sensors(self._obj)
        self.t += 1
        if self.t > self.PHASE_LIMIT:
            return None
        if self.phase in ("approach", "descend"):
            aligned = self._align(world)
        if self.phase == "approach":
            target = s.obj + np.array([0.0, 0.0, self._grasp_dz + self.hover_dz])
            if (
                np.linalg.norm(s.eef[:2] - s.obj[:2]) < self.align_xy
                and abs(s.eef[2] - target[2]) < self.align_z
                and s.finger_gap > world.detector.open_gap_m
                and aligned
            ):
                self._next("descend")
            return goto(s.eef, target, OPEN, max_speed=self.approach_speed)
        if self.phase == "descend":
            grasp = s.obj + np.array([0.0, 0.0, self._grasp_dz + self.grasp_dz])
            dz = abs(s.eef[2] - grasp[2])
            if dz < self.grasp_tolerance or (self.t > 60 and dz < 3 * self.grasp_tolerance):
                self._next("close")
            return goto(s.eef, grasp, OPEN, max_speed=self.descend_speed)
        if self.phase == "close":
            if s.grasped and self.t >= self.close_steps:
                self._next("lift")
            return np.array([0.0, 0.0, 0.0, CLOSE])
        # lift: β (picked_up) ends the executor
        return goto(s.eef, np.array([s.eef[0], s.eef[1], self.lift_z]), CLOSE, max_speed=self.lift_speed)


class MovePolicy:
    """Lift to the transport height, go straight to above the target area, descend into it.

    The skill-parameter search (issue 11) varies ``transport_z``, up to two ``vias`` (x, y points
    passed at the transport height, in order) and the ``release_offset`` (x, y) of the target; the
    defaults are the pre-novelty motion, step for step."""

    PHASE_LIMIT = 250

    def __init__(
        self,
        transport_z: float = TRANSPORT_Z,
        vias: tuple[tuple[float, float], ...] = (),
        release_offset: tuple[float, float] = (0.0, 0.0),
        stall_steps: int | None = None,
    ):
        self.transport_z = transport_z
        self.vias = tuple(vias)
        self.release_offset = release_offset
        self.stall_steps = stall_steps

    def reset(self, world, operator: GroundOperator) -> None:
        to = operator.objects[1].name
        centre = world.area_position(to) + np.array([*self.release_offset, 0.0])
        kind = target_area(to)
        self.target = centre + np.array([0.0, 0.0, DESCEND_Z[kind]]) if kind in DESCEND_Z else centre
        self._vias = [np.array(v, dtype=float) for v in self.vias]
        # Holding the object keeps the gripper closed: Sawyer's fingers around the can are nearly
        # as far apart as when open, so the gap alone cannot tell.
        s = world.sensors()
        self.gripper = CLOSE if s.grasped or s.finger_gap < world.detector.open_gap_m else OPEN
        self.phase, self.t = "lift", 0
        self._trail: list[np.ndarray] = []

    def _stalled(self, eef: np.ndarray) -> bool:
        """The end effector moved less than :data:`STALL_M` over the last ``stall_steps`` steps."""
        if self.stall_steps is None:
            return False
        self._trail = [*self._trail[-self.stall_steps :], eef.copy()]
        return (
            len(self._trail) > self.stall_steps
            and float(np.linalg.norm(self._trail[-1] - self._trail[0])) < STALL_M
        )

    def act(self, world):
        s = world.sensors()
        self.t += 1
        if self.t > self.PHASE_LIMIT or self._stalled(s.eef):
            return None
        above = np.array([self.target[0], self.target[1], self.transport_z])
        if self.phase == "lift":
            if abs(s.eef[2] - self.transport_z) < 0.02:
                self.phase, self.t = "transport", 0
            return goto(
                s.eef, np.array([s.eef[0], s.eef[1], self.transport_z]), self.gripper, max_speed=MAX_SPEED
            )
        if self.phase == "transport" and self._vias:
            if np.linalg.norm(s.eef[:2] - self._vias[0]) < 0.02:
                self._vias.pop(0)
                self.t = 0
            else:
                return goto(
                    s.eef, np.array([*self._vias[0], self.transport_z]), self.gripper, max_speed=MAX_SPEED
                )
        if self.phase == "transport":
            if np.linalg.norm(s.eef[:2] - above[:2]) < 0.01:
                self.phase, self.t = "descend", 0
            return goto(s.eef, above, self.gripper, max_speed=MAX_SPEED)
        return goto(s.eef, self.target, self.gripper, max_speed=0.4)


class DropPolicy:
    """Open the gripper in place (§2.4: Executor_Drop opens until open(gripper)).

    Its generic parameters (:data:`DROP_PARAMETERS`; the defaults are the pre-novelty drop): the
    release height (descend or rise by ``release_dz`` before opening, within 1 cm) and the opening
    speed (the gripper command's magnitude)."""

    def __init__(self, release_dz: float = 0.0, open_speed: float = 1.0):
        self.release_dz, self.open_speed = release_dz, open_speed

    def reset(self, world, operator: GroundOperator) -> None:
        self.hold = world.sensors().eef + np.array([0.0, 0.0, self.release_dz])
        self.released = self.release_dz == 0.0

    def act(self, world):
        s = world.sensors()
        self.released = self.released or abs(float(s.eef[2] - self.hold[2])) < 0.01
        gripper = OPEN * self.open_speed if self.released else CLOSE
        return goto(s.eef, self.hold, gripper, max_speed=0.3)


def _grid(name: str, low: float, high: float, via: str) -> SkillParameter:
    return SkillParameter(name, 0.0, low, high, 0.05, active_if=(via, "grid"))


AREAS = ("pick", "drop", "activate", "lightswitch")
MOVE_PARAMETERS = (
    SkillParameter("transport_z", TRANSPORT_Z, 0.95, 1.35, 0.01),
    SkillParameter("via1", "none", choices=("none", "grid", *AREAS)),
    _grid("via1_x", -0.20, 0.40, "via1"),
    _grid("via1_y", -0.40, 0.45, "via1"),
    SkillParameter("via2", "none", choices=("none", "grid", *AREAS)),
    _grid("via2_x", -0.20, 0.40, "via2"),
    _grid("via2_y", -0.40, 0.45, "via2"),
    SkillParameter("release_dx", 0.0, -0.10, 0.10, 0.01),
    SkillParameter("release_dy", 0.0, -0.10, 0.10, 0.01),
)
"""The scripted move's searchable parameters (issue 11 stage 2): the transport height, two
via-points on the workspace's 0.05 m grid (as the original's numeric grid) or at a known area, and
the release offset. Areas are resolved when the move starts (their centres come from the world)."""


class _AreaVias(MovePolicy):
    """A :class:`MovePolicy` whose via-points may name areas, resolved against the world."""

    def __init__(self, vias: tuple, **kw):
        super().__init__(**kw)
        self._named = vias

    def reset(self, world, operator: GroundOperator) -> None:
        self.vias = tuple(
            tuple(world.area_position(v)[:2]) if isinstance(v, str) else tuple(v) for v in self._named
        )
        super().reset(world, operator)


def parametrised_move(name: str, params) -> Executor:
    """The scripted move executor for ``params`` (see :data:`MOVE_PARAMETERS`; missing: defaults).

    Unlike the pre-novelty move it gives up when it stalls (:data:`STALL_STEPS`): a search trial
    that is blocked ends there instead of pushing against the obstacle until its phase limit."""
    p = {**{q.name: q.default for q in MOVE_PARAMETERS}, **params}
    vias: list = []
    for v in ("via1", "via2"):
        if p[v] == "grid":
            vias.append((float(p[f"{v}_x"]), float(p[f"{v}_y"])))
        elif p[v] != "none":
            vias.append(str(p[v]))
    offset = (float(p["release_dx"]), float(p["release_dy"]))
    policy = _AreaVias(
        tuple(vias), transport_z=float(p["transport_z"]), release_offset=offset, stall_steps=STALL_STEPS
    )
    return Executor(name, "move", policy, max_steps=500)


PICK_PARAMETERS = (
    SkillParameter("hover_dz", 0.10, 0.04, 0.20, 0.01),
    SkillParameter("approach_speed", 0.8, 0.2, 1.0, 0.05),
    SkillParameter("align_xy", 0.01, 0.004, 0.03, 0.002),
    SkillParameter("align_z", 0.02, 0.005, 0.05, 0.005),
    SkillParameter("descend_speed", 0.5, 0.1, 1.0, 0.05),
    SkillParameter("grasp_dz", 0.0, -0.04, 0.04, 0.005),
    SkillParameter("grasp_tolerance", 0.005, 0.002, 0.02, 0.001),
    SkillParameter("close_steps", 8, 2, 30, 1),
    SkillParameter("lift_z", TRANSPORT_Z, 0.90, 1.35, 0.01),
    SkillParameter("lift_speed", 0.5, 0.1, 1.0, 0.05),
)
"""The scripted pick's searchable parameters (issue 33): its own approach, alignment tolerance,
descent speed, grasp height, closing steps and lift; the defaults are the pre-novelty pick."""

DROP_PARAMETERS = (
    SkillParameter("release_dz", 0.0, -0.10, 0.10, 0.01),
    SkillParameter("open_speed", 1.0, 0.1, 1.0, 0.05),
)
"""The scripted drop's searchable parameters (issue 33): the release height (relative to where the
drop starts) and the opening speed; the defaults are the pre-novelty drop."""


def parametrised_pick(name: str, params) -> Executor:
    """The scripted pick for ``params`` (see :data:`PICK_PARAMETERS`; missing: defaults)."""
    p = {**{q.name: q.default for q in PICK_PARAMETERS}, **params}
    p["close_steps"] = int(p["close_steps"])
    return Executor(name, "pick", PickPolicy(**p), max_steps=500)


def parametrised_drop(name: str, params) -> Executor:
    """The scripted drop for ``params`` (see :data:`DROP_PARAMETERS`; missing: defaults)."""
    p = {**{q.name: q.default for q in DROP_PARAMETERS}, **params}
    return Executor(name, "drop", DropPolicy(**p), max_steps=100)


def parametrised_executors() -> dict[str, ParametrisedExecutor]:
    """A search space for each of the family's operators (:attr:`EnvFamily.parametrised`)."""
    return {
        "pick": ParametrisedExecutor("pick", PICK_PARAMETERS, parametrised_pick),
        "move": ParametrisedExecutor("move", MOVE_PARAMETERS, parametrised_move),
        "drop": ParametrisedExecutor("drop", DROP_PARAMETERS, parametrised_drop),
    }


def scripted_library(max_steps: int = 500) -> ExecutorLibrary:
    """The pre-novelty executor library: one scripted executor per operator (§2.4, §5.1)."""
    return ExecutorLibrary(
        [
            Executor("pick/scripted", "pick", PickPolicy(), max_steps=max_steps),
            Executor("move/scripted", "move", MovePolicy(), max_steps=max_steps),
            Executor("drop/scripted", "drop", DropPolicy(), max_steps=min(max_steps, 100)),
        ]
    )
