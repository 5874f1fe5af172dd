"""Shared fixtures: torch single-threaded (2 threads collapse under contention), fixture paths."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

os.environ.setdefault("OMP_NUM_THREADS", "1")

FIXTURES = Path(__file__).parent / "fixtures"
IPC = FIXTURES / "ipc"
PICKPLACE_DIR = Path(__file__).parents[1] / "src" / "surmount" / "envs" / "pickplace"


def pytest_configure(config):
    try:
        import torch

        torch.set_num_threads(1)
    except ImportError:  # the symbolic tests do not need torch
        pass


@pytest.fixture(autouse=True)
def _gl_backend_left_as_it_was():
    """A test that runs ``surmount render`` in this process sets ``MUJOCO_GL=osmesa``; left set,
    the next first import of robosuite in the process (a test worker's, under ``-n 2``) asks
    MuJoCo for OSMesa after PyOpenGL chose its platform, and fails."""
    before = {k: os.environ.get(k) for k in ("MUJOCO_GL", "PYOPENGL_PLATFORM")}
    yield
    for key, value in before.items():  # a Driving world sets both (envs/driving/sim.py)
        if value is None:
            os.environ.pop(key, None)
        else:
            os.environ[key] = value


@pytest.fixture
def pickplace_task():
    from surmount.symbolic import read_task

    return read_task(PICKPLACE_DIR / "domain.pddl", PICKPLACE_DIR / "problem.pddl")


def ipc_cases() -> list[tuple[Path, Path]]:
    """(domain, problem) pairs of every IPC fixture."""
    out = []
    for d in sorted(IPC.iterdir()):
        if d.is_dir():
            out += [(d / "domain.pddl", p) for p in sorted(d.glob("p*.pddl"))]
    return out


@pytest.fixture(scope="session")
def world():
    """One real Pick&Place world for the session (building one costs ~2 s); reset it yourself."""
    from surmount.envs.pickplace.world import PickPlaceWorld

    w = PickPlaceWorld(seed=0)
    yield w
    w.close()


@pytest.fixture
def clean_world(world):
    """The session world with its pre-novelty layout and action path restored after the test."""
    layout, transforms = world.env.layout, list(world.action_transforms)
    yield world
    world.env.set_layout(layout)
    world.action_transforms[:] = transforms
