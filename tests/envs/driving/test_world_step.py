"""The world's fast step (MetaDrive's simulator alone) moves the car exactly as ``env.step``."""

from __future__ import annotations

import numpy as np


def _drive(world, seed: int, fast: bool) -> list[tuple]:
    world.fast_step = fast
    world.reset(seed)
    out = []
    for t in range(150):  # weave at full throttle, then brake: off the road and into what is there
        a = np.array([0.8 * np.sin(t / 9.0), 1.0 if t < 110 else -1.0])
        world.step(a)
        p = world.true_pose()
        out.append((p.x, p.y, p.heading, p.speed, world.crashed()))
    return out


def test_the_fast_step_moves_the_car_as_metadrives_step(clean_world):
    exact, fast = clean_world.exact_reset, clean_world.fast_step
    clean_world.exact_reset = True  # so that a seeded episode repeats exactly
    try:
        quick, full = _drive(clean_world, 7, True), _drive(clean_world, 7, False)
    finally:
        clean_world.exact_reset, clean_world.fast_step = exact, fast
    assert fast, "the fast step is the default"
    np.testing.assert_array_equal(np.array(quick, dtype=float), np.array(full, dtype=float))
    assert np.ptp([q[0] for q in quick]) > 10.0  # the car did move
