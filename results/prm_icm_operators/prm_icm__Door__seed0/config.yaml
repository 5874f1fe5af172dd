max_steps: 3000
eval_every: 3000
eval_episodes: 2
threshold: 0.8
stop_at_convergence: true
eval_seed: 100000
eval_fallback: true
env: PickPlaceCan
novelty: Door
agent: prm_icm
seed: 0
agent_params:
  net_arch:
  - 256
  - 256
world: {}
prior_executors: []
transfer: false
