# The nested hierarchy's global control on Driving (issue 12), as it is now: one residual SAC for
# every operator (the operator as a one-hot), applicable everywhere, its episodes ending when the
# base controller gives up. The global novelties of sweeps/driving_hierarchy.yaml, its protocol
# (seeds 0-1, 20 full-task episodes every 1 000 steps, threshold 0.9, cap 10 000 steps); that
# sweep pins the first version (a control of the failed operator, applicable where it failed).
# Its control corrects the controller's action (control.correction: action, the default until the
# parameter control of sweeps/driving_hierarchy_parameters.yaml; pinned so that the sweep reruns
# what results/driving_hierarchy_global holds).
#   surmount sweep sweeps/driving_hierarchy_global.yaml --out results/driving_hierarchy_global --workers 2
name: driving-hierarchy-global
env: Driving
agents: [hierarchy]
novelties: [Ice, TireRain, Obstacle+Ice, Obstacle+Mist]
seeds: [0, 1]
max_steps: 10000
eval_every: 1000
eval_episodes: 20
threshold: 0.9
agent_params:
  locality: label  # the paper's rule, the default when these ran (now parts)
  control:
    correction: action
