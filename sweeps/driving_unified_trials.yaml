# The unified agent on Driving's friction novelties after reach() stopped driving routes that
# never reach the failure (issue 12): before, 1 episode in 6-8 passed the failure's road and
# heading, so 20 000 steps bought about 20 trials (results/driving_unified/). Same protocol as
# sweeps/driving_unified.yaml.
#   surmount sweep sweeps/driving_unified_trials.yaml --out results/driving_unified_trials --workers 1
name: driving-unified-trials
env: Driving
agents: [unified]
novelties: [Ice, TireRain]
seeds: [0, 1]
max_steps: 20000
eval_every: 1000
eval_episodes: 20
threshold: 0.9
