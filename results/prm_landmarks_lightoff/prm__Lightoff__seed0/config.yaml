max_steps: 7000
eval_every: 1000
eval_episodes: 20
threshold: 0.9
stop_at_convergence: true
eval_seed: 100000
eval_fallback: true
env: PickPlaceCan
novelty: Lightoff
agent: prm
seed: 0
agent_params:
  imagination_landmarks: true
  net_arch:
  - 256
  - 256
  learning_starts: 1000
  buffer_size: 200000
world: {}
prior_executors: []
transfer: false
