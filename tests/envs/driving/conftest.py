"""One MetaDrive world per test session: MetaDrive runs a single engine per process."""

from __future__ import annotations

import pytest

pytest.importorskip("metadrive", reason="the driving family needs the 'driving' extra (MetaDrive)")


@pytest.fixture(scope="session")
def world():
    from surmount.envs.driving.assets import assets_present
    from surmount.envs.driving.world import DrivingWorld

    if not assets_present():
        pytest.fail("MetaDrive's asset stub is missing: run `python -m surmount.envs.driving.assets`")
    w = DrivingWorld(seed=0)
    yield w
    w.close()


@pytest.fixture
def clean_world(world):
    """The session world with no novelty left behind and no fixed task."""
    saved = (list(world.wheel_friction), list(world.wheel_radius), list(world.obstacle_specs))
    vehicle = (world.brake_force, world.max_steering)
    perception = (
        world.perception.pose_noise_m,
        world.perception.heading_noise_rad,
        world.perception.range_m,
        world.perception.dropout,
        world.perception.blinded,
    )
    yield world
    world.wheel_friction, world.wheel_radius = saved[0], saved[1]
    world.obstacle_specs[:] = saved[2]
    world.brake_force, world.max_steering = vehicle
    p = world.perception
    p.pose_noise_m, p.heading_noise_rad, p.range_m, p.dropout, p.blinded = perception
    world.apply_wheels()
    world.respawn_obstacles()
