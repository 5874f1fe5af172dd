max_steps: 10000
eval_every: 1000
eval_episodes: 20
threshold: 0.9
stop_at_convergence: true
eval_seed: 100000
eval_fallback: true
env: Driving
novelty: Obstacle+Mist
agent: hierarchy
seed: 3
agent_params:
  control_rollback: 0.2
world: {}
prior_executors: []
transfer: false
