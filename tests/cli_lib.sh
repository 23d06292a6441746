# cli_lib.sh - what every tests/cli_*.sh shares.  Source it first:
#     . tests/cli_lib.sh
# It gives BIN (the program, as an absolute path), tmp (a fresh directory,
# removed at exit), the pass/fail tally and:
#   ok                      count a pass
#   ko MESSAGE              count a failure and say why
#   check DESC CMD [ARG..]  run CMD: pass if it succeeds, else ko DESC
#   has FILE TEXT           pass if FILE contains TEXT (fixed string)
#   lacks FILE TEXT         pass if FILE does not contain TEXT (any case)
#   need TOOL [PACKAGE]     TOOL is on PATH: else a skip (say so, return 1; finish
#                           then exits 77), or a failure under CI=true
#   can DESC CMD [ARG..]    CMD runs (a probe, e.g. strace may trace): else as need
#   finish NAME             print "NAME: N passed, N failed"; the script's status:
#                           0, 1 on a failure, 77 when something was skipped
#   report_set DIR TRACK [OPTION...]  one audit, every report format (below)
#   full                    true under make check-full (TA_CHECK_FULL=1)
# A skip is for a machine without a tool; `make deps` (as root) installs every
# tool the suites need, and CI (CI=true) must run everything, so there it fails.
BIN=${BIN:-build/trackaudit}
case $BIN in /*) ;; *) BIN=$(pwd)/$BIN ;; esac
pass=0; fail=0; skips=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# python3 (the JSON and PNG checks) as the interpreter itself, found at the first
# call: a python3 on PATH that is a launcher (a pyenv shim is a bash script
# running `pyenv exec`) costs 0.3 s of CPU a call, the interpreter 0.05 s; the
# suites call it ~40 times (a call in a subshell finds it again)
python3() {
  if [ -z "${TA_PYTHON3:-}" ]; then
    TA_PYTHON3=$(command python3 -c 'import sys; print(sys.executable)' 2>/dev/null)
    [ -n "$TA_PYTHON3" ] && [ -x "$TA_PYTHON3" ] || TA_PYTHON3=python3
  fi
  if [ "$TA_PYTHON3" = python3 ]; then command python3 "$@"; else "$TA_PYTHON3" "$@"; fi
}
# report_set DIR TRACK [OPTION...]: one audit of TRACK writing every format, as
# `trackaudit audit` with no track argument does: TRACK copied to DIR/tracks/,
# the audit run from DIR with the OPTIONs (a --rules path absolute, or relative
# to DIR), its reports DIR/out/NAME.{txt,json,md,html,csv} and the Markdown's figures
# DIR/out/NAME-*.svg, its stdout and stderr DIR/stdout and DIR/stderr; the
# audit's status.  One audit instead of one per format (a homologation audit of
# the example is ~11 s of CPU); each report is the bytes of `audit TRACK
# --format F -o FILE` run from DIR (but the Markdown's figure names, from FILE),
# which the suites check under make check-full.
report_set() {
  rs_dir=$1; rs_track=$2; shift 2
  mkdir -p "$rs_dir/tracks" && cp "$rs_track" "$rs_dir/tracks/" || return 2
  (cd "$rs_dir" && "$BIN" audit --quiet --reports-dir out "$@") >"$rs_dir/stdout" 2>"$rs_dir/stderr"
}
# full: true under make check-full (TA_CHECK_FULL=1), where every case runs
full() { [ "${TA_CHECK_FULL:-0}" = 1 ]; }
ok() { pass=$((pass + 1)); }
ko() { fail=$((fail + 1)); echo "FAIL: $*"; }
check() { desc=$1; shift; if "$@"; then ok; else ko "$desc"; fi; }
has() { if grep -qF -- "$2" "$1"; then ok; else ko "$1 lacks: $2"; fi; }
lacks() { if grep -qiF -- "$2" "$1"; then ko "$1 contains: $2"; else ok; fi; }
lacking() {
  if [ "${CI:-}" = true ]; then ko "$1 (CI=true: nothing may be skipped; as root: make deps)"
  else skips=$((skips + 1)); echo "SKIPPED: $1 (as root: make deps, or apt-get install $2)"; fi
  return 1
}
need() { (unset -f "$1" 2>/dev/null; command -v "$1") >/dev/null 2>&1 || lacking "$1 is missing" "${2:-$1}"; } # not a function's name
can() { desc=$1; shift; "$@" >/dev/null 2>&1 || lacking "$desc" "$1"; }
finish() {
  if [ "$skips" -gt 0 ]; then echo "$1: $pass passed, $fail failed, $skips skipped"
  else echo "$1: $pass passed, $fail failed"; fi
  [ "$fail" -eq 0 ] || return 1
  [ "$skips" -eq 0 ] || return 77
}
