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


def test_the_progress_reward_pays_the_base_executors_progress_along_its_reference(tmp_path):
    from surmount.errors import ValidationError
    from surmount.learning.agents.residual import ResidualAction

    agent = _agent(tmp_path, {})
    inner = agent.wrappers[-1].env  # the operator MDP under the residual wrapper

    class Progressing:  # the base's policy, with a progress it reports: 0.1 more at every step
        def __init__(self, policy):
            self.policy, self.p = policy, 0.0

        def reset(self, world, operator):
            self.policy.reset(world, operator)
            self.p = 0.0

        def act(self, world):
            self.p += 0.1
            return self.policy.act(world)

        def progress(self, world):
            return self.p

    def make_base(name=None):
        base = agent.make_base(name)
        base.policy = Progressing(base.policy)
        return base

    paid = ResidualAction(inner, make_base, 2.0, progress_reward=50.0)
    plain = ResidualAction(inner, agent.make_base, 2.0)
    rewards = {}
    for name, env in (("paid", paid), ("plain", plain)):
        env.reset(seed=4)
        rewards[name] = env.step(np.zeros(env.action_space.shape))[1]
    assert rewards["paid"] == pytest.approx(rewards["plain"] + 50.0 * 0.1)
    with pytest.raises(ValidationError, match="progress_reward must be >= 0"):
        ResidualConfig(progress_reward=-1.0)


def test_the_observation_smoothing_averages_what_the_policy_reads_in_training_and_deployed(tmp_path):
    from surmount.errors import ValidationError
    from surmount.learning.agents.residual import ResidualAction, Smoother

    f = Smoother(0.75)
    np.testing.assert_allclose(f(np.array([4.0])), [4.0])  # starts at the first reading
    np.testing.assert_allclose(f(np.array([0.0])), [3.0])
    f.reset()
    np.testing.assert_allclose(f(np.array([8.0])), [8.0])
    agent = _agent(tmp_path, {})
    inner = agent.wrappers[-1].env
    smooth = ResidualAction(inner, agent.make_base, 2.0, smoothing=0.5)

    def raw():  # what the policy would read unsmoothed
        return np.concatenate([agent.core.observation(), smooth._hot, smooth._b])

    first, _ = smooth.reset(seed=5)
    np.testing.assert_allclose(first, raw(), atol=1e-6)
    second = smooth.step(np.zeros(smooth.action_space.shape))[0]
    np.testing.assert_allclose(second, 0.5 * first + 0.5 * raw(), atol=1e-5)
    assert not np.allclose(second, raw(), atol=1e-4)  # it moved, and the average lags
    with pytest.raises(ValidationError, match=r"obs_smoothing must be in \[0, 1\)"):
        ResidualConfig(obs_smoothing=1.0)
    # the executor reads what training read: its policy smooths with the run's α
    smoothed = ResidualAgent(
        ResidualConfig(**SMALL, obs_smoothing=0.5), adapt_context("Mirror", tmp_path / "b")
    )
    smoothed.setup()
    assert smoothed.executor("move/residual").policy.smooth.alpha == 0.5


def test_the_reading_stack_shows_the_last_readings_newest_first_in_training_and_deployed(tmp_path):
    from surmount.errors import ValidationError
    from surmount.learning.agents.residual import Reader, ResidualAction

    r = Reader(stack=3)
    np.testing.assert_allclose(r(np.array([1.0, 2.0])), [1, 2, 1, 2, 1, 2])  # the first, repeated
    np.testing.assert_allclose(r(np.array([3.0, 4.0])), [3, 4, 1, 2, 1, 2])
    np.testing.assert_allclose(r(np.array([5.0, 6.0])), [5, 6, 3, 4, 1, 2])
    np.testing.assert_allclose(r(np.array([7.0, 8.0])), [7, 8, 5, 6, 3, 4])  # the oldest drops out
    r.reset()
    np.testing.assert_allclose(r(np.array([0.0, 9.0])), [0, 9, 0, 9, 0, 9])
    both = Reader(alpha=0.5, stack=2)  # the stack holds the averages
    both(np.array([4.0]))
    np.testing.assert_allclose(both(np.array([0.0])), [2.0, 4.0])
    agent = _agent(tmp_path, {})
    inner = agent.wrappers[-1].env
    one = agent.wrappers[-1].observation_space.shape[0]
    stacked = ResidualAction(inner, agent.make_base, 2.0, stack=3)
    assert stacked.observation_space.shape == (3 * one,)
    first, _ = stacked.reset(seed=5)
    assert stacked.observation_space.contains(first)
    np.testing.assert_allclose(first[:one], first[one : 2 * one])
    second = stacked.step(np.zeros(stacked.action_space.shape))[0]
    np.testing.assert_allclose(second[one : 2 * one], first[:one])  # the last reading moved back
    assert not np.allclose(second[:one], first[:one], atol=1e-4)
    with pytest.raises(ValidationError, match="obs_stack must be >= 1"):
        ResidualConfig(obs_stack=0)
    # the deployed executor reads the same stack: its model takes it, step after step
    deep = ResidualAgent(ResidualConfig(**SMALL, obs_stack=3), adapt_context("Mirror", tmp_path / "b"))
    deep.setup()
    assert deep.wrappers[-1].observation_space.shape == (3 * one,)
    policy = deep.executor("move/residual").policy
    world = deep.core.world
    policy.reset(world, deep.core._op)
    for _ in range(3):
        assert policy.act(world).shape == (world.action_dim,)
    assert len(policy.smooth.recent) == 3
    from surmount.executors.store import load_executor, save_executor

    save_executor(deep.executor("move/residual"), tmp_path / "x")  # and so does a reloaded one
    fam = family("PointRooms")
    again = load_executor(tmp_path / "x", fam.world().task, fam).policy
    assert again.smooth.stack == 3


def test_the_base_action_can_be_left_out_of_what_the_policy_reads(tmp_path):
    blind = ResidualAgent(ResidualConfig(**SMALL, observe_base=False), adapt_context("Mirror", tmp_path))
    blind.setup()
    wrapper = blind.wrappers[-1]
    inner = wrapper.env.observation_space.shape[0]
    assert wrapper.observation_space.shape == (inner,)  # one operator: no one-hot, no base action
    obs, _ = wrapper.reset(seed=2)
    np.testing.assert_allclose(obs, blind.core.observation(), atol=1e-6)
    policy = blind.executor("move/residual").policy  # deployed, it reads the same
    assert policy.observe_base is False
    world = blind.core.world
    policy.reset(world, blind.core._op)
    assert policy.act(world).shape == (world.action_dim,)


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


def test_the_prior_steps_are_the_base_alone_and_half_of_every_batch(tmp_path):
    """RLPD: the first prior_steps store a zero correction (the base executor acting alone), and
    a batch draws prior_ratio of its transitions from them however much new data follows."""
    ctx = adapt_context("Mirror", tmp_path)
    agent = ResidualAgent(ResidualConfig(**SMALL, prior_steps=40, prior_ratio=0.5), ctx)
    agent.setup()
    agent.learn(200)
    buf = agent.model.replay_buffer
    assert buf.pos == 200
    assert np.all(buf.actions[:40] == 0.0)
    assert np.abs(buf.actions[40:200]).sum(axis=-1).min() > 0.0  # the actor's own actions after
    # Mark each stored transition by its index, then look at where a large batch comes from.
    buf.rewards[:200, 0] = np.arange(200)
    drawn = buf.sample(4000).rewards.numpy().ravel()
    assert abs(np.mean(drawn < 40) - 0.5) < 0.03
    assert drawn.max() >= 150  # the new data are sampled too
    agent.save(tmp_path / "ckpt")  # and a resumed run keeps both
    again = ResidualAgent(agent.config, adapt_context("Mirror", tmp_path / "b"))
    again.setup()
    again.load(tmp_path / "ckpt")
    assert again.model.replay_buffer.prior_steps == 40 and again.model.replay_buffer.pos == 200
    assert len(vars(again.model)["action_hooks"]) == 1  # the base-first sampler, installed again


def test_the_prior_buffer_samples_uniformly_without_prior_steps():
    from gymnasium import spaces

    from surmount.learning.prior_buffer import PriorReplayBuffer

    box = spaces.Box(-1.0, 1.0, (1,), dtype=np.float32)
    buf = PriorReplayBuffer(1000, box, box, device="cpu", prior_steps=0)
    for i in range(500):
        buf.add(
            np.array([[i]]), np.array([[i]]), np.zeros((1, 1)), np.array([float(i)]), np.array([0.0]), [{}]
        )
    drawn = buf.sample(5000).rewards.numpy().ravel()
    assert abs(np.mean(drawn < 100) - 0.2) < 0.03


def test_layer_norm_networks_train_and_the_executor_reloads(tmp_path):
    from surmount.executors.store import load_executor, save_executor
    from surmount.learning.nets import LayerNormReLU

    ctx = adapt_context("Mirror", tmp_path)
    agent = ResidualAgent(ResidualConfig(**SMALL, layer_norm=True, gradient_steps=2, prior_steps=20), ctx)
    agent.setup()
    assert any(isinstance(m, LayerNormReLU) for m in agent.model.critic.modules())
    agent.learn(60)
    x = agent.executor("move/residual")
    save_executor(x, tmp_path / "x")
    fam = family("PointRooms")
    y = load_executor(tmp_path / "x", fam.world().task, fam)
    assert any(isinstance(m, LayerNormReLU) for m in y.policy.model.modules())


def test_plan_shaping_learns_operators_and_its_state_survives_a_checkpoint(tmp_path):
    """shaping=plan: the residual's reward goes through the plan reward machine of imagined
    plans; the learned transitions and the machine's state are saved and loaded as data."""
    ctx = adapt_context("Mirror", tmp_path)
    config = ResidualConfig(**SMALL, shaping="plan")
    agent = ResidualAgent(config, ctx)
    agent.setup()
    agent.learn(300)
    assert agent.imagination.history and agent.imagination.learner.operators
    agent.save(tmp_path / "ckpt")
    again = ResidualAgent(config, adapt_context("Mirror", tmp_path / "b"))
    again.setup()
    again.load(tmp_path / "ckpt")
    assert again.imagination.to_json() == agent.imagination.to_json()
    assert again.machine.to_json() == agent.machine.to_json()


def test_an_unknown_shaping_is_refused():
    from surmount.errors import SurmountError

    with pytest.raises(SurmountError, match="shaping"):
        ResidualConfig(shaping="dense")
