#!/usr/bin/env bash
# Side by side: microrov's lti benchmarks against the same computations in Octave's control
# package, with both results. Needs a release build and Octave (apt-get install octave
# octave-control); prints a note and exits 0 without Octave.
set -euo pipefail
cd "$(dirname "$0")/.."
. bench/octave/side_by_side.sh
bench=build/release/bench/lti_bench
cli=build/release/apps/microrov/microrov
require_tools "$bench" "$cli"

ours=$(mktemp); theirs=$(mktemp); trap 'rm -f "$ours" "$theirs"' EXIT
bench_seconds "$bench" >"$ours"
octave-cli -q bench/octave/lti_compare.m 2>/dev/null >"$theirs"

print_times "$ours" "$theirs" "%9.0fx"

echo
echo "results (microrov | octave)"
h=$("$cli" analyze --model paper:heave --pi 400,104 --json)
y=$("$cli" analyze --model paper:yaw --pi 270,68 --json)
get() { grep -o "\"$2\": [^,]*" <<<"$1" | head -1 | awk '{ print $2 }'; }
oct() { awk -F, -v k="$1" '$1 == "result" && $2 == k { print $3 }' "$theirs"; }
printf "%-28s %-22s %s\n" "heave MPA phase margin deg" "$(get "$h" phase_margin_deg)" "$(oct heave_mpa_pm_deg)"
printf "%-28s %-22s %s\n" "heave MPA wcp rad/s" "$(get "$h" wcp)" "$(oct heave_mpa_wcp)"
printf "%-28s %-22s %s\n" "heave MPA gain margin" "$(get "$h" gain_margin_db)" "$(oct heave_mpa_gm)"
printf "%-28s %-22s %s\n" "heave MPA settling time s" "$(get "$h" settling_time)" "$(oct heave_mpa_settling_time) (Octave's step grid)"
printf "%-28s %-22s %s\n" "heave MPA overshoot %" "$(get "$h" overshoot_pct)" "$(oct heave_mpa_overshoot_pct) (Octave's step grid)"
printf "%-28s %-22s %s\n" "yaw MPA phase margin deg" "$(get "$y" phase_margin_deg)" "$(oct yaw_mpa_pm_deg)"
printf "%-28s %-22s %s\n" "yaw MPA wcp rad/s" "$(get "$y" wcp)" "$(oct yaw_mpa_wcp)"
