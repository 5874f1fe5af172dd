"""The ``unified`` adaptation agent (issue 11): the cheapest repair first, escalating.

0. **Re-plan** in the restricted domain: the harness's first episode under the novelty already did
   it (§5.3); the agent exists only because that did not reach the goal, so it costs 0 steps here.
1. **Operator discovery** (:mod:`.discovery`): a plan over the executors the agent has, through
   operators learned from exploring with them; resolving here makes the novelty **local**.
2. **Skill-parameter search** (:mod:`.search`): the family's parametrised executor of the
   operator, or of the step where stage 1's plan failed; **global**.
3. **Residual control learning** (:mod:`.residual`): SAC on a correction of the best searched
   executor; **global**.

Each stage is a :class:`~.stage.Stage`; :class:`~.agent.UnifiedAgent` drives them in that order
(:meth:`~.agent.UnifiedAgent.learn`), a stage handing over to the next when it has spent its
budget (``discovery_episodes``; ``search_trials`` or ``search_steps``) or has nothing left to try.

Every environment step of every stage (plan prefixes, exploration, verification, search) counts
in :attr:`~.agent.UnifiedAgent.steps`, and a slice never takes more than it was given: the agent's
world ends its episode when the slice's steps are spent (:class:`~surmount.world.StepCap`),
mid-trial if it must. Every episode is seeded from the run's training streams
(:mod:`surmount.seeds`), never from the evaluation's. The agent reads the detector's states and
distances only; the novelty's label only tags the executor it returns (§5.2).
:meth:`~.agent.UnifiedAgent.describe_run` goes into the run's summary.
"""

from surmount.learning.agents.unified.agent import UnifiedAgent
from surmount.learning.agents.unified.config import UnifiedConfig

__all__ = ["UnifiedAgent", "UnifiedConfig"]
