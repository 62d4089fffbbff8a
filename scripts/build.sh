#!/usr/bin/env bash
# Configures and builds one CMake preset (default: release). Used by run-main.sh and run-tests.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${MICROROV_PRESET:-release}"
bash scripts/setup.sh
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset"
