/*
 * ta_sensitivity.h - how strongly the zenith height and the critical angle
 * depend on each parameter at a nominal point.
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
#ifndef TA_SENSITIVITY_H
#define TA_SENSITIVITY_H

#include <stdbool.h>

#include "ta_model.h"
#include "ta_search.h"
#include "ta_sim.h"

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
