# Learning at impasses (issue 5): HyGOAL against the flat SAC baseline and RAPid-Learn on Door
# and Elevated, two seeds each, with the compute of a 2-core machine: [256, 256] networks for every
# agent (the paper's are [512, 512, 256]: 3.5x the update cost), a 50k-step cap (the paper's is
# 500k) and evaluations every 10k steps on 10 full-task episodes (the paper: 20k and 20).
name: impasse-comparison
env: PickPlaceCan
agents: [hygoal, sac, rapid]
novelties: [Door, Elevated]
seeds: [0, 1]
max_steps: 50000
eval_every: 10000
eval_episodes: 10
agent_params:
  net_arch: [256, 256]
  learning_starts: 1000
  buffer_size: 200000
