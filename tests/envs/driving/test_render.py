"""The top-down map of a driving world: the size asked for (``surmount render --size`` was
ignored, always 900×900), the route from start to goal, the car and a parked car drawn."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from surmount.envs.driving.config import DrivingConfig
from surmount.envs.driving.novelties import make_driving_novelties
from surmount.envs.driving.render import CAR, OBSTACLE, ROUTE, route_roads, top_down
from surmount.errors import ValidationError


def _has_colour(image: np.ndarray, hex_colour: str, tolerance: int = 12) -> int:
    rgb = np.array([int(hex_colour[i : i + 2], 16) for i in (1, 3, 5)])
    return int((np.abs(image.astype(int) - rgb).max(axis=-1) <= tolerance).sum())


@pytest.mark.parametrize("size", [(640, 480), (320, 200), (900, 900)])
def test_the_map_has_the_size_asked_for(clean_world, size):
    clean_world.reset(seed=0)
    image = top_down(clean_world, size_px=size)
    assert image.shape == (size[1], size[0], 3) and image.dtype == np.uint8


def test_render_takes_the_configs_image_size(clean_world):
    clean_world.reset(seed=0)
    assert clean_world.render().shape == (*DrivingConfig().image_size[::-1], 3)
    saved = clean_world.config
    clean_world.config = dataclasses.replace(saved, image_size=(300, 120))
    try:
        assert clean_world.render().shape == (120, 300, 3)
    finally:
        clean_world.config = saved
    with pytest.raises(ValidationError, match="image_size takes a width and a height of at least 1"):
        DrivingConfig(image_size=(0, 5))


def test_the_route_runs_from_the_start_to_the_goal(clean_world):
    w = clean_world
    w.fix_task("s4", "e", "s3")
    try:
        w.reset(seed=0)
        points = w.path(route_roads(w)).points
    finally:
        w.fix_task()

    def nearest_m(name):
        return float(np.hypot(*(points - w.graph.location(name).centre).T).min())

    assert nearest_m("s4") < 8 and nearest_m("j3") < 8 and nearest_m("s3") < 8  # its driving lane
    assert points[-1][0] - points[0][0] > 50  # eastward


def test_the_route_the_car_and_a_parked_car_are_drawn(clean_world):
    w = clean_world
    novelties = make_driving_novelties("Obstacle", seed=0)
    for n in novelties:
        n.apply(w)
    try:
        w.reset(seed=0)
        image = top_down(w, size_px=(640, 480))
    finally:
        for n in reversed(novelties):
            n.revert(w)
    assert _has_colour(image, ROUTE) > 200  # a line along the route, and its legend entry
    assert _has_colour(image, CAR) > 20 and _has_colour(image, OBSTACLE) > 20
