#!/usr/bin/env bash
# The main job on the bundled default: describe the two bundled meshes (same
# topology), give each a certified sphere map, and overlay the two maps exactly into
# Kanai's interpolation mesh (one connectivity, a geometry on each mesh), all
# written to demo-output/.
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
"$build/ism" overlay --sphere "$out/sphere-on-sphere.obj" "$out/ellipsoid-on-sphere.obj" \
  --meshes "$root/data/meshes/sphere.off" "$root/data/meshes/ellipsoid.off" --out "$out/interpolation.obj"
echo "demo: sphere maps and the interpolation mesh (interpolation.obj on the sphere, interpolation.b.obj on the ellipsoid) are in $out" >&2
