#!/usr/bin/env bash
# Start-up time of the CLI, which scripts call in loops: for `microrov --version` and
# `microrov analyze --help`, the median wall time of N runs (default 20) and the mean CPU time
# (user + system) beyond that of /bin/true timed the same way (on a busy machine the steadier of
# the two), and the dynamic loader's share (LD_DEBUG=statistics). Target: 10 ms.
#   bench/startup_time.sh [N] [path/to/microrov]
set -euo pipefail
cd "$(dirname "$0")/.."
n=${1:-20}
cli=${2:-${BUILD_DIR:-build/release}/apps/microrov/microrov}
[ -x "$cli" ] || { echo "build first: cmake --preset release && cmake --build --preset release --target microrov"; exit 1; }

# This shell's children's CPU seconds so far (user + system), from `times` run in this shell
# (a subshell would count its own children, none).
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
children_cpu() {
  times >"$tmp"
  tail -1 "$tmp" | awk '{ split($1, u, /[ms]/); split($2, s, /[ms]/); print u[1] * 60 + u[2] + s[1] * 60 + s[2] }'
}

measure() {  # label command...: prints one line
  local label=$1 times=() s e c0 c1
  cpu=0
  shift
  children_cpu >"$tmp.c0"
  c0=$(cat "$tmp.c0")
  for _ in $(seq "$n"); do
    s=$(date +%s%N)
    "$@" >/dev/null 2>&1 || true
    e=$(date +%s%N)
    times+=($(((e - s) / 1000)))
  done
  children_cpu >"$tmp.c1"
  c1=$(cat "$tmp.c1")
  rm -f "$tmp.c0" "$tmp.c1"
  cpu=$(awk -v a="$c0" -v b="$c1" -v n="$n" 'BEGIN { print (b - a) / n * 1000 }')
  printf '%s\n' "${times[@]}" | sort -n |
    awk -v label="$label" -v cpu="$cpu" -v base="${base_cpu:-0}" \
      '{ t[NR] = $1 } END { printf "%-26s %8.2f ms wall (min %.2f, max %.2f)  %6.2f ms cpu\n", label, t[int((NR + 1) / 2)] / 1000, t[1] / 1000, t[NR] / 1000, cpu - base }'
}

measure "/bin/true (cpu: baseline)" /bin/true
base_cpu=$cpu
measure "microrov --version" "$cli" --version
measure "microrov analyze --help" "$cli" analyze --help
echo "median wall and mean cpu of $n runs each; shared libraries loaded: $(ldd "$cli" | wc -l)"
LD_DEBUG=statistics "$cli" --version 2>&1 >/dev/null | awk '/total startup time in dynamic loader/ { print "dynamic loader: " $(NF-1) " cycles" }' || true
