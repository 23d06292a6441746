#!/bin/sh
# The README's results tables are the program's own (tests/readme_tables.py;
# each figure to the digits the README prints, each verdict and flag list
# exactly):
#   - make check: the table under rules/containment.yaml against the committed
#     reports (reports/NAME.json; tests/cli_reports.sh holds those to `make
#     audit`), every row;
#   - make check-full: also the example design's table under
#     rules/homologation.yaml against the audit run now (the steered sled over
#     the driver-error box, 18 locations: 27 s of CPU).
# A check that cannot fail is a defect: the checker itself is run on a README
# with one figure, one angle and one flag list changed, and must refuse it.
. tests/cli_lib.sh
need python3 || { finish cli_readme; exit $?; }

check "README: the containment table is reports/*.json's" python3 tests/readme_tables.py containment README.md reports
sed 's/| 7.54 deg | 3.44 m at 12 deg | 1.00 m |/| 7.55 deg | 3.44 m at 12 deg | 1.00 m |/' README.md >"$tmp/bad.md"
check "README checker: a critical angle changed by 0.01 deg is refused" sh -c "! python3 tests/readme_tables.py containment '$tmp/bad.md' reports >/dev/null"

if full; then
  export SOURCE_DATE_EPOCH=1704067200
  "$BIN" audit tracks/example-design.yaml --rules homologation --format json -o "$tmp/h.json" 2>"$tmp/err"; rc=$?
  check "homologation audit of the example: exit 1 (it fails) (rc $rc: $(head -c 200 "$tmp/err"))" [ "$rc" -eq 1 ]
  check "README: the homologation table is the audit's" python3 tests/readme_tables.py homologation README.md "$tmp/h.json"
  sed 's/FAIL: `NOT_CONTAINED`, `REMOVE_INSIDE_FILLET` |$/FAIL: `REMOVE_INSIDE_FILLET` |/' README.md >"$tmp/bad2.md"
  check "README checker: a dropped flag is refused" sh -c "! python3 tests/readme_tables.py homologation '$tmp/bad2.md' '$tmp/h.json' >/dev/null"
else
  echo "  (make check-full: the example's homologation table against its audit, 27 s of CPU)"
fi
finish cli_readme
