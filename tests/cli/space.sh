#!/usr/bin/env bash
# `ism space` and `ism blend` on maps from one reference (the bundled sphere): to the
# ellipsoid and to itself. Weights select shapes exactly, PCA writes the mean and the
# modes, and every kind of bad input exits 2 with one line.
set -u
ism=$1
meshes=$2  # the repository's data/meshes
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
s=$meshes/sphere.off
e=$meshes/ellipsoid.off
"$ism" map "$s" "$e" --method sphere --out "$tmp/to_ellipsoid.ismap" >/dev/null 2>&1
"$ism" map "$s" "$s" --method sphere --out "$tmp/to_self.ismap" >/dev/null 2>&1
"$ism" map "$e" "$s" --method sphere --out "$tmp/from_ellipsoid.ismap" >/dev/null 2>&1
printf '# two maps from the sphere\nto_ellipsoid.ismap\nto_self.ismap\n' >"$tmp/maps.txt"
vertices() { grep '^v ' "$1"; }

check; "$ism" space "$tmp/maps.txt" --out "$tmp/space" --json >"$tmp/space.json" 2>/dev/null || fail "space exit $?"
for f in mean.obj mode_1_minus.obj mode_1_plus.obj space.json; do
  check; [ -s "$tmp/space/$f" ] || fail "space did not write $f"
done
check; grep -q '"explained": 1' "$tmp/space.json" || grep -q '"explained": 0.9' "$tmp/space.json" || fail "the first mode should explain almost everything: $(cat "$tmp/space.json")"
check; [ "$(vertices "$tmp/space/mean.obj" | wc -l)" -eq "$(sed -n 2p "$s" | awk '{ print $1 }')" ] || fail "the mean has not the reference's vertices"

# Weights pick shapes: the reference, and the map to itself, are the sphere's vertices.
check; "$ism" blend "$tmp/maps.txt" --weights 1 0 0 --out "$tmp/ref.obj" >/dev/null 2>&1 &&
  "$ism" blend "$tmp/maps.txt" --weights 0 0 1 --out "$tmp/self.obj" >/dev/null 2>&1 &&
  "$ism" blend "$tmp/maps.txt" --weights 0 1 0 --out "$tmp/ell.obj" >/dev/null 2>&1 || fail "blend"
check; cmp -s <(vertices "$tmp/ref.obj") <(vertices "$tmp/self.obj") || fail "the identity map's shape is not the reference's"
check; ! cmp -s <(vertices "$tmp/ref.obj") <(vertices "$tmp/ell.obj") || fail "the ellipsoid's shape equals the sphere's"
check; "$ism" blend "$tmp/maps.txt" --weights 0.1 0.2 0.7 --out "$tmp/mix.obj" >/dev/null 2>&1 || fail "decimal weights summing to 1"

expect_error() {  # expect_error PATTERN COMMAND...: exit 2 and one error line matching
  check
  "$@" >/dev/null 2>"$tmp/err"
  local status=$?
  [ $status -eq 2 ] && [ "$(grep -c '^error:' "$tmp/err")" -eq 1 ] && grep -q "$pattern" "$tmp/err" ||
    fail "exit $status for $*: $(cat "$tmp/err")"
}
pattern="sum to 1"; expect_error "$ism" blend "$tmp/maps.txt" --weights 1 1 0 --out "$tmp/x.obj"
pattern="3 shapes .* 2 weights"; expect_error "$ism" blend "$tmp/maps.txt" --weights 0.5 0.5 --out "$tmp/x.obj"
printf 'to_ellipsoid.ismap\nfrom_ellipsoid.ismap\n' >"$tmp/mixed.txt"
pattern="from_ellipsoid.ismap: its mesh A"; expect_error "$ism" space "$tmp/mixed.txt" --out "$tmp/mixed"
printf '# nothing\n' >"$tmp/empty.txt"
pattern="lists no map file"; expect_error "$ism" space "$tmp/empty.txt" --out "$tmp/empty"
printf 'no_such.ismap\n' >"$tmp/missing.txt"
pattern="no_such.ismap: no such file"; expect_error "$ism" space "$tmp/missing.txt" --out "$tmp/missing"
finish
