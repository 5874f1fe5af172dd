max_steps: 30000
eval_every: 1000
eval_episodes: 20
threshold: 0.9
stop_at_convergence: true
eval_seed: 100000
eval_fallback: false
agent: unified
seed: 2
novelties:
- Hole
- Elevated
- Obstacle
- Door
- Lightoff
agent_params: {}
env: PickPlaceCan
world: {}
transfer: false
selections:
- label
- observed
adapt_selection: observed
