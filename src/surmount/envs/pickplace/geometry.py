"""Scene geometry and the layout of the novelty props (no simulator import).

World coordinates in metres; prior-work-notes §2.2 gives the same positions relative to bin 1.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

BIN1_POS = (0.1, -0.25, 0.8)
BIN2_POS = (0.1, 0.28, 0.8)
# The activate area is 13 cm higher than bin1 + (0.05, 0.20, 0.32) of §2.2: there, the corridor in
# which the can clears the bin walls passes through it, and the pre-novelty transport would unlock
# the door by chance (in the original, the base MOVE policy was learned and its corridor unknown).
ACTIVATE_POS = (0.15, -0.05, 1.25)
LIGHTSWITCH_POS = (-0.15, -0.05, 1.12)  # bin1 + (-0.25, 0.20, 0.32)
ACTIVATE_RADIUS = 0.15
LIGHTSWITCH_RADIUS = 0.10
# Spawn area of the object (§2.2, the can's): x in bin1.x + [-0.145, 0], y in bin1.y + [-0.0975, 0.195].
OBJECT_X_RANGE = (-0.145, 0.0)
OBJECT_Y_RANGE = (-0.0975, 0.195)
OBJECTS = ("can", "milk", "bread", "cereal")
"""The objects of robosuite's PickPlace (its ``object_type``), one per world; the first, the can,
is the paper's and the default. Each is also the task's PDDL object of that name."""
FAR_AWAY = (-10.0, -0.5, 0.9)


@dataclass(frozen=True)
class SceneLayout:
    """Where the props are and how the scene is set at each reset (world frame, metres)."""

    bin2_pos: tuple[float, float, float] = BIN2_POS
    door_pos: tuple[float, float, float] = (-9.98, -0.51, 0.9)  # bin1 + (-10.08, -0.26, 0.1): absent
    door_yaw: float = -1.5 * math.pi
    door_locked: bool = False
    # Parked away like the door and the plate: at bin1 + (0.15, 0.27, 0.1), "out of the path", it
    # stood between the bins in every scene (docs/gallery/), pre-novelty included.
    cylinder_pos: tuple[float, float, float] = (-10.0, 0.0, 0.9)
    # Parked away: at bin1 + (-0.4, 0.525, 0.1) (§2.2, "beside the drop bin") the plate reaches over
    # bin 2's near edge in this scene.
    plate_pos: tuple[float, float, float] = (-10.0, 0.5, 0.9)
    light_on: bool = True

    def replace(self, **changes) -> SceneLayout:
        return dataclasses.replace(self, **changes)
