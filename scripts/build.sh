#!/usr/bin/env bash
# Configures and builds one CMake preset (default: release). Used by run-main.sh and run-tests.sh.
# With ccache (setup.sh installs it) a rebuild recompiles only what changed, in any checkout:
# paths below the checkout are hashed relative to it.
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${MICROROV_PRESET:-release}"
bash scripts/setup.sh
launcher=()
if command -v ccache >/dev/null 2>&1; then
  export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1 CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
cmake --preset "$preset" "${launcher[@]}" >/dev/null
cmake --build --preset "$preset"
