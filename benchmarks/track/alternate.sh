#!/bin/sh
# Runs two builds of agrimot_track_bench in turn, ROUNDS times (default 6), on the same benchmark
# filter, and prints for each build and case the smallest median CPU time (µs). Alternating the
# builds spreads the load of a shared machine over both, so their ratio is fair when single
# times are not.
#
#   benchmarks/track/alternate.sh OLD_BINARY NEW_BINARY [FILTER] [ROUNDS]
set -eu
old=$1
new=$2
filter=${3:-BM_StepPlant}
rounds=${4:-6}
out=$(mktemp)
trap 'rm -f "$out"' EXIT
i=0
while [ "$i" -lt "$rounds" ]; do
  for build in old new; do
    if [ "$build" = old ]; then binary=$old; else binary=$new; fi
    "$binary" --benchmark_filter="$filter" --benchmark_repetitions=3 \
      --benchmark_report_aggregates_only=true --benchmark_format=csv 2>/dev/null |
      awk -F, -v build="$build" '$1 ~ /_median"$/ { print build, $1, $4 }' >>"$out"
  done
  i=$((i + 1))
done
awk '{ key = $1 " " $2; if (!(key in best) || $3 < best[key]) best[key] = $3 }
     END { for (key in best) printf "%-4s %s %.2f\n", substr(key, 1, index(key, " ") - 1),
                                    substr(key, index(key, " ") + 1), best[key] }' "$out" | sort -k2,2 -k1,1r
