#!/bin/sh
# `audit --format csv`: one row per judged item (each section of each track)
# saying what the JSON report of the same run says (tests/csv_json.py: the
# row count, every verdict, flag and number against the JSON's), the columns'
# units in their names, RFC 4180 quoting of text from the inputs, and the
# output machinery of every format: -o atomic, stdout whole or nothing, the
# report set's NAME.csv.  The computed entry's columns (homologation rules)
# are checked on the report set of cli_ride_audit; the sled's errors box
# columns and the search's convergence here, on a one-curve track under
# rules/homologation.yaml (below).
. tests/cli_lib.sh
need python3
W=tracks/whistler-2010.yaml
export SOURCE_DATE_EPOCH=1704067200

# --- the report set: one audit, every format ------------------------------------
mkdir "$tmp/set"
"$BIN" audit --quiet --reports-dir "$tmp/set" >"$tmp/stdout" 2>"$tmp/err"; rc=$?
check "the report set of the bundled tracks (rc $rc: $(head -2 "$tmp/err"))" [ "$rc" -le 1 ]
for t in tracks/*.yaml; do
  n=$(basename "$t" .yaml)
  check "$n.csv in the report set" [ -s "$tmp/set/$n.csv" ]
  check "$n.csv says what $n.json says (tests/csv_json.py)" python3 tests/csv_json.py "$tmp/set/$n.csv" "$tmp/set/$n.json"
done
has "$tmp/stdout" "(txt, json, md, html, csv per track; svg figures)"

# the oracle can fail: a verdict and a number changed, a row dropped
E=$tmp/set/example-design
sed '2s/,FAIL,/,PASS,/' "$E.csv" >"$tmp/v.csv"
check "csv_json.py catches a changed verdict" sh -c '! python3 tests/csv_json.py "$1" "$2" >/dev/null' - "$tmp/v.csv" "$E.json"
sed '3s/,33\.5,/,33.50001,/' "$E.csv" >"$tmp/x.csv"
check "... a changed number" sh -c '! cmp -s "$1" "$3" && ! python3 tests/csv_json.py "$1" "$2" >/dev/null' - "$tmp/x.csv" "$E.json" "$E.csv"
sed '$d' "$E.csv" >"$tmp/d.csv"
check "... a row dropped" sh -c '! python3 tests/csv_json.py "$1" "$2" >/dev/null' - "$tmp/d.csv" "$E.json"

# --- the columns ------------------------------------------------------------------
head -n 1 "$E.csv" | tr ',' '\n' >"$tmp/cols"
for c in track id side station_from_m station_to_m derived curve verdict flags worst_angle_deg speed_mps \
         worst_zenith_height_m exit_wall_height_m containment_margin_m worst_case_margin_m reach_margin_mps \
         computed_entry_converged_deg computed_entry_converged_m computed_entry_late_steer_s \
         computed_entry_heading_kick_deg computed_entry_kick_station_m computed_entry_aim_offset_m computed_entry_grip \
         profile_frame_tilt_deg profile_frame_levelled profile_unit_warning; do
  check "column $c" grep -qx "$c" "$tmp/cols"
done
rows=$(python3 -c 'import json,sys; print(sum(len(t["sections"]) for t in json.load(open(sys.argv[1]))["tracks"]))' "$E.json")
check "one line per judged item and the header ($rows + 1)" [ "$(wc -l <"$E.csv")" -eq $((rows + 1)) ]

# --- the computed entry under the sled: its convergence and errors box point --------
# rules/homologation.yaml's whole box (late steer 0-0.4 s, a heading kick of
# 0-2 deg and its station, aim offset 0-0.3 m, the track's grip) on
# tests/data/tracks/two-curves.yaml cut after its first curve (120 m, three
# locations: 2 s, against 12 s for the whole track): one audit, every format
ROOT=$(pwd)
awk '/radius: 50.0/ {next} /station: 1[3-9]0.0|station: 220.0/ {next} {print}' tests/data/tracks/two-curves.yaml |
  sed 's/\[220.0, 8.0\]/[120.0, 8.0]/; s/{station: 100.0, left/{station: 120.0, left/' >"$tmp/one-curve.yaml"
report_set "$tmp/sled" "$tmp/one-curve.yaml" --rules "$ROOT/rules/homologation.yaml"; rc=$?
S=$tmp/sled/out/one-curve
check "the sled audit of one curve: a verdict (rc $rc: $(head -2 "$tmp/sled/stderr"))" [ "$rc" -le 1 ]
check "sled: the CSV says what the JSON says (tests/csv_json.py)" python3 tests/csv_json.py "$S.csv" "$S.json"
# the columns are there and filled where they apply: a reached location with a
# kick has every box column, its kick's station inside the track; one not
# reached has none; the convergence on every row (the search's, judged)
check "sled: the box point's and the convergence's columns, filled where they apply" python3 -c '
import csv, json, sys
rows = list(csv.DictReader(open(sys.argv[1], newline="")))
box = ["computed_entry_" + k for k in ("late_steer_s", "heading_kick_deg", "kick_station_m", "aim_offset_m", "grip")]
for c in box + ["computed_entry_converged_deg", "computed_entry_converged_m"]:
    assert c in rows[0], c
kicked = [r for r in rows if r["computed_entry_reached"] == "true" and r["computed_entry_heading_kick_deg"] not in ("", "0")]
assert kicked, "no location judged on a kicked ride"
for r in kicked:
    assert all(r[c] != "" for c in box), r
    assert 0 <= float(r["computed_entry_late_steer_s"]) <= 0.4 and 0 < float(r["computed_entry_heading_kick_deg"]) <= 2, r
    assert 0 <= float(r["computed_entry_aim_offset_m"]) <= 0.3 and 0.3 <= float(r["computed_entry_grip"]) <= 0.5, r
    assert 0 <= float(r["computed_entry_kick_station_m"]) <= 120, r
missed = [r for r in rows if r["computed_entry_reached"] == "false"]
assert missed and all(r[c] == "" for r in missed for c in box), missed
for r in rows:
    assert 0 <= float(r["computed_entry_converged_deg"]) < 0.05 and 0 <= float(r["computed_entry_converged_m"]) < 0.01, r
' "$S.csv"
# the oracle sees these columns: a box point changed
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "computed_entry_late_steer_s") c = i }
  NR == 2 { OFS = ","; $c = $c + 0.01 } { print }' "$S.csv" >"$tmp/ls.csv"
check "csv_json.py catches a changed late steer" sh -c '! cmp -s "$1" "$3" && ! python3 tests/csv_json.py "$1" "$2" >/dev/null' - "$tmp/ls.csv" "$S.json" "$S.csv"

# --- -o, stdout and several tracks in one report -----------------------------------
"$BIN" audit tracks/example-design.yaml --format csv -o "$tmp/o.csv" 2>"$tmp/err"; rc=$?
check "-o FILE: exit 1, the example fails (rc $rc)" [ "$rc" -eq 1 ]
check "... the report set's bytes" cmp -s "$tmp/o.csv" "$E.csv"
"$BIN" audit tracks/example-design.yaml --format csv >"$tmp/s.csv" 2>/dev/null
check "stdout: the same bytes" cmp -s "$tmp/s.csv" "$E.csv"
"$BIN" audit tracks/*.yaml --format csv -o "$tmp/all.csv" 2>/dev/null
"$BIN" audit tracks/*.yaml --format json -o "$tmp/all.json" 2>/dev/null
check "every track in one CSV: what the JSON of the same tracks says" python3 tests/csv_json.py "$tmp/all.csv" "$tmp/all.json"

# --- RFC 4180: a comma, a double quote and a line break in the inputs' text ----------
sed -e 's/^name: .*/name: "Evil, \\"quoted\\"\\nname"/' -e 's/id: exit-inside/id: "exit,inside"/' $W >"$tmp/evil.yaml"
"$BIN" audit "$tmp/evil.yaml" --format csv -o "$tmp/evil.csv" 2>"$tmp/err"; rc=$?
check "a track named with a comma, quotes and a line break (rc $rc: $(head -2 "$tmp/err"))" [ "$rc" -le 1 ]
"$BIN" audit "$tmp/evil.yaml" --format json -o "$tmp/evil.json" 2>/dev/null
check "... quoted: the fields read back as the JSON's" python3 tests/csv_json.py "$tmp/evil.csv" "$tmp/evil.json"
check "... the quotes doubled inside double quotes" grep -qF '"Evil, ""quoted""' "$tmp/evil.csv"
check "... the id with its comma quoted" grep -qF ',"exit,inside",' "$tmp/evil.csv"

# --- bad input: nothing written ------------------------------------------------------
printf 'name: broken\nturns: [\n' >"$tmp/bad.yaml"
echo keep >"$tmp/kept.csv"
"$BIN" audit "$tmp/bad.yaml" --format csv -o "$tmp/kept.csv" >"$tmp/out" 2>"$tmp/err"; rc=$?
check "bad input: exit 2 (rc $rc)" [ "$rc" -eq 2 ]
check "... a located error" grep -q 'bad.yaml:[0-9]' "$tmp/err"
check "... -o's file untouched" [ "$(cat "$tmp/kept.csv")" = keep ]
"$BIN" audit "$tmp/bad.yaml" --format csv >"$tmp/out" 2>/dev/null
check "... nothing on stdout" [ ! -s "$tmp/out" ]
check "... no temporary left (FILE.tmp.XXXXXX)" sh -c '! ls "$1" | grep -q "\.tmp\."' - "$tmp"
finish cli_report_csv
