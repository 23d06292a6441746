/*
 * ta_solver.h - the numerical methods and budgets the audit uses, named once
 * so that reports can state them (the audit trail) without copying literals.
 *
 * The integrator's tolerances and step bound are not here: they live in
 * ta_sim_settings (ta_sim_settings_defaults), and the critical-angle scan step
 * and x tolerance in ta_search.h (TA_SCAN_STEP_DEG, TA_ANGLE_XTOL_DEG).
 *
 * Internal to the library (src/): not installed, not part of the API of
 * include/trackaudit.h.
 */
#ifndef TA_SOLVER_H
#define TA_SOLVER_H

/* contact phase (src/dynamics/sim.c on the engine of src/dynamics/ensemble.c) */
#define TA_SIM_METHOD "SUNDIALS CVODE, Adams-Moulton, fixed-point nonlinear solver, ensembles of up to 64 trajectories, contact events located on the dense output"

/* contact phase on a level floor without friction, when the settings ask
 * for it (ta_sim_settings.level_floor_reduction; src/dynamics/level_floor.c) */
#define TA_LEVEL_FLOOR_METHOD "the level-floor reduction (conserved angular momentum and energy, doc/physics.md sections 4 and 8): release at the first root of N or F on the surface, by a scan of 64 points per fillet radius and Brent's method; contact time and path by Gauss-Legendre quadrature"

/* critical angle (src/audit/angle_search.c) */
#define TA_CRITICAL_METHOD "NLopt LN_COBYLA"
#define TA_CRITICAL_MAX_EVALS 500      /* COBYLA evaluation budget inside the bracket */

/* worst angle over the envelope (src/audit/angle_search.c) */
#define TA_ENVELOPE_METHOD "NLopt LN_BOBYQA"
#define TA_ENVELOPE_MAX_EVALS 200      /* BOBYQA polish budget around the scan's best cell */

/* worst case over the tolerance box (src/audit/worst_case.c) */
#define TA_WC_GLOBAL_METHOD "DIRECT-L (Gablonsky and Kelley; each iteration's points as one batch)"
#define TA_WC_DIRECT_EVALS 300         /* DIRECT-L evaluation budget */
#define TA_WC_POLISH_METHOD "NLopt LN_BOBYQA"
#define TA_WC_POLISH_EVALS 120         /* BOBYQA polish budget from the best point */
#define TA_WC_XTOL_REL 1e-10           /* relative x tolerance of the polish (DIRECT-L runs its budget) */

#endif
