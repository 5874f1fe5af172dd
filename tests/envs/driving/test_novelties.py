"""Each driving novelty applies through the simulator, is seeded, and reverts exactly."""

from __future__ import annotations

import pytest

from surmount.envs.driving.novelties import DRIVING_NOVELTIES, NOVELTY_ORDER, make_driving_novelties


def _scene(world) -> tuple:
    p = world.perception
    return (
        tuple(world.wheel_friction),
        tuple(world.wheel_radius),
        tuple(round(w.getFrictionSlip(), 5) for w in world.wheels()),
        tuple(round(w.getWheelRadius(), 5) for w in world.wheels()),
        (p.pose_noise_m, p.heading_noise_rad, p.range_m, p.dropout, p.blinded),
        tuple(world.obstacle_specs),
        world.obstacle_positions.shape,
        (world.brake_force, world.max_steering),
        (
            world.vehicle.config["max_brake_force"],
            world.vehicle.config["max_steering"],
            world.vehicle.max_steering,
        ),
    )


def test_the_family_registers_its_single_novelties():
    assert set(DRIVING_NOVELTIES) == {"Ice", "TireRain", "Obstacle", "Mist", "WeakBrakes", "SteeringInverted"}
    assert {n: c.local for n, c in DRIVING_NOVELTIES.items()} == {
        "Ice": False,
        "TireRain": False,
        "Obstacle": True,
        "Mist": False,
        "WeakBrakes": False,
        "SteeringInverted": False,
    }
    assert all(c.family == "Driving" for c in DRIVING_NOVELTIES.values())


@pytest.mark.parametrize("spec", [*NOVELTY_ORDER, "Mist", "WeakBrakes", "SteeringInverted"])
def test_novelty_applies_and_reverts(clean_world, spec):
    world = clean_world
    world.reset(0)
    before = _scene(world)
    novelties = make_driving_novelties(spec, seed=3)
    for n in novelties:
        n.apply(world)
    world.reset(1)
    changed = _scene(world)
    assert changed != before
    for n in reversed(novelties):
        n.revert(world)
    world.reset(0)
    assert _scene(world) == before


def test_ice_acts_on_every_wheel_through_bullet(clean_world):
    world = clean_world
    (ice,) = make_driving_novelties("Ice", seed=0)
    ice.apply(world)
    world.reset(2)  # a reset keeps the novelty's friction
    slips = [w.getFrictionSlip() for w in world.wheels()]
    assert len(slips) == 4 and all(abs(s - 0.9 * ice.factor) < 1e-5 for s in slips)
    assert 0.2 <= ice.factor <= 0.3
    ice.revert(world)


def test_draws_are_seeded(clean_world):
    world = clean_world
    a, b = make_driving_novelties("Ice", seed=5)[0], make_driving_novelties("Ice", seed=5)[0]
    a.apply(world)
    a.revert(world)
    b.apply(world)
    b.revert(world)
    assert a.factor == b.factor


def test_obstacle_tasks_pass_the_obstacle(clean_world):
    world = clean_world
    (obstacle,) = make_driving_novelties("Obstacle", seed=0)
    obstacle.apply(world)
    for seed in range(5):
        world.reset(seed)
        assert obstacle.spec.edge in world.route_edges(world.start, world.start_dir, world.goal)
    obstacle.revert(world)
