/*
 * ta_speed.h - a track's speed prediction (speed, time and load along its
 * centreline; "profile" is a cross-section elsewhere) and the calibration of its
 * speed model on split times (issue 11), on top of ta_centreline.h.
 *
 * Library code: never prints, never exits; messages go into the caller's buffer.
 */
#ifndef TA_SPEED_H
#define TA_SPEED_H

#include <stdbool.h>
#include <stddef.h>

#include "ta_centreline.h"
#include "ta_model.h"

#define TA_SPEED_MAX_SAMPLES 1000000u   /* a finer sample interval is refused */
#define TA_SPEED_DEFAULT_INTERVAL_M 5.0

/* The parameters a track's prediction uses: the fastest end of its speed_model
 * (ta_speed_params_fastest), g = TA_GRAVITY_MPS2. */
void ta_track_speed_params(const ta_track *t, ta_speed_params *out);

/* The prediction along a track's centreline. */
typedef struct {
    ta_speed_params params;
    ta_speed_result result;
    ta_speed_sample *samples;      /* first station, every interval, last (or stopping) station */
    size_t n_samples;
    ta_speed_query *sections;      /* one per section of the track (reached false without a station) */
    size_t n_sections;
    ta_speed_curve_extrema *curves; /* one per curve of the centreline, in its order (ta_speed_curve_extrema_of) */
    size_t n_curves;
    double interval_m;
} ta_speed_prediction;

/* Predict with params (NULL: ta_track_speed_params).  TA_ERR_INPUT when the
 * track has no centreline or the interval gives more than TA_SPEED_MAX_SAMPLES;
 * TA_ERR_NUMERIC when the integration fails.  On error *out holds nothing to free. */
ta_status ta_speed_prediction_compute(const ta_track *t, const ta_speed_params *params, double interval_m,
                                   const ta_speed_settings *settings, ta_speed_prediction *out, char *msg,
                                   size_t msg_len);
void ta_speed_prediction_free(ta_speed_prediction *p);

/* ---- calibration on split times ------------------------------------------------------- */

typedef struct {
    bool fit_friction;              /* false: friction fixed at base.friction_coeff */
    bool fit_drag_area;             /* false: drag area fixed at base.drag_area_m2 */
    ta_speed_params base;           /* start point of the fit and the fixed values */
} ta_calib_options;

/* Defaults: fit both, start from the middle of the track's ranges, mass and air
 * density at the fastest end (ta_track_speed_params). */
void ta_calib_options_defaults(const ta_track *t, ta_calib_options *o);

typedef struct {
    ta_speed_params params;         /* the fitted values (fixed ones as given) */
    bool fitted[2];                 /* friction, drag area */
    bool has_stderr;                /* false when no degree of freedom is left (n splits = n parameters) */
    double friction_stderr;         /* NaN when fixed or !has_stderr */
    double drag_area_stderr_m2;
    double covariance[2][2];        /* of (friction, drag area); 0 for fixed ones */
    double rms_residual_s;
    size_t n_splits;
    double *predicted_s;            /* per split, in the track's order */
    int dof;                        /* degrees of freedom: splits - fitted parameters */
    double t95;                     /* Student's t_{0.975, dof}: the 95% interval is +- t95 standard
                                       errors (12.7 for 1 dof); NaN when !has_stderr */
    double max_speed_mps;           /* predicted with the fitted values */
    double max_speed_station_m;     /* where */
    double max_speed_stderr_mps;    /* propagated from the covariance; NaN when !has_stderr */
    double last_split_m;            /* station of the last split */
    bool max_speed_extrapolated;    /* the maximum lies beyond the last split: the splits do not
                                       constrain the speed there, the model alone gives it */
    int evaluations;                /* speed predictions the fit ran */
    int iterations;                 /* Levenberg-Marquardt iterations */
    const char *method;             /* TA_CALIB_METHOD */
} ta_calibration;

/* What the standard errors mean (degrees of freedom, Student's t) or why there
 * are none, and, when the maximum speed lies beyond the last split, that it is
 * extrapolated ("" otherwise): one sentence each for the reports. */
void ta_calibration_uncertainty_note(const ta_calibration *c, char *buf, size_t len);
void ta_calibration_extrapolation_note(const ta_calibration *c, char *buf, size_t len);

/* Student's t_{0.975, dof} (two-sided 95%), NaN for dof < 1. */
double ta_student_t95(int dof);

/* Fit to the track's timing.  TA_ERR_INPUT: no centreline, fewer than 2 splits,
 * nothing to fit.  TA_ERR_NUMERIC: no parameters within the ranges fit the
 * splits (the fit ends on a bound, cannot step without stopping the sled, or
 * cannot tell the parameters apart), with the residual and the point in msg;
 * TA_ERR_NOMEM. */
ta_status ta_calibrate(const ta_track *t, const ta_calib_options *o, ta_calibration *out, char *msg,
                       size_t msg_len);
void ta_calibration_free(ta_calibration *c);

#define TA_CALIB_METHOD "Levenberg-Marquardt on the split-time residuals, forward-difference Jacobian"
#define TA_CALIB_FRICTION_MAX 0.1     /* bounds of the fit, those of the loader */
#define TA_CALIB_DRAG_AREA_MAX_M2 2.0

#endif
