max_steps: 6000
eval_every: 250
eval_episodes: 10
threshold: 0.9
stop_at_convergence: true
eval_seed: 100000
eval_fallback: true
env: PointRooms
novelty: Mirror
agent: residual
seed: 1
agent_params:
  net_arch:
  - 64
  - 64
  buffer_size: 20000
  batch_size: 64
  max_episode_steps: 15
  reward_success: 0.0
  algorithm: crossq
world: {}
prior_executors: []
transfer: false
