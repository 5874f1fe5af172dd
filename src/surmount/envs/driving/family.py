"""The Driving family: what the generic code needs to know about the road-graph domain.

Call :func:`register` once (the lead's ``surmount.envs`` does) to make ``Driving`` available to
``surmount run --env Driving`` and the Gymnasium ids ``surmount/Driving-*``. Building the family
imports nothing heavy; its world imports MetaDrive (the ``driving`` extra).

MetaDrive runs one engine per process, so the detector's table (which names the map's locations)
is taken from the last world built; :func:`goal_encoding` builds the default world only if none
was built yet.
"""

from __future__ import annotations

from typing import Any

from surmount.envs.driving.config import DrivingConfig
from surmount.envs.driving.detector import predicate_table
from surmount.envs.driving.effects import initiation_from_failure
from surmount.envs.driving.executors import (
    CONTROL_PARAMETERS,
    DRIVE_PARAMETERS,
    MAX_STEPS,
    lane_options,
    parametrised_drive,
    scripted_library,
)
from surmount.envs.driving.novelties import NOVELTY_ORDER
from surmount.envs.driving.world import DrivingWorld, last_graph
from surmount.envs.family import (
    FAMILIES,
    CliOption,
    EnvFamily,
    ParametrisedExecutor,
    RewardConstants,
    register_family,
)
from surmount.goals import STEP_REWARD, SUCCESS_REWARD

NAME = "Driving"
DESCRIPTION = (
    "MetaDrive town (X, T and straight-through junctions, two lanes each way), road-graph plans, "
    "scripted goforward/turnleft/turnright control executors"
)
NOVELTY_TEXT = {
    "Ice": "black ice: tyre friction x0.2-0.3 on every wheel",
    "TireRain": "a deflated tyre on a flooded road, noisy perception",
    "Obstacle": "a parked car in the driving lane of an eastbound road",
    "Obstacle+Ice": "the parked car on black ice",
    "Obstacle+Mist": "the parked car in a mist (sensor range 8-12 m, 30 % of detections dropped)",
}
OPERATOR_TASK = {"start": "s4", "start_dir": "e", "goal": "s3"}
"""The operator MDPs start on a fixed route (goforward s4→j3, j3→s3 eastbound), as the original
reset at l2 facing e (§7.4); full-task ids draw a start/goal pair per episode."""


def _gym_ids() -> dict[str, tuple[dict[str, Any], str]]:
    ids: dict[str, tuple[dict[str, Any], str]] = {
        "surmount/Driving-v0": (
            {},
            "drive from a random start junction to a random goal junction (sparse reward)",
        ),
        "surmount/Driving-GoForward-v0": (
            {"operator": "goforward", "config": dict(OPERATOR_TASK)},
            "the goforward operator's MDP on the s4→j3→s3 eastbound route",
        ),
    }
    for spec, text in NOVELTY_TEXT.items():
        tag = spec.replace("+", "")
        ids[f"surmount/Driving-{tag}-v0"] = ({"novelty": spec}, f"the full task with {spec}: {text}")
    # seeded episodes repeat exactly only with MetaDrive's own reset (check_env asks for that)
    return {
        k: ({"env": NAME, **kw, "config": {**kw.get("config", {}), "exact_reset": True}}, text)
        for k, (kw, text) in ids.items()
    }


def _make_world(config, seed: int | None = None):
    return DrivingWorld(config, seed=seed)


def _parametrised() -> dict[str, Any]:
    return {
        op: ParametrisedExecutor(op, DRIVE_PARAMETERS, parametrised_drive(op), CONTROL_PARAMETERS)
        for op in MAX_STEPS
    }


def goal_encoding(
    mode: str = "mask", reward_success: float = SUCCESS_REWARD, reward_step: float = STEP_REWARD
):
    """The goal encoding over the detector's table of the last world built (see the module docstring)."""

    graph = last_graph()
    if graph is None:
        world = DrivingWorld()
        graph = world.graph
        world.close()
    return predicate_table(graph).goal_encoding(mode, reward_success, reward_step)


def make_family() -> EnvFamily:
    return EnvFamily(
        name=NAME,
        description=DESCRIPTION,
        config_cls=DrivingConfig,
        make_world=_make_world,
        make_library=scripted_library,
        initiation=initiation_from_failure,
        goal_encoding=goal_encoding,
        goal_predicates=("at", "dir", "canturn"),
        rewards=RewardConstants(),
        novelty_order=NOVELTY_ORDER,
        gym_ids=_gym_ids(),
        cli_options=(
            CliOption("map", (), "MetaDrive block sequence of S, X and T (default SXSTSXSTSX)"),
            CliOption("start", (), "start location (default: drawn per episode)"),
            CliOption("goal", (), "goal location (default: drawn per episode)"),
        ),
        default_operator="goforward",
        one_world_per_process=True,  # MetaDrive: one engine per process
        parametrised=_parametrised(),
        skill_options=lane_options,
    )


def register() -> None:
    """Register the Driving family (idempotent) and its novelties' names."""

    if NAME not in FAMILIES:
        register_family(NAME, make_family, DESCRIPTION)
