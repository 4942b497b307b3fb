#!/usr/bin/env bash
# Builds the libFuzzer targets (preset fuzz: clang, ASan + UBSan) and runs each for SECONDS
# (default 60), one after the other: scripts/fuzz.sh [SECONDS] [TARGET...] (docs/fuzzing.md).
# Each run starts from a scratch copy of the committed corpus (fuzz/corpus/TARGET) plus what
# earlier runs found (build/fuzz/corpus/TARGET, where new entries go); crashes go to
# build/fuzz/findings/TARGET/. Exits 1 when any target found a crash, naming the reproducer.
set -euo pipefail
cd "$(dirname "$0")/.."

all_targets=(ldraw_reader plan_reader cell_reader timeline_reader plan_pipeline model_formats)
seconds=${1:-60}
if ! [[ $seconds =~ ^[1-9][0-9]*$ ]]; then
  echo "usage: scripts/fuzz.sh [SECONDS] [TARGET...] (targets: ${all_targets[*]})" >&2
  exit 2
fi
shift $(($# > 0 ? 1 : 0))
targets=("$@")
((${#targets[@]})) || targets=("${all_targets[@]}")
for t in "${targets[@]}"; do
  [[ " ${all_targets[*]} " == *" $t "* ]] || { echo "fuzz: unknown target $t (known: ${all_targets[*]})" >&2; exit 2; }
done

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j2

out=build/fuzz
dictionary_of() { case $1 in ldraw_reader | plan_pipeline) echo ldraw ;; *) echo json ;; esac; }  # model_formats: JSON mostly
max_len_of() { case $1 in plan_reader | timeline_reader) echo 16384 ;; *) echo 4096 ;; esac; }

# One target for `seconds`; prints its executions and returns 1 when it left a crash.
run_target() {
  local t=$1 scratch="$out/fuzz-scratch/$1" log="$out/fuzz-logs/$1.log"
  rm -rf "$scratch" && mkdir -p "$scratch" "$out/corpus/$t" "$out/findings/$t" "$out/fuzz-logs"
  cp fuzz/corpus/"$t"/* "$scratch"/
  cp -n "$out/corpus/$t"/* "$scratch"/ 2>/dev/null || true
  local started=$SECONDS status=0
  # New entries go to the first folder (build/fuzz/corpus/TARGET); the scratch copy is read only.
  "$out/fuzz/$t" "$out/corpus/$t" "$scratch" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -max_len="$(max_len_of "$t")" -dict="fuzz/dictionaries/$(dictionary_of "$t").dict" -print_final_stats=1 \
    -artifact_prefix="$out/findings/$t/" >"$log" 2>&1 || status=$?
  local executions
  executions=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  echo "fuzz: $t: ${executions:-?} executions in $((SECONDS - started)) s (log $log)"
  if ((status != 0)); then
    local found
    found=$(sed -n 's/^.*Test unit written to \(.*\)$/\1/p' "$log" | tail -1)
    echo "fuzz: $t FOUND A PROBLEM (exit $status): reproducer ${found:-see $log}" >&2
    # What it was: the exception's what(), the sanitizer's first line, a timeout or running out of memory.
    grep -m3 -E "what\(\)|runtime error|^==[0-9]+== ?ERROR|^SUMMARY" "$log" | sed 's/^/fuzz:   /' >&2 || true
    echo "fuzz:   reproduce: $out/fuzz/$t ${found:-FILE}" >&2
    echo "fuzz:   minimise:  $out/fuzz/$t -minimize_crash=1 -runs=10000 ${found:-FILE}" >&2
    echo "fuzz:   then save it as fuzz/regressions/$t/<what-it-is> (tests/fuzz runs it)" >&2
    return 1
  fi
}

failed=()
for t in "${targets[@]}"; do
  run_target "$t" || failed+=("$t")
done
if ((${#failed[@]})); then
  echo "fuzz: findings in ${failed[*]} (build/fuzz/findings/)" >&2
  exit 1
fi
echo "fuzz: ${targets[*]}: no findings in $seconds s each"
