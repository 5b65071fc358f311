#!/usr/bin/env bash
# Cold against warm (issue 16): a fresh `orogen generate --stats` process against core_bench's warm
# BM_EvaluateFbm8 (maps recycled between iterations) for the same work, fbm with 8 octaves, in one run.
#   bench/cold_vs_warm.sh [BUILD_DIR] [RUNS]
# Prints, per size and thread count: the median of RUNS fresh-process evaluate_ms, the median warm real time,
# and their ratio (the target is <= 1.3). The machine should be otherwise idle; compare ratios, not times.
set -euo pipefail
B=${1:-build}
RUNS=${2:-5}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
median() { sort -n | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
printf '%-12s %8s %12s %12s %7s\n' size threads cold_ms warm_ms ratio
for case in "1025 1" "4097 2" "16385 2"; do
  set -- $case
  n=$1 t=$2 runs=$RUNS
  [ "$n" -ge 16385 ] && runs=$(( RUNS < 3 ? RUNS : 3 ))
  cold=$(for _ in $(seq "$runs"); do
    "$B/orogen" generate --preset fbm --size "$n" --set fbm.octaves=8 --threads "$t" --stats --no-sidecar -o "$T/x.r16" |
      sed -n 's/.*"evaluate_ms":\([0-9.]*\).*/\1/p'
    rm -f "$T/x.r16"
  done | median)
  warm=$("$B/bench/core_bench" --benchmark_filter="^BM_EvaluateFbm8/$n/$t/" --benchmark_repetitions="$runs" \
           --benchmark_report_aggregates_only=true --benchmark_format=json 2>/dev/null |
         tr -d ' \n' | grep -o '"aggregate_name":"median"[^}]*"real_time":[0-9.e+-]*' | sed 's/.*"real_time"://')
  awk -v n="$n" -v t="$t" -v c="$cold" -v w="$warm" 'BEGIN { printf "%-12s %8d %12.2f %12.2f %7.2f\n", n "²", t, c, w, c / w }'
done
