"""``SACConfig.noise``: the training actions explore with pink noise (pink-noise-rl's process),
which drifts slowly, with held draws (each held for ``noise_hold`` steps), or with white or held
noise chosen every episode (``bandit``); a run cut after a checkpoint resumes to the same
evaluations and the same stored actions."""

from __future__ import annotations

import json
from dataclasses import replace

import numpy as np
import pytest

from surmount.errors import ConfigError, UnknownNameError, ValidationError
from surmount.experiments.harness import AdaptConfig, run_adaptation
from surmount.learning.agents.sb3 import BanditNoise, HeldNoise, SACAgent, SACConfig
from surmount.symbolic import Conjunction
from tests.families.pointrooms import adapt_context, register
from tests.resume import cut_after_first_checkpoint, rows

register()


def _lag1(agent) -> float:
    """The lag-1 autocorrelation of the stored actions' first component within episodes."""
    buf = agent.model.replay_buffer
    a, done = buf.actions[: buf.pos, 0, 0], buf.dones[: buf.pos, 0] + buf.timeouts[: buf.pos, 0]
    same = done[:-1] == 0  # pairs of steps of one episode
    x, y = a[:-1][same], a[1:][same]
    return float(np.corrcoef(x, y)[0, 1])


def test_pink_and_held_noise_drift_where_white_noise_does_not(tmp_path):
    lag = {}
    for noise in ("white", "pink", "held"):
        config = SACConfig(
            noise=noise, learning_starts=0, net_arch=(16,), buffer_size=1000, max_episode_steps=60
        )
        agent = SACAgent(config, adapt_context("Mirror", tmp_path / noise))
        agent.setup()
        agent.model.learning_rate = 0.0  # the policy stays as it starts: the noise alone differs
        agent.model.lr_schedule = lambda _: 0.0
        agent.learn(300)
        lag[noise] = _lag1(agent)
        agent.close()
    assert lag["pink"] > 0.5 > lag["white"] + 0.2, lag
    assert lag["held"] > 0.5, lag


def test_held_noise_holds_each_draw_and_starts_a_new_hold_at_reset():
    noise = HeldNoise(2, 3, np.random.default_rng(0))
    draws = np.array([noise.sample() for _ in range(7)])
    assert (draws[0] == draws[1]).all() and (draws[1] == draws[2]).all()
    assert (draws[2] != draws[3]).all() and (draws[3] == draws[5]).all() and (draws[5] != draws[6]).all()
    noise.sample()
    noise.reset()  # one step into the third hold: the next draw is new
    assert (noise.sample() != draws[6]).all()


def _held_share(noise: BanditNoise, episodes: int = 400) -> float:
    chosen = []
    for _ in range(episodes):
        noise.reset()
        chosen.append(noise.ARMS[noise.arm])
        noise.arm = None  # not recorded: the counts stay as they are
    return chosen.count("held") / episodes


def test_the_bandit_tosses_a_coin_until_one_noise_succeeds_more_often():
    noise = BanditNoise(2, 3, np.random.default_rng(0))
    assert 0.4 < _held_share(noise) < 0.6  # no episode yet, or none succeeded
    noise.load_counts({"white": {"episodes": 20, "successes": 0}, "held": {"episodes": 20, "successes": 0}})
    assert 0.4 < _held_share(noise) < 0.6
    noise.load_counts({"white": {"episodes": 20, "successes": 1}, "held": {"episodes": 20, "successes": 8}})
    assert _held_share(noise) > 0.95
    noise.load_counts({"white": {"episodes": 30, "successes": 20}, "held": {"episodes": 10, "successes": 2}})
    assert _held_share(noise) < 0.05


def test_the_bandit_counts_each_finished_episode_once_under_its_own_noise():
    noise = BanditNoise(2, 3, np.random.default_rng(1))
    noise.record(True)  # no episode under way (before learning_starts): not counted
    assert noise.counts() == {arm: {"episodes": 0, "successes": 0} for arm in noise.ARMS}
    arms = []
    while len(set(arms)) < 2:
        noise.reset()
        draws = np.array([noise.sample() for _ in range(3)])
        arm = noise.ARMS[noise.arm]
        arms.append(arm)
        # held: one draw for the whole hold; white: a new draw every step
        assert (draws[0] == draws[2]).all() if arm == "held" else (draws[0] != draws[1]).all()
        noise.record(arm == "held")
        noise.record(True)  # a second report of the same episode is not counted
    counts = noise.counts()
    assert counts["held"]["episodes"] + counts["white"]["episodes"] == len(arms)
    assert counts["held"]["successes"] == counts["held"]["episodes"] and counts["white"]["successes"] == 0


def test_bandit_counts_impasse_counts_the_episodes_that_start_at_the_impasses_place_alone(tmp_path):
    counted = {}
    for where in ("everywhere", "nowhere"):
        ctx = adapt_context("Mirror", tmp_path / where)
        atom = next(iter(ctx.failure_state.atoms))
        place = Conjunction() if where == "everywhere" else Conjunction(frozenset({atom}), frozenset({atom}))
        ctx = replace(ctx, family=replace(ctx.family, initiation=lambda state, place=place: place))
        config = SACConfig(
            noise="bandit",
            bandit_counts="impasse",
            learning_starts=0,
            net_arch=(16,),
            buffer_size=1000,
            max_episode_steps=30,
        )
        agent = SACAgent(config, ctx)
        agent.setup()
        agent.learn(200)
        counted[where] = sum(arm["episodes"] for arm in agent.noise.counts().values())
        agent.close()
    assert counted["nowhere"] == 0 < counted["everywhere"], counted


def test_noise_hold_below_one_step_is_refused():
    with pytest.raises(ValidationError, match="noise_hold"):
        SACConfig(noise="held", noise_hold=0)
    with pytest.raises(UnknownNameError, match="bandit_counts"):
        SACConfig(noise="bandit", bandit_counts="some")


def _cfg(noise: str) -> AdaptConfig:
    return AdaptConfig(
        env="PointRooms",
        novelty="Mirror",
        agent="residual",
        seed=1,
        max_steps=300,
        eval_every=100,
        eval_episodes=3,
        threshold=1.0,
        stop_at_convergence=False,
        agent_params={"noise": noise, "net_arch": [32, 32], "buffer_size": 5000, "batch_size": 32},
    )


@pytest.mark.parametrize("noise", ["pink", "held", "bandit"])
def test_a_colored_noise_run_cut_after_a_checkpoint_resumes_exactly(tmp_path, monkeypatch, noise):
    run_adaptation(_cfg(noise), tmp_path / "a", progress=False)
    cut_after_first_checkpoint(_cfg(noise), tmp_path / "b", monkeypatch)
    summary = run_adaptation(_cfg(noise), tmp_path / "b", progress=False)
    assert rows(tmp_path / "a") == rows(tmp_path / "b")
    a, b = (np.load(tmp_path / r / "checkpoints" / "latest" / "replay_buffer.npz") for r in "ab")
    np.testing.assert_array_equal(a["actions"], b["actions"])  # the same noise, step for step
    if noise == "bandit":  # the counts resume too, and go into the summary
        arms = json.loads((tmp_path / "a" / "summary.json").read_text())["noise_arms"]
        assert summary["noise_arms"] == arms
        assert sum(arm["episodes"] for arm in arms.values()) > 0


def test_an_executor_saved_while_noise_on_was_pink_on_reads_back():
    from surmount.learning.agents.residual import saved_config

    old = {"noise": "pink", "correction": "parameters", "pink_on": "control_only"}
    assert saved_config(old).noise_on == "control_only"
    with pytest.raises(ConfigError, match="unknown key .pink_of."):
        saved_config({"pink_of": "all"})
