#!/usr/bin/env bash
# ism remesh and ism geometry-image on shared genus-0 and genus-1 meshes: outputs whose
# topology `ism info` confirms, a PFM whose header and size are the documented ones,
# the same bytes on every run, and one-line refusals (exit 2, after the progress lines) of meshes that fit no
# domain, an even octahedral size and an output over the input.
set -u
ism=$1
shared=$2  # ../shared
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
bob=$shared/data/meshes/HomologyInference/bob_tri.obj
cow=$shared/data/meshes/cgal/cow.off
dtorus=$shared/data/meshes/HomologyInference/double_torus_blocky.obj
disk=$shared/data/meshes/cgal/mushroom.off
genus_of() { "$ism" info "$1" --json 2>/dev/null | grep -m1 '"genus"' | tr -dc '0-9'; }

check; "$ism" remesh --help >/dev/null && "$ism" geometry-image --help >/dev/null || fail "--help"
check; "$ism" remesh "$bob" --level 2 --out "$tmp/bob2.obj" >/dev/null 2>&1 || fail "remesh bob exit $?"
check; [ "$(genus_of "$tmp/bob2.obj")" = 1 ] || fail "bob's remesh has genus $(genus_of "$tmp/bob2.obj")"
check; [ "$(grep -c '^v ' "$tmp/bob2.obj")" -eq 144 ] || fail "bob level 2: $(grep -c '^v ' "$tmp/bob2.obj") vertices, want 9 * 16"
check; "$ism" remesh "$cow" --domain tetrahedron --level 3 --out "$tmp/cow3.obj" --json >"$tmp/cow3.json" 2>/dev/null ||
  fail "remesh cow exit $?"
check; [ "$(genus_of "$tmp/cow3.obj")" = 0 ] && grep -q '"vertices": 130' "$tmp/cow3.json" && grep -q '"certified": true' "$tmp/cow3.json" ||
  fail "cow over the tetrahedron: $(cat "$tmp/cow3.json")"

check; "$ism" geometry-image "$bob" --size 33 --out "$tmp/bob.pfm" --mesh-out "$tmp/bob_gi.obj" --preview "$tmp/bob.png" \
  >/dev/null 2>&1 || fail "geometry-image bob exit $?"
check; [ "$(head -c 12 "$tmp/bob.pfm" | od -An -c | tr -d ' ')" = 'PF\n3333\n-1\n' ] || fail "PFM header: $(head -c 12 "$tmp/bob.pfm" | od -c)"
check; [ "$(stat -c %s "$tmp/bob.pfm")" -eq $((12 + 33 * 33 * 12)) ] || fail "PFM size $(stat -c %s "$tmp/bob.pfm")"
check; [ "$(genus_of "$tmp/bob_gi.obj")" = 1 ] && [ "$(grep -c '^f ' "$tmp/bob_gi.obj")" -eq 1024 ] ||
  fail "bob's image surface: genus $(genus_of "$tmp/bob_gi.obj"), $(grep -c '^f ' "$tmp/bob_gi.obj") quads"
check; [ "$(be32 "$tmp/bob.png" 16)" -eq 33 ] && [ "$(be32 "$tmp/bob.png" 20)" -eq 33 ] || fail "preview size"
check; "$ism" geometry-image "$bob" --size 33 --out "$tmp/again.pfm" >/dev/null 2>&1 && cmp -s "$tmp/bob.pfm" "$tmp/again.pfm" ||
  fail "two runs give different bytes"
check; "$ism" geometry-image "$cow" --size 17 --out "$tmp/cow.pfm" --mesh-out "$tmp/cow_gi.obj" --json >"$tmp/cow.json" 2>/dev/null ||
  fail "geometry-image cow exit $?"
check; [ "$(genus_of "$tmp/cow_gi.obj")" = 0 ] && grep -q '"kind": "octahedral"' "$tmp/cow.json" || fail "cow's image: $(cat "$tmp/cow.json")"

one_line_error() {  # expected text, then the command
  local want=$1; shift
  "$@" >/dev/null 2>"$tmp/err"; local status=$?
  [ $status -eq 2 ] && [ "$(grep -c '^error: ' "$tmp/err")" -eq 1 ] && grep -q "^error: .*$want" "$tmp/err" ||
    fail "$*: exit $status, $(cat "$tmp/err")"
}
check; one_line_error "double_torus_blocky.obj: genus 2 has no base domain" "$ism" remesh "$dtorus" --out "$tmp/x.obj"
check; one_line_error "cow.off: genus 0 does not fit the torus" "$ism" remesh "$cow" --domain torus --out "$tmp/x.obj"
check; one_line_error "needs a closed mesh" "$ism" geometry-image "$disk" --out "$tmp/x.pfm"
check; one_line_error "needs an odd --size" "$ism" geometry-image "$cow" --size 32 --out "$tmp/x.pfm"
check; one_line_error "would overwrite the input" "$ism" remesh "$cow" --out "$cow"
check; [ ! -e "$tmp/x.obj" ] && [ ! -e "$tmp/x.pfm" ] || fail "a refused command wrote output"
finish
