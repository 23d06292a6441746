#!/bin/sh
# `trackaudit speed` and `trackaudit calibrate` end to end (issue 11):
#  - speed --format json has exactly the issue's keys, one sample at the first
#    station, every --sample-interval and the last station, one entry per
#    section with a station; the maximum is >= every sample (found between
#    them); csv has one row per sample; text names the maximum;
#  - the options override the speed_model (a higher friction is slower);
#  - a sled that stops is a result: stopped_at_m set, finish_time_s null,
#    sections beyond it null, exit 0;
#  - calibrate --format json has exactly the issue's keys; a fit that cannot
#    converge is exit 3 with the reason; no centreline / no timing is exit 2
#    naming the track, with nothing on stdout;
#  - issue 17: lift-off on a crest is LIFT_OFF at its station (speed text and
#    JSON, audit flags), not G_LOAD_EXCEEDED; the load before a stop; start_speed
#    0.005 m/s is a located error from validate, speed and audit; 2 splits print
#    n/a with the reason in every report (JSON null), never nan; splits that no
#    parameters fit say so with the residual, in calibrate and in the audit;
#  - issue 20: 1 degree of freedom names Student's t; splits only near the start
#    say the top speed is extrapolated;
#  - names and ids with escape sequences are shown escaped in speed, calibrate
#    and the audit text, and cut between UTF-8 characters.
. tests/cli_lib.sh
py() { python3 -c "$1" "$2"; }

T=tracks/example-design.yaml
"$BIN" speed $T --format json --sample-interval 7 > "$tmp/s.json"; rc=$?
check "speed json exits 0" [ "$rc" -eq 0 ]
check "speed json keys" py '
import json, sys
d = json.load(open(sys.argv[1]))
keys = {"max_speed_mps", "max_speed_station_m", "finish_time_s", "stopped_at_m", "max_g_load",
        "max_g_load_station_m", "min_normal_g", "min_normal_station_m", "lift_off", "lift_off_station_m",
        "parameters", "stations", "sections"}
assert set(d) == keys, set(d) ^ keys
assert d["lift_off"] is False and d["lift_off_station_m"] is None and d["min_normal_g"] > 0
st = d["stations"]
assert all(set(s) == {"station_m", "speed_mps", "time_s", "g_load", "normal_g"} for s in st)
xs = [s["station_m"] for s in st]
assert xs[0] == 0 and xs[-1] == 1350 and len(xs) == 1350 // 7 + 2, (xs[:3], xs[-2:], len(xs))
assert all(abs(x - 7 * i) < 1e-9 for i, x in enumerate(xs[:-1]))
assert d["max_speed_mps"] >= max(s["speed_mps"] for s in st)
assert d["max_g_load"] >= max(s["g_load"] for s in st)
assert d["stopped_at_m"] is None and d["finish_time_s"] > 0
assert d["parameters"]["friction"] == 0.0033 and d["parameters"]["drag_area_m2"] == 0.06
assert d["parameters"]["mass_kg"] == 110
assert len(d["sections"]) == 8
assert all(set(s) == {"id", "station_m", "predicted_speed_mps", "g_load"} for s in d["sections"])
' "$tmp/s.json"

"$BIN" speed $T --format csv > "$tmp/s.csv"; rc=$?
check "speed csv exits 0" [ "$rc" -eq 0 ]
check "speed csv header" [ "$(head -n 1 "$tmp/s.csv")" = "station_m,speed_mps,time_s,g_load,normal_g" ]
check "speed csv: one row per 5 m sample" [ "$(wc -l < "$tmp/s.csv")" -eq 272 ]
"$BIN" speed $T > "$tmp/s.txt"; rc=$?
check "speed text exits 0" [ "$rc" -eq 0 ]
check "speed text names the maximum" grep -q "^max speed: " "$tmp/s.txt"
check "speed text lists the sections" grep -q "t2-apex-inside" "$tmp/s.txt"

"$BIN" speed $T --friction 0.02 --format json > "$tmp/slow.json"
check "--friction overrides the speed_model (slower)" py '
import json, sys
a = json.load(open(sys.argv[1])); b = json.load(open(sys.argv[1].replace("slow", "s")))
assert a["parameters"]["friction"] == 0.02 and a["max_speed_mps"] < b["max_speed_mps"]
' "$tmp/slow.json"

"$BIN" speed tests/data/speed/stops.yaml --format json > "$tmp/stop.json"; rc=$?
check "a sled that stops is a result (exit 0)" [ "$rc" -eq 0 ]
check "stopped_at_m set, finish null, sections beyond null" py '
import json, sys
d = json.load(open(sys.argv[1]))
assert d["finish_time_s"] is None and 210 < d["stopped_at_m"] < 500
assert d["stations"][-1]["speed_mps"] == 0 and abs(d["stations"][-1]["station_m"] - d["stopped_at_m"]) < 1e-9
s = {x["id"]: x for x in d["sections"]}
assert s["early"]["predicted_speed_mps"] > 0 and s["beyond"]["predicted_speed_mps"] is None
' "$tmp/stop.json"

"$BIN" calibrate $T --format json > "$tmp/c.json"; rc=$?
check "calibrate json exits 0" [ "$rc" -eq 0 ]
check "calibrate json keys" py '
import json, sys
d = json.load(open(sys.argv[1]))
keys = {"friction", "friction_stderr", "drag_area_m2", "drag_area_stderr_m2", "rms_residual_s", "residuals",
        "max_speed_mps", "max_speed_stderr_mps", "max_speed_station_m", "last_split_m", "max_speed_extrapolated",
        "degrees_of_freedom", "t95", "predictions"}
assert set(d) == keys, set(d) ^ keys
assert d["degrees_of_freedom"] == 6 and d["t95"] == 2.446912 and d["max_speed_extrapolated"] is False
assert d["predictions"] <= 25
assert len(d["residuals"]) == 8
assert all(set(r) == {"station_m", "measured_s", "predicted_s"} for r in d["residuals"])
assert abs(d["friction"] - 0.0045) <= d["friction_stderr"] and abs(d["drag_area_m2"] - 0.085) <= d["drag_area_stderr_m2"]
' "$tmp/c.json"
"$BIN" calibrate $T --friction 0.0045 > "$tmp/c.txt"; rc=$?
check "calibrate with friction fixed exits 0" [ "$rc" -eq 0 ]
check "calibrate text: friction fixed" grep -q "friction 0.0045" "$tmp/c.txt"

"$BIN" calibrate tests/data/speed/too-fast-splits.yaml > "$tmp/out" 2> "$tmp/err"; rc=$?
check "non-converging fit exits 3" [ "$rc" -eq 3 ]
check "non-converging fit says why" grep -q "bound 0" "$tmp/err"
check "non-converging fit: stdout empty" [ ! -s "$tmp/out" ]

for cmd in speed calibrate; do
  "$BIN" $cmd tracks/whistler-2010.yaml > "$tmp/out" 2> "$tmp/err"; rc=$?
  check "$cmd without centreline exits 2" [ "$rc" -eq 2 ]
  check "$cmd without centreline names the track" grep -q "track 'Whistler Sliding Centre' has no centreline" "$tmp/err"
  check "$cmd without centreline: stdout empty" [ ! -s "$tmp/out" ]
  "$BIN" $cmd tests/data/bad/track-timing.yaml > "$tmp/out" 2> "$tmp/err"; rc=$?
  check "$cmd on a bad file exits 2" [ "$rc" -eq 2 ]
  check "$cmd on a bad file: located message" grep -q "track-timing.yaml:8:15: error: /timing/1/station" "$tmp/err"
done
"$BIN" calibrate tests/data/speed/stops.yaml > "$tmp/out" 2> "$tmp/err"; rc=$?
check "calibrate without timing exits 2" [ "$rc" -eq 2 ]
check "calibrate without timing says so" grep -q "no timing splits" "$tmp/err"
"$BIN" speed $T --sample-interval 0 > "$tmp/out" 2>&1; rc=$?
check "--sample-interval 0 exits 2" [ "$rc" -eq 2 ]

# --- the audit under rules/homologation.yaml ---------------------------------
# The example under the homologation rules (its track flags and predicted speed,
# the speed and load in every report format) is checked in tests/cli_ride_audit.sh,
# on the one audit of it that suite makes for both (~11 s of CPU each).
"$BIN" audit tracks/whistler-2010.yaml --rules rules/homologation.yaml > "$tmp/out" 2> "$tmp/err"; rc=$?
check "predicted basis without centreline exits 2" [ "$rc" -eq 2 ]
check "predicted basis without centreline names the track" grep -q "track 'Whistler Sliding Centre' has no centreline" "$tmp/err"
check "predicted basis without centreline: stdout empty" [ ! -s "$tmp/out" ]
mkdir -p "$tmp/md"
"$BIN" audit tracks/whistler-2010.yaml --format html -o "$tmp/w.html"
check "html without centreline: no speed figure" sh -c "! grep -q 'centreline' '$tmp/w.html'"

# --- issue 17: lift-off on a crest --------------------------------------------
D=tests/data/speed
"$BIN" speed $D/crest-lift-off.yaml --format json > "$tmp/lo.json"; rc=$?
check "lift-off: speed exits 0" [ "$rc" -eq 0 ]
check "lift-off: signed normal component, LIFT_OFF at 220 m, load on the ice only" py '
import json, sys
d = json.load(open(sys.argv[1]))
assert d["lift_off"] is True and abs(d["lift_off_station_m"] - 220) < 1e-6, d["lift_off_station_m"]
assert -9.7 < d["min_normal_g"] < -9.5 and abs(d["min_normal_station_m"] - 220) < 1e-6
assert 4.2 < d["max_g_load"] < 4.25 and 200 < d["max_g_load_station_m"] < 210, d["max_g_load"]
assert min(s["normal_g"] for s in d["stations"]) < 0
' "$tmp/lo.json"
"$BIN" speed $D/crest-lift-off.yaml > "$tmp/lo.txt"
check "lift-off: speed text names it" grep -q "^LIFT_OFF at station 220.0 m" "$tmp/lo.txt"
"$BIN" audit $D/crest-lift-off.yaml --rules $D/predicted-rules.yaml --format json -o "$tmp/lo-a.json"; rc=$?
check "lift-off: the audit fails the track" [ "$rc" -eq 1 ]
check "lift-off: audit flags LIFT_OFF, not G_LOAD_EXCEEDED" py '
import json, sys
t = json.load(open(sys.argv[1]))["tracks"][0]
assert "LIFT_OFF" in t["flags"] and "G_LOAD_EXCEEDED" not in t["flags"], t["flags"]
sp = t["speed_prediction"]
assert sp["lift_off"] is True and abs(sp["lift_off_station_m"] - 220) < 1e-6 and sp["min_normal_g"] < -9
' "$tmp/lo-a.json"
"$BIN" audit $D/crest-lift-off.yaml --rules $D/predicted-rules.yaml > "$tmp/lo-a.txt"
check "lift-off: audit text" grep -q "LIFT_OFF at station 220.0 m" "$tmp/lo-a.txt"
"$BIN" audit $D/crest-lift-off.yaml --rules $D/predicted-rules.yaml --format md -o "$tmp/md/lo.md"
check "lift-off: audit md" grep -q "LIFT_OFF.* at station 220.0 m" "$tmp/md/lo.md"

# --- issue 17: the load before a stop ------------------------------------------
"$BIN" speed $D/stop-load.yaml --sample-interval 10 --format json > "$tmp/sl.json"
check "stop: the maximum load is at the stop, above the section's" py '
import json, sys
d = json.load(open(sys.argv[1]))
assert d["stopped_at_m"] is not None and abs(d["max_g_load_station_m"] - d["stopped_at_m"]) < 1e-6
assert d["max_g_load"] >= max(s["g_load"] for s in d["stations"]) >= d["sections"][0]["g_load"] > 0.95
' "$tmp/sl.json"

# --- issue 17: a start speed below the stopping speed --------------------------
for cmd in validate speed audit; do
  "$BIN" $cmd $D/start-too-slow.yaml > "$tmp/out" 2> "$tmp/err"; rc=$?
  check "start_speed 0.005: $cmd exits 2" [ "$rc" -eq 2 ]
  check "start_speed 0.005: $cmd located" grep -q "start-too-slow.yaml:5:16: error: /centreline/start_speed: must be > 0.01" "$tmp/err"
  check "start_speed 0.005: $cmd stdout empty" [ ! -s "$tmp/out" ]
done

# --- issue 17: calibration on 2 splits in every report --------------------------
"$BIN" calibrate $D/two-splits.yaml > "$tmp/c2.txt"
check "2 splits: calibrate says n/a and why" grep -q "no standard errors: 2 splits fit 2 parameters exactly" "$tmp/c2.txt"
for fmt in text md html json; do
  "$BIN" audit $D/two-splits.yaml --rules $D/predicted-rules.yaml --format $fmt -o "$tmp/md/c2.$fmt"
  lacks "$tmp/md/c2.$fmt" "nan"
  [ $fmt = json ] || has "$tmp/md/c2.$fmt" "no standard errors: 2 splits fit 2 parameters exactly"
  [ $fmt = json ] || has "$tmp/md/c2.$fmt" "n/a"
done
check "2 splits: json stderrs null, 0 degrees of freedom" py '
import json, sys
c = json.load(open(sys.argv[1]))["tracks"][0]["speed_prediction"]["calibration"]
assert c["friction_stderr"] is None and c["drag_area_stderr_m2"] is None and c["max_speed_stderr_mps"] is None
assert c["degrees_of_freedom"] == 0 and c["t95"] is None
' "$tmp/md/c2.json"

# --- issue 20: 1 degree of freedom, splits only near the start -------------------
"$BIN" calibrate $D/early-splits.yaml > "$tmp/c3.txt"
has "$tmp/c3.txt" "on 1 degree of freedom: the 95% interval is +- 12.7 standard errors (Student's t)"
has "$tmp/c3.txt" "beyond the last split (400.0 m): it is extrapolated"
"$BIN" audit $D/early-splits.yaml --rules $D/predicted-rules.yaml --format md -o "$tmp/md/c3.md"
has "$tmp/md/c3.md" "12.7 standard errors"
has "$tmp/md/c3.md" "beyond the last split (400.0 m)"

# --- issue 17: splits that no parameters fit, in calibrate and in an audit -------
"$BIN" calibrate $D/too-slow-splits.yaml > "$tmp/out" 2> "$tmp/err"; rc=$?
check "too slow splits: exit 3" [ "$rc" -eq 3 ]
has "$tmp/err" "no friction within [0, 0.1] and drag area within [0, 2] m^2 fit these splits"
has "$tmp/err" "rms residual"
lacks "$tmp/err" "Jacobian"
"$BIN" audit $D/too-slow-splits.yaml --rules $D/predicted-rules.yaml > "$tmp/ts.txt"; rc=$?
check "a failed calibration does not stop the audit (exit 1: sections fail)" [ "$rc" -eq 1 ]
has "$tmp/ts.txt" "calibration: failed: no friction within [0, 0.1] and drag area within [0, 2] m^2 fit these splits"
"$BIN" audit $D/too-slow-splits.yaml --rules $D/predicted-rules.yaml --format json -o "$tmp/ts.json"
check "a failed calibration in the audit's json" py '
import json, sys
c = json.load(open(sys.argv[1]))["tracks"][0]["speed_prediction"]["calibration"]
assert "fit these splits" in c["error"] and "rms residual" in c["error"], c
' "$tmp/ts.json"

# --- issue 17: terminal safety of names and ids in speed, calibrate and the audit text
esc=$(printf '\033')
{ printf 'name: "evil\\e]0;pwned\\a"\n'
  sed -n '/^centreline:/,$p' tests/data/speed/two-splits.yaml |
    sed 's/id: t2-apex-inside/id: "x\\u00e9\\u00e9\\u00e9\\u00e9\\u00e9\\u00e9\\u00e9\\u00e9\\u00e9\\u00e9\\u00e9\\u00e9\\u00e9\\u00e9\\u00e9\\u00e9\\u00e9\\u00e9\\u00e9\\u00e9\\u00e9\\u00e9\\u00e9\\e[2J"/'
} > "$tmp/evil.yaml"
"$BIN" speed "$tmp/evil.yaml" > "$tmp/evil-s.txt"; rc=$?
check "escapes: speed exits 0" [ "$rc" -eq 0 ]
"$BIN" calibrate "$tmp/evil.yaml" > "$tmp/evil-c.txt"
"$BIN" audit "$tmp/evil.yaml" --rules $D/predicted-rules.yaml > "$tmp/evil-a.txt"
for f in evil-s evil-c evil-a; do
  check "escapes: no raw ESC in $f" sh -c "! grep -q '$esc' '$tmp/$f.txt'"
done
has "$tmp/evil-s.txt" 'track: evil\e]0;pwned\x07'
has "$tmp/evil-c.txt" 'track: evil\e]0;pwned\x07'
has "$tmp/evil-a.txt" '\e[2J | 625.0 |'
check "escapes: speed cuts a long id between characters (valid UTF-8)" python3 -c '
import sys; open(sys.argv[1], "rb").read().decode("utf-8")' "$tmp/evil-s.txt"

finish cli_speed
