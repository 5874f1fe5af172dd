"""PyOpenGL's platform when MetaDrive and MuJoCo share a process (issue 37): MetaDrive imports
PyOpenGL, which fixes its platform at that first import (GLX unless told), and MuJoCo's osmesa
rendering of Pick&Place then failed with a platform error. The driving family chooses the
platform before MetaDrive's import; a Pick&Place world that renders refuses a wrong one in one
line. No simulator runs here (tests/envs/driving/test_gym_ids.py renders both in one process)."""

from __future__ import annotations

import sys
import types

import pytest

from surmount.envs.driving import sim
from surmount.envs.pickplace import world as pickplace_world
from surmount.errors import ValidationError


@pytest.fixture
def no_opengl(monkeypatch):
    """A process where PyOpenGL is not imported yet and no platform is set."""
    monkeypatch.delenv("PYOPENGL_PLATFORM", raising=False)
    for name in [m for m in sys.modules if m == "OpenGL" or m.startswith("OpenGL.")]:
        monkeypatch.delitem(sys.modules, name)
    monkeypatch.setattr(sim.ctypes.util, "find_library", lambda name: f"lib{name}.so")
    return monkeypatch


@pytest.mark.parametrize(
    "mujoco_gl,expected", [(None, "osmesa"), ("osmesa", "osmesa"), ("egl", "egl"), ("glfw", None)]
)
def test_driving_chooses_the_platform_of_mujocos_rendering_before_metadrive(no_opengl, mujoco_gl, expected):
    import os

    if mujoco_gl is None:
        no_opengl.delenv("MUJOCO_GL", raising=False)
    else:
        no_opengl.setenv("MUJOCO_GL", mujoco_gl)
    sim.choose_opengl_platform()
    assert os.environ.get("PYOPENGL_PLATFORM") == expected
    if expected is not None:  # the two agree, for this process and its children
        assert os.environ["MUJOCO_GL"] == expected


def test_driving_leaves_a_chosen_platform_and_an_imported_opengl_alone(no_opengl):
    import os

    no_opengl.setenv("PYOPENGL_PLATFORM", "egl")
    sim.choose_opengl_platform()
    assert os.environ["PYOPENGL_PLATFORM"] == "egl"
    no_opengl.delenv("PYOPENGL_PLATFORM")
    no_opengl.setitem(sys.modules, "OpenGL", types.ModuleType("OpenGL"))
    sim.choose_opengl_platform()
    assert "PYOPENGL_PLATFORM" not in os.environ
    no_opengl.delitem(sys.modules, "OpenGL")
    no_opengl.setattr(sim.ctypes.util, "find_library", lambda name: None)  # no libOSMesa
    sim.choose_opengl_platform()
    assert "PYOPENGL_PLATFORM" not in os.environ


def _opengl_imported_with(monkeypatch, class_name: str) -> None:
    platform = types.ModuleType("OpenGL.platform")
    platform.PLATFORM = type(class_name, (), {})()  # type: ignore[attr-defined]
    monkeypatch.setitem(sys.modules, "OpenGL.platform", platform)


def test_pickplace_rendering_refuses_an_opengl_imported_with_glx_in_one_line(no_opengl):
    no_opengl.setenv("MUJOCO_GL", "osmesa")
    _opengl_imported_with(no_opengl, "LinuxPlatform")
    with pytest.raises(ValidationError) as e:
        pickplace_world._check_opengl_platform()
    assert "\n" not in str(e.value)
    assert "needs PyOpenGL's osmesa platform" in str(e.value) and "PYOPENGL_PLATFORM=osmesa" in str(e.value)
    _opengl_imported_with(no_opengl, "OSMesaPlatform")
    pickplace_world._check_opengl_platform()  # the right one: nothing to say
    no_opengl.setenv("MUJOCO_GL", "egl")
    _opengl_imported_with(no_opengl, "LinuxPlatform")
    pickplace_world._check_opengl_platform()  # EGL is served by PyOpenGL's Linux platform
