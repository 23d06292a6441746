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
 * The ice can only push.  The normal component in the vertical plane,
 * g cos theta - v^2 theta', falls below 0 on a crest taken too fast: then the
 * resultant points out of the channel (a banking beyond 90 degrees) and the
 * sled leaves the ice (LIFT_OFF).  The point model does not follow a flight:
 * past the first lift-off the prediction is not a prediction, and the load
 * there (hypot of the two components) is not a curve load, so the maximum load
 * is taken over the stations in contact only.
 *
 * The grade is linear in station between the points of the grade table; the
 * curvature is piecewise linear too (clothoid transitions), so both are linear
 * on every piece between consecutive breakpoints and the right-hand side is
 * smooth there.  An explicit Runge-Kutta method (Dormand-Prince 5(4),
 * src/speed/centreline.c says why not CVODE) integrates (v^2, t) in s piece by
 * piece, stepping onto every breakpoint and every output station.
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

/* What is wrong with p (mass > 0, friction in [0, 1], drag area and air density
 * >= 0, gravity > 0, all finite), with the offending value in *got; NULL when
 * nothing is.  The one check of these parameters: the speed model's and the
 * ride's. */
const char *ta_speed_params_problem(const ta_speed_params *p, double *got);

/* ---- the solver ---------------------------------------------------------------------- */

/* Below this speed the sled has stopped (the solver's default stop_speed_mps).
 * It is also the lowest start speed the model takes: a sled started at or
 * below it counts as stopped at the first station, and the loader refuses
 * start_speed <= TA_SPEED_STOP_MPS. */
#define TA_SPEED_STOP_MPS 0.01

typedef struct {
    double rel_tol;             /* relative tolerance of each step's local error on v^2 and t, in (0, 1) */
    double abs_tol;             /* absolute tolerance (m^2/s^2 and s), > 0 */
    long max_steps;             /* bound on the step attempts between two outputs (or breakpoints) */
    double stop_speed_mps;      /* below this speed the sled has stopped */
} ta_speed_settings;

void ta_speed_settings_defaults(ta_speed_settings *s);

/* One point of the prediction. */
typedef struct {
    double station_m;
    double speed_mps;
    double time_s;              /* from the first grade station */
    double g_load;              /* N / (m g), the resultant (>= 0) */
    double normal_g;            /* (g cos theta - v^2 theta') / g, signed: < 0 is lift-off */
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
    double max_g_load;          /* N / (m g), its maximum over the stations in contact
                                   (normal_g >= 0), between samples too */
    double max_g_load_station_m;
    bool lift_off;              /* normal_g < 0 somewhere: the sled leaves the ice */
    double lift_off_station_m;  /* the first station where it does, when lift_off */
    double min_normal_g;        /* the smallest normal_g, between samples too */
    double min_normal_station_m;
    bool stopped;               /* the sled stopped before the last station */
    double stopped_at_m;        /* station where it stopped, when stopped */
    double finish_time_s;       /* time at the last station, when not stopped */
    double finish_speed_mps;
    double first_station_m, last_station_m;
    size_t n_pieces;            /* smooth pieces integrated */
    long steps;                 /* accepted steps, all pieces */
    long rhs_evals;
} ta_speed_result;

/* The extrema of a run over one curve, its stations [start, start + length]
 * (transitions included), found as the run's own maxima are (between samples
 * too; src/speed/centreline.c). */
typedef struct {
    bool reached;               /* the sled got into the curve (false: it stopped before; all else 0) */
    double max_speed_mps, max_speed_station_m;
    double max_g_load;          /* N / (m g), its maximum over the curve's stations in contact; 0 when none */
    double max_g_load_station_m;
} ta_speed_curve_extrema;

typedef struct ta_speed_solver ta_speed_solver;

/* A solver and its buffers, reused across runs.  NULL + msg on failure
 * (ta_speed_solver_create_status tells why: TA_ERR_NOMEM, or TA_ERR_INPUT for
 * settings out of range).  Not thread-safe: one per thread. */
ta_speed_solver *ta_speed_solver_create(const ta_speed_settings *settings, char *msg, size_t msg_len);
ta_speed_solver *ta_speed_solver_create_status(const ta_speed_settings *settings, ta_status *st, char *msg,
                                               size_t msg_len);
void ta_speed_solver_free(ta_speed_solver *s);
const char *ta_speed_error(const ta_speed_solver *s);

/* Predict speed, time and load along the centreline.  Samples (if on_sample)
 * at the first station, at every multiple of sample_interval_m from it, at the
 * last station (or the stopping station, with speed 0).  queries[] need not be
 * sorted.  TA_ERR_INPUT for a parameter out of its domain or a query outside
 * the centreline, TA_ERR_NOMEM when a buffer cannot grow, TA_ERR_NUMERIC when
 * the integration fails (the step size underflows or the steps run out;
 * message in ta_speed_error). */
ta_status ta_speed_predict(ta_speed_solver *s, const ta_centreline *c, const ta_speed_params *p,
                           double sample_interval_m, ta_speed_sample_fn on_sample, void *ctx,
                           ta_speed_query *queries, size_t n_queries, ta_speed_result *out);

/* The last successful ta_speed_predict's extrema per curve of its centreline,
 * in the curves' order (*n = n_curves); valid until the solver's next run or
 * ta_speed_solver_free.  NULL (*n = 0) before a run, after a failed one, or
 * for a centreline without curves. */
const ta_speed_curve_extrema *ta_speed_curve_extrema_of(const ta_speed_solver *s, size_t *n);

/* ---- the geometry, shared with reports and tests ------------------------------------ */

/* Curvature 1/radius at station s (0 in straights; the larger one-sided value at
 * a point where it is not continuous, which the data cannot produce). */
double ta_centreline_curvature(const ta_centreline *c, double s);
/* Grade in percent at station s (linear interpolation; clamped outside). */
double ta_centreline_grade(const ta_centreline *c, double s);
double ta_centreline_length(const ta_centreline *c);

#endif
