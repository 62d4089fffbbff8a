#!/usr/bin/env bash
# The main job on the built-in MicroROV: analyses the paper's heave and yaw PI loops
# (root-locus and MPA gains) with microrov analyze.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh >/dev/null
bin="build/${MICROROV_PRESET:-release}/apps/microrov/microrov"
for loop in "paper:heave 550,120 root-locus (MPRL)" "paper:heave 400,104 MPA" \
            "paper:yaw 230,90 root-locus (MPRL)" "paper:yaw 270,68 MPA"; do
  read -r model gains label <<<"$loop"
  echo "== $model, PI gains from $label"
  "$bin" analyze --model "$model" --pi "$gains"
  echo
done
