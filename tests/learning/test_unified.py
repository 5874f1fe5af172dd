"""The unified agent (issue 11) on the fast test family: discovery under Gate (local), the search
under Pillar (global), the random-name test, the run summary, and a saved repair that reloads."""

from __future__ import annotations

import json
import uuid

import pytest

from surmount.experiments.harness import AdaptConfig, run_adaptation
from surmount.novelties import NOVELTIES, register_novelty
from tests.families.pointrooms import Gate, Pillar, register

register()


def _run(tmp_path, novelty: str, max_steps: int = 3000, seed: int = 0) -> dict:
    cfg = AdaptConfig(
        env="PointRooms",
        novelty=novelty,
        agent="unified",
        seed=seed,
        max_steps=max_steps,
        eval_every=200,
        eval_episodes=5,
    )
    return run_adaptation(cfg, tmp_path / f"unified__{novelty}__seed{seed}", progress=False)


def _renamed(cls) -> str:
    """A copy of ``cls`` registered under a random name: the agent must not care."""
    name = "N" + uuid.uuid4().hex[:8]
    if name not in NOVELTIES:
        copy = type(name, (cls,), {"__doc__": cls.__doc__})
        register_novelty(name, "a renamed copy")(copy)
    return name


def test_discovery_finds_the_unlocking_effect_and_the_plan_changes(tmp_path):
    s = _run(tmp_path, "Gate")
    assert s["converged"] and s["success_post"] == 1.0
    assert s["stage_resolved"] == "discovery" and s["novelty_class"] == "local" and s["plan_changed"]
    assert s["repair"]["options"] == ["(move home button r)", "(move button goal r)"]
    assert s["plan_after"] == [
        "(pick t home r)",
        "(move home button r)",
        "(move button goal r)",
        "(drop t goal r)",
    ]
    domain = (tmp_path / "unified__Gate__seed0" / "learned_domain.pddl").read_text()
    button = domain[domain.index("(:action move_to_button") :].split("(:action")[1]
    goal = domain[domain.index("(:action move_to_goal") :].split("(:action")[1]
    assert "(not (locked))" in button.split(":effect")[1]  # moving to the button unlocks
    assert "(not (locked))" in goal.split(":effect")[0]  # moving to the goal needs it unlocked


def test_the_learned_domain_is_valid_pddl(tmp_path):
    from surmount.symbolic.pddl_io import parse_domain

    _run(tmp_path, "Gate")
    domain = parse_domain((tmp_path / "unified__Gate__seed0" / "learned_domain.pddl").read_text())
    assert {"move_to_button", "move_to_goal", "move_to_home"} <= {o.name for o in domain.operators}
    # the token moved along only while held: the learned model must still pick it up first
    from surmount.envs import family
    from surmount.planning import make_planner

    task = family("PointRooms").world().task
    plan = make_planner().solve(task.with_domain(domain)).lines()
    assert plan[0].startswith("(pick") and "move_to_button" in plan[1]


def test_the_search_finds_a_via_point_around_the_pillar(tmp_path):
    s = _run(tmp_path, "Pillar")
    assert s["converged"] and s["success_post"] == 1.0
    assert s["stage_resolved"] == "search" and s["novelty_class"] == "global" and not s["plan_changed"]
    assert s["repair"]["params"]["via"] != "none"
    per_stage = s["steps_per_stage"]
    assert per_stage["discovery"] > 0 and per_stage["search"] > 0
    assert sum(per_stage.values()) == s["steps"] == s["T_adapt"]


@pytest.fixture
def restore_novelties():
    before = NOVELTIES.snapshot()
    yield
    NOVELTIES.restore(before)


@pytest.mark.parametrize("cls", [Gate, Pillar])
def test_a_novelty_under_a_random_name_gives_the_same_run(tmp_path, cls, restore_novelties):
    keys = (
        "T_adapt",
        "success_post",
        "stage_resolved",
        "novelty_class",
        "plan_changed",
        "steps_per_stage",
        "repair",
    )
    original = _run(tmp_path / "a", cls.__name__)
    renamed = _run(tmp_path / "b", _renamed(cls))
    assert {k: renamed[k] for k in keys} == {k: original[k] for k in keys}


def test_the_summary_tells_the_story_and_the_repair_reloads(tmp_path):
    from surmount.envs import family
    from surmount.executors.store import load_executor

    s = _run(tmp_path, "Gate")
    out = tmp_path / "unified__Gate__seed0"
    on_disk = json.loads((out / "summary.json").read_text())
    for key in ("stage_resolved", "novelty_class", "plan_changed", "steps_per_stage", "story"):
        assert on_disk[key] == s[key]
    assert [e["stage"] for e in s["story"]][0] == "replan"
    fam = family("PointRooms")
    world = fam.world()
    x = load_executor(out / "executor", world.task, fam)
    assert x.kind == "skill" and x.operator == "move"
    assert json.loads((out / "executor" / "agent.json").read_text())["agent"] == "unified"


def test_an_unresolved_run_spends_its_budget_and_says_so(tmp_path):
    s = _run(tmp_path, "Mirror", max_steps=600)
    assert not s["converged"] and s["steps"] >= 600
    assert s["steps_per_stage"]["search"] > 0  # escalated, and the search spent the rest
    if s["stage_resolved"] is None:
        assert s["novelty_class"] is None


def test_the_searched_repair_reloads_as_a_parametrised_executor(tmp_path):
    from surmount.envs import family
    from surmount.executors.store import load_executor

    s = _run(tmp_path, "Pillar")
    fam = family("PointRooms")
    x = load_executor(tmp_path / "unified__Pillar__seed0" / "executor", fam.world().task, fam)
    assert x.kind == "control" and x.meta["params"] == s["repair"]["params"]
    assert x.policy.via is not None


def test_pickplace_move_parameters_default_to_the_pre_novelty_motion():
    from surmount.envs.pickplace.executors import MOVE_PARAMETERS, TRANSPORT_Z, parametrised_move

    x = parametrised_move("move/p", {})
    assert {p.name: p.default for p in MOVE_PARAMETERS}["transport_z"] == TRANSPORT_Z
    assert (x.policy.transport_z, x.policy._named, x.policy.release_offset) == (TRANSPORT_Z, (), (0.0, 0.0))
    assert x.max_steps == 500


def test_step_zero_evaluates_the_pre_novelty_agent(tmp_path):
    """An untrained executor's drift must not count as adaptation: before any training the
    evaluation runs the pre-novelty agent, without asking the learner for an executor."""
    from types import SimpleNamespace

    from surmount.experiments.evaluator import Evaluator
    from surmount.experiments.harness import _Adaptation
    from surmount.experiments.rundir import RunDir

    cfg = AdaptConfig(
        env="PointRooms", novelty="Gate", agent="sac", max_steps=100, eval_every=100, eval_episodes=2
    )
    ad = _Adaptation(cfg, RunDir(tmp_path), progress=False)
    ad.evaluator = Evaluator(cfg.evaluation_spec())

    class Untrained:
        steps, name = 0, "untrained"
        context = SimpleNamespace(operator=SimpleNamespace(name="move"))

        def executor(self, name):
            raise AssertionError("step 0 asked for a learned executor")

    scores = ad._scores(Untrained())
    assert scores.success_rate == 0.0  # the pre-novelty agent meets the locked gate


def test_discovery_leads_the_search_to_where_an_unknown_effect_happened(tmp_path):
    """Entering the button area unlocks the gate, an effect no operator of the domain has: the
    search's nominal via-point becomes the button (the lead of stage 1 for stage 2)."""
    from surmount.envs import family
    from surmount.learning.agents.unified import UnifiedAgent, UnifiedConfig
    from surmount.learning.agents.unified.search import search_anchor
    from tests.families.pointrooms import adapt_context

    fam = family("PointRooms")
    ctx = adapt_context("Gate", tmp_path)
    agent = UnifiedAgent(UnifiedConfig(), ctx)
    agent.setup()
    assert search_anchor(fam.parametrised["move"], agent.shared) == {}  # nothing learned yet
    agent.learn(400)
    assert agent.shared.resolved_by == "discovery"
    assert search_anchor(fam.parametrised["move"], agent.shared) == {"via": "button"}


@pytest.mark.parametrize("where", ["failure", "any"])
def test_the_searched_repair_applies_where_repair_initiation_says(tmp_path, where):
    """``failure``: I of the impasse (the default); ``any``: every grounding of the operator (a
    novelty on every road, like ice). The search and its verification are the same."""
    from surmount.envs import family
    from surmount.executors.store import load_executor

    cfg = AdaptConfig(
        env="PointRooms",
        novelty="Pillar",
        agent="unified",
        max_steps=3000,
        eval_every=200,
        eval_episodes=5,
        agent_params={"repair_initiation": where},
    )
    s = run_adaptation(cfg, tmp_path / "run", progress=False)
    assert s["stage_resolved"] == "search"
    fam = family("PointRooms")
    x = load_executor(tmp_path / "run" / "executor", fam.world().task, fam)
    assert (x.initiation is None) == (where == "any")


SAVED_KEYS = {
    "stage",
    "stage_steps",
    "episodes",
    "discovery_episodes",
    "resolved_by",
    "offered",
    "found",
    "partial",
    "plan_after",
    "story",
    "transitions",
    "search",
    "search_retry",
    "search_pending",
    "residual_base",
}
"""The keys of a checkpoint's ``unified.json``: the format earlier runs wrote, which must still load."""


def test_a_killed_run_resumes_in_its_stage_from_the_checkpoint(tmp_path, monkeypatch):
    """Killed after its first checkpoint (in the search, 200 steps), the run resumes there: the
    story goes on without repeating itself and every step is charged to a stage once."""
    from tests.resume import cut_after_first_checkpoint

    cfg = AdaptConfig(
        env="PointRooms", novelty="Pillar", agent="unified", max_steps=3000, eval_every=200, eval_episodes=5
    )
    cut_after_first_checkpoint(cfg, tmp_path / "run", monkeypatch)
    saved = json.loads((tmp_path / "run" / "checkpoints" / "latest" / "unified.json").read_text())
    assert set(saved) == SAVED_KEYS
    assert saved["stage"] == "search" and saved["stage_steps"]["search"] > 0
    s = run_adaptation(cfg, tmp_path / "run", progress=False)
    assert s["converged"] and s["stage_resolved"] == "search"
    assert [e["stage"] for e in s["story"]] == ["replan", "discovery", "search"]
    assert s["steps_per_stage"]["discovery"] == saved["stage_steps"]["discovery"]
    assert sum(s["steps_per_stage"].values()) == s["steps"] == s["T_adapt"]


def test_a_stage_added_to_the_order_runs_in_its_place(tmp_path):
    """Adding a stage is one entry in ``make_stages``: it runs in its place, and its hand-over
    goes into the story like the others'."""
    from surmount.learning.agents.unified import UnifiedAgent, UnifiedConfig
    from surmount.learning.agents.unified.stage import Stage, hand_over
    from tests.families.pointrooms import adapt_context

    class NothingToTry(Stage):
        name = "nothing"

        def run(self, budget, ctx):
            return hand_over("nothing to try")

    class Agent(UnifiedAgent):
        def make_stages(self):
            return (NothingToTry(), *super().make_stages())

    agent = Agent(UnifiedConfig(), adapt_context("Gate", tmp_path))
    agent.setup()
    agent.learn(400)
    assert agent.shared.story[1] == {"stage": "nothing", "steps": 0, "outcome": "nothing to try"}
    assert agent.shared.resolved_by == "discovery" and agent.shared.stage_steps["nothing"] == 0
    agent.close()


def test_transfer_says_so_when_the_agent_cannot_warm_start(tmp_path):
    """The unified agent has no policy to warm-start: ``--transfer`` warns, and its event says so,
    instead of passing in silence (its prior still serves through the library)."""
    import json

    _run(tmp_path, "Gate", seed=0)
    prior = tmp_path / "unified__Gate__seed0" / "executor"
    meta = json.loads((prior / "executor.json").read_text())
    meta["initiation"] = [*meta["initiation"], "(not (holding t))"]  # it does not serve the meeting
    (prior / "executor.json").write_text(json.dumps(meta))
    cfg = AdaptConfig(
        env="PointRooms",
        novelty="Gate",
        agent="unified",
        seed=1,
        max_steps=3000,
        eval_every=200,
        eval_episodes=5,
        prior_executors=(str(prior),),
        transfer=True,
    )
    with pytest.warns(UserWarning, match="agent 'unified' does not warm-start from a prior executor"):
        run_adaptation(cfg, tmp_path / "transfer", progress=False)
    events = (tmp_path / "transfer" / "events.jsonl").read_text()
    assert '"event": "warm_start_unsupported"' in events and '"event": "warm_start",' not in events
