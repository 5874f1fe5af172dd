max_steps: 30000
eval_every: 2000
eval_episodes: 10
threshold: 0.9
stop_at_convergence: true
eval_seed: 100000
eval_fallback: false
env: PickPlaceCan
novelty: RotatedFrame
agent: unified
seed: 0
agent_params:
  residual_sac:
    shaping: fitness
world: {}
prior_executors: []
transfer: false
