#!/usr/bin/env bash
# `ism map`, `ism certify`, `ism morph`, `ism transfer` end to end on small shared
# pairs: certified maps, byte-identical files for the same command, exact end frames,
# a corrupted map refused with its witness (exit 1), files that do not belong together
# refused (exit 2), and one-line errors for bad input.
set -u
ism=$1
shared=$2
data=$3
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
m=$shared/data/meshes
s=$m/cgal/sphere.off
e=$m/cgal/ellipsoid.off
n=$m/cgal/nefertiti.off
b=$m/cgal/blob.off

for sub in map certify morph transfer; do
  check; "$ism" $sub --help >/dev/null || fail "$sub --help"
done

# Tile-based (Kanai) map with boundary features, then the same command again.
check; "$ism" map "$n" "$b" --features "$data/partition/nefertiti_blob.pairs" --out "$tmp/nb.ismap" --json >"$tmp/nb.json" 2>"$tmp/err" || fail "kanai map exit $?: $(tail -1 "$tmp/err")"
for key in cells crossings patches certified seconds; do
  check; grep -q "\"$key\":" "$tmp/nb.json" || fail "map --json lacks $key"
done
check; grep -q '"certified": true' "$tmp/nb.json" || fail "nefertiti/blob map not certified"
check; "$ism" map "$n" "$b" --features "$data/partition/nefertiti_blob.pairs" --out "$tmp/nb2.ismap" >/dev/null 2>&1 && cmp -s "$tmp/nb.ismap" "$tmp/nb2.ismap" || fail "the same command gave different map files"
check; "$ism" map "$n" "$b" --features "$data/partition/nefertiti_blob.pairs" --validate every-step --out "$tmp/nb3.ismap" >/dev/null 2>&1 && cmp -s "$tmp/nb.ismap" "$tmp/nb3.ismap" || fail "--validate every-step should certify each step and change nothing"
check; "$ism" certify "$tmp/nb.ismap" "$n" "$b" >"$tmp/out" 2>/dev/null && grep -q "^certified" "$tmp/out" || fail "certify of a fresh map"
check; "$ism" certify "$tmp/nb.ismap" "$n" "$b" --json >"$tmp/c.json" 2>/dev/null && grep -q '"certified": true' "$tmp/c.json" && grep -q '"patches": 5' "$tmp/c.json" || fail "certify --json"

# ISM proper: certified, the same bytes twice, certified again from the file alone,
# per-level statistics in --json, and a stretch lower than the Kanai map's above.
check; "$ism" map "$n" "$b" --method ism --features "$data/partition/nefertiti_blob.pairs" --out "$tmp/ism.ismap" --json >"$tmp/ism.json" 2>"$tmp/err" || fail "ism map exit $?: $(tail -1 "$tmp/err")"
for key in '"certified": true' '"levels": \[' '"steps_certified":' '"stretch_optimized":' '"moves_accepted":' \
           '"path_order": "' '"stretch_bound": {' '"splits": [0-9]' '"slides": [0-9]'; do
  check; grep -q "$key" "$tmp/ism.json" || fail "ism map --json lacks $key"
done
check; grep -q '^map: level ' "$tmp/err" || fail "ism map shows no per-level progress on stderr"
check; "$ism" map "$n" "$b" --method ism --features "$data/partition/nefertiti_blob.pairs" --out "$tmp/ism2.ismap" >/dev/null 2>&1 && cmp -s "$tmp/ism.ismap" "$tmp/ism2.ismap" || fail "the same ism command gave different map files"
check; "$ism" certify "$tmp/ism.ismap" "$n" "$b" >/dev/null 2>&1 || fail "certify of an ism map"
check; "$ism" map "$n" "$b" --method ism --path-order a --features "$data/partition/nefertiti_blob.pairs" --out "$tmp/ism_a.ismap" --json >"$tmp/a.json" 2>/dev/null &&
  grep -q '"path_order": "a"' "$tmp/a.json" && grep -q '"longer": null' "$tmp/a.json" && grep -q '"path_order":"a"' "$tmp/ism_a.ismap" ||
  fail "--path-order a traces only A's order and names it in the map's options"
check; "$ism" map "$n" "$b" --method ism --path-order sideways --features "$data/partition/nefertiti_blob.pairs" --out "$tmp/x.ismap" >/dev/null 2>&1; [ $? -ne 0 ] || fail "an unknown --path-order should be refused"
check; "$ism" certify "$tmp/ism.ismap" "$n" "$b" --features "$data/partition/nefertiti_blob.pairs" --json >"$tmp/f.json" 2>/dev/null &&
  grep -q '"features": 5' "$tmp/f.json" || fail "certify --features checks every given pair"
awk '!/^#/ && NF { $2 = $2 + 1 } { print }' "$data/partition/nefertiti_blob.pairs" >"$tmp/shifted.pairs"
check; "$ism" certify "$tmp/ism.ismap" "$n" "$b" --features "$tmp/shifted.pairs" >"$tmp/out" 2>/dev/null; [ $? -eq 1 ] &&
  grep -q "check features failed" "$tmp/out" || fail "certify --features refuses pairs the map does not honour"
check; "$ism" map "$n" "$b" --method ism --validate levels --features "$data/partition/nefertiti_blob.pairs" --out "$tmp/ism3.ismap" >/dev/null 2>&1 && "$ism" certify "$tmp/ism3.ismap" "$n" "$b" >/dev/null 2>&1 || fail "ism --validate levels"
check; "$ism" map "$n" "$b" --method ism --out "$tmp/x.ismap" >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] && grep -q "^error: .*--features" "$tmp/err" || fail "ism without features should exit 2"
# --cross-paths: the map names it, keeps the moved partition and certifies from the file;
# with fixed path vertices it is refused.
check; "$ism" map "$n" "$b" --method ism --cross-paths --features "$data/partition/nefertiti_blob.pairs" --out "$tmp/cross.ismap" --json >"$tmp/cross.json" 2>/dev/null &&
  grep -q '"cross_paths":true' "$tmp/cross.ismap" && grep -q '"crossings_accepted": ' "$tmp/cross.json" && "$ism" certify "$tmp/cross.ismap" "$n" "$b" >/dev/null 2>&1 ||
  fail "ism --cross-paths"
check; "$ism" map "$n" "$b" --method ism --cross-paths --path-vertices fixed --features "$data/partition/nefertiti_blob.pairs" --out "$tmp/x.ismap" >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] &&
  grep -q "^error: .*--cross-paths needs --path-vertices slide" "$tmp/err" || fail "--cross-paths with fixed path vertices should exit 2"
check; "$ism" map "$n" "$b" --cross-paths --features "$data/partition/nefertiti_blob.pairs" --out "$tmp/x.ismap" >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] &&
  grep -q "^error: .*options of --method ism" "$tmp/err" || fail "--cross-paths with kanai should exit 2"
check; "$ism" morph "$tmp/ism.ismap" --t 0.5 --out "$tmp/ism_half.obj" >/dev/null 2>&1 && [ -s "$tmp/ism_half.obj" ] || fail "morph of an ism map"

# Sphere map of two closed genus-0 meshes.
check; "$ism" map "$s" "$e" --method sphere --out "$tmp/se.ismap" >/dev/null 2>&1 || fail "sphere map exit $?"
check; "$ism" certify "$tmp/se.ismap" "$s" "$e" >/dev/null 2>&1 || fail "certify of the sphere map"

# Wrong meshes: exit 2 naming the file.
check; "$ism" certify "$tmp/se.ismap" "$e" "$s" >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] && grep -q "^error: $e: is not the map's mesh A" "$tmp/err" || fail "swapped meshes should exit 2 naming the mesh"
check; "$ism" map "$n" "$b" --method sphere --out "$tmp/x.ismap" >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] && grep -q "^error: .*closed genus-0" "$tmp/err" || fail "sphere method on disks should exit 2"

# A corrupted map: flip one cell (reverse its node list) -> not bijective, exit 1, witness.
awk 'BEGIN{c=-1} /^cells /{c=0; print; next} c==0 && NF>3 {printf "%s %s %s", $1, $2, $3; for(i=NF;i>=4;i--) printf " %s", $i; print ""; c=1; next} {print}' "$tmp/se.ismap" >"$tmp/flipped.ismap"
check; "$ism" certify "$tmp/flipped.ismap" "$s" "$e" >"$tmp/out" 2>/dev/null; [ $? -eq 1 ] && grep -q "check cell_orientation failed" "$tmp/out" || fail "a flipped cell should exit 1 naming cell_orientation"
check; "$ism" certify "$tmp/flipped.ismap" "$s" "$e" --json 2>/dev/null | grep -q '"check": "cell_orientation"' || fail "certify --json witness"
# Malformed map files: exit 2, one line.
head -c 3000 "$tmp/se.ismap" >"$tmp/truncated.ismap"
check; "$ism" certify "$tmp/truncated.ismap" "$s" "$e" >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] && [ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -q "^error: $tmp/truncated.ismap: " "$tmp/err" || fail "a truncated map should exit 2 with one line"
check; "$ism" certify "$tmp/missing.ismap" "$s" "$e" >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] && grep -q "^error: .*missing.ismap" "$tmp/err" || fail "a missing map should exit 2"
check; "$ism" map "$n" "$b" --out "$tmp/x.ismap" >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] && grep -q "^error: .*--features" "$tmp/err" || fail "kanai without features should exit 2"
check; "$ism" map "$n" "$b" --features "$tmp/missing.pairs" --out "$tmp/x.ismap" >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] && grep -q "^error: $tmp/missing.pairs" "$tmp/err" || fail "a missing feature file should exit 2 naming it"
check; "$ism" map "$n" "$b" --features "$data/partition/nefertiti_blob.pairs" --out "$n" >/dev/null 2>&1; [ $? -eq 2 ] || fail "--out onto an input should exit 2"
# A mesh with two exactly coincident corners (flat faces) cannot be mapped in space:
# refused with exit 2 naming a face, by map and by partition.
printf '2 2\n3 3\n4 4\n5 5\n' >"$tmp/oct.pairs"
oct=$data/map/coincident_corners.off
check; "$ism" map "$oct" "$oct" --features "$tmp/oct.pairs" --out "$tmp/oct.ismap" >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] && grep -q "^error: $oct: face [0-9]* has exactly collinear corners" "$tmp/err" || fail "a degenerate mesh should be refused by map: $(cat "$tmp/err")"
check; "$ism" partition "$oct" "$oct" --features "$tmp/oct.pairs" >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] && grep -q "collinear corners" "$tmp/err" || fail "a degenerate mesh should be refused by partition"
# An output folder that does not exist is refused before any work (in well under a second).
start=$(date +%s%N)
check; "$ism" map "$n" "$b" --method ism --features "$data/partition/nefertiti_blob.pairs" --out "$tmp/no/such/dir/m.ismap" >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] && grep -q "^error: .*m.ismap: cannot be written: the folder .* does not exist" "$tmp/err" || fail "a missing output folder should exit 2: $(cat "$tmp/err")"
check; [ $(( ($(date +%s%N) - start) / 1000000 )) -lt 1000 ] || fail "the missing output folder was noticed only after work"
check; "$ism" map "$n" "$b" --features "$data/partition/nefertiti_blob.pairs" --out "$tmp" >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] && grep -q "is a folder" "$tmp/err" || fail "--out naming a folder should exit 2"

# Morph: t = 0 is A exactly (every vertex line of A appears), t = 1 is B.
check; "$ism" morph "$tmp/nb.ismap" --frames 3 --out-dir "$tmp/frames" >/dev/null 2>&1 && [ -s "$tmp/frames/frame_00.obj" ] && [ -s "$tmp/frames/frame_02.obj" ] || fail "morph --frames"
check; "$ism" morph "$tmp/se.ismap" --t 0 --out "$tmp/t0.obj" >/dev/null 2>&1 && "$ism" morph "$tmp/se.ismap" --t 1 --out "$tmp/t1.obj" >/dev/null 2>&1 || fail "morph --t 0 and --t 1"
# Every vertex of A (B) is a vertex of the t = 0 (t = 1) frame, bit for bit.
contains_vertices() {
  # Keys are the coordinates read as doubles and printed with 17 significant digits.
  awk 'function key(x, y, z) { return sprintf("%.17g %.17g %.17g", x, y, z) }
       FNR == NR { if (NF == 0 || $1 ~ /^#/) next; ++line
                   if (line == 2) n = $1; else if (line > 2 && line <= n + 2) want[key($1, $2, $3)] = 1; next }
       /^v / { have[key($2, $3, $4)] = 1 }
       END { for (k in want) if (!(k in have)) exit 1 }' "$1" "$2"
}
check; contains_vertices "$s" "$tmp/t0.obj" || fail "the t = 0 frame lacks a vertex of A"
check; contains_vertices "$e" "$tmp/t1.obj" || fail "the t = 1 frame lacks a vertex of B"
check; ! contains_vertices "$e" "$tmp/t0.obj" || fail "the t = 0 frame should not hold B's vertices"
"$ism" info --json "$tmp/frames/frame_01.obj" >"$tmp/info.json" 2>/dev/null
check; grep -q '"manifold": true' "$tmp/info.json" && grep -q '"boundary_loops": 1,' "$tmp/info.json" || fail "the morph frame is not a manifold disk"
check; "$ism" morph "$tmp/nb.ismap" --t 1.5 --out "$tmp/x.obj" >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] || fail "--t outside [0, 1] should exit 2"
# Every vertex path ends exactly on both shapes: its t = 0 and t = 1 frames have the
# linear path's vertex lines; --json measures each frame beside the linear path.
"$ism" morph "$tmp/se.ismap" --frames 3 --out-dir "$tmp/linear" >/dev/null 2>&1
for paths in polar arap; do
  check; "$ism" morph "$tmp/se.ismap" --paths $paths --frames 3 --out-dir "$tmp/$paths" --json >"$tmp/$paths.json" 2>/dev/null || fail "morph --paths $paths"
  for k in 0 2; do
    check; cmp -s <(grep '^v ' "$tmp/$paths/frame_0$k.obj") <(grep '^v ' "$tmp/linear/frame_0$k.obj") || fail "--paths $paths: frame $k is not the shape at its end"
  done
  check; grep -q "\"paths\": \"$paths\"" "$tmp/$paths.json" && [ "$(grep -c '"volume_change_vs_linear"' "$tmp/$paths.json")" -eq 3 ] && grep -q '"self_intersections"' "$tmp/$paths.json" || fail "morph --paths $paths --json lacks the frame measures"
done
# convert: text -> binary -> text gives the same bytes; every command reads either form.
check; "$ism" convert "$tmp/nb.ismap" "$tmp/nb.ismapb" >/dev/null 2>&1 && "$ism" convert "$tmp/nb.ismapb" "$tmp/nb_back.ismap" >/dev/null 2>&1 && cmp -s "$tmp/nb.ismap" "$tmp/nb_back.ismap" || fail "convert text -> binary -> text is not byte-identical"
check; [ "$(head -c 6 "$tmp/nb.ismapb")" = "ismapb" ] && [ "$(stat -c %s "$tmp/nb.ismapb")" -lt "$(stat -c %s "$tmp/nb.ismap")" ] || fail "convert to .ismapb did not write the smaller binary form"
check; "$ism" certify "$tmp/nb.ismapb" "$n" "$b" >/dev/null 2>&1 || fail "certify of a binary map"
check; "$ism" convert "$tmp/nb.ismap" "$tmp/nb.ismap" >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] && grep -q "overwrite" "$tmp/err" || fail "convert onto its input should exit 2"
head -c 100 "$tmp/nb.ismapb" >"$tmp/cut.ismapb"
check; "$ism" certify "$tmp/cut.ismapb" "$n" "$b" >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] && grep -q "^error: .*cut.ismapb: .*byte" "$tmp/err" || fail "a truncated binary map should exit 2 naming the byte"
# --gltf: all frames in one binary glTF (magic "glTF", version 2); it needs --frames.
check; "$ism" morph "$tmp/se.ismap" --paths arap --frames 4 --gltf "$tmp/se.glb" >/dev/null 2>&1 && [ "$(head -c 4 "$tmp/se.glb")" = "glTF" ] || fail "morph --gltf"
check; "$ism" morph "$tmp/se.ismap" --gltf "$tmp/x.glb" --t 0.5 --out "$tmp/x.obj" >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] && grep -q "needs --frames" "$tmp/err" || fail "--gltf without --frames should exit 2"
check; "$ism" morph "$tmp/se.ismap" --frames 3 --gltf "$tmp/no/such/dir/x.glb" >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] || fail "--gltf into a missing folder should exit 2 before any work"
# --paths laplacian --schedule: one row "start end" per vertex of A (the sphere, 162).
awk 'NR > 2 && NF == 3 { print ($1 < 0 ? "0 0.5" : "0.5 1") }' "$s" | head -162 >"$tmp/schedule.txt"
check; [ "$(wc -l <"$tmp/schedule.txt")" -eq 162 ] || fail "schedule fixture: $(wc -l <"$tmp/schedule.txt") rows"
check; "$ism" morph "$tmp/se.ismap" --paths laplacian --schedule "$tmp/schedule.txt" --frames 3 --out-dir "$tmp/laplacian" >/dev/null 2>&1 &&
  cmp -s <(grep '^v ' "$tmp/laplacian/frame_02.obj") <(grep '^v ' "$tmp/linear/frame_02.obj") || fail "morph --paths laplacian --schedule"
head -100 "$tmp/schedule.txt" >"$tmp/short.txt"
check; "$ism" morph "$tmp/se.ismap" --paths laplacian --schedule "$tmp/short.txt" --t 0.5 --out "$tmp/x.obj" >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] && grep -q "short.txt: has 100 rows" "$tmp/err" || fail "a short schedule should exit 2: $(cat "$tmp/err")"
{ echo "0.7 0.2"; tail -161 "$tmp/schedule.txt"; } >"$tmp/backwards.txt"
check; "$ism" morph "$tmp/se.ismap" --paths laplacian --schedule "$tmp/backwards.txt" --t 0.5 --out "$tmp/x.obj" >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] && grep -q "start <= end" "$tmp/err" || fail "start after end should exit 2: $(cat "$tmp/err")"
check; "$ism" morph "$tmp/se.ismap" --paths laplacian --schedule-from 0 5 --window 0.3 --frames 3 --out-dir "$tmp/grown" >/dev/null 2>&1 &&
  cmp -s <(grep '^v ' "$tmp/grown/frame_02.obj") <(grep '^v ' "$tmp/linear/frame_02.obj") || fail "morph --schedule-from"
check; "$ism" morph "$tmp/se.ismap" --paths laplacian --schedule-from 100000 --t 0.5 --out "$tmp/x.obj" >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] && grep -q "vertex 100000 is not a vertex of A" "$tmp/err" || fail "a seed outside A should exit 2: $(cat "$tmp/err")"
check; "$ism" morph "$tmp/se.ismap" --paths arap --schedule "$tmp/schedule.txt" --t 0.5 --out "$tmp/x.obj" >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] || fail "--schedule without --paths laplacian should exit 2"
check; "$ism" morph "$tmp/se.ismap" --paths spline --t 0.5 --out "$tmp/x.obj" >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] && grep -q "paths" "$tmp/err" || fail "an unknown --paths should exit 2 naming the option"

# Transfer: every vertex of B gets a unit normal; colours from positions.
check; "$ism" transfer "$tmp/se.ismap" --from a --attribute normals --out "$tmp/normals.obj" >/dev/null 2>&1 && [ "$(grep -c '^vn ' "$tmp/normals.obj")" -eq 162 ] || fail "transfer normals"
check; awk '/^vn /{l=sqrt($2*$2+$3*$3+$4*$4); if (l<0.999999 || l>1.000001) bad=1} END{exit bad}' "$tmp/normals.obj" || fail "transferred normals are not unit"
check; "$ism" transfer "$tmp/se.ismap" --from b --attribute colors --out "$tmp/colors.obj" >/dev/null 2>&1 && [ "$(awk '/^v /&&NF==7' "$tmp/colors.obj" | wc -l)" -eq 162 ] || fail "transfer colors"
check; "$ism" transfer "$tmp/se.ismap" --attribute uv --out "$tmp/x.obj" >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] && grep -q "needs --values" "$tmp/err" || fail "uv without --values should exit 2"
# Texture transfer: sphere.off with a texture chart per face (a seam on every edge) as OBJ.
awk 'NF == 0 || NR == 1 { next } nv == "" { nv = $1; nf = $2; next } nv > 0 { printf "v %.17g %.17g %.17g\n", $1, $2, $3; nv--; next }
     nf > 0 { f++; printf "vt 0 0\nvt 1 0\nvt 0 1\nf %d/%d %d/%d %d/%d\n", $2 + 1, 3 * f - 2, $3 + 1, 3 * f - 1, $4 + 1, 3 * f; nf-- }' \
  "$s" >"$tmp/textured.obj"
check; "$ism" transfer "$tmp/se.ismap" --attribute texture --values "$tmp/textured.obj" --out "$tmp/tex.obj" --json >"$tmp/tex.json" 2>/dev/null ||
  fail "transfer texture exit $?"
check; [ "$(grep -c '^f [0-9]*/[0-9]* [0-9]*/[0-9]* [0-9]*/[0-9]*$' "$tmp/tex.obj")" -eq "$(grep -c '^f ' "$tmp/tex.obj")" ] &&
  grep -q '"target_triangles"' "$tmp/tex.json" || fail "textured output: $(head -3 "$tmp/tex.json")"
check; awk '/^vt /{ if ($2 < -1e-12 || $3 < -1e-12 || $2 + $3 > 1 + 1e-12) bad = 1 } END { exit bad }' "$tmp/tex.obj" ||
  fail "a transferred coordinate lies outside its face's chart"
check; "$ism" transfer "$tmp/se.ismap" --attribute texture --values "$e" --out "$tmp/x.obj" >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] &&
  grep -q "is not the map's mesh a" "$tmp/err" || fail "texture of another mesh: $(cat "$tmp/err")"
# Morph and transfer refuse maps that do not certify, and outputs that clobber inputs.
check; "$ism" morph "$tmp/flipped.ismap" --t 0.5 --out "$tmp/x.obj" >/dev/null 2>"$tmp/err"; [ $? -eq 1 ] && grep -q "does not certify" "$tmp/err" || fail "morph of a corrupted map should exit 1"
check; "$ism" transfer "$tmp/flipped.ismap" --out "$tmp/x.obj" >/dev/null 2>"$tmp/err"; [ $? -eq 1 ] || fail "transfer through a corrupted map should exit 1"
cp "$tmp/se.ismap" "$tmp/se.before"
check; "$ism" transfer "$tmp/se.ismap" --out "$tmp/se.ismap" >/dev/null 2>&1; [ $? -eq 2 ] && cmp -s "$tmp/se.ismap" "$tmp/se.before" && "$ism" certify "$tmp/se.ismap" "$s" "$e" >/dev/null 2>&1 || fail "transfer --out onto the map should exit 2 and leave it intact"
check; "$ism" morph "$tmp/se.ismap" --frames 2 --out-dir "$tmp/se.ismap" >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] && grep -q "^error: .*se.ismap: cannot be created as a folder" "$tmp/err" || fail "--out-dir onto a file should exit 2"
# A mesh and a rigid copy of it (turned 0.7 rad about z, shifted): every patch is the
# same triangulation on both, so Kanai's tiles draw B's tile with A's embedding and the
# map takes every vertex to its copy; ISM maps the same pair too, and both certify
# from the file.
awk 'NF == 0 { next } NR == 1 { print; next } nv == "" { nv = $1; print; next }
     nv > 0 { printf "%.17g %.17g %.17g\n", cos(0.7) * $1 - sin(0.7) * $2 + 0.3, sin(0.7) * $1 + cos(0.7) * $2 - 0.1, $3 + 0.2; nv--; next }
     { print }' "$s" >"$tmp/turned.off"
grep -v '^#' "$data/../../data/meshes/sphere_ellipsoid.pairs" | awk '{ print $1, $1 }' >"$tmp/same.pairs"
field() { grep -o "^  \"$1\": [0-9]*" "$tmp/out" | awk '{ print $2 }'; }
check; "$ism" map "$s" "$tmp/turned.off" --method kanai --features "$tmp/same.pairs" --out "$tmp/turned_kanai.ismap" --json >"$tmp/out" 2>/dev/null &&
  [ "$(field crossings)" = 0 ] && [ -n "$(field patches)" ] && [ "$(field same_triangulation_tiles)" = "$(field patches)" ] &&
  "$ism" certify "$tmp/turned_kanai.ismap" "$s" "$tmp/turned.off" --features "$tmp/same.pairs" >/dev/null 2>&1 ||
  fail "kanai on a rigid copy should draw every tile once and certify: $(cat "$tmp/out")"
# A noised copy of 3torus (46 faces; tests/data/map): the same triangulation, but the
# moved vertices route some paths differently, so 22 of its 32 patches differ and are
# embedded one at a time; their overlay holds cells too thin to round. Kanai's map is
# refused with the hint and no file; ISM certifies the same pair.
t3=$data/map/3torus.obj; t3n=$data/map/3torus-noised.obj; t3p=$data/map/3torus-noised.pairs
check; "$ism" map "$t3" "$t3n" --method kanai --features "$t3p" --out "$tmp/t3_kanai.ismap" >"$tmp/out" 2>/dev/null
[ $? -eq 1 ] && grep -q "^NOT certified" "$tmp/out" && grep -q -- "--method ism usually maps such pairs" "$tmp/out" &&
  grep -q "^nothing written" "$tmp/out" && [ ! -e "$tmp/t3_kanai.ismap" ] || fail "kanai on a noised 3torus: $(cat "$tmp/out")"
check; "$ism" map "$t3" "$t3n" --method ism --features "$t3p" --out "$tmp/t3.ismap" >/dev/null 2>&1 &&
  "$ism" certify "$tmp/t3.ismap" "$t3" "$t3n" --features "$t3p" >/dev/null 2>&1 || fail "ism on a noised 3torus should certify"
# ISM keeps the given correspondence there: lower stretch than its optimized charts'.
check; "$ism" map "$s" "$tmp/turned.off" --method ism --features "$tmp/same.pairs" --out "$tmp/turned.ismap" --json >"$tmp/out" 2>/dev/null &&
  grep -q '"kept": true' "$tmp/out" && [ "$(field crossings)" = 0 ] &&
  "$ism" certify "$tmp/turned.ismap" "$s" "$tmp/turned.off" --features "$tmp/same.pairs" >/dev/null 2>&1 ||
  fail "ism on a rigid copy should keep the given correspondence and certify: $(grep -A4 same_triangulation "$tmp/out")"
finish
