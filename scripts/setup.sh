#!/usr/bin/env bash
# Installs the Debian 12 packages microrov builds with, and only those that are missing.
# Idempotent and silent when everything is present. Needs root (or sudo) only to install.
set -euo pipefail

packages=(
  cmake ninja-build g++ pkg-config ccache
  libeigen3-dev libcli11-dev nlohmann-json3-dev libtomlplusplus-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev libpagmo-dev
  gcc-avr avr-libc
  avrdude   # writes the firmware to the board (microrov flash)
  libsimavr-dev libelf-dev   # firmware-in-the-loop (simavr.pc needs libelf.pc)
  gnuplot-nox   # the report's figures
  chromium      # the end-to-end test renders the HTML report headless
  clang libclang-rt-14-dev   # libFuzzer for the MAVLink decoder's fuzz test
  libcpp-httplib-dev   # the station's dashboard
  libopenmpi-dev openmpi-bin   # campaigns under mpirun: scaleout's MPI module and its two-rank tests
)
# Node.js and npm (uPlot for the dashboard, node-mavlink for the interop test): a machine that
# has them from elsewhere (e.g. NodeSource) keeps them; Debian's would conflict.
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  packages+=(nodejs npm)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "setup: installing ${missing[*]}" >&2
as_root=()
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then
    as_root=(sudo)
  else
    echo "setup: missing packages (${missing[*]}) and not root; run this script as root" >&2
    exit 1
  fi
fi
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update -qq
"${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
