env: PickPlaceCan
episodes: 10
seed: 0
novelty: null
inject_at: 0
agent:
  planner: pyperplan
  planner_timeout_s: 10.0
  max_replans: 3
  use_prior_facts: true
  snapshots: false
  monitor: plan
  lost_limit: 2
  restriction: first_argument
world:
  robot: Panda
  object: cereal
executors: []
