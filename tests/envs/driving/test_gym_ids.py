"""Gymnasium's check_env on every driving Gymnasium id, through the family seam's operator MDP,
with ``render_mode="rgb_array"`` (the top-down map), and MuJoCo's rendering after MetaDrive."""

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
    env = make_env(world=world, max_episode_steps=50, render_mode="rgb_array", **kwargs)
    check_env(env)  # no spec: its own render is checked, not a second env's
    assert env.render().shape == (480, 640, 3)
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


CHECK_MADE = """
import ctypes.util
import sys

import gymnasium as gym
import numpy as np
from gymnasium.utils.env_checker import check_env

import surmount  # noqa: F401  (registers the ids)

ids, then_pickplace = sys.argv[1:-1], sys.argv[-1] == "pickplace"
for env_id in ids:
    env = gym.make(env_id, render_mode="rgb_array")
    # every check, the render and close checks included: each makes another env of the id, and
    # the world built last takes MetaDrive's one engine over
    check_env(env.unwrapped)
    print("checked", env_id, flush=True)
if then_pickplace and ctypes.util.find_library("OSMesa"):
    # a Driving env still exists: MuJoCo's offscreen rendering must work after MetaDrive
    pick = gym.make("surmount/PickPlaceCan-v0", render_mode="rgb_array")
    pick.reset(seed=0)
    image = pick.render()
    assert image.shape == (512, 512, 3) and np.asarray(image, dtype=float).std() > 5, image.shape
    print("rendered PickPlaceCan", flush=True)
env.close()
"""


def _check_made(ids, then_pickplace=False):
    import subprocess
    import sys

    argv = [sys.executable, "-c", CHECK_MADE, *ids, "pickplace" if then_pickplace else "-"]
    done = subprocess.run(argv, capture_output=True, text=True, timeout=900)
    assert done.returncode == 0, done.stderr[-3000:]
    return [" ".join(line.split()[1:]) for line in done.stdout.splitlines()]


@pytest.mark.integration
def test_check_env_of_a_made_id_with_rgb_array_and_then_mujoco_renders():
    """``gym.make(id, render_mode="rgb_array")`` (it was ``unknown key 'world.render'``) passes
    every check of check_env; then, with that env alive, Pick&Place renders (PyOpenGL had taken
    GLX at MetaDrive's import, and MuJoCo's osmesa failed)."""
    import ctypes.util

    shown = _check_made(["surmount/Driving-v0"], then_pickplace=True)
    expected = ["surmount/Driving-v0"] + ["PickPlaceCan"] * bool(ctypes.util.find_library("OSMesa"))
    assert shown == expected


@pytest.mark.integration
@pytest.mark.slow
def test_check_env_of_every_made_id_with_rgb_array():
    """As above for every id (about 12 s each: check_env builds three worlds of it)."""
    ids = sorted(make_family().gym_ids)
    assert _check_made(ids) == ids
