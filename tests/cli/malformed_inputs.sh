#!/usr/bin/env bash
# `ism info` on every file of the malformed corpus: exit status 2, nothing on stdout,
# exactly one line on stderr of the form `error: FILE: ...`, within 5 seconds.
# Files named valid_* are well-formed controls and must exit 0.
set -u
ism=$1
corpus=$2
failures=0
checked=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/a_directory.obj"

check_rejected() {
  local file=$1
  timeout 5 "$ism" info "$file" >"$tmp/out" 2>"$tmp/err"
  local status=$?
  checked=$((checked + 1))
  local lines
  lines=$(wc -l <"$tmp/err")
  if [ "$status" -ne 2 ]; then
    echo "FAIL $file: exit status $status, expected 2"; failures=$((failures + 1)); return
  fi
  if [ -s "$tmp/out" ]; then
    echo "FAIL $file: wrote to stdout"; failures=$((failures + 1)); return
  fi
  if [ "$lines" -ne 1 ] || ! grep -qF "error: $file: " "$tmp/err"; then
    echo "FAIL $file: stderr is not one 'error: FILE: ...' line:"; cat "$tmp/err"; failures=$((failures + 1)); return
  fi
  echo "ok   $(cat "$tmp/err")"
}

for file in "$corpus"/*; do
  case "$(basename "$file")" in
    valid_*)
      checked=$((checked + 1))
      if ! timeout 5 "$ism" info --json "$file" >"$tmp/out" 2>"$tmp/err"; then
        echo "FAIL $file: a valid file was rejected:"; cat "$tmp/err"; failures=$((failures + 1))
      fi ;;
    *) check_rejected "$file" ;;
  esac
done
check_rejected "$corpus/no_such_file.obj"
check_rejected "$tmp/a_directory.obj"

passed=$((checked - failures))
echo "$passed passed, $failures failed"
[ "$failures" -eq 0 ]
