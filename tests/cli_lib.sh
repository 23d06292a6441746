# cli_lib.sh - what every tests/cli_*.sh shares.  Source it first:
#     . tests/cli_lib.sh
# It gives BIN (the program, as an absolute path), tmp (a fresh directory,
# removed at exit), the pass/fail tally and:
#   ok                      count a pass
#   ko MESSAGE              count a failure and say why
#   check DESC CMD [ARG..]  run CMD: pass if it succeeds, else ko DESC
#   has FILE TEXT           pass if FILE contains TEXT (fixed string)
#   lacks FILE TEXT         pass if FILE does not contain TEXT (any case)
#   finish NAME             print "NAME: N passed, N failed"; the script's status
BIN=${BIN:-build/trackaudit}
case $BIN in /*) ;; *) BIN=$(pwd)/$BIN ;; esac
pass=0; fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
ok() { pass=$((pass + 1)); }
ko() { fail=$((fail + 1)); echo "FAIL: $*"; }
check() { desc=$1; shift; if "$@"; then ok; else ko "$desc"; fi; }
has() { if grep -qF -- "$2" "$1"; then ok; else ko "$1 lacks: $2"; fi; }
lacks() { if grep -qiF -- "$2" "$1"; then ko "$1 contains: $2"; else ok; fi; }
finish() { echo "$1: $pass passed, $fail failed"; [ "$fail" -eq 0 ]; }
