#!/usr/bin/env bash
# The main job on the bundled default: map the two bundled meshes (same topology)
# onto each other from 8 corresponding feature points with ISM (consistent partition,
# constrained simplification, coarse-to-fine symmetric-stretch optimization certified
# at every step, exact overlay), certify the saved map from the file alone, morph one
# into the other and transfer B's normals to A. Everything is written to demo-output/.
# Only the `ism` command is built (the tests are built by scripts/test.sh).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${ISM_BUILD_DIR:-$root/build}
bash "$root/scripts/build.sh" ism >&2
out=$root/demo-output
mkdir -p "$out"
a=$root/data/meshes/sphere.off
b=$root/data/meshes/ellipsoid.off
"$build/ism" map "$a" "$b" --method ism --features "$root/data/meshes/sphere_ellipsoid.pairs" \
  --out "$out/sphere_ellipsoid.ismap"
"$build/ism" certify "$out/sphere_ellipsoid.ismap" "$a" "$b"
"$build/ism" morph "$out/sphere_ellipsoid.ismap" --frames 11 --out-dir "$out/frames"
"$build/ism" transfer "$out/sphere_ellipsoid.ismap" --from b --attribute normals --out "$out/sphere_with_ellipsoid_normals.obj"
echo "demo: the certified map is $out/sphere_ellipsoid.ismap; morph frames t = 0, 0.1, ..., 1 are in $out/frames/ (frame_00.obj is the sphere, frame_10.obj the ellipsoid)" >&2
