# Stage 3 on the robot (issue 33): the unified agent on Pick&Place novelties that no re-plan and no
# point of an executor's search space repairs (docs/novelties.md, "Beyond the paper's five"), so
# that the search hands over after its 10 000 steps and the residual SAC learns a new control.
# A smaller protocol than the first section's, to fit this 2-core machine: cap 20 000 (the issue's
# goal), 10 evaluation episodes every 2 000 steps, threshold 0.9, one seed. About 35 min a run.
#   surmount sweep sweeps/stage3_new_novelties.yaml --out results/stage3_new_novelties/sparse
name: stage3-new-novelties
env: PickPlaceCan
agents: [unified]
novelties: [GripperInverted, RotatedFrame]
seeds: [0]
max_steps: 20000
eval_every: 2000
eval_episodes: 10
threshold: 0.9
eval_fallback: false
