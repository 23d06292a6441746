#!/bin/sh
# What the HTML and Markdown reports show.
#  - the paper's case (tracks/whistler-2010.yaml at its own speed 39.81 m/s,
#    tests/data/paper-rules.yaml): the Fig. 6c plot shows h_z 1.04 m at 8 deg
#    as a labelled point (paper, Results: 1.04 m), the critical angle (the
#    JSON report's value) and the exit wall as labelled lines;
#  - text from a hostile track file is escaped everywhere (HTML, SVG, Markdown)
#    and figure file names stay filesystem-safe;
#  - the HTML is self-contained: no script, nothing fetched.
. tests/cli_lib.sh

# --- the paper's case ---
P="tracks/whistler-2010.yaml --rules tests/data/paper-rules.yaml"
"$BIN" audit $P --format md -o "$tmp/paper.md" >/dev/null 2>"$tmp/err"
"$BIN" audit $P --format html -o "$tmp/paper.html" >/dev/null 2>>"$tmp/err"
"$BIN" audit $P --format json >"$tmp/paper.json" 2>>"$tmp/err"
[ ! -s "$tmp/err" ] && ok || ko "paper case: $(cat "$tmp/err")"
crit=$(sed -n 's/.*"critical_angle_deg": \([0-9.]*\).*/\1/p' "$tmp/paper.json" | head -1)
crit=$(printf '%.2f' "$crit")
z="$tmp/paper-1-exit_inside-zenith.svg"
for f in zenith force vspeed path; do
  [ -s "$tmp/paper-1-exit_inside-$f.svg" ] && ok || ko "figure paper-1-exit_inside-$f.svg not written beside the md"
  has "$tmp/paper.md" "![$f](paper-1-exit_inside-$f.svg)"
done
has "$z" '<?xml version="1.0" encoding="UTF-8"?>'
has "$z" '>h_z 1.04 m at 8 deg</text>'                                # the annotated point, on the plot
has "$z" ">h_z 1.04 m at 8 deg (the paper&#39;s accident angle)</text>" # and in the legend
has "$z" ">critical angle $crit deg</text>"
has "$z" '>exit wall 1.00 m</text>'
has "$z" '>entry-angle envelope 0.50-12.00 deg (rules)</text>'
has "$z" '>entry angle (deg)</text>'
has "$z" '>zenith height h_z (m)</text>'
# 1-2-5 ticks: 0 2 4 ... 12 deg on x for a 0-12 deg sweep
for t in 0 2 4 6 8 10 12; do has "$z" "text-anchor=\"middle\">$t</text>"; done
# the same figure inline in the HTML
has "$tmp/paper.html" '>h_z 1.04 m at 8 deg</text>'
has "$tmp/paper.html" ">critical angle $crit deg</text>"
# Fig. 4 and 5: units on the axes
has "$tmp/paper-1-exit_inside-force.svg" '>normal force N (kN)</text>'
has "$tmp/paper-1-exit_inside-force.svg" '>time from first contact (ms)</text>'
has "$tmp/paper-1-exit_inside-vspeed.svg" '>vertical speed (m/s)</text>'
has "$tmp/paper-1-exit_inside-path.svg" '>along the track from the entry point, x (m)</text>'
# line styles differ by dash pattern, not colour alone
n=$(grep -o 'stroke-dasharray="[^"]*"' "$z" | sort -u | wc -l)
[ "$n" -ge 2 ] && ok || ko "$z: $n dash patterns"
# verdict as word and symbol
has "$tmp/paper.html" '</svg>FAIL</span>'
has "$tmp/paper.md" '✗ **FAIL**'
# the advice names the wall height the finding requires
need=$(sed -n 's/.*"required_wall_height_m": \([0-9.]*\).*/\1/p' "$tmp/paper.json" | head -1)
has "$tmp/paper.html" "Required exit wall: <strong>$(printf '%.2f' "$need") m</strong>"
has "$tmp/paper.md" "Required exit wall: **$(printf '%.2f' "$need") m**"

# --- the HTML is self-contained and scriptless ---
for h in "$tmp/paper.html"; do
  lacks "$h" "<script"; lacks "$h" "@import"; lacks "$h" " src="
  n=$(sed 's|xmlns="http://www.w3.org/2000/svg"||g' "$h" | grep -ciE 'https?://')
  [ "$n" -eq 0 ] && ok || ko "$h: $n lines with a URL other than the SVG namespace"
  lacks "$h" "<link"
  n=$(grep -o 'url([^#][^)]*)' "$h" | wc -l)
  [ "$n" -eq 0 ] && ok || ko "$h: $n external url() references"
done

# --- hostile text ---
cat >"$tmp/evil.yaml" <<'YAML'
name: "<script>alert(1)</script> & | `x` *y*"
state: "<b>bold</b> \"quoted\" 'single'"
sources:
  - "<img src=x onerror=alert(2)> | pipe `tick`"
speeds:
  design_max: 30.0
  measured_max: 33.0
turns:
  - name: "<script>t</script>"
    sections:
      - id: "<script>alert(3)</script>/../x y"
        turn_radius: 38.0
        fillet_radius: 0.125
        slope: 0.0
        in_bend: true
        exit_wall_height: 1.0
YAML
mkdir "$tmp/evil"
"$BIN" audit "$tmp/evil.yaml" --format html -o "$tmp/evil/evil.html" >/dev/null 2>"$tmp/err"; rc=$?
"$BIN" audit "$tmp/evil.yaml" --format md -o "$tmp/evil/evil.md" >/dev/null 2>>"$tmp/err"
[ "$rc" -eq 1 ] && [ ! -s "$tmp/err" ] && ok || ko "hostile track: rc=$rc $(cat "$tmp/err")"
has "$tmp/evil/evil.html" "&lt;script&gt;alert(1)&lt;/script&gt; &amp;"
has "$tmp/evil/evil.html" "&lt;script&gt;alert(3)&lt;/script&gt;"
has "$tmp/evil/evil.html" "&lt;img src=x onerror=alert(2)&gt;"
has "$tmp/evil/evil.html" "&lt;b&gt;bold&lt;/b&gt; &quot;quoted&quot; &#39;single&#39;"
lacks "$tmp/evil/evil.html" "<script"
lacks "$tmp/evil/evil.html" "<img"
lacks "$tmp/evil/evil.html" "<b>"
has "$tmp/evil/evil.md" "&lt;script&gt;alert(1)&lt;/script&gt; &amp; \\| \\\`x\\\` \\*y\\*"
has "$tmp/evil/evil.md" "&lt;img src=x onerror=alert(2)&gt; \\| pipe \\\`tick\\\`"
lacks "$tmp/evil/evil.md" "<script"
lacks "$tmp/evil/evil.md" "<img"
for s in "$tmp"/evil/*.svg; do
  has "$s" "&lt;script&gt;alert(3)&lt;/script&gt;/../x y: "
  lacks "$s" "<script"
done
# figure names: [A-Za-z0-9._-] only, none hidden, all in the report's directory
n=$(ls "$tmp/evil" | grep -c '\.svg$')
[ "$n" -eq 4 ] && ok || ko "hostile id: $n figure files, expected 4"
bad=$(ls -A "$tmp/evil" | grep -v '^[A-Za-z0-9_][A-Za-z0-9._-]*$')
[ -z "$bad" ] && ok || ko "unsafe figure file names: $bad"

finish cli_report_content
