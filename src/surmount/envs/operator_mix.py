"""Several operator MDPs of one world as one environment: a control for several operators.

A global novelty changes the dynamics under every operator, so its control executor serves each
operator with a parametrised executor (design.md, "driving repairs"); its training episodes are
drawn uniformly among those operators' MDPs. The draws that weighted operators or ground operators
("places") by their failure rate measured no gain and were deleted (docs/notes/2026-12-24-deleted-
switches.md, ``mix``; the code that drew them is at 90df918).
"""

from __future__ import annotations

import warnings
from typing import Any

import gymnasium as gym

from surmount.envs.operator_mdp import OperatorEnv
from surmount.errors import ValidationError
from surmount.symbolic.structs import GroundOperator

FIRST_START_FAILURES = 3
"""Starts of the failed operator's episodes that may fail in a row (each already after the
MDP's own retries of its plan prefix) before the mix stops the run: one that fails now and then
(Driving's TireRain: a turn in the prefix fails under the novelty) lets another operator's
episode go first; one that never starts is a run that cannot train."""


class OperatorMix(gym.Env):
    """Several operator MDPs of one world as one environment: each reset draws one of them
    uniformly and the episode is that operator's. ``envs`` are the operators' MDPs with their
    reward terms, the failed operator's first; they share the world, the observation and the
    action space.

    Only this env's generator draws: each reset seeds the drawn MDP from it, so a checkpoint of
    :attr:`np_random` (and of :meth:`state_dict`) resumes the sequence of episodes exactly. An
    operator whose episodes cannot start (its plan prefix fails every time: Obstacle+Ice puts the
    obstacle before every reachable turn) is given up with a warning, and the others are drawn.
    """

    metadata = OperatorEnv.metadata

    def __init__(self, envs: list[gym.Env]):
        if not envs:
            raise ValidationError("an operator mix needs at least one operator MDP")
        cores: list[OperatorEnv] = []
        for e in envs:
            c = e.unwrapped
            if not isinstance(c, OperatorEnv) or c.operator_name is None:
                raise ValidationError("an operator mix is made of operator MDPs (an operator each)")
            cores.append(c)
        for e, c in zip(envs, cores, strict=True):
            if e.action_space != envs[0].action_space or e.observation_space != envs[0].observation_space:
                raise ValidationError(
                    f"the MDPs of {cores[0].operator_name!r} and {c.operator_name!r} differ in their "
                    "observation or action space: one policy cannot act in both"
                )
        self.envs, self.cores = envs, cores
        self.operator_names: tuple[str, ...] = tuple(str(c.operator_name) for c in cores)
        if len(set(self.operator_names)) < len(cores):
            raise ValidationError(
                f"an operator mix has one MDP per operator, got {', '.join(self.operator_names)}"
            )
        self.world = cores[0].world
        self.actions = cores[0].actions
        self.action_space, self.observation_space = envs[0].action_space, envs[0].observation_space
        self.index = 0
        self.given_up: dict[int, str] = {}
        """The MDPs whose episodes could not start (index: why): drawn no more. The first (the
        failed operator's) is never given up: ``FIRST_START_FAILURES`` failed starts in a row
        stop the run."""
        self._first_failures = 0

    @property
    def core(self) -> OperatorEnv:
        """The MDP of the current episode."""
        return self.cores[self.index]

    @property
    def _op(self) -> GroundOperator | None:
        return self.core.operator

    @property
    def operator(self) -> GroundOperator | None:
        return self.core.operator

    @property
    def max_episode_steps(self) -> int:
        return self.core.max_episode_steps

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        while True:
            live = [i for i in range(len(self.envs)) if i not in self.given_up]
            self.index = live[int(self.np_random.integers(len(live)))]
            try:
                out = self.envs[self.index].reset(seed=int(self.np_random.integers(2**31 - 1)))
                if self.index == 0:
                    self._first_failures = 0
                return out
            except RuntimeError as e:  # its prefix cannot get there (the novelty breaks it first)
                name = self.operator_names[self.index]
                if len(live) == 1:
                    raise
                if self.index == 0:  # never given up: another operator's episode this time
                    self._first_failures += 1
                    if self._first_failures >= FIRST_START_FAILURES:
                        raise
                    warnings.warn(
                        f"an episode of {name!r} could not start ({e}); this one is another operator's",
                        stacklevel=2,
                    )
                    continue
                self.given_up[self.index] = str(e)
                warnings.warn(
                    f"episodes of {name!r} cannot start ({e}); the mix draws the others", stacklevel=2
                )

    def step(self, action):
        return self.envs[self.index].step(action)

    def state_dict(self) -> dict[str, Any]:
        """What besides :attr:`np_random` the next draws depend on."""
        return {
            "given_up": {str(k): v for k, v in self.given_up.items()},
            "index": self.index,
            "first_failures": self._first_failures,
        }

    def load_state_dict(self, state: dict[str, Any]) -> None:
        """Restore :meth:`state_dict` (a checkpoint of an earlier version may hold more keys)."""
        self.given_up = {int(k): v for k, v in state["given_up"].items()}
        self.index = int(state["index"])
        self._first_failures = int(state.get("first_failures", 0))

    def observation(self):
        return self.core.observation()

    def close(self):
        self.world.close()
