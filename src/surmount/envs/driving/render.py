"""A top-down map of a driving world, drawn with matplotlib from the road network.

MetaDrive's own renderers need its downloadable assets; this needs only the lanes' geometry. It
shows the roads (junction interiors lighter), the road-graph locations by name (``j1 X``: a
four-way junction, ``s4``: a straight-through location) with the zone in which the car is ``at``
one, the episode's route from its start to its goal, the path the current executor follows, the
parked cars of an obstacle novelty and the car, with a legend. Cars are a few pixels wide at the
scale of a town, so each is drawn as a marker of a fixed size over its true outline.
"""

from __future__ import annotations

import contextlib
import math
from typing import Any

import numpy as np

from surmount.envs.driving.roadgraph import DIRECTIONS
from surmount.envs.driving.sim import is_internal
from surmount.errors import ValidationError

ROAD, JUNCTION = "#9a9a9a", "#c8c8c8"
ROUTE, PATH, CAR, OBSTACLE = "#1f77b4", "#ff7f0e", "#111111", "#d62728"
START, GOAL, ZONE = "#2ca02c", "#e6a700", "#7f7f7f"
KIND_TEXT = {"x": "X", "t": "T", "i": ""}
DIRECTION_TEXT = dict(zip(DIRECTIONS, ("east", "north", "west", "south"), strict=True))


def _lane_polygon(lane, step_m: float = 2.0) -> np.ndarray:
    n = max(2, int(math.ceil(lane.length / step_m)) + 1)
    s = np.linspace(0.0, lane.length, n)
    half = lane.width_at(0.0) / 2
    left = [lane.position(float(x), half) for x in s]
    right = [lane.position(float(x), -half) for x in s[::-1]]
    return np.asarray(left + right)


def _box(x: float, y: float, heading: float, length: float = 4.5, width: float = 1.85) -> np.ndarray:
    c, s = math.cos(heading), math.sin(heading)
    corners = np.array([[1, 1], [1, -1], [-1, -1], [-1, 1]]) * [length / 2, width / 2]
    return corners @ np.array([[c, s], [-s, c]]) + [x, y]


def _arrow(heading: float) -> Any:
    """A marker shaped as an arrow head pointing along ``heading`` (matplotlib's vertices form;
    its stubs declare integer vertices only)."""
    c, s = math.cos(heading), math.sin(heading)
    verts = [(1.0, 0.0), (-0.8, 0.7), (-0.4, 0.0), (-0.8, -0.7), (1.0, 0.0)]
    return [(x * c - y * s, x * s + y * c) for x, y in verts]


def route_roads(world) -> tuple:
    """The roads of the episode's route, start to goal: the road graph's shortest operator
    sequence (the planner's plan has as many steps), with the junction interiors it crosses."""
    g = world.graph
    ops = g.route(world.start, world.start_dir, world.goal) or []
    roads: list = []
    turned_at = None
    for op in ops:
        if op[0] == "goforward":
            src, dst, leave = op[1], op[2], op[3]
            if g.location(src).kind != "i" and turned_at != src:
                with contextlib.suppress(ValidationError):  # straight through the junction
                    roads.append(g.turn(src, leave, leave).road)
            roads.extend(g.edge(src, dst, leave).roads)
            turned_at = None
        else:
            loc, d_in, d_out = op[1], op[2], op[3]
            roads.append(g.turn(loc, d_in, d_out).road)
            turned_at = loc
    return tuple(roads)


def top_down(world, title: str | None = None, size_px: tuple[int, int] = (640, 480)) -> np.ndarray:
    """An RGB image (height, width, 3) of ``world`` seen from above, ``size_px`` = (width, height)."""
    import matplotlib  # lazy: matplotlib

    matplotlib.use("Agg")
    from matplotlib import pyplot as plt  # lazy: matplotlib

    width, height = int(size_px[0]), int(size_px[1])
    font = float(np.clip(min(width, height * 4 / 3) / 640 * 9, 4, 18))
    fig = plt.figure(figsize=(width / 100, height / 100), dpi=100)
    try:
        handles = _legend_handles(world, font)
        ncol = max(1, min(len(handles), int(width / (font * 11))))
        rows = math.ceil(len(handles) / ncol)
        title_h, legend_h = 2.2 * font * 1.39 / height, (rows * 1.5 + 0.8) * font * 1.39 / height
        ax = fig.add_axes((0.02, legend_h, 0.96, max(0.05, 1 - legend_h - title_h)))
        _draw_map(ax, world, font)
        fig.text(0.5, 1 - title_h / 2, title or _title(world), ha="center", va="center", fontsize=font * 1.2)
        fig.legend(
            handles=handles,
            loc="lower center",
            ncol=ncol,
            fontsize=font,
            frameon=False,
            handlelength=1.6,
            columnspacing=1.2,
            borderaxespad=0.3,
        )
        fig.canvas.draw()
        img = np.asarray(fig.canvas.buffer_rgba())[..., :3].copy()  # type: ignore[attr-defined]
    finally:
        plt.close(fig)
    return img


def _title(world) -> str:
    return (
        f"start {world.start} facing {DIRECTION_TEXT.get(world.start_dir, world.start_dir)}, "
        f"goal {world.goal}"
    )


def _draw_map(ax, world, font: float) -> None:
    from matplotlib.patches import Circle, Polygon  # lazy: matplotlib

    corners = []
    for lanes in world.roads.values():
        for lane in lanes:
            poly = _lane_polygon(lane)
            corners.append(poly)
            colour = JUNCTION if is_internal(lane) else ROAD
            ax.add_patch(Polygon(poly, closed=True, facecolor=colour, edgecolor="none", zorder=1))
    for loc in world.graph.locations:
        ax.add_patch(
            Circle(loc.centre, loc.radius_m, fill=False, edgecolor=ZONE, linestyle=":", lw=0.8, zorder=2)
        )
    roads = route_roads(world)
    if roads:
        pts = world.path(roads).points
        ax.plot(pts[:, 0], pts[:, 1], color=ROUTE, lw=max(1.5, font / 3), zorder=3)
    if world.reference is not None:
        pts = world.reference.points
        ax.plot(pts[:, 0], pts[:, 1], color=PATH, lw=max(1.0, font / 5), ls="--", zorder=4)
    start, goal = world.graph.location(world.start), world.graph.location(world.goal)
    ax.plot(*start.centre, "o", ms=font * 1.6, mfc="none", mec=START, mew=2, zorder=5)
    ax.plot(*goal.centre, "*", ms=font * 2.2, color=GOAL, mec="#7a5a00", zorder=5)
    for loc in world.graph.locations:
        x, y, ha, va = _label_place(world.graph, loc)
        ax.text(
            x,
            y,
            f"{loc.name} {KIND_TEXT[loc.kind]}".strip(),
            ha=ha,
            va=va,
            fontsize=font,
            fontweight="bold",
            zorder=7,
            bbox=dict(boxstyle="round,pad=0.15", facecolor="white", edgecolor="none", alpha=0.8),
        )
    for (ox, oy), h in zip(world.obstacle_positions, world.obstacle_headings, strict=True):
        ax.add_patch(Polygon(_box(ox, oy, h), closed=True, facecolor=OBSTACLE, zorder=6))
        ax.plot(ox, oy, "s", ms=font * 1.1, color=OBSTACLE, mec="white", zorder=6)
    p = world.true_pose()
    ax.add_patch(Polygon(_box(p.x, p.y, p.heading), closed=True, facecolor=CAR, zorder=8))
    ax.plot(p.x, p.y, marker=_arrow(p.heading), ms=font * 1.8, color=CAR, mec="white", zorder=8)
    xy = np.concatenate(corners) if corners else np.zeros((1, 2))
    _fit(ax, xy.min(axis=0), xy.max(axis=0) + [0.0, 2 * font])  # room for the top labels
    ax.set_axis_off()


def _label_place(graph, loc) -> tuple[float, float, str, str]:
    """Where a location's name goes, clear of its roads: a junction's at the upper left of its
    zone (roads leave a junction along the axes), a straight-through location's beside its road."""
    (x, y), r = loc.centre, loc.radius_m
    if loc.kind != "i":
        return x - 0.72 * r, y + 0.72 * r, "right", "bottom"
    if any(d in ("n", "s") for name, d in graph.straight_roads if name == loc.name):
        return x + 1.2 * r, y, "left", "center"
    return x, y + 1.2 * r, "center", "bottom"


def _fit(ax, low: np.ndarray, high: np.ndarray, pad: float = 0.04) -> None:
    """Limits that show ``low``..``high`` (padded) at one scale on both axes, centred in the axes."""
    box = ax.get_window_extent()
    aspect = box.height / max(box.width, 1.0)
    centre, span = (low + high) / 2, (high - low) * (1 + 2 * pad)
    w = max(span[0], span[1] / aspect, 1.0)
    h = w * aspect
    ax.set_xlim(centre[0] - w / 2, centre[0] + w / 2)
    ax.set_ylim(centre[1] - h / 2, centre[1] + h / 2)
    ax.set_aspect("equal", adjustable="box")


def _legend_handles(world, font: float) -> list:
    from matplotlib.lines import Line2D  # lazy: matplotlib

    ms = font * 1.1
    handles = [
        Line2D([], [], color=ROUTE, lw=2.5, label="route"),
        Line2D([], [], marker=_arrow(0.0), ls="none", ms=ms * 1.4, color=CAR, label="car"),
        Line2D([], [], marker="o", ls="none", ms=ms, mfc="none", mec=START, mew=2, label="start"),
        Line2D([], [], marker="*", ls="none", ms=ms * 1.5, color=GOAL, label="goal"),
        Line2D([], [], marker="o", ls="none", ms=ms, mfc="none", mec=ZONE, label="location zone"),
    ]
    if world.reference is not None:
        handles.insert(1, Line2D([], [], color=PATH, lw=1.5, ls="--", label="executor's path"))
    if len(world.obstacle_positions):
        handles.append(Line2D([], [], marker="s", ls="none", ms=ms, color=OBSTACLE, label="parked car"))
    return handles
