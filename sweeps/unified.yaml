# The unified agent (issue: break impasses in minutes) on the five Pick&Place novelties, 5 seeds,
# evaluated every 1 000 steps on 20 full-task episodes, converged at a success rate of 0.9.
name: unified
env: PickPlaceCan
agents: [unified]
novelties: [Door, Lightoff, Elevated, Obstacle, Hole]
seeds: [0, 1, 2, 3, 4]
max_steps: 30000
eval_every: 1000
eval_episodes: 20
threshold: 0.9
