"""``eval_fallback``: whether a failed learned executor is followed by its operator's scripted one in
an evaluation (faithful: yes), or judged alone."""

import numpy as np
import pytest

from surmount.executors import Executor
from surmount.experiments.evaluator import EvaluationSpec, Evaluator, WorldSpec
from surmount.experiments.harness import AdaptConfig
from tests.families.pointrooms import register

register()


class GiveUp:
    """A learned move that gives up at once (an untrained policy, at its worst)."""

    def reset(self, world, operator):
        pass

    def act(self, world):
        return None


class StandStill:
    def reset(self, world, operator):
        pass

    def act(self, world):
        return np.zeros(3)


@pytest.mark.parametrize("policy", [GiveUp(), StandStill()])
def test_a_failing_learned_executor_passes_only_with_the_scripted_fallback(policy):
    learned = Executor("move/learned", "move", policy, max_steps=20)
    rates = {}
    for fallback in (True, False):
        spec = EvaluationSpec(WorldSpec("PointRooms"), episodes=4, eval_seed=0, fallback=fallback)
        with Evaluator(spec) as evaluator:
            library = evaluator.library(learned)
            evaluator.world.reset(0)
            here = [x.name for x in library.candidates("move", evaluator.world.detect())]
            assert here[0] == "move/learned" and (len(here) > 1) == fallback
            rates[fallback] = evaluator.evaluate(learned).success_rate
    assert rates == {True: 1.0, False: 0.0}


def test_the_switch_is_a_protocol_field_the_learned_executor_alone_by_default():
    assert AdaptConfig().evaluation_spec().fallback is False
    assert AdaptConfig(eval_fallback=True).evaluation_spec().fallback is True


def test_an_evaluation_tells_where_its_failed_episodes_failed():
    """The share of failed episodes whose first failure was where the evaluated executor applies:
    1 when the learned move fails (the scripted fallback fails after it), 0 when a learned pick
    works and the scripted move fails later, elsewhere."""

    class Nowhere:  # an I that never holds
        def holds(self, state) -> bool:
            return False

    spec = EvaluationSpec(WorldSpec("PointRooms", novelty="Gate"), episodes=4, eval_seed=0)
    with Evaluator(spec) as evaluator:
        here = evaluator.evaluate(Executor("move/learned", "move", GiveUp(), max_steps=20))
        pick = evaluator.library().executors("pick")[0]
        elsewhere = evaluator.evaluate(Executor("pick/learned", "pick", pick.policy, max_steps=30))
        nowhere = Executor("move/nowhere", "move", GiveUp(), max_steps=20, initiation=Nowhere())
        away = evaluator.evaluate(nowhere)
    assert here.success_rate == elsewhere.success_rate == 0.0  # the Gate's doorway is locked
    assert (here.failures_where_evaluated, elsewhere.failures_where_evaluated) == (1.0, 0.0)
    assert away.failures_where_evaluated == 0.0
    no_failure = EvaluationSpec(WorldSpec("PointRooms"), episodes=2, eval_seed=0, fallback=True)
    with Evaluator(no_failure) as evaluator:  # the scripted move after it: every episode passes
        assert evaluator.evaluate(Executor("move/learned", "move", GiveUp())).failures_where_evaluated is None


def test_without_the_fallback_the_scripted_executor_stays_where_the_learned_one_does_not_apply():
    """A repair whose I is the impasse's place claims nothing elsewhere: there the operator's
    scripted executor runs, as in the agent's library (a Driving plan's other roads)."""

    class Nowhere:
        def holds(self, state) -> bool:
            return False

    learned = Executor("move/learned", "move", GiveUp(), max_steps=20, initiation=Nowhere())
    spec = EvaluationSpec(WorldSpec("PointRooms"), episodes=2, eval_seed=0, fallback=False)
    with Evaluator(spec) as evaluator:
        assert evaluator.evaluate(learned).success_rate == 1.0  # the scripted move, everywhere
        assert evaluator.evaluate(Executor("move/l2", "move", GiveUp(), max_steps=20)).success_rate == 0.0
