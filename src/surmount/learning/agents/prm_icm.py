"""PRM&ICM (seed §IV-C, prior-work-notes §6): curiosity, imagination and plan reward machines.

The paper's runs (§6.1) train ``sac_augmented`` (the observation extended with the detector
vector, the family's own success test, +1000 / −1) inside two reward terms:

- the **plan reward machine** (:class:`~surmount.learning.grid_machine.GridPlanRewardMachine`):
  every abstract transition of the grid state is learned as operators; on the logarithmic reset
  schedule the agent plans in that learned domain to its goal and the plan's partial states reward
  progress, ``max(r_env, −1 + 0.8 · progress)``, −2 when the held object is lost;
- **curiosity** (:class:`~surmount.learning.icm.CuriosityReward`): ``0.5 · η · L_fwd`` of the ICM,
  trained from the replay buffer (faithful: every 1 000 steps with a fresh Adam;
  ``icm_schedule=frequent``: a small batch every 8 steps, one Adam).

Registered: ``prm_icm`` (both, the paper's), the ablations ``icm`` and ``prm``, and ``prm_her``
(the original's ``--prm_her``: the machine on a goal-conditioned MDP with HER, symbolic goals as
HyGOAL's; a relabelled goal is rewarded by the machine of a plan imagined to it from the last
imagined reset state, :class:`~surmount.learning.grid_machine.GoalGrid`). Each learns from
scratch per novelty (``--no_transfer`` of the paper runs). ``surmount sequence --transfer`` (and
``adapt --transfer`` with ``--prior``) carries from the closest earlier executor its policy, as for
every SB3 agent, and here also its ICM weights and its learned operators: the executor directory
keeps ``icm.pt`` and the imagination's transitions (``imagination.json``), which the new run's
learner replays before its first step (Q3). ``describe_executor`` says what was carried.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch

from surmount.envs.operator_mdp import ObservationSpec
from surmount.errors import UnknownNameError, ValidationError
from surmount.io import atomic_write_json, atomic_write_text
from surmount.learning.agents.hygoal import HERConfig
from surmount.learning.agents.sb3 import Recipe, SACConfig, SB3Agent, sb3_agent
from surmount.learning.grid_machine import GoalGrid, GridPlanRewardMachine
from surmount.learning.icm import ICM, CuriosityReward, ICMCallback, ICMConfig, ICMTrainer
from surmount.learning.imagination import imagination_for
from surmount.learning.operators import LearnerConfig
from surmount.learning.reward_machine import PlanMachineConfig

SCHEDULES = ("faithful", "frequent")


@dataclass(frozen=True)
class PRMICMConfig(SACConfig):
    """SAC (§10) with the paper runs' ``learning_starts`` (§6.1), and the ICM and machine settings."""

    learning_starts: int = 1000
    icm_schedule: str = "faithful"
    """``faithful`` (every 1 000 steps, 1 000 samples, a fresh Adam; §6.2) or ``frequent``."""
    icm_eta: float = 10.0
    """η of the intrinsic reward (the original's ``--small_icm_ratio``: 1.0)."""
    prm_monotonic: bool = True
    """The machine advances monotonically (Q11); False: the original's first match (quirk 6)."""
    imagination_assign_jumps: bool = True
    """The learner turns a fluent's jump of more than one cell into ``(assign f v)``
    (``LearnerConfig.assign_jumps``); False: the original, which drops jumps (§6.3)."""
    imagination_landmarks: bool = False
    """The imagination remembers where it saw the static landmarks and, while the detector is
    blinded, reads the gripper's distances to them from its own pose (``Imagination.landmarks``;
    Light-off's light-on operator gets its place). False: the original's blinded reading."""
    imagination_expansions: int = 300
    """Search budget of one imagined plan (A* expansions: the same on every machine, so runs
    resume exactly; the original gave Metric-FF 30 s)."""

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.icm_schedule not in SCHEDULES:
            raise UnknownNameError("icm_schedule", self.icm_schedule, SCHEDULES)
        if self.icm_eta < 0 or self.imagination_expansions < 1:
            raise ValidationError("icm_eta must be >= 0 and imagination_expansions >= 1")


def _with_machine(env: Any, agent: Any) -> Any:
    c = agent.config
    return attach_plan_machine(
        env,
        agent,
        c.imagination_assign_jumps,
        c.imagination_expansions,
        c.prm_monotonic,
        landmarks=c.imagination_landmarks,
    )


def _with_her_machine(env: Any, agent: Any) -> Any:
    c = agent.config
    return attach_plan_machine(
        env,
        agent,
        c.imagination_assign_jumps,
        c.imagination_expansions,
        c.prm_monotonic,
        her=True,
        landmarks=c.imagination_landmarks,
    )


def attach_plan_machine(
    env: Any,
    agent: Any,
    assign_jumps: bool = True,
    expansions: int = 300,
    monotonic: bool = True,
    her: bool = False,
    landmarks: bool = False,
) -> Any:
    """Wrap ``env`` in the plan reward machine of imagined plans; the agent keeps the
    imagination and the machine as ``agent.imagination`` and ``agent.machine``. ``her``: ``env``
    has symbolic goals, and a relabelled goal is rewarded by its own machine (``prm_her``)."""

    ctx, core = agent.context, env.unwrapped
    agent.imagination = imagination_for(
        ctx.family,
        core.world,
        ctx.operator,
        learner_config=LearnerConfig(assign_jumps=assign_jumps),
        max_expanded=expansions,
        landmarks=landmarks,
    )
    detector = core.world.detector
    goals = GoalGrid(core.encoding, detector.table, detector.atoms, agent.imagination.grid) if her else None
    agent.machine = GridPlanRewardMachine(
        env,
        agent.imagination,
        lambda: core.world.detector,
        PlanMachineConfig(monotonic=monotonic, her=her),
        goals=goals,
    )
    return agent.machine


def _with_curiosity(env: Any, agent: Any) -> Any:
    obs_dim = int(np.prod(env.observation_space.shape))
    act_dim = int(np.prod(env.action_space.shape))
    config = ICMConfig.schedule(agent.config.icm_schedule, eta=agent.config.icm_eta)
    agent.icm = ICM(obs_dim, act_dim, config, seed=agent.context.seed)
    agent.icm_trainer = ICMTrainer(agent.icm, seed=agent.context.seed)
    return CuriosityReward(env, agent.icm)


class PRMICMAgent(SB3Agent):
    """SAC with the recipe's reward terms; checkpoints hold the ICM and the learned model too."""

    Config = PRMICMConfig

    def __init__(self, config: PRMICMConfig, context):
        super().__init__(config, context)
        self.imagination: Any = None
        self.machine: Any = None
        self.icm: Any = None
        self.icm_trainer: Any = None
        self.transferred: dict[str, Any] | None = None

    def callbacks(self) -> list[Any]:
        return [ICMCallback(self.icm_trainer)] if self.icm_trainer is not None else []

    def save(self, path: Path) -> None:
        super().save(path)
        state: dict[str, Any] = {}
        if self.icm is not None:
            self.icm.save(path / "icm.pt")
            state["icm_rng"] = self.icm_trainer.rng.bit_generator.state
            opt = self.icm_trainer.optimizer
            if opt is not None and not self.icm.config.fresh_optimizer:
                torch.save(opt.state_dict(), path / "icm_optimizer.pt")
        if self.imagination is not None:
            self.imagination.save(path / "imagination.json")
            state["machine"] = self.machine.to_json()
        atomic_write_json(path / "prm_icm.json", state)

    def load(self, path: Path) -> None:
        super().load(path)
        state = json.loads((path / "prm_icm.json").read_text())
        if self.icm is not None:
            # Weights into the existing module: building a new one would draw from torch's
            # generator, which super().load just restored.
            self.icm.load_state_dict(torch.load(path / "icm.pt", weights_only=True))
            self.icm.updates = int(json.loads((path / "icm.json").read_text())["updates"])
            self.icm_trainer.rng.bit_generator.state = state["icm_rng"]
            if (path / "icm_optimizer.pt").exists():
                opt = torch.optim.Adam(self.icm.parameters(), lr=self.icm.config.lr)
                opt.load_state_dict(torch.load(path / "icm_optimizer.pt", weights_only=True))
                self.icm_trainer._optimizer = opt
        if self.imagination is not None:
            self.imagination.load(path / "imagination.json")
            self.machine.load_json(state["machine"], self.context.task)

    def save_executor(self, path: Path) -> None:
        super().save_executor(path)
        if self.icm is not None:  # what a transfer carries to the next novelty
            self.icm.save(path / "icm.pt")
        if self.imagination is not None:  # the learned operators, as plain PDDL (STYLE habit 7)
            self.imagination.save(path / "imagination.json")
            text = self.imagination.domain_pddl()
            (path / "learned_domain.pddl").write_text(text)
            atomic_write_text(self.context.out / "learned_domain.pddl", text)  # kept with the run's results

    def warm_start(self, executor) -> None:
        """The policy (``SB3Agent.warm_start``), then the prior's ICM weights and learned operators
        where its directory has them (an executor of ``sac`` has neither: the policy alone)."""

        super().warm_start(executor)
        source = executor.meta.get("path")
        if source is None:
            return
        carried = ["policy"]
        if self.icm is not None and (Path(source) / "icm.pt").exists():
            prior = ICM.load(Path(source) / "icm.pt")
            if (prior.obs_dim, prior.action_dim) != (self.icm.obs_dim, self.icm.action_dim):
                raise ValidationError(
                    f"cannot warm start the ICM from {executor.name!r}: it was trained on "
                    f"{prior.obs_dim}-D observations and {prior.action_dim}-D actions, this one on "
                    f"{self.icm.obs_dim} and {self.icm.action_dim}"
                )
            self.icm.load_state_dict(prior.state_dict())
            carried.append("icm")
        if self.imagination is not None and (Path(source) / "imagination.json").exists():
            self.imagination.load(Path(source) / "imagination.json")
            carried.append("operators")
        self.transferred = {"from": executor.name, "parts": carried}

    def describe_executor(self) -> dict[str, Any]:
        out = super().describe_executor()
        if self.imagination is not None:
            out["imagination"] = {
                "operators": len(self.imagination.learner.operators),
                "transitions": len(self.imagination.history),
                "plans": self.imagination.plans,
            }
        if self.transferred is not None:
            out["transferred"] = self.transferred
        return out


@dataclass(frozen=True)
class PRMHERConfig(PRMICMConfig, HERConfig):
    """``prm_her``: PRM&ICM's machine settings and HER's (future strategy, 4 goals)."""


_AUGMENTED = ObservationSpec(augment_detector=True)

PRMICM = sb3_agent(
    "prm_icm",
    "PRM&ICM (§6.1): sac_augmented with the plan reward machine of imagined plans and ICM curiosity",
    Recipe(_AUGMENTED, success="env", wrappers=(_with_machine, _with_curiosity)),
    PRMICMConfig,
    PRMICMAgent,
)
ICMOnly = sb3_agent(
    "icm",
    "ablation of prm_icm: sac_augmented with ICM curiosity only",
    Recipe(_AUGMENTED, success="env", wrappers=(_with_curiosity,)),
    PRMICMConfig,
    PRMICMAgent,
)
PRMOnly = sb3_agent(
    "prm",
    "ablation of prm_icm: sac_augmented with the plan reward machine of imagined plans only",
    Recipe(_AUGMENTED, success="env", wrappers=(_with_machine,)),
    PRMICMConfig,
    PRMICMAgent,
)
PRMHER = sb3_agent(
    "prm_her",
    "the original's --prm_her: sac_augmented + HER on symbolic goals, with the plan reward machine "
    "of imagined plans; a relabelled goal is rewarded by the machine of its own imagined plan",
    Recipe(
        ObservationSpec(goals="symbolic", augment_detector=True),
        success="env",
        her=True,
        wrappers=(_with_her_machine,),
    ),
    PRMHERConfig,
    PRMICMAgent,
)
