"""The Pick&Place family (the can by default, or another robosuite PickPlace object: ``--object``):
what the generic code needs to know about this domain.

The detector's table names the world's object (``at(milk,drop)``), so the goal encoding is the
table of the objects of the last world built in the process (the can before any; as Driving's is
its last map's): a process that trains or evaluates learners on one object at a time, as every
command does, gets that object's. A task of several objects (``--objects can,milk``) plans, acts
and is monitored on all of them; the learners' hooks below (``env_success``, ``imagination``,
``raw_goal``) still name its first object only.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from surmount.envs.family import CliOption, EnvFamily, ImaginationGoal, RewardConstants
from surmount.envs.pickplace.detector import TABLE, goal_encoding, task_object
from surmount.envs.pickplace.executors import parametrised_executors, scripted_library
from surmount.envs.pickplace.geometry import MAX_OBJECTS, OBJECTS
from surmount.envs.pickplace.world import (
    CAMERAS,
    ROBOTS,
    PickPlaceConfig,
    PickPlaceWorld,
    initiation_from_failure,
    last_objects,
)
from surmount.goals import STEP_REWARD, SUCCESS_REWARD
from surmount.symbolic.structs import Conjunction, GroundOperator, State, Task

NAME = "PickPlaceCan"
DESCRIPTION = "RoboSuite Pick&Place Can, Kinova3 + OSC_POSITION, scripted pick/move/drop executors"
NOVELTY_ORDER = ("Hole", "Elevated", "Obstacle", "Door", "Lightoff")
"""The paper's sequence (prior-work-notes §5.5) and the column order of its Table I."""
CLI_OPTIONS = (
    CliOption("robot", ROBOTS, "robosuite arm with a parallel gripper (default Kinova3)"),
    CliOption("object", OBJECTS, "robosuite PickPlace object to pick and place (default can)"),
    CliOption(
        "objects",
        OBJECTS,
        f"several objects in one task, each into its own cell of bin 2 (at most {MAX_OBJECTS}, each once)",
        many=True,
    ),
    CliOption("camera", CAMERAS, "robosuite camera for images (default agentview)"),
)

_NOVELTY_TEXT = {
    "Hole": "a plate with a hole over the drop bin",
    "Elevated": "the drop bin raised 15 cm",
    "Obstacle": "a tall cylinder in the transport path",
    "Door": "a locked door across the corridor (the activate area unlocks it)",
    "Lightoff": "the light off: the detector is blinded until the light switch",
}


def _gym_ids() -> dict[str, tuple[dict[str, Any], str]]:
    ids: dict[str, tuple[dict[str, Any], str]] = {
        "surmount/PickPlaceCan-v0": (
            {},
            "RoboSuite Pick&Place Can (Kinova3, OSC_POSITION): the full task, sparse reward",
        ),
        "surmount/PickPlaceCanGoal-v0": (
            {"goals": "symbolic"},
            "the full task with symbolic goals (Dict obs, batched compute_reward for HER)",
        ),
        "surmount/PickPlaceCan-Move-v0": (
            {"operator": "move"},
            "the move operator's MDP: starts with the can grasped and lifted by the scripted pick",
        ),
        "surmount/PickPlaceCanGoal-Move-v0": (
            {"operator": "move", "goals": "symbolic"},
            "the move operator's MDP with symbolic goals",
        ),
    }
    for obj in OBJECTS[1:]:
        ids[f"surmount/PickPlace{obj.capitalize()}-v0"] = (
            {"config": {"object": obj}},
            f"RoboSuite Pick&Place with the {obj} in place of the can: the full task, sparse reward",
        )
    for name, text in _NOVELTY_TEXT.items():
        ids[f"surmount/PickPlaceCan-{name}-v0"] = (
            {"novelty": name},
            f"the full task with the {name} novelty: {text}",
        )
        ids[f"surmount/PickPlaceCan-Move-{name}-v0"] = (
            {"operator": "move", "novelty": name},
            f"the move MDP with the {name} novelty",
        )
    return {k: ({"env": NAME, **kw}, text) for k, (kw, text) in ids.items()}


def _make_world(config, seed: int | None = None):
    return PickPlaceWorld(config, seed=seed)


def _goal_encoding(
    mode: str = "mask", reward_success: float = SUCCESS_REWARD, reward_step: float = STEP_REWARD
):
    """The goal encoding of the last world's objects (see the module docstring)."""
    return goal_encoding(mode, reward_success, reward_step, last_objects())


def _held_actions(operator: str) -> dict[int, float]:
    """§2.1: the learned MOVE holds the object (gripper command 0: it keeps its state); only the
    scripted pick and drop use the gripper."""
    return {3: 0.0} if operator == "move" else {}


def _raw_goal(world, operator: GroundOperator) -> tuple[np.ndarray, np.ndarray]:
    """The ``her`` baseline's goal (§5.4): the object's position and the destination area's centre."""
    return world.sensors().obj.astype(np.float32), world.area_position(operator.objects[1].name).astype(
        np.float32
    )


def _env_success(world, operator: GroundOperator, state: State) -> bool | None:
    """§6.1 ReachWrapper: a move succeeds when the object is at the destination area."""
    if operator.name != "move":
        return None
    return world.task.atom("at", task_object(world.task).name, operator.objects[1].name) in state


def _imagination(operator: GroundOperator, task: Task) -> ImaginationGoal | None:
    """§3.5/§6.4: the learned *move* plans toward ``at(can, drop)`` (the task's object) within one
    5 cm cell with it grasped; losing the grasp is the −2 violation. The original lifts pick, drop,
    gripper."""
    if operator.name != "move":
        return None
    obj = task_object(task).name
    grasped = task.atom("grasped", obj)
    return ImaginationGoal(
        goal=Conjunction(frozenset({grasped})),
        distances={task.atom("at", obj, operator.objects[1].name): (0.0, 0.10)},
        required=frozenset({grasped}),
        generalisable=frozenset({"pick", "drop", "gripper"}),
    )


def make_family() -> EnvFamily:
    return EnvFamily(
        name=NAME,
        description=DESCRIPTION,
        config_cls=PickPlaceConfig,
        make_world=_make_world,
        make_library=scripted_library,
        initiation=initiation_from_failure,
        goal_encoding=_goal_encoding,
        goal_predicates=tuple(dict.fromkeys(r.name for r in TABLE.rows if r.goal)),
        held_actions=_held_actions,
        rewards=RewardConstants(),
        novelty_order=NOVELTY_ORDER,
        gym_ids=_gym_ids(),
        cli_options=CLI_OPTIONS,
        raw_goal=_raw_goal,
        raw_goal_radius=0.15,
        env_success=_env_success,
        imagination=_imagination,
        default_operator="move",
        parametrised=parametrised_executors(),
    )
