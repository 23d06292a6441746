/*
 * ride_surface.h - internal to src/ride: the track surface X(s, q) of
 * doc/physics.md section 10 with its derivatives, in the local frame (H, N, Z)
 * of the centreline (H plan heading, N = Z x H horizontal left, Z up).
 *
 *     X(s, q) = C(s) + y(s, q) N(s) + z(s, q) Z
 *     C' = T = cos(theta) H - sin(theta) Z,   H' = k N,   N' = -k H
 *
 * so that, writing a = cos(theta) - k y,
 *
 *     X_s  = a H + y_s N + (z_s - sin theta) Z
 *     X_q  = y_q N + z_q Z
 *     X_ss = (-sin(theta) theta' - 2 k y_s - k' y) H + (y_ss + k a) N + (z_ss - cos(theta) theta') Z
 *     X_sq = -k y_q H + y_sq N + z_sq Z
 *     X_qq = y_qq N + z_qq Z
 *
 * The cross-section (y, z)(q) is a floor, a corner arc and a wall on each
 * side; it depends on s through the blended corner radius r(s).  Each part's
 * formula is analytic and is used a little past its ends (the ride integrates
 * one part at a time and re-starts where q crosses a toe or an arc's top).
 */
#ifndef TA_RIDE_SURFACE_H
#define TA_RIDE_SURFACE_H

#include "ta_ride.h"

/* The part of the cross-section a point is on. */
typedef enum { RS_FLOOR = 0, RS_ARC = 1, RS_WALL = 2 } rs_part;

typedef struct {
    rs_part part;
    ta_side side;               /* for RS_ARC and RS_WALL */
} rs_region;

/* The centreline at one station: grade G = tan(theta) and signed curvature k
 * (left positive), with their station derivatives (constant on a piece). */
typedef struct {
    double cos_t, sin_t, dtheta;
    double k, dk;
} rs_line;

/* The blended cross-section at one station. */
typedef struct {
    double half_w;              /* half the floor width */
    double r[2], dr[2], ddr[2]; /* corner radius as ridden (>= the minimum) and its station derivatives */
    double r_raw[2];            /* as blended, before the minimum */
    double height[2];           /* wall heights above the floor */
} rs_section;

/* Everything the motion needs at (s, q). */
typedef struct {
    double y, z;                /* horizontal offset (left positive) and height above the floor line */
    double Xs[3], Xq[3], Xss[3], Xsq[3], Xqq[3]; /* (H, N, Z) components */
    double n[3];                /* unit normal, into the track (Z on the floor) */
    double z_s, z_q;            /* for the rate of climb */
} rs_geom;

/* Line from the grade G (fraction), its slope dG (per m), the signed curvature
 * k and its slope dk. */
void ta_rs_line_make(double G, double dG, double k, double dk, rs_line *out);

/* The cross-section at station s (smootherstep blends; constant outside). */
void ta_rs_section_at(const ta_ride_surface *surf, double s, rs_section *out);
/* The same, looking first where the last call found its interval (*hint:
 * any value to start with; the caller's own, one per thread). */
void ta_rs_section_near(const ta_ride_surface *surf, double s, size_t *hint, rs_section *out);

/* q of the toe and of the top of the corner arc on a side (signed). */
double ta_rs_toe_q(const rs_section *x, ta_side side);
double ta_rs_top_q(const rs_section *x, ta_side side);

/* The region of q; on a boundary the one dir (the sign of dq) leads into. */
rs_region ta_rs_region_of(const rs_section *x, double q, double dir);
/* The same for a section whose station moves at s_rate (ds/dt): on an arc's
 * top exactly, where a root can land (CVODE's root finder can stop with the
 * root function exactly 0), the tie goes by q's rate relative to the top,
 * which moves with the radius (dr/ds s_rate pi/2); the toe does not move. */
rs_region ta_rs_region_moving(const rs_section *x, double q, double dir, double s_rate);

/* The surface and its derivatives at (s, q) with region's formulas. */
void ta_rs_eval(const rs_line *L, const rs_section *x, double q, rs_region reg, rs_geom *g);

/* Signed plan curvature (left positive) at s, and its one-sided slope on the
 * piece that starts at or before s (curves are piecewise linear). */
double ta_rs_curvature_signed(const ta_centreline *c, double s);

/* The smootherstep F(f) = 6f^5 - 15f^4 + 10f^3 and its derivatives. */
double ta_rs_smootherstep(double f, double *d1, double *d2);

#endif
