#!/usr/bin/env bash
# `ism param`: certified output round-trips bit for bit, is deterministic, exits 1
# when the certificate fails (writing nothing), and 2 for unusable input.
set -u
ism=$1
shared=$2
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

disk=$shared/data/meshes/cgal/nefertiti.off
check; "$ism" param --help >/dev/null || fail "param --help"
check; "$ism" param "$disk" --method tutte --out "$tmp/uv.obj" --json >"$tmp/out.json" 2>"$tmp/err" || fail "param tutte exit $?"
for key in method faces certified flipped degenerate min_signed_area seconds fallbacks; do
  check; grep -q "\"$key\":" "$tmp/out.json" || fail "param --json lacks $key"
done
check; grep -q '"certified": true' "$tmp/out.json" || fail "nefertiti tutte not certified"
check; "$ism" info --json "$tmp/uv.obj" >"$tmp/info.json" 2>/dev/null && grep -q '"faces": 562' "$tmp/info.json" || fail "the written UV mesh does not read back with 562 faces"
check; "$ism" param "$disk" --method tutte --out "$tmp/uv2.obj" >/dev/null 2>&1 && cmp -s "$tmp/uv.obj" "$tmp/uv2.obj" || fail "param output is not deterministic"
check; "$ism" param "$disk" --method eck --boundary ngon --corners 0,1 >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] || fail "ngon with two corners should exit 2"
check; "$ism" param "$disk" --method bogus >/dev/null 2>&1; [ $? -eq 2 ] || fail "unknown method should exit 2"
check; "$ism" param "$shared/data/meshes/cgal/sphere.off" >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] && grep -q "^error: .*sphere.off: .*boundary loop" "$tmp/err" || fail "a closed mesh for a disk map should exit 2 naming the file"
check; "$ism" param "$shared/data/meshes/cgal/sphere.off" --sphere --out "$tmp/s.obj" >/dev/null 2>&1 || fail "sphere map of sphere.off"
# The flat torus map of a genus-1 mesh: certified, one texture coordinate per corner.
bob=$shared/data/meshes/HomologyInference/bob_tri.obj
check; "$ism" param "$bob" --torus --out "$tmp/t.obj" --json >"$tmp/t.json" 2>/dev/null || fail "torus map of bob exit $?"
check; grep -q '"covering_degree": 1' "$tmp/t.json" && [ "$(grep -c '^vt ' "$tmp/t.obj")" -eq 32064 ] ||
  fail "bob's torus map: $(grep -c '^vt ' "$tmp/t.obj") texture coordinates, $(grep covering "$tmp/t.json")"
check; "$ism" param "$shared/data/meshes/cgal/sphere.off" --torus >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] &&
  grep -q "^error: .*sphere.off: genus 0 does not fit the torus" "$tmp/err" || fail "a genus-0 mesh for --torus: $(cat "$tmp/err")"
# Central projection of a non-star-shaped mesh without fallback: not certified.
knight=$shared/data/meshes/libigl-tutorial-data/decimated-knight.off
check; "$ism" param "$knight" --sphere --sphere-method central --no-fallback --out "$tmp/k.obj" >/dev/null 2>&1; status=$?
[ $status -eq 1 ] || fail "uncertified map should exit 1, got $status"
check; [ ! -e "$tmp/k.obj" ] || fail "an uncertified map was written without --write-uncertified"
check; "$ism" param "$knight" --sphere --sphere-method central --no-fallback --write-uncertified --out "$tmp/k.obj" >/dev/null 2>&1
grep -q "NOT CERTIFIED" "$tmp/k.obj" || fail "--write-uncertified output is not marked"
# Vertices 0, 1, 2 of nefertiti.off lie on its boundary, in counterclockwise order.
check; "$ism" param "$disk" --method tutte --boundary polygon --polygon "0,0;2,0;1,1" --corners 0,1,2 >/dev/null 2>&1 || fail "a triangle domain through boundary vertices 0, 1, 2"
check; "$ism" param "$disk" --method tutte --boundary polygon --polygon "0,0;2,0;1,1" --corners 0,2,1 >/dev/null 2>&1; [ $? -eq 2 ] || fail "corners out of boundary order should exit 2"
check; "$ism" param "$disk" --boundary polygon --polygon "0,0;1,0;0,1;1,1" --corners 1,2,3,4 >/dev/null 2>&1; [ $? -eq 2 ] || fail "a non-convex polygon should exit 2"
cp "$disk" "$tmp/input.off"
check; "$ism" param "$tmp/input.off" --out "$tmp/input.off" >/dev/null 2>&1; [ $? -eq 2 ] && cmp -s "$disk" "$tmp/input.off" || fail "--out onto the input must be refused and leave it unchanged"
check; "$ism" param "$disk" --corners 1,2,3 >/dev/null 2>&1; [ $? -eq 2 ] || fail "--corners with a circle boundary should exit 2"
finish
