#!/bin/sh
# The audit with computed entry angles (issue 16) on the command line:
#   - rules/homologation.yaml (entry_angles: computed) on the example design:
#     every section with a station has a computed_entry with the keys;
#     a reached one is simulated at its contact's speed and angle; one not
#     reached passes with NOT_REACHED; the reports are byte-identical for
#     --jobs 1 and 2; the HTML and Markdown reports hold the ride's figures;
#   - under rules/containment.yaml (stated) every computed_entry is null;
#   - input errors, exit 2, nothing written: a track without cross-sections
#     (names the track and centreline.cross_sections), a section at a station
#     in a straight without side (file:line:col of the section, names the key).
. tests/cli_lib.sh
T=tracks/example-design.yaml
H=rules/homologation.yaml
py() { python3 -c "$@"; }

# --- computed entry angles on the example -------------------------------------
"$BIN" audit $T --rules $H --format json --jobs 1 -o "$tmp/h1.json"; rc=$?
check "homologation audit of the example exits 1 (it fails)" [ "$rc" -eq 1 ]
"$BIN" audit $T --rules $H --format json --jobs 2 -o "$tmp/h2.json"
check "--jobs 1 and 2 give the same report" cmp -s "$tmp/h1.json" "$tmp/h2.json"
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

"$BIN" audit $T --rules $H --format text > "$tmp/h.txt"
has "$tmp/h.txt" "computed  critical  margin"
has "$tmp/h.txt" "the ride over the track surface"
"$BIN" audit $T --rules $H --format html -o "$tmp/h.html"
for k in plan walls entry; do has "$tmp/h.html" "id=\"c1-$k-title\""; done
has "$tmp/h.html" "computed entry angle (deg)"
mkdir -p "$tmp/md"
"$BIN" audit $T --rules $H --format md -o "$tmp/md/h.md"
for k in plan walls entry; do
  check "md: $k figure linked and written" sh -c "grep -q '(h-1-centreline-$k.svg)' '$tmp/md/h.md' && [ -s '$tmp/md/h-1-centreline-$k.svg' ]"
done
has "$tmp/md/h.md" "| margin (deg) |"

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
check "the same track under stated rules audits (exit 0 or 1)" [ "$rc" -le 1 ]

finish cli_ride_audit
