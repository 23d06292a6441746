#!/bin/sh
# Run every test program given as arguments, then the command-line suites
# (every tests/cli_*.sh but the helper library cli_lib.sh, or the list in
# $SUITES), and print one closing line "suites: N passed, N failed, N skipped"
# (suites, not assertions).  A suite that exits 77 was skipped (it said why);
# exit non-zero if any failed.
passed=0; failed=0; skipped=0
for t in "$@"; do
  if "$t"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAILED: $t"; fi
done
for s in ${SUITES:-tests/cli_*.sh}; do
  [ -f "$s" ] || { [ -n "${SUITES:-}" ] && { failed=$((failed + 1)); echo "FAILED: $s: no such suite"; }; continue; }
  [ "$s" = tests/cli_lib.sh ] && continue # sourced by the suites, not one itself
  sh "$s"; rc=$?
  case $rc in
    0) passed=$((passed + 1)) ;;
    77) skipped=$((skipped + 1)); echo "SKIPPED: $s" ;;
    *) failed=$((failed + 1)); echo "FAILED: $s" ;;
  esac
done
echo "suites: $passed passed, $failed failed, $skipped skipped"
[ "$failed" -eq 0 ]
