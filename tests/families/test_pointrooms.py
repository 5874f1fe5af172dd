"""The family seam, proven by a family defined entirely under ``tests/``: plan → impasse → adapt →
evaluation → ``surmount table``, with no file under ``src/`` written for it."""

import json

import gymnasium as gym
import pytest

from surmount.agent import PlanningAgent
from surmount.envs import environment_ids, family
from surmount.novelties import apply_novelties, family_novelties
from surmount.planning import make_planner
from tests.families.pointrooms import mirror_run, register

register()

TINY = {
    "learning_starts": 60,
    "net_arch": [16, 16],
    "buffer_size": 2000,
    "batch_size": 16,
    "max_episode_steps": 30,
}


def _episodes(novelty, n=10):
    fam = family("PointRooms")
    world = fam.world()
    if novelty:
        apply_novelties(world, novelty, seed=0)
    agent = PlanningAgent(world, fam.make_library(), make_planner())
    return [agent.run_episode(i, seed=i) for i in range(n)]


def test_registered_through_the_public_api():
    assert family_novelties("PointRooms") == ["Gate", "Mirror", "Pillar", "Slip"]
    assert {"surmount/PointRooms-v0", "surmount/PointRooms-Move-v0"} <= set(environment_ids())


@pytest.mark.parametrize("env_id", ["surmount/PointRooms-v0", "surmount/PointRooms-Move-v0"])
def test_check_env(env_id):
    from gymnasium.utils.env_checker import check_env

    env = gym.make(env_id)
    check_env(env.unwrapped, skip_render_check=True)
    env.close()


def test_the_task_reward_is_one_implementation_online_batched_and_under_reward_terms():
    """``env.unwrapped.compute_reward`` is the reward ``step`` gives (it was 0 while a wrapper
    added the task's -1 / +1000), and a term stacked on it adds to both alike."""
    import numpy as np

    from surmount.envs.operator_mdp import make_env
    from surmount.envs.rewards import RewardTerm, terms

    class Bonus(RewardTerm):
        key = "test/bonus"

        def term(self, obs, action, info):
            return 0.5

    made = gym.make("surmount/PointRooms-Move-v0", goals="symbolic", max_episode_steps=4)
    assert terms(made) == ["task/sparse"]
    top = Bonus(make_env("PointRooms", "move", goals="symbolic", max_episode_steps=4))
    assert terms(top) == ["test/bonus", "task/sparse"]
    for env in (made, top):
        obs, _ = env.reset(seed=0)
        for _ in range(4):
            obs, reward, _, _, info = env.step(np.zeros(env.action_space.shape, dtype=np.float32))
            ach, des = obs["achieved_goal"][None], obs["desired_goal"][None]
            own = float(env.unwrapped.compute_reward(ach, des, [info])[0])
            assert info["rewards"]["task/sparse"] == own == -1.0
            if env is top:
                assert reward == own + 0.5 == float(top.compute_reward(ach, des, [info])[0])
                assert info["rewards"]["test/bonus"] == 0.5
            else:
                assert reward == own
        reached = env.unwrapped.compute_reward(np.stack([ach[0], des[0]]), np.stack([ach[0]] * 2), [{}] * 2)
        assert reached.tolist() == [1000.0, -1.0]
    with pytest.raises(AttributeError, match="has no goals"):
        gym.make("surmount/PointRooms-Move-v0").unwrapped.compute_reward  # noqa: B018
    made.close()
    top.close()


def test_the_scripted_agent_solves_it_and_each_novelty_breaks_move():
    assert all(r.success for r in _episodes(None))
    for novelty in ("Gate", "Mirror"):
        results = _episodes(novelty, 3)
        assert not any(r.success for r in results)
        assert {str(r.impasses[0].operator) for r in results} == {"(move home goal r)"}


def test_plan_impasse_adapt_evaluate_table(tmp_path, capsys):
    from surmount.cli.main import main
    from surmount.experiments.harness import AdaptConfig, run_adaptation

    out = tmp_path / "runs" / "sac__Mirror__seed0"
    cfg = AdaptConfig(
        env="PointRooms",
        novelty="Mirror",
        agent="sac",
        seed=0,
        max_steps=120,
        eval_every=60,
        eval_episodes=2,
        agent_params=TINY,
    )
    summary = run_adaptation(cfg, out, progress=False)
    assert summary["operator"] == "move" and summary["evaluations"] == 3
    events = [json.loads(line) for line in (out / "events.jsonl").read_text().splitlines()]
    impasse = next(e for e in events if e["event"] == "impasse")
    assert impasse["operator"] == "(move home goal r)"
    assert (out / "results.csv").read_text().splitlines()[0].startswith("steps,success_rate")
    # the meeting episode's executed transitions, for operator learners
    recorded = [json.loads(line) for line in (out / "transitions.jsonl").read_text().splitlines()]
    assert [(t["operator"], t["succeeded"]) for t in recorded][:2] == [
        ("(pick t home r)", True),
        ("(move home goal r)", False),
    ]
    assert main(["table", str(tmp_path / "runs")]) == 0
    table = capsys.readouterr().out
    assert "Mirror" in table and "sac" in table


def test_a_prefix_that_cannot_succeed_fails_fast_with_its_reason():
    """The drop MDP under Mirror: its prefix's move always fails the same way; the reset says so
    after a few tries instead of twenty."""
    import time

    from surmount.envs.operator_mdp import SAME_FAILURE_LIMIT, make_env

    env = make_env("PointRooms", "drop", novelty="Mirror")
    t = time.perf_counter()
    with pytest.raises(
        RuntimeError, match=rf"failed {SAME_FAILURE_LIMIT} times: move/scripted on \(move home goal r\)"
    ):
        env.reset(seed=0)
    assert time.perf_counter() - t < 5.0


def test_a_start_place_behind_a_failing_prefix_is_given_up_with_a_warning():
    """start=failure under a global novelty: the prefix to the failure's place fails the same way
    every time (Driving's Ice breaks the turns before the failed one too). The env gives the
    place up, says so, and starts at the first step of the operator it can reach; here there is
    none either, so the reset still fails with the prefix's reason."""
    from surmount.envs.operator_mdp import SAME_FAILURE_LIMIT, make_env
    from surmount.symbolic.atoms import Conjunction

    env = make_env("PointRooms", "drop", novelty="Mirror")
    env.unwrapped.where = Conjunction(positive=frozenset({env.unwrapped.world.task.atom("at", "r", "goal")}))
    with (
        pytest.warns(UserWarning, match="episodes start at the first 'drop' reached"),
        pytest.raises(RuntimeError, match=rf"failed {SAME_FAILURE_LIMIT} times: move/scripted"),
    ):
        env.reset(seed=0)
    assert env.unwrapped.where is None
    assert "move/scripted on (move home goal r)" in env.unwrapped.where_given_up


def test_sac_breaks_the_mirror_impasse_in_seconds(tmp_path):
    """The learning test of the test family: flat SAC on the move MDP, acting on the components
    the operator does not hold (``free_actions``), converges within 5 000 steps. (With the
    original's held component still in its output it does not within 6 000: BENCHMARKS.md.)"""
    from surmount.experiments.harness import AdaptConfig, run_adaptation

    cfg = AdaptConfig(
        env="PointRooms",
        novelty="Mirror",
        agent="sac",
        seed=0,
        max_steps=5000,
        eval_every=1000,
        eval_episodes=10,
        threshold=0.9,
        agent_params={
            "free_actions": True,
            "learning_starts": 100,
            "net_arch": [64, 64],
            "buffer_size": 20000,
            "batch_size": 64,
            "max_episode_steps": 15,
            "reward_success": 0.0,
        },
    )
    summary = run_adaptation(cfg, tmp_path / "run", progress=False)
    assert summary["converged"] and summary["success_post"] >= 0.9, summary
    assert summary["T_adapt"] <= 5000


def test_an_operator_mix_gives_up_an_operator_whose_episodes_cannot_start():
    """One policy for several operators (a global control): under Mirror drop's prefix always
    fails, so the mix gives drop up with a warning and draws move; the failed operator's own MDP
    (the first) is never given up."""
    from surmount.envs.operator_mdp import make_env
    from surmount.envs.operator_mix import OperatorMix

    move = make_env("PointRooms", "move", novelty="Mirror")
    drop = make_env("PointRooms", "drop", world=move.unwrapped.world)
    mix = OperatorMix([move, drop])
    assert mix.operator_names == ("move", "drop")
    with pytest.warns(UserWarning, match="episodes of 'drop' cannot start"):
        names = set()
        for seed in range(6):
            mix.reset(seed=seed)
            names.add(mix.operator.name)
    assert names == {"move"} and list(mix.given_up) == [1]
    again = OperatorMix([move, drop])  # a checkpoint's state resumes the draws
    again.load_state_dict(mix.state_dict())
    assert again.given_up == mix.given_up and again.state_dict() == mix.state_dict()
    failed_first = OperatorMix([drop, move])
    with pytest.raises(RuntimeError, match="plan prefix before 'drop'"):
        for seed in range(20):  # until drop is drawn
            failed_first.reset(seed=seed)


def test_a_failed_operator_episode_that_cannot_start_once_lets_another_go_first():
    from surmount.envs.operator_mdp import make_env
    from surmount.envs.operator_mix import FIRST_START_FAILURES, OperatorMix

    move = make_env("PointRooms", "move", max_episode_steps=5)
    drop = make_env("PointRooms", "drop", world=move.unwrapped.world, max_episode_steps=5)
    fails = {"left": 1}
    real_reset = move.reset

    def flaky_reset(**kw):  # its plan prefix fails once (a turn under TireRain), then works
        if fails["left"]:
            fails["left"] -= 1
            raise RuntimeError("the plan prefix before 'move' failed 6 times")
        return real_reset(**kw)

    move.reset = flaky_reset
    mix = OperatorMix([move, drop])
    drawn = []
    with pytest.warns(UserWarning, match="an episode of 'move' could not start"):
        for seed in range(8):
            mix.reset(seed=seed)
            drawn.append(mix.index)
    assert 0 in drawn and not mix.given_up  # tried again later, never given up
    fails["left"] = FIRST_START_FAILURES  # and one that never starts stops the run
    with pytest.raises(RuntimeError, match="failed 6 times"):
        for seed in range(40):
            mix.reset(seed=seed)


def test_an_extended_run_goes_on_to_the_evaluations_of_a_run_made_with_the_larger_cap(tmp_path):
    import csv

    from surmount.errors import ConfigError
    from surmount.experiments.harness import run_adaptation

    def cfg(max_steps, **kw):
        return mirror_run(max_steps, params=TINY, **kw)

    def rows(out):
        with open(out / "results.csv") as f:
            return [{k: v for k, v in r.items() if k != "wall_s"} for r in csv.DictReader(f)]

    whole, short = tmp_path / "whole", tmp_path / "short"
    run_adaptation(cfg(180), whole, progress=False)
    first = run_adaptation(cfg(120), short, progress=False)
    assert first["steps"] == 120
    with pytest.raises(ConfigError, match="use another --out"):  # without --extend: refused as before
        run_adaptation(cfg(180), short, progress=False)
    with pytest.raises(ConfigError, match="--extend changes max_steps only; .* differs in seed"):
        run_adaptation(cfg(180, seed=1), short, progress=False, extend=True)
    with pytest.raises(ConfigError, match="--extend raises max_steps; .* has 120, got 60"):
        run_adaptation(cfg(60), short, progress=False, extend=True)
    assert (short / "summary.json").exists()  # nothing was lost by the refusals
    extended = run_adaptation(cfg(180), short, progress=False, extend=True)
    assert extended["steps"] == 180 and extended["evaluations"] == 4
    assert rows(short) == rows(whole)
    events = [json.loads(line)["event"] for line in (short / "events.jsonl").read_text().splitlines()]
    assert events.count("extended") == 1 and events.count("finished") == 2
    # once extended it is that run: rerunning with --extend and the same cap returns it
    assert run_adaptation(cfg(180), short, progress=False, extend=True) == extended


def test_a_finished_run_without_checkpoints_cannot_be_extended(tmp_path):
    import shutil

    from surmount.errors import ConfigError
    from surmount.experiments.harness import run_adaptation

    def cfg(max_steps):
        return mirror_run(max_steps, params=TINY, eval_episodes=1)

    out = tmp_path / "run"
    run_adaptation(cfg(60), out, progress=False)
    shutil.rmtree(out / "checkpoints")  # as in results/, which keeps the small files only
    with pytest.raises(ConfigError, match="no checkpoint to go on from"):
        run_adaptation(cfg(120), out, progress=False, extend=True)
    assert (out / "summary.json").exists()
