/*
 * ta_surface.h - the fillet surface interface.
 *
 * A fillet is a parametric surface r(u, v) in a world frame with origin at the
 * entry point O, x along the track, y across it, z up; the turn centre is at
 * (0, -R, 0), so the inside wall lies towards -y.
 * u is the longitude about the turn axis, v the latitude round the fillet tube:
 * v = 0 is the floor tangent, v = v_top the point where the fillet meets the
 * inside wall.  The dynamics (ta_sim.h) only ever sees this interface, so a new
 * fillet shape (elliptical, chamfer, measured profile) is one new file that
 * fills a ta_surface.
 */
#ifndef TA_SURFACE_H
#define TA_SURFACE_H

#include <stddef.h>

#include "ta_status.h"

/* Position and derivatives of the surface at one (u, v); all lengths in m. */
typedef struct {
    double r[3];    /* position relative to O */
    double r_u[3];  /* dr/du */
    double r_v[3];  /* dr/dv */
    double r_uu[3]; /* d2r/du2 */
    double r_uv[3]; /* d2r/dudv */
    double r_vv[3]; /* d2r/dv2 */
    double n[3];    /* unit normal pointing out of the ice, into the track */
} ta_surface_frame;

typedef struct ta_surface ta_surface;

/*
 * A cross-section shape and its parameter vector.
 *
 * A section's surface is built by one function, ta_surface_build, from a shape
 * descriptor (what kind of cross-section), the shape's data (nothing for the
 * quarter circle; the measured points for a profile) and a parameter vector
 * whose entries the descriptor names.  Everything that moves a geometric
 * parameter (the tolerance box, the sensitivities) does it through that
 * vector and those names, so a new shape is one new file with its descriptor.
 */
#define TA_SHAPE_MAX_PARAMS 4

typedef struct {
    const char *name;    /* "turn_radius": track-file key, tolerance key, sensitivity name */
    const char *symbol;  /* "R": how reports abbreviate it */
    const char *unit;    /* "m", "rad" */
    int decimals;        /* for reports */
    double abs_step;     /* sensitivity step in the parameter's unit; 0: 1e-3 of the nominal value */
    int per_unit;        /* non-zero: report dh/dp per unit (the value is often 0), not an elasticity */
} ta_shape_param;

typedef struct ta_shape ta_shape;
struct ta_shape {
    const char *name;                           /* "quarter_circle", "profile" */
    int n_params;
    const ta_shape_param *params;               /* n_params entries of ta_shape_params */
    /* Fill *s from the shape's data and the parameter vector p.  Returns TA_OK,
     * or TA_ERR_INPUT with a message (ta_fail) when p lies outside the shape's
     * domain. */
    ta_status (*build)(const void *data, const double *p, ta_surface *s, char *msg, size_t msg_len);
    /* Shrink the box [lo, hi] to the shape's domain (tolerance box). */
    void (*clamp_box)(const void *data, double *lo, double *hi);
    /* Largest step by which parameter i may move either way from p and stay
     * in the domain (sensitivities); HUGE_VAL for no bound. */
    double (*max_step)(const void *data, const double *p, int i);
    /* The engine integrates this shape at tol_scale times its relative and
     * absolute tolerances (0: 1): the factor that keeps h_z within
     * TA_SIM_ACCURACY_REL of an rtol 1e-12 run on the shape (measured:
     * tests/test_profile_speed.c).  Both: a profile's latitude is arc length
     * in metres, and below |y| = atol / rtol the absolute tolerance decides. */
    double tol_scale;
};

struct ta_surface {
    const char *name;          /* "torus", "helical_tube", ... */
    double turn_radius_m;      /* distance of the entry point O from the turn axis (R; R_O for a profile) */
    double fillet_radius_m;    /* r: tube (fillet) radius; for a profile the fitted radius (information) */
    double slope_rad;          /* beta: floor slope along the track, downhill positive */
    double v_top_rad;          /* latitude where the fillet meets the wall (pi/2 for a quarter round);
                                  a shape without one puts it beyond v_end */
    double length_scale_m;     /* size of the curved part of the section (r for the quarter circle):
                                  sets the integrator's first step */
    double detail_m;           /* the finest detail of the cross-section along its arc (a measured
                                  profile's knot spacing, m); 0: nothing finer than length_scale_m.
                                  The level-floor reduction's scan resolves it */
    int has_v_end;             /* the surface ends (a measured profile's last point) */
    int revolution;            /* a surface of revolution about the turn axis (a level floor: no pitch), so
                                  that the angular momentum about the axis is conserved without friction
                                  (the level-floor reduction, ta_sim.h); 0 when unknown */
    double v_end;              /* latitude of that end: contact ends there (TA_EVENT_END_OF_SURFACE) */
    /* Fill *f at (u, v).  Must be pure: no state, no allocation. */
    void (*eval)(const ta_surface *s, double u, double v, ta_surface_frame *f);
    /* The local floor at longitude u (position and normal; heights and launch
     * speeds are measured on it); NULL: the surface at v = 0.  A measured
     * profile's floor is its fitted floor line, not the noisy curve at O. */
    void (*floor_eval)(const ta_surface *s, double u, ta_surface_frame *f);
    /* The latitude reported for v (the angle of the cross-section's tangent
     * from the floor); NULL: v itself, as on the quarter circle. */
    double (*latitude)(const ta_surface *s, double v);
    /* A surface of revolution's meridian at latitude v (optional, NULL: none):
     * m = (rho, rho', rho'', z, z', z''), the plan radius and the height
     * relative to O and their derivatives in v, so that
     *   r(u, v) = (rho sin u, rho cos u - turn_radius_m, z).
     * Exactly what eval gives at u = 0, without the 3D frame: the level-floor
     * reduction evaluates only there, hundreds of times per contact. */
    void (*meridian)(const ta_surface *s, double v, double m[6]);
    /* What the surface was built from (ta_surface_build); ta_surface_torus and
     * friends fill in the quarter circle and its vector. */
    const ta_shape *shape;
    const void *shape_data;    /* borrowed: outlives the surface */
    double params[TA_SHAPE_MAX_PARAMS];
    double derived[4];         /* shape-private numbers its build computes from params (the eval reads them) */
};

/* The floor frame at longitude u: floor_eval, or eval at v = 0. */
void ta_surface_floor(const ta_surface *s, double u, ta_surface_frame *f);

/* Build a section's surface from a shape, its data and its parameter vector.
 * Returns TA_OK, or TA_ERR_INPUT with a message (parameters outside the
 * shape's domain). */
ta_status ta_surface_build(const ta_shape *shape, const void *data, const double *params, ta_surface *s,
                           char *msg, size_t msg_len);

/* The same surface with parameter i set to value (same shape and data). */
ta_status ta_surface_with_param(const ta_surface *base, int i, double value, ta_surface *out, char *msg,
                                size_t msg_len);

/* Index of the parameter called name in shape, or -1. */
int ta_shape_param_index(const ta_shape *shape, const char *name);

/* The entries of a section's parameter vector, the same for every shape: the
 * quarter circle has the first three, a measured profile (ta_shape_swept) all
 * four.  ta_shape_params is their one table (names, symbols, units, steps);
 * a shape's params points into it. */
enum { TA_PARAM_TURN_RADIUS = 0, TA_PARAM_FILLET_RADIUS = 1, TA_PARAM_SLOPE = 2, TA_PARAM_ENTRY_POINT = 3 };
extern const ta_shape_param ta_shape_params[TA_SHAPE_MAX_PARAMS];

/* The quarter circle: parameters (turn_radius R, fillet_radius r, slope beta);
 * a torus when beta == 0, a helical tube otherwise.  Domain 0 < r < R. */
extern const ta_shape ta_shape_quarter_circle;

/* Torus: floor slope 0 (doc/physics.md section 2).  Requires 0 < r < R. */
void ta_surface_torus(ta_surface *s, double turn_radius_m, double fillet_radius_m);

/* Helical tube: the torus swept down a floor of slope beta (doc/physics.md section 5),
 * z gains -p u with p = R tan(beta).  beta = 0 gives exactly the torus. */
void ta_surface_helical_tube(ta_surface *s, double turn_radius_m, double fillet_radius_m,
                             double slope_rad);

/* The surface for a floor slope: torus when beta == 0, helical tube otherwise. */
void ta_surface_for_slope(ta_surface *s, double turn_radius_m, double fillet_radius_m,
                          double slope_rad);

#endif
