"""A top-down picture of a driving world, drawn with matplotlib from the road network.

MetaDrive's own renderers need its downloadable assets; this needs only the lanes' geometry. It
shows the roads (junction interiors lighter), the road-graph locations with their names and
zones, the path the current executor follows, obstacles, and the car.
"""

from __future__ import annotations

import math

import numpy as np

from surmount.envs.driving.sim import is_internal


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


def top_down(world, title: str | None = None, size_px: int = 900) -> np.ndarray:
    """An RGB image (H, W, 3) of ``world`` seen from above."""
    import matplotlib  # lazy: matplotlib

    matplotlib.use("Agg")
    from matplotlib import pyplot as plt  # lazy: matplotlib
    from matplotlib.patches import Circle, Polygon  # lazy: matplotlib

    fig, ax = plt.subplots(figsize=(size_px / 100, size_px / 100), dpi=100)
    for lanes in world.roads.values():
        for lane in lanes:
            colour = "#c9c9c9" if is_internal(lane) else "#8a8a8a"
            ax.add_patch(Polygon(_lane_polygon(lane), closed=True, facecolor=colour, edgecolor="none"))
    for loc in world.graph.locations:
        colour = {"x": "#1f77b4", "t": "#2ca02c", "i": "#9467bd"}[loc.kind]
        ax.add_patch(Circle(loc.centre, loc.radius_m, fill=False, edgecolor=colour, linestyle="--", lw=1))
        ax.text(  # type: ignore[call-arg]
            *loc.centre, f"{loc.name}\n{loc.kind.upper()}", ha="center", va="center", fontsize=8, color=colour
        )
    if world.reference is not None:
        pts = world.reference.points
        ax.plot(pts[:, 0], pts[:, 1], color="#ff7f0e", lw=1.5)
    for (ox, oy), h in zip(world.obstacle_positions, world.obstacle_headings, strict=True):
        ax.add_patch(Polygon(_box(ox, oy, h), closed=True, facecolor="#d62728"))
    p = world.true_pose()
    ax.add_patch(Polygon(_box(p.x, p.y, p.heading), closed=True, facecolor="#111111"))
    goal = world.graph.location(world.goal)
    ax.add_patch(Circle(goal.centre, 3.0, facecolor="#ffbf00", edgecolor="none", alpha=0.8))
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.set_axis_off()
    ax.set_title(title or f"{world.start} ({world.start_dir}) -> {world.goal}", fontsize=10)
    fig.tight_layout()
    fig.canvas.draw()
    img = np.asarray(fig.canvas.buffer_rgba())[..., :3].copy()  # type: ignore[attr-defined]
    plt.close(fig)
    return img
