# Flat SAC on Driving (issue 12), the baseline of sweeps/driving_hierarchy.yaml under its protocol:
# SAC on the failed operator's MDP from scratch, its episodes starting where the failed operator
# starts (start: failure), [256, 256] networks, 1 000 random steps first (sweeps/impasse_comparison.yaml).
#   surmount sweep sweeps/driving_flat_sac.yaml --out results/driving_flat_sac --workers 2
name: driving-flat-sac
env: Driving
agents: [sac]
novelties: [Obstacle, Ice, TireRain, Obstacle+Ice, Obstacle+Mist]
seeds: [0, 1]
max_steps: 10000
eval_every: 1000
eval_episodes: 20
threshold: 0.9
agent_params:
  start: failure
  learning_starts: 1000
  net_arch: [256, 256]
  buffer_size: 200000
