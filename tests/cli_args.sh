#!/bin/sh
# Bad command-line arguments: each case must exit 2,
# print nothing on stdout, and print one line on stderr that names the option
# and the allowed range.  Oracle: the option table in src/cli/cmd_physics.c.
. tests/cli_lib.sh
out=$tmp/out; err=$tmp/err

# bad DESCRIPTION EXPECTED-STDERR-SUBSTRING ARGS...
bad() {
  desc=$1; want=$2; shift 2
  "$BIN" "$@" >"$out" 2>"$err"; rc=$?
  lines=$(wc -l <"$err")
  if [ "$rc" -eq 2 ] && [ ! -s "$out" ] && [ "$lines" -eq 1 ] && grep -qF -- "$want" "$err"; then
    pass=$((pass + 1))
  else
    fail=$((fail + 1))
    echo "FAIL: $desc: rc=$rc stdout=$(wc -c <"$out")B stderr lines=$lines: $(cat "$err")"
    echo "      expected stderr to contain: $want"
  fi
}

# good DESCRIPTION EXPECTED-STDOUT-SUBSTRING ARGS...
good() {
  desc=$1; want=$2; shift 2
  "$BIN" "$@" >"$out" 2>"$err"; rc=$?
  if [ "$rc" -eq 0 ] && grep -qF -- "$want" "$out" && [ ! -s "$err" ]; then
    pass=$((pass + 1))
  else
    fail=$((fail + 1))
    echo "FAIL: $desc: rc=$rc: $(head -c 300 "$out") $(cat "$err")"
  fi
}

P="--turn-radius 38 --fillet-radius 0.125 --speed 39.81"

bad "missing angle"        "missing required option --angle (>= 0.001 and < 90 deg)"  simulate $P
bad "missing speed"        "missing required option --speed (> 0 and <= 100 m/s)" simulate --turn-radius 38 --fillet-radius 0.125 --angle 8
bad "missing turn radius"  "missing required option --turn-radius"               simulate --fillet-radius 0.125 --speed 39.81 --angle 8
bad "unknown option"       "unknown option '--sped'; did you mean '--speed'?"    simulate --turn-radius 38 --fillet-radius 0.125 --sped 39 --angle 8
bad "unknown option far"   "unknown option '--colour'"                           simulate $P --angle 8 --colour red
bad "non-numeric"          "--speed: expected a number (> 0 and <= 100 m/s), got 'fast'" simulate --turn-radius 38 --fillet-radius 0.125 --speed fast --angle 8
bad "trailing junk"        "--angle: expected a number (>= 0.001 and < 90 deg), got '8deg'" simulate $P --angle 8deg
bad "NaN"                  "--angle: must be a finite number (>= 0.001 and < 90 deg), got 'nan'" simulate $P --angle nan
bad "inf"                  "--speed: must be a finite number (> 0 and <= 100 m/s), got 'inf'" simulate --turn-radius 38 --fillet-radius 0.125 --speed inf --angle 8
bad "overflow"             "--speed: expected a number"                          simulate --turn-radius 38 --fillet-radius 0.125 --speed 1e999 --angle 8
bad "negative radius"      "--turn-radius: must be > 0 and <= 10000 m (got -38)" simulate --turn-radius -38 --fillet-radius 0.125 --speed 39.81 --angle 8
bad "zero radius"          "--fillet-radius: must be >= 0.001 and <= 10000 m (got 0)" simulate --turn-radius 38 --fillet-radius 0 --speed 39.81 --angle 8
bad "fillet >= turn"       "--fillet-radius: must be > 0 m and smaller than --turn-radius 38 m (got 40)" simulate --turn-radius 38 --fillet-radius 40 --speed 39.81 --angle 8
bad "fillet == turn"       "smaller than --turn-radius 38 m (got 38)"            simulate --turn-radius 38 --fillet-radius 38 --speed 39.81 --angle 8
bad "angle 0"              "--angle: must be >= 0.001 and < 90 deg (got 0)"           simulate $P --angle 0
bad "angle 90"             "--angle: must be >= 0.001 and < 90 deg (got 90)"          simulate $P --angle 90
bad "angle negative"       "--angle: must be >= 0.001 and < 90 deg (got -5)"          simulate $P --angle -5
bad "speed 0"              "--speed: must be > 0 and <= 100 m/s (got 0)"         simulate --turn-radius 38 --fillet-radius 0.125 --speed 0 --angle 8
bad "speed negative"       "--speed: must be > 0 and <= 100 m/s (got -3)"        simulate --turn-radius 38 --fillet-radius 0.125 --speed -3 --angle 8
bad "speed above 100"      "--speed: must be > 0 and <= 100 m/s (got 120)"       simulate --turn-radius 38 --fillet-radius 0.125 --speed 120 --angle 8
bad "slope out of range"   "--slope: must be >= -0.5 and <= 0.5 rad (got 0.9)"   simulate $P --angle 8 --slope 0.9
bad "friction negative"    "--friction: must be >= 0 and <= 0.5 (got -0.1)"     simulate $P --angle 8 --friction -0.1
bad "bad format"           "--format: must be one of text|json|csv (got 'xml')"  simulate $P --angle 8 --format xml
bad "missing value"        "--angle: missing value"                              simulate $P --angle
bad "repeated option"      "--angle: given more than once"                       simulate $P --angle 8 --angle 9
bad "stray argument"       "unexpected argument 'extra'"                         simulate $P --angle 8 extra
bad "steps 0"              "--steps: must be an integer >= 1 and <= 100000 (got 0)" sweep $P --steps 0
bad "steps fraction"       "--steps: must be an integer >= 1 and <= 100000 (got 2.5)" sweep $P --steps 2.5
bad "steps negative"       "--steps: must be an integer >= 1 and <= 100000 (got -4)" sweep $P --steps -4
bad "sweep reversed"       "--to: must be >= --from 5 deg (got 2)"               sweep $P --from 5 --to 2
bad "sweep angle 95"       "--to: must be >= 0.001 and < 90 deg (got 95)"             sweep $P --to 95
bad "critical no wall"     "missing required option --wall-height (> 0 and <= 100 m)" critical $P
bad "critical wall 0"      "--wall-height: must be > 0 and <= 100 m (got 0)"     critical $P --wall-height 0
bad "unknown command"      "unknown command 'simulat'"                           simulat $P
bad "audit bad option"     "unknown option '--rule'; did you mean '--rules'?"    audit --rule x.yaml
bad "audit bad format"     "--format: must be one of text|json|md|html|csv (got 'pdf')"   audit --format pdf
bad "audit scale"          "--speed-scale: must be >= 0.5 and <= 2 (got 3)"      audit --speed-scale 3

good "version"             "trackaudit "                                         --version
good "help"                "usage: trackaudit COMMAND"                           --help
good "simulate help"       "--fillet-radius"                                     simulate --help
good "sweep help"          "--steps"                                             sweep --help
good "critical help"       "--wall-height"                                       critical --help
good "audit help"          "--rules"                                             audit --help
good "simulate json"       '"event": "top_of_fillet"'                            simulate $P --angle 8 --format json
good "simulate eq syntax"  '"event": "top_of_fillet"'                            simulate --turn-radius=38 --fillet-radius=0.125 --speed=39.81 --angle=8 --format=json
good "simulate csv header" "t_s,u_rad,v_rad,x_m,y_m,z_m,speed_mps,vertical_speed_mps,normal_force_N" simulate $P --angle 8 --format csv
good "sweep csv header"    "angle_deg,event,contact_time_s"                      sweep $P --steps 3 --format csv
good "critical json"       '"critical_angle_deg": 7.89'                          critical $P --wall-height 1 --format json
good "critical none"       '"critical_angle_deg": null'                          critical $P --wall-height 90 --format json

finish cli_args
