#!/usr/bin/env bash
# The main job on the built-in MicroROV: the paper's workflow end to end (virtual pool,
# identification, MPRL and MPA design, Tables 4-5, Scenarios I and II, feed-forward), written
# to out/ as results.json, report.md, report.html and figures. Extra arguments go to reproduce.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh >/dev/null
bin="build/${MICROROV_PRESET:-release}/apps/microrov/microrov"
"$bin" reproduce --out out "$@"
