/*
 * ta_sensitivity.h - how strongly the zenith height and the critical angle
 * depend on each parameter at a nominal point (issue 4).
 *
 * Elasticity E = (df/dp) (p / f): the percentage change of f per percent of p
 * (the paper's "13% more speed, 27% more height" is a speed elasticity of h_z
 * near 2).  Derivatives are central differences with a relative step of 1e-3,
 * repeated at half the step: the two must agree to 1% (or 1e-3 absolute) for
 * the value to be marked stable.  For the slope, whose nominal value is often
 * 0, a derivative is given instead of an elasticity: dh_z/dbeta in m/rad and
 * dgamma_c/dbeta in deg/rad (the unit the critical angle is reported in).  The
 * critical angle's derivatives come from the implicit function theorem at the
 * critical point, d gamma_c/dp = -(dh_z/dp)/(dh_z/dgamma), checked in
 * tests/test_worst_case.c against re-solving the critical angle.
 */
#ifndef TA_SENSITIVITY_H
#define TA_SENSITIVITY_H

#include <stdbool.h>

#include "ta_model.h"
#include "ta_search.h"
#include "ta_sim.h"

typedef enum { TA_SENS_SPEED, TA_SENS_ANGLE, TA_SENS_TURN_RADIUS, TA_SENS_FILLET_RADIUS, TA_SENS_SLOPE,
               TA_SENS_COUNT } ta_sens_param;

const char *ta_sens_param_name(ta_sens_param p); /* "speed", "angle", ... */

#define TA_SENS_REL_STEP 1e-3 /* relative step of the central differences (and half of it) */
/* The largest nominal speed whose sensitivity steps stay in the simulator's range. */
#define TA_SENS_MAX_SPEED_MPS (TA_MAX_SPEED_MPS / (1.0 + TA_SENS_REL_STEP))

typedef struct {
    bool defined;          /* false when f is 0 at the nominal point (no launch) or p is 0 */
    double value;          /* elasticity (dimensionless); for the slope a derivative:
                              zenith[] m/rad, critical[] deg/rad */
    bool stable;           /* the two step sizes agree */
} ta_sens_value;

typedef struct {
    double zenith_height_m;              /* at the nominal point */
    bool has_critical;
    double critical_angle_deg;           /* at the nominal point (wall height given) */
    ta_sens_value zenith[TA_SENS_COUNT]; /* of h_z */
    ta_sens_value critical[TA_SENS_COUNT]; /* of the critical angle (angle entry unused) */
    long simulations;
} ta_sensitivity;

/* base: the nominal input (angle in base->entry_angle_rad).  wall_height_m is
 * the threshold for the critical angle.  known_critical: the critical angle of
 * base for that threshold when the caller has it already (NULL: search it). */
ta_status ta_sensitivity_at(ta_sim *sim, const ta_sim_input *base, double wall_height_m,
                            const ta_critical *known_critical, ta_sensitivity *out, char *msg, size_t msg_len);

#endif
