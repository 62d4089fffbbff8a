#!/usr/bin/env bash
# Draws the graph of the libraries and the CLI from CMake's own view of the targets
# (cmake --graphviz): docs/img/libraries.dot and docs/img/libraries.svg. Solid arrows are public
# links, dotted ones private. Needs graphviz (dot). tests/architecture checks that the .dot
# still has the links the build has.
set -euo pipefail
cd "$(dirname "$0")/.."
command -v dot >/dev/null 2>&1 || { echo "library-graph: install graphviz (dot)" >&2; exit 1; }
build=$(mktemp -d)
trap 'rm -rf "$build"' EXIT
cp cmake/CMakeGraphVizOptions.cmake "$build/"
cmake -S . -B "$build" -G Ninja -DMICROROV_BUILD_TESTS=OFF -DMICROROV_BUILD_BENCH=OFF \
      --graphviz="$build/graph/libraries.dot" >/dev/null
# CMake's legend explains its shapes for every kind of target; the project has three.
awk '/^subgraph clusterLegend/ { skip = 1 } !skip { print } skip && /^}/ { skip = 0 }' "$build/graph/libraries.dot" \
  >docs/img/libraries.dot
dot -Tsvg docs/img/libraries.dot -o docs/img/libraries.svg
echo "wrote docs/img/libraries.dot and docs/img/libraries.svg"
