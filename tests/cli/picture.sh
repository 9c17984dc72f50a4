#!/usr/bin/env bash
# ism picture: a PNG of the documented size (5 x 2 panels) whose header says so, the
# same bytes on every run, a map that does not certify refused (exit 1, nothing
# written), bad options and an output over the input refused in one line.
set -u
ism=$1
data=$2  # tests/data
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
map=$data/fuzz/octahedra.ismap

check; "$ism" picture --help >/dev/null || fail "--help"
check; "$ism" picture "$map" --out "$tmp/one.png" --panel 48 >/dev/null 2>&1 || fail "picture exit $?"
check; [ "$(od -An -tx1 -N8 "$tmp/one.png" | tr -d ' ')" = "89504e470d0a1a0a" ] || fail "not a PNG signature"
check; [ "$(od -An -c -j12 -N4 "$tmp/one.png" | tr -d ' ')" = "IHDR" ] || fail "no IHDR chunk first"
check; [ "$(be32 "$tmp/one.png" 16)" -eq 240 ] && [ "$(be32 "$tmp/one.png" 20)" -eq 96 ] ||
  fail "size $(be32 "$tmp/one.png" 16) x $(be32 "$tmp/one.png" 20), want 240 x 96"
check; "$ism" picture "$map" --out "$tmp/two.png" --panel 48 --json >"$tmp/two.json" 2>/dev/null || fail "--json exit $?"
check; cmp -s "$tmp/one.png" "$tmp/two.png" || fail "two runs give different bytes"
check; grep -q '"width": 240' "$tmp/two.json" && grep -q '"height": 96' "$tmp/two.json" || fail "--json: $(cat "$tmp/two.json")"
# A map whose node moved off its place does not certify: refused, nothing written.
awk '/^nodes /{ n = NR } n && NR == n + 1 { sub(/ f [0-9]+ /, " f 0 ") } { print }' "$map" >"$tmp/moved.ismap"
check; if cmp -s "$map" "$tmp/moved.ismap"; then fail "the corrupted copy equals the map"; fi
check; "$ism" picture "$tmp/moved.ismap" --out "$tmp/moved.png" >/dev/null 2>"$tmp/err"; status=$?
[ $status -eq 1 ] && [ ! -e "$tmp/moved.png" ] || fail "uncertified map: exit $status, $(cat "$tmp/err")"
check; "$ism" picture "$map" --out "$tmp/x.png" --panel 0 >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] && [ "$(wc -l <"$tmp/err")" -eq 1 ] ||
  fail "--panel 0: $(cat "$tmp/err")"
check; "$ism" picture "$map" --out "$map" >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] && grep -q "^error: " "$tmp/err" || fail "--out over the map: $(cat "$tmp/err")"
finish
