#!/bin/sh
# The committed reports/ are exactly what `make reports` makes (issue 5):
# regenerate every report of every tracks/*.yaml with the Makefile's
# REPORTS_EPOCH into a temporary directory, through the same code path
# (`trackaudit audit` with no track argument), and compare byte for byte,
# the list of files included.  Fix a failure with `make reports` and commit.
# In a git checkout the comparison is against the committed reports (HEAD), so
# that running the main command, which rewrites reports/ dated now, does not
# make this test fail; elsewhere against reports/ as it is.
BIN=${BIN:-build/trackaudit}
pass=0; fail=0
tmp=$(mktemp -d); err=$(mktemp)
trap 'rm -rf "$tmp" "$tmp.committed" "$err"' EXIT

epoch=$(sed -n 's/^REPORTS_EPOCH *= *\([0-9][0-9]*\).*/\1/p' Makefile)
if [ -z "$epoch" ]; then
  echo "FAIL: no REPORTS_EPOCH = N line in the Makefile"; fail=$((fail + 1))
else
  SOURCE_DATE_EPOCH=$epoch "$BIN" audit --quiet --reports-dir "$tmp" >/dev/null 2>"$err"; rc=$?
  if [ "$rc" -gt 1 ]; then
    fail=$((fail + 1)); echo "FAIL: regenerating the reports: rc=$rc: $(cat "$err")"
  elif ! committed=$(mkdir -p "$tmp.committed" && echo "$tmp.committed") ||
       ! { if git rev-parse --verify -q HEAD:reports >/dev/null 2>&1; then
             git archive HEAD reports | tar -x -C "$committed" && committed=$committed/reports
           else committed=reports; fi; }; then
    fail=$((fail + 1)); echo "FAIL: cannot read the committed reports"
  elif diff -r "$committed" "$tmp" >"$err" 2>&1; then
    pass=$((pass + 1))
  else
    fail=$((fail + 1))
    echo "FAIL: reports/ is out of date (run 'make reports' and commit); differences:"
    grep -E '^(Only in|diff )' "$err" | sed 's/^/      /' | head -20
  fi
fi
echo "cli_reports: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
