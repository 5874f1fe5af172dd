max_steps: 30000
eval_every: 1000
eval_episodes: 20
threshold: 0.9
stop_at_convergence: true
eval_seed: 100000
eval_fallback: false
env: PickPlaceCan
novelty: Obstacle
agent: unified
seed: 2
agent_params: {}
world: {}
prior_executors:
- /work/runs/sequence/unified_observed_seed2/01_Hole/executor
transfer: false
selection: observed
