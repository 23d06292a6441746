/*
 * ta_search.h - searches over the entry angle: the critical angle and the worst
 * case over an envelope.  Both are a deterministic coarse scan (h_z(gamma) need
 * not be monotonic, so the scan finds the first bracket or the best cell) and an
 * NLopt refinement inside the bracket, as the user asked.
 *
 * Critical angle: the smallest gamma in (0, max] with h_z(gamma) >= threshold.
 * The scan (step TA_SCAN_STEP_DEG, simulated in batches) brackets the first
 * crossing; NLopt LN_COBYLA
 * then minimises gamma subject to h_z(gamma) >= threshold inside the bracket, to
 * TA_ANGLE_XTOL_DEG.  The answer is checked: h_z >= threshold must hold there,
 * else bisection on the bracket replaces it (h_z can jump across the threshold).
 * Worst case: the scan's best cell, refined by NLopt
 * LN_BOBYQA maximising h_z within the neighbouring cells.
 */
#ifndef TA_SEARCH_H
#define TA_SEARCH_H

#include <stdbool.h>

#include "ta_sim.h"

#define TA_SCAN_STEP_DEG 0.25     /* coarse scan spacing */
#define TA_ANGLE_XTOL_DEG 1e-7    /* NLopt x tolerance on the angle */
#define TA_CRITICAL_MAX_DEG 30.0  /* the critical-angle search stops here, or at the envelope's top */

/* Upper end of the critical-angle search for an envelope reaching envelope_max_deg:
 * TA_CRITICAL_MAX_DEG, or the envelope's top when that is higher (a flight that
 * reaches the wall inside the envelope must have a critical angle). */
static inline double ta_critical_search_max_deg(double envelope_max_deg)
{
    return envelope_max_deg > TA_CRITICAL_MAX_DEG ? envelope_max_deg : TA_CRITICAL_MAX_DEG;
}

typedef struct {
    bool found;                 /* false: h_z stays below the threshold up to max_deg */
    double angle_deg;           /* the critical angle when found */
    double zenith_height_m;     /* h_z at that angle */
    long simulations;           /* simulations spent by the search */
    int nlopt_code;             /* NLopt's result code of the refinement (0 if none ran) */
    bool bisected;              /* COBYLA's answer failed the threshold check: bisection gave it */
    int warm_fallbacks;         /* ta_smallest_critical_angle: inputs whose warm start failed its check
                                   and were scanned from 0.01 deg (doc/physics.md section 12) */
} ta_critical;

typedef struct {
    double angle_deg;           /* where the largest h_z over the envelope occurs */
    ta_sim_result at_worst;     /* the simulation there */
    long simulations;
    int nlopt_code;
} ta_worst;

/* h_z at one entry angle (deg) for the input *base with its angle replaced. */
ta_status ta_zenith_at(ta_sim *sim, const ta_sim_input *base, double angle_deg, ta_sim_result *out);

/* h_z at n entry angles (deg) of *base, as batches (ta_sim_run_batch); out[i]
 * for angle_deg[i].  On failure returns the status of the first that failed,
 * its index in *failed_at (may be NULL) and the message in ta_sim_error. */
ta_status ta_zenith_batch(ta_sim *sim, const ta_sim_input *base, const double *angle_deg, size_t n,
                          ta_sim_result *out, size_t *failed_at);

/* Smallest angle in (0, max_deg] with h_z >= threshold_m.  Errors: TA_ERR_INPUT
 * for a bad input, TA_ERR_NUMERIC if a simulation or NLopt fails (message in msg). */
ta_status ta_critical_angle(ta_sim *sim, const ta_sim_input *base, double threshold_m, double max_deg,
                            ta_critical *out, char *msg, size_t msg_len);

/* Largest h_z over [min_deg, max_deg]. */
ta_status ta_worst_in_envelope(ta_sim *sim, const ta_sim_input *base, double min_deg, double max_deg,
                               ta_worst *out, char *msg, size_t msg_len);

/* Both searches for one input, each scan angle simulated once: the envelope's
 * scan and the critical scan's angles up to max_deg in one batch, the rest of
 * the critical scan in batches as far as it needs.  The same results as
 * ta_worst_in_envelope and ta_critical_angle. */
ta_status ta_angle_searches(ta_sim *sim, const ta_sim_input *base, double min_deg, double max_deg,
                            double threshold_m, double critical_max_deg, ta_worst *worst, ta_critical *crit,
                            char *msg, size_t msg_len);

/* The smallest critical angle over n inputs: their scans as batches, then the
 * refinement only of the inputs whose first bracket can hold the smallest
 * (an input whose bracket starts at or above another's end cannot).  *which is
 * the input it belongs to; out->found is false if no input reaches the
 * threshold.  *simulations counts every simulation.
 * Warm-started (doc/physics.md section 12): a level, frictionless quarter
 * circle's scan starts where ta_zenith_bound_m first may reach the
 * threshold (h_z is below it at every grid angle before: proven); a sloped
 * or rough quarter circle's WARM_CELLS grid cells below that, once h_z there
 * is checked to be below the threshold (h_z nondecreasing in the angle:
 * tested, tests/test_warm_start.c), else from 0.01 deg; a measured profile's
 * from 0.01 deg (its h_z is not monotone).  Same brackets as the full scan,
 * so the same answer (the angle is refined from the same bracket). */
ta_status ta_smallest_critical_angle(ta_sim *sim, const ta_sim_input *inputs, size_t n, double threshold_m,
                                     double max_deg, size_t *which, ta_critical *out, long *simulations,
                                     char *msg, size_t msg_len);

/* An upper bound on h_z at angle_deg for input *in, proven where it is
 * finite (doc/physics.md section 12): on a level quarter circle (a torus)
 * without friction, energy and the angular momentum about the turn axis give
 * h_z <= s0^2 sin^2(gamma) / (2 g) whatever the regime.  INFINITY elsewhere. */
double ta_zenith_bound_m(const ta_sim_input *in, double angle_deg);

/* NLopt result code by name ("NLOPT_XTOL_REACHED" -> "XTOL_REACHED"). */
const char *ta_nlopt_result_name(int code);

#endif
