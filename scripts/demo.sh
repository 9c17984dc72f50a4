#!/usr/bin/env bash
# The main job on the bundled default: map the two bundled cows, spot and SHREC'07 391
# (genus 0, 5,856 and 8,626 faces, data/README.md), onto each other from their 21
# corresponding landmarks with ISM (consistent partition,
# constrained simplification, coarse-to-fine symmetric-stretch optimization certified
# at every step, exact overlay), certify the saved map from the file alone, morph one
# into the other, transfer B's normals to A and draw a picture of the map and the morph
# (demo-output/spot_391.png). Everything is written to demo-output/.
# Only the `ism` command is built (the tests are built by scripts/test.sh).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${ISM_BUILD_DIR:-$root/build}
bash "$root/scripts/build.sh" ism >&2
out=$root/demo-output
mkdir -p "$out"
a=$root/data/meshes/spot.off
b=$root/data/meshes/391.off
"$build/ism" map "$a" "$b" --method ism --landmarks-a "$root/data/meshes/spot.pinned" \
  --landmarks-b "$root/data/meshes/391.vts" --out "$out/spot_391.ismap"
"$build/ism" certify "$out/spot_391.ismap" "$a" "$b"
"$build/ism" morph "$out/spot_391.ismap" --paths arap --frames 11 --out-dir "$out/frames" --gltf "$out/spot_391.glb"
"$build/ism" transfer "$out/spot_391.ismap" --from b --attribute normals --out "$out/spot_with_391_normals.obj"
"$build/ism" picture "$out/spot_391.ismap" --out "$out/spot_391.png"
echo "demo: the certified map is $out/spot_391.ismap; as-rigid-as-possible morph frames t = 0, 0.1, ..., 1 are in $out/frames/ (frame_00.obj is spot, frame_10.obj is 391) and, animated in one file for Blender or a web viewer, in $out/spot_391.glb" >&2
echo "demo: a picture of the map (both cows in matching colours through it) and of the morph at t = 0, 1/4, 1/2, 3/4, 1: $out/spot_391.png" >&2
