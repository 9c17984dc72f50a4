#!/usr/bin/env bash
# The main job on the bundled default: describe the two bundled meshes that the map
# will connect (data/meshes/sphere.off and ellipsoid.off, same topology).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${ISM_BUILD_DIR:-$root/build}
bash "$root/scripts/build.sh" >&2
for mesh in "$root/data/meshes/sphere.off" "$root/data/meshes/ellipsoid.off"; do
  "$build/ism" info "$mesh"
done
