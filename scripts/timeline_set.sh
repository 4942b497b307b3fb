#!/usr/bin/env bash
# Writes the plans and timelines that a change to the execution engine must leave as they are:
# the house (one robot, two robots, planned for two), the own-magazines cells (one and two
# robots) and scattered scenes 1-15 (one robot, two robots, planned for two), into OUT_DIR.
# Compare two such folders with scripts/compare_timelines.py.
#   scripts/timeline_set.sh build/release/fabplan OUT_DIR
set -euo pipefail
exe=$(realpath "$1")
out=$2
src=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$out"
cd "$out"
sim() {  # NAME PLAN [simulate options...]; exit 1 (issues found) is a result, not a failure
  local name=$1 plan=$2
  shift 2
  "$exe" simulate "$plan" --json "$name.timeline.json" "$@" >"$name.out" || [[ $? -eq 1 ]]
}
"$exe" plan -q --json house.plan.json >/dev/null
sim house-1 house.plan.json
sim house-2 house.plan.json --robots 2
"$exe" plan -q --robots 2 --json house-for-2.plan.json >/dev/null
sim house-for-2 house-for-2.plan.json
for n in one-robot two-robots; do
  cell="$src/examples/cells/$n-own-feeders.json"
  "$exe" plan -q --cell "$cell" --json "magazines-$n.plan.json" >/dev/null
  sim "magazines-$n" "magazines-$n.plan.json" --cell "$cell" --reassign
done
for seed in $(seq 1 15); do
  "$exe" plan -q --scatter "$seed" --json "scatter-$seed.plan.json" >/dev/null
  sim "scatter-$seed-1" "scatter-$seed.plan.json"
  sim "scatter-$seed-2" "scatter-$seed.plan.json" --robots 2
  "$exe" plan -q --scatter "$seed" --robots 2 --json "scatter-$seed-for-2.plan.json" >/dev/null
  sim "scatter-$seed-for-2" "scatter-$seed-for-2.plan.json"
done
ls "$out"/*.timeline.json | wc -l | xargs echo "timeline_set: timelines written:"
