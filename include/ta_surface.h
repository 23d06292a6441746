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
struct ta_surface {
    const char *name;          /* "torus", "helical_tube", ... */
    double turn_radius_m;      /* R: distance of the tube centre line from the turn axis */
    double fillet_radius_m;    /* r: tube (fillet) radius */
    double slope_rad;          /* beta: floor slope along the track, downhill positive */
    double v_top_rad;          /* latitude where the fillet meets the wall (pi/2 for a quarter round) */
    /* Fill *f at (u, v).  Must be pure: no state, no allocation. */
    void (*eval)(const ta_surface *s, double u, double v, ta_surface_frame *f);
};

/* Torus: floor slope 0 (physics.md section 2).  Requires 0 < r < R. */
void ta_surface_torus(ta_surface *s, double turn_radius_m, double fillet_radius_m);

/* Helical tube: the torus swept down a floor of slope beta (physics.md section 5),
 * z gains -p u with p = R tan(beta).  beta = 0 gives exactly the torus. */
void ta_surface_helical_tube(ta_surface *s, double turn_radius_m, double fillet_radius_m,
                             double slope_rad);

/* The surface for a floor slope: torus when beta == 0, helical tube otherwise. */
void ta_surface_for_slope(ta_surface *s, double turn_radius_m, double fillet_radius_m,
                          double slope_rad);

#endif
