max_steps: 10000
eval_every: 1000
eval_episodes: 20
threshold: 0.9
stop_at_convergence: true
eval_seed: 100000
eval_fallback: true
env: Driving
novelty: Obstacle+Mist
agent: sac
seed: 1
agent_params:
  start: failure
  learning_starts: 1000
  net_arch:
  - 256
  - 256
  buffer_size: 200000
world: {}
prior_executors: []
transfer: false
