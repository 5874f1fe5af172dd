"""The driving detector d: car state -> ``at``, ``dir``, ``canturn`` and lane-keeping rows (§7.2).

Declared once as a :class:`~surmount.detection.PredicateTable`. Distance-form rows keep their
values below :data:`~surmount.detection.MAX_DISTANCE` by their units: ``at(l)`` is the distance to
the location's centre in zone radii (holds below 1), ``dir(d)`` the heading difference in radians
(below 0.35, i.e. 20°), ``in_lane`` the lateral offset from the followed lane in metres (below 1),
``aligned`` the heading error in radians (below 0.26), ``moving`` the speed in m/s (above 0.5),
``blocked`` the distance to the nearest obstacle ahead in units of 5 m (below 3, i.e. 15 m), which
the mist's sensor masks. Readings come from the *perceived* pose, so rain noise reaches them.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np

from surmount.detection import PredicateRow, PredicateTable, TableDetector
from surmount.envs.driving import roadgraph as rg

DIR_TOLERANCE_RAD = 0.35
CANTURN_PAST_ENTRY_M = 5.0
"""The car can still choose its way until this far into a junction."""
BLOCKED_UNIT_M = 5.0


def predicate_table(graph: rg.RoadGraph) -> PredicateTable:
    """The rows of a map's detector, in vector order."""
    rows = [
        PredicateRow("at", (x.name,), threshold=1.0, below=True, has_distance=True) for x in graph.locations
    ]
    rows += [
        PredicateRow("dir", (d,), threshold=DIR_TOLERANCE_RAD, below=True, has_distance=True)
        for d in rg.DIRECTIONS
    ]
    rows += [
        PredicateRow("canturn"),
        PredicateRow("in_lane", threshold=1.0, below=True, has_distance=True, goal=False),
        PredicateRow("aligned", threshold=0.26, below=True, has_distance=True, goal=False),
        PredicateRow("moving", threshold=0.5, below=False, has_distance=True, goal=False),
        PredicateRow(
            "blocked",
            threshold=3.0,
            below=True,
            has_distance=True,
            maskable=True,
            masked_truth=False,
            goal=False,
        ),
    ]
    return PredicateTable(rows)


def wrap(angle: float) -> float:
    """An angle in (-π, π]."""
    return (angle + math.pi) % (2 * math.pi) - math.pi


class DrivingDetector(TableDetector):
    """Computes the table's rows from a :class:`~surmount.envs.driving.world.DrivingWorld`."""

    def __init__(self, world):
        self.world = world
        self.table = predicate_table(world.graph)
        super().__init__(world.task)
        g = world.graph
        self._names = [x.name for x in g.locations]
        self._centres = np.array([x.centre for x in g.locations], dtype=float)
        self._radii = np.array([x.radius_m for x in g.locations], dtype=float)
        self._junction = np.array([x.kind != "i" for x in g.locations])
        self._at_keys = [f"at({n})" for n in self._names]
        self._dir_keys = [(f"dir({d})", rg.heading_of(d)) for d in rg.DIRECTIONS]

    def cache_key(self) -> object:
        return (self.world._episode, self.world.steps)

    def blinded(self) -> bool:
        return bool(self.world.perception.blinded)

    def compute(self) -> Mapping[str, tuple[bool, float]]:
        w = self.world
        p = w.pose()
        dist = np.hypot(self._centres[:, 0] - p.x, self._centres[:, 1] - p.y) / self._radii
        out: dict[str, tuple[bool, float]] = {
            k: (r < 1.0, r) for k, r in zip(self._at_keys, dist.tolist(), strict=True)
        }
        for key, h in self._dir_keys:
            err = abs(wrap(p.heading - h))
            out[key] = (err < DIR_TOLERANCE_RAD, err)
        can = self._can_turn(p, dist)
        out["canturn"] = (can, float(can))
        offset, heading_err = lane_errors(w, p)
        out["in_lane"] = (abs(offset) < 1.0, abs(offset))
        out["aligned"] = (abs(heading_err) < 0.26, abs(heading_err))
        out["moving"] = (p.speed > 0.5, p.speed)
        ahead, _ = w.obstacle_ahead()
        units = ahead / BLOCKED_UNIT_M
        out["blocked"] = (units < 3.0, min(units, 10.0))
        return out

    def _can_turn(self, p, dist: np.ndarray) -> bool:
        """At a junction, still on its approach (or at most a few metres into it)."""
        for i in np.flatnonzero((dist < 1.0) & self._junction):
            name = self._names[i]
            d = rg.direction_of(p.heading)
            road = self.world.graph.approaches.get((name, d))
            if road is None:
                continue
            lane = self.world.roads[road][0]
            s, t = lane.local_coordinates(np.array([p.x, p.y]))
            if s <= lane.length + CANTURN_PAST_ENTRY_M and abs(t) < 4 * lane.width_at(0.0):
                return True
        return False


def lane_errors(world, pose) -> tuple[float, float]:
    """Lateral offset (m, left positive) and heading error (rad) from the followed path, or
    from MetaDrive's current lane when no executor has set one."""
    ref = world.reference
    if ref is not None:
        i, _ = world.projection()
        h = ref.headings[i]
        dx, dy = pose.x - ref.points[i, 0], pose.y - ref.points[i, 1]
        return float(-math.sin(h) * dx + math.cos(h) * dy), wrap(pose.heading - h)
    lane = world.vehicle.lane
    s, t = lane.local_coordinates(np.array([pose.x, pose.y]))
    return float(t), wrap(pose.heading - lane.heading_theta_at(float(s)))


LOOKAHEAD_M = (5.0, 10.0, 20.0)
OBSERVATION_DIM = 14


def path_features(world) -> np.ndarray:
    """The observation of §12 Q9: lateral offset, heading error (sin, cos), speed, target speed,
    three look-ahead points of the followed path in the car's frame, the distance left on it, and
    the nearest obstacle ahead (distance, lateral offset) as the sensor sees it."""
    p = world.pose()
    offset, err = lane_errors(world, p)
    ref = world.reference
    ahead = np.zeros(6)
    left = 0.0
    if ref is not None:
        i, _ = world.projection()
        c, s = math.cos(p.heading), math.sin(p.heading)
        for k, d in enumerate(LOOKAHEAD_M):
            j = min(int(np.searchsorted(ref.s, ref.s[i] + d)), len(ref.s) - 1)
            dx, dy = ref.points[j, 0] - p.x, ref.points[j, 1] - p.y
            ahead[2 * k : 2 * k + 2] = (c * dx + s * dy) / 20.0, (-s * dx + c * dy) / 20.0
        left = min((ref.length - ref.s[i]) / 100.0, 5.0)
    dist, lat = world.obstacle_ahead()
    obs = [offset, math.sin(err), math.cos(err), p.speed / 10.0, world.target_speed / 10.0, *ahead, left]
    obs += [min(dist, 50.0) / 50.0, lat / 5.0 if math.isfinite(dist) else 0.0]
    return np.asarray(obs, dtype=np.float32)
