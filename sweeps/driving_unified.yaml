# The unified agent on the second domain: MetaDrive's town, seeds 0-1, on the protocol of
# sweeps/unified.yaml (issue 32: a hard cap of 30 000 steps, 20 full-task episodes every 1 000
# steps, threshold 0.9, the learned executor alone where it applies, training seeds apart).
# Ice, TireRain and Obstacle+Ice are left out this round: their runs go to the cap (about 25 min
# each on the 2-core machine; before issue 32 none converged within 20 000 steps).
#   surmount sweep sweeps/driving_unified.yaml --out results/driving_unified --workers 2
name: driving-unified
env: Driving
agents: [unified]
novelties: [Obstacle, Obstacle+Mist]
seeds: [0, 1]
max_steps: 30000
eval_every: 1000
eval_episodes: 20
threshold: 0.9
eval_fallback: false
