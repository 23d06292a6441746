#!/bin/sh
# tests/bench/table.sh BENCH_DIR - run the benchmarks and print ONE table:
# benchmark, median, previous figure (tests/bench/previous.tsv), target, met?
# With the machine's core count and load (before and after), since the
# machine is shared and the figures are CPU time unless marked wall.
# BENCH_QUICK=1 (make bench): the benchmarks' smoke sizes, under 30 s;
# make bench-full runs every benchmark at full size and prints its own lines.
# Figures are read from each benchmark's own output lines (the formats of
# tests/bench/bench_*.c): a benchmark that does not print a figure leaves its
# row "not measured" (never a guess).
set -u
dir=${1:-build/bench}
out=${BENCH_OUT:-$dir/out}
mkdir -p "$out"
load0=$(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo "?")
t0=$(date +%s)
status=0
for b in sim profile audit speed ride ride_sled ride_audit; do
    if [ -x "$dir/bench_$b" ]; then
        BENCH_QUICK=1 "$dir/bench_$b" >"$out/$b.txt" 2>&1 || { echo "bench_$b failed:"; cat "$out/$b.txt"; status=1; }
    else
        : >"$out/$b.txt"
    fi
done
t1=$(date +%s)
load1=$(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo "?")
echo "benchmarks on $(nproc) cores, load average $load0 before, $load1 after; $((t1 - t0)) s"
awk -v out="$out" '
function num(file, pat, after,    line, s) {   # first number after `after` on the first line matching pat
    while ((getline line < file) > 0)
        if (line ~ pat) {
            s = substr(line, index(line, after) + length(after))
            sub(/^[^0-9.-]*/, "", s); sub(/[^0-9.eE+-].*$/, "", s)
            close(file); return s
        }
    close(file); return ""
}
function numre(file, pat, re,    line, s) {  # first number inside the first match of re on the line matching pat
    while ((getline line < file) > 0)
        if (line ~ pat && match(line, re)) {
            s = substr(line, RSTART, RLENGTH); sub(/^[^0-9.]*/, "", s); sub(/[^0-9.eE+-].*$/, "", s)
            close(file); return s
        }
    close(file); return ""
}
function row(key, label, v, unit, target, cmp,    p, met) {
    p = (key in prev) ? prev[key] : "-"
    if (v == "") { met = "not measured"; v = "-" }
    else if (cmp == "") met = "-"
    else if (cmp == "<=") met = (v + 0 <= target + 0) ? "met" : "NOT MET"
    printf "%-48s %10s %-3s %10s %-12s %s\n", label, v, unit, p, (cmp == "" ? "-" : cmp " " target), met
}
BEGIN {
    while ((getline l < "tests/bench/previous.tsv") > 0) {
        if (l ~ /^#/ || l == "") continue
        split(l, f, "\t"); prev[f[1]] = f[2]
    }
    printf "%-48s %10s %-3s %10s %-12s %s\n", "benchmark", "median", "", "previous", "target", "met?"
    S = out "/sim.txt"; P = out "/profile.txt"; A = out "/audit.txt"
    V = out "/speed.txt"; R = out "/ride.txt"; H = out "/ride_audit.txt"; L = out "/ride_sled.txt"
    row("sim_accuracy", "torus: closed-form h_z error / target", num(S, "^accuracy", "single h_z"), "", 1, "<=")
    row("sim_single_us", "torus: one simulation, integrated", num(S, "^single simulation \\(slope 0\\)", "median"), "us", "", "")
    row("reduced_accuracy", "torus: reduction, closed-form h_z error / target", num(S, "^level-floor reduction: accuracy", "single h_z"), "", 1, "<=")
    row("reduced_single_us", "torus: one simulation, level-floor reduction", num(S, "^level-floor reduction: single", "median"), "us", "", "")
    row("sim_batch256_us", "torus: batch of 256, per trajectory", num(S, "K = 256", "median"), "us", "", "")
    row("sim_sweep_ms", "torus: sweep of 100 angles", num(S, "^sweep", "median"), "ms", "", "")
    tor = num(P, "torus R 38.*reduction", "median")
    row("profile_us", "profile: Whistler survey, one simulation", num(P, "Whistler.*reduction", "median"), "us", \
        (tor == "" ? "" : sprintf("%.1f", 1.5 * tor)), (tor == "" ? "" : "<="))
    row("profile_ratio", "profile: Whistler / torus, defaults (same run)", num(P, "reduction: .*x the torus", "reduction:"), "x", 1.5, "<=")
    row("profile_accuracy", "profile: Whistler h_z error / target", num(P, "reduction: .*x the torus", "h_z error"), "", 1, "<=")
    row("profile_ode_ratio", "profile: Whistler / torus, integrated", num(P, "integrated: .*x the torus", "integrated:"), "x", 1.5, "<=")
    row("profile_ode_accuracy", "profile: integrated h_z error / target", num(P, "integrated: .*x the torus", "h_z error"), "", 1, "<=")
    row("audit_cpu_s", "audit: 4 bundled tracks, containment (CPU)", num(A, "^audit of the bundled", "wall,"), "s", 0.08, "<=")
    row("audit_simulations", "audit: 4 bundled tracks, simulations", numre(A, "^audit of the bundled", "[0-9]+ in all"), "", "", "")
    row("speed_prediction_ms", "speed: one prediction, 1,400 m (defaults)", num(V, "default settings", "median"), "ms", 0.5, "<=")
    row("calibration_ms", "speed: calibration of the example", num(V, "calibration of", "median"), "ms", 20, "<=")
    row("calibration_predictions", "speed: calibration, predictions", numre(V, "calibration of", "[0-9]+ predictions"), "", 25, "<=")
    row("speed_100k_ms", "speed: one prediction, 100,000 curves", num(V, "^ *100000 curves", "km:"), "ms", 2000, "<=")
    row("ride_nominal_ms", "ride: one nominal ride", num(R, "over .* rides", "median"), "ms", 20, "<=")
    row("sled_ride_ms", "ride: one sled ride of the example (to its end)", num(L, "^  sled median", "median"), "ms", "", "")
    row("sled_point_mass_ms", "ride: the point mass on it (same run)", num(L, "^  point mass median", "median"), "ms", "", "")
    row("sled_ratio", "ride: sled / point mass (same run; issue 26)", num(L, "^  sled / point mass", "mass:"), "x", 3, "<=")
    row("sled_redrawn_ms", "ride: the sled on the redrawn example, to the finish", num(L, "^  redrawn", "median"), "ms", "", "")
    row("sled_redrawn_ratio", "ride: that / the point mass on its own surface", num(L, "^  redrawn", "steps), "), "x", 3, "<=")
    row("ride_envelope_ms", "ride: one entry envelope (a 20 m location; issue 24: <= 100 ms)", num(R, "envelopes", "median"), "ms", 100, "<=")
    row("homologation_sled_s", "homologation audit (the sled), every location, 2 threads (wall; issue 24: <= 3 s)", num(H, "^sled: example design", "run:"), "s", 3.0, "<=")
    row("homologation_sled_cpu_s", "homologation audit (the sled), 2 threads (CPU)", num(H, "^sled: example design", "wall,"), "s", "", "")
    row("homologation_s", "point mass homologation audit (example-point-mass), 2 threads (wall)", num(H, "^example design \\(point mass\\)", "median"), "s", "", "")
    row("homologation_cpu_s", "point mass homologation audit, 2 threads (CPU)", num(H, "^example design \\(point mass\\)", "wall,"), "s", "", "")
}' </dev/null
exit $status
