max_steps: 30000
eval_every: 1000
eval_episodes: 20
threshold: 0.9
stop_at_convergence: true
eval_seed: 100000
eval_fallback: false
env: PickPlaceCan
novelty: Hole
agent: unified
seed: 0
agent_params: {}
world:
  object: milk
prior_executors: []
transfer: false
selection: label
