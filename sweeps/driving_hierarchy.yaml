# The nested hierarchy on Driving (issue 12): the paper's dispatch by the novelty's given class
# (Obstacle local: a PPO skill over the lane options; the others global: a residual SAC control
# executor on the pre-novelty controller). Seeds 0-1, 20 full-task episodes every 1 000 steps,
# threshold 0.9 (sweeps/driving_unified.yaml's protocol), capped at 10 000 steps: the issue's
# Obstacle goal, and what two cores afford (a global run is about 10 core-minutes). Its flat
# baseline: sweeps/driving_flat_sac.yaml. The global control is pinned to its first version (a
# residual of the failed operator alone, applicable where it failed, episodes running on after
# the base gives up), which these runs measured; sweeps/driving_hierarchy_global.yaml runs the
# current one.
#   surmount sweep sweeps/driving_hierarchy.yaml --out results/driving_hierarchy --workers 2
name: driving-hierarchy
env: Driving
agents: [hierarchy]
novelties: [Obstacle, Ice, TireRain, Obstacle+Ice, Obstacle+Mist]
seeds: [0, 1]
max_steps: 10000
eval_every: 1000
eval_episodes: 20
threshold: 0.9
agent_params:
  locality: label  # the paper's rule, the default when these ran (now parts)
  control_initiation: failure
  control:
    operators: failed
    end_on_give_up: false
    correction: action
