"""The MetaDrive side of the driving world: the environment, its road graph, and plain values.

Split from :mod:`.world` to keep it readable: how the simulator is configured (state-only, no
traffic, no termination), how the road graph is read from its map, and the small values the world
hands to controllers (:class:`Pose`, :class:`Path`) and novelties change (:class:`Perception`,
:class:`ObstacleSpec`).
"""

from __future__ import annotations

import ctypes.util
import os
import sys
from dataclasses import dataclass

import numpy as np

from surmount.envs.driving import roadgraph as rg
from surmount.envs.driving.assets import require_assets
from surmount.envs.driving.config import DrivingConfig

DRIVING_LANE = -1
"""Scripted executors keep to the outer (right-hand) lane; obstacles are put in it."""


@dataclass(frozen=True)
class Pose:
    """What a controller reads of the car: position (m), heading (rad), speed (m/s)."""

    x: float
    y: float
    heading: float
    speed: float

    @property
    def xy(self) -> np.ndarray:
        return np.array([self.x, self.y])


@dataclass(frozen=True)
class ObstacleSpec:
    """A static vehicle in lane ``lane`` of an edge's road ``road_index``, ``s_fraction`` along it."""

    edge: tuple[str, str, str]
    """(from, to, leaving direction) of the road-graph edge."""
    road_index: int = -1
    s_fraction: float = 0.5
    lane: int = DRIVING_LANE


@dataclass
class Perception:
    """Sensor settings that novelties change (rain noise, mist range and dropout)."""

    pose_noise_m: float = 0.0
    heading_noise_rad: float = 0.0
    range_m: float = 50.0
    dropout: float = 0.0
    blinded: bool = False
    """Mist: the obstacle rows of the detector read "nothing there"."""


@dataclass
class Path:
    """A polyline (1 m spacing) along the lane an operator follows, with arc length."""

    points: np.ndarray
    s: np.ndarray
    headings: np.ndarray

    def project(self, xy: np.ndarray) -> tuple[int, float]:
        """Index of the nearest point and the distance to it."""
        d = np.hypot(self.points[:, 0] - xy[0], self.points[:, 1] - xy[1])
        i = int(np.argmin(d))
        return i, float(d[i])

    @property
    def length(self) -> float:
        return float(self.s[-1])


def choose_opengl_platform() -> None:
    """Choose PyOpenGL's platform before MetaDrive imports PyOpenGL (for a CUDA interplay this
    domain never uses). PyOpenGL fixes its platform at its first import, GLX by default, and
    MuJoCo's offscreen rendering (a Pick&Place ``rgb_array`` or ``surmount render`` later in the
    process) then fails: it needs the platform of ``MUJOCO_GL``, osmesa unless set (the Pick&Place
    world's default). Nothing is changed when PyOpenGL is imported already, a platform is set, or
    that platform's library is not installed. ``MUJOCO_GL`` is set to the same platform where it
    was unset: robosuite would otherwise set it to egl at its import, and a child process that
    inherits the two variables disagreeing cannot import MuJoCo."""
    if "OpenGL" in sys.modules or os.environ.get("PYOPENGL_PLATFORM"):
        return
    platform = os.environ.get("MUJOCO_GL", "osmesa").strip().lower()
    library = {"osmesa": "OSMesa", "egl": "EGL"}.get(platform)
    if library is not None and ctypes.util.find_library(library):
        os.environ["PYOPENGL_PLATFORM"] = platform
        os.environ.setdefault("MUJOCO_GL", platform)


def make_metadrive_env(config: DrivingConfig):
    """The raw MetaDriveEnv of ``config`` (state-only, no traffic, no termination)."""
    require_assets()
    choose_opengl_platform()
    from metadrive.envs.metadrive_env import MetaDriveEnv  # lazy: metadrive

    return MetaDriveEnv(
        dict(
            use_render=False,
            traffic_density=0.0,
            num_scenarios=1,
            start_seed=config.map_seed,
            log_level=50,
            out_of_road_done=False,
            crash_vehicle_done=False,
            crash_object_done=False,
            horizon=None,
            decision_repeat=config.decision_repeat,
            map_config=dict(
                type="block_sequence",
                config=config.map,
                lane_num=config.lane_num,
                lane_width=config.lane_width_m,
            ),
            vehicle_config=dict(
                lidar=dict(num_lasers=0, distance=50),
                show_navi_mark=False,
            ),
        )
    )


def is_internal(lane) -> bool:
    """Whether a MetaDrive lane lies inside a junction."""
    return str(lane.metadrive_type) == "LANE_SURFACE_UNSTRUCTURE"


def road_graph_of(env, config: DrivingConfig) -> rg.RoadGraph:
    """The road graph of the MetaDrive map, from its road network and its straight blocks."""
    m = env.engine.current_map
    straight = []
    for block in m.blocks:
        if block.ID != "S":
            continue
        keys = [(f, t) for f, tos in block.block_network.graph.items() for t in tos]
        fwd = [k for k in keys if not k[0].startswith("-")]
        back = [k for k in keys if k[0].startswith("-")]
        straight.append((fwd[0], back[0]))
    return rg.extract(
        m.road_network.graph, is_internal, straight, config.junction_radius_m, config.straight_radius_m
    )
