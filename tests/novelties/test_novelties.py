import numpy as np
import pytest

from surmount.envs.pickplace.novelties import LayoutNovelty
from surmount.errors import UnknownNameError, ValidationError
from surmount.novelties import (
    NOVELTIES,
    apply_novelties,
    family_novelties,
    make_novelties,
    parse_novelty_spec,
    register_novelty,
    revert_novelties,
)

FIVE = ["Hole", "Elevated", "Obstacle", "Door", "Lightoff"]


def test_registry_lists_the_five():
    assert NOVELTIES.names("PickPlaceCan")[:5] == FIVE
    assert all(NOVELTIES.description(n, "PickPlaceCan") for n in FIVE)


def test_spec_parsing():
    assert [c.name for c in parse_novelty_spec("Obstacle+Lightoff", family="PickPlaceCan")] == [
        "Obstacle",
        "Lightoff",
    ]
    assert [c.name for c in parse_novelty_spec("obstacle+lightoff", family="PickPlaceCan")] == [
        "Obstacle",
        "Lightoff",
    ]
    with pytest.raises(UnknownNameError, match="did you mean 'Door'"):
        parse_novelty_spec("Dor", family="PickPlaceCan")
    with pytest.raises(ValidationError, match="twice"):
        parse_novelty_spec("Hole+Hole", family="PickPlaceCan")
    with pytest.raises(ValidationError, match="names joined with"):
        parse_novelty_spec("Hole+", family="PickPlaceCan")


def test_seeding_same_seed_same_scene():
    from surmount.envs.pickplace.geometry import SceneLayout

    a = [n.change(SceneLayout()) for n in make_novelties("Obstacle+Door+Hole", seed=7, family="PickPlaceCan")]
    b = [n.change(SceneLayout()) for n in make_novelties("Obstacle+Door+Hole", seed=7, family="PickPlaceCan")]
    c = [n.change(SceneLayout()) for n in make_novelties("Obstacle+Door+Hole", seed=8, family="PickPlaceCan")]
    assert a == b and a != c


def test_user_novelty_registers_without_editing_surmount():
    @register_novelty("TestNarrow", "the drop bin moved 10 cm toward the robot")
    class Narrow(LayoutNovelty):
        def change(self, layout):
            x, y, z = layout.bin2_pos
            return layout.replace(bin2_pos=(x - 0.10, y, z))

    try:
        assert parse_novelty_spec("Obstacle+TestNarrow", family="PickPlaceCan")[1] is Narrow
        assert "TestNarrow" in NOVELTIES
    finally:
        NOVELTIES.unregister("TestNarrow", "PickPlaceCan")


MODEL_FIELDS = (
    "body_pos",
    "body_quat",
    "jnt_range",
    "light_diffuse",
    "light_ambient",
    "geom_pos",
    "geom_size",
)


def snapshot(world):
    m = world.env.sim.model
    return {k: np.array(getattr(m, k)).copy() for k in MODEL_FIELDS}


@pytest.mark.integration
@pytest.mark.parametrize("spec", [*FIVE, "Obstacle+Lightoff", "Door+Elevated+Hole"])
def test_apply_then_revert_restores_the_model(clean_world, spec):
    before = snapshot(clean_world)
    layout = clean_world.env.layout
    applied = apply_novelties(clean_world, spec, seed=3)
    clean_world.reset(seed=1)
    for _ in range(3):
        clean_world.step(np.zeros(4))
    assert clean_world.env.layout != layout
    revert_novelties(clean_world, applied)
    after = snapshot(clean_world)
    assert clean_world.env.layout == layout
    for k in MODEL_FIELDS:
        np.testing.assert_array_equal(before[k], after[k], err_msg=k)


@pytest.mark.integration
def test_composition_changes_both(clean_world):
    apply_novelties(clean_world, "Obstacle+Lightoff", seed=0)
    lay = clean_world.env.layout
    assert not lay.light_on and abs(lay.cylinder_pos[0] - 0.03) < 0.002


def test_registry_is_keyed_by_family():
    assert family_novelties("PickPlaceCan") == [*FIVE, "RotatedFrame", "WeakController", "GripperInverted"]
    assert all(NOVELTIES.get(n, "PickPlaceCan").family == "PickPlaceCan" for n in FIVE)
    with pytest.raises(UnknownNameError, match="Driving novelty"):
        parse_novelty_spec("Door", family="Driving")
    # two families may each have an Obstacle; a family picks its own
    from surmount.novelties import Novelty

    @register_novelty("Obstacle", "a test family's obstacle", family="OtherFamily")
    class OtherObstacle(Novelty):
        def _apply(self, world):
            pass

        def _revert(self, world):
            pass

    try:
        assert parse_novelty_spec("Obstacle", family="OtherFamily") == [OtherObstacle]
        assert parse_novelty_spec("Obstacle", family="PickPlaceCan")[0].family == "PickPlaceCan"
        with pytest.raises(ValidationError, match="several families"):
            parse_novelty_spec("Obstacle")
    finally:
        NOVELTIES.unregister("Obstacle", "OtherFamily")
