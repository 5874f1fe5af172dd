#!/usr/bin/env bash
# The behaviour check of a refactor: the same seeded runs before and after must write the same
# summary.json and results.csv (wall-clock columns aside). Usage:
#   benchmarks/behaviour_runs.sh OUT_DIR [SRC_DIR]     (SRC_DIR: a checkout's src/ to run instead)
#   python benchmarks/compare_runs.py BEFORE_DIR AFTER_DIR
set -euo pipefail
out=$1
[ $# -ge 2 ] && export PYTHONPATH=$2
S=${SURMOUNT:-.venv/bin/surmount}
mkdir -p "$out"
for nov in none Hole Elevated Obstacle Door Lightoff; do
  args=(); [ "$nov" != none ] && args=(--novelty "$nov")
  $S run --env PickPlaceCan "${args[@]}" --episodes 10 --seed 0 --out "$out/run_$nov" > "$out/run_$nov.log" 2>&1
done
for agent in sac hygoal; do
  $S adapt --novelty Door --agent "$agent" --seed 0 --max-steps 3000 --eval-every 1500 --eval-episodes 3 \
    --set learning_starts=1000 --set net_arch=[64,64] --set buffer_size=10000 --quiet \
    --out "$out/adapt_$agent" > "$out/adapt_$agent.log" 2>&1
done
for nov in Door Elevated; do
  $S adapt --novelty "$nov" --agent unified --seed 0 --max-steps 3000 --eval-every 1000 --eval-episodes 5 --quiet \
    --out "$out/unified_$nov" > "$out/unified_$nov.log" 2>&1
done
$S adapt --env Driving --novelty Obstacle --agent hierarchy --seed 0 --max-steps 2000 --eval-every 1000 \
  --eval-episodes 5 --quiet --out "$out/hierarchy_Obstacle" > "$out/hierarchy_Obstacle.log" 2>&1
echo done
