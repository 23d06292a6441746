#!/bin/sh
# Re-contact and outliers at the command line (issue 25, doc/physics.md 8):
# simulate and fit-profile on a survey of the Whistler circle (points 1 cm
# apart, written to 0.1 mm) with one point shot 3 mm into the ice at 24 deg.
#   - fit-profile names the outlier with its file:line and leaves it out;
#   - simulate reports landings and landing_energy_loss_j (text and JSON), and
#     the launch is the circle's: h_z within 3 % of 1.041 m (the torus twin);
#   - a flat quarter ellipse (12.5 x 2 cm, 5 mm, 0.1 mm) lands and still
#     launches within 3 % of the exact 1.041 m (the level floor: h_z depends
#     only on the wall's plan radius, doc/physics.md 7).
. tests/cli_lib.sh

awk 'BEGIN {
  r = 0.125; pi = atan2(0, -1); arc = r * pi / 2; tot = 0.475 + arc + 0.88; h = 0.01
  print "# the Whistler circle, one point 3 mm into the ice at 24 deg"; print "y_m,z_m"
  best = 1e9
  for (i = 0; i * h <= tot; i++) {
    s = h * i
    if (s <= 0.475) { y[i] = -0.6 + s; z[i] = 0 }
    else if (s <= 0.475 + arc) { v = (s - 0.475) / r; y[i] = -r + r * sin(v); z[i] = r * (1 - cos(v))
      d = v - 24 * pi / 180; if (d < 0) d = -d; if (d < best) { best = d; k = i; vk = v } }
    else { y[i] = 0; z[i] = r + (s - 0.475 - arc) }
    n = i
  }
  y[k] += 0.003 * sin(vk); z[k] -= 0.003 * cos(vk)
  for (i = 0; i <= n; i++) printf "%.4f,%.4f\n", y[i], z[i]
  printf "%d\n", k + 3 > "/dev/stderr"
}' >"$tmp/outlier.csv" 2>"$tmp/line"
line=$(cat "$tmp/line")

"$BIN" fit-profile "$tmp/outlier.csv" >"$tmp/fit.txt" 2>"$tmp/err"
check "fit-profile exits 0" test $? -eq 0
has "$tmp/fit.txt" "outlier left out: $tmp/outlier.csv:$line: point $((line - 3))"
"$BIN" fit-profile "$tmp/outlier.csv" --format json >"$tmp/fit.json"
has "$tmp/fit.json" "\"outliers_rejected\": [$((line - 3))]"

"$BIN" simulate --turn-radius 37.875 --profile "$tmp/outlier.csv" --speed 39.81 --angle 8 >"$tmp/sim.txt"
has "$tmp/sim.txt" "landings"
hz=$(sed -n 's/^  zenith height above floor *\([0-9.]*\) m$/\1/p' "$tmp/sim.txt")
check "outlier survey: h_z $hz m within 3 % of 1.041 m" awk -v h="$hz" 'BEGIN { exit !(h > 1.041 * 0.97 && h < 1.041 * 1.03) }'

awk 'BEGIN {
  a = 0.125; b = 0.02; pi = atan2(0, -1); N = 20000; L[0] = 0
  for (j = 1; j <= N; j++) { t0 = pi / 2 * (j - 1) / N; t1 = pi / 2 * j / N
    dy = a * (sin(t1) - sin(t0)); dz = b * (cos(t0) - cos(t1)); L[j] = L[j - 1] + sqrt(dy * dy + dz * dz) }
  arc = L[N]; tot = 0.475 + arc + 0.88; h = 0.005; j = 1
  print "y_m,z_m"
  for (i = 0; i * h <= tot; i++) {
    s = h * i
    if (s <= 0.475) { y = -a - 0.475 + s; z = 0 }
    else if (s <= 0.475 + arc) { ss = s - 0.475; while (j < N && L[j] < ss) j++
      t = pi / 2 * (j - 1 + (ss - L[j - 1]) / (L[j] - L[j - 1])) / N; y = -a + a * sin(t); z = b * (1 - cos(t)) }
    else { y = 0; z = b + (s - 0.475 - arc) }
    printf "%.4f,%.4f\n", int(y * 1e4 + (y < 0 ? -0.5 : 0.5)) / 1e4, int(z * 1e4 + 0.5) / 1e4
  }
}' >"$tmp/flat.csv"
"$BIN" simulate --turn-radius 37.875 --profile "$tmp/flat.csv" --speed 39.81 --angle 8 --format json >"$tmp/flat.json"
check "simulate --format json exits 0" test $? -eq 0
landings=$(sed -n 's/^  "landings": \([0-9]*\),$/\1/p' "$tmp/flat.json")
check "the flat ellipse lands ($landings landings)" test "${landings:-0}" -gt 0
has "$tmp/flat.json" '"landing_energy_loss_j": '
hz=$(sed -n 's/^  "zenith_height_m": \([0-9.e+-]*\),$/\1/p' "$tmp/flat.json")
check "flat ellipse: h_z $hz m within 3 % of 1.041 m" awk -v h="$hz" 'BEGIN { exit !(h > 1.041 * 0.97 && h < 1.041 * 1.03) }'
finish cli_recontact
