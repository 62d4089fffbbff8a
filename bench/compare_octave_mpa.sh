#!/usr/bin/env bash
# Side by side: the paper's Table 3 MPA campaign (both axes, 50 agents, 50 iterations) in
# microrov and in Octave (bench/octave/mpa_campaign.m, the same algorithm and cost), with the
# times, their ratio and both optima. Octave is slow: MPA_RUNS (default 2) runs per axis are
# timed there and scaled to the 10 runs microrov does. Needs a release build and octave-control.
set -euo pipefail
cd "$(dirname "$0")/.."
. bench/octave/side_by_side.sh
cli=build/release/apps/microrov/microrov
require_tools "$cli"
runs="${MPA_RUNS:-2}"

calc() { awk "BEGIN { print $1 }"; }
start=$(date +%s.%N)
h=$("$cli" tune --axis heave --cost itae --runs 10 --json)
y=$("$cli" tune --axis yaw --cost itae --runs 10 --json)
ours=$(calc "$(date +%s.%N) - $start")
oct=$(MPA_RUNS="$runs" octave-cli -q bench/octave/mpa_campaign.m 2>/dev/null)
oct_s=$(awk -F, '$1 == "seconds" { print $2 }' <<<"$oct")
oct_10=$(calc "$oct_s * 10 / $runs")

best() { grep -A4 '"best"' <<<"$1" | grep -o "\"$2\": [^,]*" | head -1 | awk '{ print $2 }'; }
printf "%-34s %14s %14s\n" "" "microrov" "octave"
printf "%-34s %14.3f %14.1f   (octave: %d runs timed, scaled to 10)\n" "Table 3 campaign, seconds" "$ours" "$oct_10" "$runs"
printf "%-34s %13.0fx\n" "ratio" "$(calc "$oct_10 / $ours")"
for axis in heave yaw; do
  j=$([ "$axis" = heave ] && echo "$h" || echo "$y")
  IFS=, read -r _ okp oki of <<<"$(grep "^$axis," <<<"$oct")"
  printf "%-34s %14s %14s\n" "$axis best kp" "$(best "$j" kp)" "$okp"
  printf "%-34s %14s %14s\n" "$axis best ki" "$(best "$j" ki)" "$oki"
  printf "%-34s %14s %14s\n" "$axis best ITAE" "$(best "$j" cost)" "$of"
done
