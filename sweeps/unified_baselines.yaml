# The issue's "hygoal and sac under the same evaluation" rows next to the unified agent
# (sweeps/unified.yaml): one seed, every 1 000 steps on 20 full-task episodes, with the settings of
# impasse_comparison.yaml. Each novelty runs past the unified agent's largest T_adapt on it:
# 7 000 steps here (Door 1 728, Lightoff 2 171, Elevated 2 839); Hole (9 015) and Obstacle (14 061)
# are in unified_baselines_hole.yaml (10 000) and unified_baselines_obstacle.yaml (15 000).
# The learned executor is evaluated alone (eval_fallback: false): with the scripted move tried after
# it, an untrained SAC drift through the activate area unlocked the door and Door "converged" at
# 1 000 steps.
name: unified-baselines
env: PickPlaceCan
agents: [sac, hygoal]
novelties: [Door, Lightoff, Elevated]
seeds: [0]
max_steps: 7000
eval_every: 1000
eval_episodes: 20
threshold: 0.9
eval_fallback: false
agent_params:
  net_arch: [256, 256]
  learning_starts: 1000
  buffer_size: 200000
