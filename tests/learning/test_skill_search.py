"""The skill-parameter search's start-up (issue 11 stage 2) and the searched move's stall give-up."""

from __future__ import annotations

import pytest

from surmount.envs.family import ParametrisedExecutor
from surmount.envs.pickplace.executors import MOVE_PARAMETERS, parametrised_move
from surmount.learning.skill_search import SkillSearch

SPEC = ParametrisedExecutor("move", MOVE_PARAMETERS, parametrised_move)
TOP = [p for p in MOVE_PARAMETERS if p.active_if is None]


def _asks(startup: str, n: int = 40, seed: int = 0) -> list[dict]:
    search = SkillSearch(SPEC, seed, startup_trials=n, startup=startup)
    out = []
    for _ in range(n):
        params = search.ask()
        search.tell(params, -1.0)
        out.append(params)
    return out


def _kept(asks: list[dict]) -> float:
    return sum(a[p.name] == p.default for a in asks for p in TOP) / (len(asks) * len(TOP))


def test_sparse_start_up_keeps_about_half_the_parameters_at_the_nominal_motion():
    sparse, uniform = _kept(_asks("sparse")), _kept(_asks("uniform"))
    assert 0.35 < sparse < 0.7
    assert uniform < 0.25  # Optuna's random start-up rarely hits a default


def test_sparse_start_up_stays_in_range_and_on_the_grid():
    for params in _asks("sparse", seed=3):
        for p in MOVE_PARAMETERS:
            v = params[p.name]
            if p.choices:
                assert v in p.choices
            else:
                assert p.low - 1e-9 <= v <= p.high + 1e-9
                assert abs((v - p.low) / p.step - round((v - p.low) / p.step)) < 1e-6


def test_the_search_continues_with_tpe_after_the_start_up():
    search = SkillSearch(SPEC, 0, startup_trials=3)
    for i in range(6):
        params = search.ask()
        search.tell(params, float(i))
    assert len(search.study.trials) == 6 and search.best()[1] == 5.0


def test_an_unknown_start_up_is_refused():
    with pytest.raises(ValueError, match="sparse, uniform"):
        SkillSearch(SPEC, 0, startup="grid")


@pytest.mark.integration
def test_the_searched_move_gives_up_when_blocked_by_the_plate(clean_world):
    """Under Hole the nominal descent stalls on the plate: the searched move stops there, the
    pre-novelty move pushes on until its phase limit (250 steps)."""
    from surmount.agent import PlanningAgent
    from surmount.envs.pickplace.executors import scripted_library
    from surmount.novelties import apply_novelties
    from surmount.planning import make_planner

    apply_novelties(clean_world, "Hole", seed=0)
    agent = PlanningAgent(clean_world, scripted_library(), make_planner())
    steps = {}
    for name, x in (
        ("searched", parametrised_move("m", {})),
        ("scripted", scripted_library().executors("move")[0]),
    ):
        clean_world.reset(7)
        op, _ = agent.reach("move", 1)
        r = x.execute(clean_world, op, clean_world.expected_effects(op))
        assert not r.succeeded
        steps[name] = r.steps
    assert steps["searched"] < 200 < steps["scripted"]


def test_explore_every_interleaves_near_nominal_draws_with_tpe():
    search = SkillSearch(SPEC, 0, startup_trials=3, explore_every=2)
    for i in range(9):
        params = search.ask()
        search.tell(params, float(-i))
    fixed = ["fixed_params" in t.system_attrs for t in search.study.trials]
    assert fixed == [True, True, True, False, True, False, True, False, True]
