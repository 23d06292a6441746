#!/bin/sh
# Robustness of the command line:
#  - no report ever contains nan or inf: simulate, sweep, critical, sensitivity
#    and audit --format json over inputs at the edges of their ranges; every run
#    either exits 0 with clean JSON or exits 2/3 with a message and no stdout;
#  - a numerical failure (the runner stopped by friction) is exit 3 with the reason, and an audit that fails at any
#    section writes no report, not even part of one;
#  - a --sample-interval so fine that the time history would not fit in
#    1e6 samples is refused (exit 2), not run for minutes;
#  - the loaders' limits: a file over 16 MiB (TA_MAX_FILE_BYTES) and a track
#    with more than 100000 sections (TA_MAX_SECTIONS) are refused, exit 2.
. tests/cli_lib.sh


# a JSON number that is not one: nan, -nan, inf, -inf, infinity (any case)
has_nonfinite() { grep -Eiq '(^|[^a-z_])-?(nan|inf(inity)?)([^a-z_]|$)' "$1"; }

clean_runs=0; error_runs=0
# run_json DESC ARGS...: exit 0 and finite JSON, or exit 2/3, a message, empty stdout
run_json() {
  desc=$1; shift
  "$BIN" "$@" --format json >"$tmp/out" 2>"$tmp/err"; rc=$?
  if [ "$rc" -eq 0 ] || [ "$rc" -eq 1 ]; then
    clean_runs=$((clean_runs + 1))
    if has_nonfinite "$tmp/out"; then ko "$desc: nan/inf in the JSON"; grep -Ein 'nan|inf' "$tmp/out" | head -3
    elif [ ! -s "$tmp/out" ]; then ko "$desc: exit $rc without output"
    else ok; fi
  elif [ "$rc" -eq 2 ] || [ "$rc" -eq 3 ]; then
    error_runs=$((error_runs + 1))
    if [ -s "$tmp/out" ]; then ko "$desc: exit $rc left output on stdout"
    elif [ ! -s "$tmp/err" ]; then ko "$desc: exit $rc without a message"
    else ok; fi
  else
    ko "$desc: exit $rc"; cat "$tmp/err"
  fi
}

# --- the engine commands at the edges ------------------------------------------
# turn radius, fillet radius, speed, slope, friction, entry angle
for case in "5 0.001 60 0.35 0 0.01" "5 4.99 1 -0.35 0.2 89.99" "500 0.001 1 0 0.2 45" \
            "500 499 60 0 0 89" "38 0.125 39.81 0 0 8" "38 0.125 60 -0.35 0.2 0.1" \
            "1000 1 60 0.35 0 12" "5 0.3 1 0.35 0.2 1" "500 0.3 60 -0.35 0 89.9"; do
  set -- $case
  phys="--turn-radius $1 --fillet-radius $2 --speed $3 --slope $4 --friction $5"
  run_json "simulate $case" simulate $phys --angle "$6"
  run_json "sweep $case" sweep $phys --from 0.01 --to "$6" --steps 7
  run_json "critical $case" critical $phys --wall-height 1
  run_json "sensitivity $case" sensitivity $phys --angle "$6"
done

# --- the audit over the bundled tracks and a track at the edges --------------------
cat >"$tmp/extreme.yaml" <<'YAML'
name: Extremes
speeds: {design_max: 60, measured_max: 60}
turns:
  - name: "X"
    sections:
      - {id: tight-tiny, turn_radius: 5, fillet_radius: 0.001, slope: 0.35, in_bend: true, exit_wall_height: 0.01, speed: 60}
      - {id: tight-big, turn_radius: 5, fillet_radius: 1.0, slope: -0.35, in_bend: true, exit_wall_height: 20, speed: 1}
      - {id: wide-tiny, turn_radius: 1000, fillet_radius: 0.001, slope: -0.35, in_bend: false, exit_wall_height: 0.5, speed: 60}
      - {id: wide-big, turn_radius: 1000, fillet_radius: 1.0, slope: 0.35, in_bend: true, exit_wall_height: 1, speed: 60,
         tolerances: {turn_radius: 10, fillet_radius: 0.5, slope: 0.1, exit_wall_height: 0.5, speed: 5}}
      - {id: square, turn_radius: 5, fillet_radius: 0, in_bend: true, exit_wall_height: 1, speed: 60}
YAML
cat >"$tmp/section-speeds.yaml" <<'YAML'
name: Section speeds, frictionless
speed: {basis: section}
entry_angle_deg: {min: 0.01, max: 89.99}
containment: {criterion: zenith, margin: 0.5}
fillets: {bend_inside_fillets: allowed}
YAML
for r in rules/containment.yaml rules/fibt-2007.yaml "$tmp/section-speeds.yaml"; do
  for t in tracks/*.yaml "$tmp/extreme.yaml"; do
    case $r in *section-speeds*) [ "$t" = "$tmp/extreme.yaml" ] || continue ;; esac
    run_json "audit $(basename "$t") under $(basename "$r")" audit "$t" --rules "$r"
  done
done
echo "cli_robust: $clean_runs runs gave a report, $error_runs were refused with exit 2 or 3"
check "most runs produced a report ($clean_runs clean, $error_runs refused)" [ "$clean_runs" -ge 40 ]

# --- numerical failures: exit 3 with the reason, nothing written ---------------------
"$BIN" simulate --turn-radius 500 --fillet-radius 0.3 --speed 1 --friction 0.2 --angle 45 >"$tmp/out" 2>"$tmp/err"
rc=$?
check "simulate: friction stops the runner: exit 3 (got $rc)" [ "$rc" -eq 3 ]
check "simulate: the reason is given" grep -q "stopped on the fillet" "$tmp/err"
check "simulate: nothing on stdout" [ ! -s "$tmp/out" ]
# (the time bound itself, 120 s of contact, is tested at the library level:
# tests/test_invariants.c, test_time_bound)
"$BIN" sweep --turn-radius 500 --fillet-radius 0.3 --speed 1 --friction 0.2 --from 0.5 --to 45 >"$tmp/out" 2>"$tmp/err"
rc=$?
check "sweep: exit 3 at the failing angle (got $rc)" [ "$rc" -eq 3 ]
check "sweep: no partial table" [ ! -s "$tmp/out" ]

"$BIN" simulate --turn-radius 38 --fillet-radius 0.125 --speed 40 --angle 8 --format csv --sample-interval 1e-9 \
  >"$tmp/out" 2>"$tmp/err"; rc=$?
check "simulate csv: more than 1e6 samples is refused, exit 2 (got $rc)" [ "$rc" -eq 2 ]
check "simulate csv: says to use a larger --sample-interval" grep -q "use a larger --sample-interval" "$tmp/err"
check "simulate csv: no partial time history" [ ! -s "$tmp/out" ]

cat >"$tmp/slow.yaml" <<'YAML'
name: Slow
turns:
  - name: "1"
    sections:
      - {id: fine, turn_radius: 38, fillet_radius: 0.125, in_bend: true, exit_wall_height: 1, speed: 40}
      - {id: crawl, turn_radius: 38, fillet_radius: 0.125, in_bend: true, exit_wall_height: 1, speed: 0.5}
YAML
cat >"$tmp/friction.yaml" <<'YAML'
name: Section speeds with ice friction
speed: {basis: section}
entry_angle_deg: {min: 0.5, max: 12}
containment: {criterion: zenith, margin: 0}
fillets: {bend_inside_fillets: allowed}
simulation: {friction: 0.2}
YAML
for fmt in json text md; do
  "$BIN" audit "$tmp/slow.yaml" --rules "$tmp/friction.yaml" --format $fmt -o "$tmp/report.$fmt" \
    >"$tmp/out" 2>"$tmp/err"; rc=$?
  check "audit $fmt: a section that cannot be simulated: exit 3 (got $rc)" [ "$rc" -eq 3 ]
  check "audit $fmt: the message names the section" grep -q "section 'crawl'" "$tmp/err"
  check "audit $fmt: no report file" [ ! -e "$tmp/report.$fmt" ]
  "$BIN" audit "$tmp/slow.yaml" --rules "$tmp/friction.yaml" --format $fmt >"$tmp/out" 2>/dev/null
  check "audit $fmt to stdout: no partial report" [ ! -s "$tmp/out" ]
done
check "no temporary files left beside the report" [ -z "$(ls -A "$tmp" | grep -v -e '\.yaml$' -e '^out$' -e '^err$')" ]

# --- limits ---------------------------------------------------------------------------
truncate -s 16777217 "$tmp/huge.yaml"
"$BIN" validate "$tmp/huge.yaml" >"$tmp/out" 2>"$tmp/err"; rc=$?
check "a track file over 16 MiB: exit 2 (got $rc)" [ "$rc" -eq 2 ]
check "a track file over 16 MiB: says so" grep -q "too large (16777217 bytes; the limit is 16777216 bytes)" "$tmp/err"
"$BIN" audit "$tmp/huge.yaml" >"$tmp/out" 2>"$tmp/err"; rc=$?
check "audit of a file over 16 MiB: exit 2 (got $rc)" [ "$rc" -eq 2 ]
check "audit of a file over 16 MiB: no report" [ ! -s "$tmp/out" ]
rm -f "$tmp/huge.yaml"

awk 'BEGIN { print "name: Many"; print "turns:"; print "  - name: \"1\""; print "    sections:";
             for (i = 0; i <= 100000; i++)
               printf "      - {id: s%d, turn_radius: 38, fillet_radius: 0.1, in_bend: true, exit_wall_height: 1}\n", i }' \
  >"$tmp/many.yaml"
"$BIN" validate "$tmp/many.yaml" >"$tmp/out" 2>"$tmp/err"; rc=$?
check "100001 sections: exit 2 (got $rc)" [ "$rc" -eq 2 ]
check "100001 sections: says so" grep -q "too many sections (100001; the limit is 100000)" "$tmp/err"
rm -f "$tmp/many.yaml"

finish cli_robust
