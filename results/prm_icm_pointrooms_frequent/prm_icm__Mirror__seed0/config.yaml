max_steps: 6000
eval_every: 500
eval_episodes: 10
threshold: 0.9
stop_at_convergence: true
eval_seed: 100000
eval_fallback: true
env: PointRooms
novelty: Mirror
agent: prm_icm
seed: 0
agent_params:
  free_actions: true
  net_arch:
  - 64
  - 64
  learning_starts: 100
  buffer_size: 20000
  batch_size: 64
  max_episode_steps: 15
  icm_schedule: frequent
world: {}
prior_executors: []
transfer: false
