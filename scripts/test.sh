#!/usr/bin/env bash
# Builds ISM with its tests and runs the whole suite (Catch2 unit tests and the CLI
# checks) against the real meshes in ../shared/data/meshes, then a short fuzzing pass.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${ISM_BUILD_DIR:-$root/build}
# clang for the fuzzing pass; where it cannot be installed (no root, no registry) the
# tests still run, and the pass says it skipped.
bash "$root/scripts/install-deps.sh" --fuzzing ||
  echo "test: could not install clang and libFuzzer; the fuzzing pass may be skipped" >&2
bash "$root/scripts/build.sh"
cd "$build"
ctest --no-tests=error --output-on-failure -j"$(nproc)"
# A short deterministic fuzzing pass over the file readers and the exact overlay
# (scripts/fuzz.sh, under AddressSanitizer and UBSan; skipped with a note if clang
# cannot build libFuzzer targets).
ISM_FUZZ_RUNS=${ISM_FUZZ_RUNS:-100000} bash "$root/scripts/fuzz.sh"
