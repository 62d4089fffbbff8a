# Sourced by the Octave side-by-side scripts: one way to read a Google Benchmark run and to print
# its times beside Octave's.

# bench_seconds BENCH [ARGS..]: runs the benchmark program for at least 1 s per case and prints
# "name,seconds_per_call" lines (BM_ prefix dropped), the format the .m scripts print.
bench_seconds() {
  "$@" --benchmark_format=csv --benchmark_min_time=1 2>/dev/null |
    awk -F, '/^"BM_/ { gsub(/"|BM_/, "", $1); unit=$5; gsub(/"/, "", unit);
                       s = (unit=="ns") ? 1e-9 : (unit=="us") ? 1e-6 : (unit=="ms") ? 1e-3 : 1;
                       print $1 "," $4 * s }'
}

# print_times OURS THEIRS RATIO_FORMAT: one row per computation in both files, with the ratio
# octave / microrov printed by RATIO_FORMAT (e.g. %9.0fx).
print_times() {
  printf "%-26s %14s %14s %10s\n" "computation" "microrov" "octave" "ratio"
  while IFS=, read -r name t_ours; do
    t_oct=$(awk -F, -v n="$name" '$1 == n { print $2 }' "$2")
    [ -n "$t_oct" ] || continue
    awk -v n="$name" -v a="$t_ours" -v b="$t_oct" -v rf="$3" 'function f(x) {
          return x < 1e-3 ? sprintf("%.2f us", x * 1e6) : sprintf("%.2f ms", x * 1e3) }
        BEGIN { printf "%-26s %14s %14s " rf "\n", n, f(a), f(b), b / a }'
  done <"$1"
}

# require_tools PROGRAM..: exits 0 with a note without Octave (the comparison is optional), 1 when
# a program to compare has not been built.
require_tools() {
  command -v octave-cli >/dev/null 2>&1 || { echo "octave-cli not found: install octave and octave-control to compare"; exit 0; }
  for p in "$@"; do
    [ -x "$p" ] || { echo "build first: cmake --preset release && cmake --build --preset release"; exit 1; }
  done
}
