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
