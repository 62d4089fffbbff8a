#!/usr/bin/env bash
# Scale-out efficiency of an ensemble: `microrov robust --ensemble N` on one process and on K
# ranks under mpirun, one thread each, so that K ranks compete with one process for K cores.
# Efficiency = T(1) / (K T(K)) on the ensemble's own timing (the JSON's timing.seconds: sampling,
# flights, gather) and on the wall time of the whole command (start-up, MPI start, gains).
# Target: >= 85 % with 2 ranks. The two results must be equal but for the timing.
#   bench/mpi_efficiency.sh [N] [K] [path/to/microrov]
set -euo pipefail
cd "$(dirname "$0")/.."
n=${1:-400}
k=${2:-2}
cli=${3:-${BUILD_DIR:-build/release}/apps/microrov/microrov}
[ -x "$cli" ] || { echo "build first: cmake --preset release && cmake --build --preset release --target microrov"; exit 1; }
command -v mpirun >/dev/null 2>&1 || { echo "mpi_efficiency: install openmpi-bin"; exit 1; }
[ "$(id -u)" -eq 0 ] && export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
args=(robust --ensemble "$n" --heave-pi 400,104 --yaw-pi 270,68 --threads 1 --json)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

start=$(date +%s%N)
"$cli" "${args[@]}" >"$dir/one.json"
wall1=$(awk -v ns=$(($(date +%s%N) - start)) 'BEGIN { print ns / 1e9 }')
start=$(date +%s%N)
mpirun -n "$k" "$cli" "${args[@]}" >"$dir/many.json"
wallk=$(awk -v ns=$(($(date +%s%N) - start)) 'BEGIN { print ns / 1e9 }')

seconds() { grep -A2 '"timing"' "$1" | sed -n 's/.*"seconds": \([0-9.e+-]*\).*/\1/p'; }
t1=$(seconds "$dir/one.json")
tk=$(seconds "$dir/many.json")
strip() { sed '/"timing"/,/}/d' "$1"; }
if strip "$dir/one.json" | cmp -s - <(strip "$dir/many.json"); then same=equal; else same=DIFFERENT; fi
awk -v n="$n" -v k="$k" -v t1="$t1" -v tk="$tk" -v w1="$wall1" -v wk="$wallk" -v same="$same" 'BEGIN {
  printf "ensemble of %d vehicles, one thread per process\n", n
  printf "  1 process   %7.2f s ensemble  %7.2f s wall   %6.1f vehicles/s\n", t1, w1, (n + 1) / t1
  printf "  %d ranks     %7.2f s ensemble  %7.2f s wall   %6.1f vehicles/s\n", k, tk, wk, (n + 1) / tk
  printf "  efficiency  %6.1f %% ensemble  %6.1f %% wall    (target >= 85 %%); results %s\n", 100 * t1 / (k * tk), 100 * w1 / (k * wk), same
}'
