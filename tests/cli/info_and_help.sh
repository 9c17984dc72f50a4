#!/usr/bin/env bash
# The CLI's contract: --help everywhere, usage errors exit 2, `info --json` has the
# documented keys and is byte-identical across runs, text output for humans.
set -u
ism=$1
meshes=$2
failures=0
checked=0
expect() {  # expect STATUS DESCRIPTION -- COMMAND...
  local want=$1 what=$2; shift 3
  checked=$((checked + 1))
  "$@" >/tmp/ism_cli_out.$$ 2>/tmp/ism_cli_err.$$
  local got=$?
  if [ "$got" -ne "$want" ]; then
    echo "FAIL $what: exit $got, expected $want"; cat /tmp/ism_cli_err.$$; failures=$((failures + 1))
  else
    echo "ok   $what"
  fi
}
expect 0 "ism --help" -- "$ism" --help
expect 0 "ism info --help" -- "$ism" info --help
expect 0 "ism --version" -- "$ism" --version
expect 2 "ism without a subcommand" -- "$ism"
expect 2 "unknown subcommand" -- "$ism" frobnicate
expect 2 "info without a mesh" -- "$ism" info
expect 2 "unknown option" -- "$ism" info --bogus "$meshes/sphere.off"

expect 0 "info --json on the bundled sphere" -- "$ism" info --json "$meshes/sphere.off"
for key in vertices faces edges components boundary_loops euler_characteristic genus manifold orientable degenerate_faces; do
  checked=$((checked + 1))
  if ! grep -q "\"$key\":" /tmp/ism_cli_out.$$; then echo "FAIL --json lacks key $key"; failures=$((failures + 1)); fi
done
checked=$((checked + 1))
if ! grep -q '"genus": 0,' /tmp/ism_cli_out.$$ || ! grep -q '"faces": 320,' /tmp/ism_cli_out.$$; then
  echo "FAIL sphere.off facts are wrong"; failures=$((failures + 1))
fi
cp /tmp/ism_cli_out.$$ /tmp/ism_cli_first.$$
"$ism" info --json "$meshes/sphere.off" >/tmp/ism_cli_out.$$ 2>/dev/null
checked=$((checked + 1))
cmp -s /tmp/ism_cli_first.$$ /tmp/ism_cli_out.$$ || { echo "FAIL info --json is not deterministic"; failures=$((failures + 1)); }
# One short line naming the problem (issue 11, item 12).
said() {  # said DESCRIPTION PATTERN: the last stderr is one line under 300 characters matching PATTERN
  checked=$((checked + 1))
  if [ "$(wc -l </tmp/ism_cli_err.$$)" -ne 1 ] || [ "$(wc -c </tmp/ism_cli_err.$$)" -gt 300 ] ||
     ! grep -q -- "$2" /tmp/ism_cli_err.$$; then
    echo "FAIL $1: $(head -c 400 /tmp/ism_cli_err.$$)"; failures=$((failures + 1))
  fi
}
expect 2 "a mistyped command" -- "$ism" frobnicate "$meshes/sphere.off"
said "the mistyped command is named" "unknown command 'frobnicate' (commands: info, "
expect 2 "--max-cells out of range" -- "$ism" map "$meshes/sphere.off" "$meshes/ellipsoid.off" \
  --features "$meshes/sphere_ellipsoid.pairs" --max-cells 1e309 --out /tmp/ism_cli_never.$$.ismap
said "a short range message" "expected an integer from 1 to"
scratch=$(mktemp -d)
{ printf '0 '; printf '9%.0s' $(seq 400); echo; } >"$scratch/long_id.pairs"
expect 2 "a 400-digit feature id" -- "$ism" partition "$meshes/sphere.off" "$meshes/ellipsoid.off" --features "$scratch/long_id.pairs"
said "the id is cut" "(400 characters)"
mkdir "$scratch/folder.pairs" "$scratch/folder.ismap"
expect 2 "a folder as the feature file" -- "$ism" map "$meshes/sphere.off" "$meshes/ellipsoid.off" \
  --features "$scratch/folder.pairs" --out "$scratch/m.ismap"
said "a folder is named as one" "folder.pairs: is a directory, not a file"
expect 2 "a folder as the map file" -- "$ism" certify "$scratch/folder.ismap" "$meshes/sphere.off" "$meshes/ellipsoid.off"
said "a folder is named as one" "folder.ismap: is a directory, not a map file"
rm -rf "$scratch"

expect 0 "info text output" -- "$ism" info "$meshes/ellipsoid.off"
checked=$((checked + 1))
grep -q "usable for mapping    yes" /tmp/ism_cli_out.$$ || { echo "FAIL text output lacks the verdict"; failures=$((failures + 1)); }
rm -f /tmp/ism_cli_out.$$ /tmp/ism_cli_err.$$ /tmp/ism_cli_first.$$
echo "$((checked - failures)) passed, $failures failed"
[ "$failures" -eq 0 ]
