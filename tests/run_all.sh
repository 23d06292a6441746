#!/bin/sh
# Run every test program given as arguments, then every tests/cli_*.sh, and
# print one closing line "N passed, N failed" (suites, not assertions).
# Exit non-zero if any failed.
passed=0; failed=0
for t in "$@"; do
  if "$t"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAILED: $t"; fi
done
for s in tests/cli_*.sh; do
  [ -f "$s" ] || continue
  if sh "$s"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAILED: $s"; fi
done
echo "suites: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
