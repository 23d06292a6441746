#!/bin/sh
# The audit trail and reproducibility of the reports.
# Oracles: sha256sum(1) of each input file; date(1) for the ISO 8601 form of
# SOURCE_DATE_EPOCH; a second run for byte-identical output.
. tests/cli_lib.sh

epoch=1700000000
when=$(date -u -d "@$epoch" +%Y-%m-%dT%H:%M:%SZ)   # 2023-11-14T22:13:20Z
mkdir "$tmp/a" "$tmp/b" "$tmp/c"
SOURCE_DATE_EPOCH=$epoch "$BIN" audit --quiet --reports-dir "$tmp/a" >/dev/null 2>"$tmp/err"; rc=$?
[ "$rc" -le 1 ] && [ ! -s "$tmp/err" ] && ok || ko "audit into $tmp/a: rc=$rc $(cat "$tmp/err")"

# --- hashes and names of every input, in the HTML and the Markdown report ---
rules_sum=$(sha256sum rules/containment.yaml | cut -c1-64)
for t in tracks/*.yaml; do
  name=$(basename "$t" .yaml)
  sum=$(sha256sum "$t" | cut -c1-64)
  html="$tmp/a/$name.html"; md="$tmp/a/$name.md"
  grep -qF "<code>$t</code><br>SHA-256 <span class=\"hash\">$sum</span>" "$html" && ok \
    || ko "$html: track hash $sum of $t not in the audit trail"
  grep -qF "<code>rules/containment.yaml</code><br>SHA-256 <span class=\"hash\">$rules_sum</span>" "$html" && ok \
    || ko "$html: rules hash $rules_sum not in the audit trail"
  grep -qF "| track file | $t, SHA-256 \`$sum\` |" "$md" && ok || ko "$md: track hash $sum of $t not in the trail"
  grep -qF "| rules file | rules/containment.yaml, SHA-256 \`$rules_sum\` |" "$md" && ok || ko "$md: rules hash missing"
  # the profile CSVs the track reads (relative to it), each with its own hash
  n_prof=0
  for pf in $(sed -n 's/^ *profile_file: *\([^ #]*\).*/\1/p' "$t" | sort -u); do
    n_prof=$((n_prof + 1))
    psum=$(sha256sum "$(dirname "$t")/$pf" | cut -c1-64)
    grep -qF "<code>$(dirname "$t")/$pf</code><br>SHA-256 <span class=\"hash\">$psum</span>" "$html" && ok \
      || ko "$html: profile hash $psum of $pf not in the audit trail"
  done
  # exactly the hashes of this report's inputs, nothing stale
  n=$(grep -oE '[0-9a-f]{64}' "$html" | sort -u | wc -l)
  [ "$n" -eq $((2 + n_prof)) ] && ok || ko "$html: $n distinct SHA-256 values, expected $((2 + n_prof)) (rules, track, profiles)"
  grep -qF "<tr><th>date (UTC)</th><td>$when</td></tr>" "$html" && ok || ko "$html: date $when missing"
  grep -qF "| date (UTC) | $when |" "$md" && ok || ko "$md: date $when missing"
  for w in "trackaudit 0.1.0" "CVODE, Adams-Moulton, fixed-point" "accuracy target 1e-06 relative on h_z and s_lz" "rtol 5e-08, atol 5e-08, at most 200000 steps" \
           "NLopt LN_COBYLA" "x tolerance 1e-07 deg" "scan every 0.25 deg" "NLopt LN_BOBYQA polish around" \
           "DIRECT-L (Gablonsky and Kelley; each iteration's points as one batch) (300 evaluations), NLopt LN_BOBYQA polish (120 evaluations)"; do
    grep -qF "$w" "$html" && grep -qF "$w" "$md" && ok || ko "$name: trail lacks '$w'"
  done
done

# --- reproducible: same epoch, same bytes; another epoch changes only the date ---
SOURCE_DATE_EPOCH=$epoch "$BIN" audit --quiet --reports-dir "$tmp/b" >/dev/null 2>&1
diff -r "$tmp/a" "$tmp/b" >"$tmp/diff" 2>&1 && ok || ko "two runs with SOURCE_DATE_EPOCH=$epoch differ: $(head -5 "$tmp/diff")"
SOURCE_DATE_EPOCH=$((epoch + 86400)) "$BIN" audit --quiet --reports-dir "$tmp/c" >/dev/null 2>&1
changed=$(diff -r "$tmp/a" "$tmp/c" | grep -c '^[<>]')
files=$(diff -rq "$tmp/a" "$tmp/c" | grep -vcE '\.(html|md) differ$')
n_tracks=$(ls tracks/*.yaml | wc -l)
[ "$changed" -eq $((4 * n_tracks)) ] && [ "$files" -eq 0 ] && ok \
  || ko "another SOURCE_DATE_EPOCH changed $changed lines ($files non-html/md files), expected only the date lines"
grep -qF "$(date -u -d "@$((epoch + 86400))" +%Y-%m-%dT%H:%M:%SZ)" "$tmp/c/whistler-2010.html" && ok || ko "epoch+1 day not used"

# --- without SOURCE_DATE_EPOCH: the current time, in the same form ---
env -u SOURCE_DATE_EPOCH "$BIN" audit tracks/whistler-2010.yaml --format html -o "$tmp/now.html" >/dev/null 2>&1
grep -qE '<tr><th>date \(UTC\)</th><td>20[0-9]{2}-[01][0-9]-[0-3][0-9]T[0-2][0-9]:[0-5][0-9]:[0-5][0-9]Z</td></tr>' \
  "$tmp/now.html" && ok || ko "no ISO 8601 date without SOURCE_DATE_EPOCH"

# --- a malformed SOURCE_DATE_EPOCH is an error, not a silent 1970 ---
SOURCE_DATE_EPOCH=yesterday "$BIN" audit tracks/whistler-2010.yaml --format html >"$tmp/out" 2>"$tmp/err"; rc=$?
[ "$rc" -eq 2 ] && [ ! -s "$tmp/out" ] && grep -qF "SOURCE_DATE_EPOCH" "$tmp/err" && ok \
  || ko "SOURCE_DATE_EPOCH=yesterday: rc=$rc $(cat "$tmp/err")"

# --- progress: only on a terminal, and not with --quiet ---
"$BIN" audit tracks/example-design.yaml --format json >/dev/null 2>"$tmp/err"
[ ! -s "$tmp/err" ] && ok || ko "progress or noise on a non-terminal stderr: $(cat "$tmp/err")"
if need script bsdutils; then
  script -qec "$BIN audit tracks/example-design.yaml --format json >/dev/null" /dev/null >"$tmp/tty" 2>&1
  grep -q "audit: section 8/8" "$tmp/tty" && grep -q "audit: section 1/8" "$tmp/tty" && ok \
    || ko "no 'audit: section k/8' progress on a terminal: $(head -c 300 "$tmp/tty")"
  script -qec "$BIN audit tracks/example-design.yaml --format json --quiet >/dev/null" /dev/null >"$tmp/tty" 2>&1
  ! grep -q "audit:" "$tmp/tty" && ok || ko "--quiet still shows progress"
fi

finish cli_report_trail
