/*
 * swept.c - a plane profile swept round the turn axis and down the floor
 * slope (doc/physics.md section 8):
 *
 *   rho(t) = R0 - y(t),   r(u, v) = ( rho sin u,  rho cos u - R_O,  z(t) - z_O - p u ),
 *   t = t_O + v,  R_O = R0 - y(t_O),  p = R_O tan(beta)
 *
 * so that v = 0 is the entry point O on the floor and the frame is the one of
 * the quarter circle (origin at O, x along the track, turn centre at
 * (0, -R_O, 0)).  With y = r sin v, z = r (1 - cos v), y_O = 0 this is exactly
 * the torus / helical tube (tests/test_profile.c checks it).  The derivatives
 * follow from those of the curve:
 *
 *   r_v  = ( -y' sin u, -y' cos u, z' ),     r_vv = ( -y'' sin u, -y'' cos u, z'' )
 *   r_u  = ( rho cos u, -rho sin u, -p ),    r_uu = ( -rho sin u, -rho cos u, 0 )
 *   r_uv = ( -y' cos u, y' sin u, 0 )
 *
 * and the normal is -(r_u x r_v) / |r_u x r_v|, the helical tube's choice.
 * The fillet_radius parameter scales the curve by k = r / r_ref about its
 * corner (ta_profile.h); the entry_point parameter moves O along the curve
 * (t_O = t_origin + entry_point, within the toe's band +- entry_band_m).
 */
#include <math.h>
#include <stdio.h>

#include "ta_profile.h"
#include "tube_frame.h"

enum { D_SCALE, D_RO, D_PITCH, D_ZO };

/* The curve scaled by k about its corner, at parameter t. */
static void scaled(const ta_section_curve *c, double k, double t, double yz[6])
{
    c->eval(c->ctx, t, yz);
    yz[0] = c->corner_y_m + k * (yz[0] - c->corner_y_m);
    yz[3] = c->corner_z_m + k * (yz[3] - c->corner_z_m);
    yz[1] *= k;
    yz[2] *= k;
    yz[4] *= k;
    yz[5] *= k;
}

static void swept_eval(const ta_surface *s, double u, double v, ta_surface_frame *f)
{
    const ta_section_curve *c = s->shape_data;
    double yz[6];
    scaled(c, s->derived[D_SCALE], c->t_origin + s->params[TA_SW_ENTRY_POINT] + v, yz);
    const double su = sin(u), cu = cos(u);
    const double rho = s->params[TA_SW_TURN_RADIUS] - yz[0], p = s->derived[D_PITCH];
    const double y1 = yz[1], y2 = yz[2], z1 = yz[4], z2 = yz[5];

    f->r[0] = rho * su;
    f->r[1] = rho * cu - s->derived[D_RO];
    f->r[2] = yz[3] - s->derived[D_ZO] - p * u;

    f->r_u[0] = rho * cu;
    f->r_u[1] = -rho * su;
    f->r_u[2] = -p;

    f->r_v[0] = -y1 * su;
    f->r_v[1] = -y1 * cu;
    f->r_v[2] = z1;

    f->r_uu[0] = -rho * su;
    f->r_uu[1] = -rho * cu;
    f->r_uu[2] = 0.0;

    f->r_uv[0] = -y1 * cu;
    f->r_uv[1] = y1 * su;
    f->r_uv[2] = 0.0;

    f->r_vv[0] = -y2 * su;
    f->r_vv[1] = -y2 * cu;
    f->r_vv[2] = z2;

    surface_normal_from_tangents(f);
}

/* The meridian of the level-floor sweep: swept_eval at u = 0 (pitch 0). */
static void swept_meridian(const ta_surface *s, double v, double m[6])
{
    const ta_section_curve *c = s->shape_data;
    double yz[6];
    scaled(c, s->derived[D_SCALE], c->t_origin + s->params[TA_SW_ENTRY_POINT] + v, yz);
    m[0] = s->params[TA_SW_TURN_RADIUS] - yz[0];
    m[1] = -yz[1];
    m[2] = -yz[2];
    m[3] = yz[3] - s->derived[D_ZO];
    m[4] = yz[4];
    m[5] = yz[5];
}

/* The floor: the line through O along floor_dir, swept like the curve. */
static void swept_floor(const ta_surface *s, double u, ta_surface_frame *f)
{
    const ta_section_curve *c = s->shape_data;
    swept_eval(s, u, 0.0, f);
    if (c->floor_dir[0] == 0.0 && c->floor_dir[1] == 0.0)
        return;
    const double su = sin(u), cu = cos(u), dy = c->floor_dir[0], dz = c->floor_dir[1];
    const double rv[3] = {-dy * su, -dy * cu, dz};
    double c0 = f->r_u[1] * rv[2] - f->r_u[2] * rv[1];
    double c1 = f->r_u[2] * rv[0] - f->r_u[0] * rv[2];
    double c2 = f->r_u[0] * rv[1] - f->r_u[1] * rv[0];
    double len = sqrt(c0 * c0 + c1 * c1 + c2 * c2);
    f->n[0] = -c0 / len;
    f->n[1] = -c1 / len;
    f->n[2] = -c2 / len;
}

/* The tangent's angle from the fitted floor (for the quarter circle exactly
 * the latitude v). */
static double swept_latitude(const ta_surface *s, double v)
{
    const ta_section_curve *c = s->shape_data;
    double yz[6];
    c->eval(c->ctx, c->t_origin + s->params[TA_SW_ENTRY_POINT] + v, yz);
    double a = atan2(yz[4], yz[1]);
    if (c->floor_dir[0] != 0.0 || c->floor_dir[1] != 0.0)
        a -= atan2(c->floor_dir[1], c->floor_dir[0]);
    return a;
}

/* Largest y of the scaled curve over its range (the plan radius must stay > 0). */
static double max_y(const ta_section_curve *c, double k)
{
    double m = -HUGE_VAL, yz[6];
    enum { N = 256 };
    for (int i = 0; i <= N; i++) {
        double t = c->t_origin + (c->t_end - c->t_origin) * i / N;
        scaled(c, k, t, yz);
        m = fmax(m, yz[0]);
    }
    return m;
}

static ta_status swept_build(const void *data, const double *p, ta_surface *s, char *msg, size_t len)
{
    const ta_section_curve *c = data;
    const double R0 = p[TA_SW_TURN_RADIUS], r = p[TA_SW_FILLET_RADIUS], beta = p[TA_SW_SLOPE];
    if (!(r > 0.0 && c->ref_radius_m > 0.0))
        return ta_fail(msg, len, TA_ERR_INPUT, "the profile's fillet radius must be > 0 m (got %g)", r);
    if (!(fabs(beta) < 1.0))
        return ta_fail(msg, len, TA_ERR_INPUT, "slope must be a finite number within (-1, 1) rad (got %g)",
                       beta);
    const double k = r / c->ref_radius_m, shift = p[TA_SW_ENTRY_POINT], t_O = c->t_origin + shift;
    if (!(isfinite(shift) && t_O >= c->t_origin - c->entry_band_m - 1e-12 &&
          t_O <= c->t_origin + c->entry_band_m + 1e-12 && t_O < c->t_end))
        return ta_fail(msg, len, TA_ERR_INPUT,
                       "the entry point's shift must lie within the band of the toe, +-%.4g m (got %g)",
                       c->entry_band_m, shift);
    double yz[6];
    scaled(c, k, t_O, yz);
    const double R_O = R0 - yz[0];
    if (!(R_O > r && R0 - max_y(c, k) > 0.0))
        return ta_fail(msg, len, TA_ERR_INPUT,
                       "the turn radius must put the whole profile outside the turn axis, with the entry "
                       "point's plan radius larger than the fillet radius (got %g)", R0);
    s->name = "swept_profile";
    s->turn_radius_m = R_O;
    s->fillet_radius_m = r;
    s->slope_rad = beta;
    s->length_scale_m = r;
    s->detail_m = k * c->detail_m;
    s->has_v_end = 1;
    s->revolution = beta == 0.0;
    s->v_end = c->t_end - t_O;
    s->v_top_rad = c->t_top <= c->t_end && c->t_top > t_O ? c->t_top - t_O : s->v_end + 1.0;
    s->derived[D_SCALE] = k;
    s->derived[D_RO] = R_O;
    s->derived[D_PITCH] = R_O * tan(beta);
    s->derived[D_ZO] = yz[3];
    s->params[TA_SW_TURN_RADIUS] = R0; /* swept_eval reads them before ta_surface_build copies the vector */
    s->params[TA_SW_ENTRY_POINT] = shift;
    s->eval = swept_eval;
    s->floor_eval = swept_floor;
    s->latitude = swept_latitude;
    s->meridian = beta == 0.0 ? swept_meridian : NULL;
    return TA_OK;
}

/* The fillet stays at least 0.1 mm and the profile outside the turn axis:
 * the radius at most a tenth of the smallest turn radius. */
static void swept_clamp_box(const void *data, double *lo, double *hi)
{
    const ta_section_curve *c = data;
    lo[TA_SW_ENTRY_POINT] = fmax(lo[TA_SW_ENTRY_POINT], -c->entry_band_m);
    hi[TA_SW_ENTRY_POINT] = fmin(hi[TA_SW_ENTRY_POINT], c->entry_band_m);
    lo[TA_SW_FILLET_RADIUS] = fmax(lo[TA_SW_FILLET_RADIUS], 1e-4);
    hi[TA_SW_FILLET_RADIUS] = fmin(hi[TA_SW_FILLET_RADIUS], 0.1 * lo[TA_SW_TURN_RADIUS]);
}

/* Half the radius either way keeps the scale positive; a quarter of the gap
 * between the turn axis and the profile keeps R0 outside it. */
static double swept_max_step(const void *data, const double *p, int i)
{
    const ta_section_curve *c = data;
    if (i == TA_SW_FILLET_RADIUS)
        return 0.5 * p[TA_SW_FILLET_RADIUS];
    if (i == TA_SW_TURN_RADIUS)
        return 0.25 * (p[TA_SW_TURN_RADIUS] - max_y(c, p[TA_SW_FILLET_RADIUS] / c->ref_radius_m));
    if (i == TA_SW_ENTRY_POINT) /* stay in the band (a band of 0: a one-sided step of 0, no sensitivity) */
        return fmax(0.0, c->entry_band_m - fabs(p[TA_SW_ENTRY_POINT]));
    return HUGE_VAL;
}

const ta_shape ta_shape_swept = {
    "profile",
    4,
    ta_shape_params,
    swept_build,
    swept_clamp_box,
    swept_max_step,
    /* rtol = atol = accuracy / 2000.  Scaling rtol alone stalls: below
     * |y| = atol / rtol the absolute tolerance decides, and a profile's
     * latitude is arc length in metres (0.2 m where the torus's is 1.6 rad).
     * Measured on 5,000 contacts with 600 random sloped profiles (slopes 0.1
     * and -0.1; the generator of tests/test_level_floor.c) against rtol 1e-11:
     * rtol alone at 1/10, 1/100, 1/300 of the quarter circle's: 112, 36, 28
     * contacts over the target (worst 17x); both at 1/10, 1/30, 1/100: 46, 8,
     * 1 (worst 1.36x), at 128, 153, 177 steps per contact.  The Whistler
     * survey over 0.25-30 deg, 3 speeds, slopes 0 and +-0.1:
     * tests/test_profile_speed.c.  Level floors without friction do not
     * integrate at all (the level-floor reduction). */
    0.01,
};

double ta_section_curve_find_top(const ta_section_curve *c)
{
    double yz[6];
    const int n = TA_SECTION_CURVE_TOP_GRID;
    double t_prev = c->t_origin, d_prev;
    c->eval(c->ctx, t_prev, yz);
    d_prev = yz[1];
    for (int i = 1; i <= n; i++) {
        double t = c->t_origin + (c->t_end - c->t_origin) * i / n;
        c->eval(c->ctx, t, yz);
        if (d_prev > 0.0 && yz[1] <= 0.0) {
            double a = t_prev, b = t;
            for (int it = 0; it < 80; it++) {
                double m = 0.5 * (a + b);
                c->eval(c->ctx, m, yz);
                if (yz[1] > 0.0)
                    a = m;
                else
                    b = m;
            }
            return 0.5 * (a + b);
        }
        t_prev = t;
        d_prev = yz[1];
    }
    return c->t_end + 1.0;
}
