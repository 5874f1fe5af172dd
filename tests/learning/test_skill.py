"""Learned skills (PPO over options) and the hierarchy's dispatch, on the fast PointRooms family.

The Gate's doorway opens once the robot has been in the button area; the skill chooses, every 5
steps, between the scripted *move* (straight to the destination; it gives up at the locked
doorway, as a car gives up when it crashes) and a policy that heads for the button. It must learn
to visit the button first."""

from __future__ import annotations

import json
from dataclasses import replace

import numpy as np
import pytest

from surmount.envs import family
from surmount.errors import UnknownNameError, ValidationError
from surmount.executors import Executor, ExecutorStatus, Option
from surmount.learning.agents.hierarchy import HierarchyAgent, HierarchyConfig
from surmount.learning.agents.skill import SkillAgent, SkillConfig
from tests.families import pointrooms
from tests.families.pointrooms import adapt_context, register

register()
SMALL = {"option_steps": 5, "max_episode_steps": 60, "n_steps": 32, "batch_size": 32, "gamma": 0.9}
"""gamma 0.9: from the button the destination is a few choices away, and the discount must make
waiting there cost (at 0.99 the deterministic policy stayed at the button for 6k steps)."""


class ToButton:
    """Heads for the button area (an option that alone never reaches the destination)."""

    def reset(self, world, operator) -> None:
        pass

    def act(self, world):
        return pointrooms._goto(world, np.array(pointrooms.AREAS["button"]), 0.0)


class Straight(pointrooms.MovePolicy):
    """The scripted move; gives up at the locked doorway."""

    def act(self, world):
        if world.locked and abs(world.pos[0] - 0.5) < 0.03:
            return None
        return super().act(world)


def _options(operator: str) -> list[Executor]:
    return [
        Executor("move/straight", "move", Straight(), max_steps=60),
        Executor("move/to-button", "move", ToButton(), max_steps=60),
    ]


def _context(tmp_path, novelty="Gate", options=_options):
    ctx = adapt_context(novelty, tmp_path)
    ctx.family = replace(ctx.family, skill_options=options)
    return ctx


def _success(executor, ctx, episodes=10) -> float:
    world = ctx.make_world()
    from surmount.agent import PlanningAgent
    from surmount.planning import make_planner

    wins = 0
    for e in range(episodes):
        world.reset(1000 + e)
        op, _ = PlanningAgent(world, ctx.family.make_library(), make_planner()).reach("move")
        wins += executor.execute(world, op, world.expected_effects(op)).succeeded
    return wins / episodes


def test_the_skill_learns_to_open_the_gate_first_and_its_executor_reloads(tmp_path):
    from surmount.executors.store import load_executor

    ctx = _context(tmp_path)
    ctx.seed = 1
    agent = SkillAgent(SkillConfig(**SMALL), ctx)
    agent.setup()
    before = _success(agent.executor("move/skill"), ctx)
    agent.learn(5000)
    assert agent.steps >= 5000
    skill = agent.executor("move/skill")
    assert skill.kind == "skill"
    assert before < 0.5 and _success(skill, ctx) == 1.0
    agent.save_executor(tmp_path / "executor")
    back = load_executor(tmp_path / "executor", ctx.task, ctx.family)
    assert back.kind == "skill" and _success(back, ctx) == 1.0
    # its result nests the options it chose, each run for at most option_steps
    world = ctx.make_world()
    from surmount.agent import PlanningAgent
    from surmount.planning import make_planner

    world.reset(7)
    op, _ = PlanningAgent(world, ctx.family.make_library(), make_planner()).reach("move")
    result = back.execute(world, op, world.expected_effects(op))
    names = [c.executor for c in result.children]
    assert result.succeeded and names[0] == "move/to-button" and names[-1] == "move/straight"
    assert all(c.steps <= SMALL["option_steps"] for c in result.children)
    assert result.steps == sum(c.steps for c in result.children)


def test_a_checkpoint_resumes_the_skill_exactly(tmp_path):
    def run(resume: bool) -> list[float]:
        ctx = _context(tmp_path / ("b" if resume else "a"))
        agent = SkillAgent(SkillConfig(**SMALL), ctx)
        agent.setup()
        agent.learn(400)
        if resume:
            agent.save(tmp_path / "ckpt")
            agent = SkillAgent(SkillConfig(**SMALL), ctx)
            agent.setup()
            agent.load(tmp_path / "ckpt")
        agent.learn(400)
        params = agent.model.policy.parameters_to_vector()
        return [agent.steps, *params[:20].tolist()]

    assert run(False) == run(True)


def test_an_option_that_gives_up_fails_the_episode_and_costs_the_rest_of_it(tmp_path):
    class GivesUp:
        def reset(self, world, operator) -> None:
            pass

        def act(self, world):
            return None

    ctx = _context(tmp_path, options=lambda op: [Executor("move/quits", "move", GivesUp())])
    agent = SkillAgent(SkillConfig(**SMALL), ctx)
    agent.setup()
    agent.env.reset(seed=0)
    _, reward, terminated, truncated, info = agent.env.step(0)
    assert terminated and not truncated and not info["is_success"]
    assert reward == pytest.approx(-1.0 * SMALL["max_episode_steps"] * SkillConfig().reward_scale)


def test_a_skill_fails_with_an_option_that_gives_up(tmp_path):
    ctx = _context(tmp_path)
    world = ctx.make_world()
    world.reset(0)
    from surmount.agent import PlanningAgent
    from surmount.planning import make_planner

    op, _ = PlanningAgent(world, ctx.family.make_library(), make_planner()).reach("move")

    class Stuck:
        def reset(self, world, operator) -> None:
            pass

        def act(self, world):
            return None

    stuck = Executor("move/stuck", "move", Stuck())

    class Skill:
        def reset(self, world, operator) -> None:
            self.calls = 0

        def act(self, world):
            self.calls += 1
            return Option(stuck, op, 5)

    policy = Skill()
    result = Executor("move/skill", "move", policy, kind="skill").execute(
        world, op, world.expected_effects(op)
    )
    assert result.status is ExecutorStatus.FAILED and policy.calls == 1
    assert "option move/stuck failed" in result.reason


def test_a_family_without_skill_options_is_refused(tmp_path):
    ctx = adapt_context("Gate", tmp_path)
    assert ctx.family.skill_options is None
    with pytest.raises(ValidationError, match="has no skill options"):
        SkillAgent(SkillConfig(**SMALL), ctx).setup()


@pytest.mark.parametrize(
    ("novelty", "locality", "learner"),
    [("Gate", "local", "skill"), ("Mirror", "global", "residual"), ("Gate+Mirror", "global", "residual")],
)
def test_the_hierarchy_dispatches_on_the_given_class(tmp_path, novelty, locality, learner):
    """Local (one novelty, labelled local): a new skill; global, or several novelties (the
    original's len(novelty_list) > 1): a new control executor."""
    ctx = _context(tmp_path, novelty=novelty)
    agent = HierarchyAgent(HierarchyConfig(**SMALL, locality="label"), ctx)
    assert (agent.locality, agent.inner.name) == (locality, learner)
    forced = HierarchyAgent(HierarchyConfig(**SMALL, locality="global", control_learner="sac"), ctx)
    assert (forced.locality, forced.inner.name) == ("global", "sac")


@pytest.mark.parametrize(
    ("novelty", "locality", "learner"),
    [("Gate", "local", "skill"), ("Mirror", "global", "residual"), ("Gate+Mirror", "escalate", "skill")],
)
def test_locality_parts_gives_a_composite_with_a_local_part_a_skill_first(
    tmp_path, novelty, locality, learner
):
    agent = HierarchyAgent(HierarchyConfig(**SMALL), _context(tmp_path, novelty=novelty))  # the default
    assert (agent.locality, agent.inner.name) == (locality, learner)


def test_locality_parts_gives_a_composite_a_control_on_a_family_without_skill_options(tmp_path):
    ctx = adapt_context("Gate+Mirror", tmp_path)
    assert ctx.family.skill_options is None
    assert HierarchyAgent(HierarchyConfig(**SMALL), ctx).locality == "global"  # as under label


def test_escalate_hands_the_run_to_a_control_after_an_evaluation_below_the_threshold(tmp_path):
    ctx = _context(tmp_path, novelty="Gate+Mirror")
    config = HierarchyConfig(**SMALL, locality="escalate", escalate_on="steps", escalate_after=300)
    agent = HierarchyAgent(config, ctx)
    agent.setup()
    agent.learn(50)  # a slice takes its steps exactly (the option under way is cut at its end)
    assert agent.steps == 50
    agent.evaluated(0.0, False)  # too early: fewer than escalate_after skill steps
    agent.learn(250)
    assert agent.inner.name == "skill" and agent.steps == 300
    agent.evaluated(1.0, True)  # met: the skill stays
    agent.learn(10)
    assert agent.inner.name == "skill"
    agent.evaluated(0.0, False)
    # the executor the evaluation measured stays until the next slice
    assert agent.executor("move/h").kind == "skill" and agent.inner.name == "skill"
    skill_steps = agent.steps
    seen: list[int] = []
    agent.learn(80, lambda n, metrics: seen.append(n) or True)
    assert agent.inner.name == "residual" and agent.skill_steps == skill_steps
    assert agent.steps == skill_steps + agent.inner.steps >= skill_steps + 80
    assert seen[0] == skill_steps + 1 and seen[-1] == agent.steps  # the harness counts on
    assert agent.executor("move/h").kind == "control"
    run = agent.describe_run()
    assert (run["locality"], run["learner"], run["escalated_after"]) == ("global", "residual", skill_steps)
    agent.evaluated(0.0, False)  # once escalated, it stays the control
    agent.learn(10)
    assert agent.inner.name == "residual"
    agent.close()


def test_escalate_on_where_escalates_once_most_failures_are_elsewhere(tmp_path):
    ctx = _context(tmp_path, novelty="Gate+Mirror")
    config = HierarchyConfig(**SMALL, locality="escalate", escalate_on="where", escalate_after=10_000)
    agent = HierarchyAgent(config, ctx)
    agent.setup()
    agent.evaluated(0.0, False, 0.0)  # the pre-novelty agent's evaluation (no skill step yet)
    agent.learn(50)
    agent.evaluated(0.0, False, 0.5)  # half failed where the skill applies: it goes on learning
    agent.learn(50)
    assert agent.inner.name == "skill"
    agent.evaluated(0.0, False, 0.2)  # most failed elsewhere, long before escalate_after
    agent.learn(50)
    assert agent.inner.name == "residual"
    assert agent.describe_run()["skill_failures_where"] == [0.5, 0.2]
    agent.close()
    with pytest.raises(UnknownNameError, match="unknown escalate_on 'there'"):
        HierarchyConfig(escalate_on="there")


def _hierarchy_run(**params):
    from surmount.experiments.harness import AdaptConfig

    return AdaptConfig(
        env="PointRooms",
        novelty="Gate+Mirror",
        agent="hierarchy",
        max_steps=300,
        eval_every=100,
        eval_episodes=2,
        threshold=0.9,
        stop_at_convergence=False,
        agent_params={**SMALL, "locality": "parts", "escalate_on": "steps", "escalate_after": 100, **params},
    )


@pytest.fixture
def pointrooms_with_options(monkeypatch):
    """PointRooms as the harness builds it, with the test's skill options."""
    import importlib

    families = importlib.import_module("surmount.envs.family")  # the package exports family()
    built = family("PointRooms")
    monkeypatch.setitem(families._BUILT, "pointrooms", replace(built, skill_options=_options))


def test_an_escalated_run_through_the_harness_resumes_exactly(tmp_path, monkeypatch, pointrooms_with_options):
    """Cut after the first checkpoint (the escalation asked, not done) and after the second (done)."""
    from surmount.experiments import harness
    from surmount.experiments.harness import run_adaptation
    from tests.resume import rows

    summary = run_adaptation(_hierarchy_run(), tmp_path / "a", progress=False)
    assert (summary["locality"], summary["learner"]) == ("global", "residual")
    assert summary["escalated_after"] >= 100
    assert [int(r["steps"]) for r in rows(tmp_path / "a")][-1] >= 300
    saved = harness._Adaptation._checkpoint
    for n in (1, 2):
        calls = []

        def cut(self, agent, n=n, calls=calls):
            saved(self, agent)
            calls.append(agent.steps)
            if len(calls) == n:
                raise KeyboardInterrupt

        monkeypatch.setattr(harness._Adaptation, "_checkpoint", cut)
        with pytest.raises(KeyboardInterrupt):
            run_adaptation(_hierarchy_run(), tmp_path / str(n), progress=False)
        monkeypatch.setattr(harness._Adaptation, "_checkpoint", saved)
        again = run_adaptation(_hierarchy_run(), tmp_path / str(n), progress=False)
        assert rows(tmp_path / "a") == rows(tmp_path / str(n)), n
        assert again["escalated_after"] == summary["escalated_after"]


def test_the_hierarchy_needs_a_label_or_a_forced_class(tmp_path):
    ctx = _context(tmp_path)
    ctx.novelty_label = None
    for locality in ("label", "parts"):
        with pytest.raises(ValidationError, match=f"locality={locality} needs the novelty's label"):
            HierarchyAgent(HierarchyConfig(**SMALL, locality=locality), ctx)
    with pytest.raises(
        UnknownNameError, match="unknown locality 'somewhere'. Known: escalate, global, label"
    ):
        HierarchyConfig(locality="somewhere")
    with pytest.raises(ValidationError, match="escalate_after must be >= 1"):
        HierarchyConfig(locality="escalate", escalate_after=0)


def test_the_hierarchy_through_the_harness_writes_its_class(tmp_path):
    from surmount.experiments.harness import AdaptConfig, run_adaptation

    family("PointRooms")  # registered
    cfg = AdaptConfig(
        env="PointRooms",
        novelty="Mirror",
        agent="hierarchy",
        max_steps=200,
        eval_every=100,
        eval_episodes=2,
        agent_params={**SMALL},
    )
    run_adaptation(cfg, tmp_path / "run", progress=False)
    summary = json.loads((tmp_path / "run" / "summary.json").read_text())
    assert (summary["locality"], summary["learner"]) == ("global", "residual")
    assert summary["correction"] == "action"  # auto: PointRooms' executor cannot be retuned
    sidecar = json.loads((tmp_path / "run" / "executor" / "agent.json").read_text())
    assert sidecar["agent"] == "hierarchy" and sidecar["learner"] == "residual"
