"""The Pick&Place novelty helpers, the five novelties of the paper (prior-work-notes §2.2 and §4)
and three beyond them (issue 33).

The paper's five break *move* (transporting the grasped can from bin 1 to bin 2). Positions are
world coordinates (the notes give them relative to bin 1). As in the original, each novelty draws a
small jitter of its object once, from its own seeded generator (± 1 mm, ± 3 mm for the cylinder's y).

The three beyond the paper's (:class:`RotatedFrame`, :class:`WeakController`,
:class:`GripperInverted`) change the robot's action path (:class:`ActionNovelty`): what reaches the
controllers is not what the executor sent. No re-plan and no point of an executor's parameter search
space (:func:`~surmount.envs.pickplace.executors.parametrised_executors`) repairs them; they need a
new control (docs/novelties.md, "Beyond the paper's five").
"""

from __future__ import annotations

import math

import numpy as np

from surmount.envs.pickplace.geometry import BIN1_POS, BIN2_POS, SceneLayout
from surmount.novelties.base import Novelty, register_novelty

FAMILY = "PickPlaceCan"


class LayoutNovelty(Novelty):
    """A Pick&Place novelty expressed as a change of the scene layout (props, bin, door, light)."""

    family = FAMILY

    def change(self, layout):  # pragma: no cover - abstract in spirit
        raise NotImplementedError

    def _apply(self, world) -> None:
        self._saved = world.env.layout
        world.env.set_layout(self.change(self._saved))

    def _revert(self, world) -> None:
        world.env.set_layout(self._saved)


class MJCFNovelty(Novelty):
    """A novelty that edits the MJCF model (adds or changes objects): :meth:`edit` receives the
    robosuite task model before compilation; applying and reverting recompile the simulator."""

    family = FAMILY

    def edit(self, model) -> None:  # pragma: no cover - abstract in spirit
        raise NotImplementedError

    def _apply(self, world) -> None:
        world.env.model_editors.append(self.edit)
        world.rebuild()

    def _revert(self, world) -> None:
        world.env.model_editors.remove(self.edit)
        world.rebuild()


def _jitter(rng, *half_widths: float) -> tuple[float, ...]:
    return tuple(float(rng.uniform(-h, h)) for h in half_widths)


@register_novelty("Hole", "a plate with a hole over the drop bin: the can must go through the hole")
class Hole(LayoutNovelty):
    """Plate over bin 2 (bottom at 0.92 m, §4); its 10 cm hole is 6 cm from the bin centre."""

    breaks = ("move",)
    # The notes put the hole centre 2.7 cm off the bin centre, which lets the nominal descent
    # graze through with the can's edge 1 cm on the plate; 6 cm off blocks it reliably while the
    # can, released above the hole, still lands within the drop area.
    HOLE_CENTRE = (0.04, 0.28)

    def change(self, layout: SceneLayout) -> SceneLayout:
        dx, dy = _jitter(self.rng, 0.001, 0.001)
        x = self.HOLE_CENTRE[0] - 0.11 + dx  # the plate's origin is 0.11 m from its hole centre
        return layout.replace(
            plate_pos=(x, self.HOLE_CENTRE[1] + dy, 0.92 + (layout.bin2_pos[2] - BIN2_POS[2]))
        )


@register_novelty("Elevated", "the drop bin raised by 15 cm (bin 2 z 0.8 -> 0.95)")
class Elevated(LayoutNovelty):
    breaks = ("move",)

    def change(self, layout: SceneLayout) -> SceneLayout:
        x, y, _ = layout.bin2_pos
        return layout.replace(bin2_pos=(x, y, 0.95))


@register_novelty("Obstacle", "a tall thin cylinder (r 3 cm, 0.8 m) between the bins, in the transport path")
class Obstacle(LayoutNovelty):
    breaks = ("move",)

    def change(self, layout: SceneLayout) -> SceneLayout:
        dx, dy = _jitter(self.rng, 0.001, 0.003)
        return layout.replace(
            cylinder_pos=(BIN1_POS[0] - 0.07 + dx, BIN1_POS[1] + 0.27 + dy, BIN1_POS[2] + 0.1)
        )


@register_novelty(
    "Door", "a locked door across the corridor; entering the activate area unlocks and removes it"
)
class Door(LayoutNovelty):
    """The paper's "Door" (class ``Locked`` in the original code)."""

    breaks = ("move",)

    def change(self, layout: SceneLayout) -> SceneLayout:
        (dy,) = _jitter(self.rng, 0.001)
        return layout.replace(
            door_pos=(BIN1_POS[0] - 0.05, BIN1_POS[1] + 0.4 + dy, BIN1_POS[2] + 0.1),
            door_yaw=-math.pi / 2,
            door_locked=True,
        )


@register_novelty(
    "Lightoff", "the light is off: the detector is blinded until the gripper enters the light switch"
)
class Lightoff(LayoutNovelty):
    breaks = ("move",)

    def change(self, layout: SceneLayout) -> SceneLayout:
        return layout.replace(light_on=False)


# ---------------------------------------------------------------------------------- action path


class ActionNovelty(Novelty):
    """A Pick&Place novelty in the robot's action path: :meth:`transform` maps the action an
    executor sends (``[dx, dy, dz, gripper]``) to the one the controllers receive. Applying appends
    it to the world's :attr:`~surmount.envs.pickplace.world.PickPlaceWorld.action_transforms`;
    reverting restores the list as it was."""

    family = FAMILY
    local = False  # a new control, not a skill over the executors there are

    def transform(self, world, action: np.ndarray) -> np.ndarray:  # pragma: no cover - abstract in spirit
        raise NotImplementedError

    def _apply(self, world) -> None:
        self._saved = list(world.action_transforms)
        world.action_transforms.append(self.transform)

    def _revert(self, world) -> None:
        world.action_transforms[:] = self._saved


def carrying(world) -> bool:
    """The gripper holds the can: both finger pads touch it (the simulator's contacts, never
    masked by the light). True from pick's closing to drop's release."""
    grasped, _ = world.detector.contacts()
    return bool(grasped)


def rotate_z(vector: np.ndarray, angle_rad: float) -> np.ndarray:
    """``vector`` (x, y, z) rotated by ``angle_rad`` about the z axis."""
    c, s = math.cos(angle_rad), math.sin(angle_rad)
    x, y, z = vector
    return np.array([c * x - s * y, s * x + c * y, z])


@register_novelty(
    "RotatedFrame",
    "the arm's translation command rotated 120 degrees about z while the gripper holds the can",
)
class RotatedFrame(ActionNovelty):
    """While the gripper holds the can (:func:`carrying`), the translation the controller receives
    is the commanded one rotated by 120° (± 1°, drawn once) about z: a miswired wrist frame.

    *move*'s straight-line P-control then turns the error by 120°: its closed loop
    ``e' = e - k R e`` has eigenvalues ``1 - k e^{±i 120°}``, of modulus above 1 for every gain, so
    the end effector spirals away from every target, via-point or release point that *move*'s
    parameters can name. Pick is untouched (closing and lifting command no horizontal motion)."""

    breaks = ("move",)
    ANGLE_DEG = 120.0
    JITTER_DEG = 1.0

    def __init__(self, seed: int | None = None):
        super().__init__(seed)
        self.angle_deg = self.ANGLE_DEG + float(self.rng.uniform(-self.JITTER_DEG, self.JITTER_DEG))

    def transform(self, world, action: np.ndarray) -> np.ndarray:
        if not carrying(world):
            return action
        out = np.array(action, dtype=np.float64)
        out[:3] = rotate_z(out[:3], math.radians(self.angle_deg))
        return out


@register_novelty("WeakController", "the arm's controller gives a fifth of the commanded translation")
class WeakController(ActionNovelty):
    """The arm's translation output range cut to a fifth (0.20 ± 0.01, drawn once) for the whole
    episode: a commanded 5 cm step moves the goal 1 cm. As the controller's own output scale does,
    it clips the command to [-1, 1] first and scales after, so no command reaches past a fifth of
    the old range.

    The scripted executors' P-gain (10 per m) and step limits are not parameters. The pre-novelty
    move's 0.5 m transport at a fifth of its speed (about 1.3 mm a step) runs out its 250-step
    phase limit; the searched move, whose via-points restart that clock, gives up on its stall
    test (5 mm in 15 steps), which its slowed P-control fails centimetres before the 2 cm of a
    via-point or the 1 cm above the drop area it must reach; pick's speed parameters end at 1.0,
    a fifth of the old range after the cut."""

    breaks = ("move", "pick")
    FACTOR = 0.2
    JITTER = 0.01

    def __init__(self, seed: int | None = None):
        super().__init__(seed)
        self.factor = self.FACTOR + float(self.rng.uniform(-self.JITTER, self.JITTER))

    def transform(self, world, action: np.ndarray) -> np.ndarray:
        out = np.array(action, dtype=np.float64)
        out[:3] = np.clip(out[:3], -1.0, 1.0) * self.factor
        return out


@register_novelty("GripperInverted", "the gripper command inverted: open closes the gripper, close opens it")
class GripperInverted(ActionNovelty):
    """The gripper's command negated (robosuite's ``-1`` open, ``1`` close; ``0`` still holds).

    Pick opens before its approach and waits for the fingers to part, which they never do; drop
    opens to release, which closes. Their parameters choose heights, speeds, tolerances and the
    opening's magnitude (``open_speed`` in [0.1, 1]), never its sign, and every plan starts with
    pick. It draws nothing (seeded for the API's sake)."""

    breaks = ("pick", "drop")

    def transform(self, world, action: np.ndarray) -> np.ndarray:
        out = np.array(action, dtype=np.float64)
        out[3:] = -out[3:]
        return out
