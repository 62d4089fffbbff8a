#!/usr/bin/env bash
# Wall time of the main job (`microrov reproduce`, full Table 3 budget), best and median of
# N runs (default 3), with the stage timings of the last run. A benchmark, not a test.
set -euo pipefail
cd "$(dirname "$0")/.."
bin="build/${MICROROV_PRESET:-release}/apps/microrov/microrov"
n="${1:-3}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
times=()
for _ in $(seq "$n"); do
  start=$EPOCHREALTIME
  "$bin" reproduce --out "$out" --quiet
  end=$EPOCHREALTIME
  times+=("$(awk -v a="$start" -v b="$end" 'BEGIN {print b - a}')")
done
printf '%s\n' "${times[@]}" | sort -n | awk '{t[NR]=$1} END {printf "reproduce: best %.2f s, median %.2f s over %d runs\n", t[1], t[int((NR+1)/2)], NR}'
python3 -c "import json,sys; print('stages:', json.load(open(sys.argv[1]))['timings_s'])" "$out/results.json"
