#!/usr/bin/env bash
# Builds ISM with its tests and runs the whole suite (Catch2 unit tests and the CLI
# checks) against the real meshes in ../shared/data/meshes.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${ISM_BUILD_DIR:-$root/build}
bash "$root/scripts/build.sh"
cd "$build"
ctest --no-tests=error --output-on-failure -j"$(nproc)"
