"""Learning at impasses: the goal set, the learned executor joining the library, and a learning test."""

import numpy as np
import pytest

from surmount.envs.pickplace.world import base_task, initiation_from_failure
from surmount.executors import ExecutorLibrary
from surmount.learning.agents.hygoal import GoalSetWrapper
from surmount.planning import make_planner
from surmount.symbolic import State, restrict

# Hyper-parameters small enough for a run of a few dozen steps.
TINY = {
    "learning_starts": 30,
    "net_arch": [16, 16],
    "buffer_size": 2000,
    "batch_size": 16,
    "max_episode_steps": 30,
}


class FakeCore:
    """Just what GoalSetWrapper reads: a world whose detect() we script, and a goal API."""

    def __init__(self, task):
        from surmount.envs.pickplace.detector import TABLE, goal_encoding

        self.encoding = goal_encoding()
        self.state = task.init
        atoms = TABLE.atoms(task)
        KEYS = TABLE.keys
        self.world = type(
            "W",
            (),
            {
                "detect": lambda w: self.state,
                "detector": type("D", (), {"key_of": dict(zip(atoms, KEYS, strict=True))})(),
                "task": task,
            },
        )()
        self.goals = []

    def default_goal(self):
        return self.encoding.goal({"at_gripper(gripper,drop)": True})

    def set_goals(self, goals):
        self.goals = list(goals)

    def set_desired(self, goal):
        self.desired = goal

    def observation(self):
        return {"desired_goal": self.goals[0] if self.goals else None}

    def goal_from_current_state(self, keys):
        from surmount.envs.pickplace.detector import TABLE

        SPECS = TABLE.specs()
        # the state's truth as goal values (enough for this test: which states enter the set)
        index = {s.key: i for i, s in enumerate(SPECS)}
        lits = {}
        for atom, key in self.world.detector.key_of.items():
            if key in keys:
                spec = SPECS[index[key]]
                true = atom in self.state.atoms
                lits[key] = (
                    (0.0 if true else 2 * spec.threshold) if spec.has_distance and spec.below else true
                )
        return self.encoding.goal(lits)


class FakeEnv:
    def __init__(self, core):
        self.core = core
        self.observation_space = self.action_space = None
        self.metadata, self.render_mode, self.spec = {}, None, None

    @property
    def unwrapped(self):
        return self.core

    def reset(self, **kw):
        return {"desired_goal": None}, {}

    def step(self, action):
        return {}, -1.0, False, False, {}


def test_goal_set_grows_only_with_plannable_states():
    import gymnasium as gym

    task = base_task()
    restricted = restrict(task, "move", "pick")
    core = FakeCore(task)
    env = FakeEnv(core)
    # gym.Wrapper needs a real Env to wrap; the fake one is swapped in after construction.
    from surmount.envs.pickplace.detector import TABLE

    wrapper = GoalSetWrapper(gym.make("Pendulum-v1"), restricted, make_planner(), TABLE.goal_keys())
    wrapper.env = env
    wrapper.reset()
    assert len(wrapper.goals) == 1
    a = lambda *args: task.atom(*args)  # noqa: E731
    held = {a("picked_up", "can"), a("grasped", "can")}
    # still at pick: moving from pick is forbidden in the restricted domain -> not plannable
    core.state = State(frozenset({a("at_gripper", "gripper", "pick"), a("at", "can", "pick"), *held}))
    wrapper.step(None)
    # between areas: no location, no plan
    core.state = State(frozenset(held))
    wrapper.step(None)
    assert len(wrapper.goals) == 1 and wrapper.planner_calls == 2
    # at the activate area holding the can: move(activate, drop), drop -> plannable, a new goal
    core.state = State(frozenset({a("at_gripper", "gripper", "activate"), a("locked", "door"), *held}))
    wrapper.step(None)
    assert len(wrapper.goals) == 2 and core.goals == wrapper.goals
    assert "at_gripper(gripper,activate)" in core.encoding.describe(wrapper.goals[1])
    # the same state again: no planner call; unchanged state: no planner call
    calls = wrapper.planner_calls
    core.state = State(frozenset(held))
    wrapper.step(None)
    core.state = State(frozenset({a("at_gripper", "gripper", "activate"), a("locked", "door"), *held}))
    wrapper.step(None)
    wrapper.step(None)
    assert wrapper.planner_calls == calls and len(wrapper.goals) == 2


def test_learned_executor_is_selected_under_its_novelty(pickplace_task):
    from surmount.envs.pickplace.executors import scripted_library
    from surmount.executors import Executor

    failure = State(
        frozenset(
            {
                pickplace_task.atom("at_gripper", "gripper", "pick"),
                pickplace_task.atom("picked_up", "can"),
                pickplace_task.atom("locked", "door"),
                pickplace_task.atom("over", "gripper", "can"),
            }
        )
    )
    initiation = initiation_from_failure(failure)
    assert pickplace_task.atom("over", "gripper", "can") not in initiation.positive  # fleeting: left out
    lib = scripted_library()
    learned = Executor(
        "move/learned",
        "move",
        lib.executors("move")[0].policy,
        initiation=initiation,
        novelty_pattern=frozenset({"Door"}),
    )
    lib.add(learned)
    assert [x.name for x in lib.candidates("move", failure, frozenset({"Door"}))][0] == "move/learned"
    # without the locked door (another situation) its I does not hold: only the scripted one
    other = State(failure.atoms - {pickplace_task.atom("locked", "door")})
    assert [x.name for x in lib.candidates("move", other, frozenset({"Door"}))] == ["move/scripted"]
    assert isinstance(lib, ExecutorLibrary)


@pytest.mark.integration
def test_adaptation_adds_a_learned_executor_that_the_agent_selects(tmp_path):
    from surmount.experiments.harness import AdaptConfig, load_executor, run_adaptation

    run_adaptation(
        AdaptConfig(
            novelty="Door",
            agent="sac",
            seed=0,
            max_steps=60,
            eval_every=60,
            eval_episodes=1,
            agent_params=TINY,
        ),
        tmp_path / "r",
        progress=False,
    )
    x = load_executor(tmp_path / "r" / "executor", base_task())
    assert x.operator == "move" and x.novelty_pattern == {"Door"} and x.kind == "control"
    assert any(a.predicate.name == "locked" for a in x.initiation.positive)
    import json

    events = [json.loads(line) for line in (tmp_path / "r" / "events.jsonl").read_text().splitlines()]
    assert any(e["event"] == "impasse" and e["operator_name"] == "move" for e in events)
    # in the evaluations, the learned executor is the first candidate for move
    from surmount.agent import PlanningAgent
    from surmount.envs.pickplace.executors import scripted_library
    from surmount.envs.pickplace.world import PickPlaceWorld
    from surmount.novelties import apply_novelties

    world = PickPlaceWorld(seed=0)
    apply_novelties(world, "Door", seed=0)
    lib = scripted_library()
    lib.add(x)
    agent = PlanningAgent(world, lib, make_planner(), novelty_patterns=frozenset({"Door"}))
    r = agent.run_episode(0, seed=5)
    moves = [e.executor for e in r.executed if e.operator.startswith("(move")]
    assert moves[0] == x.name


@pytest.mark.slow
def test_hygoal_learns_an_easy_symbolic_goal():
    """SAC + HER on a symbolic goal (the gripper in the activate area) reaches a success rate a
    random policy does not. Faithful sparse reward (1000/-1, termination on success); SAC is
    evaluated every 500 steps and the best evaluation counts (it can collapse later, as SAC on
    sparse 1000/-1 rewards does)."""
    import torch
    from stable_baselines3 import SAC, HerReplayBuffer
    from stable_baselines3.common.callbacks import BaseCallback

    from surmount.envs.operator_mdp import make_env

    torch.set_num_threads(1)
    goal = {"at_gripper(gripper,activate)": True}
    env, eval_env = (
        make_env("PickPlaceCan", "move", goals="symbolic", max_episode_steps=50) for _ in range(2)
    )
    for e in (env, eval_env):
        e.reset(seed=0)
        e.unwrapped.set_goals([e.unwrapped.encoding.goal(goal)])

    def success_rate(policy, episodes=8):
        ok = 0
        for ep in range(episodes):
            obs, _ = eval_env.reset(seed=1000 + ep)
            for _ in range(eval_env.unwrapped.max_episode_steps):
                obs, _, term, trunc, info = eval_env.step(policy(obs))
                if term or trunc:
                    break
            ok += info["is_success"]
        return ok / episodes

    rng = np.random.default_rng(0)
    random_rate = success_rate(lambda obs: rng.uniform(-1, 1, 4).astype(np.float32))
    rates = []

    class Every(BaseCallback):
        def _on_step(self):
            if self.num_timesteps >= 1500 and self.num_timesteps % 500 == 0:
                rates.append(success_rate(lambda obs: self.model.predict(obs, deterministic=True)[0]))
            return True

    model = SAC(
        "MultiInputPolicy",
        env,
        learning_starts=200,
        buffer_size=20_000,
        batch_size=128,
        policy_kwargs={"net_arch": [64, 64]},
        replay_buffer_class=HerReplayBuffer,
        replay_buffer_kwargs={"n_sampled_goal": 4, "goal_selection_strategy": "future"},
        seed=0,
        device="cpu",
    )
    model.learn(4000, callback=Every())
    assert random_rate <= 0.15
    assert max(rates) >= 0.6, (rates, random_rate)


@pytest.mark.integration
def test_novelty_sequence_writes_phases_and_forgetting(tmp_path, capsys):
    import csv

    from surmount.cli.main import main

    tiny = [
        "--set",
        "learning_starts=30",
        "--set",
        "net_arch=[16,16]",
        "--set",
        "buffer_size=2000",
        "--set",
        "batch_size=16",
        "--set",
        "max_episode_steps=30",
    ]
    argv = [
        "sequence",
        "--agent",
        "sac",
        "--novelties",
        "Elevated,Door",
        "--max-steps",
        "30",
        "--eval-every",
        "30",
        "--eval-episodes",
        "1",
        "--out",
        str(tmp_path / "seq"),
        "--selection",
        "label,observed",
        "--quiet",
        *tiny,
    ]
    assert main(argv) == 0
    with open(tmp_path / "seq" / "sequence.csv") as f:
        rows = list(csv.DictReader(f))
    phases = [(r["novelty"], r["phase"], r["evaluated_on"], r["selection"], r["library_size"]) for r in rows]
    both = [("label",), ("observed",)]
    assert phases == [
        *[("Elevated", "pre_novelty", "none", *s, "0") for s in both],
        *[("Elevated", "post_injection", "Elevated", *s, "0") for s in both],
        ("Elevated", "post_training", "Elevated", "label", "1"),
        *[("Door", "pre_novelty", "none", *s, "1") for s in both],
        *[("Door", "post_injection", "Door", *s, "1") for s in both],
        ("Door", "post_training", "Door", "label", "2"),
        *[("Door", "forgetting", "Elevated", *s, "2") for s in both],
        *[("Door", "forgetting", "none", *s, "2") for s in both],
    ]
    assert float(rows[0]["success_rate"]) == 1.0  # before any novelty the scripted agent succeeds
    # the second adaptation starts with the first one's executor in its library
    import yaml

    cfg = yaml.safe_load((tmp_path / "seq" / "02_Door" / "config.yaml").read_text())
    assert cfg["prior_executors"] == [str(tmp_path / "seq" / "01_Elevated" / "executor")]
    # the run directories are what `table` reads
    assert main(["table", str(tmp_path / "seq")]) == 0
    assert "Elevated" in capsys.readouterr().out
    # rerunning resumes: nothing is evaluated again
    assert main(argv) == 0
    with open(tmp_path / "seq" / "sequence.csv") as f:
        assert len(list(csv.DictReader(f))) == len(rows)


@pytest.mark.integration
def test_transfer_warm_starts_from_the_closest_prior_executor(tmp_path):
    import json

    import torch

    from surmount.experiments.harness import AdaptConfig, run_adaptation

    first = AdaptConfig(
        novelty="Elevated",
        agent="sac",
        seed=0,
        max_steps=30,
        eval_every=30,
        eval_episodes=1,
        agent_params=TINY,
    )
    run_adaptation(first, tmp_path / "a", progress=False)
    prior = str(tmp_path / "a" / "executor")
    second = AdaptConfig(
        novelty="Elevated+Lightoff",
        agent="sac",
        seed=1,
        max_steps=30,
        eval_every=30,
        eval_episodes=1,
        agent_params={**TINY, "learning_starts": 1000},
        prior_executors=(prior,),
        transfer=True,
    )
    run_adaptation(second, tmp_path / "b", progress=False)
    events = [json.loads(line) for line in (tmp_path / "b" / "events.jsonl").read_text().splitlines()]
    warm = [e for e in events if e["event"] == "warm_start"]
    assert warm and warm[0]["novelty_pattern"] == ["Elevated"]
    # no update happened in the second run (learning_starts > steps): its policy is the prior one
    a = torch.load(tmp_path / "a" / "executor" / "policy.pth", weights_only=False)["state_dict"]
    b = torch.load(tmp_path / "b" / "executor" / "policy.pth", weights_only=False)["state_dict"]
    assert all(torch.equal(a[k], b[k]) for k in a)
