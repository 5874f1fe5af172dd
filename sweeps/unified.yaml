# The unified agent on the five Pick&Place novelties, 5 seeds, on the protocol of issue 32: a hard
# cap of 30 000 environment steps (every stage counts), 20 full-task episodes every 1 000 steps
# (and where the agent offers a repair), threshold 0.9, the learned executor evaluated alone,
# training episodes seeded apart from the evaluation's (surmount.seeds).
#   surmount sweep sweeps/unified.yaml --out results/unified
name: unified
env: PickPlaceCan
agents: [unified]
novelties: [Door, Lightoff, Elevated, Obstacle, Hole]
seeds: [0, 1, 2, 3, 4]
max_steps: 30000
eval_every: 1000
eval_episodes: 20
threshold: 0.9
eval_fallback: false
