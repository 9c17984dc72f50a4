#!/usr/bin/env bash
# `ism partition`: two PLY files and paths.txt on success, --json keys, exit 1 never
# for the bundled pair, one-line errors and exit 2 for unusable input.
set -u
ism=$1
shared=$2
data=$3
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
m=$shared/data/meshes
s=$m/cgal/sphere.off
e=$m/cgal/ellipsoid.off
printf '# sphere -> ellipsoid\n0 0\n19 19\n38 38\n57 57\n76 76\n' >"$tmp/five.txt"

check; "$ism" partition --help >/dev/null || fail "partition --help"
check; "$ism" partition "$s" "$e" --features "$tmp/five.txt" --out "$tmp/out" --json >"$tmp/out.json" 2>"$tmp/err" || fail "partition exit $?"
for key in legal features inserted_features paths patches counters seconds; do
  check; grep -q "\"$key\":" "$tmp/out.json" || fail "--json lacks $key"
done
check; grep -q '"legal": true' "$tmp/out.json" && grep -q '"patches": 6,' "$tmp/out.json" || fail "5 features on a sphere: 6 certified patches"
check; [ "$(ls "$tmp/out" | sort | tr '\n' ' ')" = "a.ply b.ply paths.txt " ] || fail "output folder holds $(ls "$tmp/out")"
check; head -1 "$tmp/out/a.ply" | grep -q '^ply' && grep -q '^property int patch' "$tmp/out/b.ply" || fail "PLY with a patch property"
check; "$ism" info --json "$tmp/out/a.ply" >"$tmp/info.json" && grep -q '"genus": 0,' "$tmp/info.json" && grep -q '"manifold": true' "$tmp/info.json" || fail "refined A is not a closed genus-0 manifold"
check; grep -q '^path 0 ' "$tmp/out/paths.txt" && grep -q '^A ' "$tmp/out/paths.txt" && grep -q '^B ' "$tmp/out/paths.txt" || fail "paths.txt format"
check; "$ism" partition "$s" "$e" --features "$tmp/five.txt" --validate every-step >/dev/null 2>&1 || fail "--validate every-step"
check; "$ism" partition "$s" "$e" --features "$tmp/five.txt" --out "$tmp/again" >/dev/null 2>&1 && cmp -s "$tmp/out/a.ply" "$tmp/again/a.ply" && cmp -s "$tmp/out/paths.txt" "$tmp/again/paths.txt" || fail "output is not deterministic"
# Landmark lists row by row.
printf '0\n19\n38\n57\n' >"$tmp/la.txt"; printf '0\n19\n38\n57\n' >"$tmp/lb.txt"
check; "$ism" partition "$s" "$e" --landmarks-a "$tmp/la.txt" --landmarks-b "$tmp/lb.txt" >/dev/null 2>&1 || fail "landmark lists"

check; "$ism" partition "$s" "$e" --features "$data/partition/sphere_cube.pairs" --pcm "$data/partition/sphere_cube.pcm" --json 2>/dev/null | grep -q '"patches": 6,' || fail "--pcm cube: 6 tiles"
# The cube's faces listed clockwise are not the tiles found: exit 1, files still written.
sed '/^#/!s/^\([0-9]*\) \([0-9]*\) \([0-9]*\) \([0-9]*\)$/\4 \3 \2 \1/' "$data/partition/sphere_cube.pcm" >"$tmp/clockwise.pcm"
check; "$ism" partition "$s" "$e" --features "$data/partition/sphere_cube.pairs" --pcm "$tmp/clockwise.pcm" --out "$tmp/cw" >/dev/null 2>&1; [ $? -eq 1 ] || fail "a clockwise control mesh should exit 1"
printf '0 1\n' >"$tmp/short.pcm"

expect_error() {  # expect_error FILE-IN-MESSAGE ARGS...: exit 2 and one line 'error: FILE: ...'
  local file=$1
  shift
  check
  "$ism" partition "$@" >/dev/null 2>"$tmp/err"
  local status=$?
  [ $status -eq 2 ] || fail "exit $status (want 2) for: $*"
  # Progress lines may precede it; exactly one error line names the file.
  [ "$(grep -c '^error:' "$tmp/err")" -eq 1 ] && grep -q "^error: $file: " "$tmp/err" || fail "message for $*: $(cat "$tmp/err")"
}
expect_error "$m/cgal/pipe.off" "$s" "$m/cgal/pipe.off" --features "$tmp/five.txt"
printf '0 0\n19 9999\n' >"$tmp/range.txt"
expect_error "$tmp/range.txt" "$s" "$e" --features "$tmp/range.txt"
printf '0 0\n0 19\n' >"$tmp/repeat.txt"
expect_error "$tmp/repeat.txt" "$s" "$e" --features "$tmp/repeat.txt"
printf '0\n19\n38\n' >"$tmp/lb3.txt"
expect_error "$tmp/lb3.txt" "$s" "$e" --landmarks-a "$tmp/la.txt" --landmarks-b "$tmp/lb3.txt"
# A bad id in one landmark list: the message names that list, not the other.
printf '0
19
9999
57
' >"$tmp/la_range.txt"
expect_error "$tmp/la_range.txt" "$s" "$e" --landmarks-a "$tmp/la_range.txt" --landmarks-b "$tmp/lb.txt"
printf '0
19
0
57
' >"$tmp/lb_repeat.txt"
expect_error "$tmp/lb_repeat.txt" "$s" "$e" --landmarks-a "$tmp/la.txt" --landmarks-b "$tmp/lb_repeat.txt"
expect_error "$tmp/missing.txt" "$s" "$e" --features "$tmp/missing.txt"
expect_error "$tmp/missing.off" "$tmp/missing.off" "$e" --features "$tmp/five.txt"
printf '0 zero\n' >"$tmp/bad.txt"
expect_error "$tmp/bad.txt" "$s" "$e" --features "$tmp/bad.txt"
expect_error "$data/partition/nefertiti_blob_mismatch.pairs" "$m/cgal/nefertiti.off" "$m/cgal/blob.off" --features "$data/partition/nefertiti_blob_mismatch.pairs"
expect_error "$tmp/short.pcm" "$s" "$e" --features "$data/partition/sphere_cube.pairs" --pcm "$tmp/short.pcm"
finish
