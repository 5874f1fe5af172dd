# The nested hierarchy's global control on Driving (issue 12) with the control that sets the
# scripted controller's parameters every step (control.correction: parameters, what the default
# `auto` gave on Driving until pass_offset; control.tune pins its five settings) instead of
# correcting its action: Ice and TireRain, 4 seeds, the
# protocol of sweeps/driving_hierarchy_global.yaml (20 full-task episodes every 1 000 steps,
# threshold 0.9, cap 10 000 steps).
#   surmount sweep sweeps/driving_hierarchy_parameters.yaml --out results/driving_hierarchy_parameters --workers 2
name: driving-hierarchy-parameters
env: Driving
agents: [hierarchy]
novelties: [Ice, TireRain]
seeds: [0, 1, 2, 3]
max_steps: 10000
eval_every: 1000
eval_episodes: 20
threshold: 0.9
agent_params:
  control:
    tune: [cruise_mps, approach_mps, approach_m, turn_mps, speed_gain]
    correction: parameters
