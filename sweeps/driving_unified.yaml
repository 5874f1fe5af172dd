# The unified agent on the second domain (issues 11 and 12): MetaDrive's town, the five driving
# novelties, seeds 0-1, under the protocol of sweeps/unified.yaml (20 full-task episodes every
# 1 000 steps, threshold 0.9), capped at 20 000 steps (the issue's Obstacle goal is 10k).
#   surmount sweep sweeps/driving_unified.yaml --out results/driving_unified --workers 1
name: driving-unified
env: Driving
agents: [unified]
novelties: [Obstacle, Ice, TireRain, Obstacle+Ice, Obstacle+Mist]
seeds: [0, 1]
max_steps: 20000
eval_every: 1000
eval_episodes: 20
threshold: 0.9
