# HyGOAL with the original reward (only at(can,drop), index 0: §11 quirk 2), on the settings of
# impasse_comparison.yaml, so that `surmount table` can put both variants side by side.
name: hygoal-index0
env: PickPlaceCan
agents: [hygoal_index0]
novelties: [Door, Elevated]
seeds: [0, 1]
max_steps: 50000
eval_every: 10000
eval_episodes: 10
agent_params:
  net_arch: [256, 256]
  learning_starts: 1000
  buffer_size: 200000
