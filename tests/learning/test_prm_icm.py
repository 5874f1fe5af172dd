"""PRM&ICM's imagination (grid states, goals, learned plans, machine labels) and its agents."""

from __future__ import annotations

import csv
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from surmount.envs.family import family
from surmount.learning.grid import GridConfig, GridState
from surmount.learning.grid_machine import GridPlanRewardMachine
from surmount.learning.imagination import (
    GridLabel,
    Imagination,
    ImaginationSpec,
    grid_state,
    imagination_for,
    signature,
)
from surmount.learning.reward_machine import PlanMachine
from tests.families.pointrooms import register

register()


@pytest.fixture
def world():
    w = family("PointRooms").world()
    w.reset(0)
    yield w
    w.close()


def test_grid_state_reads_booleans_and_distances_in_cells(world):
    task = world.task
    state = grid_state(world.detector, GridConfig())
    values = state.value_of
    # distances are fluents in 5 cm cells: the robot starts in the home area (within 0.1 m)
    assert values[task.atom("at", "r", "home")] <= 1
    assert (
        values[task.atom("at", "r", "goal")] == int(0.3 // 0.05) or values[task.atom("at", "r", "goal")] >= 5
    )
    assert task.atom("locked") in state.false and task.atom("holding", "t") in state.false
    names = {p.name for p in signature(task, world.detector.table).fluents}
    assert names == {"at", "token_at"}


def test_a_family_without_its_own_spec_plans_toward_beta(world):
    op = world.task.ground_operator("move", "home", "goal", "r")
    im = imagination_for(family("PointRooms"), world, op)
    at = world.task.atom
    assert im.spec.distances == {at("at", "r", "goal"): (0.0, 0.1)}  # ¬at(r, home) is left out
    goal = {c.fluent: (c.lo, c.hi) for c in im.spec.numeric_goal(im.grid)}
    assert goal == {at("at", "r", "goal"): (0, 1)}
    assert im.spec.generalisable == {"home", "goal", "r"} and not im.spec.required


def test_pickplace_move_plans_to_the_original_goal():
    from surmount.envs.pickplace.world import base_task

    task = base_task()
    goal = family("PickPlaceCan").imagination(task.ground_operator("move", "pick", "drop", "gripper"), task)
    spec = ImaginationSpec.of(goal)
    assert spec.distances == {task.atom("at", "can", "drop"): (0.0, 0.10)}
    assert {c.lo for c in spec.numeric_goal(GridConfig())} == {0}
    assert {c.hi for c in spec.numeric_goal(GridConfig())} == {1}  # §3.5: at(can, drop) = 1 cell
    assert spec.required == GridLabel(frozenset({task.atom("grasped", "can")}))
    assert (
        family("PickPlaceCan").imagination(task.ground_operator("pick", "can", "pick", "gripper"), task)
        is None
    )


def _walk(task, n=6):
    """The robot carries the token from home toward the goal, one cell a step."""
    at, holding = task.atom, task.atom("holding", "t")
    return [
        GridState.of(
            {holding}, {task.atom("locked")}, {at("at", "r", "goal"): n - i, at("at", "r", "home"): i}
        )
        for i in range(n + 1)
    ]


def _learned(world):
    """The imagination of move(home, goal) after one walk, and the walk."""
    op = world.task.ground_operator("move", "home", "goal", "r")
    im = imagination_for(family("PointRooms"), world, op)
    walk = _walk(world.task)
    im.start(walk[0])
    for s in walk[1:]:
        im.observe(s)
    return im, walk


def test_learned_operators_give_a_plan_whose_labels_reward_progress(world):
    im, walk = _learned(world)
    assert len(im.history) == 6 and im.learner.operators
    plan = im.plan(walk[0])
    assert plan, "no plan in the learned domain"
    labels = im.labels(walk[0], plan)
    assert len(labels) == len(plan)  # every step has an effect, none names a required atom
    machine = PlanMachine(labels, GridLabel())
    # Along the imagined plan's own states the reward rises to full progress, -1 + 0.8.
    rewards, index, state = [], 0, walk[0]
    for op in plan:
        state = op.apply(state, im.grid.max_cells)
        index, r = machine.step(index, state)
        rewards.append(r)
    assert rewards == sorted(set(rewards)) and rewards[-1] == pytest.approx(-0.2)
    assert machine.step(0, walk[0])[1] == -1.0  # no label holds at the start
    assert im.goal_task(state).goal_reached(state)


def test_the_model_is_saved_as_data_and_replayed_exactly(world, tmp_path):
    im, _ = _learned(world)
    im.save(tmp_path / "imagination.json")
    again = imagination_for(
        family("PointRooms"), world, world.task.ground_operator("move", "home", "goal", "r")
    )
    again.load(tmp_path / "imagination.json")
    assert again.history == im.history
    assert again.learner.domain() == im.learner.domain()
    assert "(:functions (at ?x0 - robot ?x1 - location)" in again.domain_pddl()


def test_the_machine_term_gives_minus_two_when_the_required_condition_fails(world):
    import gymnasium as gym

    from surmount.envs.operator_mdp import make_env
    from surmount.learning.imagination import ImaginationSpec

    env = make_env("PointRooms", "move", world=world, max_episode_steps=20)
    spec = ImaginationSpec(required=GridLabel(frozenset({world.task.atom("locked")})))
    im = Imagination(world.task, spec, signature(world.task, world.detector.table))
    term = GridPlanRewardMachine(env, im, lambda: world.detector)
    assert isinstance(term, gym.Wrapper)
    term.reset(seed=0)
    _, reward, *_ = term.step(term.action_space.sample())
    assert reward == -2.0  # the door is not locked in the pre-novelty world: the condition fails
    assert im._state is not None  # the step fed the learner


PARAMS = {
    "learning_starts": 40,
    "net_arch": [16, 16],
    "buffer_size": 2000,
    "batch_size": 16,
    "max_episode_steps": 40,
    "icm_schedule": "frequent",
    "imagination_expansions": 30,
    "free_actions": True,
}
"""A prm_icm run of a few seconds on PointRooms."""

SCRIPT = f"""
import sys
from pathlib import Path
from tests.families.pointrooms import register
register()
from surmount.experiments.harness import AdaptConfig, run_adaptation
params = {PARAMS!r}
cfg = AdaptConfig(env="PointRooms", novelty="Mirror", agent="prm_icm", seed=3, max_steps=360, eval_every=120,
                  eval_episodes=2, agent_params=params)
run_adaptation(cfg, Path(sys.argv[1]), progress=False)
"""


def _rows(run: Path) -> list[dict]:
    with open(run / "results.csv") as f:
        return [{k: v for k, v in r.items() if k != "wall_s"} for r in csv.DictReader(f)]


@pytest.mark.integration
def test_prm_icm_trains_writes_its_model_and_resumes_a_kill_exactly(tmp_path, request):
    root = Path(__file__).resolve().parents[2]
    script = tmp_path / "run.py"
    script.write_text(SCRIPT)
    env = {**os.environ, "OMP_NUM_THREADS": "1", "PYTHONPATH": f"{root / 'src'}{os.pathsep}{root}"}
    run = [sys.executable, str(script)]
    # the uninterrupted run "a" goes on beside the run "b" that is killed (two cores)
    uninterrupted = subprocess.Popen(
        [*run, str(tmp_path / "a")], env=env, stdout=subprocess.DEVNULL, cwd=root
    )
    request.addfinalizer(uninterrupted.kill)  # nothing left running if the test fails early
    proc = subprocess.Popen(
        [*run, str(tmp_path / "b")], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, cwd=root
    )
    marker = tmp_path / "b" / "checkpoints" / "latest" / "harness.json"
    deadline = time.time() + 300
    while not marker.exists() and time.time() < deadline and proc.poll() is None:
        time.sleep(0.05)
    assert marker.exists(), "no checkpoint was written"
    time.sleep(0.5)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    assert uninterrupted.wait(timeout=600) == 0
    subprocess.run([*run, str(tmp_path / "b")], check=True, env=env, capture_output=True, cwd=root)
    a, b = _rows(tmp_path / "a"), _rows(tmp_path / "b")
    assert [r["steps"] for r in a] == ["0", "120", "240", "360"] and a == b
    ckpt = tmp_path / "a" / "checkpoints" / "latest"
    assert {"icm.pt", "imagination.json", "prm_icm.json"} <= {p.name for p in ckpt.iterdir()}
    for run_dir in ("a", "b"):
        assert (tmp_path / run_dir / "executor" / "learned_domain.pddl").read_text() == (
            tmp_path / "a" / "executor" / "learned_domain.pddl"
        ).read_text()
    assert "(:action" in (tmp_path / "a" / "executor" / "learned_domain.pddl").read_text()


LEARN = """
import gzip, json, sys
from tests.families.pointrooms import register
register()
from surmount.envs.family import family
from surmount.learning.imagination import imagination_for
w = family("PointRooms").world()
w.reset(0)
im = imagination_for(family("PointRooms"), w, w.task.ground_operator("move", "home", "goal", "r"))
im.load_json(json.loads(gzip.open(sys.argv[1]).read()))
print(im.domain_pddl())
"""
HISTORY = Path(__file__).resolve().parents[1] / "fixtures/imagination/pointrooms_gate_450.json.gz"
"""The first 450 abstract transitions of a prm run on Gate (sweeps/prm_icm_pointrooms.yaml, seed 0):
before canonical forms broke ties by text, they learned different domains under different hash seeds."""


def test_the_learned_domain_does_not_depend_on_the_hash_seed():
    root = Path(__file__).resolve().parents[2]
    texts = {
        subprocess.run(
            [sys.executable, "-c", LEARN, str(HISTORY)],
            env={**os.environ, "PYTHONHASHSEED": str(seed), "PYTHONPATH": f"{root / 'src'}{os.pathsep}{root}"},
            cwd=root,
            capture_output=True,
            text=True,
            check=True,
        ).stdout
        for seed in (1, 2, 3, 4)
    }
    assert len(texts) == 1 and "(:action" in texts.pop()


@pytest.mark.integration
def test_transfer_carries_the_policy_the_icm_and_the_learned_operators(tmp_path):
    """``--transfer`` from an earlier prm_icm executor: the new run starts with its ICM weights and
    replays its abstract transitions (Q3). No update happens in the second run (learning_starts
    beyond its steps), so what it saves is exactly what it carried, plus its own transitions."""
    import json

    import torch

    from surmount.experiments.harness import AdaptConfig, run_adaptation
    from tests.families.pointrooms import register

    register()
    params = PARAMS
    common = dict(env="PointRooms", agent="prm_icm", max_steps=120, eval_every=120, eval_episodes=1)
    run_adaptation(
        AdaptConfig(novelty="Mirror", seed=3, agent_params=params, **common), tmp_path / "a", progress=False
    )
    prior = tmp_path / "a" / "executor"
    second = AdaptConfig(
        novelty="Mirror",
        seed=4,
        agent_params={**params, "learning_starts": 1000, "icm_schedule": "faithful"},  # ICM: every 1 000
        prior_executors=(str(prior),),
        transfer=True,
        **common,
    )
    run_adaptation(second, tmp_path / "b", progress=False)
    after = tmp_path / "b" / "executor"
    meta = json.loads((after / "executor.json").read_text())
    assert meta["transferred"]["parts"] == ["policy", "icm", "operators"]
    a, b = torch.load(prior / "icm.pt", weights_only=True), torch.load(after / "icm.pt", weights_only=True)
    assert all(torch.equal(a[k], b[k]) for k in a)
    carried = json.loads((prior / "imagination.json").read_text())["transitions"]
    mine = json.loads((after / "imagination.json").read_text())["transitions"]
    assert carried and mine[: len(carried)] == carried and len(mine) > len(carried)


# ---------------------------------------------------------------------- prm_her: relabelled goals


def _her_machine(world):
    import numpy as np

    from surmount.envs.operator_mdp import make_env
    from surmount.learning.grid_machine import GoalGrid
    from surmount.learning.reward_machine import PlanMachineConfig

    env = make_env(
        "PointRooms", "move", world=world, goals="symbolic", augment_detector=True, max_episode_steps=20
    )
    op = world.task.ground_operator("move", "home", "goal", "r")
    im = imagination_for(family("PointRooms"), world, op)
    goals = GoalGrid(env.unwrapped.encoding, world.detector.table, world.detector.atoms, im.grid)
    # _walk's states with every other fluent of the detector far away (an achieved goal names all)
    far = {f: 100 for f, fluent in zip(goals.atoms, goals.fluent, strict=True) if fluent}
    walk = [GridState(s.true, s.false, tuple({**far, **dict(s.values)}.items())) for s in _walk(world.task)]
    im.start(walk[0])
    for s in walk[1:]:
        im.observe(s)
    machine = GridPlanRewardMachine(env, im, lambda: world.detector, PlanMachineConfig(her=True), goals=goals)
    return machine, goals, walk, np


def test_goal_vectors_read_as_the_detectors_grid_state_and_the_goals_conjunction(world):
    machine, goals, _, np = _her_machine(world)
    obs, _ = machine.reset(seed=0)
    assert goals.state_of(obs["achieved_goal"]) == grid_state(world.detector, goals.grid)
    at = world.task.atom
    beta = goals.conjunction_of(obs["desired_goal"])  # β of move(home, goal)
    assert beta.positive == {at("at", "r", "goal")} and beta.negative == {at("at", "r", "home")}
    # an achieved goal names every row: its conjunction is the whole symbolic state
    whole = goals.conjunction_of(obs["achieved_goal"])
    assert len(whole.positive | whole.negative) == goals.n


def test_a_relabelled_goal_is_rewarded_by_the_machine_of_a_plan_imagined_to_it(world):
    from surmount.learning.imagination import GridLabel
    from surmount.learning.reward_machine import PlanRewardMachine

    machine, goals, walk, np = _her_machine(world)
    machine.reset(seed=0)
    # the goal vectors of the walk's states (booleans 0/1, distances in metres at cell centres)
    index = {a: i for i, a in enumerate(goals.atoms)}

    def vector(state):
        v = np.zeros(2 * goals.n, dtype=np.float32)
        for a in state.true:
            v[index[a]] = 1.0
        for f, cells in state.values:
            v[index[f]] = (cells + 0.5) * goals.grid.cell_m
        v[goals.n :] = 1.0
        return v

    achieved = np.stack([vector(s) for s in walk])
    assert [goals.state_of(a) for a in achieved] == walk
    machine._imagine(walk[0])  # as at an imagination reset in walk[0]
    machine.set_machine(None)
    final = np.repeat(achieved[-1:], len(walk), axis=0)  # every transition relabelled with the last state
    values = machine.compute_term(achieved, final, None)
    # the plan from walk[0] to the last state's conjunction (at the goal within one cell, the token
    # held) steps the walk down to 1 cell: progress rises along it to full, -1 + 0.8; the labels are
    # exact partial states, so the start and the last state (0 cells) match none
    assert values[0] == values[-1] == -1.0 and values[-2] == pytest.approx(-0.2)
    assert list(values[1:-1]) == sorted(values[1:-1]) and len(set(values[1:-1].tolist())) == len(walk) - 2
    # computed once per distinct row, the same as sample by sample
    machine._goal_machines.clear()
    assert np.array_equal(values, PlanRewardMachine.compute_term(machine, achieved, final, None))
    # the required condition still gives -2 (here: the door locked, which it is not on the walk)
    machine.required = GridLabel(frozenset({world.task.atom("locked")}))
    machine._goal_machines.clear()  # machines are built with the condition
    assert set(machine.compute_term(achieved, final, None).tolist()) == {-2.0}
    # the task reward of the relabelled goal joins by max: +1000 where the goal is reached
    machine.required = GridLabel()
    machine._goal_machines.clear()
    rewards = machine.compute_reward(achieved, final, [{}] * len(walk))
    assert rewards[-1] == 1000.0 and rewards[0] == -1.0


HER_PARAMS = {**PARAMS, "learning_starts": 50, "max_episode_steps": 20}
del HER_PARAMS["icm_schedule"]


def test_prm_her_trains_and_goes_on_from_its_checkpoint_to_the_evaluations_of_a_longer_run(tmp_path):
    from surmount.experiments.harness import run_adaptation
    from tests.families.pointrooms import mirror_run

    def cfg(max_steps):
        return mirror_run(max_steps, "prm_her", HER_PARAMS, seed=2, eval_every=100)

    run_adaptation(cfg(300), tmp_path / "whole", progress=False)
    run_adaptation(cfg(200), tmp_path / "part", progress=False)
    ckpt = tmp_path / "part" / "checkpoints" / "latest"
    assert {"imagination.json", "prm_icm.json", "replay_buffer.npz"} <= {p.name for p in ckpt.iterdir()}
    run_adaptation(cfg(300), tmp_path / "part", progress=False, extend=True)
    assert _rows(tmp_path / "part") == _rows(tmp_path / "whole")
    assert "(:action" in (tmp_path / "whole" / "executor" / "learned_domain.pddl").read_text()


def test_the_imagination_remembers_the_areas_it_saw_and_recalls_the_grippers_distances_blind():
    """Light-off: the light-on operator gets its place only if the blind state before it says
    where the gripper was. With ``landmarks`` the imagination remembers the areas it saw with the
    light on, recalls the gripper's distances to them from its pose in the dark, and, the first
    time the light comes on, rewrites the blind state before in hindsight."""
    from surmount.envs.pickplace.world import PickPlaceWorld
    from surmount.novelties import apply_novelties

    world = PickPlaceWorld(seed=0)  # this module's ``world`` fixture is PointRooms'
    apply_novelties(world, "Lightoff", seed=0)
    world.reset(seed=3)
    det = world.detector
    fam = family("PickPlaceCan")
    move = world.task.ground_operator("move", "pick", "drop", "gripper")
    switch = world.task.atom("at_gripper", "gripper", "lightswitch")
    blind = imagination_for(fam, world, move)  # the original: the blind reading alone
    im = imagination_for(fam, world, move, landmarks=True)
    cells = im.grid.to_cells
    truth = det.compute()["at_gripper(gripper,lightswitch)"][1]  # unmasked
    assert det.blinded() and cells(truth) < cells(10.0)
    assert blind.sense(det).value(switch) == cells(10.0)
    first = im.sense(det)
    assert first.value(switch) == cells(10.0) and im.memory == {}  # nothing seen yet
    im.start(first)
    world.env.light_on = True  # the light comes on: the areas are seen
    det.invalidate()
    lit = im.sense(det)
    assert set(im.memory) == {"pick", "drop", "activate", "lightswitch"}
    assert im._state.value(switch) == cells(truth)  # the state before, in hindsight
    assert lit.value(switch) == cells(truth)
    world.env.light_on = False
    det.invalidate()
    dark = im.sense(det)
    assert dark.value(switch) == cells(truth)  # recalled from the pose
    assert dark.value(world.task.atom("at", "can", "pick")) == cells(10.0)  # the can is not
    again = imagination_for(fam, world, move, landmarks=True)
    again.load_json(im.to_json())  # the memory is saved with the model
    assert again.memory == im.memory and again.sense(det) == dark
    world.close()


def test_the_landmark_switch_reaches_the_agents_imagination(tmp_path):
    from surmount.learning.agents.base import AGENTS
    from tests.families.pointrooms import adapt_context

    for name in ("prm", "prm_her"):
        cls = AGENTS.get(name)
        for on in (False, True):
            config = cls.Config(imagination_landmarks=on, buffer_size=1000, net_arch=(16, 16))
            agent = cls(config, adapt_context("Gate", tmp_path / f"{name}{on}"))
            agent.setup()
            assert agent.imagination.landmarks is on
            agent.close()
