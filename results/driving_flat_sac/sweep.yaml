max_steps: 10000
eval_every: 1000
eval_episodes: 20
threshold: 0.9
stop_at_convergence: true
eval_seed: 100000
eval_fallback: true
name: driving-flat-sac
env: Driving
agents:
- sac
novelties:
- Obstacle
- Ice
- TireRain
- Obstacle+Ice
- Obstacle+Mist
seeds:
- 0
- 1
agent_params:
  start: failure
  learning_starts: 1000
  net_arch:
  - 256
  - 256
  buffer_size: 200000
agent_overrides: {}
world: {}
