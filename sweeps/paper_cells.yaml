# Issue 38: the paper's own cells. PRM&ICM, HyGOAL and flat SAC on Elevated (the seed's Table I:
# PRM&ICM first, T_adapt 98k), 2 seeds, cap 200k, 10 evaluation episodes every 10k steps,
# threshold 0.8 (the paper's), the learned executor alone, disjoint seeds (issue 32); the agents'
# faithful settings (docs/design.md) with the networks, learning start and buffer of the earlier
# Pick&Place comparison (prm_icm_pickplace.yaml). PRM&ICM on Door is paper_cells_door.yaml. One
# run is 2-5 h on one core of the 2-core machine (20-30 steps/s when it has the core alone).
max_steps: 200000
eval_every: 10000
eval_episodes: 10
threshold: 0.8
stop_at_convergence: true
eval_seed: 100000
eval_fallback: false
name: paper-cells
env: PickPlaceCan
agents: [prm_icm, hygoal, sac]
novelties: [Elevated]
seeds: [0, 1]
agent_params:
  net_arch: [256, 256]
  learning_starts: 1000
  buffer_size: 200000
