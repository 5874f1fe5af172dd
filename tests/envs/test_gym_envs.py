"""Every registered Gymnasium environment passes Gymnasium's and SB3's checkers, its task reward
included (SB3 checks that ``compute_reward`` gives the reward ``step`` gave)."""

import gymnasium as gym
import numpy as np
import pytest

import surmount  # noqa: F401  (registers the environments)
from surmount.envs import family
from surmount.envs.rewards import terms

pytestmark = pytest.mark.integration


# Pick&Place's ids; the driving ids are checked in tests/envs/driving (one MetaDrive engine per
# process), the test family's in tests/families. A move MDP runs the scripted pick at every reset
# (about 7 s of checking an id): by default the move ids of no novelty and of Light-off (the
# blinded detector) are checked, the other novelties' move ids with ``-m slow``; every novelty's
# whole-task id is checked by default.
SLOW_MOVE_IDS = {f"surmount/PickPlaceCan-Move-{n}-v0" for n in ("Hole", "Elevated", "Obstacle", "Door")}


@pytest.mark.parametrize(
    "env_id",
    [
        pytest.param(i, marks=pytest.mark.slow) if i in SLOW_MOVE_IDS else i
        for i in family("PickPlaceCan").gym_ids
    ],
)
def test_check_env(env_id):
    from gymnasium.utils.env_checker import check_env
    from stable_baselines3.common.env_checker import check_env as sb3_check_env

    env = gym.make(env_id)
    try:
        check_env(env.unwrapped, skip_render_check=True)
        sb3_check_env(env.unwrapped, warn=False)
    finally:
        env.close()


def test_goal_env_semantics():
    made = gym.make("surmount/PickPlaceCanGoal-Move-v0")
    env = made.unwrapped
    obs, _ = env.reset(seed=0)
    assert terms(env) == ["task/sparse"]
    assert env.encoding.describe(obs["desired_goal"]) == [
        "at_gripper(gripper,drop)",
        "not at_gripper(gripper,pick)",
    ]
    assert obs["observation"].dtype == np.float32 and obs["achieved_goal"].shape == (32,)
    # the move MDP starts with the can grasped and lifted (the scripted pick ran in reset)
    assert {"(grasped can)", "(picked_up can)"} <= set(env.world.detect().literals())
    # batched compute_reward equals the per-sample one
    ach = np.stack([obs["achieved_goal"]] * 5)
    des = np.stack([obs["desired_goal"], obs["achieved_goal"]] * 2 + [obs["desired_goal"]])
    batched = env.compute_reward(ach, des, [{}] * 5)
    assert (
        list(batched)
        == [float(env.compute_reward(a[None], d[None], [{}])[0]) for a, d in zip(ach, des, strict=True)]
        == [-1, 1000, -1, 1000, -1]
    )
    made.close()


def test_truncation_is_not_termination():
    env = gym.make("surmount/PickPlaceCan-Move-v0", max_episode_steps=5)
    env.reset(seed=1)
    for _ in range(5):
        _, r, terminated, truncated, info = env.step(np.zeros(4, dtype=np.float32))
    assert (terminated, truncated, r, info["is_success"]) == (False, True, -1.0, False)
    assert info["rewards"] == {"task/sparse": -1.0}
    env.close()
