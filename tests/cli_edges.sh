#!/bin/sh
# Numbers at the edges, and "what validate accepts, audit audits".  Each
# check is the reproducer of a bug once found.
#  - the critical angle is checked against its threshold: where h_z jumps
#    across it (returned-to-floor / contact-lost boundary) the answer is the
#    jump, not the bracket's lower end (oracle: the closed form of the level
#    floor, doc/physics.md section 4, bisected on the angle: 7.69948 deg and
#    2.25340 deg; tolerance 2e-3 deg, the simulator's own event location near
#    a grazing N = 0 differs from the closed form's by 9e-4 deg at the first);
#  - the critical-angle search reaches the envelope's top; a square corner
#    still needs margin < h_w; the required wall is the tolerance box's;
#  - sensitivity: the slope derivatives in their units (oracle: re-solved
#    critical angle at slope +-1e-3 rad, central difference, 2%);
#  - tiny angles, fillets and sample intervals are input errors, not wrong
#    contacts; tolerances that leave a key's range are refused by validate
#    and by audit before anything is computed.
. tests/cli_lib.sh
near() { awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= t) }'; }
json_field() { sed -n "s/.*\"$1\": \"\{0,1\}\([^\",]*\)\"\{0,1\}.*/\1/p" "$2" | head -n 1; }

# --- critical angle across a jump of h_z -------------------------------------
"$BIN" critical --turn-radius 12 --fillet-radius 0.3 --speed 18 --wall-height 0.0089 --format json >"$tmp/c1.json"
a=$(json_field critical_angle_deg "$tmp/c1.json"); h=$(json_field zenith_height_at_critical_m "$tmp/c1.json")
check "critical angle 7.6995 deg across the jump (got $a)" near "$a" 7.69948 2e-3
check "h_z at the critical angle reaches the wall (got $h)" awk -v h="$h" 'BEGIN { exit !(h >= 0.0089) }'
"$BIN" critical --turn-radius 38 --fillet-radius 0.125 --speed 39.81 --wall-height 0.001 --format json >"$tmp/c2.json"
a=$(json_field critical_angle_deg "$tmp/c2.json"); h=$(json_field zenith_height_at_critical_m "$tmp/c2.json")
check "critical angle 2.2534 deg (got $a)" near "$a" 2.25340 2e-3
check "h_z at 2.2534 deg reaches 1 mm (got $h)" awk -v h="$h" 'BEGIN { exit !(h >= 0.001) }'
out=$("$BIN" critical --turn-radius 38 --fillet-radius 0.125 --speed 39.81 --wall-height 0.001 --max-angle 2.251)
check "--max-angle 2.251 agrees: none up to 2.251 (got: $out)" sh -c "echo '$out' | grep -q 'none up to 2.251 deg'"

# --- the audit: envelope, square corner, required wall -------------------------
sed 's/^  max: 12.0 .*/  max: 60.0/' rules/containment.yaml >"$tmp/e60.yaml"
sed -e 's/exit_wall_height: 1.0 .*/exit_wall_height: 20.0/' -e 's/measured_max: 42.78.*/measured_max: 30/' \
    tracks/whistler-2010.yaml >"$tmp/w20.yaml"
"$BIN" audit "$tmp/w20.yaml" --rules "$tmp/e60.yaml" --format json -o "$tmp/w20.json"
a=$(json_field critical_angle_deg "$tmp/w20.json")
check "envelope to 60 deg: a FAIL has a critical angle past 30 deg (got $a)" awk -v a="$a" 'BEGIN { exit !(a > 30 && a <= 60) }'
"$BIN" audit "$tmp/w20.yaml" --rules "$tmp/e60.yaml" --format md -o "$tmp/w20.md"
check "Markdown does not say the wall is never reached" sh -c "! grep -q 'never reached' '$tmp/w20.md'"

sed 's/^  margin: 0.0 .*/  margin: 10.0/' rules/containment.yaml >"$tmp/m10.yaml"
"$BIN" audit tracks/whistler-2010-after.yaml --rules "$tmp/m10.yaml" --format json -o "$tmp/m10.json"; rc=$?
check "square corner with margin 10 m > 3.26 m wall: FAIL, exit 1 (rc $rc)" [ "$rc" -eq 1 ]
check "square corner with margin 10: NOT_CONTAINED" grep -q '"NOT_CONTAINED"' "$tmp/m10.json"

# t1-exit-inside of the example as drawn for the point mass (0.5 m banks, walls
# 1.5 m) fails only within its tolerances: the wall it needs is the box's
"$BIN" audit tests/data/tracks/example-point-mass.yaml --format json -o "$tmp/ex.json"
"$BIN" audit tests/data/tracks/example-point-mass.yaml >"$tmp/ex.txt"
line=$(grep 'FAILS_WITHIN_TOLERANCE' "$tmp/ex.txt" | head -n 1)
check "a FAILS_WITHIN_TOLERANCE section in the example" [ -n "$line" ]
check "its required wall exceeds its wall ($line)" sh -c "echo '$line' | awk '{ exit !(\$9 > \$8) }'"

# --- sensitivity units ----------------------------------------------------------
P="--turn-radius 38 --fillet-radius 0.125 --speed 39.81"
"$BIN" sensitivity $P --angle 8 --format json >"$tmp/s.json"
check "no slope_per_rad key left" sh -c "! grep -q '\"slope_per_rad\"' '$tmp/s.json'"
d=$(sed -n 's/.*"slope_deg_per_rad": {"value": \([^,]*\),.*/\1/p' "$tmp/s.json")
cp=$("$BIN" critical $P --slope 0.001 --wall-height 1 --format json | sed -n 's/.*"critical_angle_deg": \([^,]*\),/\1/p')
cm=$("$BIN" critical $P --slope -0.001 --wall-height 1 --format json | sed -n 's/.*"critical_angle_deg": \([^,]*\),/\1/p')
fd=$(awk -v p="$cp" -v m="$cm" 'BEGIN { print (p - m) / 0.002 }')
# both must be numbers and the slope effect non-zero (an empty or unparsed value
# is a failure, not 0 = 0).  Tolerance 0.1% of the ~0.152 deg/rad: each critical
# angle is solved to TA_ANGLE_XTOL_DEG = 1e-7 deg, so the quotient over 0.002 rad
# is good to 2e-7 / 0.002 = 1e-4 deg/rad (0.07%); printed to 10 digits (5e-7
# deg/rad); its O(h^2) error at h = 0.001 rad is below 1e-6 (h/2 agrees to 2e-6)
num='^-\{0,1\}[0-9][0-9.]*\([eE][-+]\{0,1\}[0-9]*\)\{0,1\}$'
check "sensitivity JSON gives slope_deg_per_rad as a number (got '$d')" sh -c "echo '$d' | grep -q '$num'"
check "critical --slope +-0.001 give two numbers (got '$cp', '$cm')" sh -c "echo '$cp' | grep -q '$num' && echo '$cm' | grep -q '$num'"
check "dgamma_c/dbeta in deg/rad: $d vs re-solved $fd" awk -v a="$d" -v b="$fd" 'BEGIN { if (a == "" || b == "" || b + 0 == 0) exit 1; d = a - b; if (d < 0) d = -d; exit !(d <= 0.001 * (b < 0 ? -b : b)) }'
check "sensitivity --speed 100 refused up front" sh -c "'$BIN' sensitivity --turn-radius 38 --fillet-radius 0.125 --speed 100 --angle 8 >/dev/null 2>&1; [ \$? -eq 2 ]"
check "sensitivity --speed 99.9 runs" sh -c "'$BIN' sensitivity --turn-radius 38 --fillet-radius 0.125 --speed 99.9 --angle 8 >/dev/null 2>&1"

# --- tiny inputs --------------------------------------------------------------------
out=$("$BIN" simulate $P --angle 8 --format csv --sample-interval 1e-30 2>&1); rc=$?
check "--sample-interval 1e-30: input error (rc $rc)" [ "$rc" -eq 2 ]
check "--sample-interval 1e-9 is the documented minimum" sh -c "echo '$out' | grep -q 'sample-interval: must be >= 1e-09'"
rows=$("$BIN" simulate $P --angle 8 --format csv --sample-interval 1e-5 | wc -l)
check "1e-5 s samples cover the 0.0411 s contact ($rows rows)" [ "$rows" -ge 4100 ]
"$BIN" simulate $P --angle 1e-6 >/dev/null 2>&1; rc=$?
check "--angle 1e-6: input error (rc $rc)" [ "$rc" -eq 2 ]
t3=$("$BIN" simulate $P --angle 0.001 --format json | sed -n 's/.*"contact_time_s": \([^,]*\),/\1/p')
t1=$("$BIN" simulate $P --angle 0.1 --format json | sed -n 's/.*"contact_time_s": \([^,]*\),/\1/p')
check "contact time linear in a small angle: 1e-3 deg $t3 s vs 0.1 deg / 100" \
  awk -v a="$t3" -v b="$t1" 'BEGIN { r = a / (b / 100); exit !(r > 0.99 && r < 1.01) }'
"$BIN" simulate --turn-radius 38 --fillet-radius 1e-300 --speed 39.81 --angle 8 >/dev/null 2>&1; rc=$?
check "--fillet-radius 1e-300: input error (rc $rc)" [ "$rc" -eq 2 ]

# --- validate accepts => audit audits ------------------------------------------------
mk() { # NAME SED-EXPRESSION: a variant of whistler-2010.yaml
  sed "$2" tracks/whistler-2010.yaml >"$tmp/$1.yaml"
}
mk tr 's/^\( *\)turn_radius: 38.0 .*/\1turn_radius: 38.0\n\1tolerances: {turn_radius: 37.9}/'
mk sl 's/^\( *\)turn_radius: 38.0 .*/\1turn_radius: 38.0\n\1tolerances: {slope: 100}/'
mk f300 's/fillet_radius: 0.125.*/fillet_radius: 1e-300/'
mk f400 's/fillet_radius: 0.125.*/fillet_radius: 1e-400/'
for v in tr sl f300 f400; do
  "$BIN" validate "$tmp/$v.yaml" >/dev/null 2>"$tmp/$v.err"; rc=$?
  check "validate refuses $v (rc $rc)" [ "$rc" -eq 2 ]
  check "validate names the key for $v" grep -qE '(tolerances/(turn_radius|slope)|fillet_radius):' "$tmp/$v.err"
  "$BIN" audit "$tmp/$v.yaml" >/dev/null 2>&1; rc=$?
  check "audit refuses $v as input (rc $rc)" [ "$rc" -eq 2 ]
done
check "1e-400 is called an underflow" grep -q 'underflows' "$tmp/f400.err"
sed 's/^containment:/min_tolerances: {exit_wall_height: 5}\ncontainment:/' rules/containment.yaml >"$tmp/r5.yaml"
"$BIN" validate "$tmp/r5.yaml" >/dev/null 2>&1
"$BIN" audit tracks/whistler-2010.yaml --rules "$tmp/r5.yaml" >"$tmp/r5.out" 2>"$tmp/r5.err"; rc=$?
check "rules' min tolerance below the wall's foot: exit 2 (rc $rc)" [ "$rc" -eq 2 ]
check "... named, and nothing on stdout" sh -c "grep -q 'exit_wall_height 1 +- 5' '$tmp/r5.err' && [ ! -s '$tmp/r5.out' ]"
sed 's/measured_max: 42.78.*/measured_max: 59.99/' tracks/whistler-2010.yaml >"$tmp/fast.yaml"
"$BIN" audit "$tmp/fast.yaml" --speed-scale 1.6669 >/dev/null 2>"$tmp/fast.err"; rc=$?
check "audit speed 99.996 m/s: input error up front (rc $rc)" [ "$rc" -eq 2 ]
check "... naming the speed" grep -q 'audit speed' "$tmp/fast.err"
grep -v 'measured_max' tracks/whistler-2010.yaml >"$tmp/nospeed.yaml"
cp "$tmp/nospeed.yaml" "$tmp/nospeed2.yaml"
"$BIN" audit tracks/example-design.yaml "$tmp/nospeed.yaml" "$tmp/nospeed2.yaml" >/dev/null 2>"$tmp/ns.err"; rc=$?
check "missing speeds: exit 2 (rc $rc)" [ "$rc" -eq 2 ]
check "both files' missing speeds reported" [ "$(grep -c 'measured_max: missing' "$tmp/ns.err")" -eq 2 ]

finish cli_edges
