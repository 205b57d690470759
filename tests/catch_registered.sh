#!/usr/bin/env bash
# Every Catch test case is a ctest test of its own, under its own name: CMake's list syntax
# splits a case name at ";" and folds cases after an unbalanced "[" or "]" into one, and the
# pieces then match no case (and ran nothing: that hid six cases until 2026-12-22).
#   catch_registered.sh TEST_BINARY   (catch_discover_tests writes its list beside the binary)
set -euo pipefail
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
{ "$1" --list-test-names-only || true; } | grep . | sort > "$tmp/cases"  # (Catch exits with the count)
list=$(ls -t "$(dirname "$1")"/"$(basename "$1")"_tests-*.cmake | head -1)  # (the newest: the arguments name it)
sed -n 's/^add_test( \[==\[\(.*\)\]==\] \/.*/\1/p' "$list" | sort > "$tmp/registered"
if ! cmp -s "$tmp/cases" "$tmp/registered"; then
  echo "FAIL: the Catch test cases and the ctest tests differ (a case name with ';', '[' or ']'?):"
  diff "$tmp/cases" "$tmp/registered" | head -20
  exit 1
fi
echo "ok - $(wc -l < "$tmp/cases") Catch test cases, each a ctest test of the same name"
