#!/bin/sh
# The audit with computed entry angles (issue 16) on the command line:
#   - rules/homologation-point-mass.yaml (entry_angles: computed, the passive
#     point mass) on the example design as drawn for it
#     (tests/data/tracks/example-point-mass.yaml):
#     every section with a station has a computed_entry with the issue's keys;
#     a reached one is simulated at its contact's speed and angle; one not
#     reached passes with NOT_REACHED; the reports are byte-identical for
#     --jobs 1 and 2 (make check: on tests/data/tracks/two-curves.yaml; make
#     check-full: on the example too); the HTML and Markdown reports hold the
#     ride's figures (make check: one audit writes every format; make
#     check-full: also each format on its own, the same bytes);
#     the plan view numbers every curve, rings each location's judged contact
#     and marks every overtop and airborne point of the JSON (issue 24 item 9);
#     the table of curves has a row per curve of the track file (its radius),
#     the prediction's highest speed and load, the bank the nominal ride rides
#     there as the JSON's; a track whose walls are too low shows the nominal
#     ride's overtop and its curve not ridden after it;
#   - on that audit, the speed and load checks of issue 11 (the track's flags,
#     the predicted speed, speed and load in every format: from cli_speed.sh);
#   - under rules/containment.yaml (stated) every computed_entry is null; the
#     table of curves has no bank columns; a track without centreline none;
#   - input errors, exit 2, nothing written: a track without cross-sections
#     (names the track and centreline.cross_sections), a section at a station
#     in a straight without side (file:line:col of the section, names the key).
. tests/cli_lib.sh
T=tests/data/tracks/example-point-mass.yaml
H=rules/homologation-point-mass.yaml
py() { python3 -c "$@"; }

# --- computed entry angles on the example -------------------------------------
# One audit with --jobs 1 writes every format (report_set, tests/cli_lib.sh);
# make check-full also writes each format with -o and compares it to the set's
# (one date for all).
ROOT=$(pwd)
export SOURCE_DATE_EPOCH=1704067200
report_set "$tmp/set" $T --rules "$ROOT/$H" --jobs 1; rc=$?
check "homologation audit of the example exits 1 (it fails) (rc $rc: $(head -2 "$tmp/set/stderr"))" [ "$rc" -eq 1 ]
R=$tmp/set/out/example-point-mass
cp "$R.json" "$tmp/h1.json"
# the CSV of the same audit, with the computed entry's and the reach margin's
# columns, says what its JSON says (tests/csv_json.py; cli_report_csv the rest)
check "homologation: the CSV report says what the JSON says" python3 tests/csv_json.py "$R.csv" "$R.json"
# --jobs 1 and 2 give the same bytes: on tests/data/tracks/two-curves.yaml (4
# locations, each a computed entry reached: 2 s), and under make check-full on
# the example (18 sections, 11 s more)
W=tests/data/tracks/two-curves.yaml
"$BIN" audit $W --rules $H --format json --jobs 1 -o "$tmp/w1.json"
"$BIN" audit $W --rules $H --format json --jobs 2 -o "$tmp/w2.json"
check "two-curves: a computed entry reached on every location" py '
import json, sys
t = json.load(open(sys.argv[1]))["tracks"][0]
assert len(t["sections"]) == 4 and all(s["computed_entry"]["reached"] for s in t["sections"]), t["sections"]
' "$tmp/w1.json"
check "two-curves: --jobs 1 and 2 give the same report" cmp -s "$tmp/w1.json" "$tmp/w2.json"
if full; then
  (cd "$tmp/set" && "$BIN" audit "tracks/$(basename $T)" --rules "$ROOT/$H" --format json --jobs 2 -o "$tmp/h2.json")
  check "the example: --jobs 1 (the report set's) and 2 give the same report" cmp -s "$R.json" "$tmp/h2.json"
fi
check "computed_entry on every section with the issue's keys" py '
import json, sys
d = json.load(open(sys.argv[1]))
assert d["rules"]["entry_angles"] == "computed"
t = d["tracks"][0]
assert t["ride"] is not None and t["ride"]["nominal"]["end"]["kind"] in ("finish", "overtopped", "airborne", "stopped")
for s in t["sections"]:
    e = s["computed_entry"]
    assert e is not None, s["id"]
    for k in ("worst_angle_deg", "speed_mps", "station_m", "lateral_offset_m", "lateral_speed_mps", "rides", "reached"):
        assert k in e, (s["id"], k)
    assert e["rides"] > 0, s["id"]
    if e["reached"]:
        # simulated at the contact: its speed (factor 1) and its angle
        assert abs(s["speed_mps"] - e["speed_mps"]) < 1e-9, s["id"]
        if "SQUARE_CORNER" not in s["flags"]:
            assert abs(s["worst_angle_deg"] - max(e["worst_angle_deg"], 0.001)) < 1e-9, s["id"]
        assert "NOT_REACHED" not in s["flags"]
    else:
        assert "NOT_REACHED" in s["flags"] and e["worst_angle_deg"] is None, s["id"]
        assert "NOT_CONTAINED" not in s["flags"], s["id"]
        policy = [f for f in s["flags"] if f in ("REMOVE_INSIDE_FILLET", "FILLET_RADIUS_NONCOMPLIANT")]
        assert (s["verdict"] == "PASS") == (not policy), s["id"]
' "$tmp/h1.json"
check "no nan or inf in the computed report" sh -c "! grep -qiE 'nan|inf[^o]' '$tmp/h1.json'"
# issue 24: every fillet location of the surface is judged, named or not;
# every contact of the nominal ride lies on a judged location of its wall;
# the track's verdict is in the JSON (and fails when a location fails)
check "every fillet location judged, every nominal contact on one, the track's verdict" py '
import json, sys
d = json.load(open(sys.argv[1]))
t = d["tracks"][0]
secs = t["sections"]
for s in secs:
    for k in ("id", "side", "station_from_m", "station_to_m", "derived", "curve", "verdict", "worst_zenith_height_m",
              "computed_entry", "reach_margin_mps"):
        assert k in s, (s["id"], k)
    for k in ("worst_angle_deg", "speed_mps", "station_m", "lateral_offset_m", "lateral_speed_mps", "friction_coeff",
              "drag_area_m2", "rides", "reached", "converged_deg", "rides_left_track"):
        assert k in s["computed_entry"], (s["id"], k)
    assert s["station_from_m"] <= s["station_to_m"], s["id"]
    e = s["computed_entry"]
    if e["reached"]:
        assert s["station_from_m"] - 1e-6 <= e["station_m"] <= s["station_to_m"] + 1e-6, s["id"]
        assert e["converged_deg"] < 0.05, (s["id"], e["converged_deg"])
        # the audit search is steered by h_z + margin - h_w: its rise at the finest step under 1 cm
        assert e["converged_m"] is not None and 0 <= e["converged_m"] < 0.01, (s["id"], e["converged_m"])
derived = [s for s in secs if s["derived"]]
assert len(derived) >= 15, len(derived)
for c in t["ride"]["nominal"]["contacts"]:
    on = [s for s in derived if s["side"] == c["side"] and s["station_from_m"] - 1e-6 <= c["station_m"] <= s["station_to_m"] + 1e-6]
    assert len(on) == 1, c
    # the nominal ride is a ride of the box: the location judged no lower
    assert on[0]["computed_entry"]["reached"], c
# the right-wall fillet after curve 6 (the nominal ride meets it at 540.6 m,
# 17.4 deg): no section names it, and it fails
hit = [s for s in derived if s["side"] == "right" and s["station_from_m"] < 540.6 < s["station_to_m"]]
assert len(hit) == 1 and hit[0]["verdict"] == "FAIL" and "NOT_CONTAINED" in hit[0]["flags"], hit
assert t["verdict"] == "FAIL" and d["summary"]["verdict"] == "FAIL"
# a location no section names takes the default_tolerances of the track (0.02 m, 0.05 m, 0.5 m/s)
for s in derived:
    if s["id"].startswith(("curve", "straight")):
        tol = s["tolerances"]
        assert (tol["fillet_radius_m"], tol["exit_wall_height_m"], tol["speed_mps"]) == (0.02, 0.05, 0.5), (s["id"], tol)
        assert s["worst_case"]["computed"] or "NOT_REACHED" in s["flags"], s["id"]
' "$tmp/h1.json"

# the text, HTML and Markdown reports of the same audit (the set's; under make
# check-full also each written on its own with -o: the same bytes, the
# Markdown's figures named after its file)
cp "$R.txt" "$tmp/h.txt"; cp "$R.html" "$tmp/h.html"
if full; then
  (cd "$tmp/set" && "$BIN" audit "tracks/$(basename $T)" --rules "$ROOT/$H" --format text) > "$tmp/h-o.txt"
  check "--format text: the report set's text" cmp -s "$tmp/h-o.txt" "$R.txt"
  (cd "$tmp/set" && "$BIN" audit "tracks/$(basename $T)" --rules "$ROOT/$H" --format html -o "$tmp/h-o.html")
  check "--format html -o: the report set's HTML" cmp -s "$tmp/h-o.html" "$R.html"
fi
has "$tmp/h.txt" "computed  critical  margin"
has "$tmp/h.txt" "side         stations"
has "$tmp/h.txt" "; track Example Design (illustrative): FAIL ("
has "$tmp/h.txt" "The ride over the track surface:"
for k in plan walls entry; do has "$tmp/h.html" "id=\"c1-$k-title\""; done
has "$tmp/h.html" "computed entry angle (deg)"
# md NAME DIR: the Markdown report DIR/NAME.md and its figures DIR/NAME-*.svg
md() {
  for k in plan walls entry; do
    check "md ($1): $k figure linked and written" \
      sh -c "grep -q '($1-1-centreline-$k.svg)' '$2/$1.md' && [ -s '$2/$1-1-centreline-$k.svg' ]"
  done
  has "$2/$1.md" "| margin (deg) |"
  # issue 24: the plan view marks the fillet locations by verdict
  has "$2/$1-1-centreline-plan.svg" "fillet locations that FAIL, on their wall"
  has "$2/$1-1-centreline-plan.svg" "fillet locations that PASS, on their wall"
  # issue 26 item 6: the quasi-static line on the wall figure, for the point mass
  # too; the point mass has no runners, so no heading on the plan
  has "$2/$1-1-centreline-walls.svg" "quasi-static line at the ride&#39;s speed"
  lacks "$2/$1-1-centreline-plan.svg" "heading &gt; 1 deg off the track"
  # issue 11 (speed and load)
  for k in speed load; do
    check "md ($1): $k figure linked and written" \
      sh -c "grep -q '($1-1-centreline-$k.svg)' '$2/$1.md' && [ -s '$2/$1-1-centreline-$k.svg' ]"
  done
  check "md ($1): sections marked in the speed figure" grep -q "sections at their stations" "$2/$1-1-centreline-speed.svg"
}
md example-point-mass "$tmp/set/out"
if full; then
  mkdir -p "$tmp/md"
  (cd "$tmp/set" && "$BIN" audit "tracks/$(basename $T)" --rules "$ROOT/$H" --format md -o "$tmp/md/h.md")
  md h "$tmp/md"
  for k in plan speed; do
    check "md -o: the report set's $k figure" cmp -s "$tmp/md/h-1-centreline-$k.svg" "$R-1-centreline-$k.svg"
  done
fi
# issue 24 item 9: the plan numbers the curves (one label each, inside the plot
# area, apart), rings each reached location's judged contact, marks every
# BANK_OVERTOPPED and AIRBORNE event of the JSON; the same figure is inline in
# the HTML
plan_checks='
import json, re, sys
svg, js = open(sys.argv[1]).read(), json.load(open(sys.argv[2]))
t = js["tracks"][0]
nc = int(sys.argv[3])
bottom = float(re.search(r"<clipPath id=\"[^\"]*\"><rect x=\"76\" y=\"44\" width=\"540\" height=\"(\d+)\"", svg).group(1)) + 44
lab = re.findall(r"<text x=\"([-0-9.]+)\" y=\"([-0-9.]+)\" text-anchor=\"middle\" font-size=\"12\" font-weight=\"bold\"[^>]*>(\d+)</text>", svg)
plot = [(float(x), float(y), int(n)) for x, y, n in lab if float(y) < bottom]
assert sorted(n for _, _, n in plot) == list(range(1, nc + 1)), sorted(n for _, _, n in plot)
for x, y, n in plot:
    assert 76 < x < 616 and 44 < y < bottom, (n, x, y)
for i in range(len(plot)):
    for j in range(i):
        (x1, y1, a), (x2, y2, b) = plot[i], plot[j]
        assert abs(x1 - x2) > 14 or abs(y1 - y2) > 10, ("labels overlap", a, b)
assert "curve numbers (the centreline&#39;s order, as in the curves table)" in svg
def count(tail):
    return sum(1 for m in re.finditer(r"<path d=\"M[-0-9.]+,([-0-9.]+)" + re.escape(tail), svg) if float(m.group(1)) < bottom)
reached = sum(1 for s in t["sections"] if s["computed_entry"] and s["computed_entry"]["reached"])
ev = t["ride"]["events"]
over = sum(1 for e in ev if e["kind"] == "overtopped")
air = sum(1 for e in ev if e["kind"] == "airborne")
assert count("a7,7 0 1,0 14,0") == reached, (count("a7,7 0 1,0 14,0"), reached)
assert count("l6.5,10.5h-13z") == over, (count("l6.5,10.5h-13z"), over)
assert count("l6.5,-10.5h-13z") == air, (count("l6.5,-10.5h-13z"), air)
for k, n in (("the contact each location is judged on", reached), ("a ride goes over the wall here (BANK_OVERTOPPED)", over),
             ("a ride leaves the ice here (AIRBORNE", air)):
    assert (k in svg) == (n > 0), k
'
check "the example's plan: 16 curves numbered, every judged contact, overtop and airborne point" \
  py "$plan_checks" "$R-1-centreline-plan.svg" "$tmp/h1.json" 16
check "the example's plan has overtop and airborne points" py '
import json, sys
ev = json.load(open(sys.argv[1]))["tracks"][0]["ride"]["events"]
assert {e["kind"] for e in ev} == {"overtopped", "airborne"}, ev
' "$tmp/h1.json"
check "the plan inline in the HTML is the Markdown's figure" py '
import sys
h, s = open(sys.argv[1]).read(), open(sys.argv[2]).read()
svg = s[s.index("<svg"):]
assert svg.replace("c1-plan", "X") in h.replace("c1-plan", "X"), "differs"
' "$tmp/h.html" "$R-1-centreline-plan.svg"
# ... and the table of curves: a row per curve in the centreline's order, the
# track file's radius, the prediction's highest speed and load (the track's
# maximum load in its curve), and the bank the nominal ride rides in it: its
# highest point and wall as the JSON's bank
curves_checks='
import json, re, sys
kind, doc, js, yml, ride = sys.argv[1], open(sys.argv[2]).read(), json.load(open(sys.argv[3])), open(sys.argv[4]).read(), sys.argv[5] == "ride"
t = js["tracks"][0]
curves = [tuple(float(v) for v in m) for m in re.findall(r"\{start: ([0-9.]+), length: ([0-9.]+), radius: ([0-9.]+)", yml)]
dirs = re.findall(r"\{start: [0-9.]+, length: [0-9.]+, radius: [0-9.]+, direction: (left|right)", yml)
if kind == "md":
    part = doc[doc.index("### Curves"):]
    head = [c.strip() for c in part.split("\n")[4].strip("|").split("|")]
    lines = part.split("\n")[6:]
    lines = lines[:lines.index("")]
    rows = [[c.strip() for c in l.strip("|").split("|")] for l in lines]
else:
    part = doc[doc.index("<h3>Curves</h3>"):]
    part = part[:part.index("</table>")]
    head = re.findall(r"<th>([^<]*)</th>", part)
    rows = [re.findall(r"<td[^>]*>([^<]*)</td>", r) for r in re.findall(r"<tr>(<td.*?)</tr>", part)]
cols = ["curve", "direction", "stations (m)", "radius (m)", "highest predicted speed (m/s)", "highest load (g)"]
if ride:
    cols += ["bank", "highest point on the bank (m)", "at station (m)", "wall there (m)"]
assert head == cols, head
assert len(rows) == len(curves), (len(rows), len(curves))
sp = t["speed_prediction"]
banks = t["ride"]["nominal"]["banks"] if ride else []
end = t["ride"]["nominal"]["end"]["station_m"] if ride else 0
for i, (r, (start, length, radius), d) in enumerate(zip(rows, curves, dirs)):
    assert len(r) == len(cols), r
    assert r[0] == str(i + 1) and r[1] == d, r
    assert float(r[3]) == radius, (r, radius)
    a, b = re.split("-|&#8211;", r[2])
    assert (float(a), float(b)) == (start, start + length), r
    assert float(r[4]) <= round(sp["max_speed_mps"], 2), r
    if start <= sp["max_g_load_station_m"] <= start + length:
        assert r[5] == "%.2f" % sp["max_g_load"], (r, sp["max_g_load"])
    else:
        assert float(r[5]) <= round(sp["max_g_load"], 2), r
    if not ride:
        continue
    if r[6] in ("none", "not ridden"):
        assert (r[6] == "not ridden") == (start > end), r
        assert not [k for k in banks if k["from_m"] < start + length and k["to_m"] > start and k["from_m"] <= end], r
        continue
    over = [k for k in banks if k["side"] == r[6] and k["from_m"] < start + length and k["to_m"] > start
            and "%.2f" % k["max_height_m"] == r[7] and "%.2f" % k["wall_height_m"] == r[9]]
    assert len(over) >= 1, r
    assert float(r[7]) <= float(r[9]) + 0.005 or any(e["kind"] == "overtopped" for e in t["ride"]["events"]), r
print(len(rows), "rows")
'
check "md: the table of curves (16 rows, curve 1 of radius 40 m)" py "$curves_checks" md "$R.md" "$tmp/h1.json" $T ride
check "html: the table of curves" py "$curves_checks" html "$tmp/h.html" "$tmp/h1.json" $T ride
has "$R.md" "| 1 | left | 60.0-105.0 | 40.0 |"

# a track whose nominal ride goes over a bank (two-curves with its banks'
# walls 0.25 m high): its plan marks each overtop (the nominal ride's among
# them, at its end), and its curves table says the curve after it is not ridden
sed 's/height: 2.5}/height: 0.25}/g' tests/data/tracks/two-curves.yaml > "$tmp/low.yaml"
mkdir -p "$tmp/low"
"$BIN" audit "$tmp/low.yaml" --rules $H --format json -o "$tmp/low.json"; rc=$?
check "the low-walled track fails (exit 1)" [ "$rc" -eq 1 ]
"$BIN" audit "$tmp/low.yaml" --rules $H --format md -o "$tmp/low/low.md"
check "low walls: the nominal ride overtops" py '
import json, sys
t = json.load(open(sys.argv[1]))["tracks"][0]
assert t["ride"]["nominal"]["end"]["kind"] == "overtopped", t["ride"]["nominal"]["end"]
assert any(e["kind"] == "overtopped" and e["ride"] == "nominal" for e in t["ride"]["events"])
' "$tmp/low.json"
check "low walls: the plan numbers 2 curves and marks every overtop" py "$plan_checks" "$tmp/low/low-1-centreline-plan.svg" "$tmp/low.json" 2
has "$tmp/low/low-1-centreline-plan.svg" "a ride goes over the wall here (BANK_OVERTOPPED)"
check "low walls: the table of curves" py "$curves_checks" md "$tmp/low/low.md" "$tmp/low.json" "$tmp/low.yaml" ride
has "$tmp/low/low.md" "| 2 | right | 130.0-170.0 | 50.0 |"
has "$tmp/low/low.md" "| not ridden | | | |"
unset SOURCE_DATE_EPOCH

# --- speed and load (issue 11) under the homologation rules, on the same audit ---
# (moved from tests/cli_speed.sh, which would audit the example once more)
check "homologation: track flags, predicted speed" py '
import json, sys
d = json.load(open(sys.argv[1]))
t = d["tracks"][0]
assert t["flags"][:2] == ["G_LOAD_EXCEEDED", "DESIGN_SPEED_BELOW_PREDICTED"], t["flags"]
sp = t["speed_prediction"]
# the predicted maximum, but where the computed entry gives a contact: its speed
for s in t["sections"]:
    e = s["computed_entry"]
    want = e["speed_mps"] if e and e["reached"] else sp["max_speed_mps"]
    assert abs(s["speed_mps"] - want) < 1e-9, s["id"]
assert sp["limits"]["max_speed_mps"] == 37.5 and sp["limits"]["max_g_load"] == 4.5
assert sp["calibration"]["friction"] > 0
' "$tmp/h1.json"
# every report format of a track with a centreline shows speed and load
check "html: speed figure inline" grep -q 'id="c1-speed-title"' "$tmp/h.html"
check "html: load figure inline" grep -q 'id="c1-load-title"' "$tmp/h.html"
check "html: limit marked" grep -q "limit 37.5 m/s (rules)" "$tmp/h.html"
check "html: design speed marked" grep -q "design speed 31 m/s" "$tmp/h.html"
check "html: calibration shown" grep -q "calibration" "$tmp/h.html"
check "text: speed along the centreline" grep -q "Speed and load along the centreline:" "$tmp/h.txt"
check "text: track-level flags" sh -c 'grep -q "^    G_LOAD_EXCEEDED (the track fails): " "$1" && grep -q "^    DESIGN_SPEED_BELOW_PREDICTED (the track fails): " "$1"' sh "$tmp/h.txt"

# --- stated: null --------------------------------------------------------------
"$BIN" audit $T --format json -o "$tmp/s.json"
check "stated: every computed_entry is null, no ride" py '
import json, sys
d = json.load(open(sys.argv[1]))
assert d["rules"]["entry_angles"] == "stated"
t = d["tracks"][0]
assert t["ride"] is None
assert all(s["computed_entry"] is None for s in t["sections"])
' "$tmp/s.json"
# the table of curves without a ride: the speed and load only, and what shows the banks
"$BIN" audit $T --format md -o "$tmp/s.md"
check "stated: the table of curves, without the banks" py "$curves_checks" md "$tmp/s.md" "$tmp/s.json" $T stated
has "$tmp/s.md" "the height the nominal ride reaches on each bank is in the report under rules with \`entry_angles: computed\`"
"$BIN" audit tracks/whistler-2010.yaml --format md -o "$tmp/w.md"
lacks "$tmp/w.md" "### Curves"

# --- input errors: exit 2, nothing written ---------------------------------------
"$BIN" audit tracks/whistler-2010.yaml --rules $H --format json -o "$tmp/w.json" >"$tmp/out" 2>"$tmp/err"; rc=$?
check "no centreline under computed rules: exit 2" [ "$rc" -eq 2 ]
has "$tmp/err" "tracks/whistler-2010.yaml: error: /centreline: missing: rules 'trackaudit homologation, passive point mass (predicted speed)'"
has "$tmp/err" "centreline.cross_sections"
check "no centreline: nothing written" [ ! -e "$tmp/w.json" ]
check "no centreline: stdout empty" [ ! -s "$tmp/out" ]

# rules that ride the sled: each location's envelope searches the driver's errors
# (a late steer box alone here: the sled's rides cost several point-mass ones)
sed 's/^  model: point_mass.*/  model: sled\n  errors: {late_steer_s: [0.0, 0.4]}/' "$ROOT/$H" > "$tmp/sled-rules.yaml"
# (one audit, every format: the JSON for the box points, the figures for issue 26 item 6)
report_set "$tmp/sledset" tests/data/tracks/two-curves.yaml --rules "$tmp/sled-rules.yaml"; rc=$?
cp "$tmp/sledset/out/two-curves.json" "$tmp/sled.json"
check "ride.model: sled under audit: a verdict (exit 0 or 1)" [ "$rc" -le 1 ]
# issue 26 item 6: the wall figure draws the quasi-static line beside the line
# ridden; the plan the runners' heading where it is off the track by over 1 deg
# (their values: tests/test_figures.c)
S="$tmp/sledset/out/two-curves-1-centreline"
has "$S-walls.svg" "quasi-static line at the ride&#39;s speed, on the curve&#39;s outer wall"
has "$S-plan.svg" "runners&#39; heading &gt; 1 deg off the track"
check "sled plan: the heading ticks drawn (a path of strokes in their colour)" \
  grep -q '^<path d="M[0-9.]*,[0-9.]*L[0-9.]*,[0-9.]* M.*" stroke="#CC79A7" stroke-width="2.0"/>$' "$S-plan.svg"
check "ride.model: sled: the sled's box point per location" py '
import json, sys
d = json.load(open(sys.argv[1]))
secs = d["tracks"][0]["sections"]
assert secs, "no locations"
reached = 0
for s in secs:
    e = s["computed_entry"]
    assert e["model"] == "sled", (s["id"], e.get("model"))
    if e["reached"]:
        reached += 1
        assert 0.0 <= e["late_steer_s"] <= 0.4, (s["id"], e["late_steer_s"])
        assert e["heading_kick_deg"] == 0 and e["aim_offset_m"] == 0, s["id"]
        assert e["grip"] == 0.3, (s["id"], e["grip"])   # the track gives no grip: section 11 default
assert reached >= 1, "no location reached"
' "$tmp/sled.json"
# the same audit's CSV: the box point's and the convergence's columns as the JSON's
check "ride.model: sled: the CSV says what the JSON says (tests/csv_json.py)" \
  python3 tests/csv_json.py "$tmp/sledset/out/two-curves.csv" "$tmp/sled.json"

# the example without its cross-sections (the whole block cut out)
awk '/^  cross_sections:/ {skip = 1; next} skip && /^    - / {next} {skip = 0; print}' $T | \
  grep -v 'floor_width' > "$tmp/noxs.yaml"
"$BIN" audit "$tmp/noxs.yaml" --rules $H --format json -o "$tmp/n.json" >"$tmp/out" 2>"$tmp/err"; rc=$?
check "no cross-sections under computed rules: exit 2" [ "$rc" -eq 2 ]
has "$tmp/err" "$tmp/noxs.yaml: error: /centreline/cross_sections: missing:"
check "no cross-sections: nothing written" [ ! -e "$tmp/n.json" ]

# a section in a straight without side
{ cat $T; printf '  - name: "flat"\n    sections:\n'
  printf '      - {id: flat, station: 560.0, turn_radius: 80, fillet_radius: 0.1, in_bend: false, exit_wall_height: 1.5}\n'
} > "$tmp/noside.yaml"
line=$(grep -n '^      - {id: flat' "$tmp/noside.yaml" | cut -d: -f1)
"$BIN" audit "$tmp/noside.yaml" --rules $H --format json -o "$tmp/ns.json" >"$tmp/out" 2>"$tmp/err"; rc=$?
check "a straight's section without side: exit 2" [ "$rc" -eq 2 ]
has "$tmp/err" "$tmp/noside.yaml:$line:9: error: section 'flat' at station 560 m is in a straight"
has "$tmp/err" "side: left | right"
check "without side: nothing written" [ ! -e "$tmp/ns.json" ]
"$BIN" audit "$tmp/noside.yaml" --format json -o "$tmp/ns.json"; rc=$?
# under the stated rules (33.5 m/s, up to 12 deg) the flat section's runner reaches
# the top of its fillet, where h_z = s^2 (1 - R^2 cos^2 g / (R - r)^2) / (2 g) =
# 2.3355 m (doc/physics.md 7) over its 1.5 m wall: FAIL, so the audit exits 1
check "the same track under stated rules: exit 1, a section fails (rc $rc)" [ "$rc" -eq 1 ]
check "... flat: FAIL at h_z = the top-of-fillet formula's, to 1e-5 m" py '
import json, math, sys
d = json.load(open(sys.argv[1]))
s = [x for x in d["tracks"][0]["sections"] if x["id"] == "flat"][0]
v, R, r, g = 33.5, 80.0, 0.1, 9.81
c = R * math.cos(math.radians(12.0)) / (R - r)
h = v * v * (1 - c * c) / (2 * g)
assert s["verdict"] == "FAIL" and s["worst_event"] == "top_of_fillet", s["verdict"]
assert abs(s["worst_zenith_height_m"] - h) <= 1e-5, (s["worst_zenith_height_m"], h)
' "$tmp/ns.json"

# issue 24: a declared section that contradicts the surface is a located
# error naming both values (any rules); one on a bank; two naming one location
sed 's/^        fillet_radius: 0.10      # m; the cross-sections. 10 cm inside fillet/        fillet_radius: 0.0/' $T > "$tmp/contra.yaml"
line=$(grep -n 'id: t1-exit-inside' "$tmp/contra.yaml" | cut -d: -f1)
for rules in $H rules/containment.yaml; do
  rm -f "$tmp/c.json"
  "$BIN" audit "$tmp/contra.yaml" --rules $rules --format json -o "$tmp/c.json" >"$tmp/out" 2>"$tmp/err"; rc=$?
  check "a section's fillet_radius 0 on a 10 cm fillet ($rules): exit 2" [ "$rc" -eq 2 ]
  has "$tmp/err" "$tmp/contra.yaml:$line:9: error: section 't1-exit-inside': fillet_radius 0 m, but the surface's right wall at station 160 m has a corner radius of 0.1 m"
  check "a contradicting section: nothing written" [ ! -e "$tmp/c.json" ]
done
sed 's/^        station: 1345.0 /        station: 1310.0 /; s/^        side: right                 # the right wall after the last curve/        side: left/' $T > "$tmp/bank.yaml"
"$BIN" audit "$tmp/bank.yaml" --rules $H --format json -o "$tmp/c.json" >"$tmp/out" 2>"$tmp/err"; rc=$?
check "a section on a bank: exit 2" [ "$rc" -eq 2 ]
has "$tmp/err" "error: section 'outrun-right': the surface has a bank on the left wall at station 1310 m"
sed 's/^        station: 280.0 /        station: 100.0 /' $T > "$tmp/two.yaml"
"$BIN" audit "$tmp/two.yaml" --rules $H --format json -o "$tmp/c.json" >"$tmp/out" 2>"$tmp/err"; rc=$?
check "two sections naming one location: exit 2" [ "$rc" -eq 2 ]
has "$tmp/err" "one section per location"
# a section in a curve with in_bend: false and no side: asked for its wall
{ cat $T; printf '  - name: "nb"\n    sections:\n'
  printf '      - {id: nb, station: 625.0, turn_radius: 1000, fillet_radius: 0.1, slope: -0.04, in_bend: false, exit_wall_height: 1.5}\n'
} > "$tmp/nb.yaml"
"$BIN" audit "$tmp/nb.yaml" --rules $H --format json -o "$tmp/c.json" >"$tmp/out" 2>"$tmp/err"; rc=$?
check "in a curve, in_bend: false, no side: exit 2" [ "$rc" -eq 2 ]
has "$tmp/err" "section 'nb' at station 625 m is in a curve but says in_bend: false"

# --speed-scale under computed entries: refused with the reason (the contacts are the
# rides' at the speed model's speeds)
"$BIN" audit $T --rules $H --speed-scale 1.1 --format json -o "$tmp/c.json" >"$tmp/out" 2>"$tmp/err"; rc=$?
check "--speed-scale under computed entries: exit 2" [ "$rc" -eq 2 ]
has "$tmp/err" "error: --speed-scale 1.1: rules 'trackaudit homologation, passive point mass (predicted speed)'"
check "--speed-scale refused: nothing written" [ ! -e "$tmp/c.json" ]

# --- the ride block's limits -----------------------------------------------------
# the rules bound the perturbations without knowing the track (offset <= 1 m,
# steering <= 5 m/s, windows > 0 and bounded, finite); each bad value is a
# located error naming its key
ride_rule() { sed "s/^  $1: [0-9.]*/  $1: $2/" $H > "$tmp/rr.yaml"; }
for bad in "lateral_offset_m 1.5" "lateral_offset_m 10" "lateral_offset_m -0.1" "steering_speed_mps 5.5" \
           "steering_speed_mps 100" "window_m 0" "window_m 501" "window_m .inf"; do
  set -- $bad
  ride_rule "$1" "$2"; rm -f "$tmp/rr.json"
  line=$(grep -n "^  $1:" "$tmp/rr.yaml" | cut -d: -f1)
  "$BIN" audit $T --rules "$tmp/rr.yaml" --format json -o "$tmp/rr.json" >"$tmp/out" 2>"$tmp/err"; rc=$?
  check "ride.$1: $2 refused: exit 2" [ "$rc" -eq 2 ]
  check "ride.$1: $2: located error" grep -q "^$tmp/rr.yaml:$line:[0-9]*: error: /ride/$1: " "$tmp/err"
  check "ride.$1: $2: nothing written" [ ! -e "$tmp/rr.json" ]
done
# 1 m is within the rules' limit but beyond the example's floor (1.4 m wide):
# an input error naming the track and the rules key, nothing written
ride_rule lateral_offset_m 0.8; rm -f "$tmp/rr.json"
"$BIN" audit $T --rules "$tmp/rr.yaml" --format json -o "$tmp/rr.json" >"$tmp/out" 2>"$tmp/err"; rc=$?
check "an offset beyond the track's floor: exit 2" [ "$rc" -eq 2 ]
has "$tmp/err" "$T: error: /centreline/floor_width: track 'Example Design (illustrative)'"
has "$tmp/err" "ride.lateral_offset_m 0.8 m starts rides beyond the floor (floor_width 1.4 m: at most 0.7 m"
check "an offset beyond the floor: nothing written" [ ! -e "$tmp/rr.json" ]
check "an offset beyond the floor: stdout empty" [ ! -s "$tmp/out" ]
"$BIN" validate $T "$tmp/rr.yaml" >"$tmp/out" 2>&1; rc=$?
check "validate alone accepts 0.8 m (the rules do not know the track)" [ "$rc" -eq 0 ]

finish cli_ride_audit
