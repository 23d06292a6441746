#!/bin/sh
# The test runner.  Three ways to call it:
#
#   run_all.sh PROGRAM...        run each cmocka program given, then the
#                                command-line suites (every tests/cli_*.sh but
#                                the helper library cli_lib.sh, or the list in
#                                $SUITES), one after the other
#   run_all.sh --one NAME DIR    run one item (NAME: test_ride for
#                                $BUILD/tests/test_ride, cli_edges for
#                                tests/cli_edges.sh), its output into
#                                DIR/NAME.log, "STATUS SECONDS CPU" into
#                                DIR/NAME.rc (wall time, then user + sys of the
#                                item and its children); print one line: the
#                                verdict and both times
#   run_all.sh --summary DIR NAME...  the items' verdicts, the output of each
#                                one that failed or skipped, and the closing line
#
# `make check` runs --one for every item (in parallel under make -j2) and then
# --summary.  Each item's time is printed, the closing line is "suites: N
# passed, N failed, N skipped" (suites, not assertions).  A suite that exits 77
# was skipped (it said why); exit non-zero if any failed.
BUILD=${BUILD:-build}

now() { date +%s.%N; }
# cpu_of FILE: the user + sys seconds of the children, from the output of
# `times` saved in FILE (its second line: "XmY.YYs XmZ.ZZs")
cpu_of() {
  awk 'NR == 2 { c = 0; for (i = 1; i <= 2; i++) { split($i, a, "m"); sub("s", "", a[2]); c += a[1] * 60 + a[2] }
    printf "%.1f", c }' "$1"
}
secs() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f", b - a }'; }

# run_item NAME: run it, output on stdout, status as its own
run_item() {
  case $1 in
    cli_*) sh "tests/$1.sh" ;;
    *) "$BUILD/tests/$1" ;;
  esac
}

verdict() {
  case $1 in 0) echo ok ;; 77) echo SKIPPED ;; *) echo FAILED ;; esac
}

case ${1:-} in
--one)
  name=$2; dir=$3
  t0=$(now)
  run_item "$name" >"$dir/$name.log" 2>&1; rc=$?
  times >"$dir/$name.times" # this shell ran nothing before but date and awk
  t=$(secs "$t0" "$(now)")
  c=$(cpu_of "$dir/$name.times"); rm -f "$dir/$name.times"
  echo "$rc $t $c" >"$dir/$name.rc"
  printf '%-8s %-28s %6s s  (cpu %5s s)\n' "$(verdict $rc)" "$name" "$t" "$c"
  exit 0 ;;
--summary)
  dir=$2; shift 2
  passed=0; failed=0; skipped=0; total=0; cpu=0
  for name in "$@"; do
    if [ -f "$dir/$name.rc" ]; then read -r rc t c <"$dir/$name.rc"; else rc=1; t=0; c=0; echo "(no result)" >>"$dir/$name.log"; fi
    total=$(awk -v a="$total" -v b="$t" 'BEGIN { print a + b }')
    cpu=$(awk -v a="$cpu" -v b="${c:-0}" 'BEGIN { print a + b }')
    case $rc in
      0) passed=$((passed + 1)) ;;
      77) skipped=$((skipped + 1)); echo "SKIPPED: $name ($t s):"; grep -i 'skipped' "$dir/$name.log" | sed 's/^/  /' ;;
      *) failed=$((failed + 1)); echo "FAILED: $name ($t s), its output ($dir/$name.log):"; sed 's/^/  /' "$dir/$name.log" ;;
    esac
  done
  echo "suites: $passed passed, $failed failed, $skipped skipped ($total s of test time, $cpu s of CPU)"
  [ "$failed" -eq 0 ] ;;
*)
  passed=0; failed=0; skipped=0
  for t in "$@"; do
    t0=$(now)
    if "$t"; then passed=$((passed + 1)); v=ok; else failed=$((failed + 1)); v=FAILED; echo "FAILED: $t"; fi
    echo "time: $t: $(secs "$t0" "$(now)") s ($v)"
  done
  for s in ${SUITES:-tests/cli_*.sh}; do
    [ -f "$s" ] || { [ -n "${SUITES:-}" ] && { failed=$((failed + 1)); echo "FAILED: $s: no such suite"; }; continue; }
    [ "$s" = tests/cli_lib.sh ] && continue # sourced by the suites, not one itself
    t0=$(now)
    sh "$s"; rc=$?
    echo "time: $s: $(secs "$t0" "$(now)") s ($(verdict $rc))"
    case $rc in
      0) passed=$((passed + 1)) ;;
      77) skipped=$((skipped + 1)); echo "SKIPPED: $s" ;;
      *) failed=$((failed + 1)); echo "FAILED: $s" ;;
    esac
  done
  echo "suites: $passed passed, $failed failed, $skipped skipped"
  [ "$failed" -eq 0 ] ;;
esac
