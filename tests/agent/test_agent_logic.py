"""The agent's own logic on a small symbolic fake world (the real-simulator runs are in test_agent_pickplace)."""

import dataclasses
import json

import numpy as np

from surmount.agent import EventLog, PlanningAgent
from surmount.executors import Executor, ExecutorLibrary
from surmount.planning import make_planner
from surmount.symbolic import State


class ToyWorld:
    """Executors change the symbolic state directly; ``outcomes`` overrides what an operator does."""

    def __init__(self, task, outcomes=None, horizon=200):
        self.task, self.outcomes, self.horizon = task, outcomes or {}, horizon
        self.state, self.n = task.init, 0

    def reset(self, seed=None):
        self.state, self.n = self.task.init, 0

    def step(self, action):
        self.n += 1

    def detect(self):
        return self.state

    def observation(self):
        return np.zeros(3, dtype=np.float32)

    def expected_effects(self, op):
        return op.effects

    @property
    def steps(self):
        return self.n

    @property
    def time_up(self):
        return self.n >= self.horizon

    def info(self):
        return {}


class ApplyAfter:
    """Acts for 3 steps, then makes the operator's outcome happen."""

    def reset(self, world, op):
        self.world, self.op, self.t = world, op, 0

    def act(self, world):
        self.t += 1
        if self.t == 3:
            outcome = world.outcomes.get(str(self.op))
            world.state = outcome(world.state) if outcome else self.op.apply(world.state)
        return np.zeros(4)


def library():
    return ExecutorLibrary(
        [Executor(f"{n}/toy", n, ApplyAfter(), max_steps=10) for n in ("pick", "move", "drop")]
    )


def test_nominal_episode(pickplace_task, tmp_path):
    world = ToyWorld(pickplace_task)
    agent = PlanningAgent(world, library(), make_planner(), events=EventLog(tmp_path / "events.jsonl"))
    r = agent.run_episode(0, seed=0)
    assert r.success and not r.impasses and r.reason == "goal reached"
    assert [x.operator for x in r.executed] == [
        "(pick can pick gripper)",
        "(move pick drop gripper)",
        "(drop can drop gripper)",
    ]
    agent.events.close()
    kinds = [json.loads(line)["event"] for line in (tmp_path / "events.jsonl").read_text().splitlines()]
    assert kinds[0] == "episode_start" and kinds[-1] == "episode_end" and "plan" in kinds


def test_impasse_then_restricted_replan_succeeds(pickplace_task, tmp_path):
    # The move from pick to drop ends at the light switch instead (a novelty): an impasse. The
    # re-plan, with move-from-pick forbidden, routes from the light switch to the drop.
    at_g = lambda loc: pickplace_task.atom("at_gripper", "gripper", loc)  # noqa: E731
    detour = lambda s: State((s.atoms - {at_g("pick")}) | {at_g("lightswitch")})  # noqa: E731
    world = ToyWorld(pickplace_task, {"(move pick drop gripper)": detour})
    seen = []
    agent = PlanningAgent(
        world,
        library(),
        make_planner(),
        events=EventLog(tmp_path / "e.jsonl"),
        on_impasse=lambda i, a: seen.append(i),
    )
    r = agent.run_episode(0)
    assert r.success
    assert [str(i.operator) for i in r.impasses] == ["(move pick drop gripper)"] and seen == r.impasses
    imp = r.impasses[0]
    assert at_g("lightswitch") in imp.state_after and at_g("pick") in imp.state_before
    assert [x.executor for x in imp.tried] == ["move/toy"]
    assert [x.operator for x in r.executed][-2:] == [
        "(move lightswitch drop gripper)",
        "(drop can drop gripper)",
    ]
    agent.events.close()
    events = [json.loads(line) for line in (tmp_path / "e.jsonl").read_text().splitlines()]
    impasse = next(e for e in events if e["event"] == "impasse")
    assert impasse["operator_name"] == "move" and impasse["arguments"] == ["pick", "drop", "gripper"]
    assert any(e["event"] == "restrict" and e["first_argument"] == "pick" for e in events)
    replans = [e for e in events if e["event"] == "plan" and e["why"] == "replan"]
    assert replans and replans[0]["plan"][0] == "(move lightswitch drop gripper)"


def test_impasse_without_alternative_fails_cleanly(pickplace_task):
    world = ToyWorld(pickplace_task, {"(move pick drop gripper)": lambda s: s})
    r = PlanningAgent(world, library(), make_planner()).run_episode(0)
    assert not r.success and r.reason == "no plan (unsolvable)"
    assert len(r.impasses) == 1 and r.impasses[0].tried[0].status.value == "timed_out"


def test_an_impasse_prints_what_went_wrong_not_the_whole_states(pickplace_task):
    """``print(impasse)``: the operator, the failed check, the effects that do not hold and what
    changed that the operator does not predict, in a few lines (the states hold 16+ atoms)."""
    at_g = lambda loc: pickplace_task.atom("at_gripper", "gripper", loc)  # noqa: E731
    detour = lambda s: State((s.atoms - {at_g("pick")}) | {at_g("lightswitch")})  # noqa: E731
    world = ToyWorld(pickplace_task, {"(move pick drop gripper)": detour})
    imp = PlanningAgent(world, library(), make_planner()).run_episode(0).impasses[0]
    lines = str(imp).splitlines()
    assert lines[0].startswith("impasse on (move pick drop gripper) at environment step ")
    assert lines[0].endswith(": no executor reached its effects (check effects)")
    assert lines[1:] == [
        "  expected but missing: (at_gripper gripper drop)",  # move's add effect
        "  unexpected: (at_gripper gripper lightswitch)",  # (at_gripper gripper pick) is deleted as predicted
        "  executors tried: move/toy (timed_out)",
    ]
    assert imp.expected_missing() == ["(at_gripper gripper drop)"]
    assert repr(imp) == f"Impasse((move pick drop gripper), check='effects', step={imp.step})"
    blamed = str(dataclasses.replace(imp, check="causal_link", lost=("(grasped can)",))).splitlines()
    assert blamed[0].endswith(": it deleted a needed fact (check causal_link)")
    assert blamed[3] == "  needed later but lost: (grasped can)"
