"""A short real run per novelty: the pre-novelty agent meets an impasse, the scripted oracle
drives the same task (each a few seconds)."""

from __future__ import annotations

import pytest

from surmount.envs.driving.executors import oracle_library, scripted_library
from surmount.envs.driving.novelties import make_driving_novelties
from surmount.envs.driving.runs import run_episodes

# (novelty spec, an episode seed whose task the novelty breaks; found with the benchmark's seeds)
CASES = [
    ("Ice", 2001),
    ("TireRain", 2001),
    ("Obstacle", 2000),
    ("Obstacle+Ice", 2000),
    ("Obstacle+Mist", 2000),
]


def test_pre_novelty_agent_drives_a_route(world):
    result = run_episodes(world, scripted_library(), 1, seed=2000).episodes[0]
    assert result.success and not result.impasses, result.reason


@pytest.mark.integration
@pytest.mark.parametrize(("spec", "seed"), CASES)
def test_novelty_shows_its_impasse_and_the_oracle_passes(clean_world, spec, seed):
    world = clean_world
    novelties = make_driving_novelties(spec, seed=0)
    for n in novelties:
        n.apply(world)
    try:
        broken = run_episodes(world, scripted_library(), 1, seed=seed).episodes[0]
        assert broken.impasses and not broken.success, f"{spec}: no impasse ({broken.reason})"
        expected = {op for n in novelties for op in n.breaks or ()}
        assert broken.impasses[0].operator.name in expected | {"goforward"}
        oracle = run_episodes(world, oracle_library(spec), 1, seed=seed).episodes[0]
        assert oracle.success, f"{spec}: the oracle failed too ({oracle.reason})"
    finally:
        for n in reversed(novelties):
            n.revert(world)
