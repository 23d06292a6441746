#!/bin/sh
# The audit command end to end:
#  - whistler-2010 FAILS under rules/containment.yaml, critical angle ~7.5 deg
#    at the measured maximum 42.78 m/s (oracle: the paper's Fig. 6c read at
#    h_w = 1 m) and PASSES the FIBT 2007 rules (compliant yet unsafe:
#    the paper's point); whistler-2010-after PASSES containment;
#  - every bad file in tests/data/bad/ gives its expected messages, exit 2 and
#    no output file;
#  - the main command in a fresh copy of the layout writes reports/;
#  - two runs give byte-identical JSON; an unwritable -o is exit 2.
. tests/cli_lib.sh


# check DESC CONDITION-COMMAND...

json_field() { # first numeric/string value of KEY in FILE
  sed -n "s/.*\"$1\": \"\{0,1\}\([^\",]*\)\"\{0,1\}.*/\1/p" "$2" | head -n 1
}
near() { awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= t) }'; }

# --- verdicts on the bundled tracks ---------------------------------------
"$BIN" audit tracks/whistler-2010.yaml --format json -o "$tmp/w.json"; rc=$?
check "whistler-2010 under containment exits 1" [ "$rc" -eq 1 ]
check "whistler-2010 verdict FAIL" [ "$(json_field verdict "$tmp/w.json")" = FAIL ]
crit=$(json_field critical_angle_deg "$tmp/w.json")
check "critical angle at 42.78 m/s ~7.5 deg (got $crit)" near "$crit" 7.5 0.15
check "REMOVE_INSIDE_FILLET flagged" grep -q '"REMOVE_INSIDE_FILLET"' "$tmp/w.json"
check "required wall above the 1 m wall" awk -v h="$(json_field required_wall_height_m "$tmp/w.json")" 'BEGIN{exit !(h > 1.0)}'

"$BIN" audit tracks/whistler-2010.yaml --rules rules/fibt-2007.yaml --format json -o "$tmp/f.json"; rc=$?
check "whistler-2010 under FIBT 2007 exits 0" [ "$rc" -eq 0 ]
check "whistler-2010 FIBT verdict PASS" [ "$(json_field verdict "$tmp/f.json")" = PASS ]

"$BIN" audit tracks/whistler-2010-after.yaml --format json -o "$tmp/a.json"; rc=$?
check "whistler-2010-after under containment exits 0" [ "$rc" -eq 0 ]
check "whistler-2010-after verdict PASS" [ "$(json_field verdict "$tmp/a.json")" = PASS ]

"$BIN" audit tracks/example-design.yaml --format json -o "$tmp/e.json"; rc=$?
check "example design has failures (exit 1)" [ "$rc" -eq 1 ]
check "example design has passes too" grep -q '"verdict": "PASS"' "$tmp/e.json"
check "example design has at least 8 sections" [ "$(grep -c '"verdict"' "$tmp/e.json")" -ge 8 ]

# --- reproducibility -------------------------------------------------------
"$BIN" audit tracks/example-design.yaml --format json -o "$tmp/e2.json"
check "two runs give identical JSON" cmp -s "$tmp/e.json" "$tmp/e2.json"
check "no nan or inf in JSON" sh -c "! grep -qiE 'nan|inf[^o]' '$tmp/e.json' '$tmp/w.json' '$tmp/a.json' '$tmp/f.json'"

# --- bad input corpus -------------------------------------------------------
n_bad=0
for f in tests/data/bad/*.yaml; do
  exp=${f%.yaml}.expect
  [ -f "$exp" ] || { ko "$f has no .expect file"; continue; }
  n_bad=$((n_bad + 1))
  rm -f "$tmp/out.json"
  case $(basename "$f") in
    rules-*) "$BIN" audit tracks/whistler-2010.yaml --rules "$f" --format json -o "$tmp/out.json" >"$tmp/stdout" 2>"$tmp/stderr"; rc=$? ;;
    *)       "$BIN" audit "$f" --format json -o "$tmp/out.json" >"$tmp/stdout" 2>"$tmp/stderr"; rc=$? ;;
  esac
  good=1
  [ "$rc" -eq 2 ] || { good=0; echo "  $f: exit $rc, expected 2"; }
  [ -e "$tmp/out.json" ] && { good=0; echo "  $f: left an output file"; }
  ls "$tmp" | grep -q 'out.json.tmp' && { good=0; echo "  $f: left a temporary file"; }
  [ -s "$tmp/stdout" ] && { good=0; echo "  $f: printed on stdout"; }
  while IFS= read -r line; do
    [ -n "$line" ] || continue
    grep -qF -- "$line" "$tmp/stderr" || { good=0; echo "  $f: missing message: $line"; echo "  got: $(cat "$tmp/stderr")"; }
  done <"$exp"
  if [ "$good" -eq 1 ]; then ok; else ko "bad file $f"; fi
done
check "at least 25 bad files (got $n_bad)" [ "$n_bad" -ge 25 ]

"$BIN" audit tracks/no-such-track.yaml >"$tmp/stdout" 2>"$tmp/stderr"; rc=$?
check "missing file exits 2" [ "$rc" -eq 2 ]
check "missing file message" grep -q "tracks/no-such-track.yaml" "$tmp/stderr"

# --- output errors ----------------------------------------------------------
"$BIN" audit tracks/whistler-2010.yaml -o /nonexistent-dir/report.json >"$tmp/stdout" 2>"$tmp/stderr"; rc=$?
check "unwritable -o exits 2" [ "$rc" -eq 2 ]
check "unwritable -o says why" grep -q -- "-o /nonexistent-dir/report.json: cannot write in its directory" "$tmp/stderr"

# --- the README's main command in a fresh layout ----------------------------
mkdir -p "$tmp/proj/reports"
cp -r tracks rules "$tmp/proj/"
(cd "$tmp/proj" && "$BIN" audit >"$tmp/main.out" 2>"$tmp/main.err"); rc=$?
check "main command exits 1 (bundled tracks include failures)" [ "$rc" -eq 1 ]
check "main command prints the summary" grep -q "^summary: " "$tmp/main.out"
for t in tracks/*.yaml; do
  b=$(basename "$t" .yaml)
  check "report $b.json written" [ -s "$tmp/proj/reports/$b.json" ]
  check "report $b.md written" [ -s "$tmp/proj/reports/$b.md" ]
done
check "no temporary files left in reports/" sh -c "! ls '$tmp/proj/reports' | grep -q '\.tmp\.'"

# --- validate ---------------------------------------------------------------
"$BIN" validate tracks/*.yaml rules/*.yaml >"$tmp/v.out" 2>"$tmp/v.err"; rc=$?
check "validate accepts the bundled files" [ "$rc" -eq 0 ]
"$BIN" validate tests/data/bad/track-*.yaml >"$tmp/v.out" 2>"$tmp/v.err"; rc=$?
check "validate rejects the bad tracks" [ "$rc" -eq 2 ]

finish cli_audit
