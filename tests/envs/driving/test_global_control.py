"""The hierarchy's global control on Driving: one residual for every operator (an operator mix),
episodes that end when the base executor gives up, and an executor that serves each operator."""

from __future__ import annotations

import numpy as np
import pytest

from surmount.config import to_dict
from surmount.envs import family
from surmount.envs.driving.novelties import make_driving_novelties
from surmount.errors import ValidationError
from surmount.executors.base import ExecutorLibrary
from surmount.learning.agents import AdaptContext
from surmount.learning.agents.corrections import resolve_correction
from surmount.learning.agents.residual import ResidualAgent, ResidualConfig
from surmount.planning import make_planner
from surmount.world import LentWorld

SMALL = {"net_arch": (32, 32), "buffer_size": 2000, "batch_size": 32}


def _agent(world, tmp_path, **config) -> ResidualAgent:
    fam = family("Driving")
    planner = make_planner()
    turns = []
    for seed in range(50):  # a task whose route turns: its first turn is the failed operator
        world.reset(seed)
        turns = [o for o in planner.solve(world.task).plan if o.name != "goforward"]
        if turns:
            break
    op = turns[0]
    ctx = AdaptContext(
        fam, op, world.detect(), None, 0, tmp_path, lambda: LentWorld(world), world.task, "Ice"
    )
    agent = ResidualAgent(ResidualConfig(**SMALL, **config), ctx)
    agent.setup()
    return agent


def test_one_control_for_every_operator(clean_world, tmp_path):
    from surmount.executors.store import load_executor

    agent = _agent(clean_world, tmp_path, operators="family")
    failed = agent.context.operator.name
    assert agent.operator_names[0] == failed
    assert set(agent.operator_names) == {"goforward", "turnleft", "turnright"}
    wrapper, drawn = agent.wrappers[-1], set()
    for seed in range(8):
        obs, _ = wrapper.reset(seed=seed)
        name = agent.core._op.name
        drawn.add(name)
        hot = obs[-5:-2]  # the one-hot, then the base's [steer, throttle]
        assert hot.tolist() == [float(n == name) for n in agent.operator_names]
    assert len(drawn) >= 2  # the mix draws among the operators
    x = agent.executor(f"{failed}/global")
    assert x.operators == agent.operator_names and x.initiation is None
    library = ExecutorLibrary([x])
    assert len(library) == 1 and all(library.executors(n) == [x] for n in agent.operator_names)
    agent.save_executor(tmp_path / "executor")
    again = load_executor(tmp_path / "executor", clean_world.task, family("Driving"))
    assert again.operators == x.operators
    op = agent.core._op
    for policy in (x.policy, again.policy):
        policy.reset(clean_world, op)
    np.testing.assert_allclose(x.policy.act(clean_world), again.policy.act(clean_world), atol=1e-6)


def test_an_episode_ends_as_a_failure_when_the_base_gives_up(clean_world, tmp_path):
    for n in make_driving_novelties("Ice", seed=0):
        n.apply(clean_world)
    agent = _agent(clean_world, tmp_path, end_on_give_up=True)
    wrapper = agent.wrappers[-1]
    wrapper.reset(seed=0)
    cap = agent.core.max_episode_steps
    t, terminated, truncated = 0, False, False
    while not (terminated or truncated):  # full throttle, full left: the car leaves its path
        _, reward, terminated, truncated, info = wrapper.step(np.array([1.0, 1.0], dtype=np.float32))
        t += 1
    assert terminated and not truncated and info.get("gave_up") and not info["is_success"]
    assert reward == -1.0 * (1 + cap - t)  # this step, then every step the episode had left
    assert agent.executor("x").policy.give_up


def test_the_hierarchy_gives_a_global_novelty_this_control_and_keeps_the_first_version(clean_world, tmp_path):
    from dataclasses import replace

    from surmount.learning.agents.hierarchy import ControlConfig, HierarchyAgent, HierarchyConfig

    fam = family("Driving")
    clean_world.reset(0)
    state = clean_world.detect()
    op = make_planner().solve(clean_world.task).plan[0]
    ctx = AdaptContext(
        fam,
        op,
        state,
        fam.initiation(state),
        0,
        tmp_path,
        lambda: LentWorld(clean_world),
        clean_world.task,
        "Ice",
    )
    now = HierarchyAgent(HierarchyConfig(), ctx).inner
    assert isinstance(now, ResidualAgent) and now.context.initiation is None
    assert now.config.operators == "family" and now.config.end_on_give_up
    assert now.config.correction == "parameters"  # auto: Driving's controller can be retuned
    first = HierarchyConfig(
        control=ControlConfig(operators="failed", end_on_give_up=False, correction="action"),
        control_initiation="failure",
    )
    old = HierarchyAgent(first, ctx).inner
    assert old.context.initiation == ctx.initiation
    assert to_dict(old.config) == to_dict(ResidualConfig())  # the residual agent's defaults
    tuned = ControlConfig(initial_log_std=-2.3, gamma=0.999, tune=("turn_mps", "pass_offset"))
    assert HierarchyAgent(HierarchyConfig(control=tuned), ctx).inner.config == replace(
        tuned, correction="parameters"
    )  # the control's own config, auto resolved
    assert HierarchyAgent(HierarchyConfig(), replace(ctx, novelty_label="Obstacle")).locality == "local"
    from tests.families.pointrooms import register

    register()
    assert resolve_correction("auto", family("PointRooms")) == "action"  # its executor has no retune
    assert resolve_correction("action", fam) == "action"


def test_a_setting_of_the_control_keeps_the_hierarchys_other_defaults():
    """``--set control.gamma=0.999`` (``{control: {gamma: 0.999}}``): one field of the nested
    control config; the others keep the hierarchy's defaults, not the residual agent's."""
    from surmount.config import from_dict
    from surmount.learning.agents.hierarchy import ControlConfig, HierarchyConfig

    c = from_dict(HierarchyConfig, {"control": {"gamma": 0.999, "tune": ["turn_mps"]}})
    assert c.control == ControlConfig(gamma=0.999, tune=("turn_mps",))
    assert c.control.operators == "family" and c.control.end_on_give_up and c.control.correction == "auto"


def test_the_parameter_map_tunes_the_numeric_parameters_active_at_the_base():
    from surmount.envs.driving.executors import PRE_NOVELTY
    from surmount.learning.agents.corrections import ParameterMap

    spec = family("Driving").parametrised["turnleft"]
    m = ParameterMap(spec, {}, scale=2.0)
    speeds = ("cruise_mps", "approach_mps", "approach_m", "turn_mps", "speed_gain")
    assert m.names == (*speeds, "pass_offset")  # the control-only steering comes last
    assert m(np.zeros(m.dim)) == {n: getattr(PRE_NOVELTY, n) for n in m.names}  # r = 0: the base
    low, high = m(-np.ones(m.dim)), m(np.ones(m.dim))  # the default scale reaches the whole range
    assert low["turn_mps"] == 2.0 and high["turn_mps"] == 12.0 and low["speed_gain"] == 0.1
    assert (low["pass_offset"], high["pass_offset"]) == (-1.0, 1.0)
    assert m(np.array([0, 0, 0, -0.4, 0, 0]))["turn_mps"] == 4.0  # 8 - 0.4 * (12 - 2)
    first = ParameterMap(spec, {}, scale=2.0, names=speeds)  # the first version's five
    assert first.names == speeds and first.dim == 5
    assert ParameterMap(spec, {}, scale=2.0, names=("pass_offset", "turn_mps")).names == (
        "turn_mps",
        "pass_offset",
    )  # in the executor's order, whatever the order asked
    with pytest.raises(ValidationError, match="no numeric parameter 'shift'; it has: cruise_mps"):
        ParameterMap(spec, {}, scale=2.0, names=("shift",))  # categorical: not tuned
    from surmount.envs.driving.executors import CONTROL_PARAMETERS, DRIVE_PARAMETERS

    assert spec.parameters == DRIVE_PARAMETERS and spec.control_parameters == CONTROL_PARAMETERS
    assert "pass_offset" not in {p.name for p in spec.parameters}  # the search never sets it
    half = ParameterMap(spec, {"turn_mps": 6.0}, scale=1.0)  # around the base's value, half as far
    assert half(np.array([0, 0, 0, 1.0, 0, 0]))["turn_mps"] == 11.0
    shifted = ParameterMap(spec, {"shift": "window"}, scale=2.0)  # what becomes active
    assert {"shift_lanes", "shift_from", "shift_length"} <= set(shifted.names)
    assert not {p.name for p in DRIVE_PARAMETERS} & {"avoid_obstacles", "avoid_lateral_m", "avoid_mps"}


def test_a_control_that_sets_the_controllers_parameters(clean_world, tmp_path):
    from surmount.executors.store import load_executor

    agent = _agent(clean_world, tmp_path, operators="family", end_on_give_up=True, correction="parameters")
    wrapper = agent.wrappers[-1]
    assert wrapper.action_space.shape == (6,)  # the six parameters, not [steer, throttle]
    obs, _ = wrapper.reset(seed=0)
    inner = wrapper.env.observation_space.shape[0]
    assert obs.shape == (inner + 3,)  # the one-hot; no base action
    slow = np.array([-0.4, -0.4, 0.0, -0.4, 0.0, 0.0], dtype=np.float32)  # cruise 6.8, approach and turn 4
    for _ in range(5):
        wrapper.step(slow)
        assert clean_world.target_speed in (
            pytest.approx(6.8),
            pytest.approx(4.0),
        )  # the controller drives so
    # the deployed executor outputs the base's action under the parameters its model sets
    x = agent.executor(f"{agent.context.operator.name}/global")
    agent.save_executor(tmp_path / "executor")
    again = load_executor(tmp_path / "executor", clean_world.task, family("Driving"))
    assert again.policy.tune is not None and again.policy.tune.names == x.policy.tune.names
    import json

    meta_file = tmp_path / "executor" / "executor.json"
    meta = json.loads(meta_file.read_text())
    assert meta["tuned"][-1] == "pass_offset"
    del meta["tuned"]  # an executor saved before control-only parameters: it tuned the five
    meta_file.write_text(json.dumps(meta))
    before = load_executor(tmp_path / "executor", clean_world.task, family("Driving"))
    assert before.policy.tune.names == x.policy.tune.names[:5]
    wrapper.reset(seed=0)  # back at the start of an operator's episode
    op = agent.core._op
    nominal = agent.make_base(op.name).policy
    for policy in (x.policy, again.policy, nominal):
        policy.reset(clean_world, op)
    a, b, c = x.policy.act(clean_world), again.policy.act(clean_world), nominal.act(clean_world)
    np.testing.assert_allclose(a, b, atol=1e-6)
    np.testing.assert_allclose(a, np.clip(c, -1, 1), atol=1e-6)  # the untrained model's mean is r = 0
