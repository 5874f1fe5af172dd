max_steps: 30000
eval_every: 1000
eval_episodes: 20
threshold: 0.9
stop_at_convergence: true
eval_seed: 100000
eval_fallback: false
name: unified-combos
env: PickPlaceCan
agents:
- unified
novelties:
- Door+Elevated
- Obstacle+Lightoff
seeds:
- 0
agent_params: {}
agent_overrides: {}
world: {}
