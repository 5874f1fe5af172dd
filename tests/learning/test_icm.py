"""The ICM (§6.2): it learns what it is trained on, its reward term, its schedules, its files."""

from __future__ import annotations

import json

import gymnasium as gym
import numpy as np
import pytest
import torch
from gymnasium import spaces
from stable_baselines3.common.buffers import DictReplayBuffer, ReplayBuffer

from surmount.envs.rewards import terms
from surmount.errors import UnknownNameError, ValidationError
from surmount.learning.icm import (
    ICM,
    CuriosityReward,
    ICMCallback,
    ICMConfig,
    ICMTrainer,
    sample_buffer,
    transitions,
)

OBS, ACT = 8, 2


def linear_transitions(rng: np.random.Generator, n: int, centre: float):
    """Transitions of ``s' = s + 0.3 [a, 0…]`` around ``centre``."""
    obs = rng.normal(centre, 1.0, (n, OBS)).astype(np.float32)
    act = rng.uniform(-1, 1, (n, ACT)).astype(np.float32)
    nxt = obs.copy()
    nxt[:, :ACT] += 0.3 * act
    return obs, act, nxt


def test_architecture_is_the_originals():
    icm = ICM(94, 4, seed=0)
    linears = lambda m: [(lin.in_features, lin.out_features) for lin in m if isinstance(lin, torch.nn.Linear)]  # noqa: E731
    assert linears(icm.encoder) == [(94, 256), (256, 64), (64, 32)]
    assert linears(icm.forward_model) == [(36, 256), (256, 256), (256, 128), (128, 32)]
    assert linears(icm.inverse_model) == [(64, 256), (256, 256), (256, 32), (32, 4)]
    assert sum(isinstance(m, torch.nn.Dropout) for m in icm.forward_model) == 3


@pytest.mark.parametrize("seed", [0, 1])
def test_reward_falls_on_trained_transitions_and_stays_high_on_new_ones(seed):
    rng = np.random.default_rng(seed)
    seen, new = linear_transitions(rng, 64, 0.0), linear_transitions(rng, 64, 3.0)
    icm = ICM(OBS, ACT, ICMConfig.frequent(), seed=seed)
    trainer = ICMTrainer(icm, seed=seed)
    before = icm.intrinsic_reward(*seen).mean()
    for _ in range(40):
        trainer.train_on(seen)
    after, novel = icm.intrinsic_reward(*seen).mean(), icm.intrinsic_reward(*new).mean()
    assert after < 0.5 * before
    assert novel > 4 * after
    assert icm.updates == 40


def test_reward_is_eval_mode_scaled_and_leaves_the_mode():
    rng = np.random.default_rng(0)
    o, a, n = linear_transitions(rng, 5, 0.0)
    icm = ICM(OBS, ACT, seed=0)
    icm.train()
    r1, r2 = icm.intrinsic_reward(o, a, n), icm.intrinsic_reward(o, a, n)
    assert np.array_equal(r1, r2) and icm.training  # no dropout noise (quirk 6), mode restored
    small = ICM(OBS, ACT, ICMConfig(eta=1.0), seed=0)
    assert small.intrinsic_reward(o, a, n) == pytest.approx(r1 / 10, rel=1e-5)
    icm.eval()
    with torch.no_grad():
        fwd, _ = icm.losses(*transitions((o, a, n)))
    assert r1 == pytest.approx(0.5 * 10 * fwd.numpy(), rel=1e-5)
    assert icm.intrinsic_reward(o[0], a[0], n[0]).shape == ()


def test_samples_pair_observations_with_their_successors():
    rng = np.random.default_rng(0)
    box = spaces.Box(-np.inf, np.inf, (OBS,), dtype=np.float32)
    act_space = spaces.Box(-1, 1, (ACT,), dtype=np.float32)
    flat = ReplayBuffer(100, box, act_space)
    dict_space = spaces.Dict({"observation": box, "achieved_goal": box, "desired_goal": box})
    her_like = DictReplayBuffer(100, dict_space, act_space)
    for t in range(30):
        o = np.full((1, OBS), t, dtype=np.float32)
        a = np.full((1, ACT), t / 30, dtype=np.float32)
        flat.add(o, o + 1, a, np.zeros(1), np.zeros(1), [{}])
        d = {k: o for k in dict_space.spaces}
        her_like.add(d, {k: o + 1 for k in d}, a, np.zeros(1), np.zeros(1), [{}])
    for buf in (flat, her_like):
        obs, act, nxt = sample_buffer(buf, 50, rng)
        assert obs.shape == (50, OBS) and act.shape == (50, ACT)
        assert torch.equal(nxt, obs + 1) and torch.allclose(act[:, 0], obs[:, 0] / 30)
    # SB3's own samples (ReplayBufferSamples) are accepted as they are
    assert transitions(flat.sample(7))[0].shape == (7, OBS)
    with pytest.raises(ValidationError, match="empty"):
        sample_buffer(ReplayBuffer(10, box, act_space), 4, rng)


def test_faithful_and_frequent_schedules():
    faithful, frequent = ICMConfig.faithful(), ICMConfig.frequent()
    assert (faithful.train_freq_steps, faithful.batch_size, faithful.gradient_steps) == (1000, 1000, 1)
    assert faithful.fresh_optimizer and not frequent.fresh_optimizer
    # 50k steps: 50 updates faithfully (§6.2)
    trainer = ICMTrainer(ICM(OBS, ACT, faithful))
    assert sum(trainer.due(t) for t in range(1, 50_001)) == 50
    rng = np.random.default_rng(0)
    for cfg, same in ((faithful, False), (frequent, True)):
        tr = ICMTrainer(ICM(OBS, ACT, cfg, seed=0))
        tr.train_on(linear_transitions(rng, 8, 0.0))
        first = tr.optimizer
        tr.train_on(linear_transitions(rng, 8, 0.0))
        assert (tr.optimizer is first) == same
    with pytest.raises(ValidationError, match="train_freq_steps"):
        ICMConfig(train_freq_steps=0)
    assert ICMConfig.schedule("frequent", eta=1.0) == ICMConfig.frequent(eta=1.0)
    with pytest.raises(UnknownNameError, match="did you mean 'frequent'"):
        ICMConfig.schedule("frequnt")


def test_save_and_load_round_trip(tmp_path):
    rng = np.random.default_rng(0)
    data = linear_transitions(rng, 16, 0.0)
    icm = ICM(OBS, ACT, ICMConfig(eta=1.0), seed=3)
    ICMTrainer(icm).train_on(data)
    pt = icm.save(tmp_path / "best_icm")
    meta = json.loads((tmp_path / "best_icm.json").read_text())
    assert pt.name == "best_icm.pt" and meta["config"]["eta"] == 1.0 and meta["updates"] == 1
    back = ICM.load(tmp_path / "best_icm")
    assert back.config == icm.config and back.updates == 1
    assert np.array_equal(back.intrinsic_reward(*data), icm.intrinsic_reward(*data))


class DriftEnv(gym.Env):
    """``s' = s + 0.1 a`` on a 3-D point; reward -1; 20-step episodes."""

    observation_space = spaces.Box(-np.inf, np.inf, (3,), dtype=np.float32)
    action_space = spaces.Box(-1.0, 1.0, (2,), dtype=np.float32)

    def __init__(self):
        self.s, self.t = np.zeros(3, dtype=np.float32), 0

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        self.s, self.t = np.zeros(3, dtype=np.float32), 0
        return self.s.copy(), {}

    def step(self, action):
        self.s = self.s.copy()
        self.s[:2] += 0.1 * np.asarray(action, dtype=np.float32)
        self.t += 1
        return self.s.copy(), -1.0, False, self.t >= 20, {}


def test_curiosity_reward_wrapper_adds_the_term():
    icm = ICM(3, 2, seed=0)
    env = CuriosityReward(DriftEnv(), icm)
    with pytest.raises(ValidationError, match="before reset"):
        env.step(np.zeros(2, dtype=np.float32))
    prev, _ = env.reset(seed=0)
    a = np.array([0.5, -0.5], dtype=np.float32)
    obs, r, *_, info = env.step(a)
    want = float(icm.intrinsic_reward(prev, a, obs))
    assert info["rewards"]["intrinsic/icm"] == pytest.approx(want) and want > 0
    assert r == pytest.approx(-1.0 + want)
    assert terms(env) == ["intrinsic/icm"]


def test_callback_trains_on_the_sac_replay_buffer_on_schedule():
    from stable_baselines3 import SAC

    icm = ICM(3, 2, ICMConfig(train_freq_steps=20, batch_size=16), seed=0)
    trainer = ICMTrainer(icm, seed=0)
    env = CuriosityReward(DriftEnv(), icm)
    # learning_starts beyond the run: SAC itself takes no gradient step, only the ICM does
    model = SAC(
        "MlpPolicy", env, learning_starts=10_000, policy_kwargs={"net_arch": [8]}, seed=0, device="cpu"
    )
    model.learn(60, callback=ICMCallback(trainer))
    assert icm.updates == 3
    assert set(trainer.last_metrics) == {"losses/icm_forward", "losses/icm_inverse"}


def test_callback_refuses_an_on_policy_model():
    from stable_baselines3 import PPO

    ppo = PPO("MlpPolicy", DriftEnv(), n_steps=8, batch_size=8, policy_kwargs={"net_arch": [8]}, device="cpu")
    with pytest.raises(ValidationError, match="off-policy"):
        ppo.learn(8, callback=ICMCallback(ICMTrainer(ICM(3, 2))))


def test_icm_and_plan_machine_under_sac_with_her():
    """The whole stack of §6.1 on a tiny goal env: SAC + HER, ICM trained from the HER buffer."""
    from stable_baselines3 import SAC, HerReplayBuffer

    from surmount.learning.reward_machine import PlanMachineConfig, PlanRewardMachine, goal_decoders
    from tests.learning.test_reward_machine import (
        ATOMS,
        ENCODING,
        HELD,
        LineEnv,
        machine_for_goal,
        plan_to_c3,
    )

    goal_state, goal_conjunction = goal_decoders(ENCODING, ATOMS)
    planned: list = []  # relabelled goals the PRM planned for (HER called compute_reward)
    icm = ICM(5, 2, ICMConfig(train_freq_steps=25, batch_size=32), seed=0)
    prm = PlanRewardMachine(
        gym.wrappers.TimeLimit(LineEnv(goal_conditioned=True), 10),
        HELD,
        PlanMachineConfig(her=True),
        imagine=plan_to_c3,
        machine_for_goal=lambda goal: planned.append(goal) or machine_for_goal(goal),
        goal_state=goal_state,
        goal_conjunction=goal_conjunction,
    )
    env = CuriosityReward(prm, icm)
    assert terms(env) == ["intrinsic/icm", "shaping/plan_machine"]
    model = SAC(
        "MultiInputPolicy",
        env,
        replay_buffer_class=HerReplayBuffer,
        buffer_size=1000,
        learning_starts=40,
        batch_size=16,
        policy_kwargs={"net_arch": [8]},
        seed=0,
        device="cpu",
    )
    model.learn(50, callback=ICMCallback(ICMTrainer(icm, seed=0)))
    assert icm.updates == 2
    assert prm.machine is not None and len(prm.machine) == 3
    assert planned


def test_online_actions_are_scored_on_the_replay_buffers_scale():
    class WideDrift(DriftEnv):
        action_space = spaces.Box(0.0, 2.0, (2,), dtype=np.float32)

    icm = ICM(3, 2, seed=0)
    env = CuriosityReward(WideDrift(), icm)
    prev, _ = env.reset(seed=0)
    a = np.array([2.0, 0.5], dtype=np.float32)
    obs, *_, info = env.step(a)
    # SB3 stores actions rescaled to [-1, 1]: (2.0, 0.5) on [0, 2] is (1.0, -0.5)
    want = icm.intrinsic_reward(prev, np.array([1.0, -0.5]), obs)
    assert info["rewards"]["intrinsic/icm"] == pytest.approx(float(want))
