"""The RoboSuite scene: stock ``PickPlace`` (one object, the can by default, or the task's objects)
with the novelty props always present.

Geometry follows prior-work-notes §2.2 (offsets there are relative to bin 1; here they are world
coordinates). Every prop that a novelty uses (door, cylinder, plate with a hole) is in the model of
every variant, parked where it is harmless, and the activate and light-switch areas exist as
visual-only sites, so that the model and the symbolic vocabulary are the same before and after a
novelty. A novelty changes the :class:`SceneLayout`; :meth:`SurmountPickPlace.set_layout` writes
it into the compiled MuJoCo model (no recompilation, so ``hard_reset=False`` keeps working).

Two scene mechanics run after every step (§4, Q15): entering the activate sphere unlocks a locked
door and removes it (edge-triggered), entering the light-switch sphere toggles the light.
"""

from __future__ import annotations

import math

import numpy as np

from surmount.envs.pickplace import robosuite_log  # noqa: F401  (before robosuite: quiets its start-up)

# isort: split
from robosuite.environments.manipulation.pick_place import PickPlace
from robosuite.models.objects import CylinderObject, DoorObject, PlateWithHoleObject
from robosuite.utils.errors import RandomizationError
from robosuite.utils.mjcf_utils import array_to_string, new_site

from surmount.envs.pickplace.geometry import (
    ACTIVATE_POS,
    ACTIVATE_RADIUS,
    BIN1_POS,
    FAR_AWAY,
    LIGHTSWITCH_POS,
    LIGHTSWITCH_RADIUS,
    MIN_SEPARATION_M,
    OBJECT_X_RANGE,
    OBJECT_Y_RANGE,
    OBJECTS,
    SceneLayout,
)
from surmount.envs.pickplace.gripper import check_parallel_gripper

MESH_GEOM = 7
"""MuJoCo's ``mjGEOM_MESH``."""
PLACEMENT_DRAWS = 50
"""Placements a reset of a several-object scene draws before it gives up (about 1 in 3 of the
§2.2 spawn area's keeps two objects :data:`MIN_SEPARATION_M` apart)."""


class SurmountPickPlace(PickPlace):
    """``PickPlace`` with the task's objects (``object_types``, names of :data:`OBJECTS`; default:
    ``object_type`` alone), the novelty props, the two areas and their mechanics.

    robosuite's ``single_object_mode=2`` with the first object: its sampler places all four objects
    in the spawn area, then clears away those the task does not use (:meth:`clear_objects`), so a
    one-object scene is robosuite's own, and the objects of a larger task never overlap."""

    def __init__(
        self,
        layout: SceneLayout | None = None,
        object_type: str = OBJECTS[0],
        object_types: tuple[str, ...] = (),
        **kwargs,
    ):
        self.object_types = tuple(object_types) or (object_type,)
        """The task's objects, in the task's order (the first is robosuite's ``object_type``)."""
        self.model_editors: list = []
        """Callables that edit the MJCF task model after it is built (MJCF-level novelties)."""
        self.layout = layout or SceneLayout()
        self.light_on = self.layout.light_on
        self.door_locked = self.layout.door_locked
        self.door_removed = False
        self._inside = {"activate": False, "lightswitch": False}
        kwargs.setdefault("bin1_pos", BIN1_POS)
        kwargs.setdefault("bin2_pos", self.layout.bin2_pos)
        if isinstance(kwargs.get("robots"), str):  # before robosuite builds it: one line, no warnings
            check_parallel_gripper(kwargs["robots"])
        super().__init__(single_object_mode=2, object_type=self.object_types[0], **kwargs)

    def clear_objects(self, object_names):
        """robosuite's, sparing the task's objects: it clears all but ``object_type``."""
        keep = {self.objects[self.object_to_id[t]].name for t in self.object_types}
        names = {object_names} if isinstance(object_names, str) else set(object_names)
        super().clear_objects(sorted(names - keep))

    # ------------------------------------------------------------------------------ model

    def _load_model(self):
        super()._load_model()
        arena = self.model.mujoco_arena
        self._remove_bin2_dividers(arena)
        self.door = DoorObject(name="Door", friction=0.0, damping=0.0, lock=True)
        self.cylinder = CylinderObject(
            name="Obstacle", size=[0.03, 0.4], rgba=[0.1, 0.7, 0.1, 1], joints=None, density=1000
        )
        self.plate = PlateWithHoleObject(name="Plate")
        for prop in (self.door, self.cylinder, self.plate):
            prop.get_obj().set("pos", array_to_string(FAR_AWAY))
        self.model.merge_objects([self.door, self.cylinder, self.plate])
        arena.worldbody.append(
            new_site(
                "activate_area",
                rgba=(0.1, 0.3, 1.0, 0.25),
                pos=ACTIVATE_POS,
                size=(ACTIVATE_RADIUS,),
                group="1",
            )
        )
        arena.worldbody.append(
            new_site(
                "lightswitch_area",
                rgba=(1.0, 0.1, 0.1, 0.25),
                pos=LIGHTSWITCH_POS,
                size=(LIGHTSWITCH_RADIUS,),
                group="1",
            )
        )
        for edit in self.model_editors:
            edit(self.model)

    @staticmethod
    def _remove_bin2_dividers(arena) -> None:
        # Stock bin 2 is split in four quadrants for the four-object task. With one object, the drop
        # area of §3.2 is a 0.15 m sphere around the bin centre, which the dividers would block.
        bin2 = arena.worldbody.find("./body[@name='bin2']")
        for geom in list(bin2.findall("geom")):
            if geom.get("pos") == "0 0 0.05":
                bin2.remove(geom)

    def _get_placement_initializer(self):
        super()._get_placement_initializer()
        sampler = self.placement_initializer.samplers["CollisionObjectSampler"]
        sampler.x_range, sampler.y_range = list(OBJECT_X_RANGE), list(OBJECT_Y_RANGE)

    def _setup_references(self):
        super()._setup_references()
        m = self.sim.model
        self.door_body_id = m.body_name2id(self.door.root_body)
        self.cylinder_body_id = m.body_name2id(self.cylinder.root_body)
        self.plate_body_id = m.body_name2id(self.plate.root_body)
        self.door_hinge_id = m.joint_name2id(self.door.hinge_joint)
        self.door_hinge_qpos_addr = m.get_joint_qpos_addr(self.door.hinge_joint)
        self.activate_pos = np.array(ACTIVATE_POS)
        self.lightswitch_pos = np.array(LIGHTSWITCH_POS)
        self.eef_body_id = m.body_name2id(self.robots[0].gripper["right"].naming_prefix + "eef")
        self.targets = {t: self.objects[self.object_to_id[t]] for t in self.object_types}
        """The robosuite objects of this task by PDDL name (``object_types``); the others are
        cleared away."""
        self.target_body_ids = {t: self.obj_body_id[o.name] for t, o in self.targets.items()}
        self.target_geom_id_sets = {t: tuple(self.obj_geom_id[o.name]) for t, o in self.targets.items()}
        self.target = self.targets[self.object_types[0]]
        """The first of them (the only one of a one-object task)."""
        self.target_body_id = self.target_body_ids[self.object_types[0]]
        self.target_geom_ids = self.target_geom_id_sets[self.object_types[0]]
        # Captured once per compiled model: references are set up again at every reset, possibly
        # with the light off.
        if getattr(self, "_light_model", None) is not m:
            self._light_model = m
            self._light_defaults = (
                np.array(m.light_diffuse),
                np.array(m.light_ambient),
                np.array(m.vis.headlight.diffuse),
            )
            self.door_hinge_range = np.array(m.jnt_range[self.door_hinge_id])

    # ------------------------------------------------------------------------------ layout

    def set_layout(self, layout: SceneLayout) -> None:
        """Adopt ``layout`` now and at every later reset."""
        self.layout = layout
        self.bin2_pos = np.array(layout.bin2_pos)
        self._apply_layout()

    def _apply_layout(self) -> None:
        m = self.sim.model
        lay = self.layout
        m.body_pos[self.sim.model.body_name2id("bin2")] = lay.bin2_pos
        self._place(self.door_body_id, lay.door_pos, lay.door_yaw)
        self._place(self.cylinder_body_id, lay.cylinder_pos)
        self._place(self.plate_body_id, lay.plate_pos)
        self.light_on = lay.light_on
        self.door_locked = lay.door_locked
        self.door_removed = False
        self._set_door_lock(self.door_locked)
        self._set_lights(self.light_on)
        self.sim.forward()

    def _place(self, body_id: int, bottom_pos, yaw: float = 0.0) -> None:
        # Layout positions are the prop's bottom, as robosuite's placement samplers use them.
        obj = {
            self.door_body_id: self.door,
            self.cylinder_body_id: self.cylinder,
            self.plate_body_id: self.plate,
        }[body_id]
        pos = np.array(bottom_pos, dtype=float) - np.array(obj.bottom_offset)
        self.sim.model.body_pos[body_id] = pos
        self.sim.model.body_quat[body_id] = (math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2))

    def _set_door_lock(self, locked: bool) -> None:
        # A locked door cannot swing: its hinge range is clamped shut.
        self.sim.model.jnt_range[self.door_hinge_id] = (0.0, 0.0) if locked else self.door_hinge_range

    def _set_lights(self, on: bool) -> None:
        diffuse, ambient, head = self._light_defaults
        scale = 1.0 if on else 0.08
        self.sim.model.light_diffuse[:] = diffuse * scale
        self.sim.model.light_ambient[:] = ambient * scale
        self.sim.model.vis.headlight.diffuse[:] = head * scale

    def rebuild(self) -> dict:
        """Recompile the model (after ``model_editors`` changed) and reset; returns the observation."""
        hard: bool = self.hard_reset  # type: ignore[has-type]
        self.hard_reset = True
        try:
            return self.reset()
        finally:
            self.hard_reset = hard

    def _reset_internal(self):
        # Several objects: robosuite's placement drawn again until they stand apart (the draws
        # come from the seeded generator, so a seeded episode stays reproducible).
        for _ in range(PLACEMENT_DRAWS):
            super()._reset_internal()
            if self._separated():
                break
        else:
            raise RandomizationError(
                f"no placement of {', '.join(self.object_types)} in {PLACEMENT_DRAWS} draws with "
                f"{MIN_SEPARATION_M} m between them"
            )
        self._apply_layout()
        self._inside = {"activate": False, "lightswitch": False}

    def _separated(self) -> bool:
        """Every two task objects stand at least :data:`MIN_SEPARATION_M` apart (x, y)."""
        xy = [self.sim.data.get_joint_qpos(o.joints[0])[:2] for o in self.targets.values()]
        return all(
            float(np.linalg.norm(a - b)) >= MIN_SEPARATION_M for i, a in enumerate(xy) for b in xy[i + 1 :]
        )

    # ------------------------------------------------------------------------------ mechanics

    @property
    def eef_pos(self) -> np.ndarray:
        return self.sim.data.body_xpos[self.eef_body_id]

    def _post_action(self, action):
        reward, done, info = super()._post_action(action)
        self.run_mechanics()
        return reward, done, info

    def run_mechanics(self) -> None:
        """Edge-triggered area effects: unlock and remove the door; toggle the light."""
        eef = self.eef_pos
        in_activate = float(np.linalg.norm(eef - self.activate_pos)) < ACTIVATE_RADIUS
        in_switch = float(np.linalg.norm(eef - self.lightswitch_pos)) < LIGHTSWITCH_RADIUS
        if in_activate and not self._inside["activate"] and self.door_locked:
            self.door_locked = False
            self._set_door_lock(False)
            self.door_removed = True
            self._place(self.door_body_id, FAR_AWAY)  # the door is removed, not pulled (§4)
            self.sim.forward()
        if in_switch and not self._inside["lightswitch"]:
            self.light_on = not self.light_on
            self._set_lights(self.light_on)
        self._inside = {"activate": in_activate, "lightswitch": in_switch}

    def target_z_extent(self, name: str | None = None) -> tuple[float, float]:
        """(bottom, top) of object ``name``'s contact geoms (default: the first) along its own z
        axis, relative to the position the detector reads (its root body), in metres: from
        MuJoCo's bounding boxes of the compiled geoms (the can: -0.040, +0.040; milk: -0.061,
        +0.083), whatever the pose."""
        corners = self._target_corners(name)[:, 2]
        return float(corners.min()), float(corners.max())

    def target_footprint(self, name: str | None = None) -> tuple[float, float]:
        """Lengths (m) of object ``name``'s contact geoms along its own x and y axes (the can:
        0.064, 0.064; cereal: 0.100, 0.030), whatever the pose."""
        corners = self._target_corners(name)
        x, y = corners[:, 0], corners[:, 1]
        return float(x.max() - x.min()), float(y.max() - y.min())

    def target_slice_extents(self, name: str, heights: np.ndarray) -> np.ndarray:
        """Lengths (m) along object ``name``'s own x and y axes of its contact geoms' horizontal
        slices at ``heights`` (its own z, relative to its position): one row per height, zeros
        where nothing is cut. A slice's extreme points lie on the geoms' edges (a mesh's triangle
        edges; a primitive's bounding box's)."""
        out = np.zeros((len(heights), 2))
        for a, b in self._target_edges(name):
            za, zb = a[:, 2], b[:, 2]
            low, high = np.minimum(za, zb), np.maximum(za, zb)
            span = np.where(high - low > 1e-12, zb - za, 1.0)
            for k, z in enumerate(heights):
                cut = (low <= z) & (high >= z)
                if not cut.any():
                    continue
                t = np.clip((z - za[cut]) / span[cut], 0.0, 1.0)
                xy = a[cut, :2] + t[:, None] * (b[cut, :2] - a[cut, :2])
                out[k] = np.maximum(out[k], xy.max(0) - xy.min(0))
        return out

    def _target_edges(self, name: str) -> list[tuple[np.ndarray, np.ndarray]]:
        """Each contact geom's edges as two arrays of end points, in object ``name``'s root body
        frame: a mesh's triangle edges, or every pair of a primitive's bounding-box corners."""
        m, d = self.sim.model._model, self.sim.data
        body = self.target_body_ids[name]
        rot = d.body_xmat[body].reshape(3, 3)
        corners = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], dtype=float)
        out = []
        for g in self.target_geom_id_sets[name]:
            mesh = int(m.geom_dataid[g]) if int(m.geom_type[g]) == MESH_GEOM else -1
            if mesh >= 0:
                start, n = m.mesh_vertadr[mesh], m.mesh_vertnum[mesh]
                local = np.asarray(m.mesh_vert[start : start + n], dtype=float)
                faces = np.asarray(
                    m.mesh_face[m.mesh_faceadr[mesh] : m.mesh_faceadr[mesh] + m.mesh_facenum[mesh]]
                )
                i, j = faces[:, [0, 1, 2]].ravel(), faces[:, [1, 2, 0]].ravel()
            else:
                local = m.geom_aabb[g][:3] + corners * m.geom_aabb[g][3:]
                i, j = np.triu_indices(len(local), 1)
            pts = ((d.geom_xpos[g] + local @ d.geom_xmat[g].reshape(3, 3).T) - d.body_xpos[body]) @ rot
            out.append((pts[i], pts[j]))
        return out

    def _target_corners(self, name: str | None) -> np.ndarray:
        """The corners of object ``name``'s contact geoms' bounding boxes in its root body's frame."""
        m, d = self.sim.model, self.sim.data
        name = name or self.object_types[0]
        body = self.target_body_ids[name]
        rot = d.body_xmat[body].reshape(3, 3)
        corners = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], dtype=float)
        out = []
        for g in self.target_geom_id_sets[name]:
            centre, half = m._model.geom_aabb[g][:3], m._model.geom_aabb[g][3:]
            local = centre + corners * half  # the geom's frame
            world = d.geom_xpos[g] + local @ d.geom_xmat[g].reshape(3, 3).T
            out.append((world - d.body_xpos[body]) @ rot)
        return np.concatenate(out)

    def door_aperture(self) -> float:
        """Relative hinge opening in [0, 1] (1 when the door has been removed)."""
        if self.door_removed:
            return 1.0
        lo, hi = self.door_hinge_range
        q = float(self.sim.data.qpos[self.door_hinge_qpos_addr])
        return (q - lo) / (hi - lo) if hi > lo else 0.0
