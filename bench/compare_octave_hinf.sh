#!/usr/bin/env bash
# Side by side: microrov's H-infinity norms and disk margins (bench/robust_bench.cpp) against
# Octave's norm(sys, inf) on the same loops, with both results. Needs a release build and Octave
# (apt-get install octave octave-control); prints a note and exits 0 without Octave.
set -euo pipefail
cd "$(dirname "$0")/.."
. bench/octave/side_by_side.sh
bench=build/release/bench/robust_bench
cli=build/release/apps/microrov/microrov
require_tools "$bench" "$cli"

ours=$(mktemp); theirs=$(mktemp); trap 'rm -f "$ours" "$theirs"' EXIT
bench_seconds "$bench" >"$ours"
octave-cli -q bench/octave/hinf_compare.m 2>/dev/null >"$theirs" || true

print_times "$ours" "$theirs" "%9.0fx"

echo
echo "results (microrov | octave; a peak gain found is attained, so the larger is the closer)"
oct() { awk -F, -v k="$1" '$1 == "result" && $2 == k { print $3 }' "$theirs"; }
alpha() { "$cli" analyze --model "$1" --pi "$2" --json | grep -o '"alpha": [^,}]*' | head -1 | awk '{ print $2 }'; }
printf "%-30s %-22s %s\n" "heave MPA disk margin alpha" "$(alpha paper:heave 400,104)" "$(oct heave_mpa_alpha)"
printf "%-30s %-22s %s\n" "yaw MPA disk margin alpha" "$(alpha paper:yaw 270,68)" "$(oct yaw_mpa_alpha)"
ms=$("$cli" robust --models paper --heave-pi 400,104 --yaw-pi 270,68 --json | grep -A2 '"sensitivity"' | grep -o '"value": [^,}]*' | awk '{ print $2 }')
printf "%-30s %-22s %s\n" "vehicle 2x2 Ms (MPA)" "$ms" "$(oct vehicle_ms)"
