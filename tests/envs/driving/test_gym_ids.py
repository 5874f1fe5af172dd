"""Gymnasium's check_env on every driving Gymnasium id, through the family seam's operator MDP."""

from __future__ import annotations

import pytest

from surmount.envs.driving.family import NAME, make_family, register


def test_family_registers_and_lists_its_ids():
    register()
    from surmount.envs.family import family

    fam = family(NAME)
    assert fam.novelty_order == ("Ice", "TireRain", "Obstacle", "Obstacle+Ice", "Obstacle+Mist")
    assert all(k.startswith("surmount/Driving-") for k in fam.gym_ids)
    assert fam.goal_predicates == ("at", "dir", "canturn")


CHECK_ENVS = """
import sys
from gymnasium.utils.env_checker import check_env

from surmount.envs.driving.family import make_family, register
from surmount.envs.driving.novelties import make_driving_novelties
from surmount.envs.driving.world import DrivingWorld
from surmount.envs.operator_mdp import make_env

register()
ids = make_family().gym_ids
world = DrivingWorld(seed=0)  # MetaDrive runs one engine per process: one world stands in for every id's own
for env_id in sorted(ids):
    kwargs = dict(ids[env_id][0])
    config, novelty = kwargs.pop("config", None), kwargs.pop("novelty", None)
    if "start" in config:
        world.fix_task(config["start"], config["start_dir"], config["goal"])
    world.exact_reset = config["exact_reset"]
    novelties = make_driving_novelties(novelty, seed=0) if novelty else []
    for n in novelties:
        n.apply(world)
    check_env(make_env(world=world, max_episode_steps=50, **kwargs).unwrapped, skip_render_check=True)
    for n in reversed(novelties):
        n.revert(world)
    world.fix_task()
    print("checked", env_id, flush=True)
world.close()
"""


@pytest.mark.integration
def test_check_env_on_every_id():
    """In a process of its own: the ids ask for MetaDrive's own reset (exact_reset), which
    rebuilds the ego vehicle, and MetaDrive runs one engine per process, so the session world of
    the other tests is left as it was."""
    import subprocess
    import sys

    done = subprocess.run([sys.executable, "-c", CHECK_ENVS], capture_output=True, text=True, timeout=600)
    checked = [line.split()[1] for line in done.stdout.splitlines() if line.startswith("checked ")]
    assert done.returncode == 0, done.stderr[-3000:]
    assert checked == sorted(make_family().gym_ids)
