#!/usr/bin/env bash
# Builds ISM with its tests and runs the whole suite (Catch2 unit tests and the CLI
# checks) against the real meshes in ../shared/data/meshes, then a short fuzzing pass.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${ISM_BUILD_DIR:-$root/build}
bash "$root/scripts/install-deps.sh" --fuzzing
bash "$root/scripts/build.sh"
cd "$build"
ctest --no-tests=error --output-on-failure -j"$(nproc)"
# A short deterministic fuzzing pass over the file readers and the exact overlay
# (scripts/fuzz.sh, under AddressSanitizer and UBSan; skipped with a note if clang
# cannot build libFuzzer targets).
ISM_FUZZ_RUNS=${ISM_FUZZ_RUNS:-100000} bash "$root/scripts/fuzz.sh"
