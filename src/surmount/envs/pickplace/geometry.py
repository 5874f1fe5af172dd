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
MAX_OBJECTS = 2
"""Objects one task may move (``objects``): each gets a cell of bin 2 (:func:`drop_cells`). Two
were measured; with more, the cells are quadrants whose 0.1 m spheres a tall object resting in its
quadrant barely fits, and robosuite's placement of more objects in the spawn area fails more often."""
MIN_SEPARATION_M = 0.15
"""Least distance between two task objects' centres (x, y) when a scene is placed: robosuite's
sampler keeps objects from overlapping only, and an open gripper's fingers (13 cm apart on
Kinova3) come down on a neighbour closer than this. A one-object scene has no neighbour."""
BIN2_SIZE_XY = (0.39, 0.49)
"""Bin 2's footprint (m): robosuite's ``bin_size`` of the PickPlace arena."""


CELL_HEIGHT = 0.05
"""Height of a cell's centre above bin 2's base (m): its sphere, smaller than the drop area's,
then holds an object resting in the cell (the cereal's centre 9.5 cm above the base) and the
gripper at the move's approach height (12 cm above the base, :data:`~surmount.envs.pickplace.
executors.DESCEND_Z`) with the object still picked up."""


def drop_cells(n: int) -> dict[str, tuple[tuple[float, float, float], float]]:
    """The target areas of an ``n``-object task (n >= 2): ``drop1`` ... ``dropn``, each an (x, y, z)
    offset from bin 2's centre (z: :data:`CELL_HEIGHT`) and the radius of its sphere (m), bin 2's
    halves along y (the first nearer bin 1) for two objects. A one-object task has none: its target
    is ``drop``, a sphere around bin 2's centre."""
    if n < 2:
        return {}
    half_x, half_y = BIN2_SIZE_XY[0] / 2, BIN2_SIZE_XY[1] / 2
    if n == 2:
        offsets = [(0.0, -half_y / 2), (0.0, half_y / 2)]
        radius = min(half_x, half_y / 2)
    else:  # quadrants, row by row
        offsets = [(dx * half_x / 2, dy * half_y / 2) for dy in (-1, 1) for dx in (-1, 1)][:n]
        radius = min(half_x, half_y) / 2
    return {f"drop{i + 1}": ((*offset, CELL_HEIGHT), radius) for i, offset in enumerate(offsets)}


def target_area(name: str) -> str:
    """The kind of area ``name`` is: ``drop`` for bin 2's cells (``drop1`` ...), else itself."""
    return "drop" if name.startswith("drop") and name[4:].isdigit() else name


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
