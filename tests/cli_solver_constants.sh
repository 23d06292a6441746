#!/bin/sh
# The solver budgets the reports state (include/ta_solver.h) are the ones the
# audit uses.  src/audit/angle_search.c and worst_case.c still spell them as
# literals; this compares the two until those files use the constants.
pass=0; fail=0
hdr=include/ta_solver.h
val() { sed -n "s/^#define $1 *\([0-9.e+-]*\).*/\1/p" "$2" | head -1; }
check() { # DESCRIPTION HEADER-VALUE SOURCE-VALUE
  if [ -n "$2" ] && [ "$2" = "$3" ]; then pass=$((pass + 1)); else
    fail=$((fail + 1)); echo "FAIL: $1: ta_solver.h says '$2', the source '$3'"; fi
}
check "DIRECT_L budget" "$(val TA_WC_DIRECT_EVALS $hdr)" "$(val WC_DIRECT_EVALS src/audit/worst_case.c)"
check "BOBYQA polish budget" "$(val TA_WC_POLISH_EVALS $hdr)" "$(val WC_POLISH_EVALS src/audit/worst_case.c)"
check "worst-case xtol_rel" "$(val TA_WC_XTOL_REL $hdr)" \
  "$(sed -n 's/.*nlopt_set_xtol_rel(opt, \([0-9.e+-]*\)).*/\1/p' src/audit/worst_case.c | head -1)"
check "worst-case methods" "NLOPT_GN_DIRECT_L NLOPT_LN_BOBYQA" \
  "$(grep -o 'run_nlopt(&c, NLOPT_[A-Z_]*' src/audit/worst_case.c | sed 's/.*, //' | tr '\n' ' ' | sed 's/ $//')"
# angle_search.c: COBYLA first (critical angle), BOBYQA second (envelope)
evals=$(sed -n 's/.*nlopt_set_maxeval(opt, \([0-9]*\)).*/\1/p' src/audit/angle_search.c | tr '\n' ' ')
check "critical-angle budget" "$(val TA_CRITICAL_MAX_EVALS $hdr)" "$(echo $evals | cut -d' ' -f1)"
check "envelope budget" "$(val TA_ENVELOPE_MAX_EVALS $hdr)" "$(echo $evals | cut -d' ' -f2)"
check "angle-search methods" "NLOPT_LN_COBYLA NLOPT_LN_BOBYQA" \
  "$(grep -o 'nlopt_create(NLOPT_[A-Z_]*' src/audit/angle_search.c | sed 's/.*(//' | tr '\n' ' ' | sed 's/ $//')"
check "CVODE method" "CV_ADAMS" "$(grep -o 'CVodeCreate(CV_[A-Z]*' src/dynamics/sim.c | sed 's/.*(//')"
grep -q 'SUNNonlinSol_FixedPoint' src/dynamics/sim.c && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: sim.c no longer uses the fixed-point solver"; }
echo "cli_solver_constants: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
