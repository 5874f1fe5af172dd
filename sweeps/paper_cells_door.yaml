# Issue 38: PRM&ICM on Door (the seed's Table I puts HyGOAL first there, 138k); the settings of
# paper_cells.yaml.
max_steps: 200000
eval_every: 10000
eval_episodes: 10
threshold: 0.8
stop_at_convergence: true
eval_seed: 100000
eval_fallback: false
name: paper-cells-door
env: PickPlaceCan
agents: [prm_icm]
novelties: [Door]
seeds: [0, 1]
agent_params:
  net_arch: [256, 256]
  learning_starts: 1000
  buffer_size: 200000
