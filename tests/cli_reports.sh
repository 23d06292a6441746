#!/bin/sh
# The committed reports/ are exactly what `make reports` makes:
# regenerate every report of every tracks/*.yaml into a temporary directory,
# through the same code path (`trackaudit audit` with no track argument), and
# compare byte for byte, the list of files included.  Fix a failure with
# `make reports` and commit.
# The date is tools/reports_epoch.sh's, as for `make reports` and `make audit`:
# in a git checkout with committed inputs, the time of their last commit, so
# the committed reports are what `make audit` writes on a fresh clone.  With
# edited inputs, or outside git, the date is taken from the committed reports
# themselves and only the rest is compared.
# In a git checkout the comparison is against the committed reports (HEAD);
# elsewhere against reports/ as it is.
. tests/cli_lib.sh

committed=$tmp/committed
mkdir -p "$committed"
if git rev-parse --verify -q HEAD:reports >/dev/null 2>&1; then
  git archive HEAD reports | tar -x -C "$committed" && committed=$committed/reports
else
  committed=reports
fi

epoch=$(sh tools/reports_epoch.sh)
if [ -z "$epoch" ]; then
  when=$(sed -n 's/^| date (UTC) | \(.*\) |$/\1/p' "$committed"/*.md | head -n 1)
  epoch=$(date -u -d "$when" +%s 2>/dev/null)
  echo "cli_reports: inputs edited or no git: comparing with the committed reports' date $when"
else
  check "the committed reports are dated by the inputs' last commit ($(date -u -d "@$epoch" +%Y-%m-%dT%H:%M:%SZ))" \
    grep -qF "| date (UTC) | $(date -u -d "@$epoch" +%Y-%m-%dT%H:%M:%SZ) |" "$committed/whistler-2010.md"
fi

mkdir "$tmp/new"
SOURCE_DATE_EPOCH=$epoch "$BIN" audit --quiet --reports-dir "$tmp/new" >/dev/null 2>"$tmp/err"; rc=$?
if [ "$rc" -gt 1 ]; then
  ko "regenerating the reports: rc=$rc: $(cat "$tmp/err")"
elif diff -r "$committed" "$tmp/new" >"$tmp/diff" 2>&1; then
  ok
else
  ko "reports/ is out of date (run 'make reports' and commit); differences:"
  grep -E '^(Only in|diff )' "$tmp/diff" | sed 's/^/      /' | head -20
fi
finish cli_reports
