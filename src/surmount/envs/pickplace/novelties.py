"""The Pick&Place novelty helpers and the five novelties of the paper (prior-work-notes §2.2 and §4).

All five break *move* (transporting the grasped can from bin 1 to bin 2). Positions are world
coordinates (the notes give them relative to bin 1). As in the original, each novelty draws a small
jitter of its object once, from its own seeded generator (± 1 mm, ± 3 mm for the cylinder's y).
"""

from __future__ import annotations

import math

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
