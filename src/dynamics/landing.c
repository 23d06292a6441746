/*
 * landing.c - the flight after a release, followed against the swept surface
 * (doc/physics.md section 8, "Release and re-contact").
 *
 * Every surface the tool builds is one meridian curve C(v) = (rho(v), z(v))
 * swept round the turn axis and down the floor slope:
 *
 *   r(u, v) = (rho sin u, rho cos u - R_O, z(v) - p u),     p = -r_u . k at O
 *
 * so a point P of the flight lies on the surface exactly when its meridian
 * coordinates (plan radius rho_P, z_P + p u_P, u_P its plan angle about the
 * axis) lie on C.  The flight P(t) = P0 + V0 t - g t^2 k / 2 is followed in
 * those coordinates: its foot on C (Newton on (P - C) . C' = 0, continued from
 * the last foot) and its signed distance d = (P - C) . n2 from C (n2 the
 * curve's normal into the track).  Steps of the surface's resolution along
 * the curve (1/64 of its length scale, 1/8 of its finest detail: the
 * level-floor scan's grid); a sign change of d, or a dip of d found by the
 * parabola through three steps (golden section for its minimum), is a
 * landing, located by bisection in t.  The flight clears the surface when its
 * foot leaves the curve: over the floor beyond the toe (it moves away from
 * the axis, so it never comes back over the fillet) or over the end of the
 * profile, where only the vertical wall is left (an impact on it takes
 * horizontal velocity only, and the zenith height is unchanged), or at its
 * zenith, along the floor normal at the release.  A flight that does not
 * rise is followed until it meets the surface (FLIGHT_MAX_S at most): released
 * at O along the floor, it runs into the rising fillet (doc/physics.md 8).
 * So is one released where the profile is convex (a bump, a survey's kink):
 * it comes down onto the concave fillet beyond (issue 25).
 *
 * At a landing the velocity's component along the surface normal is lost
 * (an inelastic impact: the ice does not throw a sled back) and the
 * tangential velocity is kept: q' solves G q' = A^T V_t.
 */
#include <math.h>
#include <string.h>

#include "landing.h"
#include "level_floor.h"

#define FOOT_TOL_M 1e-10 /* the foot to this: d is stationary in it, so d is good to ~1e-20 m */
#define TOUCH_M 1e-9     /* |d| below this is contact, not flight (a nanometre: nothing ice or a survey resolves) */
#define FLIGHT_MAX_S 1.0 /* how long a flight that does not rise is followed at most */
enum { PER_SCALE = 64, PER_DETAIL = 8, MAX_STEPS = 200000, NEWTON_MAX = 40, BISECT = 80 };

typedef struct {
    const ta_surface *s;
    double R, p;          /* plan radius of O, pitch */
    double v_lo, v_hi;    /* the curve's range: the toe (O) to its end or top */
    double p0[3], V0[3], g;
    double v_foot;        /* the last foot (continuation) */
    long evals;
} flight;

static double dot3(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/* The world position and velocity of the flight at t. */
static void state_at(const flight *fl, double t, double P[3], double V[3])
{
    for (int i = 0; i < 3; i++) {
        P[i] = fl->p0[i] + fl->V0[i] * t;
        V[i] = fl->V0[i];
    }
    P[2] -= 0.5 * fl->g * t * t;
    V[2] -= fl->g * t;
}

/* Meridian coordinates (rho, zeta) of P, its plan angle u, and their rates. */
static void meridian_of(const flight *fl, const double P[3], const double V[3], double m[2], double *u, double rate[2])
{
    const double x = P[0], y = P[1] + fl->R;
    const double rho = hypot(x, y);
    *u = atan2(x, y);
    m[0] = rho;
    m[1] = P[2] + fl->p * *u;
    if (rate) {
        double du = (y * V[0] - x * V[1]) / (rho * rho);
        rate[0] = (x * V[0] + y * V[1]) / rho;
        rate[1] = V[2] + fl->p * du;
    }
}

/* The curve at v: C, C', C'' and the unit normal into the track. */
static void curve(flight *fl, double v, double C[2], double C1[2], double C2[2], double n2[2])
{
    fl->evals++;
    if (fl->s->meridian) { /* a surface of revolution: its meridian, without the 3D frame */
        double m[6];
        fl->s->meridian(fl->s, v, m);
        C[0] = m[0];
        C[1] = m[3];
        C1[0] = m[1];
        C1[1] = m[4];
        C2[0] = m[2];
        C2[1] = m[5];
    } else {
        ta_surface_frame f;
        fl->s->eval(fl->s, 0.0, v, &f);
        C[0] = f.r[1] + fl->R;
        C[1] = f.r[2];
        C1[0] = f.r_v[1];
        C1[1] = f.r_v[2];
        C2[0] = f.r_vv[1];
        C2[1] = f.r_vv[2];
    }
    double len = hypot(C1[0], C1[1]);
    n2[0] = C1[1] / len;
    n2[1] = -C1[0] / len;
}

enum { ON_CURVE, OVER_FLOOR, OVER_END };

/* The foot of m on the curve from the last foot: where it lies and the
 * signed distance d (> 0 on the track's side). */
static int foot(flight *fl, const double m[2], double *d, double tol_m)
{
    double x = fl->v_foot, C[2], C1[2], C2[2], n2[2];
    for (int it = 0; it < NEWTON_MAX; it++) {
        curve(fl, x, C, C1, C2, n2);
        double e[2] = {C[0] - m[0], C[1] - m[1]};
        double g = e[0] * C1[0] + e[1] * C1[1];
        double c11 = C1[0] * C1[0] + C1[1] * C1[1];
        double gp = c11 + e[0] * C2[0] + e[1] * C2[1];
        if (!(gp > 0.25 * c11)) /* near the curve's focal points: Gauss-Newton */
            gp = c11;
        double step = -g / gp, xn = x + step;
        /* beyond an end by more than rounding (a flight released at O starts on the toe) */
        const double eps = 1e-12 * (fl->v_hi - fl->v_lo);
        if (xn <= fl->v_lo) {
            if (x <= fl->v_lo && xn < fl->v_lo - eps)
                return OVER_FLOOR;
            xn = fl->v_lo;
        } else if (xn >= fl->v_hi) {
            if (x >= fl->v_hi && xn > fl->v_hi + eps)
                return OVER_END;
            xn = fl->v_hi;
        }
        if (fabs(xn - x) * sqrt(c11) < tol_m) { /* converged: d at x (d is stationary in the foot) */
            fl->v_foot = x;
            *d = (m[0] - C[0]) * n2[0] + (m[1] - C[1]) * n2[1];
            return ON_CURVE;
        }
        x = xn;
    }
    curve(fl, x, C, C1, C2, n2);
    fl->v_foot = x;
    *d = (m[0] - C[0]) * n2[0] + (m[1] - C[1]) * n2[1];
    return ON_CURVE;
}

/* Signed distance of the flight at t from the curve; where the foot is. */
static int dist(flight *fl, double t, double *d)
{
    double P[3], V[3], m[2], u;
    state_at(fl, t, P, V);
    meridian_of(fl, P, V, m, &u, NULL);
    return foot(fl, m, d, FOOT_TOL_M);
}


int ta_flight_landing(const ta_sim_input *in, const double y[4], ta_landing *out)
{
    memset(out, 0, sizeof *out);
    const ta_surface *s = &in->surface;
    ta_surface_frame f0;
    s->eval(s, 0.0, 0.0, &f0);
    flight fl = {s, s->turn_radius_m, -f0.r_u[2], 0.0, 0.0, {0}, {0}, in->gravity_mps2, y[1], 1};
    fl.v_hi = fmin(s->v_top_rad, s->has_v_end ? s->v_end : INFINITY);
    s->eval(s, y[0], y[1], &f0);
    fl.evals++;
    for (int i = 0; i < 3; i++) {
        fl.p0[i] = f0.r[i];
        fl.V0[i] = f0.r_u[i] * y[2] + f0.r_v[i] * y[3];
    }
    /* The flight is followed to its zenith (along the floor normal at the
     * release).  One that does not rise has no zenith ahead of it (a runner
     * released at O along the floor, where a survey's spline rounds the toe
     * convex): it is followed until it meets the surface or leaves the curve,
     * FLIGHT_MAX_S at most; it runs into the rising fillet within
     * milliseconds, a landing, not a launch. */
    ta_surface_frame fl0;
    ta_surface_floor(s, y[0], &fl0);
    /* A release where the profile is convex (its curvature towards the
     * track negative: a bump, a survey's kink or a toe its spline rounds
     * convex) is followed past its zenith too: it leaves a local bump, and
     * the concave fillet beyond it catches the flight as it comes down (a
     * landing), unless its foot leaves the curve first (doc/physics.md 8).
     * On a concave profile (the circle: every release is one of the turn's
     * plan curvature) this changes nothing. */
    double Cr[2], C1r[2], C2r[2], n2r[2];
    curve(&fl, y[1], Cr, C1r, C2r, n2r);
    const int convex = (C2r[0] * n2r[0] + C2r[1] * n2r[1]) < 0.0;
    const double rise = dot3(fl.V0, fl0.n);
    const double t_zenith = rise > 0.0 && !convex ? rise / (fl.g * fl0.n[2]) : FLIGHT_MAX_S;
    if (!(fl.v_hi > fl.v_lo)) {
        out->evals = fl.evals;
        return 0;
    }
    double spacing = s->length_scale_m / PER_SCALE;
    if (s->detail_m > 0.0)
        spacing = fmin(spacing, s->detail_m / PER_DETAIL);

    /* the first step gets two probes (a landing within micrometres), as the
     * level-floor scan's first cell does */
    double t_pp = 0.0, d_pp = 0.0, t_p = 0.0, d_p = 0.0, ta = -1.0, tb = -1.0;
    double vf_pp = y[1], vf_p = y[1], vf_a = y[1]; /* the feet at t_pp, t_p and ta */
    int k_probe = 0;
    for (long k = 0; k < MAX_STEPS && tb < 0.0; k++) {
        double P[3], V[3], m[2], u, rate[2];
        state_at(&fl, t_p, P, V);
        meridian_of(&fl, P, V, m, &u, rate);
        /* a point d off the curve must move d to reach it: half of that a step */
        double dt = fmax(spacing, 0.5 * d_p) / fmax(hypot(rate[0], rate[1]), 1e-6);
        if (k_probe < 2)
            dt *= k_probe++ == 0 ? 1.0 / 256.0 : 15.0 / 256.0;
        double t_n = fmin(t_p + dt, t_zenith), d_n;
        if (k >= 2 && t_p > t_pp) /* the foot extrapolated: Newton starts next to it */
            fl.v_foot = fmin(fmax(vf_p + (vf_p - vf_pp) * (t_n - t_p) / (t_p - t_pp), fl.v_lo), fl.v_hi);
        int where = dist(&fl, t_n, &d_n);
        if (where != ON_CURVE) {
            out->evals = fl.evals;
            return 0;
        }
        if (d_n < -TOUCH_M) {
            ta = t_p;
            vf_a = vf_p;
            tb = t_n;
            break;
        }
        if (k >= 1 && d_p > TOUCH_M && ta_parabola_dips(t_pp, d_pp, t_p, d_p, t_n, d_n)) {
            /* golden section for the minimum of d on (t_pp, t_n) */
            const double gr = 0.6180339887498949;
            double a = t_pp, b = t_n, x1 = b - gr * (b - a), x2 = a + gr * (b - a), f1, f2;
            dist(&fl, x1, &f1);
            dist(&fl, x2, &f2);
            for (int it = 0; it < 60 && f1 >= -TOUCH_M && f2 >= -TOUCH_M && b - a > 1e-12 * b; it++) {
                if (f1 < f2) {
                    b = x2;
                    x2 = x1;
                    f2 = f1;
                    x1 = b - gr * (b - a);
                    dist(&fl, x1, &f1);
                } else {
                    a = x1;
                    x1 = x2;
                    f1 = f2;
                    x2 = a + gr * (b - a);
                    dist(&fl, x2, &f2);
                }
            }
            if (f1 < -TOUCH_M || f2 < -TOUCH_M) {
                ta = t_pp;
                vf_a = vf_pp;
                tb = f1 < -TOUCH_M ? x1 : x2;
                break;
            }
        }
        if (t_n >= t_zenith) {
            out->evals = fl.evals;
            return 0;
        }
        t_pp = t_p;
        d_pp = d_p;
        vf_pp = vf_p;
        t_p = t_n;
        d_p = d_n;
        vf_p = fl.v_foot;
    }
    if (tb < 0.0) { /* the step bound: a flight that never leaves the surface's neighbourhood */
        out->evals = fl.evals;
        return 0;
    }
    /* the first instant in (ta, tb] inside the ice */
    fl.v_foot = vf_a;
    double dd;
    for (int it = 0; it < BISECT && tb - ta > 1e-15 * tb; it++) {
        double tm = 0.5 * (ta + tb);
        if (dist(&fl, tm, &dd) == ON_CURVE && dd < 0.0)
            tb = tm;
        else
            ta = tm;
    }
    double P[3], V[3], m[2], u;
    state_at(&fl, tb, P, V);
    meridian_of(&fl, P, V, m, &u, NULL);
    foot(&fl, m, &dd, 1e-14); /* the landing point itself: its height enters the energy */
    ta_surface_frame f;
    s->eval(s, u, fl.v_foot, &f);
    fl.evals++;
    double vn = dot3(V, f.n), Vt[3];
    for (int i = 0; i < 3; i++)
        Vt[i] = V[i] - vn * f.n[i];
    double g11 = dot3(f.r_u, f.r_u), g12 = dot3(f.r_u, f.r_v), g22 = dot3(f.r_v, f.r_v);
    double b1 = dot3(f.r_u, Vt), b2 = dot3(f.r_v, Vt), det = g11 * g22 - g12 * g12;
    out->t_s = tb;
    out->y[0] = u;
    out->y[1] = fl.v_foot;
    out->y[2] = (g22 * b1 - g12 * b2) / det;
    out->y[3] = (g11 * b2 - g12 * b1) / det;
    out->loss_per_kg = 0.5 * vn * vn;
    double chord[3] = {P[0] - fl.p0[0], P[1] - fl.p0[1], P[2] - fl.p0[2]};
    out->flight_m = sqrt(dot3(chord, chord));
    out->evals = fl.evals;
    return 1;
}
