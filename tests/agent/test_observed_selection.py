"""Issue 35, item 1: executor selection without the novelty's label, on PointRooms.

The library holds the scripted *move* and one learned executor per novelty (faked from what would
be learned: the family's parametrised *move* at the via-point that solves the novelty, or the
mirrored motion a control learns under Mirror), each with I from the state where *move* failed
under its novelty and tagged with its novelty, as the harness tags learned executors. The
novelties then come and go, unannounced; the agent, told nothing, must serve each with the
executor made for it. Gate shows in the detected state (``locked``) and so in I; Pillar and Mirror
do not show in it at all, so that only the record of this run (and the early failure detection
that makes a wrong try cheap) can tell them apart.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from surmount.agent import AgentConfig, PlanningAgent
from surmount.envs import family
from surmount.errors import ValidationError
from surmount.executors import Executor, ExecutorRecord
from surmount.executors.selection import record_context
from surmount.experiments.online import Deployment, NoveltyPhase
from surmount.novelties import NoveltySpec, apply_novelties
from surmount.planning import make_planner
from tests.families.pointrooms import MovePolicy, register

register()

PHASE_EPISODES = 6
SETTLED = 3
"""The last episodes of each phase, which must all succeed with the executor made for its novelty."""


class MirroredMove(MovePolicy):
    """The scripted motion with x reversed while the token is held: what a control learned under
    Mirror does (an oracle, in place of a training run)."""

    def act(self, world):
        action = super().act(world)
        if world.holding:
            action = action.copy()
            action[0] = -action[0]
        return action


def _failure_state(fam, novelty):
    """The detected state where *move* starts under ``novelty`` (where the impasse is met)."""
    world = fam.world()
    apply_novelties(world, novelty, seed=0)
    world.reset(0)
    PlanningAgent(world, fam.make_library(), make_planner()).reach("move")
    return world.detect()


def _learned(fam, novelty: str) -> Executor:
    """The executor that repairs *move* under ``novelty``, as a learner would leave it."""
    spec = fam.parametrised["move"]
    made = {
        "Gate": lambda name: spec.make(name, {"via": "button"}),
        "Pillar": lambda name: spec.make(name, {"via": "grid", "via_x": 0.55, "via_y": 0.7}),
        "Mirror": lambda name: Executor(name, "move", MirroredMove(), max_steps=60),
    }[novelty](f"move/learned-{novelty.lower()}")
    initiation = fam.initiation(_failure_state(fam, novelty))
    return dataclasses.replace(made, initiation=initiation, novelty_pattern=frozenset({novelty}))


def _run(novelties: tuple[str, str], selection: str) -> tuple[list[dict], list[NoveltyPhase]]:
    """Two clean episodes, then ``a``, ``b`` and ``a`` again, ``PHASE_EPISODES`` each."""
    fam = family("PointRooms")
    world = fam.world()
    library = fam.make_library()
    for n in novelties:
        library.add(_learned(fam, n))
    config = AgentConfig(selection=selection, stall_steps=10)
    agent = PlanningAgent(world, library, make_planner(), config, record=ExecutorRecord(record_context(fam)))
    a, b = novelties
    starts = [2 + k * PHASE_EPISODES for k in range(3)]
    phases = [
        NoveltyPhase(NoveltySpec.coerce(n, "PointRooms"), s, s + PHASE_EPISODES)
        for n, s in zip((a, b, a), starts, strict=True)
    ]
    deployment = Deployment(agent, phases, seed=0)
    episodes = [deployment.episode(ep) for ep in range(starts[-1] + PHASE_EPISODES)]
    assert not agent.novelty_patterns
    return episodes, phases


def _first_move(episode: dict) -> str:
    """The executor the agent tried first for *move* in this episode."""
    return next(t[0] for t in episode["trials"] if t[1] == "move")


def _served(episodes: list[dict], phases: list[NoveltyPhase]) -> list[str]:
    """What went wrong, phase by phase: empty when every phase settled on its own executor."""
    wrong = []
    for phase in phases:
        right = f"move/learned-{phase.novelty.names[0].lower()}"
        during = [e for e in episodes if phase.on(e["episode"])]
        failed = [e["episode"] for e in during if not e["success"]]
        if failed != [e["episode"] for e in during[: len(failed)]]:
            wrong.append(f"{phase.novelty} from {phase.inject_at}: failed again after a success: {failed}")
        for e in during[-SETTLED:]:
            if not e["success"] or _first_move(e) != right or e["used"].get("move") != right:
                wrong.append(
                    f"{phase.novelty} episode {e['episode']}: first {_first_move(e)}, used {e['used']}"
                )
    return wrong


@pytest.mark.parametrize("novelties", [("Gate", "Pillar"), ("Pillar", "Mirror"), ("Mirror", "Pillar")])
def test_observed_selection_serves_each_novelty_with_its_executor_untold(novelties):
    episodes, phases = _run(novelties, "observed")
    assert _served(episodes, phases) == []
    # a switch costs at most two episodes: the one that finds the old executor failing, and one
    # more where an executor untried here goes first
    for phase in phases:
        during = [e for e in episodes if phase.on(e["episode"])]
        assert sum(not e["success"] for e in during) <= 2, [e["used"] for e in during]
    assert all(e["success"] for e in episodes[:2])  # before any novelty


@pytest.mark.parametrize("novelties", [("Gate", "Pillar"), ("Pillar", "Mirror")])
def test_the_label_rule_told_nothing_cannot_tell_them_apart(novelties):
    """The same runs under the paper's rule, which without a label tries the scripted executor
    first in every episode: the check above fails on it (it can fail)."""
    episodes, phases = _run(novelties, "label")
    assert _served(episodes, phases) != []
    assert all(_first_move(e) == "move/scripted" for e in episodes)


def test_the_observed_selection_is_told_no_novelty():
    fam = family("PointRooms")
    agent = PlanningAgent(fam.world(), fam.make_library(), make_planner(), AgentConfig(selection="observed"))
    with pytest.raises(ValidationError, match="observed selection is told no novelty"):
        agent.novelty_patterns = frozenset({"Pillar"})
    with pytest.raises(ValidationError, match="told no novelty"):
        PlanningAgent(
            fam.world(),
            fam.make_library(),
            make_planner(),
            AgentConfig(selection="observed"),
            novelty_patterns=frozenset({"Pillar"}),
        )


def test_the_ranking_ignores_the_novelty_tags():
    """Swapping the executors' novelty tags changes nothing of a run: the rule never reads them."""
    fam = family("PointRooms")
    runs = []
    for swap in (False, True):
        world = fam.world()
        library = fam.make_library()
        learned = [_learned(fam, n) for n in ("Pillar", "Mirror")]
        if swap:
            tags = [x.novelty_pattern for x in learned][::-1]
            learned = [dataclasses.replace(x, novelty_pattern=t) for x, t in zip(learned, tags, strict=True)]
        for x in learned:
            library.add(x)
        agent = PlanningAgent(world, library, make_planner(), AgentConfig(selection="observed"))
        apply_novelties(world, "Mirror", seed=0)
        runs.append([agent.run_episode(i, seed=i).executed for i in range(4)])
    names = [[[r.executor for r in ep] for ep in run] for run in runs]
    assert names[0] == names[1]
    assert np.mean([any(r.succeeded and r.executor.endswith("mirror") for r in ep) for ep in runs[0]]) > 0.5
