# Shared by the CLI test scripts: a scratch folder removed on exit and pass/fail
# counting that ends with the "N passed, N failed" line CI reads.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
checked=0
fail() { echo "FAIL $*"; failures=$((failures + 1)); }
check() { checked=$((checked + 1)); }
finish() {
  echo "$((checked - failures)) passed, $failures failed"
  [ "$failures" -eq 0 ]
}
# The big-endian 32-bit number at byte offset $2 of file $1 (a PNG's width is at 16,
# its height at 20).
be32() { od -An -tu1 -j "$2" -N4 "$1" | awk '{ print (($1 * 256 + $2) * 256 + $3) * 256 + $4 }'; }
