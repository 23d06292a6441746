/*
 * ta_search.h - searches over the entry angle: the critical angle and the worst
 * case over an envelope; and the sensitivities at a nominal point (below,
 * "sensitivity").  Both searches are a deterministic coarse scan (h_z(gamma)
 * need not be monotonic, so the scan finds the first bracket or the best cell)
 * and an NLopt refinement inside the bracket, as the user asked.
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

#include "ta_model.h"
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

/* ---- sensitivity --------------------------------------------------------
 * How strongly the zenith height and the critical angle depend on each
 * parameter at a nominal point.
 *
 * Elasticity E = (df/dp) (p / f): the percentage change of f per percent of p
 * (the paper's "13% more speed, 27% more height" is a speed elasticity of h_z
 * near 2).  Derivatives are central differences with a relative step of 1e-3,
 * repeated at half the step: the two must agree to 1% (or 1e-3 absolute) for
 * the value to be marked stable.  A parameter whose shape gives an absolute
 * step (the slope, whose nominal value is often 0) gets the derivative per unit
 * instead of an elasticity (h_z in m, the critical angle in deg, per unit).  Geometric parameters are moved through the
 * surface's parameter vector (ta_surface_with_param), so any shape works.  The
 * critical angle's derivatives come from the implicit function theorem at the
 * critical point, d gamma_c/dp = -(dh_z/dp)/(dh_z/dgamma), checked in
 * tests/test_worst_case.c against re-solving the critical angle.
 */

/* The parameters: the speed, the entry angle, then the section's parameter
 * vector in its shape's order (ta_surface.h), named by the shape.  For the
 * shapes with the vector (turn radius, fillet radius, slope) (the quarter
 * circle and the measured profile) the TA_SENS_* constants name them. */
typedef enum {
    TA_SENS_SPEED = 0,
    TA_SENS_ANGLE = 1,
    TA_SENS_GEOM = 2,                                  /* first entry of the parameter vector */
    TA_SENS_TURN_RADIUS = TA_SENS_GEOM + TA_PARAM_TURN_RADIUS,
    TA_SENS_FILLET_RADIUS = TA_SENS_GEOM + TA_PARAM_FILLET_RADIUS,
    TA_SENS_SLOPE = TA_SENS_GEOM + TA_PARAM_SLOPE,
    TA_SENS_MAX = TA_SENS_GEOM + TA_SHAPE_MAX_PARAMS  /* array size */
} ta_sens_param;

#define TA_SENS_REL_STEP 1e-3 /* relative step of the central differences (and half of it) */
/* The largest nominal speed whose sensitivity steps stay in the simulator's range. */
#define TA_SENS_MAX_SPEED_MPS (TA_MAX_SPEED_MPS / (1.0 + TA_SENS_REL_STEP))

typedef struct {
    bool defined;          /* false when f is 0 at the nominal point (no launch) or p is 0 */
    double value;          /* elasticity (dimensionless); for a parameter given per unit (the
                              slope) a derivative: zenith[] in m per unit, critical[] in deg
                              per unit (the unit the critical angle is reported in) */
    bool stable;           /* the two step sizes agree */
} ta_sens_value;

typedef struct {
    const ta_shape *shape;               /* names the entries from TA_SENS_GEOM on */
    int count;                           /* parameters: 2 + the shape's n_params */
    double zenith_height_m;              /* at the nominal point */
    bool has_critical;
    double critical_angle_deg;           /* at the nominal point (wall height given) */
    ta_sens_value zenith[TA_SENS_MAX];   /* of h_z, [0, count) */
    ta_sens_value critical[TA_SENS_MAX]; /* of the critical angle (angle entry unused) */
    long simulations;
} ta_sensitivity;

/* Name of parameter p: "speed", "angle", then the shape's names ("turn_radius", ...). */
const char *ta_sens_name(const ta_sensitivity *s, int p);
/* Non-zero when parameter p is reported as a derivative per unit, not an
 * elasticity (the slope, whose nominal value is often 0); *unit is its unit. */
int ta_sens_per_unit(const ta_sensitivity *s, int p, const char **unit);

/* base: the nominal input (angle in base->entry_angle_rad).  wall_height_m is
 * the threshold for the critical angle.  known_critical: the critical angle of
 * base for that threshold when the caller has it already (NULL: search it). */
ta_status ta_sensitivity_at(ta_sim *sim, const ta_sim_input *base, double wall_height_m,
                            const ta_critical *known_critical, ta_sensitivity *out, char *msg, size_t msg_len);

#endif
