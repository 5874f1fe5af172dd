"""Stage 3 of the unified agent: a residual SAC policy on top of an executor the agent has."""

from __future__ import annotations

import numpy as np
import pytest

from surmount.envs import family
from surmount.learning.agents import AdaptContext
from surmount.learning.agents.residual import ResidualAgent, ResidualConfig
from tests.families.pointrooms import adapt_context, register

register()
SMALL = {"net_arch": (32, 32), "buffer_size": 5000, "batch_size": 32, "max_episode_steps": 15}


def _agent(tmp_path, base_params: dict) -> ResidualAgent:
    ctx = adapt_context("Mirror", tmp_path)
    agent = ResidualAgent(ResidualConfig(**SMALL), ctx)
    agent.base_params = base_params
    agent.setup()
    return agent


@pytest.mark.parametrize("base", [{}, {"via": "button"}])
def test_the_residual_policy_starts_as_its_base_executor(tmp_path, base):
    agent = _agent(tmp_path, base)
    env, world = agent.env, agent.core.world
    env.reset(seed=3)
    op = agent.core._op
    learned, nominal = agent.executor("move/residual").policy, agent.make_base().policy
    learned.reset(world, op)
    nominal.reset(world, op)
    actions = 0
    for _ in range(10):
        a, b = learned.act(world), nominal.act(world)
        if not isinstance(b, np.ndarray):
            break
        b = agent.core.actions.to_world(agent.core.actions.from_world(np.clip(b, -1, 1)))
        np.testing.assert_allclose(a, b, atol=1e-6)
        world.step(a)
        actions += 1
    assert actions >= 5


def test_the_residual_wrapper_shows_the_base_action_and_adds_the_correction(tmp_path):
    agent = _agent(tmp_path, {})
    wrapper = agent.wrappers[-1]
    obs, _ = wrapper.reset(seed=1)
    n = wrapper.action_space.shape[0]
    assert obs.shape == wrapper.observation_space.shape
    np.testing.assert_allclose(obs[-n:], wrapper._b, atol=1e-6)  # the base action is observed
    before = agent.core.world.pos.copy()
    b = wrapper._b.copy()
    wrapper.step(-b / agent.config.residual_scale)  # a correction that cancels the base: no motion
    np.testing.assert_allclose(agent.core.world.pos, before, atol=1e-9)


def test_a_family_without_a_parametrised_executor_is_refused(tmp_path):
    from dataclasses import replace

    from surmount.errors import ValidationError

    fam = replace(family("PointRooms"), parametrised={})
    world = fam.world()
    op = world.task.ground_operator("move", "home", "goal", "r")
    ctx = AdaptContext(fam, op, world.detect(), None, 0, tmp_path, fam.world, world.task)
    with pytest.raises(ValidationError, match="parametrised executor of 'move'"):
        ResidualAgent(ResidualConfig(**SMALL), ctx).setup()


def test_unified_escalates_to_the_residual_and_breaks_the_mirror(tmp_path):
    """Mirror: no plan (discovery) and no via-point (search) helps a mirrored motor; stage 3's
    residual on the searched move learns it, the class is global, and the executor reloads."""
    from surmount.executors.store import load_executor
    from surmount.experiments.harness import AdaptConfig, run_adaptation

    residual = {**SMALL, "net_arch": [64, 64], "buffer_size": 20000, "batch_size": 64, "reward_success": 0.0}
    cfg = AdaptConfig(
        env="PointRooms",
        novelty="Mirror",
        agent="unified",
        seed=0,
        max_steps=6000,
        eval_every=500,
        eval_episodes=10,
        threshold=0.9,
        agent_params={"search_trials": 10, "residual_sac": residual},
    )
    s = run_adaptation(cfg, tmp_path / "run", progress=False)
    assert s["converged"] and s["stage_resolved"] == "residual" and s["novelty_class"] == "global", s
    assert s["steps_per_stage"]["search"] > 0 and s["steps_per_stage"]["residual"] > 0
    assert s["T_adapt"] == sum(s["steps_per_stage"].values())
    fam = family("PointRooms")
    x = load_executor(tmp_path / "run" / "executor", fam.world().task, fam)
    assert x.kind == "control" and x.meta["type"] == "residual"


def test_layer_norm_networks_train_and_the_executor_reloads(tmp_path):
    from surmount.executors.store import load_executor, save_executor
    from surmount.learning.nets import LayerNormReLU

    ctx = adapt_context("Mirror", tmp_path)
    agent = ResidualAgent(ResidualConfig(**SMALL, layer_norm=True, gradient_steps=2), ctx)
    agent.setup()
    assert any(isinstance(m, LayerNormReLU) for m in agent.model.critic.modules())
    agent.learn(60)
    x = agent.executor("move/residual")
    save_executor(x, tmp_path / "x")
    fam = family("PointRooms")
    y = load_executor(tmp_path / "x", fam.world().task, fam)
    assert any(isinstance(m, LayerNormReLU) for m in y.policy.model.modules())


def test_the_search_hands_over_when_its_steps_are_spent(tmp_path):
    """search_steps binds before search_trials: stage 3 starts once the search spent its steps."""
    from surmount.experiments.harness import AdaptConfig, run_adaptation

    residual = {**SMALL, "net_arch": [16, 16], "buffer_size": 2000, "batch_size": 16}
    cfg = AdaptConfig(
        env="PointRooms",
        novelty="Mirror",
        agent="unified",
        seed=0,
        max_steps=900,
        eval_every=900,
        eval_episodes=2,
        threshold=0.9,
        agent_params={"search_trials": 1000, "search_steps": 300, "residual_sac": residual},
    )
    s = run_adaptation(cfg, tmp_path / "run", progress=False)
    assert 300 <= s["steps_per_stage"]["search"] < 300 + 100
    assert s["steps_per_stage"]["residual"] > 0
    assert any("search trials" in str(e.get("outcome", "")) for e in s["story"]), s["story"]
    assert s["search"]["trials"] >= 1 and s["search"]["best_fitness"] <= 1.0
