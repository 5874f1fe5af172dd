"""The Pick&Place :class:`~surmount.world.World`: the RoboSuite scene with its detector and task.

Faithful settings (prior-work-notes §2.1): Kinova3 with an OSC_POSITION arm controller (action
``[dx, dy, dz, gripper]`` in [-1, 1]^4), 20 Hz, horizon 1000, ``hard_reset=False`` (a reset takes
3 ms instead of 210 ms; measured-dependencies §1). The object is the can by default, or another
of robosuite's PickPlace objects (``object``): the task, the detector and the scripted executors
read it from the config.
"""

from __future__ import annotations

import logging
import os
import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from surmount.envs.pickplace.detector import PickPlaceDetector, task_object
from surmount.envs.pickplace.geometry import MAX_OBJECTS, OBJECTS, drop_cells
from surmount.errors import UnknownNameError, ValidationError
from surmount.symbolic.pddl_io import parse_problem, read_task
from surmount.symbolic.structs import Atom, Conjunction, GroundOperator, State, Task
from surmount.symbolic.transforms import rename_object

if TYPE_CHECKING:
    from surmount.envs.pickplace.fast_step import FastOSCStep

PACKAGE_DIR = Path(__file__).parent
DOMAIN_FILE = PACKAGE_DIR / "domain.pddl"
PROBLEM_FILE = PACKAGE_DIR / "problem.pddl"
ROBOTS = ("Kinova3", "Panda", "Sawyer", "IIWA", "UR5e")
"""The robosuite arms offered: those with a parallel two-finger gripper (the detector's grasp is
both pads on the object; :mod:`~surmount.envs.pickplace.gripper`)."""
NOT_OFFERED = {
    "Jaco": "its gripper JacoThreeFingerGripper has three fingers, and the detector and the scripted "
    "executors need a parallel two-finger gripper",
}
"""robosuite arms that are not offered, and why (asked for, the error says so and names the choices)."""
CAMERAS = ("frontview", "agentview", "birdview", "sideview")
STEPPERS = ("robosuite", "fast")
START_QPOS: dict[str, tuple[float, ...]] = {
    "Sawyer": (-0.5405, -0.9088, 0.0505, 1.7443, -0.0457, 0.7358, -2.0368),
}
"""Arm start poses that replace robosuite's ``init_qpos`` (the other robots keep robosuite's).

Sawyer's holds the end effector 1.0 m high over the pick bin's centre, the gripper turned as in
robosuite's own Sawyer pose (vertical, the same yaw), solved by damped least squares from that
pose (``python benchmarks/diag_robot_orientation.py --solve-start``). Under OSC_POSITION nothing
holds the gripper's orientation, and OSC's null-space torques pull the arm toward its start pose:
from robosuite's, 30 cm beside the bin, Sawyer's wrist had turned 44° on average by the end of an
episode and a finger landed on the can's rim (pre-novelty success 0.76; BENCHMARKS.md, "Other
robots")."""


@dataclass(frozen=True)
class PickPlaceConfig:
    """The simulator settings of the Pick&Place Can domain."""

    robot: str = "Kinova3"
    """RoboSuite robot; Kinova3 as in the paper."""
    object: str = OBJECTS[0]
    """The object to pick and place: one of robosuite's PickPlace objects (:data:`OBJECTS`); the
    can, as in the paper."""
    objects: tuple[str, ...] = ()
    """Several objects to pick and place in one task, each into its own cell of bin 2 (``drop1``,
    ``drop2``, ...: :func:`~surmount.envs.pickplace.geometry.drop_cells`), in this order; at most
    :data:`~surmount.envs.pickplace.geometry.MAX_OBJECTS`, each once. Empty (default): ``object``
    alone. Given, it replaces ``object`` (which must then be left at its default or name the first)."""
    controller: str = "OSC_POSITION"
    """Arm controller; OSC_POSITION gives the 4-D action of §2.1."""
    horizon: int = 1000
    """Primitive steps per episode."""
    control_freq: int = 20
    """Control frequency in Hz."""
    hard_reset: bool = False
    """Rebuild the model at every reset (slow; off by default)."""
    render: bool = False
    """Create the offscreen renderer (needed for images and videos only)."""
    camera: str = "agentview"
    image_size: tuple[int, int] = (512, 512)
    step: str = "fast"
    """Who steps the physics: ``fast`` (default: the same OSC control law and substeps on MuJoCo's
    own functions, :mod:`surmount.envs.pickplace.fast_step`; bit-identical to robosuite's step on
    the equivalence benchmark, about 2x faster) or ``robosuite`` (its ``env.step``, the reference)."""

    def __post_init__(self) -> None:
        if self.robot in NOT_OFFERED:
            raise ValidationError(
                f"robot {self.robot} is not offered: {NOT_OFFERED[self.robot]}; choices: {', '.join(ROBOTS)}"
            )
        if self.robot not in ROBOTS:
            raise UnknownNameError("robot", self.robot, ROBOTS)
        if self.object not in OBJECTS:
            raise UnknownNameError("object", self.object, OBJECTS)
        self._check_objects()
        if self.controller not in ("OSC_POSITION", "OSC_POSE"):
            raise ValidationError(f"controller must be OSC_POSITION or OSC_POSE, got {self.controller!r}")
        if self.camera not in CAMERAS:
            raise UnknownNameError("camera", self.camera, CAMERAS)
        if self.step not in STEPPERS:
            raise UnknownNameError("step", self.step, STEPPERS)
        if self.horizon <= 0 or self.control_freq <= 0:
            raise ValidationError(
                f"horizon and control_freq must be > 0, got {self.horizon}, {self.control_freq}"
            )

    def _check_objects(self) -> None:
        for name in self.objects:
            if name not in OBJECTS:
                raise UnknownNameError("object", name, OBJECTS)
        if len(set(self.objects)) != len(self.objects):
            twice = sorted({o for o in self.objects if self.objects.count(o) > 1})
            raise ValidationError(f"objects names {', '.join(twice)} twice; each object may be moved once")
        if len(self.objects) > MAX_OBJECTS:
            raise ValidationError(
                f"objects names {len(self.objects)} objects; the scene has target cells for at most {MAX_OBJECTS}"
            )
        if self.objects and self.object not in (OBJECTS[0], self.objects[0]):
            raise ValidationError(
                f"give object ({self.object}) or objects ({', '.join(self.objects)}), not both"
            )

    @property
    def task_objects(self) -> tuple[str, ...]:
        """The objects the task moves: ``objects``, or ``object`` alone."""
        return self.objects or (self.object,)


def base_task(obj: str | tuple[str, ...] = OBJECTS[0]) -> Task:
    """The Pick&Place task of §3.4 for object ``obj`` (a name of :data:`OBJECTS`): the package's
    PDDL files, written for the paper's object, with that object renamed ``obj``.

    Several objects (a tuple): the first renamed as one is, the others added to the problem, each
    starting in bin 1 and bound for its own cell of bin 2 (the i-th for ``drop<i>``)."""
    objs = (obj,) if isinstance(obj, str) else tuple(obj)
    task = read_task(DOMAIN_FILE, PROBLEM_FILE)
    task = rename_object(task, task_object(task).name, objs[0])
    if len(objs) == 1:
        return task
    return parse_problem(problem_text(objs), task.domain, source=f"<pickplace {' '.join(objs)}>")


def problem_text(objs: tuple[str, ...]) -> str:
    """The PDDL problem that moves ``objs`` (two or more), the i-th into cell ``drop<i>``."""
    cells = list(drop_cells(len(objs)))
    init = " ".join(f"(at {o} pick)" for o in objs)
    goal = " ".join(f"(at {o} {c}) (not (picked_up {o}))" for o, c in zip(objs, cells, strict=True))
    return (
        f"(define (problem pickplace-{'-'.join(objs)})\n"
        "  (:domain pickplace)\n"
        f"  (:objects {' '.join(objs[1:])} - object {' '.join(cells)} - location)\n"
        f"  (:init {init} (at_gripper gripper pick) (open gripper))\n"
        f"  (:goal (and {goal})))\n"
    )


def expected_effects(
    op: GroundOperator, task: Task, detected: frozenset[str] | None = None
) -> Conjunction[Atom]:
    """What each operator must bring about, as the detector sees it (β and the monitor's test):
    of the predicates ``detected`` (default: all) only; ``holding(gripper)`` is read only where a
    task has several objects.

    - ``pick``: ``picked_up(obj)`` (§3.4, synapses.py); the PDDL delete ``¬at(obj, loc)`` is not
      observable: the pick area (0.3 m) still contains the lifted object.
    - ``move``: its PDDL effects, the gripper at ``?to`` and no longer at ``?from``. (The original
      hard-codes ``at(can, ?to)``; with the object grasped near its centre the two coincide, and
      these also hold for moves to the activate or light-switch area in a re-plan.)
    - ``drop``: its PDDL effects (``at(obj, loc)``, ``¬picked_up(obj)``) and ``¬grasped(obj)`` of
      the original: released, fallen, in the bin.
    - any other (learned) operator: its PDDL effects.
    """
    effects = _beta(op, task)
    if detected is None:
        return effects
    return Conjunction(
        frozenset(a for a in effects.positive if a.predicate.name in detected),
        frozenset(a for a in effects.negative if a.predicate.name in detected),
    )


def _beta(op: GroundOperator, task: Task) -> Conjunction[Atom]:
    if op.name == "pick":
        return Conjunction(frozenset(a for a in op.add_effects if a.predicate.name == "picked_up"))
    if op.name == "drop":
        effects = op.effects
        return Conjunction(effects.positive, effects.negative | {task.atom("grasped", op.objects[0].name)})
    return op.effects


INITIATION_PREDICATES = ("at", "at_gripper", "picked_up", "light_off", "locked")
"""Predicates of the failure state that make a learned executor's I (Q8 of §12): those the plan
is written in, and the lasting conditions of the scene. Fleeting ones (``over``,
``at_grab_level``, contacts) are left out so that I holds again in the same situation."""


def initiation_from_failure(state: State) -> Conjunction[Atom]:
    """I(s): every stored literal of the failure state holds."""
    return Conjunction(frozenset(a for a in state.atoms if a.predicate.name in INITIATION_PREDICATES))


@dataclass(frozen=True)
class Sensors:
    """What a scripted controller reads: end-effector and object positions, grasp, finger gap."""

    eef: np.ndarray
    obj: np.ndarray
    """The object's position (its root body, as the detector reads it)."""
    grasped: bool
    finger_gap: float


ActionTransform = Callable[["PickPlaceWorld", np.ndarray], np.ndarray]
"""``transform(world, action) -> action``: read before the step, so it may read the world's state."""

CONSTRUCTION_DRAWS = 5
"""Seeds drawn for an unseeded world's construction before robosuite's placement error stands."""


def _check_opengl_platform() -> None:
    """Refuse in one line, before robosuite is built, a process whose PyOpenGL was imported
    with another platform than MuJoCo's osmesa: PyOpenGL fixes it at its first import, and an
    import that chose none (MetaDrive's, before the driving family chose the platform for it)
    gets GLX, which cannot render offscreen here."""
    if os.environ.get("MUJOCO_GL", "").strip().lower() != "osmesa":
        return
    platform = getattr(sys.modules.get("OpenGL.platform"), "PLATFORM", None)
    if platform is not None and "osmesa" not in type(platform).__name__.lower():
        raise ValidationError(
            f"rendering Pick&Place needs PyOpenGL's osmesa platform, but PyOpenGL was imported "
            f"earlier in this process with {type(platform).__name__}; set PYOPENGL_PLATFORM=osmesa "
            "in the environment before Python starts, or render in a process of its own"
        )


class PickPlaceWorld:
    """Pick&Place in RoboSuite (the can, or the configured object), seen through the §3.2 detector.

    ``layout`` places the novelty props (pre-novelty by default). The raw robosuite environment is
    ``self.env``; scripted executors read privileged positions through :attr:`env` as a real
    robot's controllers read proprioception, while the planner sees only :meth:`detect`.
    """

    family_name = "PickPlaceCan"

    def __init__(self, config: PickPlaceConfig | None = None, layout=None, seed: int | None = None):
        if config is not None and config.render:
            os.environ.setdefault("MUJOCO_GL", "osmesa")  # CPU offscreen rendering (Debian's libosmesa6)
            _check_opengl_platform()
        from surmount.envs.pickplace.scene import SurmountPickPlace  # lazy: robosuite

        _quiet_robosuite()
        # after the quieting: robosuite warns at import
        from robosuite.utils.errors import RandomizationError  # lazy: robosuite

        self.config = config or PickPlaceConfig()
        self.task = base_task(self.config.task_objects)
        # The construction's draws are seeded too: without a seed, one is drawn and recorded.
        # robosuite's placement cannot place the scene for a few seeds (318 of 0-647; it raises
        # RandomizationError in the constructor): a drawn seed is then drawn again, a given one
        # raises, as it always did.
        draws = CONSTRUCTION_DRAWS if seed is None else 1
        for attempt in range(draws):
            drawn = int(np.random.SeedSequence().generate_state(1)[0]) if seed is None else seed
            try:
                self.env = SurmountPickPlace(
                    layout=layout,
                    object_types=self.config.task_objects,
                    **_robosuite_kwargs(self.config, drawn),
                )
                break
            except RandomizationError:
                if attempt + 1 == draws:
                    raise
        self.construction_seed = seed = drawn
        if self.config.robot in START_QPOS:  # robosuite reads it at every reset, hard or not
            self.env.robots[0].init_qpos = np.array(START_QPOS[self.config.robot])
        self.detector = PickPlaceDetector(self.env, self.task)
        _LAST_OBJECTS[:] = [self.config.task_objects]
        self.action_transforms: list[ActionTransform] = []
        """What happens to an action between the executor and the robot's controllers, in order
        (novelties of the action path: :class:`~surmount.envs.pickplace.novelties.ActionNovelty`)."""
        self._steps = 0
        self._obs: dict[str, np.ndarray] = {}
        self._fast_step: FastOSCStep | None = None
        self.reset(seed)
        if self.config.step == "fast":
            self._fast_step = _fast_step_or_none(self.env, self.config.robot)

    # ------------------------------------------------------------------ World protocol

    def reset(self, seed: int | None = None) -> None:
        """Start an episode (seeded: the same seed, the same scene).

        robosuite's placement sampler can give up (``RandomizationError: Cannot place all
        objects``); the reset then draws again from the same generator (so a seeded episode stays
        reproducible) and logs it, up to :data:`RESET_ATTEMPTS` draws.
        """
        from robosuite.utils.errors import RandomizationError  # lazy: robosuite

        if seed is not None:
            rng = np.random.default_rng(seed)
            self.env.rng = rng
            for sampler in self.env.placement_initializer.samplers.values():
                sampler.rng = rng
        for attempt in range(1, RESET_ATTEMPTS + 1):
            try:
                self._obs = self.env.reset()
                break
            except RandomizationError as e:
                if attempt == RESET_ATTEMPTS:
                    raise ValidationError(
                        f"robosuite could not place the objects in {RESET_ATTEMPTS} draws ({e}); "
                        f"the layout leaves no room: {self.env.layout}"
                    ) from None
                _LOG.warning(
                    "reset (seed %s): robosuite could not place the objects (%s); drawing again (%d/%d)",
                    seed,
                    e,
                    attempt + 1,
                    RESET_ATTEMPTS,
                )
        self._steps = 0

    def step(self, action: np.ndarray) -> None:
        if self.time_up:
            raise ValidationError(f"the episode is over ({self.config.horizon} steps); call reset()")
        action = np.asarray(action, dtype=np.float64)
        for transform in self.action_transforms:
            action = transform(self, action)
        if self._fast_step is not None:
            self._obs = self._fast_step.step(action)
            self._fast_step.turn_rad = 0.0
        else:
            self._obs, _, _, _ = self.env.step(action)
        self._steps += 1

    def detect(self) -> State:
        return self.detector.detect()

    @property
    def can_turn_gripper(self) -> bool:
        """Whether :meth:`turn_gripper` turns it: on the fast step only (robosuite's own step
        sets its controller's goal inside ``env.step``)."""
        return self._fast_step is not None

    def turn_gripper(self, rad: float) -> None:
        """Turn the gripper's goal orientation by ``rad`` about the vertical at the next step only,
        on top of the action's motion. A scripted controller's channel: the 4-D action of
        ``OSC_POSITION`` holds no orientation (§2.1), and a box whose long side lies along the
        fingers cannot be grasped. No-op where :attr:`can_turn_gripper` is False."""
        if self._fast_step is not None:
            self._fast_step.turn_rad = float(rad)

    def finger_yaw(self) -> float:
        """Direction (rad, world frame, about the vertical) of the line from the right finger to
        the left one: the axis along which the gripper closes."""
        x = self.env.sim.data.body_xpos
        d = x[self.detector.left_finger] - x[self.detector.right_finger]
        return float(np.arctan2(d[1], d[0]))

    def object_grip_yaw(self, obj: str) -> float | None:
        """Direction (rad, world frame, about the vertical) that the fingers should close along on
        object ``obj``: its own axis of the detector's ``grip_axis`` (the narrow one of an elongated
        object, the upright one under a sloped top), from its pose; None for an object with none
        (the can)."""
        geo = self.detector.geometry[obj]
        if geo.grip_axis is None:
            return None
        axis = self.env.sim.data.body_xmat[geo.body].reshape(3, 3)[:, geo.grip_axis]
        return float(np.arctan2(axis[1], axis[0]))

    def rebuild(self) -> None:
        """Recompile the simulator model (MJCF-level novelties) and start a new episode."""
        self._obs = self.env.rebuild()
        self.detector.bind()
        self._steps = 0

    def save_state(self) -> dict[str, Any]:
        """A snapshot: MuJoCo's state, the scene's switches (door, light), the step counter."""
        env = self.env
        data = env.sim.data
        return {
            "qpos": np.array(data.qpos),
            "qvel": np.array(data.qvel),
            "act": np.array(data.act),
            "time": float(data.time),
            "scene": {k: _copy(getattr(env, k)) for k in _SCENE_STATE},
            "steps": self._steps,
            "obs": {k: np.array(v) for k, v in self._obs.items()},
        }

    def restore_state(self, snapshot: dict[str, Any]) -> None:
        """Continue from :meth:`save_state`'s snapshot (same model: no rebuild in between)."""
        env = self.env
        data = env.sim.data
        data.qpos[:], data.qvel[:] = snapshot["qpos"], snapshot["qvel"]
        if data.act is not None and len(snapshot["act"]):
            data.act[:] = snapshot["act"]
        data.time = snapshot["time"]
        for k, v in snapshot["scene"].items():
            setattr(env, k, _copy(v))
        env._set_door_lock(env.door_locked)
        env._set_lights(env.light_on)
        env.sim.forward()
        self._obs = {k: np.array(v) for k, v in snapshot["obs"].items()}
        self._steps = int(snapshot["steps"])
        self.detector.invalidate()

    def goal_vector(self) -> np.ndarray:
        """The detector's 16-dim vector (§3.3 order), blinded as the detector is."""
        return self.detector.vector()

    def goal_literals(self, conjunction: Conjunction[Atom]) -> dict[str, bool | float]:
        return self.detector.goal_literals(conjunction)

    @property
    def object_name(self) -> str:
        """The PDDL name of the object the task moves (the can: ``can``)."""
        return self.detector.obj

    @property
    def grasp_dz(self) -> float:
        """Height of the object's grasp point above its position (m; 0.0 for the can), from its
        geometry (:func:`~surmount.envs.pickplace.detector.grasp_offset`)."""
        return self.detector.grasp_dz

    def observation(self) -> np.ndarray:
        """Proprioception, the object's state and the six area distances of §2.3 (float32)."""
        o = self._obs
        return np.concatenate([o["robot0_proprio-state"], o["object-state"], self.area_distances()]).astype(
            np.float32
        )

    def expected_effects(self, operator: GroundOperator) -> Conjunction[Atom]:
        return expected_effects(operator, self.task, self.detector.predicates)

    @property
    def steps(self) -> int:
        return self._steps

    @property
    def horizon(self) -> int:
        return self.config.horizon

    @property
    def time_up(self) -> bool:
        return self._steps >= self.config.horizon

    def info(self) -> dict[str, Any]:
        return {
            "robosuite/success": bool(self.env._check_success()),
            "light_on": bool(self.env.light_on),
            "door_locked": bool(self.env.door_locked),
        }

    # ------------------------------------------------------------------ extras

    def sensors(self, obj: str | None = None) -> Sensors:
        """Privileged readings for scripted controllers (never masked by the light), of object
        ``obj`` (a PDDL name), or by default of the one in the gripper, else the first."""
        det = self.detector
        held, _ = det.touched()
        name = obj if obj is not None else next((o for o in det.objects if o in held), det.obj)
        if name not in det.geometry:
            raise UnknownNameError("task object", name, det.objects)
        pos = self.env.sim.data.body_xpos[det.geometry[name].body]
        return Sensors(np.array(self.env.eef_pos), np.array(pos), name in held, det.finger_gap())

    def object_grasp_dz(self, obj: str) -> float:
        """Height of object ``obj``'s grasp point above its position (m), from its geometry."""
        return self.detector.geometry[obj].grasp_dz

    def area_position(self, name: str) -> np.ndarray:
        """Centre of a named area (pick, drop, activate, lightswitch)."""
        areas = self.detector.area_positions()
        if name not in areas:
            raise UnknownNameError("area", name, areas)
        return np.array(areas[name], dtype=float)

    @property
    def action_dim(self) -> int:
        return int(self.env.action_dim)

    @property
    def observation_dim(self) -> int:
        return int(self.observation().shape[0])

    def area_distances(self) -> np.ndarray:
        """The six "lidar-like" distances of §2.3; the first five read 10 m when the light is off."""
        env = self.env
        eef = env.eef_pos
        door = env.sim.data.body_xpos[env.door_body_id]
        # door poles at ±~0.11 m along the door, plate centre over its hole, cylinder axis
        yaw_dir = np.array([1.0, 0.0])
        poles = [door[:2] + 0.10 * yaw_dir, door[:2] - 0.12 * yaw_dir]
        plate = env.sim.data.body_xpos[env.plate_body_id][:2] + np.array([0.11, 0.0])
        cyl = env.sim.data.body_xpos[env.cylinder_body_id][:2]
        d = [float(np.linalg.norm(eef[:2] - p)) for p in (*poles, plate, cyl)]
        d += [float(np.linalg.norm(eef - env.activate_pos)), float(np.linalg.norm(eef - env.lightswitch_pos))]
        out = np.minimum(np.array(d, dtype=np.float32), 10.0)
        if not env.light_on:
            out[:5] = 10.0
        return out

    def render(self) -> np.ndarray:
        """An RGB image (H, W, 3) from the configured camera; needs ``render=True``."""
        if not self.config.render:
            raise ValidationError(
                "this world was built with render=False; build it with PickPlaceConfig(render=True)"
            )
        w, h = self.config.image_size
        img = self.env.sim.render(width=w, height=h, camera_name=self.config.camera)
        return np.ascontiguousarray(img[::-1])

    def close(self) -> None:
        self.env.close()


_SCENE_STATE = ("light_on", "door_locked", "door_removed", "_inside")
"""What a snapshot keeps of the scene besides MuJoCo's state."""


def _copy(value: Any) -> Any:
    return dict(value) if isinstance(value, dict) else value


_LAST_OBJECTS: list[tuple[str, ...]] = []


def last_objects() -> tuple[str, ...]:
    """The objects of the last world built in this process (the default, the can, before any)."""
    return _LAST_OBJECTS[-1] if _LAST_OBJECTS else (OBJECTS[0],)


_FAST_STEP_REFUSALS: set[tuple[str, str]] = set()


def _fast_step_or_none(env, robot: str):
    """The fast step for ``env``, or None (robosuite's own step) where it cannot reproduce
    robosuite's (IIWA: its controller's base frame turns with the first joint); said once per
    robot and reason in a process."""
    from surmount.envs.pickplace.fast_step import FastOSCStep  # lazy: mujoco

    try:
        return FastOSCStep(env)  # follows env.reset()/rebuild() by itself
    except ValidationError as e:
        if (robot, str(e)) not in _FAST_STEP_REFUSALS:
            _FAST_STEP_REFUSALS.add((robot, str(e)))
            _LOG.warning("robot %s: %s; stepping with robosuite's own env.step", robot, e)
        return None


RESET_ATTEMPTS = 20
"""Draws a reset tries before it gives up on a layout (one failed draw was seen in ~20 resets)."""
_LOG = logging.getLogger(__name__)


def _quiet_robosuite() -> None:
    """robosuite logs every controller config it loads at INFO; keep warnings only."""
    for name in ("robosuite_logs", "robosuite"):
        logger = logging.getLogger(name)
        logger.setLevel(logging.WARNING)
        for h in logger.handlers:
            h.setLevel(logging.WARNING)


def _robosuite_kwargs(config: PickPlaceConfig, seed: int | None) -> dict[str, Any]:
    from robosuite.controllers import (  # lazy: robosuite
        load_composite_controller_config,
        load_part_controller_config,
    )

    composite = load_composite_controller_config(robot=config.robot)
    arm = load_part_controller_config(default_controller=config.controller)
    arm["gripper"] = {"type": "GRIP"}
    composite["body_parts"]["right"] = arm
    return dict(
        robots=config.robot,
        controller_configs=composite,
        has_renderer=False,
        has_offscreen_renderer=config.render,
        use_camera_obs=False,
        horizon=config.horizon,
        control_freq=config.control_freq,
        hard_reset=config.hard_reset,
        render_camera=config.camera,
        ignore_done=True,
        seed=seed,
    )
