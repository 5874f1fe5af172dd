"""Gymnasium's check_env on every driving Gymnasium id, through the family seam's operator MDP."""

from __future__ import annotations

import pytest

from surmount.envs.driving.family import NAME, make_family, register
from surmount.envs.driving.novelties import make_driving_novelties


def test_family_registers_and_lists_its_ids():
    register()
    from surmount.envs.family import family

    fam = family(NAME)
    assert fam.novelty_order == ("Ice", "TireRain", "Obstacle", "Obstacle+Ice", "Obstacle+Mist")
    assert all(k.startswith("surmount/Driving-") for k in fam.gym_ids)
    assert fam.goal_predicates == ("at", "dir", "canturn")


@pytest.mark.integration
@pytest.mark.parametrize("env_id", sorted(make_family().gym_ids))
def test_check_env(clean_world, env_id):
    from gymnasium.utils.env_checker import check_env

    from surmount.envs.operator_mdp import make_env

    register()
    kwargs = dict(make_family().gym_ids[env_id][0])
    world = clean_world
    config = kwargs.pop("config", None)
    novelty = kwargs.pop("novelty", None)
    # MetaDrive runs one engine per process: the session's world stands in for the id's own
    if "start" in config:
        world.fix_task(config["start"], config["start_dir"], config["goal"])
    world.exact_reset = config["exact_reset"]
    novelties = make_driving_novelties(novelty, seed=0) if novelty else []
    for n in novelties:
        n.apply(world)
    try:
        env = make_env(world=world, max_episode_steps=50, **kwargs)
        check_env(env.unwrapped, skip_render_check=True)
    finally:
        for n in reversed(novelties):
            n.revert(world)
        world.fix_task()
        world.exact_reset = False
