#!/usr/bin/env bash
# `ism overlay` on two certified square maps: counts as JSON, an interpolation mesh
# with two geometries of identical connectivity, deterministic bytes, clear errors.
set -u
ism=$1
shared=$2
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
a=$shared/data/meshes/cgal/nefertiti.off
b=$shared/data/meshes/cgal/blob.off

check; "$ism" overlay --help >/dev/null || fail "overlay --help"
"$ism" param "$a" --method tutte --boundary square --out "$tmp/a_uv.obj" >/dev/null 2>&1 || fail "square map of A"
"$ism" param "$b" --method tutte --boundary square --out "$tmp/b_uv.obj" >/dev/null 2>&1 || fail "square map of B"
check; "$ism" overlay "$tmp/a_uv.obj" "$tmp/b_uv.obj" --meshes "$a" "$b" --out "$tmp/merged.obj" --json >"$tmp/out.json" 2>/dev/null || fail "overlay exit $?"
for key in vertices_a vertices_b crossings cells seconds; do
  check; grep -q "\"$key\":" "$tmp/out.json" || fail "overlay --json lacks $key"
done
check; grep -q '"certified": true' "$tmp/out.json" || fail "the overlay is certified"
check; grep -q '"vertices_a": 299,' "$tmp/out.json" && grep -q '"vertices_b": 138,' "$tmp/out.json" || fail "vertex counts"
check; [ -s "$tmp/merged.obj" ] && [ -s "$tmp/merged.b.obj" ] || fail "both geometries written"
check; cmp -s <(grep '^f' "$tmp/merged.obj") <(grep '^f' "$tmp/merged.b.obj") || fail "the two geometries differ in connectivity"
check; "$ism" info --json "$tmp/merged.obj" >"$tmp/info.json" && grep -q '"genus": 0,' "$tmp/info.json" && grep -q '"manifold": true' "$tmp/info.json" || fail "merged mesh is not a manifold disk"
check; "$ism" overlay "$tmp/a_uv.obj" "$tmp/b_uv.obj" --meshes "$a" "$b" --out "$tmp/again.obj" >/dev/null 2>&1 && cmp -s <(tail -n +2 "$tmp/merged.obj") <(tail -n +2 "$tmp/again.obj") || fail "overlay output is not deterministic"
# Circle maps inscribe different polygons: their boundaries are merged first.
"$ism" param "$a" --method tutte --out "$tmp/a_circle.obj" >/dev/null 2>&1
"$ism" param "$b" --method tutte --out "$tmp/b_circle.obj" >/dev/null 2>&1
check; "$ism" overlay "$tmp/a_circle.obj" "$tmp/b_circle.obj" --meshes "$a" "$b" --out "$tmp/circles.obj" --json >"$tmp/c.json" 2>/dev/null && grep -q '"boundary_merged": true' "$tmp/c.json" && grep -q '"certified": true' "$tmp/c.json" || fail "two circle maps should overlay, certified, after merging their boundaries"
check; "$ism" info --json "$tmp/circles.obj" >"$tmp/info.json" && grep -q '"manifold": true' "$tmp/info.json" && grep -q '"boundary_loops": 1,' "$tmp/info.json" || fail "the circle interpolation mesh is not a manifold disk"
# A circle map and a square map are not one domain, even after merging.
check; "$ism" overlay "$tmp/a_circle.obj" "$tmp/b_uv.obj" --meshes "$a" "$b" >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] && grep -q "^error: .*cannot be overlaid" "$tmp/err" || fail "different domains should exit 2 with a reason"
check; "$ism" overlay "$tmp/b_uv.obj" "$tmp/a_uv.obj" --meshes "$a" "$b" >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] || fail "a UV file of the wrong mesh should exit 2"
# Sphere maps of the two genus-0 meshes sphere.off and ellipsoid.off.
s=$shared/data/meshes/cgal/sphere.off
e=$shared/data/meshes/cgal/ellipsoid.off
"$ism" param "$s" --sphere --out "$tmp/s.obj" >/dev/null 2>&1 && "$ism" param "$e" --sphere --out "$tmp/e.obj" >/dev/null 2>&1 || fail "sphere maps"
check; "$ism" overlay --sphere "$tmp/s.obj" "$tmp/e.obj" --meshes "$s" "$e" --out "$tmp/se.obj" --json >"$tmp/se.json" 2>/dev/null || fail "sphere overlay exit $?"
check; grep -q '"vertices_a": 162,' "$tmp/se.json" && ! grep -q '"crossings": 0,' "$tmp/se.json" && grep -q '"certified": true' "$tmp/se.json" || fail "sphere overlay counts and certificate"
check; "$ism" info --json "$tmp/se.b.obj" >"$tmp/info.json" && grep -q '"genus": 0,' "$tmp/info.json" && grep -q '"boundary_loops": 0,' "$tmp/info.json" || fail "sphere interpolation mesh is not a closed genus-0 mesh"
check; "$ism" overlay --sphere "$tmp/a_uv.obj" "$tmp/e.obj" --meshes "$a" "$e" >/dev/null 2>&1; [ $? -eq 2 ] || fail "a planar map given as a sphere map should exit 2"
finish
