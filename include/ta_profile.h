/*
 * ta_profile.h - measured cross-sections (doc/physics.md section 8).
 *
 * A profile is a plane curve (y, z): y horizontal, positive towards the inside
 * wall (the turn axis), z up, any origin, ordered from the floor to the top of
 * the wall.  trackaudit
 *   1. checks the measured points (ta_profile_check);
 *   2. fits floor line + wall line + circular fillet by least squares on the
 *      geometric distance (ta_profile_fit_points): the radius with its
 *      standard error turns a survey into the parametric description;
 *   3. passes a C2 curve through the points, a smoothing cubic spline in chord
 *      length whose smoothing comes from the noise the points themselves show,
 *      and sweeps it round the turn axis and down the floor slope
 *      (ta_shape_swept) so that the engine runs on the measured shape itself.
 *
 * Conventions of the swept surface: v = t - t_O, the curve parameter
 * measured from the entry point O where the profile leaves the floor (the
 * toe measured on the points, or the fitted circle's; profile.c), in metres
 * of chord length (not radians, whatever the field names of ta_surface say).
 * The surface's parameter vector is (turn_radius R0: plan radius of the
 * profile's y = 0; fillet_radius: the fitted radius; slope; entry_point: O's
 * shift along the curve within the toe's band), like the quarter circle's
 * with one more.  Moving fillet_radius to r'
 * scales the whole profile by r'/r_fit about the fitted corner (the floor
 * line meets the wall line there): the floor and wall stay where they are and
 * the fillet grows or shrinks with its shape kept, which is what a
 * measurement error in the radius means for the tolerance box.
 */
#ifndef TA_PROFILE_H
#define TA_PROFILE_H

#include <stddef.h>

#include "ta_status.h"
#include "ta_surface.h"

/* Checks on measured points (documented in tracks/README.md). */
#define TA_PROFILE_MIN_POINTS 8
#define TA_PROFILE_MAX_POINTS 100000
#define TA_PROFILE_NOISE_TOL_M 0.005    /* doubling back by less than this is survey jitter ... */
#define TA_PROFILE_NOISE_SIGMAS 8.0     /* ... or by less than this many times the noise the points show */
#define TA_PROFILE_MAX_SPACING_M 0.05   /* consecutive points at most this far apart */
#define TA_PROFILE_FLOOR_WAVINESS_M 0.002 /* the floor may rise and fall by this either side of its line ... */
#define TA_PROFILE_FLOOR_BAND_M 0.01      /* ... while within this of the first point (the floor, before the fillet) */
#define TA_PROFILE_MAX_PLAUSIBLE_RADIUS_M 0.6 /* a fitted fillet larger than this is implausible for metres ... */
#define TA_PROFILE_MAX_PLAUSIBLE_WALL_M 4.0   /* ... and a wall higher than this (the units are warned of) */
#define TA_PROFILE_MAX_TILT_RAD 0.017453292519943295 /* a scanner frame tilted up to 1 deg is levelled; more: refused */
#define TA_PROFILE_MIN_TILT_RAD 8.726646259971648e-4 /* a frame tilt below 0.05 deg is left as it is */
#define TA_PROFILE_MIN_SPACING_M 1e-6   /* a point closer than this to the one before it repeats it: left out */

/* The fitted circle stands for the fillet (its toe is the entry point O) when
 * the smooth curve stays within this many noise sigmas of it, or this many
 * metres, whichever is larger; otherwise O is found on the curve itself. */
#define TA_PROFILE_CIRCULAR_SIGMAS 3.0
#define TA_PROFILE_CIRCULAR_MIN_M 0.002

/* What makes the points a fillet (else TA_ERR_INPUT with the reason). */
#define TA_PROFILE_MIN_RADIUS_M 0.001     /* fitted radius at least this (the track file's minimum fillet) */
#define TA_PROFILE_MIN_FLOOR_POINTS 3     /* points of floor before the entry point O ... */
#define TA_PROFILE_MIN_FLOOR_M 0.01       /* ... spanning at least this */
#define TA_PROFILE_MIN_TURN_RAD 0.7853981633974483 /* the tangent turns up from the floor by at least 45 deg */
#define TA_PROFILE_MIN_FILLET_POINTS 5    /* points on the fitted arc: fewer cannot show its shape (too sparse) */
#define TA_PROFILE_MAX_SMOOTHING 0.2      /* the smoothing may spread the curve over at most this times r (too noisy) */

/* The smoothing floor: the spline is smoothed at least until the survey's
 * noise (scatter and rounding) makes curvature noise (RMS) of no more than
 * this fraction of the fitted fillet's curvature 1 / r (profile.c). */
#define TA_PROFILE_CURVATURE_NOISE 0.1

/* Called once per problem with the index of the point it concerns (n for the
 * profile as a whole). */
typedef void (*ta_profile_report_fn)(size_t index, const char *message, void *ctx);

/* Check n points; every problem goes to report.  Returns the number of
 * problems (0: the points make a profile). */
size_t ta_profile_check(const double *y_m, const double *z_m, size_t n, ta_profile_report_fn report, void *ctx);

/* The fit: floor line + wall line + a circular fillet tangent to both. */
typedef struct {
    double fillet_radius_m;
    double fillet_radius_stderr_m;  /* from the Jacobian at the optimum: s^2 (J^T J)^-1, s^2 = RSS / (n - 5) */
    double floor_z_m;               /* height of the floor line at the corner (where it meets the wall line) */
    double floor_cross_slope_rad;   /* floor line from horizontal, positive rising towards the inside wall */
    double wall_y_m;                /* y of the wall line at the corner */
    double wall_lean_rad;           /* wall line from vertical, positive when its top leans away from the track */
    double stderr_floor_z_m, stderr_floor_cross_slope_rad, stderr_wall_y_m, stderr_wall_lean_rad;
    double rms_residual_m;          /* RMS geometric distance of the points from the fitted curve */
    double non_circularity;         /* largest distance of the smooth curve from the fitted circle along the
                                       fillet, divided by the radius (0: a true circular arc); see profile_fit.c */
    size_t n_points;
    double toe_y_m, toe_z_m;        /* where the fitted fillet meets the floor line: the entry point O */
    double top_y_m, top_z_m;        /* where it meets the wall line */
    double centre_y_m, centre_z_m;  /* of the fitted circle */
    int evaluations;                /* NLopt objective evaluations */
} ta_profile_fit;

/* Fit n >= 8 points (the non-circularity is left 0: it needs the smooth curve,
 * see ta_profile_create).  TA_ERR_NUMERIC with a message if the fit fails. */
ta_status ta_profile_fit_points(const double *y_m, const double *z_m, size_t n, ta_profile_fit *out, char *msg,
                                size_t msg_len);

/* A plane curve given to the sweep: an exact parametric curve (tests) or the
 * spline of a measured profile.  eval fills yz = (y, y', y'', z, z', z'')
 * at parameter t (derivatives in t). */
typedef struct {
    void (*eval)(const void *ctx, double t, double yz[6]);
    const void *ctx;
    double t_origin;       /* O: the runner's first contact, where the profile leaves the floor */
    double t_top;          /* first t > t_origin where the tangent turns vertical (y' falls to 0); > t_end: none */
    double t_end;          /* last point of the curve */
    double corner_y_m, corner_z_m; /* centre of the scaling by fillet_radius / ref_radius_m */
    double ref_radius_m;   /* the fillet_radius the curve is drawn at (the fitted radius) */
    double floor_dir[2];   /* unit (dy, dz) of the floor towards the wall: the local floor heights and
                              launch speeds are measured on (the fitted floor line); (0, 0): the curve at O */
    double entry_band_m;   /* the toe may lie anywhere in t_origin +- this (the entry_point parameter's range) */
    double detail_m;       /* the finest detail along t the curve can have between the toe's band and the
                              top (a spline's smallest knot interval there); 0: none finer than the radius */
} ta_section_curve;

/* First t in (t_origin, t_end] where y'(t) falls to 0, found on a grid of
 * TA_SECTION_CURVE_TOP_GRID steps refined by bisection; t_end + 1 if none. */
#define TA_SECTION_CURVE_TOP_GRID 4000
double ta_section_curve_find_top(const ta_section_curve *c);

/* The swept profile: data is a const ta_section_curve *, parameters (turn_radius R0,
 * fillet_radius, slope, entry_point: the shift of O along the curve from
 * t_origin, m, within +- entry_band_m).  Domain: fillet_radius > 0, R0 larger than every
 * plan offset of the profile, |slope| < 1. */
extern const ta_shape ta_shape_swept;
/* The profile's own names for the entries of ta_shape_params (ta_surface.h). */
enum {
    TA_SW_TURN_RADIUS = TA_PARAM_TURN_RADIUS, TA_SW_FILLET_RADIUS = TA_PARAM_FILLET_RADIUS, TA_SW_SLOPE = TA_PARAM_SLOPE,
    TA_SW_ENTRY_POINT = TA_PARAM_ENTRY_POINT
};

/* Measured points with where each one was written (for messages). */
typedef struct {
    size_t n;
    double *y_m, *z_m;
    int *line, *col;       /* 1-based position of each point in its file */
} ta_profile_points;

void ta_profile_points_free(ta_profile_points *p);

/* Check points and report every problem as file:line:col: error: path: message,
 * path being path_prefix + "/" + the point's index (path_prefix NULL: no path).
 * Returns TA_OK or TA_ERR_INPUT. */
ta_status ta_profile_points_check(const ta_profile_points *p, const char *file, const char *path_prefix,
                                  int whole_line, int whole_col, ta_diag_list *diags);

/* A profile CSV: two columns y_m,z_m (metres), a header line naming them,
 * '#' comments and blank lines allowed.  Every problem is reported (then
 * TA_ERR_INPUT and *out empty); the points are also checked
 * (ta_profile_points_check). */
ta_status ta_profile_csv_parse(const char *name, const char *buf, size_t len, ta_profile_points *out,
                               ta_diag_list *diags);
ta_status ta_profile_csv_load(const char *path, ta_profile_points *out, ta_diag_list *diags);

/* A measured profile: its points, the fit and the smoothing spline. */
typedef struct ta_profile ta_profile;

/* Check, fit and smooth.  TA_ERR_INPUT when the points fail the checks (the
 * first problem in msg; use ta_profile_check for all of them), TA_ERR_NUMERIC
 * when the fit fails, TA_ERR_NOMEM. */
ta_status ta_profile_create(const double *y_m, const double *z_m, size_t n, ta_profile **out, char *msg,
                            size_t msg_len);
void ta_profile_free(ta_profile *p);

const ta_profile_fit *ta_profile_get_fit(const ta_profile *p);
const ta_section_curve *ta_profile_curve(const ta_profile *p);  /* the spline as a ta_section_curve (lives as long as p) */
double ta_profile_noise_m(const ta_profile *p);         /* survey noise per coordinate: scatter and rounding */
double ta_profile_scatter_m(const ta_profile *p);       /* the scatter the points show (sagitta differences) */
double ta_profile_rounding_m(const ta_profile *p);      /* rounding step of the coordinates (0: none found) */
double ta_profile_smoothing(const ta_profile *p);       /* the spline's smoothing parameter lambda (0: interpolates) */
double ta_profile_smoothing_length_m(const ta_profile *p); /* (lambda h)^(1/4): the smoothing's reach along the curve */
size_t ta_profile_n_points(const ta_profile *p);         /* points kept (a repeat of the one before is left out) */
/* Outliers left out (issue 25): a point whose leave-one-out residual (its
 * distance from the cubic through two neighbours either side) exceeds 8
 * robust scales of those residuals, when its neighbours lie on a smooth curve
 * once it is gone; at most one point in 20.  Their indices in the caller's
 * points, ascending, and the scale they were judged on (m). */
size_t ta_profile_n_rejected(const ta_profile *p);
size_t ta_profile_rejected_index(const ta_profile *p, size_t k);
double ta_profile_outlier_scale_m(const ta_profile *p);
/* Two interleaved scan passes offset from each other (issue 25): 1 when
 * found and registered (each pass moved half way to the other), with the
 * offset of the odd points (as given, from 0) from the even ones, m. */
int ta_profile_passes_offset(const ta_profile *p, double *dy_m, double *dz_m);
/* The scanner frame's tilt the survey was levelled by (issue 25): the angle
 * (rad, counter-clockwise in the (y, z) plane) by which the floor and the
 * wall both turned from level and vertical; 0 when none was found. */
double ta_profile_frame_tilt_rad(const ta_profile *p);
/* The tilt the survey's floor and wall lines show (rad, as above), levelled
 * by or not: equal to ta_profile_frame_tilt_rad when levelled; under 3 of its
 * standard errors or TA_PROFILE_MIN_TILT_RAD it is left as it is; 0 when the
 * two lines do not each show one, or disagree. */
double ta_profile_frame_tilt_found_rad(const ta_profile *p);
/* A warning about the points' units (issue 25): 1 with the message in buf
 * when the fitted fillet or wall is implausible for metres (over
 * TA_PROFILE_MAX_PLAUSIBLE_RADIUS_M, TA_PROFILE_MAX_PLAUSIBLE_WALL_M) or
 * reads far better as millimetres, centimetres, inches or feet (the message
 * names the unit); 0 and an empty buf otherwise. */
int ta_profile_unit_warning(const ta_profile *p, char *buf, size_t len);
/* The entry point O the simulation starts from, on the smooth curve. */
double ta_profile_entry_y(const ta_profile *p);
double ta_profile_entry_z(const ta_profile *p);
double ta_profile_entry_station_m(const ta_profile *p); /* O's station along the curve from its first point, m */
/* Half-width of the band where the toe (and so O) may lie, along the curve
 * (m): the tolerance of the entry_point parameter. */
double ta_profile_entry_band_m(const ta_profile *p);
/* One standard error of O along the curve (m): of the fit that placed it
 * (the toe conic's toe, the sqrt(h) line's, or the fitted circle's radius;
 * the band is wider: four of the conic's, two of the others', at least the
 * points' resolution). */
double ta_profile_entry_stderr_m(const ta_profile *p);
/* Curvature of the fillet just past its toe (1/m): where the points pin the
 * toe, the local curvature their rise shows; else the fitted circle's 1 / r.
 * The smoothing spline rounds the floor's curvature jump at O, so the normal
 * force at first contact is m (w^2 kappa + g n_z) with this kappa, not the
 * spline's. */
double ta_profile_toe_curvature(const ta_profile *p);
/* Its standard error (1/m): of the fit on the points, or the fitted radius's
 * as a curvature; NaN when the points gave only the sqrt(h) line's slope. */
double ta_profile_toe_curvature_stderr(const ta_profile *p);
/* The normal force at first contact, m (w^2 kappa_toe + g cos(floor)) with
 * w = speed sin(angle) the lateral speed at O (level floor along the track;
 * doc/physics.md section 3: N/m = s0^2 sin^2(gamma) / r + g at O). */
double ta_profile_first_contact_N(const ta_profile *p, double speed_mps, double angle_rad, double mass_kg,
                                  double gravity_mps2);
/* Its standard error (N), m w^2 times the toe curvature's (NaN: unknown). */
double ta_profile_first_contact_stderr_N(const ta_profile *p, double speed_mps, double angle_rad, double mass_kg);
/* The relative uncertainty the first-contact figure is stated to: two
 * standard errors within it, or the text says the survey does not pin the
 * toe's curvature (issue 25 item 6). */
#define TA_PROFILE_TOE_FORCE_REL 0.05
void ta_profile_point(const ta_profile *p, size_t i, double *y_m, double *z_m);
/* The smooth curve at point i's knot (the fitted values the spline passes
 * through, 0 <= i < ta_profile_n_points). */
void ta_profile_smoothed_point(const ta_profile *p, size_t i, double *y_m, double *z_m);
/* The station along the curve, from O (m, negative before it), of the curve
 * point nearest to (y_m, z_m). */
double ta_profile_station_near(const ta_profile *p, double y_m, double z_m);

/* The surface of a profile section: turn_radius_m is R0, the plan radius of
 * the profile's y = 0; the fillet radius is the fitted one. */
ta_status ta_profile_surface(const ta_profile *p, double turn_radius_m, double slope_rad, ta_surface *s,
                             char *msg, size_t msg_len);

#endif
