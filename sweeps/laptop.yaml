# A small sweep that fits a laptop: the flat SAC baseline on two novelties, two seeds, a reduced
# cap, [256, 256] networks. About 7 minutes on two cores (6 min 52 s measured: docs/notes/
# 2026-12-23-benchmarks-before-issue-32.md, "A real sweep, local and on Ray").
name: laptop
env: PickPlaceCan
agents: [sac]
novelties: [Door, Elevated]
seeds: [0, 1]
max_steps: 3000
eval_every: 1500
eval_episodes: 4
agent_params:
  net_arch: [256, 256]
  learning_starts: 500
  buffer_size: 50000
