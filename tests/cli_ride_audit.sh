#!/bin/sh
# The audit with computed entry angles (issue 16) on the command line:
#   - rules/homologation.yaml (entry_angles: computed) on the example design:
#     every section with a station has a computed_entry with the issue's keys;
#     a reached one is simulated at its contact's speed and angle; one not
#     reached passes with NOT_REACHED; the reports are byte-identical for
#     --jobs 1 and 2 (make check: on tests/data/tracks/two-curves.yaml; make
#     check-full: on the example too); the HTML and Markdown reports hold the
#     ride's figures (make check: one audit writes every format; make
#     check-full: also each format on its own, the same bytes);
#   - on that audit, the speed and load checks of issue 11 (the track's flags,
#     the predicted speed, speed and load in every format: from cli_speed.sh);
#   - under rules/containment.yaml (stated) every computed_entry is null;
#   - input errors, exit 2, nothing written: a track without cross-sections
#     (names the track and centreline.cross_sections), a section at a station
#     in a straight without side (file:line:col of the section, names the key).
. tests/cli_lib.sh
T=tracks/example-design.yaml
H=rules/homologation.yaml
py() { python3 -c "$@"; }

# --- computed entry angles on the example -------------------------------------
# One audit with --jobs 1 writes every format (report_set, tests/cli_lib.sh);
# make check-full also writes each format with -o and compares it to the set's
# (one date for all).
ROOT=$(pwd)
export SOURCE_DATE_EPOCH=1704067200
report_set "$tmp/set" $T --rules "$ROOT/$H" --jobs 1; rc=$?
check "homologation audit of the example exits 1 (it fails) (rc $rc: $(head -2 "$tmp/set/stderr"))" [ "$rc" -eq 1 ]
R=$tmp/set/out/example-design
cp "$R.json" "$tmp/h1.json"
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
  (cd "$tmp/set" && "$BIN" audit $T --rules "$ROOT/$H" --format json --jobs 2 -o "$tmp/h2.json")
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
  (cd "$tmp/set" && "$BIN" audit $T --rules "$ROOT/$H" --format text) > "$tmp/h-o.txt"
  check "--format text: the report set's text" cmp -s "$tmp/h-o.txt" "$R.txt"
  (cd "$tmp/set" && "$BIN" audit $T --rules "$ROOT/$H" --format html -o "$tmp/h-o.html")
  check "--format html -o: the report set's HTML" cmp -s "$tmp/h-o.html" "$R.html"
fi
has "$tmp/h.txt" "computed  critical  margin"
has "$tmp/h.txt" "side         stations"
has "$tmp/h.txt" "; track Example Design (illustrative): FAIL ("
has "$tmp/h.txt" "the ride over the track surface"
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
  # issue 11 (speed and load)
  for k in speed load; do
    check "md ($1): $k figure linked and written" \
      sh -c "grep -q '($1-1-centreline-$k.svg)' '$2/$1.md' && [ -s '$2/$1-1-centreline-$k.svg' ]"
  done
  check "md ($1): sections marked in the speed figure" grep -q "sections at their stations" "$2/$1-1-centreline-speed.svg"
}
md example-design "$tmp/set/out"
if full; then
  mkdir -p "$tmp/md"
  (cd "$tmp/set" && "$BIN" audit $T --rules "$ROOT/$H" --format md -o "$tmp/md/h.md")
  md h "$tmp/md"
  for k in plan speed; do
    check "md -o: the report set's $k figure" cmp -s "$tmp/md/h-1-centreline-$k.svg" "$R-1-centreline-$k.svg"
  done
fi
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
check "text: speed along the centreline" grep -q "speed along the centreline" "$tmp/h.txt"
check "text: track-level flags" grep -q "track-level checks: FAIL G_LOAD_EXCEEDED DESIGN_SPEED_BELOW_PREDICTED" "$tmp/h.txt"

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

# --- input errors: exit 2, nothing written ---------------------------------------
"$BIN" audit tracks/whistler-2010.yaml --rules $H --format json -o "$tmp/w.json" >"$tmp/out" 2>"$tmp/err"; rc=$?
check "no centreline under computed rules: exit 2" [ "$rc" -eq 2 ]
has "$tmp/err" "tracks/whistler-2010.yaml: error: /centreline: missing: rules 'trackaudit homologation (predicted speed)'"
has "$tmp/err" "centreline.cross_sections"
check "no centreline: nothing written" [ ! -e "$tmp/w.json" ]
check "no centreline: stdout empty" [ ! -s "$tmp/out" ]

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
has "$tmp/err" "error: --speed-scale 1.1: rules 'trackaudit homologation (predicted speed)'"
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
