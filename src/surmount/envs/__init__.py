"""Environments, registered with Gymnasium under the ``surmount/`` namespace.

Registration is cheap: entry points are strings, nothing heavy is imported until ``make``.
"""

from __future__ import annotations

ENTRY = "surmount.envs.pickplace.gym_env:make_env"

# id -> (kwargs, description)
ENVIRONMENTS: dict[str, tuple[dict, str]] = {
    "surmount/PickPlaceCan-v0": (
        {},
        "RoboSuite Pick&Place Can (Kinova3, OSC_POSITION): the full task, sparse reward",
    ),
    "surmount/PickPlaceCanGoal-v0": (
        {"goal_conditioned": True},
        "the full task with symbolic goals (Dict obs, batched compute_reward for HER)",
    ),
    "surmount/PickPlaceCan-Move-v0": (
        {"operator": "move"},
        "the move operator's MDP: starts with the can grasped and lifted by the scripted pick",
    ),
    "surmount/PickPlaceCanGoal-Move-v0": (
        {"operator": "move", "goal_conditioned": True},
        "the move operator's MDP with symbolic goals",
    ),
}


_NOVELTIES = {
    "Hole": "a plate with a hole over the drop bin",
    "Elevated": "the drop bin raised 15 cm",
    "Obstacle": "a tall cylinder in the transport path",
    "Door": "a locked door across the corridor (the activate area unlocks it)",
    "Lightoff": "the light off: the detector is blinded until the light switch",
}
for _name, _desc in _NOVELTIES.items():
    ENVIRONMENTS[f"surmount/PickPlaceCan-{_name}-v0"] = (
        {"novelty": _name},
        f"the full task with the {_name} novelty: {_desc}",
    )
    ENVIRONMENTS[f"surmount/PickPlaceCan-Move-{_name}-v0"] = (
        {"operator": "move", "novelty": _name},
        f"the move MDP with the {_name} novelty",
    )


def register_envs() -> None:
    """Register the ``surmount/...`` Gymnasium environments (idempotent)."""
    import gymnasium as gym

    for env_id, (kwargs, _) in ENVIRONMENTS.items():
        if env_id not in gym.registry:
            gym.register(env_id, entry_point=ENTRY, kwargs=kwargs, disable_env_checker=True)


def environment_ids() -> list[str]:
    return list(ENVIRONMENTS)
