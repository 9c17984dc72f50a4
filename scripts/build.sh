#!/usr/bin/env bash
# Installs the dependencies (when missing) and builds ISM in Release into build/
# (or $ISM_BUILD_DIR). Used by the demo and the test script; safe to run repeatedly.
# Arguments, when given, are the targets to build (the demo builds only `ism`);
# without them everything is built, tests and benchmarks included.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${ISM_BUILD_DIR:-$root/build}
bash "$root/scripts/install-deps.sh"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=ON >/dev/null
if [ "$#" -gt 0 ]; then
  cmake --build "$build" -j"$(nproc)" --target "$@"
else
  cmake --build "$build" -j"$(nproc)"
fi
