"""The nested hierarchy's dispatch (seed §IV-A, prior-work-notes §7.4): a new skill for a local
novelty, a new control for a global one.

**The hierarchy** (``hierarchy``): the paper's dispatch by the novelty's *given* class (§7.4, quirk
4 fixed; ``locality=label``, the faithful setting): a local novelty (a single novelty labelled
local) gets a new skill, a global one (one labelled global, or several together: the original's
``len(novelty_list) > 1``) a new control executor. The default, ``locality=parts``, dispatches a
single novelty the same way and gives a composite with a local part a skill first (below). The
control executor is the residual SAC on the operator's pre-novelty executor (:mod:`.residual`):
it starts as that executor, which is what "warm-started from the closest one" gives when the
pre-novelty executors are scripted; ``control_learner=sac`` trains plain SAC from scratch instead.
``locality=local|global`` overrides the label; the ``unified`` agent finds the class by itself.

**Escalation** (``locality=escalate``, or ``parts`` for a label of several novelties with a local
one among them): a skill first, the cheaper repair; once an evaluation after ``escalate_after``
skill steps misses the run's threshold, a control for the rest of the run. The original's rule
calls every composite global, but a composite's global part need not break the plan: under
Driving's Obstacle+Mist the skill over the lane options converges as it does under Obstacle (the
skill does not read the sensor that Mist shortens), while the control, whose pass reads that
sensor, seldom does. By default (``escalate_on=where``) the skill escalates as soon as most of
an evaluation's failures began elsewhere than where it applies, and at ``escalate_after`` (5 000)
skill steps at the latest: on Driving's composites this converged in 8 of 14 runs against 4 of
14 under ``label`` (BENCHMARKS.md, "A skill first for a composite novelty").
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field, fields, replace
from pathlib import Path
from typing import Any

from surmount.errors import UnknownNameError, ValidationError
from surmount.io import atomic_write_json
from surmount.learning.agents.base import AdaptationAgent, AdaptContext, StepCallback, register_agent
from surmount.learning.agents.residual import ResidualAgent, ResidualConfig
from surmount.learning.agents.sb3 import SACAgent, SACConfig
from surmount.learning.agents.skill import SkillAgent, SkillConfig
from surmount.novelties import parse_novelty_spec

LOCALITIES = ("label", "local", "global", "escalate", "parts")
CONTROL_LEARNERS = ("residual", "sac")
CONTROL_INITIATIONS = ("everywhere", "failure")
ESCALATE_ON = ("steps", "where")


@dataclass(frozen=True)
class ControlConfig(ResidualConfig):
    """The global branch's residual SAC on the pre-novelty executor: a :class:`ResidualConfig`
    whose defaults are the hierarchy's (``--set control.gamma=0.999`` sets one of them)."""

    operators: str = "family"
    """One control for every operator with a parametrised executor (a global novelty changes the
    dynamics under each); ``failed``, the failed operator's alone (the first version)."""
    end_on_give_up: bool = True
    """Its episodes end as failures when its base executor gives up; False: the first version."""
    correction: str = "auto"
    """``parameters`` where the family's parametrised executors can be retuned every step
    (Driving's controller: its speeds, throttle gain and ``pass_offset``) and ``action``
    elsewhere; ``action``: the first version (a control over primitive actions)."""


@dataclass(frozen=True)
class HierarchyConfig(SkillConfig):
    """The skill's settings (the local branch) and how the class is chosen."""

    locality: str = "parts"
    """``label``: the novelty's given class (the paper's); ``local`` / ``global``: forced;
    ``escalate``: a skill first, and a control once an evaluation after ``escalate_after`` skill
    steps misses the run's threshold (the class found by trying, without the label); ``parts``:
    each part of the label, a single novelty by its class, several of them with a local part
    ``escalate`` (the local part may be all that breaks the plan: under Obstacle+Mist the skill
    alone converges), several global ones ``global``; on a family without skill options a
    composite is ``global``, as under ``label``. ``parts`` is the default; the paper's faithful setting is
    ``label``."""
    escalate_after: int = 5000
    """With ``escalate`` and ``escalate_on=steps``: the skill steps before an evaluation below
    the threshold hands the run to a control (measured with 2000: two evaluations; on Driving
    the skill of Obstacle+Mist met 0.9 at its first evaluation in four seeds, but needed 3.6k and
    4.2k steps in the other two). With ``escalate_on=where``: the skill's cap."""
    escalate_on: str = "where"
    """With ``escalate``: ``steps``, a missed evaluation escalates once the skill has had
    ``escalate_after`` steps; ``where``, it escalates as soon as fewer than half of its failed
    episodes failed where the skill applies (the failed operator, its I): the others failed
    elsewhere in the task, which the skill's options do not reach; ``escalate_after`` is then
    the skill's cap."""
    control: ControlConfig = field(default_factory=ControlConfig)
    """The global branch's residual (its ``tune``, ``gamma``, ``initial_log_std``, ...; see
    :class:`ControlConfig`). With ``control_learner=sac`` it has no effect."""
    control_learner: str = "residual"
    """The global branch: ``residual`` (SAC on the pre-novelty executor, :attr:`control`) or
    ``sac`` (from scratch)."""
    control_initiation: str = "everywhere"
    """I of the global control: ``everywhere`` (a global novelty is not of one place; the
    original's global learner reset at random places) or ``failure`` (where the impasse was, as
    a local skill's; the first version)."""

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.locality not in LOCALITIES:
            raise UnknownNameError("locality", self.locality, LOCALITIES)
        if self.escalate_after < 1:
            raise ValidationError(f"escalate_after must be >= 1 skill steps, got {self.escalate_after}")
        if self.escalate_on not in ESCALATE_ON:
            raise UnknownNameError("escalate_on", self.escalate_on, ESCALATE_ON)
        if self.control_learner not in CONTROL_LEARNERS:
            raise UnknownNameError("control_learner", self.control_learner, CONTROL_LEARNERS)
        if self.control_initiation not in CONTROL_INITIATIONS:
            raise UnknownNameError("control_initiation", self.control_initiation, CONTROL_INITIATIONS)


def given_locality(label: str | None, family: Any, setting: str = "label") -> str:
    """The class the novelty's label gives (§7.4): local iff one novelty, labelled local. With
    ``setting="parts"``, several novelties with a local one among them give ``escalate`` (on a
    family with skill options)."""
    if not label:
        raise ValidationError(
            f"locality={setting} needs the novelty's label; this run has none (set locality=local, global or escalate)"
        )
    classes = parse_novelty_spec(label, family.name)
    composite_with_local = len(classes) > 1 and any(c.local for c in classes)
    if setting == "parts" and composite_with_local and family.skill_options is not None:
        return "escalate"
    return "local" if len(classes) == 1 and classes[0].local else "global"


def _locality(config: HierarchyConfig, label: str | None, family: Any) -> str:
    """``local``, ``global`` or ``escalate`` (a skill first, then a control)."""
    if config.locality in ("label", "parts"):
        return given_locality(label, family, config.locality)
    return config.locality


@register_agent(
    "hierarchy", "nested hierarchy: a new skill for a local novelty, a new control for a global one (§IV-A)"
)
class HierarchyAgent(AdaptationAgent):
    """See the module docstring; everything but the choice is the chosen learner's.

    With ``locality=escalate`` (or ``parts`` on a composite label with a local part) the skill
    learns first; once the harness tells of an evaluation below its threshold after
    ``escalate_after`` skill steps, the next slice drops the skill and trains a control (the
    global branch) for the rest of the run. :attr:`steps` counts both: the skill's steps, then the
    control's. The switch waits for the next :meth:`learn`, so that a run whose last evaluation
    missed keeps, as its executor, the skill that evaluation measured."""

    name = "hierarchy"
    Config = HierarchyConfig
    config: HierarchyConfig

    def __init__(self, config: HierarchyConfig, context: AdaptContext):
        super().__init__(config, context)
        self.locality = _locality(config, context.novelty_label, context.family)
        self.skill_steps: int | None = None
        """The skill's steps when the run escalated to a control (None: it did not)."""
        self._escalate = False
        """An evaluation asked to escalate; the next slice does."""
        self._source: Any = None
        self.failures_where: list[float | None] = []
        """Per evaluation of the skill: the share of its failed episodes that failed where it applies."""
        self.inner: AdaptationAgent = self._control() if self.locality == "global" else self._skill()

    def _skill(self) -> AdaptationAgent:
        c = self.config
        return SkillAgent(
            SkillConfig(**{f.name: getattr(c, f.name) for f in fields(SkillConfig)}), self.context
        )

    def _control(self) -> AdaptationAgent:
        c, context = self.config, self.context
        if c.control_initiation == "everywhere":
            context = replace(context, initiation=None)
        if c.control_learner == "sac":
            return SACAgent(
                SACConfig(learning_starts=1000, buffer_size=200_000, net_arch=(256, 256)), context
            )
        return ResidualAgent(c.control, context)

    @classmethod
    def check(cls, config: Any, family: Any, novelty: str) -> None:
        locality = _locality(config, novelty, family)
        if locality in ("local", "escalate"):
            SkillAgent.check(config, family, novelty)
        if locality != "local" and config.control_learner == "residual":
            ResidualAgent.check(config.control, family, novelty)

    def setup(self) -> None:
        self.inner.setup()

    def evaluated(self, success_rate: float, met: bool, failures_where: float | None = None) -> None:
        if self.locality != "escalate" or self.skill_steps is not None or self.inner.steps == 0:
            return
        self.failures_where.append(failures_where)
        if met:
            return
        c = self.config
        elsewhere = c.escalate_on == "where" and failures_where is not None and failures_where < 0.5
        if elsewhere or self.inner.steps >= c.escalate_after:
            self._escalate = True

    def _to_control(self) -> None:
        """Drop the skill; a control (set up, and warm-started from the run's prior executor
        where that is a control) learns from here."""
        self.skill_steps, self._escalate = self.inner.steps, False
        self.inner.close()
        self.inner = self._control()
        self.inner.setup()
        if self._source is not None and self._source.kind != "skill":
            self.inner.warm_start(self._source)

    def learn(self, steps: int, callback: StepCallback | None = None) -> None:
        if self._escalate:
            self._to_control()
        if self.skill_steps is None or callback is None:
            self.inner.learn(steps, callback)
            return
        before, outer = self.skill_steps, callback
        self.inner.learn(steps, lambda n, metrics: outer(before + n, metrics))

    @property
    def steps(self) -> int:
        return self.inner.steps + (self.skill_steps or 0)

    def executor(self, name: str):
        return self.inner.executor(name)

    def warm_start(self, executor) -> None:
        self._source = executor
        self.inner.warm_start(executor)

    def describe_run(self) -> dict[str, Any]:
        """The class the run ended with (``locality``: ``local``, the skill, or ``global``, a
        control), and with ``escalate`` the skill steps it escalated after."""
        locality = self.locality
        if locality == "escalate":
            locality = "local" if self.skill_steps is None else "global"
        out: dict[str, Any] = {"locality": locality, "learner": self.inner.name}
        if self.locality == "escalate":
            out["escalated_after"] = self.skill_steps
            out["skill_failures_where"] = self.failures_where
        correction = getattr(self.inner.config, "correction", None)
        if correction is not None:  # the global residual: what its policy outputs
            out["correction"] = correction
        inner = getattr(self.inner, "describe_run", None)
        return {**out, **(inner() if inner is not None else {})}

    def save(self, path: Path) -> None:
        self.inner.save(path)
        state = {"skill_steps": self.skill_steps, "escalate": self._escalate}  # + describe_run's
        atomic_write_json(path / "hierarchy.json", {**self.describe_run(), **state})

    def load(self, path: Path) -> None:
        state = json.loads((path / "hierarchy.json").read_text())
        if state.get("skill_steps") is not None and self.skill_steps is None:
            self._to_control()  # the checkpoint is the control's
            self.skill_steps = int(state["skill_steps"])
        self._escalate = bool(state.get("escalate", False))
        self.failures_where = list(state.get("skill_failures_where") or [])
        self.inner.load(path)

    def save_executor(self, path: Path) -> None:
        """The chosen learner's executor (its sidecar names that learner, which reads it back)."""
        self.inner.save_executor(path)
        atomic_write_json(path / "agent.json", {"agent": self.name, **self.describe_run()})

    def close(self) -> None:
        self.inner.close()
