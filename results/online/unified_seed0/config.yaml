env: PickPlaceCan
episodes: 200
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
  selection: observed
  stall_steps: 0
world: {}
executors: []
adapt:
  agent: unified
  budget_steps: 10000
  slice_steps: 500
  check_episodes: 2
  max_adaptations: 5
  agent_params: {}
schedule:
- Hole@20-60
- Elevated@80
- Door@140
