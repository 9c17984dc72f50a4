#!/usr/bin/env bash
# The main job on the bundled default: describe the two bundled meshes (same
# topology) and give each a certified sphere map, written to demo-output/.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${ISM_BUILD_DIR:-$root/build}
bash "$root/scripts/build.sh" >&2
out=$root/demo-output
mkdir -p "$out"
for name in sphere ellipsoid; do
  "$build/ism" info "$root/data/meshes/$name.off"
  "$build/ism" param "$root/data/meshes/$name.off" --sphere --out "$out/$name-on-sphere.obj"
done
echo "demo: certified sphere maps written to $out" >&2
