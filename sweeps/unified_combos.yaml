# The unified agent under two compositions of Pick&Place novelties, on the protocol of
# sweeps/unified.yaml (issue 32).
#   surmount sweep sweeps/unified_combos.yaml --out results/unified_combos
name: unified-combos
env: PickPlaceCan
agents: [unified]
novelties: [Door+Elevated, Obstacle+Lightoff]
seeds: [0, 1, 2, 3, 4]
max_steps: 30000
eval_every: 1000
eval_episodes: 20
threshold: 0.9
eval_fallback: false
