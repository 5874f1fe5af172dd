# The unified agent on Driving with repair_initiation: any: a re-parametrised controller the
# search verified at the impasse's road applies on every road. Ice and rain are on every road; with
# the default (failure), the repair was used on the impasse's road only and the evaluation's other
# roads kept the failing scripted controller. Protocol of driving_unified.yaml.
#   surmount sweep sweeps/driving_unified_anywhere.yaml --out results/driving_unified_anywhere --workers 1
name: driving-unified-anywhere
env: Driving
agents: [unified]
novelties: [Ice, TireRain, Obstacle+Ice]
seeds: [0, 1]
max_steps: 20000
eval_every: 1000
eval_episodes: 20
threshold: 0.9
agent_params:
  repair_initiation: any
