"""The Pick&Place novelties of the action path (RotatedFrame, WeakController, GripperInverted) and
their oracles: registered, seeded, reversible, and they change what they claim to."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from surmount.envs.pickplace.executors import CLOSE, OPEN, PickPolicy
from surmount.envs.pickplace.novelties import GripperInverted
from surmount.envs.pickplace.oracles import ORACLE_CORRECTIONS, oracle_library
from surmount.novelties import NOVELTIES, apply_novelties, make_novelties, revert_novelties

NEW = ("RotatedFrame", "WeakController", "GripperInverted")


def _holding(grasped: bool):
    """A stand-in world for the transforms: only the grasp contacts are read."""
    return SimpleNamespace(detector=SimpleNamespace(contacts=lambda: (grasped, False)))


def test_registered_as_controls_of_the_family():
    for name in NEW:
        cls = NOVELTIES.get(name, "PickPlaceCan")
        assert cls.family == "PickPlaceCan" and cls.local is False and cls.breaks
    assert NOVELTIES.get("RotatedFrame", "PickPlaceCan").breaks == ("move",)
    assert "pick" in GripperInverted.breaks


def test_draws_are_seeded():
    a, b, c = (make_novelties("RotatedFrame+WeakController", seed=s) for s in (4, 4, 5))
    assert (a[0].angle_deg, a[1].factor) == (b[0].angle_deg, b[1].factor)
    assert (a[0].angle_deg, a[1].factor) != (c[0].angle_deg, c[1].factor)
    assert abs(a[0].angle_deg - 120.0) <= 1.0 and abs(a[1].factor - 0.2) <= 0.01


def test_rotated_frame_turns_the_translation_only_while_carrying():
    (novelty,) = make_novelties("RotatedFrame", seed=0)
    action = np.array([0.5, 0.0, 0.2, CLOSE])
    np.testing.assert_array_equal(novelty.transform(_holding(False), action), action)
    turned = novelty.transform(_holding(True), action)
    angle = math.radians(novelty.angle_deg)
    np.testing.assert_allclose(turned, [0.5 * math.cos(angle), 0.5 * math.sin(angle), 0.2, CLOSE])


def test_weak_controller_clips_then_scales_the_translation():
    (novelty,) = make_novelties("WeakController", seed=0)
    out = novelty.transform(_holding(False), np.array([2.0, -0.5, 0.1, OPEN]))
    np.testing.assert_allclose(out, [novelty.factor, -0.5 * novelty.factor, 0.1 * novelty.factor, OPEN])


def test_gripper_inverted_negates_the_gripper_command():
    (novelty,) = make_novelties("GripperInverted", seed=0)
    out = novelty.transform(_holding(False), np.array([0.1, 0.2, 0.3, OPEN]))
    np.testing.assert_array_equal(out, [0.1, 0.2, 0.3, CLOSE])


@pytest.mark.parametrize("name", NEW)
@pytest.mark.parametrize("grasped", [False, True])
def test_the_oracle_undoes_the_novelty(name, grasped):
    (novelty,) = make_novelties(name, seed=0)
    world = _holding(grasped)
    correct = ORACLE_CORRECTIONS[name].correct
    rng = np.random.default_rng(0)
    for _ in range(20):
        action = np.concatenate([rng.uniform(-0.19, 0.19, 3), rng.choice([OPEN, CLOSE], 1)])
        # RotatedFrame's oracle turns back by the nominal 120°, the novelty by its draw (± 1°)
        np.testing.assert_allclose(novelty.transform(world, correct(world, action)), action, atol=0.004)
    # a command past what a fifth can give: the weak controller's oracle keeps its direction
    big = ORACLE_CORRECTIONS["WeakController"].correct(world, np.array([0.6, 0.3, 0.0, CLOSE]))
    np.testing.assert_allclose(big, [1.0, 0.5, 0.0, CLOSE])


def test_the_oracle_library_wraps_each_scripted_executor():
    library = oracle_library("WeakController")
    assert sorted(e.name for e in library) == ["drop/oracle", "move/oracle", "pick/oracle"]
    pick = next(e for e in library if e.operator == "pick")
    assert pick.policy.policy.PHASE_LIMIT == 3 * PickPolicy.PHASE_LIMIT
    assert PickPolicy.PHASE_LIMIT == 200  # the class (the pre-novelty pick's) is untouched
    assert len(oracle_library("Hole").executors("move")[0].policy.corrections) == 0


# ------------------------------------------------------------------ on the real simulator


def _displacement(world, action, steps: int = 10, seed: int = 3) -> np.ndarray:
    world.reset(seed)
    start = world.sensors().eef.copy()
    for _ in range(steps):
        world.step(np.array(action))
    return world.sensors().eef - start


def _pick(world, seed: int = 3) -> None:
    world.reset(seed)
    op = world.task.ground_operator("pick", "can", "pick", "gripper")
    effects, policy = world.expected_effects(op), PickPolicy()
    policy.reset(world, op)
    for _ in range(400):
        if effects.holds(world.detect()):
            return
        world.step(policy.act(world))
    raise AssertionError("the scripted pick did not pick the can")


@pytest.mark.integration
@pytest.mark.parametrize("name", NEW)
def test_applies_and_reverts_exactly(clean_world, name):
    world = clean_world
    before = _displacement(world, [0.4, -0.3, 0.2, OPEN], steps=5)
    applied = apply_novelties(world, name, seed=0)
    assert len(world.action_transforms) == 1
    revert_novelties(world, applied)
    assert world.action_transforms == []
    np.testing.assert_array_equal(_displacement(world, [0.4, -0.3, 0.2, OPEN], steps=5), before)


@pytest.mark.integration
def test_weak_controller_moves_the_arm_a_fifth(clean_world):
    world = clean_world
    full = _displacement(world, [0.5, 0.0, 0.0, 0.0])
    applied = apply_novelties(world, "WeakController", seed=0)
    try:
        weak = _displacement(world, [0.5, 0.0, 0.0, 0.0])
    finally:
        revert_novelties(world, applied)
    assert 4.0 < full[0] / weak[0] < 6.5, (full, weak)


@pytest.mark.integration
def test_gripper_inverted_closes_on_open(clean_world):
    world = clean_world
    applied = apply_novelties(world, "GripperInverted", seed=0)
    try:
        world.reset(3)
        assert world.sensors().finger_gap > world.detector.open_gap_m
        for _ in range(15):
            world.step(np.array([0.0, 0.0, 0.0, OPEN]))
        assert world.sensors().finger_gap < world.detector.open_gap_m
    finally:
        revert_novelties(world, applied)


@pytest.mark.integration
def test_rotated_frame_turns_a_carried_x_command(clean_world):
    world = clean_world
    _pick(world)
    snapshot = world.save_state()

    def heading_of_x_command() -> float:
        start = world.sensors().eef.copy()
        for _ in range(8):
            world.step(np.array([0.5, 0.0, 0.0, CLOSE]))
        assert world.sensors().grasped
        d = world.sensors().eef - start
        return math.degrees(math.atan2(d[1], d[0]))

    assert abs(heading_of_x_command()) < 5.0
    (novelty,) = applied = apply_novelties(world, "RotatedFrame", seed=0)
    try:
        world.restore_state(snapshot)
        assert abs(heading_of_x_command() - novelty.angle_deg) < 8.0
        d = _displacement(world, [0.5, 0.0, 0.0, OPEN])  # a new episode, not carrying: not turned
        assert abs(math.degrees(math.atan2(d[1], d[0]))) < 5.0
    finally:
        revert_novelties(world, applied)


@pytest.mark.slow
@pytest.mark.parametrize("name", NEW)
def test_pre_novelty_agent_fails_and_the_oracle_succeeds(clean_world, name):
    from surmount.agent import AgentConfig, PlanningAgent
    from surmount.envs.pickplace.executors import scripted_library
    from surmount.planning import make_planner

    world = clean_world
    applied = apply_novelties(world, name, seed=0)
    try:
        for library, success in ((scripted_library(), False), (oracle_library(name), True)):
            result = PlanningAgent(world, library, make_planner(), AgentConfig()).run_episode(0, seed=1)
            assert result.success is success, (name, library, result.reason)
            assert success or result.impasses[0].operator.name in type(applied[0]).breaks
    finally:
        revert_novelties(world, applied)
