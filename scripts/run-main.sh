#!/usr/bin/env bash
# The main job on the built-in MicroROV: the paper's workflow end to end (virtual pool,
# identification, MPRL and MPA design, Tables 4-5, Scenarios I and II, feed-forward), written
# to out/ as results.json, report.md, report.html and figures. Extra arguments go to reproduce.
# The first run installs the Debian packages and builds everything (about 10 minutes on a 2-core
# machine): it says what it is doing and how far the build is, with the time so far.
set -euo pipefail
cd "$(dirname "$0")/.."
start=$SECONDS
say() { printf '[%4ds] %s\n' $((SECONDS - start)) "$*" >&2; }

say "checking the Debian packages, configuring and building (the first time: about 10 minutes)"
log=$(mktemp)
trap 'rm -f "$log"' EXIT
# The build's own output goes to the log; a line per 10 % of its steps comes here.
progress() {
  local last=-10 line k n pct
  while IFS= read -r line; do
    printf '%s\n' "$line" >>"$log"
    if [[ $line =~ ^\[([0-9]+)/([0-9]+)\] ]]; then
      k=${BASH_REMATCH[1]} n=${BASH_REMATCH[2]} pct=$((100 * k / n))
      if ((pct >= last + 10 || k == n)); then
        say "build: $pct % ($k of $n steps)"
        last=$pct
      fi
    fi
  done
}
if ! bash scripts/build.sh 2>&1 | progress; then
  say "the build failed; the end of its output:"
  tail -n 40 "$log" >&2
  exit 1
fi
say "built; running microrov reproduce"
bin="build/${MICROROV_PRESET:-release}/apps/microrov/microrov"
"$bin" reproduce --out out "$@"
say "done"
