#!/usr/bin/env bash
# ism_experiments: a tiny manifest run twice gives byte-identical results.csv and
# results.md, every pair certified, the identity map has symmetric stretch 1, timings
# live in timings.csv only, and a bad manifest line is one `error:` line with exit 2.
set -u
experiments=$1
shared=$2
data=$3    # tests/data
meshes=$4  # the repository's data/meshes
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
printf '# sphere.off with itself\n0 0\n40 40\n80 80\n120 120\n' >"$tmp/self.pairs"
printf '0\n40\n80\n120\n20\n60\n100\n140\n10\n' >"$tmp/self.lm"
cat >"$tmp/tiny.manifest" <<END
# name method mesh_a mesh_b [features FILE | landmarks LA LB]
sphere_ellipsoid sphere shared:data/meshes/cgal/sphere.off shared:data/meshes/cgal/ellipsoid.off
nefertiti_blob   kanai  shared:data/meshes/cgal/nefertiti.off shared:data/meshes/cgal/blob.off features $data/partition/nefertiti_blob.pairs
sphere_self      kanai  $meshes/sphere.off $meshes/sphere.off features self.pairs  # relative to the manifest
sphere_self_ism  ism    $meshes/sphere.off $meshes/sphere.off landmarks self.lm self.lm heldout 5
END

check; "$experiments" --help >/dev/null || fail "--help"
check; "$experiments" "$tmp/tiny.manifest" --out "$tmp/one" --shared "$shared" >/dev/null 2>"$tmp/err" || fail "run 1 exit $?: $(tail -3 "$tmp/err")"
check; "$experiments" "$tmp/tiny.manifest" --out "$tmp/two" --shared "$shared" --json >"$tmp/two.json" 2>/dev/null || fail "run 2 exit $?"
for file in results.csv results.md timings.csv; do
  check; [ -s "$tmp/one/$file" ] || fail "no $file"
done
for file in results.csv results.md results.json; do
  check; cmp -s "$tmp/one/$file" "$tmp/two/$file" || fail "$file differs between two runs"
done
# results.json: every row with the build and machine that made it (the CSV's rows name
# their input files by content hash and record the options of their map: see below).
check; [ "$(grep -c '"ism_version": ' "$tmp/one/results.json")" -eq 5 ] && grep -q '"cgal": "5\.' "$tmp/one/results.json" &&
  grep -q '"cores": [1-9]' "$tmp/one/results.json" && grep -q '"manifest_hash": "[0-9a-f]\{16\}"' "$tmp/one/results.json" ||
  fail "results.json lacks the provenance of each row"
check; grep -q '"rows": \[' "$tmp/two.json" || fail "--json lacks rows"
header=name,method,genus,faces_a,faces_b,features,inserted_features,patches,nodes,cells,crossings,certified,failed_check,stretch_symmetric,stretch_a_to_b,stretch_b_to_a,landmarks_given,heldout_mean_ab,heldout_max_ab,heldout_mean_ba,heldout_max_ba,nearest_mean,nearest_max,truth_mean,truth_max,hash_a,hash_b,status,file_hash_a,file_hash_b,file_hash_features,file_hash_truth,options
check; [ "$(head -1 "$tmp/one/results.csv")" = "$header" ] || fail "header: $(head -1 "$tmp/one/results.csv")"
check; [ "$(wc -l <"$tmp/one/results.csv")" -eq 5 ] || fail "want 4 rows"
# By column name: certified true and status ok on every row.
column() { awk -F, -v want="$1" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == want) c = i; next } { print $1, $c }' "$tmp/one/results.csv"; }
check; [ "$(column certified | grep -vc ' true$')" -eq 0 ] || fail "not all certified: $(column status)"
check; [ "$(column status | grep -vc ' ok$')" -eq 0 ] || fail "status: $(column status)"
check; column stretch_symmetric | awk '$1 == "sphere_self" { found = 1; d = $2 - 1; if (d < 0) d = -d; if (d > 1e-9) bad = 1 } END { exit !found || bad }' ||
  fail "identity map stretch $(column stretch_symmetric | grep sphere_self) is not 1 within 1e-9"
check; column stretch_symmetric | awk '$1 == "sphere_ellipsoid" { exit !($2 > 1) }' || fail "sphere -> ellipsoid stretch should exceed 1"
# ISM maps a mesh to itself by the identity: stretch 1, held-out landmarks exactly home.
check; column stretch_symmetric | awk '$1 == "sphere_self_ism" { found = 1; d = $2 - 1; if (d < 0) d = -d; if (d > 1e-9) bad = 1 } END { exit !found || bad }' ||
  fail "ism identity map stretch $(column stretch_symmetric | grep sphere_self_ism) is not 1 within 1e-9"
check; [ "$(column landmarks_given | grep sphere_self_ism)" = "sphere_self_ism 5" ] || fail "landmarks_given: $(column landmarks_given | grep sphere_self_ism)"
check; [ "$(column heldout_max_ab | grep sphere_self_ism)" = "sphere_self_ism 0" ] && [ "$(column heldout_max_ba | grep sphere_self_ism)" = "sphere_self_ism 0" ] ||
  fail "held-out landmarks of the identity map moved: $(column heldout_max_ab | grep sphere_self_ism)"
check; grep -q '^sphere_self,certify,' "$tmp/one/timings.csv" || fail "timings.csv lacks sphere_self,certify"
check; [ "$(column file_hash_a | awk '$1 == "sphere_self" { print $2 }')" = "$(column file_hash_b | awk '$1 == "sphere_self" { print $2 }')" ] &&
  [ "$(column file_hash_a | awk '$1 == "sphere_self" { print $2 }')" != "$(column file_hash_a | awk '$1 == "nefertiti_blob" { print $2 }')" ] &&
  column file_hash_a | awk '{ if (length($2) != 16 || $2 !~ /^[0-9a-f]+$/) exit 1 }' || fail "file hashes: $(column file_hash_a)"
check; grep '^nefertiti_blob,' "$tmp/one/results.csv" | grep -q '"{""method"":""kanai""' || fail "the options of the map are not in its row"
check; ! grep -qi seconds "$tmp/one/results.csv" || fail "results.csv holds timings"
# Plots: five 640 x 480 PNGs when python3 with matplotlib is installed, else a note.
if python3 -c 'import matplotlib' 2>/dev/null || /usr/bin/python3 -c 'import matplotlib' 2>/dev/null; then
  for plot in time_vs_faces stretch landmark_error success_by_genus truth_error; do
    file=$tmp/one/plots/$plot.png
    check; [ "$(od -An -tx1 -N8 "$file" 2>/dev/null | tr -d ' ')" = "89504e470d0a1a0a" ] &&
      [ "$(be32 "$file" 16)" -eq 640 ] && [ "$(be32 "$file" 20)" -eq 480 ] || fail "$plot.png is not a 640 x 480 PNG"
  done
else
  check; "$experiments" "$tmp/tiny.manifest" --out "$tmp/three" --shared "$shared" 2>&1 >/dev/null |
    grep -q '^experiments: plots skipped: ' || fail "no note that the plots were skipped"
fi
# --max-cells: a map over the limit is a failed row with the reason, the others unchanged.
check; "$experiments" "$tmp/tiny.manifest" --out "$tmp/capped" --shared "$shared" --no-plots --max-cells 50 >/dev/null 2>&1
[ $? -eq 1 ] && grep -q '^nefertiti_blob,.*failed: .*exceed 50 ' "$tmp/capped/results.csv" &&
  grep -q '^sphere_ellipsoid,.*,ok,' "$tmp/capped/results.csv" || fail "--max-cells 50: $(cut -c1-200 "$tmp/capped/results.csv")"
# --time-limit with --only: the watchdog writes the pair's row as failed, exit 1.
check; "$experiments" "$tmp/tiny.manifest" --only sphere_self_ism --out "$tmp/limited" --shared "$shared" --time-limit 0.05 >/dev/null 2>&1
[ $? -eq 1 ] && grep -q '^sphere_self_ism,ism,.*failed: time limit of 0.05 s passed (after: ' "$tmp/limited/results.csv" &&
  grep -q '^sphere_self_ism,total,0.05$' "$tmp/limited/timings.csv" || fail "--time-limit: $(cut -c1-300 "$tmp/limited/results.csv" 2>&1)"
check; "$experiments" "$tmp/tiny.manifest" --out "$tmp/plain" --shared "$shared" --no-plots >/dev/null 2>&1
[ -s "$tmp/plain/results.csv" ] && [ ! -e "$tmp/plain/plots" ] || fail "--no-plots drew plots"

expect_error() {  # expect_error LINE: the manifest's line LINE is reported, exit 2
  check
  "$experiments" "$tmp/bad.manifest" --out "$tmp/bad" --shared "$shared" >/dev/null 2>"$tmp/err"
  local status=$?
  [ $status -eq 2 ] || fail "exit $status (want 2) for line $1: $(sed -n "$1p" "$tmp/bad.manifest")"
  [ "$(grep -c '^error:' "$tmp/err")" -eq 1 ] && grep -q "^error: $tmp/bad.manifest: .*(line $1)$" "$tmp/err" ||
    fail "message for line $1: $(cat "$tmp/err")"
}
{ head -2 "$tmp/tiny.manifest"; echo "oops morph a.off b.off"; } >"$tmp/bad.manifest"; expect_error 3
{ head -2 "$tmp/tiny.manifest"; echo "x kanai shared:no/such.off shared:no/such.off features self.pairs"; } >"$tmp/bad.manifest"; expect_error 3
{ head -2 "$tmp/tiny.manifest"; echo "x kanai $meshes/sphere.off $meshes/sphere.off"; } >"$tmp/bad.manifest"; expect_error 3
{ head -2 "$tmp/tiny.manifest"; echo "x ism $meshes/sphere.off $meshes/sphere.off landmarks self.lm self.lm heldout 2"; } >"$tmp/bad.manifest"; expect_error 3
{ head -2 "$tmp/tiny.manifest"; echo "x kanai $meshes/sphere.off $meshes/sphere.off features self.pairs cross"; } >"$tmp/bad.manifest"; expect_error 3
{ head -2 "$tmp/tiny.manifest"; echo "x kanai $meshes/sphere.off $meshes/sphere.off features self.pairs metric conformal"; } >"$tmp/bad.manifest"; expect_error 3
{ head -2 "$tmp/tiny.manifest"; echo "x ism $meshes/sphere.off $meshes/sphere.off features self.pairs metric angle"; } >"$tmp/bad.manifest"; expect_error 3
{ head -2 "$tmp/tiny.manifest"; head -2 "$tmp/tiny.manifest" | tail -1; } >"$tmp/bad.manifest"; expect_error 3
# `metric conformal`: the row's map was optimized for it (its options say so), and it certifies;
# `cross`: the row's map let vertices cross paths (its options say so).
{ echo "sphere_self_conformal ism $meshes/sphere.off $meshes/sphere.off features self.pairs metric conformal"
  echo "sphere_self_cross ism $meshes/sphere.off $meshes/sphere.off features self.pairs cross"; } >"$tmp/options.manifest"
check; "$experiments" "$tmp/options.manifest" --out "$tmp/options" --shared "$shared" --no-plots >/dev/null 2>&1 &&
  grep -q '^sphere_self_conformal,ism,.*,ok,.*metric.*conformal' "$tmp/options/results.csv" &&
  grep -q '^sphere_self_cross,ism,.*,ok,.*cross_paths"*:true' "$tmp/options/results.csv" &&
  ! grep -q '^sphere_self_conformal,.*cross_paths"*:true' "$tmp/options/results.csv" ||
  fail "metric conformal / cross: $(cut -c1-300 "$tmp/options/results.csv" 2>&1)"
check; "$experiments" "$tmp/none.manifest" --out "$tmp/bad" >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] && grep -q "^error: $tmp/none.manifest: " "$tmp/err" || fail "missing manifest"
# A pair whose map fails is a row, the run goes on and exits 1.
printf '0 0\n0 40\n' >"$tmp/repeat.pairs"
{ echo "broken kanai $meshes/sphere.off $meshes/sphere.off features repeat.pairs"; sed -n 2p "$tmp/tiny.manifest"; } >"$tmp/partly.manifest"
check; "$experiments" "$tmp/partly.manifest" --out "$tmp/partly" --shared "$shared" >/dev/null 2>&1; [ $? -eq 1 ] || fail "a failed pair should exit 1"
check; grep -q '^broken,kanai,.*,"\?failed: ' "$tmp/partly/results.csv" && grep -q '^sphere_ellipsoid,sphere,.*,ok,' "$tmp/partly/results.csv" ||
  fail "failed row: $(cat "$tmp/partly/results.csv")"
finish
