# The issue's "hygoal and sac under the same evaluation" rows next to the unified agent
# (sweeps/unified.yaml) on Obstacle: the unified agent's largest T_adapt there was 14 061, so these run to
# 15000 steps. The rest is unified_baselines.yaml.
name: unified-baselines-obstacle
env: PickPlaceCan
agents: [sac, hygoal]
novelties: [Obstacle]
seeds: [0]
max_steps: 15000
eval_every: 1000
eval_episodes: 20
threshold: 0.9
eval_fallback: false
agent_params:
  net_arch: [256, 256]
  learning_starts: 1000
  buffer_size: 200000
