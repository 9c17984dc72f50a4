#!/usr/bin/env bash
# ism_stress (docs/stress.md): the copies of a genus-1 mesh are made with their genus,
# ground truth and features, twice the same bytes; the manifest it writes runs in
# ism_experiments, where both methods map the rigid copy exactly home (certified,
# stretch below 1.05, every vertex on its copy: every patch is the same triangulation,
# drawn once; ISM keeps that map because its stretch is lower than its optimized
# charts') and a truth file for other
# meshes fails its row by name; bad lists are one `error:` line with exit 2.
set -u
stress=$1
experiments=$2
shared=$3
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
printf '# a test list\nrotor shared:data/meshes/cgal/rotor.off\n' >"$tmp/one.list"

check; "$stress" --help >/dev/null || fail "--help"
check; "$stress" "$tmp/one.list" --out "$tmp/a" --shared "$shared" >/dev/null 2>"$tmp/err" || fail "run 1 exit $?: $(tail -3 "$tmp/err")"
check; "$stress" "$tmp/one.list" --out "$tmp/b" --shared "$shared" --json >"$tmp/b.json" 2>/dev/null || fail "run 2 exit $?"
check; (cd "$tmp/a" && find . -type f | sort | xargs sha256sum) >"$tmp/a.sums" &&
  (cd "$tmp/b" && find . -type f | sort | xargs sha256sum) >"$tmp/b.sums" && cmp -s "$tmp/a.sums" "$tmp/b.sums" ||
  fail "two runs differ: $(diff "$tmp/a.sums" "$tmp/b.sums" | head -3)"
check; ! grep -rqF "$shared" "$tmp/a" || fail "the outputs hold this machine's shared path: $(grep -rlF "$shared" "$tmp/a" | head -3)"
check; grep -q '"made": 4' "$tmp/b.json" || fail "--json: $(head -5 "$tmp/b.json")"
for copy in remeshed decimated noised rigid; do
  check; grep -q "^rotor,$copy,.*,1,1,1200,[0-9]*,6,ok$" "$tmp/a/copies.csv" || fail "copies.csv for $copy: $(grep ",$copy," "$tmp/a/copies.csv")"
  check; [ -s "$tmp/a/meshes/rotor-$copy.obj" ] && [ -s "$tmp/a/features/rotor-$copy.pairs" ] || fail "files of $copy"
  check; grep -q "^ism-ground-truth 1 600 [0-9]*$" "$tmp/a/truth/rotor-$copy.truth" || fail "truth header of $copy"
done
check; grep -q ',rigid,.*,1200,1200,' "$tmp/a/copies.csv" && grep -q ',noised,.*,1200,1200,' "$tmp/a/copies.csv" ||
  fail "noised and rigid copies keep the faces"
check; [ "$(grep -c '^rotor-' "$tmp/a/stress.manifest")" -eq 8 ] || fail "manifest: want 4 copies x 2 methods"
# The rigid copy through ISM and through Kanai, and a truth file that belongs to other
# meshes.
grep '^rotor-rigid-ism \|^rotor-rigid-kanai ' "$tmp/a/stress.manifest" >"$tmp/a/run.manifest"
grep '^rotor-rigid-kanai ' "$tmp/a/stress.manifest" | sed 's/^rotor-rigid-kanai/wrong_truth/; s|truth/rotor-rigid.truth|truth/rotor-decimated.truth|' >>"$tmp/a/run.manifest"
check; "$experiments" "$tmp/a/run.manifest" --out "$tmp/run" --shared "$shared" --no-plots >/dev/null 2>"$tmp/err"
[ $? -eq 1 ] || fail "want exit 1 (one row fails): $(tail -3 "$tmp/err")"
column() { awk -F, -v want="$1" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == want) c = i; next } { print $1, $c }' "$tmp/run/results.csv"; }
check; [ "$(column certified | grep rotor-rigid-ism)" = "rotor-rigid-ism true" ] || fail "rigid not certified: $(column status)"
check; column stretch_symmetric | awk '$1 == "rotor-rigid-ism" { found = 1; ok = ($2 >= 1 && $2 < 1.05) } END { exit !(found && ok) }' ||
  fail "rigid stretch $(column stretch_symmetric | grep rigid)"
# Every patch is the same triangulation, and the given correspondence (each vertex to
# its copy) has a lower stretch than the optimized charts' map: ISM keeps it.
check; [ "$(column truth_max | grep rotor-rigid-ism)" = "rotor-rigid-ism 0" ] ||
  fail "rigid truth error: $(column truth_mean | grep rigid) $(column truth_max | grep rigid)"
# Kanai: every patch is the same triangulation on the copy, so every vertex is the
# node of its own copy (docs/stress.md): the error is exactly 0.
check; [ "$(column certified | grep rotor-rigid-kanai)" = "rotor-rigid-kanai true" ] &&
  [ "$(column truth_max | grep rotor-rigid-kanai)" = "rotor-rigid-kanai 0" ] &&
  [ "$(column crossings | grep rotor-rigid-kanai)" = "rotor-rigid-kanai 0" ] ||
  fail "kanai rigid: $(column status | grep rotor-rigid-kanai) $(column truth_max | grep rotor-rigid-kanai)"
check; grep -q '^wrong_truth,.*failed: .*rotor-decimated.truth: is for meshes of 600 and [0-9]* vertices, not 600 and 600' "$tmp/run/results.csv" ||
  fail "wrong truth row: $(grep wrong_truth "$tmp/run/results.csv" | cut -c1-300)"
# Bad lists: one error line naming the file, exit 2, nothing written.
printf 'rotor\n' >"$tmp/bad.list"
check; "$stress" "$tmp/bad.list" --out "$tmp/c" 2>"$tmp/err" >/dev/null; [ $? -eq 2 ] && [ "$(wc -l <"$tmp/err")" -eq 1 ] &&
  grep -q "^error: .*bad.list: want 'name mesh' (line 1)$" "$tmp/err" || fail "bad list: $(cat "$tmp/err")"
printf 'x no/such/file.off\n' >"$tmp/bad.list"
check; "$stress" "$tmp/bad.list" --out "$tmp/c" 2>"$tmp/err" >/dev/null; [ $? -eq 2 ] && grep -q "no such file: no/such/file.off (line 1)" "$tmp/err" ||
  fail "missing mesh: $(cat "$tmp/err")"
check; [ ! -e "$tmp/c" ] || fail "a bad list wrote $tmp/c"
printf 'rotor-2 shared:data/meshes/cgal/rotor.off\n' >"$tmp/bad.list"
check; "$stress" "$tmp/bad.list" --out "$tmp/c" 2>"$tmp/err" >/dev/null; [ $? -eq 2 ] && grep -q "may not hold" "$tmp/err" ||
  fail "a name with '-': $(cat "$tmp/err")"
# A repeated copy or method is listed once (two pairs of one name would spoil the manifest).
check; "$stress" "$tmp/one.list" --out "$tmp/d" --shared "$shared" --copies rigid,rigid --methods ism,ism >/dev/null 2>&1 &&
  [ "$(grep -c '^rotor-rigid-ism ' "$tmp/d/stress.manifest")" -eq 1 ] && [ "$(grep -c '^rotor-' "$tmp/d/stress.manifest")" -eq 1 ] ||
  fail "repeats: $(grep '^rotor' "$tmp/d/stress.manifest")"
check; "$stress" "$tmp/one.list" --out "$tmp/c" --copies twisted 2>"$tmp/err" >/dev/null; [ $? -eq 2 ] || fail "--copies twisted accepted"
finish
