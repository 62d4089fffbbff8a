#!/usr/bin/env bash
# Side by side: microrov's arx against Octave's control-package arx on the same 10^5 samples
# (the ARMAX(3,2,2,1) record of bench/sysid_bench.cpp), with both estimates and the time ratio.
# Needs a release build and Octave (apt-get install octave octave-control); prints a note and
# exits 0 without Octave.
set -euo pipefail
cd "$(dirname "$0")/.."
. bench/octave/side_by_side.sh
build=${BUILD_DIR:-build/release}
bench=$build/bench/sysid_bench
cli=$build/apps/microrov/microrov
require_tools "$bench" "$cli"

data=$(mktemp --suffix=.csv); ours=$(mktemp); theirs=$(mktemp); trap 'rm -f "$data" "$ours" "$theirs"' EXIT
"$bench" --write-data "$data"
bench_seconds "$bench" --benchmark_filter=Arx321 >"$ours"
octave-cli -q bench/octave/arx_compare.m "$data" 2>/dev/null >"$theirs"

print_times "$ours" "$theirs" "%9.1fx"

echo
echo "estimates, arx [3 2 1] (microrov | octave)"
j=$("$cli" identify --data "$data" --input u --output y --model arx --orders 3,2,1 --detrend none --json)
ours_param() { awk -v k="$1" 'BEGIN { RS = "{"; FS = "\n" } $0 ~ "\"name\": \"" k "\"" {
                 for (i = 1; i <= NF; ++i) if ($i ~ /"value"/) { sub(/.*"value": /, "", $i); sub(/,$/, "", $i); print $i } }' <<<"$j"; }
for k in a1 a2 a3 b1 b2; do
  printf "%-4s %-24s %s\n" "$k" "$(ours_param "$k")" "$(awk -F, -v k="$k" '$1 == "result" && $2 == k { print $3 }' "$theirs")"
done
