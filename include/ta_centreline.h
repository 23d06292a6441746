/*
 * ta_centreline.h - speed and load along a track's centreline (doc/physics.md
 * section 9; Mossner et al. 2011, J. Biomech. 44: 892-896).
 *
 * The sled is a point moving along the centreline.  With s the station (arc
 * length), theta(s) the downhill inclination (tan theta = grade), kappa(s) the
 * plan curvature, mu the ice friction, C_d A the drag area, rho the air density
 * and m the mass:
 *
 *     N/m       = sqrt( (g cos theta - v^2 theta')^2 + (v^2 kappa)^2 )
 *     d(v^2)/ds = 2 g sin theta - 2 mu N/m - (rho C_d A / m) v^2
 *     dt/ds     = 1 / v
 *
 * The grade is linear in station between the points of the grade table; the
 * curvature is piecewise linear too (clothoid transitions), so both are linear
 * on every piece between consecutive breakpoints and the right-hand side is
 * smooth there.  CVODE integrates (v^2, t) in s piece by piece.
 */
#ifndef TA_CENTRELINE_H
#define TA_CENTRELINE_H

#include <stdbool.h>
#include <stddef.h>

#include "ta_status.h"

/* ---- the input ------------------------------------------------------------------- */

typedef struct {
    double station_m;
    double grade_pct;           /* downhill positive, percent (100 tan theta) */
} ta_grade_point;

typedef enum { TA_CURVE_LEFT = 0, TA_CURVE_RIGHT = 1 } ta_curve_direction;

typedef struct {
    double start_m;             /* station where the curvature starts to ramp up */
    double length_m;            /* > 0, transitions included */
    double radius_m;            /* > 0, in the constant-curvature part */
    double transition_m;        /* >= 0, 2 x transition <= length: linear ramp of 1/radius */
    ta_curve_direction direction;
} ta_curve;

typedef struct {
    double start_speed_mps;     /* > 0 at the first grade station */
    ta_grade_point *grade;      /* >= 2 points, stations strictly increasing */
    size_t n_grade;
    ta_curve *curves;           /* ordered by start, not overlapping, inside the grade table */
    size_t n_curves;
} ta_centreline;

/* A measured split time: seconds from the first grade station to station_m. */
typedef struct {
    double station_m;
    double time_s;
} ta_split;

/* A parameter given as one value (lo == hi) or as a [lo, hi] range. */
typedef struct {
    double lo, hi;
} ta_param_range;

typedef struct {
    ta_param_range mass_kg;             /* sled + slider */
    ta_param_range friction_coeff;      /* ice friction mu */
    ta_param_range drag_area_m2;        /* C_d A */
    ta_param_range air_density_kgpm3;   /* rho_air */
} ta_speed_model;

/* The parameters of one prediction. */
typedef struct {
    double mass_kg;
    double friction_coeff;
    double drag_area_m2;
    double air_density_kgpm3;
    double gravity_mps2;
} ta_speed_params;

/* The fastest end of every range: lowest friction, drag area and air density,
 * highest mass.  This is the fastest case everywhere, not only on average:
 * the right-hand side of d(v^2)/ds decreases with mu, C_d A and rho and increases
 * with m, at every (s, v^2) (N/m does not depend on them), so by the comparison
 * theorem for a scalar ODE v^2(s) of the fastest end is >= that of any other
 * parameter choice at every station (see tracks/README.md for the g-load). */
void ta_speed_params_fastest(const ta_speed_model *m, double gravity_mps2, ta_speed_params *out);

/* The slowest end: highest friction, drag area and air density, lowest mass.
 * v^2(s) of every parameter choice in the ranges lies between the slowest and
 * the fastest end's (same comparison).  The load N^2/m^2 is a convex quadratic
 * in v^2 at fixed s, so its largest value over the ranges at any station is at
 * one of the two ends: the worst load over the ranges is the larger of the two
 * runs' maxima (on a crest the slowest end can give it). */
void ta_speed_params_slowest(const ta_speed_model *m, double gravity_mps2, ta_speed_params *out);

/* ---- the solver ---------------------------------------------------------------------- */

typedef struct {
    double rel_tol;             /* CVODE relative tolerance on v^2 and t */
    double abs_tol;             /* CVODE absolute tolerance (m^2/s^2 and s) */
    long max_steps;             /* bound on CVODE steps for one piece */
    double stop_speed_mps;      /* below this speed the sled has stopped */
} ta_speed_settings;

void ta_speed_settings_defaults(ta_speed_settings *s);

/* One point of the prediction. */
typedef struct {
    double station_m;
    double speed_mps;
    double time_s;              /* from the first grade station */
    double g_load;              /* N / (m g) */
    double height_m;            /* z relative to the first grade station (<= 0 downhill) */
} ta_speed_sample;

/* Called for each sample in station order; return non-zero to stop sampling. */
typedef int (*ta_speed_sample_fn)(const ta_speed_sample *s, void *ctx);

/* A station where the caller wants the prediction (a section, a split). */
typedef struct {
    double station_m;           /* in: inside the grade table */
    bool reached;               /* out: false when the sled stops before it */
    ta_speed_sample at;         /* out: valid when reached */
} ta_speed_query;

typedef struct {
    double max_speed_mps;       /* over the whole run, found between samples too */
    double max_speed_station_m;
    double max_g_load;          /* N / (m g), its maximum, between samples too */
    double max_g_load_station_m;
    bool stopped;               /* the sled stopped before the last station */
    double stopped_at_m;        /* station where it stopped, when stopped */
    double finish_time_s;       /* time at the last station, when not stopped */
    double finish_speed_mps;
    double first_station_m, last_station_m;
    size_t n_pieces;            /* smooth pieces integrated */
    long steps;                 /* CVODE steps, all pieces */
    long rhs_evals;
} ta_speed_result;

typedef struct ta_speed_solver ta_speed_solver;

/* One CVODE instance, re-initialised at every piece.  NULL + msg on failure.
 * Not thread-safe: one per thread. */
ta_speed_solver *ta_speed_solver_create(const ta_speed_settings *settings, char *msg, size_t msg_len);
void ta_speed_solver_free(ta_speed_solver *s);
const char *ta_speed_error(const ta_speed_solver *s);

/* Predict speed, time and load along the centreline.  Samples (if on_sample)
 * at the first station, at every multiple of sample_interval_m from it, at the
 * last station (or the stopping station, with speed 0).  queries[] need not be
 * sorted.  TA_ERR_INPUT for a parameter out of its domain or a query outside
 * the centreline, TA_ERR_NUMERIC when CVODE fails (message in ta_speed_error). */
ta_status ta_speed_predict(ta_speed_solver *s, const ta_centreline *c, const ta_speed_params *p,
                           double sample_interval_m, ta_speed_sample_fn on_sample, void *ctx,
                           ta_speed_query *queries, size_t n_queries, ta_speed_result *out);

/* ---- the geometry, shared with reports and tests ------------------------------------ */

/* Curvature 1/radius at station s (0 in straights; the larger one-sided value at
 * a point where it is not continuous, which the data cannot produce). */
double ta_centreline_curvature(const ta_centreline *c, double s);
/* Grade in percent at station s (linear interpolation; clamped outside). */
double ta_centreline_grade(const ta_centreline *c, double s);
double ta_centreline_length(const ta_centreline *c);

#endif
