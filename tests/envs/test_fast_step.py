"""The fast step against robosuite's: same trajectory, same detector readings (issue 9, item 1)."""

import numpy as np
import pytest

from surmount.errors import UnknownNameError

pytestmark = pytest.mark.integration

TOLERANCE_M = 1e-3


@pytest.fixture(scope="module")
def worlds():
    from surmount.envs.pickplace.world import PickPlaceConfig, PickPlaceWorld

    # the reference named, not the default: the default is the fast step itself
    reference = PickPlaceWorld(PickPlaceConfig(step="robosuite"), seed=0)
    fast = PickPlaceWorld(PickPlaceConfig(step="fast"), seed=0)
    assert reference._fast_step is None and fast._fast_step is not None
    yield reference, fast
    reference.close()
    fast.close()


def rate_entries(world) -> np.ndarray:
    """Mask of ``observation()``'s velocity and acceleration entries (joint_vel, joint_acc, gripper_qvel).

    They follow the positions' drift at contacts with gains of ~10^3 per metre (the Robotiq
    linkage chatters), so they are compared apart from the positions.
    """
    sizes = [
        (name, int(np.size(world._obs[name])))
        for name, o in world.env._observables.items()
        if o.is_enabled() and o.is_active() and o.modality == "robot0_proprio"
    ]
    mask = np.zeros(world.observation().shape, bool)
    i = 0
    for name, n in sizes:
        mask[i : i + n] = name.endswith(("joint_vel", "joint_acc", "gripper_qvel"))
        i += n
    return mask


def positions(world) -> np.ndarray:
    can = world.env.sim.data.body_xpos[world.detector.object_body]
    return np.concatenate([world.env.eef_pos, can])


def scripted_then_random(world, rng, n_random: int):
    """Actions of a scripted pick (read from ``world``, the reference), then random ones."""
    from surmount.envs.pickplace.executors import PickPolicy

    policy = PickPolicy()
    policy.reset(world, world.task.ground_operator("pick", "can", "pick", "gripper"))
    while (action := policy.act(world)) is not None and policy.phase != "lift":
        yield action
    for _ in range(10):  # lift a little
        yield np.array([0.0, 0.0, 0.5, 1.0])
    for _ in range(n_random):
        yield rng.uniform(-1.0, 1.0, 4)


def lockstep(reference, fast, seed: int, n_random: int) -> set[str]:
    """Step both worlds with the same actions; returns every literal the reference passed through."""
    reference.reset(seed)
    fast.reset(seed)
    np.testing.assert_array_equal(reference.observation(), fast.observation())
    rng = np.random.default_rng(seed)
    seen: set[str] = set()
    for n, action in enumerate(scripted_then_random(reference, rng, n_random), start=1):
        reference.step(action)
        fast.step(action)
        np.testing.assert_allclose(positions(fast), positions(reference), rtol=0, atol=TOLERANCE_M)
        assert fast.detect() == reference.detect(), f"step {n}"
        seen |= set(reference.detect().literals())
        assert fast.env.sim.data.time == reference.env.sim.data.time
        a, b = reference.observation(), fast.observation()
        # same sampling substep as robosuite's observables: positions equal up to the drift
        keep = ~rate_entries(reference)
        np.testing.assert_allclose(b[keep], a[keep], rtol=0, atol=1e-3 if n > 5 else 1e-6)
    return seen


def test_fast_step_follows_robosuite(worlds):
    reference, fast = worlds
    seen = lockstep(reference, fast, seed=3, n_random=25)
    assert "(grasped can)" in seen  # the trajectory went through contact with the can
    # a second episode: robosuite makes new controllers at every reset
    lockstep(reference, fast, seed=4, n_random=10)


def test_step_switch_is_validated():
    from surmount.envs.pickplace.world import PickPlaceConfig

    with pytest.raises(UnknownNameError, match="did you mean 'fast'"):
        PickPlaceConfig(step="fsat")
