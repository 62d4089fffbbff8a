#!/usr/bin/env bash
# Start-up time of the CLI, which scripts call in loops: for `microrov --version` and
# `microrov analyze --help`, the wall and CPU time per call of N calls in a shell loop (default
# 50), what the same loop costs with /bin/true, and the dynamic loader's share
# (LD_DEBUG=statistics). Target: 10 ms per call.
#   bench/startup_time.sh [N] [path/to/microrov]
set -euo pipefail
cd "$(dirname "$0")/.."
n=${1:-50}
cli=${2:-${BUILD_DIR:-build/release}/apps/microrov/microrov}
[ -x "$cli" ] || { echo "build first: cmake --preset release && cmake --build --preset release --target microrov"; exit 1; }

# A script calling the CLI in a loop pays fork + exec + the run: time exactly that, N calls in a
# loop under bash's `time` (no timer process inside the loop, which used to add a fork of `date`
# to every sample), in 5 batches, and report the median batch's mean per call and its CPU.
measure() {  # label command...: prints one line
  local label=$1 batch=$(((n + 4) / 5)) walls=() cpus=() out
  shift
  for _ in 1 2 3 4 5; do
    out=$( { TIMEFORMAT='%R %U %S'; time (for _ in $(seq "$batch"); do "$@" >/dev/null 2>&1 || true; done); } 2>&1 )
    walls+=("$(awk -v b="$batch" '{ print $1 / b * 1000 }' <<<"$out")")
    cpus+=("$(awk -v b="$batch" '{ print ($2 + $3) / b * 1000 }' <<<"$out")")
  done
  wall=$(printf '%s\n' "${walls[@]}" | sort -n | sed -n 3p)
  cpu=$(printf '%s\n' "${cpus[@]}" | sort -n | sed -n 3p)
  printf "%-26s %8.2f ms wall per call  %6.2f ms cpu" "$label" "$wall" "$cpu"
  if [ -n "${base_wall:-}" ]; then
    awk -v w="$wall" -v c="$cpu" -v bw="$base_wall" -v bc="$base_cpu" 'BEGIN { printf "   (beyond /bin/true: %.2f ms wall, %.2f ms cpu)", w - bw, c - bc }'
  fi
  echo
}

measure "/bin/true (baseline)" /bin/true
base_wall=$wall base_cpu=$cpu
measure "microrov --version" "$cli" --version
measure "microrov analyze --help" "$cli" analyze --help
echo "$n calls each (median of 5 batches); shared libraries loaded: $(ldd "$cli" | wc -l)"
LD_DEBUG=statistics "$cli" --version 2>&1 >/dev/null | awk '/total startup time in dynamic loader/ { print "dynamic loader: " $(NF-1) " cycles" }' || true
