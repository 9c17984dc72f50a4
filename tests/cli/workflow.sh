#!/usr/bin/env bash
# The Snakemake workflow (experiments/workflow/Snakefile) gives results.csv and
# results.md byte for byte those of ism_experiments alone, with --cores 1 and 2, on a
# small manifest of Kanai, sphere and ISM pairs, and with --cores 2 on
# experiments/pairs.manifest;
# --list, --only and --assemble refuse what they cannot use.
set -u
experiments=$1
shared=$2
data=$3        # tests/data
meshes=$4      # the repository's data/meshes
snakefile=$5
pairs_manifest=$6  # experiments/pairs.manifest
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
printf '0\n40\n80\n120\n20\n60\n100\n140\n10\n' >"$tmp/self.lm"
cat >"$tmp/tiny.manifest" <<END
sphere_ellipsoid sphere shared:data/meshes/cgal/sphere.off shared:data/meshes/cgal/ellipsoid.off
nefertiti_blob   kanai  shared:data/meshes/cgal/nefertiti.off shared:data/meshes/cgal/blob.off features $data/partition/nefertiti_blob.pairs
nefertiti_blob_ism ism  shared:data/meshes/cgal/nefertiti.off shared:data/meshes/cgal/blob.off features $data/partition/nefertiti_blob.pairs
sphere_self_ism  ism    $meshes/sphere.off $meshes/sphere.off landmarks self.lm self.lm heldout 5
broken           kanai  $meshes/sphere.off $meshes/sphere.off features repeat.pairs
END
printf '0 0\n0 40\n' >"$tmp/repeat.pairs"  # a pair that fails: still a row

compare() {  # compare MANIFEST NAME CORES...: alone, then the workflow on each number of cores
  local manifest=$1 name=$2
  shift 2
  "$experiments" "$manifest" --out "$tmp/$name.alone" --shared "$shared" >/dev/null 2>&1
  check; [ -s "$tmp/$name.alone/results.csv" ] || fail "$name: no results.csv alone"
  for cores in "$@"; do
    check
    snakemake -s "$snakefile" --cores $cores --quiet --directory "$tmp" \
      --config manifest="$manifest" out="$tmp/$name.$cores" runner="$experiments" shared="$shared" >"$tmp/log" 2>&1 ||
      { fail "$name: snakemake --cores $cores: $(tail -5 "$tmp/log")"; continue; }
    for file in results.csv results.md; do
      check; cmp -s "$tmp/$name.alone/$file" "$tmp/$name.$cores/$file" || fail "$name: $file differs with --cores $cores"
    done
    check; [ "$(grep -c '"ism_version": ' "$tmp/$name.$cores/results.json")" -eq "$(grep -c '"ism_version": ' "$tmp/$name.alone/results.json")" ] ||
      fail "$name: results.json rows differ in number"
  done
}
compare "$tmp/tiny.manifest" tiny 1 2
check; grep -q '^broken,kanai,.*failed: ' "$tmp/tiny.1/results.csv" || fail "the failed pair is not a row of the workflow's table"
check; [ "$(wc -l <"$tmp/tiny.2/results.csv")" -eq 6 ] || fail "want 5 rows"
compare "$pairs_manifest" pairs 2

# --list names the pairs in order; --only and --assemble refuse what they cannot use.
check; [ "$("$experiments" "$tmp/tiny.manifest" --list --shared "$shared" | tr '\n' ' ')" = "sphere_ellipsoid nefertiti_blob nefertiti_blob_ism sphere_self_ism broken " ] ||
  fail "--list: $("$experiments" "$tmp/tiny.manifest" --list --shared "$shared")"
check; "$experiments" "$tmp/tiny.manifest" --only nosuch --out "$tmp/x" --shared "$shared" >/dev/null 2>"$tmp/err"
[ $? -eq 2 ] && grep -q "^error: $tmp/tiny.manifest: has no pair named nosuch$" "$tmp/err" || fail "--only nosuch: $(cat "$tmp/err")"
rm -rf "$tmp/tiny.1/pairs/broken"
check; "$experiments" "$tmp/tiny.manifest" --assemble "$tmp/tiny.1/pairs" --out "$tmp/x" --shared "$shared" >/dev/null 2>"$tmp/err"
[ $? -eq 2 ] && grep -q "^error: $tmp/tiny.1/pairs/broken/results.json: " "$tmp/err" || fail "--assemble, a pair missing: $(cat "$tmp/err")"
check; "$experiments" "$tmp/tiny.manifest" --shared "$shared" >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] && grep -q -- "--out" "$tmp/err" ||
  fail "no --out: $(cat "$tmp/err")"
finish
