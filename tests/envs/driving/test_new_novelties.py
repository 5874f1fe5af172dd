"""WeakBrakes and SteeringInverted (issue 33): they act through MetaDrive's vehicle, are seeded,
survive resets, revert exactly, and change what they claim to."""

from __future__ import annotations

import numpy as np
import pytest

from surmount.envs.driving.executors import oracle_library, scripted_library
from surmount.envs.driving.novelties import make_driving_novelties
from surmount.envs.driving.runs import run_episodes


def _speed_after_braking(world, seed: int = 2000) -> tuple[float, float]:
    """(speed at ~12 m/s, speed 1 s of full brake later), straight ahead from ``seed``'s start."""
    world.reset(seed)
    for _ in range(200):
        if world.true_pose().speed >= 12.0:
            break
        world.step(np.array([0.0, 1.0]))
    before = world.true_pose().speed
    for _ in range(10):
        world.step(np.array([0.0, -1.0]))
    return before, world.true_pose().speed


def _heading_change(world, steer: float, seed: int = 2000) -> float:
    world.reset(seed)
    start = world.true_pose().heading
    for _ in range(15):
        world.step(np.array([steer, 0.5]))
    turned = world.true_pose().heading - start
    return (turned + np.pi) % (2 * np.pi) - np.pi


def test_weak_brakes_is_seeded_and_survives_a_reset(clean_world):
    world = clean_world
    a, b = make_driving_novelties("WeakBrakes", seed=5)[0], make_driving_novelties("WeakBrakes", seed=5)[0]
    nominal = world.brake_force
    a.apply(world)
    world.reset(1)
    assert world.vehicle.config["max_brake_force"] == pytest.approx(nominal * a.factor)
    assert 0.28 <= a.factor <= 0.32
    a.revert(world)
    assert world.vehicle.config["max_brake_force"] == nominal
    b.apply(world)
    b.revert(world)
    assert a.factor == b.factor


def test_weak_brakes_brake_less(clean_world):
    world = clean_world
    v0, v1 = _speed_after_braking(world)
    (novelty,) = make_driving_novelties("WeakBrakes", seed=0)
    novelty.apply(world)
    try:
        w0, w1 = _speed_after_braking(world)
    finally:
        novelty.revert(world)
    full, weak = v0 - v1, w0 - w1
    # Bullet's brake is friction-limited at full force: 30 % of it still gives ~45 % of the
    # deceleration (11 m/s^2 against 5 m/s^2)
    assert v0 == pytest.approx(w0, abs=0.3) and weak < 0.6 * full, (full, weak)
    assert _speed_after_braking(world) == pytest.approx((v0, v1), abs=1e-3)  # reverted


def test_steering_inverted_turns_the_other_way(clean_world):
    world = clean_world
    left = _heading_change(world, 0.5)
    (novelty,) = make_driving_novelties("SteeringInverted", seed=0)
    novelty.apply(world)
    try:
        world.reset(3)  # the reset writes the vehicle's steering again: still inverted
        assert world.vehicle.max_steering < 0
        inverted = _heading_change(world, 0.5)
    finally:
        novelty.revert(world)
    assert abs(left) > 0.05 and inverted == pytest.approx(-left, rel=0.1), (left, inverted)
    assert world.vehicle.max_steering > 0


@pytest.mark.slow
def test_steering_inverted_breaks_the_agent_and_its_oracle_drives(clean_world):
    world = clean_world
    (novelty,) = make_driving_novelties("SteeringInverted", seed=0)
    novelty.apply(world)
    try:
        broken = run_episodes(world, scripted_library(), 1, seed=2001).episodes[0]
        assert broken.impasses and not broken.success
        assert run_episodes(world, oracle_library("SteeringInverted"), 1, seed=2001).episodes[0].success
    finally:
        novelty.revert(world)
