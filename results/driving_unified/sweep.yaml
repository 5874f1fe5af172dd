max_steps: 30000
eval_every: 1000
eval_episodes: 20
threshold: 0.9
stop_at_convergence: true
eval_seed: 100000
eval_fallback: false
name: driving-unified
env: Driving
agents:
- unified
novelties:
- Obstacle
- Obstacle+Mist
seeds:
- 0
- 1
agent_params: {}
agent_overrides: {}
world: {}
