/*
 * level_floor.c - the contact phase on a surface of revolution, from its two
 * conserved quantities instead of an integration.
 *
 * On a level floor (beta = 0) every fillet the tool builds - the torus, the
 * helical tube at zero pitch, a measured profile swept round the turn axis -
 * is a surface of revolution about the turn axis.  Without friction the
 * normal force has no component along r_u and gravity is parallel to the
 * axis, so with rho(v) = |r_u| and r_u . r_v = 0:
 *
 *   L        = rho^2 u'                          angular momentum about the axis
 *   |vel|^2  = s0^2 - 2 g (z(v) - z(0))          energy
 *   G22 v'^2 = F(v) = |vel|^2 - L^2 / rho^2      (G22 = r_v . r_v)
 *   N/m      = n . (r_uu u'^2 + 2 r_uv u'v' + r_vv v'^2) + g n_z
 *
 * and everything at a latitude v is a function of v alone (doc/physics.md
 * section 4 writes it for the torus; section 8 says every formula holds on a
 * swept profile).  The release is the first v in (0, v_stop] where N falls to
 * 0 (contact lost) or F does (a turning point: the runner slides back to the
 * floor along the mirror image of its way up), else v_stop (top of the
 * fillet, or the end of a measured profile).  These are roots of known
 * functions of v, located to the last bit on the surface itself: no
 * integration error at all.  Only the time, the longitude and the path
 * length need an integral, dt = sqrt(G22 / F) dv.
 *
 * Why: an integrator on a measured profile resolves the curve's structure at
 * its knot spacing (0.4 ms steps on the 1 cm Whistler survey against 1.9 ms on
 * the torus: 4-9x the torus's cost, issue 19), while the reduction costs a
 * few hundred evaluations of the surface on any shape.  It is exact for
 * every level-floor section without friction, which is what the paper and the
 * containment rules audit.  A sloped floor breaks the conservation of L and
 * friction that of energy: those contacts stay with the integrator, and the
 * two are each other's oracle (tests/test_level_floor.c).
 *
 * Roots: a scan on a grid of SCAN_PER_SCALE points per length scale of the
 * section (the fillet radius) and SCAN_PER_DETAIL per finest detail (a
 * measured profile's knot interval: a noisy survey's N wiggles at that
 * scale; at least SCAN_MIN points in all), each sign change
 * refined by Brent's method to the last bits, and a dip test on each triple
 * of grid values (the parabola through them has its minimum between them,
 * below half the middle value: golden-section search for the minimum), so
 * that N or F touching 0 between two grid points is not missed.  That is the
 * integrator's grazing test (ensemble.c), made on the surface instead of on
 * the steps.  The first cell gets two probes (a smoothed toe can dip N within
 * micrometres of O), and a dip's root counts only if the other function has
 * not crossed 0 before it (beyond a turning point the runner never gets).
 * Every evaluation is of the surface's meridian (ta_surface.meridian) where
 * it has one, else of eval at u = 0.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "level_floor.h"

enum {
    SCAN_PER_SCALE = 64, /* grid points per length scale (r): 2 mm on a 0.125 m fillet */
    SCAN_PER_DETAIL = 8, /* ... and per detail (a profile's median knot interval).  Measured against
                            rtol 1e-11 integrations on 50,000 contacts with 5,000 random profiles
                            (ripples, noise, superellipses; the generator of tests/random_profile.h):
                            4 and 6 missed a dip of N to 0 (1 and 2 wrong events in 25,000 and 42,000
                            contacts, h_z 20-180x the target off at micrometre heights), 8 and 12 none */
    SCAN_MIN = 48,
    SCAN_MAX = 8192,
    QUAD_NODES = 8,      /* Gauss-Legendre nodes per panel */
    QUAD_PANELS = 8,     /* panels in w: 64 nodes (measured: contact times within 2.4e-7 of an rtol 1e-12 run on
                            the 5 mm quarter circle, 1e-8 on the Whistler survey and the torus; 4 panels
                            gave 2e-6 on the torus at 20 m/s) */
};

/* Gauss-Legendre, 8 nodes on [-1, 1]: the positive half (node, weight). */
static const double GL8[4][2] = {
    {0.1834346424956498, 0.3626837833783620},
    {0.5255324099163290, 0.3137066458778873},
    {0.7966664774136267, 0.2223810344533745},
    {0.9602898564975363, 0.1012285362903763},
};

typedef struct {
    const ta_sim_input *in;
    double s0sq, z0, L, g;
    long evals;
    /* the scan's coordinate x is the latitude a + dir x: from O upwards
     * (a = 0, dir = 1), or from a landing either way (ta_level_floor_resume) */
    double a, dir;
} reduction;

/* The motion at latitude v on the way up (v' >= 0). */
typedef struct {
    double rho, G22, speed_sq, F, N, up, vp;
} point;

static double dot3(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/* N/m from the frame at u = 0, with u' and v' of the way up. */
static void motion(reduction *c, point *p, double z, const double n[3], const double h_uu[3], const double h_uv[3],
                   const double h_vv[3])
{
    p->speed_sq = c->s0sq - 2.0 * c->g * (z - c->z0);
    p->up = c->L / (p->rho * p->rho);
    p->F = p->speed_sq - c->L * p->up;
    double vp2 = fmax(p->F, 0.0) / p->G22;
    p->vp = sqrt(vp2);
    double h[3];
    for (int i = 0; i < 3; i++)
        h[i] = h_uu[i] * p->up * p->up + 2.0 * h_uv[i] * p->up * p->vp + h_vv[i] * vp2;
    p->N = dot3(n, h) + c->g * n[2];
}

static void at(reduction *c, double x, point *p)
{
    const ta_surface *s = &c->in->surface;
    const double v = c->a + c->dir * x;
    c->evals++;
    if (s->meridian) {
        /* at u = 0: r_u = (rho, 0, 0), r_v = (0, rho', z'), r_uu = (0, -rho, 0),
         * r_uv = (rho', 0, 0), r_vv = (0, rho'', z''), n = -(r_u x r_v) / |.|
         * = (0, z', -rho') / |r_v| */
        double m[6];
        s->meridian(s, v, m);
        p->rho = m[0];
        p->G22 = m[1] * m[1] + m[4] * m[4];
        const double len = sqrt(p->G22);
        const double n[3] = {0.0, m[4] / len, -m[1] / len};
        const double h_uu[3] = {0.0, -m[0], 0.0}, h_uv[3] = {m[1], 0.0, 0.0}, h_vv[3] = {0.0, m[2], m[5]};
        motion(c, p, m[3], n, h_uu, h_uv, h_vv);
        return;
    }
    ta_surface_frame f;
    s->eval(s, 0.0, v, &f);
    p->rho = sqrt(dot3(f.r_u, f.r_u));
    p->G22 = dot3(f.r_v, f.r_v);
    motion(c, p, f.r[2], f.n, f.r_uu, f.r_uv, f.r_vv);
}

enum { FN_N, FN_F };

static double value(reduction *c, int fn, double v)
{
    point p;
    at(c, v, &p);
    return fn == FN_N ? p.N : p.F;
}

/* The root of fn on [a, b], fa > 0 >= fb: Brent's method (zeroin), to a few
 * ulps of it.  The integrals end there too: F within rounding of 0 at a
 * turning point is what the substitution of the quadrature expects. */
static double root(reduction *c, int fn, double a, double fa, double b, double fb)
{
    double cc = a, fc = fa, d = b - a, e = d;
    for (int it = 0; it < 200; it++) {
        if ((fb > 0.0) == (fc > 0.0)) { /* keep [b, cc] a bracket */
            cc = a;
            fc = fa;
            d = e = b - a;
        }
        if (fabs(fc) < fabs(fb)) { /* b the better end */
            a = b;
            b = cc;
            cc = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        double tol = 4.0 * 2.220446049250313e-16 * fabs(b) + 1e-300;
        double m = 0.5 * (cc - b);
        if (fabs(m) <= tol || fb == 0.0)
            break;
        if (fabs(e) >= tol && fabs(fa) > fabs(fb)) { /* secant or inverse quadratic step */
            double s = fb / fa, p, q;
            if (a == cc) {
                p = 2.0 * m * s;
                q = 1.0 - s;
            } else {
                double qq = fa / fc, r = fb / fc;
                p = s * (2.0 * m * qq * (qq - r) - (b - a) * (r - 1.0));
                q = (qq - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if (p > 0.0)
                q = -q;
            else
                p = -p;
            if (2.0 * p < fmin(3.0 * m * q - fabs(tol * q), fabs(e * q))) {
                e = d;
                d = p / q;
            } else {
                d = m;
                e = m;
            }
        } else { /* bisection */
            d = m;
            e = m;
        }
        a = b;
        fa = fb;
        b += fabs(d) > tol ? d : (m > 0.0 ? tol : -tol);
        fb = value(c, fn, b);
    }
    return b;
}

/* Does the parabola through (x0, f0), (x1, f1), (x2, f2) have its minimum
 * between x0 and x2 and below half of f1?  Then fn may dip to 0 there. */
int ta_parabola_dips(double x0, double f0, double x1, double f1, double x2, double f2)
{
    if (!(f1 <= f0 && f1 <= f2 && f1 > 0.0))
        return 0;
    double d01 = (f1 - f0) / (x1 - x0), d12 = (f2 - f1) / (x2 - x1);
    double a = (d12 - d01) / (x2 - x0);
    if (!(a > 0.0))
        return 0;
    double xv = 0.5 * (x0 + x1) - d01 / (2.0 * a);
    if (!(xv > x0 && xv < x2))
        return 0;
    double fv = f0 + d01 * (xv - x0) + a * (xv - x0) * (xv - x1);
    return fv < 0.5 * f1;
}

/* Golden-section search for the minimum of fn on [a, b]; stops as soon as a
 * value <= 0 is found.  Returns that point (or the minimum) and its value. */
static double dip_min(reduction *c, int fn, double a, double b, double *fmin_out)
{
    const double gr = 0.6180339887498949;
    double x1 = b - gr * (b - a), x2 = a + gr * (b - a);
    double f1 = value(c, fn, x1), f2 = value(c, fn, x2);
    for (int it = 0; it < 60 && b - a > 1e-9 * fabs(b); it++) {
        if (f1 <= 0.0)
            break;
        if (f2 <= 0.0) {
            x1 = x2;
            f1 = f2;
            break;
        }
        if (f1 < f2) {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - gr * (b - a);
            f1 = value(c, fn, x1);
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + gr * (b - a);
            f2 = value(c, fn, x2);
        }
    }
    if (f2 < f1) {
        x1 = x2;
        f1 = f2;
    }
    *fmin_out = f1;
    return x1;
}

int ta_level_floor_applies(const ta_sim_input *in)
{
    return in->surface.revolution && in->friction_coeff == 0.0;
}

/* First event in the grid cell (x0, x1] of fn (values f0 > 0 and f1), or in
 * a dip of the triple (x0, x1, x2): its latitude, or -1. */
static double first_in(reduction *c, int fn, double x0, double f0, double x1, double f1, int have2, double x2,
                       double f2)
{
    if (!(f1 > 0.0))
        return root(c, fn, x0, f0, x1, f1);
    if (have2 && f2 > 0.0 && ta_parabola_dips(x0, f0, x1, f1, x2, f2)) {
        double fm;
        double xm = dip_min(c, fn, x0, x2, &fm);
        if (!(fm > 0.0))
            return root(c, fn, x0, f0, xm, fm);
    }
    return -1.0;
}

/* The earlier of the roots r[FN_N], r[FN_F] found from x0 (-1: none), and
 * which function it is; -1 if neither.  A root found by a dip test may lie
 * beyond a sign change of the other function that its own cell did not show
 * (N dipping in the next cell after the turning point, where the runner never
 * gets): the other function is checked at the root, and if it is <= 0
 * there, its own first root on [x0, root] comes first. */
static double earliest(reduction *c, double x0, double n0, double f0, const double r[2], int *which)
{
    int fn = r[FN_N] < 0.0 ? FN_F : r[FN_F] < 0.0 ? FN_N : r[FN_F] <= r[FN_N] ? FN_F : FN_N;
    double x = r[fn];
    if (x < 0.0)
        return -1.0;
    int other = 1 - fn;
    double g0 = other == FN_N ? n0 : f0, gx = value(c, other, x);
    if (!(gx > 0.0) && g0 > 0.0) {
        x = root(c, other, x0, g0, x, gx);
        fn = other;
    }
    *which = fn;
    return x;
}

/* The first root of N or F on (0, x_stop] of the scan coordinate, from p0
 * at x = 0 (|r_v| = rv0 there): its x and which function (*which), or -1. */
static double scan(reduction *c, double x_stop, double rv0, const point *p0, int *which)
{
    const ta_surface *s = &c->in->surface;
    double arc = rv0 * x_stop, spacing = s->length_scale_m / SCAN_PER_SCALE;
    if (s->detail_m > 0.0)
        spacing = fmin(spacing, s->detail_m / SCAN_PER_DETAIL);
    double want = ceil(arc / spacing);
    int n = want < SCAN_MIN ? SCAN_MIN : want > SCAN_MAX ? SCAN_MAX : (int)want;
    double dv = x_stop / n;
    point prev = *p0, cur, next;
    double x_prev = 0.0, x_cur = dv;
    at(c, x_cur, &cur);
    next = cur; /* the last cell has no next point */
    /* A dip inside the first cell that rises again before its end is no
     * local minimum of the grid: a smoothed toe can turn N negative within
     * micrometres of O.  Two probes, at dv/256 and dv/16, give the first cell
     * the same tests as the rest (a sign change, a dip of a triple). */
    double xs[4] = {0.0, dv / 256.0, dv / 16.0, dv}, fs[2][4];
    point probe;
    for (int j = 0; j < 4; j++) {
        if (j == 1 || j == 2)
            at(c, xs[j], &probe);
        const point *q = j == 0 ? p0 : j == 3 ? &cur : &probe;
        fs[FN_N][j] = q->N;
        fs[FN_F][j] = q->F;
    }
    double found = -1.0;
    int first_fn = FN_N;
    for (int j = 1; j <= 3 && found < 0.0; j++) {
        double r[2];
        for (int fn = FN_N; fn <= FN_F; fn++)
            r[fn] = first_in(c, fn, xs[j - 1], fs[fn][j - 1], xs[j], fs[fn][j], j < 3, j < 3 ? xs[j + 1] : 0.0,
                             j < 3 ? fs[fn][j + 1] : 0.0);
        found = earliest(c, xs[j - 1], fs[FN_N][j - 1], fs[FN_F][j - 1], r, &first_fn);
    }
    for (int i = 1; i <= n && found < 0.0; i++) {
        int have_next = i < n;
        double x_next = i + 1 == n ? x_stop : (i + 1) * dv;
        if (have_next)
            at(c, x_next, &next);
        double r[2];
        r[FN_N] = first_in(c, FN_N, x_prev, prev.N, x_cur, cur.N, have_next, x_next, have_next ? next.N : 0.0);
        r[FN_F] = first_in(c, FN_F, x_prev, prev.F, x_cur, cur.F, have_next, x_next, have_next ? next.F : 0.0);
        found = earliest(c, x_prev, prev.N, prev.F, r, &first_fn);
        prev = cur;
        x_prev = x_cur;
        cur = next;
        x_cur = x_next;
    }
    *which = first_fn;
    return found;
}

ta_status ta_level_floor_contact(const ta_sim_input *in, double up0, double vp0, double max_time_s,
                                 ta_level_floor_release *out, char *msg, size_t msg_len)
{
    memset(out, 0, sizeof *out);
    const ta_surface *s = &in->surface;
    reduction c = {in, in->speed_mps * in->speed_mps, 0.0, 0.0, in->gravity_mps2, 0, 0.0, 1.0};
    ta_surface_frame f0;
    s->eval(s, 0.0, 0.0, &f0);
    c.evals++;
    c.z0 = f0.r[2];
    const double rho0 = sqrt(dot3(f0.r_u, f0.r_u)), rv0 = sqrt(dot3(f0.r_v, f0.r_v));
    c.L = rho0 * rho0 * up0;

    point p0;
    at(&c, 0.0, &p0);
    const double v_stop = fmin(s->v_top_rad, s->has_v_end ? s->v_end : INFINITY);
    if (!(p0.N > 0.0) || !(v_stop > 0.0)) {
        /* N <= 0 at entry (the engine's start-of-run check): contact ends at O */
        out->event = !(p0.N > 0.0) ? TA_EVENT_CONTACT_LOST
                     : s->v_top_rad <= v_stop ? TA_EVENT_TOP_OF_FILLET : TA_EVENT_END_OF_SURFACE;
        double y[5] = {0.0, 0.0, up0, vp0, 0.0};
        memcpy(out->y, y, sizeof y);
        out->evals = c.evals;
        return TA_OK;
    }

    /* 1. the first root of N or F on (0, v_stop] */
    int first_fn = FN_N;
    double found = scan(&c, v_stop, rv0, &p0, &first_fn);
    ta_event ev = s->v_top_rad <= v_stop ? TA_EVENT_TOP_OF_FILLET : TA_EVENT_END_OF_SURFACE;
    double v_rel = v_stop; /* the release (the turning point if the runner returns) */
    if (found >= 0.0) {
        /* a turning point where N is still > 0 returns the runner to the floor */
        ev = first_fn == FN_F ? TA_EVENT_RETURNED_TO_FLOOR : TA_EVENT_CONTACT_LOST;
        v_rel = found;
    }

    /* 2. time, longitude and path length up to v_rel: v = v_rel (1 - w^2)
     * takes the inverse square root of F at a turning point into a smooth
     * integrand in w; composite Gauss-Legendre in w */
    int panels = QUAD_PANELS;
    double T = 0.0, U = 0.0, P = 0.0;
    for (int k = 0; k < panels; k++) {
        double wa = (double)k / panels, wb = (double)(k + 1) / panels, wm = 0.5 * (wa + wb), wh = 0.5 * (wb - wa);
        for (int j = 0; j < QUAD_NODES; j++) {
            double x = j < 4 ? -GL8[3 - j][0] : GL8[j - 4][0], wt = j < 4 ? GL8[3 - j][1] : GL8[j - 4][1];
            double w = wm + wh * x;
            point q;
            at(&c, v_rel * (1.0 - w * w), &q);
            double dt = q.F > 0.0 ? 2.0 * v_rel * w * sqrt(q.G22 / q.F) : 0.0;
            T += wt * wh * dt;
            U += wt * wh * dt * q.up;
            P += wt * wh * dt * sqrt(fmax(q.speed_sq, 0.0));
        }
    }
    point r;
    at(&c, v_rel, &r);
    if (ev == TA_EVENT_RETURNED_TO_FLOOR) {
        /* the way down mirrors the way up: v(t_r + s) = v(t_r - s), u' the same */
        double y[5] = {2.0 * U, 0.0, up0, -vp0, 2.0 * P};
        memcpy(out->y, y, sizeof y);
        out->t_s = 2.0 * T;
    } else {
        double y[5] = {U, v_rel, r.up, r.vp, P};
        memcpy(out->y, y, sizeof y);
        out->t_s = T;
    }
    out->event = ev;
    out->evals = c.evals;
    if (!(isfinite(out->t_s) && isfinite(out->y[0]) && isfinite(out->y[4]) && isfinite(r.N)))
        return ta_fail(msg, msg_len, TA_ERR_NUMERIC, "the level-floor reduction produced a non-finite result");
    if (out->t_s > max_time_s)
        return ta_fail(msg, msg_len, TA_ERR_NUMERIC,
                       "time bound reached: the contact lasts %.6g s, more than the %g s allowed (the particle "
                       "neither left the fillet nor returned to the floor in time)",
                       out->t_s, max_time_s);
    return TA_OK;
}

/* Time, longitude and path length over the scan coordinate's (0, x_rel],
 * composite Gauss-Legendre in w, with x = x_rel (1 - w^2) when only the end
 * is a turning point, x = x_rel w^2 when only the start is, and x = x_rel
 * (3 w^2 - 2 w^3) when both are: each takes the inverse square root of F at
 * a turning point into a smooth integrand. */
static void segment(reduction *c, double x_rel, int turn_start, int turn_end, double *T, double *U, double *P)
{
    for (int k = 0; k < QUAD_PANELS; k++) {
        double wa = (double)k / QUAD_PANELS, wb = (double)(k + 1) / QUAD_PANELS;
        double wm = 0.5 * (wa + wb), wh = 0.5 * (wb - wa);
        for (int j = 0; j < QUAD_NODES; j++) {
            double xg = j < 4 ? -GL8[3 - j][0] : GL8[j - 4][0], wt = j < 4 ? GL8[3 - j][1] : GL8[j - 4][1];
            double w = wm + wh * xg, x, dxdw;
            if (turn_start && turn_end) {
                x = x_rel * w * w * (3.0 - 2.0 * w);
                dxdw = 6.0 * x_rel * w * (1.0 - w);
            } else if (turn_start) {
                x = x_rel * w * w;
                dxdw = 2.0 * x_rel * w;
            } else {
                x = x_rel * (1.0 - w * w);
                dxdw = 2.0 * x_rel * w;
            }
            point q;
            at(c, x, &q);
            double dt = q.F > 0.0 ? dxdw * sqrt(q.G22 / q.F) : 0.0;
            *T += wt * wh * dt;
            *U += wt * wh * dt * q.up;
            *P += wt * wh * dt * sqrt(fmax(q.speed_sq, 0.0));
        }
    }
}

ta_status ta_level_floor_resume(const ta_sim_input *in, const double y0[5], double max_time_s,
                                ta_level_floor_release *out, char *msg, size_t msg_len)
{
    memset(out, 0, sizeof *out);
    const ta_surface *s = &in->surface;
    reduction c = {in, 0.0, 0.0, 0.0, in->gravity_mps2, 0, y0[1], 1.0};
    ta_surface_frame f0;
    s->eval(s, 0.0, y0[1], &f0);
    c.evals++;
    const double rho = sqrt(dot3(f0.r_u, f0.r_u)), g22 = dot3(f0.r_v, f0.r_v);
    c.z0 = f0.r[2];
    c.L = rho * rho * y0[2];
    c.s0sq = rho * rho * y0[2] * y0[2] + g22 * y0[3] * y0[3];
    const double v_stop = fmin(s->v_top_rad, s->has_v_end ? s->v_end : INFINITY);
    double v = y0[1], dir = y0[3] > 0.0 ? 1.0 : -1.0, T = 0.0, U = 0.0, P = 0.0;
    int turn_start = 0, done = 0;
    ta_event ev = TA_EVENT_CONTACT_LOST;
    /* up or down the profile to the first root of N or F, or to its end (up)
     * or the floor (down); at a turning point the runner turns back */
    for (int seg = 0; seg < 8 && !done; seg++) {
        c.a = v;
        c.dir = dir;
        point p0;
        at(&c, 0.0, &p0);
        double x_stop = dir > 0.0 ? v_stop - v : v;
        if (!(p0.N > 0.0)) { /* N <= 0 where the contact resumes: released again at once */
            ev = TA_EVENT_CONTACT_LOST;
            done = 1;
            break;
        }
        int fn = FN_N;
        double found = x_stop > 0.0 ? scan(&c, x_stop, sqrt(p0.G22), &p0, &fn) : -1.0;
        double x_rel = found >= 0.0 ? found : fmax(x_stop, 0.0);
        int turn_end = found >= 0.0 && fn == FN_F;
        if (x_rel > 0.0)
            segment(&c, x_rel, turn_start, turn_end, &T, &U, &P);
        v = c.a + c.dir * x_rel;
        if (found < 0.0) {
            ev = dir < 0.0 ? TA_EVENT_RETURNED_TO_FLOOR
                 : s->v_top_rad <= v_stop ? TA_EVENT_TOP_OF_FILLET : TA_EVENT_END_OF_SURFACE;
            if (dir < 0.0)
                v = 0.0;
            done = 1;
        } else if (fn == FN_N) {
            ev = TA_EVENT_CONTACT_LOST;
            done = 1;
        } else {
            dir = -dir;
            turn_start = 1;
        }
    }
    if (!done)
        return ta_fail(msg, msg_len, TA_ERR_NUMERIC,
                       "after a landing the runner turns back more than 7 times between two turning points on "
                       "the fillet: it neither leaves it nor returns to the floor");
    c.a = v;
    c.dir = dir;
    point r;
    at(&c, 0.0, &r);
    double y[5] = {y0[0] + U, v, r.up, dir * r.vp, y0[4] + P};
    memcpy(out->y, y, sizeof y);
    out->t_s = T;
    out->event = ev;
    out->evals = c.evals;
    if (!(isfinite(out->t_s) && isfinite(out->y[0]) && isfinite(out->y[4]) && isfinite(r.N)))
        return ta_fail(msg, msg_len, TA_ERR_NUMERIC, "the level-floor reduction produced a non-finite result");
    if (out->t_s > max_time_s)
        return ta_fail(msg, msg_len, TA_ERR_NUMERIC,
                       "time bound reached: the contact lasts %.6g s after a landing, more than the %g s allowed",
                       out->t_s, max_time_s);
    return TA_OK;
}
