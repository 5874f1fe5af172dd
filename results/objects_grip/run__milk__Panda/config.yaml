env: PickPlaceCan
episodes: 20
seed: 0
novelty: null
inject_at: 0
remove_at: null
agent:
  planner: pyperplan
  planner_timeout_s: 10.0
  max_replans: 3
  use_prior_facts: true
  snapshots: false
  monitor: plan
  lost_limit: 2
  restriction: first_argument
  selection: label
  stall_steps: 0
world:
  robot: Panda
  object: milk
executors: []
adapt: null
schedule: []
