"""The Python blocks of the docs run as written (README and docs/novelties.md)."""

import re
from pathlib import Path

import pytest

from surmount.novelties import NOVELTIES

ROOT = Path(__file__).parents[1]


def python_blocks(path: Path, section: str | None = None) -> list[str]:
    """The Python blocks of ``path`` (of its ``## section`` alone, with one)."""
    text = path.read_text() if section is None else readme_section(section, path)
    return re.findall(r"```python\n(.*?)```", text, re.S)


def readme_section(section: str, path: Path = ROOT / "README.md") -> str:
    """The text of ``## section`` of ``path``."""
    parts = re.split(r"^## ", path.read_text(), flags=re.M)
    return next(part for part in parts if part.startswith(f"{section}\n"))


@pytest.fixture
def cleanup_registry():
    before = NOVELTIES.snapshot()
    yield
    NOVELTIES.restore(before)


def test_readme_novelty_example_registers(cleanup_registry):
    for block in python_blocks(ROOT / "README.md", "Novelties"):
        exec(compile(block, "README.md", "exec"), {})
    assert "Narrow" in NOVELTIES


@pytest.mark.integration
def test_readme_python_api_example_runs_and_prints_the_impasse(capsys):
    """The README's Python API block, as written: a world, a novelty, the agent, one episode."""
    (block,) = python_blocks(ROOT / "README.md", "Python API")
    exec(compile(block, "README.md", "exec"), {})
    printed = capsys.readouterr().out.splitlines()
    assert printed[0].startswith("success: False, ") and printed[0].endswith(" 1 impasse(s)")
    assert printed[1].startswith("impasse on (move pick drop gripper) at environment step ")
    assert printed[2] == "  expected but missing: (at_gripper gripper drop)"  # never reached the drop
    assert "(not (at can pick))" in printed[3]  # the can left the pick bin
    assert len(printed) == 5  # a short story, not the states
    shown = re.search(r"```python\n.*?```\n\n```\n(.*?)```", readme_section("Python API"), re.S)
    assert shown is not None and shown.group(1).splitlines()[1:] == printed[1:]  # the README shows it


@pytest.mark.integration
def test_novelty_doc_examples_apply_and_revert(cleanup_registry, clean_world):
    import numpy as np

    blocks = python_blocks(ROOT / "docs" / "novelties.md")
    scope: dict = {}
    for block in blocks[1:]:  # the user novelties (the first block builds its own world)
        exec(compile(block, "docs/novelties.md", "exec"), scope)
    from surmount.novelties import apply_novelties, revert_novelties

    m = clean_world.env.sim.model
    friction, bins = np.array(m.geom_friction), np.array(m.body_pos)
    priority, mass = np.array(m.geom_priority), np.array(m.body_mass)
    applied = apply_novelties(clean_world, "Narrow+Slippery", seed=0)
    clean_world.reset(1)
    assert not np.array_equal(m.geom_friction, friction) and not np.array_equal(m.body_pos, bins)
    assert not np.array_equal(m.geom_priority, priority) and not np.array_equal(m.body_mass, mass)
    revert_novelties(clean_world, applied)
    np.testing.assert_array_equal(m.geom_friction, friction)
    np.testing.assert_array_equal(m.body_pos, bins)
    np.testing.assert_array_equal(m.geom_priority, priority)
    np.testing.assert_array_equal(m.body_mass, mass)
    # an MJCF-level novelty: the crate is in the recompiled model, and gone after the revert
    nbody = clean_world.env.sim.model.nbody
    applied = apply_novelties(clean_world, "Crate", seed=0)
    assert clean_world.env.sim.model.nbody == nbody + 1
    assert "(at can pick)" in clean_world.detect().literals()  # the detector is bound to the new model
    revert_novelties(clean_world, applied)
    m = clean_world.env.sim.model
    assert m.nbody == nbody
    np.testing.assert_array_equal(m.body_pos, bins)


@pytest.mark.integration
@pytest.mark.parametrize(
    "novelty,success,impasses",
    [
        ("Slippery", False, ["pick"]),  # "a slippery can that breaks *pick*"
        ("Narrow", True, []),  # "the agent still succeeds with its scripted executors"
    ],
)
def test_novelty_doc_examples_do_what_the_doc_says(
    tmp_path, capsys, cleanup_registry, novelty, success, impasses
):
    """Run through the agent, as the doc's command line does: the impasse each example describes."""
    import json
    import sys

    from surmount.cli.main import main

    plugin = tmp_path / f"doc_novelties_{novelty.lower()}.py"
    plugin.write_text("\n".join(python_blocks(ROOT / "docs" / "novelties.md")[1:]))
    out = tmp_path / "run"
    try:
        argv = ["run", "--plugin", str(plugin), "--novelty", novelty, "--episodes", "1", "--out", str(out)]
        assert main([*argv, "--quiet"]) == 0, capsys.readouterr().err
    finally:
        sys.modules.pop(plugin.stem, None)
    (episode,) = [json.loads(line) for line in (out / "episodes.jsonl").read_text().splitlines()]
    assert (episode["success"], episode["impasses"]) == (success, impasses), episode


def test_plugin_option_loads_a_module(tmp_path, monkeypatch, capsys, cleanup_registry):
    (tmp_path / "myplugin.py").write_text(python_blocks(ROOT / "README.md", "Novelties")[0])
    monkeypatch.syspath_prepend(str(tmp_path))
    from surmount.cli.main import main

    assert main(["--plugin", "myplugin", "novelties"]) == 0
    assert "Narrow" in capsys.readouterr().out
    assert main(["--plugin", "nosuchmodule", "novelties"]) == 2
    assert "cannot import plugin module 'nosuchmodule'" in capsys.readouterr().err


def test_the_laptop_sweep_takes_as_long_in_the_readme_as_in_its_file():
    readme = next(
        line for line in (ROOT / "README.md").read_text().splitlines() if "sweeps/laptop.yaml" in line
    )
    sweep = (ROOT / "sweeps" / "laptop.yaml").read_text()
    minutes = re.search(r"~(\d+) min", readme)
    assert minutes is not None and f"About {minutes.group(1)} minutes" in sweep
