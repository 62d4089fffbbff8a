#!/usr/bin/env bash
# Runs every command of the shell blocks (```sh, ```bash) in README.md and docs/*.md on the
# built tree, in the order they appear, in one scratch directory (data/ and scripts/ linked from
# the checkout), so that a command copied from the docs works as written.
#
#   doc_commands.sh SOURCE_DIR MICROROV_BIN SCRATCH_DIR
#
# Placeholders are filled as a reader would fill them:
#   <date>-<time>                     the newest station log of that name in the scratch tree
#   --config FILE ...                 the "# Replay:" command in FILE's header (robust --worst-dir)
#   build/release/apps/microrov/...   the binary under test
# Not run, each with its reason printed:
#   synopses (`microrov CMD [OPTIONS]`, the grammar in cli.md), the set-up, build, test and
#   benchmark commands themselves (CI runs them), and the lines of `skipped` below.
# A command already run as written is not run twice (the docs repeat the missions).
set -uo pipefail
src=$(cd "$1" && pwd) bin=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
ln -s "$src/data" data && ln -s "$src/scripts" scripts

# Substring of a command -> why it does not run here. Keep each reason true.
declare -A skipped=(
  ["--http 127.0.0.1:8080"]="waits for a person to press Start on the dashboard (tests/cli drives the dashboard in a browser)"
  ["microrov flash"]="writes to a board on a serial port (tests/cli runs it against a stand-in avrdude)"
)

failures=0 ran=0 not_run=0
declare -A done_before=()

# Prints a block's commands, one per line, continuations joined, after the line number of each
# command's first line. A synopsis goes on over indented lines without a backslash: a line that
# starts with an option in brackets belongs to the one before.
extract() {
  awk '
    /^```/ { if (inb) { inb = 0; next }
             if ($0 ~ /^```(sh|bash|shell)[ \t]*$/) { inb = 1 }
             next }
    inb && /^[ \t]+\[/ { next }
    inb {
      if (cont != "") { line = cont " " $0; first = start } else { line = $0; first = NR }
      if (line ~ /\\[ \t]*$/) { sub(/\\[ \t]*$/, "", line); cont = line; start = first; next }
      cont = ""
      print first "\t" line
    }' "$1"
}

reason_not_run() {
  local c=$1
  for k in "${!skipped[@]}"; do [[ $c == *"$k"* ]] && { echo "${skipped[$k]}"; return; }; done
  [[ $c =~ ^mpirun[[:space:]] ]] && ! command -v mpirun >/dev/null && { echo "mpirun is not installed"; return; }
  [[ $c =~ ^microrov[[:space:]] ]] && { echo "a synopsis (grammar, not a command)"; return; }
  [[ $c =~ ^(bash[[:space:]]+)?scripts/(setup|run-main|run-tests|build)\.sh ]] && { echo "set-up, build or test command (CI runs it)"; return; }
  [[ $c =~ ^(cmake|ctest)[[:space:]] || $c =~ ^build/release/bench/ || $c =~ ^bench/ ]] &&
    { echo "build, test or benchmark command (CI runs it)"; return; }
}

fill() {
  local c=$1
  c=${c//build\/release\/apps\/microrov\/microrov/$bin}
  if [[ $c == *"<date>-<time>"* ]]; then
    local newest
    newest=$(ls -t logs/station-*.csv 2>/dev/null | head -n 1)
    [[ -n $newest ]] || { echo "FILL-ERROR: no logs/station-*.csv for <date>-<time>"; return; }
    local stamp=${newest#logs/station-}
    c=${c//<date>-<time>.csv/$stamp}
  fi
  if [[ $c =~ --config[[:space:]]+([^[:space:]]+)[[:space:]]+\.\.\. ]]; then
    local f=${BASH_REMATCH[1]} replay
    replay=$(sed -n 's/^# Replay: microrov //p' "$f" 2>/dev/null | head -n 1)
    [[ -n $replay ]] || { echo "FILL-ERROR: $f has no '# Replay:' line"; return; }
    c="\$bin $replay"
  fi
  echo "$c"
}

for doc in "$src/README.md" "$src"/docs/*.md; do
  rel=${doc#"$src"/}
  while IFS=$'\t' read -r lineno cmd; do
    cmd="${cmd#"${cmd%%[![:space:]]*}"}"
    [[ -z $cmd || $cmd == \#* ]] && continue
    cmd=$(sed -E 's/[[:space:]]+#[[:space:]].*$//' <<<"$cmd")  # a trailing comment is for the reader
    [[ $cmd =~ ^bin=build/release/apps/microrov/microrov[[:space:]]*$ ]] && continue
    why=$(reason_not_run "$cmd")
    if [[ -n $why ]]; then
      echo "not run  $rel:$lineno: $why"
      not_run=$((not_run + 1))
      continue
    fi
    run=$(fill "$cmd")
    if [[ $run == FILL-ERROR:* ]]; then
      echo "FAILED   $rel:$lineno: ${run#FILL-ERROR: }"
      failures=$((failures + 1))
      continue
    fi
    if [[ -n ${done_before[$run]:-} ]]; then
      echo "again    $rel:$lineno (as ${done_before[$run]})"
      continue
    fi
    start=$SECONDS
    if out=$(bin=$bin bash -c "set -o pipefail; $run" 2>&1 </dev/null); then
      echo "ok       $rel:$lineno ($((SECONDS - start)) s): $cmd"
      done_before[$run]="$rel:$lineno"
      ran=$((ran + 1))
    else
      rc=$?
      echo "FAILED   $rel:$lineno (exit $rc): $cmd"
      echo "$out" | tail -n 20 | sed 's/^/         | /'
      failures=$((failures + 1))
    fi
  done < <(extract "$doc")
done
echo "doc commands: $ran ran, $not_run not run (reasons above), $failures failed"
[[ $failures -eq 0 ]]
