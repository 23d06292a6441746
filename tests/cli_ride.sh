#!/bin/sh
# `trackaudit ride` end to end (issue 16):
#  - --format json has exactly the issue's keys (end, contacts, banks, stations,
#    parameters) and theirs; a sample every --sample-interval from the start and
#    at the end; end.kind one of the issue's; the parameters default to the
#    speed model's fastest end; a contact's section is null or the id of a
#    section on that wall within 10 m;
#  - csv has one row per sample; text has the curves, banks and contacts tables;
#  - --from starts at the section 9 model's speed there; --friction overrides;
#  - bad input: exit 2, a located file:line:col message or the option named,
#    and nothing on stdout.
. tests/cli_lib.sh
py() { python3 -c "$1" "$2"; }

T=tests/data/tracks/example-point-mass.yaml   # the point mass's ride needs the banks drawn for it
"$BIN" ride $T --format json --sample-interval 7 > "$tmp/r.json"; rc=$?
check "ride json exits 0" [ "$rc" -eq 0 ]
check "ride json keys" py '
import json, sys
d = json.load(open(sys.argv[1]))
assert set(d) == {"end", "contacts", "banks", "stations", "parameters"}, set(d)
assert set(d["end"]) == {"kind", "station_m"}
assert d["end"]["kind"] in ("finish", "contact", "overtopped", "airborne", "stopped")
assert all(set(c) == {"station_m", "side", "speed_mps", "entry_angle_deg", "section"} for c in d["contacts"])
assert all(set(b) == {"from_m", "to_m", "side", "max_height_m", "wall_height_m"} for b in d["banks"])
assert all(set(s) == {"station_m", "time_s", "lateral_m", "height_m", "speed_mps", "g_load"} for s in d["stations"])
xs = [s["station_m"] for s in d["stations"]]
assert xs[0] == 0 and all(abs(x - 7 * i) < 1e-9 for i, x in enumerate(xs[:-1])), xs[:3]
assert abs(xs[-1] - d["end"]["station_m"]) < 1e-9
p = d["parameters"]
assert p["friction"] == 0.0033 and p["drag_area_m2"] == 0.06 and p["from_m"] == 0 and p["speed_mps"] == 4
cs = [c["station_m"] for c in d["contacts"]]
assert cs == sorted(cs) and len(cs) > 0
assert all(c["side"] in ("left", "right") and 0 < c["entry_angle_deg"] < 90 for c in d["contacts"])
for b in d["banks"]:
    assert b["from_m"] < b["to_m"] and 0 <= b["max_height_m"] <= b["wall_height_m"]
' "$tmp/r.json"
check "contact sections: null or a section on that wall within 10 m" py '
import json, sys, re
d = json.load(open(sys.argv[1]))
y = open("tests/data/tracks/example-point-mass.yaml").read()
st = dict(re.findall(r"id: (\S+)\n\s+station: ([\d.]+)", y))
for c in d["contacts"]:
    if c["section"] is not None:
        assert abs(float(st[c["section"]]) - c["station_m"]) <= 10, c
' "$tmp/r.json"

"$BIN" ride $T --format csv > "$tmp/r.csv"; rc=$?
check "ride csv exits 0" [ "$rc" -eq 0 ]
check "ride csv header" [ "$(head -n 1 "$tmp/r.csv")" = "station_m,time_s,lateral_m,height_m,speed_mps,g_load" ]
check "ride csv: one row per 5 m sample" [ "$(wc -l < "$tmp/r.csv")" -eq 272 ]
"$BIN" ride $T > "$tmp/r.txt"; rc=$?
check "ride text exits 0" [ "$rc" -eq 0 ]
has "$tmp/r.txt" "the line through each curve"
has "$tmp/r.txt" "the highest point reached against the wall"
has "$tmp/r.txt" "contacts with a fillet"
has "$tmp/r.txt" "end: reached the finish"

"$BIN" ride $T --from 500 --friction 0.005 --format json > "$tmp/f.json"; rc=$?
"$BIN" speed $T --friction 0.005 --format json > "$tmp/s.json"
check "ride --from exits 0" [ "$rc" -eq 0 ]
check "--from starts at the speed model's speed there" py '
import json, sys
d = json.load(open(sys.argv[1])); s = json.load(open(sys.argv[1].replace("f.json", "s.json")))
v = [x["speed_mps"] for x in s["stations"] if x["station_m"] == 500][0]
p = d["parameters"]
assert p["from_m"] == 500 and p["friction"] == 0.005 and abs(p["speed_mps"] - v) < 1e-6 * v, (p, v)
assert d["stations"][0]["station_m"] == 500
' "$tmp/f.json"
"$BIN" ride $T --lateral-speed 0.5 --lateral-offset 0.2 --format json > "$tmp/l.json"; rc=$?
check "--lateral-speed: an earlier first contact, on the left" py '
import json, sys
d = json.load(open(sys.argv[1])); n = json.load(open(sys.argv[1].replace("l.json", "r.json")))
assert d["contacts"][0]["side"] == "left" and d["contacts"][0]["station_m"] < n["contacts"][0]["station_m"]
assert d["parameters"]["lateral_offset_m"] == 0.2 and d["parameters"]["lateral_speed_mps"] == 0.5
' "$tmp/l.json"
"$BIN" ride --help > "$tmp/help"; rc=$?
check "ride --help exits 0" [ "$rc" -eq 0 ]
has "$tmp/help" "--lateral-offset"

# --- bad input: exit 2, located, nothing written ----------------------------
for f in track-surface track-surface-half track-surface-folded track-surface-floor; do
  "$BIN" ride tests/data/bad/$f.yaml > "$tmp/out" 2> "$tmp/err"; rc=$?
  check "$f: exit 2" [ "$rc" -eq 2 ]
  check "$f: stdout empty" [ ! -s "$tmp/out" ]
done
"$BIN" ride tests/data/bad/track-surface.yaml > /dev/null 2> "$tmp/err"
"$BIN" ride tests/data/bad/track-surface-floor.yaml > /dev/null 2> "$tmp/err2"
has "$tmp/err2" "track-surface-floor.yaml:7:16: error: /centreline/floor_width: must be within [0.2, 10] m (got 1e-300)"
has "$tmp/err" "track-surface.yaml:8:17: error: /centreline/cross_sections/1/station: cross-section stations must increase"
has "$tmp/err" "track-surface.yaml:10:88: error: /centreline/cross_sections/3/right/corner_radius: must be within [0, 10] m (got 12.0)"
has "$tmp/err" "track-surface.yaml:11:58: error: /centreline/cross_sections/4/left/height: a wall must be at least as high as its fillet's radius"
"$BIN" ride tests/data/speed/stops.yaml > "$tmp/out" 2> "$tmp/err"; rc=$?
check "no cross-sections: exit 2" [ "$rc" -eq 2 ]
check "no cross-sections: stdout empty" [ ! -s "$tmp/out" ]
has "$tmp/err" "track 'stops in the outrun' has no centreline.cross_sections"
"$BIN" ride tracks/whistler-2010.yaml > "$tmp/out" 2> "$tmp/err"; rc=$?
check "no centreline: exit 2" [ "$rc" -eq 2 ]
has "$tmp/err" "has no centreline"
for args in "--from 2000" "--from -5" "--lateral-offset 0.8" "--lateral-speed 4.5" "--sample-interval 0" \
            "--friction 0.5" "--format yaml" "--lateral-speed nan"; do
  "$BIN" ride $T $args > "$tmp/out" 2> "$tmp/err"; rc=$?
  check "ride $args: exit 2" [ "$rc" -eq 2 ]
  check "ride $args: stdout empty" [ ! -s "$tmp/out" ]
  check "ride $args: names the option" grep -q -- "${args%% *}" "$tmp/err"
done

# --- what a careless user or an attacker can give ---------------------------
# escape sequences in the track's name and a section's id reach the text table
# escaped (ta_text.h), never raw to the terminal
cat > "$tmp/esc.yaml" <<'EOF'
name: "evil\e]0;pwned\aname\e[2J"
centreline:
  start_speed: 10.0
  grade: [[0.0, 5.0], [100.0, 5.0]]
  curves: [{start: 0.0, length: 50.0, radius: 100.0, direction: left}]
  floor_width: 1.4
  cross_sections:
    - {station: 0.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
speed_model: {mass: 110, friction: 0.005, drag_area: 0.1}
turns:
  - name: "1"
    sections:
      - {id: "x\e[31my", station: 3.0, turn_radius: 100.0, fillet_radius: 0.1, in_bend: true, exit_wall_height: 1.2}
EOF
"$BIN" ride "$tmp/esc.yaml" --lateral-speed 2 > "$tmp/esc.txt" 2> "$tmp/err"; rc=$?
check "escapes: exit 0" [ "$rc" -eq 0 ]
check "escapes: no ESC or BEL byte in the text" py '
import sys
b = open(sys.argv[1], "rb").read()
assert b"\x1b" not in b and b"\x07" not in b, b[:200]
' "$tmp/esc.txt"
has "$tmp/esc.txt" 'track: evil\e]0;pwned\x07name\e[2J'
has "$tmp/esc.txt" 'x\e[31my'

# JSON stays JSON (no NaN, no Infinity) on the edges of every option
strict='
import json, sys
def bad(c): raise ValueError("not JSON: " + c)
d = json.load(open(sys.argv[1]), parse_constant=bad)
assert d["end"]["kind"] in ("finish", "contact", "overtopped", "airborne", "stopped"), d["end"]
# issue 24: an overtopped end says which wall and by how much
assert (d["end"]["kind"] == "overtopped") == ("side" in d["end"] and "overtop_by_m" in d["end"]), d["end"]
assert d["end"].get("side", "left") in ("left", "right") and d["end"].get("overtop_by_m", 0) >= 0, d["end"]
assert len(d["stations"]) >= 2 and d["stations"][-1]["station_m"] == d["end"]["station_m"]
# only the banks the ride reached (one that ends early did not ride those after)
assert all(b["from_m"] < d["end"]["station_m"] or b["from_m"] <= d["parameters"]["from_m"] for b in d["banks"])
'
i=0
for args in "--lateral-speed 3.999" "--lateral-speed -3.999" "--friction 0.1 --drag-area 2" \
            "--friction 0 --drag-area 0" "--lateral-offset 0.7" "--lateral-offset -0.7 --lateral-speed -3" \
            "--from 1349.999" "--from 1000 --lateral-speed -5" "--sample-interval 10000" "--sample-interval 0.01" \
            "--from 500 --lateral-speed 30"; do
  i=$((i + 1))
  "$BIN" ride $T $args --format json > "$tmp/e$i.json" 2> "$tmp/err"; rc=$?
  check "ride $args: exit 0" [ "$rc" -eq 0 ]
  check "ride $args: strict JSON" py "$strict" "$tmp/e$i.json"
done
check "high friction and drag: the sled stops, at speed 0" py '
import json, sys
d = json.load(open(sys.argv[1]))
assert d["end"]["kind"] == "stopped" and d["stations"][-1]["speed_mps"] == 0, d["end"]
' "$tmp/e3.json"

"$BIN" ride $T --lateral-offset -0 --lateral-speed -0 --friction -0 --format csv > "$tmp/z.csv"
"$BIN" ride $T --lateral-offset -0 --lateral-speed -0 --friction -0 > "$tmp/z.txt"
check "-0 given: no -0 in the csv" py '
import sys
assert all("-0," not in l and not l.endswith("-0") for l in open(sys.argv[1]).read().split("\n")), "-0"
' "$tmp/z.csv"
has "$tmp/z.txt" "lateral offset +0.00 m, lateral speed +0.00 m/s"
has "$tmp/z.txt" "friction 0, drag area"
"$BIN" ride $T --lateral-offset 0.7000001 > /dev/null 2> "$tmp/err"
has "$tmp/err" "(got 0.7000001)"

# a ride to the finish rides every curve, sampled or not
"$BIN" ride $T --sample-interval 100 > "$tmp/s100.txt"
lacks "$tmp/s100.txt" "(not ridden)"
has "$tmp/s100.txt" "2   110.0   170.0  right      28.0   (no sample inside"
"$BIN" ride $T --from 500 --lateral-speed 30 > "$tmp/early.txt"
has "$tmp/early.txt" "7   590.0   665.0  left       23.0   (not ridden)"

# a curve too tight for its cross-section: located, exit 2, nothing written
"$BIN" ride tests/data/bad/track-surface-folded.yaml > "$tmp/out" 2> "$tmp/err"; rc=$?
check "folded surface: exit 2" [ "$rc" -eq 2 ]
check "folded surface: stdout empty" [ ! -s "$tmp/out" ]
has "$tmp/err" "track-surface-folded.yaml:10:43: error: /centreline/curves/0/radius: too tight for the cross-sections"

# write errors: a full disk and a closed pipe are reported, never silent
for f in text json csv; do
  "$BIN" ride $T --format $f > /dev/full 2> "$tmp/err"; rc=$?
  check "ride --format $f > /dev/full: exit 2" [ "$rc" -eq 2 ]
  has "$tmp/err" "write error on standard output"
done
(trap '' PIPE; "$BIN" ride $T --format json --sample-interval 0.01 2> "$tmp/err" | head -n 1 > /dev/null)
has "$tmp/err" "write error on standard output: Broken pipe"

# --rules: the contact window is the rules' ride.contact_window_m (default 10 m);
# the wall of a section is the loader's (a given side, else the inside of the
# curve holding its station), the rule the audit uses
printf 'name: wide\nspeed: {basis: predicted_max}\nentry_angle_deg: {min: 0.5, max: 12}\ncontainment: {criterion: zenith}\nfillets: {bend_inside_fillets: prohibited}\nentry_angles: computed\nride: {window_m: 200, contact_window_m: 100}\n' > "$tmp/wide.yaml"
"$BIN" ride $T --rules "$tmp/wide.yaml" --format json > "$tmp/w.json"; rc=$?
check "ride --rules exits 0" [ "$rc" -eq 0 ]
check "--rules: contact_window_m 100 matches by the loader's walls" py '
import json, sys
d = json.load(open(sys.argv[1]))
assert d["parameters"]["contact_window_m"] == 100, d["parameters"]
c = {round(x["station_m"]): x for x in d["contacts"]}
# 187 m, right wall: t1-exit-inside (160 m, 27 m away) has no side: the inside
# of the right curve holding it
assert c[187]["side"] == "right" and c[187]["section"] == "t1-exit-inside", c[187]
# 116 m, left wall: t1-entry-inside (80 m, no side: the inside of the left
# curve 1 holding it), 36 m away; s1-left (280 m, given left) is 164 m away
assert c[116]["side"] == "left" and c[116]["section"] == "t1-entry-inside", c[116]
# 295 m, left: s1-left (given side left, 15 m)
assert c[295]["section"] == "s1-left", c[295]
' "$tmp/w.json"
"$BIN" ride $T --format json > "$tmp/d.json"
check "no --rules: the ride block default (10 m), no section within it" py '
import json, sys
d = json.load(open(sys.argv[1]))
assert d["parameters"]["contact_window_m"] == 10
assert all(x["section"] is None for x in d["contacts"])
' "$tmp/d.json"
"$BIN" ride $T --rules rules/containment.yaml --format json > "$tmp/c.json"
check "rules without a ride block: the default 10 m" py '
import json, sys
assert json.load(open(sys.argv[1]))["parameters"]["contact_window_m"] == 10
' "$tmp/c.json"
sed 's/contact_window_m: 100/contact_window_m: 0/' "$tmp/wide.yaml" > "$tmp/bad.yaml"
"$BIN" ride $T --rules "$tmp/bad.yaml" > "$tmp/out" 2> "$tmp/err"; rc=$?
check "--rules with a bad ride block: exit 2" [ "$rc" -eq 2 ]
check "--rules with a bad ride block: stdout empty" [ ! -s "$tmp/out" ]
has "$tmp/err" "bad.yaml:7:"
has "$tmp/err" "error: /ride/contact_window_m: must be > 0"
"$BIN" ride $T --rules "$tmp/none.yaml" > "$tmp/out" 2> "$tmp/err"; rc=$?
check "--rules with a missing file: exit 2" [ "$rc" -eq 2 ]
check "--rules with a missing file: stdout empty" [ ! -s "$tmp/out" ]

# the steered sled (doc/physics.md section 11): --model sled and its options
"$BIN" ride $T --model sled --late-steer 0.2 --heading-kick 1 --kick-station 300 --offset 0.1 --grip 0.4 \
    --format json --sample-interval 20 > "$tmp/sl.json"; rc=$?
check "ride --model sled exits 0" [ "$rc" -eq 0 ]
check "sled json: stations gain heading_deg, slip_mps, steering_rad_s, line_ref_lateral_m, line_ref_height_m; contacts keep their keys" py '
import json, sys
d = json.load(open(sys.argv[1]))
keys = {"station_m", "time_s", "lateral_m", "height_m", "speed_mps", "g_load", "heading_deg", "slip_mps",
        "steering_rad_s", "line_ref_lateral_m", "line_ref_height_m"}
assert all(set(s) == keys for s in d["stations"]), d["stations"][0]
assert all(set(c) == {"station_m", "side", "speed_mps", "entry_angle_deg", "section"} for c in d["contacts"])
p = d["parameters"]
assert p["model"] == "sled" and p["grip"] == 0.4 and p["late_steer_s"] == 0.2 and p["heading_kick_deg"] == 1
assert p["kick_station_m"] == 300 and p["offset_m"] == 0.1 and p["lag_s"] == 0.2 and p["grip_slip_speed_mps"] == 0.1
assert all(abs(s["heading_deg"]) < 90 for s in d["stations"])
' "$tmp/sl.json"
"$BIN" ride $T --model sled --format csv --sample-interval 50 > "$tmp/sl.csv"; rc=$?
check "sled csv exits 0" [ "$rc" -eq 0 ]
check "sled csv header" [ "$(head -n 1 "$tmp/sl.csv")" = \
    "station_m,time_s,lateral_m,height_m,speed_mps,g_load,heading_deg,slip_mps,steering_rad_s,line_ref_lateral_m,line_ref_height_m" ]
# the quasi-static line at each station (issue 26 item 6): on a level constant
# bank (R 30 m, floor 1.4 m, the outer corner an arc of r 3 m, 6 m wall) against
# section 11's tan(phi) = v^2 / (g (R + b + r sin phi)) solved here by
# bisection at the station's own speed, the point of the arc at phi: offset
# -(b + r sin phi) (the outer wall is the right), height r (1 - cos phi).
# phi is 45-50 deg, above phi_0 (10) and below the top's margin, so none of the
# line's clamps applies.  Tolerance 1e-6 m: both solve the same equation to
# 1e-12 rad and the JSON keeps 10 digits; a line without the r sin(phi) term
# sits 8 cm higher.  On the straights (k = 0) the line is the centreline.
cat > "$tmp/bank.yaml" <<'EOF'
name: "constant bank"
state: synthetic, for the quasi-static line (tests/cli_ride.sh)
centreline:
  start_speed: 20.0
  grade: [[0.0, 0.0], [300.0, 0.0]]
  curves:
    - {start: 20.0, length: 260.0, radius: 30.0, direction: left, transition: 40.0}
  floor_width: 1.4
  cross_sections:
    - {station: 0.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 3.0, height: 6.0}}
    - {station: 300.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 3.0, height: 6.0}}
speed_model:
  mass: 110
  friction: 0.004
  drag_area: 0.06
  air_density: 1.2
EOF
"$BIN" ride "$tmp/bank.yaml" --model sled --format json --sample-interval 10 > "$tmp/bank.json"; rc=$?
check "sled on a constant bank exits 0" [ "$rc" -eq 0 ]
check "the stations' quasi-static line on a constant bank: section 11's tan(phi) within 1e-6 m" py '
import json, math, sys
d = json.load(open(sys.argv[1]))
g, R, b, r = d["parameters"]["gravity_mps2"], 30.0, 0.7, 3.0
def phi_of(v):
    lo, hi = 0.0, math.pi / 2   # tan(phi) (R + b + r sin phi) rises with phi: one root
    for _ in range(200):
        m = 0.5 * (lo + hi)
        lo, hi = (m, hi) if math.tan(m) * (R + b + r * math.sin(m)) < v * v / g else (lo, m)
    return 0.5 * (lo + hi)
inside = [s for s in d["stations"] if 60 + 5 <= s["station_m"] <= 240 - 5]
assert len(inside) >= 17, len(inside)
worst = 0.0
for s in inside:
    ph = phi_of(s["speed_mps"])
    assert 10 < math.degrees(ph) < 60
    worst = max(worst, abs(s["line_ref_height_m"] - r * (1 - math.cos(ph))),
                abs(s["line_ref_lateral_m"] + b + r * math.sin(ph)))
assert worst < 1e-6, worst
straight = [s for s in d["stations"] if s["station_m"] < 20 or s["station_m"] > 280]
assert straight and all(s["line_ref_lateral_m"] == 0 and s["line_ref_height_m"] == 0 for s in straight)
print("# worst |line - section 11| on the constant bank: %.3g m" % worst)
' "$tmp/bank.json"
"$BIN" ride $T --model sled --lag 0.3 --anticipation 0 > "$tmp/sl.txt"; rc=$?
check "sled text exits 0" [ "$rc" -eq 0 ]
has "$tmp/sl.txt" "model: the steered sled (doc/physics.md section 11): grip 0.3, slip speed 0.1 m/s; driver: lag 0.3 s, anticipation 0 s"
"$BIN" ride $T --model point_mass --format json --sample-interval 7 > "$tmp/pm.json"
check "--model point_mass is the default ride, byte for byte" cmp -s "$tmp/pm.json" "$tmp/r.json"
for o in "--grip 0.4" "--slip-speed 0.2" "--lag 0.3" "--anticipation 0" "--late-steer 0.3" "--offset 0.1"; do
    "$BIN" ride $T $o > "$tmp/out" 2> "$tmp/err"; rc=$?
    check "$o without the sled: exit 2" [ "$rc" -eq 2 ]
    check "$o without the sled: stdout empty" [ ! -s "$tmp/out" ]
    has "$tmp/err" "only for the sled"
done
"$BIN" ride $T --model sled --heading-kick 2 > "$tmp/out" 2> "$tmp/err"; rc=$?
check "--heading-kick without --kick-station: exit 2" [ "$rc" -eq 2 ]
has "$tmp/err" "--heading-kick: needs --kick-station too"
"$BIN" ride $T --model sled --grip 3 > "$tmp/out" 2> "$tmp/err"; rc=$?
check "--grip 3: exit 2" [ "$rc" -eq 2 ]
has "$tmp/err" "--grip"
cat > "$tmp/sled-rules.yaml" <<'YAML'
name: sled rules
speed: {basis: measured_max}
entry_angle_deg: {min: 0.5, max: 12}
containment: {criterion: zenith}
fillets: {bend_inside_fillets: prohibited}
entry_angles: computed
ride:
  model: sled
  driver: {lag_s: 0.25}
YAML
"$BIN" ride $T --rules "$tmp/sled-rules.yaml" --format json --sample-interval 100 > "$tmp/rs.json"; rc=$?
check "rules with ride.model: sled ride the sled" py '
import json, sys
p = json.load(open(sys.argv[1]))["parameters"]
assert p["model"] == "sled" and p["lag_s"] == 0.25, p
' "$tmp/rs.json"

finish cli_ride
