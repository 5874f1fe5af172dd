max_steps: 3000
eval_every: 1500
eval_episodes: 3
threshold: 0.8
stop_at_convergence: true
eval_seed: 100000
eval_fallback: false
env: PickPlaceCan
novelty: Door
agent: sac
seed: 0
agent_params:
  learning_starts: 1000
  net_arch:
  - 64
  - 64
  buffer_size: 10000
world: {}
prior_executors: []
transfer: false
selection: label
