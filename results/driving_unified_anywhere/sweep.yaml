max_steps: 20000
eval_every: 1000
eval_episodes: 20
threshold: 0.9
stop_at_convergence: true
eval_seed: 100000
eval_fallback: true
name: driving-unified-anywhere
env: Driving
agents:
- unified
novelties:
- Ice
- TireRain
- Obstacle+Ice
seeds:
- 0
- 1
agent_params:
  repair_initiation: any
agent_overrides: {}
world: {}
