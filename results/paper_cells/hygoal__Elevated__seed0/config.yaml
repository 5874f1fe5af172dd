max_steps: 200000
eval_every: 10000
eval_episodes: 10
threshold: 0.8
stop_at_convergence: true
eval_seed: 100000
eval_fallback: false
env: PickPlaceCan
novelty: Elevated
agent: hygoal
seed: 0
agent_params:
  net_arch:
  - 256
  - 256
  learning_starts: 1000
  buffer_size: 200000
world: {}
prior_executors: []
transfer: false
