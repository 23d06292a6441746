#!/bin/sh
# Measured profiles on the command line (issue 12): fit-profile and
# simulate --profile.  Oracles: the quarter circle the CSV was drawn from
# (r = 0.125 m) and the torus engine (simulate --fillet-radius) it must
# reproduce; bad profiles exit 2 with one located error per problem and
# nothing on stdout.
. tests/cli_lib.sh
D=tests/data/profiles
out=$tmp/out; err=$tmp/err

# json_num KEY FILE: the number after "KEY":
json_num() { sed -n "s/.*\"$1\": \\([-0-9.eE+]*\\).*/\\1/p" "$2" | head -n 1; }

# fit-profile: the JSON keys of the issue, the radius of the drawn circle
"$BIN" fit-profile $D/quarter-circle-5mm.csv --format json >"$out" 2>"$err"; rc=$?
if [ $rc -eq 0 ] && [ ! -s "$err" ]; then ok; else ko "fit-profile json: rc=$rc $(cat "$err")"; fi
for k in fillet_radius_m fillet_radius_stderr_m floor_z_m floor_cross_slope_rad wall_y_m wall_lean_rad \
         rms_residual_m non_circularity n_points; do
  if grep -q "\"$k\": " "$out"; then ok; else ko "fit-profile json: key $k missing"; fi
done
r=$(json_num fillet_radius_m "$out")
if awk -v r="$r" 'BEGIN { exit !(r > 0.125 - 1e-5 && r < 0.125 + 1e-5) }'; then ok
else ko "fit-profile: radius $r, expected 0.125 +- 1e-5 (the circle the points were drawn from)"; fi
"$BIN" fit-profile $D/quarter-circle-5mm.csv >"$out" 2>"$err"
if grep -q "fillet radius *0.1250 m" "$out"; then ok; else ko "fit-profile text: $(head -c 300 "$out")"; fi
# the entry point O the simulation uses, not the fitted circle's toe under that name (issue 20)
if grep -q "entry point O (simulated) *(0.0000, 0.0000) m" "$out" && grep -q "toe of the fitted circle" "$out"; then ok
else ko "fit-profile text: O: $(grep -i 'toe\|entry' "$out")"; fi

# simulate --profile: same keys as simulate, h_z of the torus within 0.2 % at 8 and 10 deg
for a in 8 10; do
  "$BIN" simulate --profile $D/quarter-circle-5mm.csv --turn-radius 38 --speed 39.81 --angle $a --format json \
    >"$out" 2>"$err" || ko "simulate --profile at $a deg: $(cat "$err")"
  hp=$(json_num zenith_height_m "$out")
  # the simulation's keys are the torus's; the profile adds its entry point O (issue 20)
  keys_p=$(sed '/"entry_point": {/,/}/d' "$out" | grep -o '"[a-z_]*":' | tr '\n' ' ')
  for k in station_m y_m z_m band_m zenith_height_band_lo_m zenith_height_band_hi_m dzenith_height_dO \
           toe_curvature_stderr_per_m normal_force_first_contact_N normal_force_first_contact_stderr_N; do
    if sed -n '/"entry_point": {/,/}/p' "$out" | grep -q "\"$k\": "; then ok; else ko "simulate --profile: entry_point.$k missing"; fi
  done
  "$BIN" simulate --fillet-radius 0.125 --turn-radius 38 --speed 39.81 --angle $a --format json >"$out" 2>"$err"
  ht=$(json_num zenith_height_m "$out")
  keys_t=$(grep -o '"[a-z_]*":' "$out" | tr '\n' ' ')
  if [ "$keys_p" = "$keys_t" ]; then ok; else ko "simulate --profile keys differ: $keys_p vs $keys_t"; fi
  if awk -v p="$hp" -v t="$ht" 'BEGIN { d = p - t; if (d < 0) d = -d; exit !(d <= 2e-3 * t) }'; then ok
  else ko "simulate --profile at $a deg: h_z $hp, torus $ht (0.2 %)"; fi
done
# the normal force at first contact (issue 25 item 6), stated +- two standard
# errors.  Oracle: the exact quarter circle's m (w^2 / r + g) (doc/physics.md
# section 3), 110 kg, r 0.125 m, w = 39.81 sin 8 deg: 28.093 kN; 0.5 % (the
# points written to 1e-6 m; measured 0.005 %), no warning.  The built-up
# base of tracks/whistler-2010-surveyed.yaml (2.5 cm apart, 1 mm of noise):
# its toe is not pinned to 5 % (two standard errors 22 % of N), and the
# output must say so.
"$BIN" simulate --profile $D/quarter-circle-5mm.csv --turn-radius 38 --speed 39.81 --angle 8 >"$out" 2>"$err" ||
  ko "simulate --profile (first contact): $(cat "$err")"
n1=$(sed -n 's/.*normal force at first contact *\([0-9.]*\) kN.*/\1/p' "$out")
if awk -v n="$n1" 'BEGIN { w = 39.81 * sin(8 * atan2(1, 1) / 45); e = 0.110 * (w * w / 0.125 + 9.81)
                           d = n - e; if (d < 0) d = -d; exit !(n != "" && d <= 5e-3 * e) }'; then ok
else ko "normal force at first contact on the quarter circle: $n1 kN, expected 28.093 kN +- 0.5 %"; fi
if grep -q "does not pin the toe" "$out"; then ko "quarter circle: toe warned as not pinned: $(grep warning "$out")"; else ok; fi
{ echo "y_m,z_m"
  awk '/id: built-up-base/ { f = 1; next } f && /^ *- id:/ { exit }
       f && /^ *- \[/ { gsub(/[][ -]+\[|\]/, ""); gsub(/ /, ""); print }' tracks/whistler-2010-surveyed.yaml
} >"$tmp/built-up.csv"
"$BIN" simulate --profile "$tmp/built-up.csv" --turn-radius 37.7 --speed 39.81 --angle 8 >"$out" 2>"$err" ||
  ko "simulate --profile built-up base: $(cat "$err")"
if grep -q "warning: the survey does not pin the toe's curvature" "$out"; then ok
else ko "built-up base: no warning that the toe is not pinned: $(grep 'first contact' "$out")"; fi

# a profile that ends below the top of a circle: end_of_profile.  In a straight
# (R0 1000 m): in a 38 m bend the hoop curvature term would lose contact where
# the natural spline straightens over the last interval, before the end.
head -n 90 $D/quarter-circle-5mm.csv >"$err.csv"
"$BIN" simulate --profile "$err.csv" --turn-radius 1000 --speed 39.81 --angle 10 --format json >"$out" 2>"$err"
if grep -q '"event": "end_of_profile"' "$out"; then ok; else ko "truncated profile: $(head -c 300 "$out") $(cat "$err")"; fi
rm -f "$err.csv"

# bad input: exit 2, nothing on stdout, located errors
bad() {
  want=$1; shift
  "$BIN" "$@" >"$out" 2>"$err"; rc=$?
  if [ $rc -eq 2 ] && [ ! -s "$out" ] && grep -qF -- "$want" "$err"; then ok
  else ko "$*: rc=$rc stdout=$(wc -c <"$out")B: $(cat "$err") (wanted: $want)"; fi
}
bad "bad-zigzag.csv:83:1: error: point 80: y goes back" fit-profile $D/bad-zigzag.csv
bad "bad-nan.csv:4:1: error: point 2: y and z must be finite" fit-profile $D/bad-nan.csv
bad "bad-few.csv:7:1: error: a profile needs at least 8 points (got 5)" fit-profile $D/bad-few.csv
bad "bad-header.csv:1:1: error: the first line must be the header y_m,z_m" fit-profile $D/bad-header.csv
bad "no-such.csv: error: cannot open" fit-profile $D/no-such.csv
bad "bad-zigzag.csv:83:1: error: point 80" simulate --profile $D/bad-zigzag.csv --turn-radius 38 --speed 40 --angle 8
bad "not both" simulate --profile $D/quarter-circle-5mm.csv --fillet-radius 0.1 --turn-radius 38 --speed 40 --angle 8
bad "neither was given" simulate --turn-radius 38 --speed 40 --angle 8
bad "give one profile file" fit-profile
# degenerate profiles (issue 17): refused with the reason, by fit-profile and simulate alike
bad "turns up from its floor by only 0.0 deg" fit-profile $D/bad-sloped-line.csv
bad "no floor before the fillet" simulate --profile $D/bad-pure-wall.csv --turn-radius 38 --speed 39.81 --angle 8
bad "below the 0.001 m a fillet needs: the points show a square corner" \
  simulate --profile $D/bad-square-corner.csv --turn-radius 38 --speed 39.81 --angle 8

# a UTF-8 byte order mark (Excel) is accepted: the same h_z as without it
"$BIN" simulate --profile $D/quarter-circle-5mm-bom.csv --turn-radius 38 --speed 39.81 --angle 8 --format json \
  >"$out" 2>"$err"; rc=$?
hb=$(json_num zenith_height_m "$out")
"$BIN" simulate --profile $D/quarter-circle-5mm.csv --turn-radius 38 --speed 39.81 --angle 8 --format json >"$out"
hn=$(json_num zenith_height_m "$out")
if [ $rc -eq 0 ] && [ -n "$hb" ] && [ "$hb" = "$hn" ]; then ok; else ko "BOM: rc=$rc h_z '$hb' vs '$hn' $(cat "$err")"; fi

# frames and units (issue 25 item 4): the 5 mm quarter circle turned by 0.5 deg
# is levelled and the tilt printed; turned by 2 deg it is refused as a tilted
# frame (not as doubling back); written in feet it is kept with a warning
# naming feet; in millimetres it is refused with one located error naming them
turn() { awk -F, -v a="$1" -v k="$2" '/^#/ || /^y_m/ { print; next }
  { c = cos(a * atan2(0, -1) / 180); s = sin(a * atan2(0, -1) / 180)
    printf "%.4f,%.4f\n", k * (c * $1 - s * $2), k * (s * $1 + c * $2) }' $D/quarter-circle-5mm.csv; }
turn 0.5 1 >"$tmp/tilt.csv"
"$BIN" fit-profile "$tmp/tilt.csv" >"$out" 2>"$err"; rc=$?
if [ $rc -eq 0 ] && grep -Eq "scanner frame tilt, levelled +\+0\.(49[0-9]|50[0-9]) deg" "$out"; then ok
else ko "tilt 0.5 deg: rc=$rc $(grep -i tilt "$out") $(cat "$err")"; fi
turn 2 1 >"$tmp/tilt2.csv"
bad "tilt2.csv:4:1: error: tilted frame: the floor and the wall both turn by 2.00 deg" fit-profile "$tmp/tilt2.csv"
lacks "$err" "doubling back"
turn 0 3.280839895 >"$tmp/feet.csv"
"$BIN" fit-profile "$tmp/feet.csv" >"$out" 2>"$err"; rc=$?
if [ $rc -eq 0 ] && grep -q "warning: .*they look like feet" "$out"; then ok
else ko "feet: rc=$rc $(grep -i warn "$out") $(cat "$err")"; fi
"$BIN" fit-profile $D/quarter-circle-5mm.csv >"$out"
lacks "$out" "warning"
turn 0 1000 >"$tmp/mm.csv"
bad "mm.csv:4:1: error: the points are 5 m apart on the median" fit-profile "$tmp/mm.csv"
has "$err" "they look like millimetres"

# ... and in the audit's reports (every format, from src/report/finding_values.h's
# one set of values): a track of four surveyed sections, the 5 mm quarter circle
# as it is (level), turned by 0.5 deg (levelled), by 0.03 deg (under the 0.05 deg
# levelled: kept as it is, its tilt reported) and written in feet (the warning).
# Oracle: the angle each was turned by, within 0.01 deg (the exact points,
# written to 0.1 mm, give the tilt to 0.0004 deg; test_profile_survey.c's
# frames matrix holds exact points to 0.01 deg).  In millimetres (5 m apart as
# metres) the audit refuses the survey, the located error naming millimetres:
# no report is written, so no report can carry a warning for it (and written
# 0.04 mm apart, dense enough to pass the spacing check, its 125 m fillet is
# refused as out of range): the units warning of a report is for a survey the
# audit can use, as feet
A=$tmp/auditset
mkdir -p "$A/tracks"
cp $D/quarter-circle-5mm.csv "$A/tracks/level.csv"
turn 0.5 1 >"$A/tracks/tilt.csv"
turn 0.03 1 >"$A/tracks/small.csv"
cp "$tmp/feet.csv" "$A/tracks/feet.csv"
sec() { printf '      - {id: %s, turn_radius: 37.875, profile_file: %s, slope: 0.0, in_bend: true, exit_wall_height: 1.0}\n' "$1" "$2"; }
{ printf 'name: surveyed frames\nstate: synthetic (tests/cli_profile.sh)\n'
  printf 'speeds: {design_max: 37.86, measured_max: 42.78}\nturns:\n  - name: "1"\n    sections:\n'
  sec level level.csv; sec tilted tilt.csv; sec small small.csv; sec feet feet.csv; } >"$tmp/frames.yaml"
report_set "$A" "$tmp/frames.yaml" --rules "$(pwd)/rules/containment.yaml"; rc=$?
check "audit of the surveyed frames: a verdict (rc $rc: $(head -2 "$A/stderr"))" [ "$rc" -le 1 ]
check "audit JSON: each survey's frame tilt (0, 0.5, 0.03 deg within 0.01 deg), levelled or not, the feet warning" \
  python3 -c '
import json, sys
secs = {s["id"]: s["profile"] for s in json.load(open(sys.argv[1]))["tracks"][0]["sections"]}
want = {"level": (0.0, False), "tilted": (0.5, True), "small": (0.03, False), "feet": (0.0, False)}
for k, (tilt, levelled) in want.items():
    p = secs[k]
    assert abs(p["frame_tilt_deg"] - tilt) <= 0.01, (k, p["frame_tilt_deg"], tilt)
    assert p["frame_levelled"] is levelled, (k, p["frame_levelled"])
    if k == "feet":
        assert p["unit_warning"] and "they look like feet" in p["unit_warning"], (k, p["unit_warning"])
    else:
        assert p["unit_warning"] is None, (k, p["unit_warning"])
' "$A/out/frames.json"
has "$A/out/frames.txt" "profile: scanner frame tilt +0.500 deg, levelled"
has "$A/out/frames.txt" "profile: scanner frame tilt +0.030 deg, not levelled (under 3 standard errors or 0.05 deg)"
has "$A/out/frames.txt" "profile: scanner frame tilt +0.000 deg, not levelled (the floor and the wall lines show none)"
has "$A/out/frames.txt" "profile: warning: the fitted fillet (radius 0.4101) and wall (3.691 high) read as metres are unusual; they look like feet"
has "$A/out/frames.md" "| scanner frame tilt | +0.500 deg | | | | levelled (the floor and the wall turned alike"
has "$A/out/frames.md" "| units of the points | warning | | | | the fitted fillet (radius 0.4101)"
has "$A/out/frames.html" "<tr><td>scanner frame tilt</td><td class=\"n\">+0.500 deg</td>"
has "$A/out/frames.html" "<tr><td>units of the points</td><td class=\"n\">warning</td>"
check "audit CSV: the profile columns say what the JSON says (tests/csv_json.py)" \
  python3 tests/csv_json.py "$A/out/frames.csv" "$A/out/frames.json"
# the millimetres: refused, located, naming them; nothing written
cp "$tmp/mm.csv" "$A/tracks/mm.csv"
{ sed -n '1,6p' "$tmp/frames.yaml"; sec mm mm.csv; } >"$A/tracks/mm.yaml"
"$BIN" audit "$A/tracks/mm.yaml" --rules rules/containment.yaml --format json -o "$tmp/mm.json" >"$out" 2>"$err"; rc=$?
check "audit of a survey in millimetres: exit 2 (rc $rc)" [ "$rc" -eq 2 ]
has "$err" "mm.csv:4:1: error: the points are 5 m apart on the median, more than the 0.05 m allowed: they look like millimetres"
check "... nothing written" [ ! -e "$tmp/mm.json" ]

# a toe the survey does not place (issue 25: within 3 % or refused with a
# reason; doc/physics.md section 8): a flat quarter ellipse a/b 8 (0.354 x
# 0.044 m, h_z 0.070 m at 8 deg and 39.81 m/s: O needed to 0.5 mm) surveyed
# 5 mm apart with 0.5 mm of Gaussian noise (a fixed generator), whose toe
# its fit places to several millimetres: audited at 8 deg and 39.81 m/s, the
# section is refused, exit 2, with the reason; at 12 deg and 42.78 m/s (h_z
# about 2 m, the same toe worth under 3 %) it has a verdict
awk 'BEGIN { x = 12345; pi = atan2(0, -1); a = 0.125 * sqrt(8); b = 0.125 / sqrt(8)
  print "y_m,z_m"
  for (i = 0; i <= 95; i++) pt(-a - 0.475 + 0.005 * i, 0)
  n = 140; for (k = 1; k <= n; k++) { v = pi / 2 * k / n; pt(-a + a * sin(v), b * (1 - cos(v))) }
  for (i = 1; i <= 176; i++) pt(0, b + 0.005 * i) }
  function u() { x = (16807 * x) % 2147483647; return (x + 0.5) / 2147483647 }
  function g() { return sqrt(-2 * log(u())) * cos(2 * pi * u()) }
  function pt(y, z) { printf "%.4f,%.4f\n", y + 0.0005 * g(), z + 0.0005 * g() }' >"$A/tracks/flat.csv"
{ printf 'name: flat toe\nstate: synthetic (tests/cli_profile.sh)\nturns:\n  - name: "1"\n    sections:\n'
  printf '      - {id: flat, turn_radius: 37.646, profile_file: flat.csv, slope: 0.0, in_bend: true, exit_wall_height: 1.0, speed: 39.81}\n'
} >"$A/tracks/flat.yaml"
printf 'name: at 8 deg\nspeed: {basis: section}\nentry_angle_deg: {min: 0.5, max: 8.0}\ncontainment: {criterion: zenith, margin: 0.0}\nfillets: {bend_inside_fillets: allowed}\n' >"$tmp/r8.yaml"
"$BIN" audit "$A/tracks/flat.yaml" --rules "$tmp/r8.yaml" --format json -o "$tmp/flat.json" >"$out" 2>"$err"; rc=$?
check "audit of a flat toe the survey does not place, at 8 deg: exit 2 (rc $rc: $(head -c 300 "$err"))" [ "$rc" -eq 2 ]
has "$err" "section 'flat' at 39.81 m/s: the survey does not place the toe to what h_z needs"
has "$err" "(39.81 m/s, 8 deg), more than 3 % of it"
check "... nothing written" [ ! -e "$tmp/flat.json" ]
sed 's/max: 8.0/max: 12.0/' "$tmp/r8.yaml" >"$tmp/r12.yaml"
sed 's/speed: 39.81/speed: 42.78/' "$A/tracks/flat.yaml" >"$A/tracks/flat12.yaml"
"$BIN" audit "$A/tracks/flat12.yaml" --rules "$tmp/r12.yaml" --format json -o "$tmp/flat12.json" >"$out" 2>"$err"; rc=$?
check "... at 12 deg and 42.78 m/s: a verdict (rc $rc: $(head -c 300 "$err"))" [ "$rc" -le 1 ]

finish cli_profile
