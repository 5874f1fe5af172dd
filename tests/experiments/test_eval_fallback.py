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
            names = [x.name for x in library.executors("move")]
            assert ("move/learned" in names) and (len(names) > 1) == fallback
            rates[fallback] = evaluator.evaluate(learned).success_rate
    assert rates == {True: 1.0, False: 0.0}


def test_the_switch_is_a_protocol_field_with_the_faithful_default():
    assert AdaptConfig().evaluation_spec().fallback is True
    assert AdaptConfig(eval_fallback=False).evaluation_spec().fallback is False
