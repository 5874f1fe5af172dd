max_steps: 30000
eval_every: 1000
eval_episodes: 20
threshold: 0.9
stop_at_convergence: true
eval_seed: 100000
eval_fallback: false
name: unified
env: PickPlaceCan
agents:
- unified
novelties:
- Door
- Lightoff
- Elevated
- Obstacle
- Hole
seeds:
- 0
- 1
- 2
- 3
- 4
agent_params: {}
agent_overrides: {}
world: {}
