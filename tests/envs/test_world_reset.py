"""A reset that robosuite's placement sampler gives up on draws again, logged (issue 13, item 8)."""

import logging

import numpy as np
import pytest

pytestmark = pytest.mark.integration


def failing_first(monkeypatch, world, failures: int):
    """Make the sampler's next ``failures`` draws raise, as robosuite's does, after drawing."""
    from robosuite.utils.errors import RandomizationError

    sampler = world.env.placement_initializer
    real = sampler.sample
    left = {"n": failures}

    def sample(*args, **kwargs):
        placed = real(*args, **kwargs)  # the draw is made (the generator moves on), then refused
        if left["n"] > 0:
            left["n"] -= 1
            raise RandomizationError("Cannot place all objects ):")
        return placed

    monkeypatch.setattr(sampler, "sample", sample)


def can_position(world) -> np.ndarray:
    return np.array(world.env.sim.data.body_xpos[world.env.obj_body_id["Can"]])


def test_a_failed_placement_is_drawn_again_and_logged(world, monkeypatch, caplog):
    world.reset(7)
    first_draw = can_position(world)
    failing_first(monkeypatch, world, 1)
    with caplog.at_level(logging.WARNING, logger="surmount.envs.pickplace.world"):
        world.reset(7)
    assert "could not place the objects" in caplog.text and "drawing again (2/20)" in caplog.text
    second_draw = can_position(world)
    assert not np.allclose(first_draw, second_draw)  # a new draw, not the refused one
    assert world.steps == 0 and "(at can pick)" in world.detect().literals()
    # still seeded: the same seed and the same refusal give the same scene
    failing_first(monkeypatch, world, 1)
    world.reset(7)
    np.testing.assert_allclose(can_position(world), second_draw)


def test_a_layout_with_no_room_is_one_error_after_the_attempts(world, monkeypatch):
    from surmount.envs.pickplace.world import RESET_ATTEMPTS
    from surmount.errors import ValidationError

    failing_first(monkeypatch, world, RESET_ATTEMPTS)
    with pytest.raises(ValidationError, match=f"could not place the objects in {RESET_ATTEMPTS} draws"):
        world.reset(1)
    monkeypatch.undo()
    world.reset(1)


def test_the_construction_reset_is_seeded_without_a_seed():
    from surmount.envs.pickplace.world import PickPlaceWorld

    w = PickPlaceWorld()
    try:
        assert isinstance(w.construction_seed, int)
        seeded = PickPlaceWorld(seed=w.construction_seed)
        try:  # the recorded seed gives the same first scene
            np.testing.assert_allclose(can_position(seeded), can_position(w))
        finally:
            seeded.close()
    finally:
        w.close()


def test_an_unseeded_world_draws_again_where_robosuite_cannot_place_the_scene(monkeypatch):
    """Seed 318 is one robosuite's placement cannot build (it raises in the constructor); an
    unseeded world that draws it draws another, a world given it raises as before."""
    import numpy as np
    from robosuite.utils.errors import RandomizationError

    from surmount.envs.pickplace.world import PickPlaceWorld

    with pytest.raises(RandomizationError):
        PickPlaceWorld(seed=318)
    draws = iter([318, 7])

    class Drawn:
        def generate_state(self, n):
            return np.array([next(draws)], dtype=np.uint32)

    monkeypatch.setattr(np.random, "SeedSequence", Drawn)
    world = PickPlaceWorld()
    try:
        assert world.construction_seed == 7
    finally:
        world.close()
