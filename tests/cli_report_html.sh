#!/bin/sh
# The HTML report of every bundled track renders in a real browser:
# headless Chromium loads each report (generated afresh from
# tracks/*.yaml through `trackaudit audit`), takes a full-page screenshot and
# logs the console.  A report fails on any console message, a non-zero exit, or
# a page that is empty: a small PNG, a short one, or too little ink
# (non-white pixels) in its first 1500 rows (tests/png_ink.py).  A hostile track's report is loaded too:
# its DOM must hold no <script> element, only the escaped text.
# Screenshots are kept in $BUILD/screenshots/ for a human to look at.
# One browser at a time, each page under its own timeout (HTML_PAGE_TIMEOUT,
# 300 s: a page takes about 5 s alone on 2 cores, 30 s at load 8), so that a
# loaded machine makes the suite slow, never failed.  Chromium (Debian package
# `chromium`) is installed by `make deps`; without it the suite is skipped
# (exit 77), and under CI (CI=true) that is a failure.
. tests/cli_lib.sh
BUILD=${BUILD:-build}
page_timeout=${HTML_PAGE_TIMEOUT:-300}
need chromium chromium && need python3 python3 || { finish cli_report_html; exit; }

shots="$BUILD/screenshots"
mkdir -p "$shots" "$tmp/reports"
SOURCE_DATE_EPOCH=1704067200 "$BIN" audit --quiet --reports-dir "$tmp/reports" >/dev/null 2>"$tmp/err"; rc=$?
[ "$rc" -le 1 ] && ok || ko "generating the reports: rc=$rc $(cat "$tmp/err")"

# chromium OUT-PREFIX URL HEIGHT [extra args]: stderr to PREFIX.log, exit code to PREFIX.rc
browse() {
  prefix=$1; url=$2; height=$3; shift 3
  profile=$(mktemp -d "$tmp/profile.XXXXXX")
  timeout "$page_timeout" chromium --headless --no-sandbox --disable-gpu --no-first-run --disable-background-networking \
    --disable-component-update --disable-sync --disable-quic --disable-extensions --hide-scrollbars \
    --user-data-dir="$profile" --enable-logging=stderr --v=0 --window-size=1280,"$height" "$@" "$url" \
    >"$prefix.out" 2>"$prefix.log"
  echo $? >"$prefix.rc"
}

# one page after the other: each browser with its own profile
for t in tracks/*.yaml; do
  name=$(basename "$t" .yaml)
  sections=$(grep -c '^      - id:' "$t")
  height=$((1500 + 1700 * sections)); [ "$height" -gt 16000 ] && height=16000
  browse "$tmp/$name" "file://$tmp/reports/$name.html" "$height" --screenshot="$tmp/$name.png"
done
cat >"$tmp/evil.yaml" <<'YAML'
name: "<script>console.error('escaped? no')</script>"
sources: ["<img src=x onerror=console.error(2)>"]
speeds: {design_max: 30.0, measured_max: 33.0}
turns:
  - name: "<script>console.error(3)</script>"
    sections:
      - {id: "<script>console.error(4)</script>", turn_radius: 38.0, fillet_radius: 0.125, slope: 0.0,
         in_bend: true, exit_wall_height: 1.0}
YAML
"$BIN" audit "$tmp/evil.yaml" --format html -o "$tmp/evil.html" >/dev/null 2>&1
browse "$tmp/evil" "file://$tmp/evil.html" 3000 --dump-dom

for t in tracks/*.yaml; do
  name=$(basename "$t" .yaml)
  p="$tmp/$name"
  rc=$(cat "$p.rc")
  [ "$rc" = 0 ] && ok || ko "$name: chromium exit $rc$([ "$rc" = 124 ] && echo " (timed out after $page_timeout s)"): $(tail -3 "$p.log")"
  if grep -q 'CONSOLE' "$p.log"; then ko "$name: console messages: $(grep 'CONSOLE' "$p.log" | head -3)"; else ok; fi
  size=$(wc -c <"$p.png" 2>/dev/null || echo 0)
  [ "$size" -gt 50000 ] && ok || ko "$name: screenshot only $size bytes (empty page?)"
  if [ "$size" -gt 0 ]; then
    cp "$p.png" "$shots/$name.png"
    set -- $(python3 tests/png_ink.py "$p.png" 1500 2>&1)
    # $3: share of non-white pixels in the first 1500 rows, $4: the last such row with any
    ink_ok=$(python3 -c "print(1 if float('$3') > 0.03 else 0)" 2>/dev/null)
    [ "$ink_ok" = 1 ] && [ "$4" -gt 1400 ] && ok || ko "$name: ink $3, last inked row $4 of 1500 (empty page?): $*"
  fi
done

p="$tmp/evil"
[ "$(cat "$p.rc")" = 0 ] && ok || ko "hostile: chromium exit $(cat "$p.rc")"
if grep -q 'CONSOLE' "$p.log"; then ko "hostile: a script ran: $(grep 'CONSOLE' "$p.log" | head -3)"; else ok; fi
if grep -qi '<script' "$p.out"; then ko "hostile: the DOM holds a <script> element"; else ok; fi
if grep -qi '<img' "$p.out"; then ko "hostile: the DOM holds an <img> element"; else ok; fi
grep -qF "&lt;script&gt;console.error(4)&lt;/script&gt;" "$p.out" && ok || ko "hostile: escaped section id not in the DOM"

finish cli_report_html
