/*
 * centreline.c - speed, time and load along a centreline (doc/physics.md section 9),
 * integrated in the station s by an explicit Runge-Kutta method.
 *
 * States: w = v^2 (m^2/s^2) and t (s).  Between consecutive breakpoints (grade
 * stations, curve ends, transition ends) the grade G = tan theta and the plan
 * curvature kappa are linear in s, so the right-hand side is smooth on each
 * piece; the integrator steps exactly onto every breakpoint and never across
 * one, which is what keeps its error control honest at the kinks of theta'
 * and kappa' (and at the jumps of N where theta' jumps).
 *
 * Solver: Dormand-Prince 5(4) (Dormand and Prince 1980; Hairer, Norsett and
 * Wanner, Solving ODEs I, II.5), the 5th-order solution kept, the embedded
 * 4th-order one for the error estimate, weighted RMS norm with rtol and atol as
 * CVODE's, step factor 0.9 err^(-1/5) within [0.2, 5].  The problem is not
 * stiff: its decay rates are the drag rate rho C_d A / m ~ 1e-3 /m and
 * mu kappa ~ 1e-3 /m.  Why not CVODE (as before): its Adams method restarts at
 * order 1 at every one of the pieces (76 on a 1,400 m track, 400,000 with
 * 100,000 curves) and climbs back with ~15 short steps, each paying CVODE's
 * step machinery (Debian's unoptimised build, ta_cvode.h); a one-step method
 * starts every piece at full order with the last piece's step size
 * (tests/bench/bench_speed.c measures both).  Every output station (a sample,
 * a query) is a step's end, so no interpolant is needed.
 *
 * Events (sign changes between the ends of an accepted step):
 *   g0 = w - v_stop^2   falling: the sled has stopped (uphill outrun): a result
 *   g1 = dw/ds          falling: a local maximum of the speed between samples
 *   g2 = d(N^2)/ds / 2  falling: a local maximum of the load between samples
 *   g3 = A              either way: the normal component g cos theta - w theta'
 *                       changes sign (lift-off, landing)
 *   g4 = dA/ds          rising: a local minimum of the normal component
 * A root is located by the Illinois method on g(s_n + u h), each value from a
 * fresh step of size u h from the step's start (as accurate as the step), to
 * 1e-9 m; the run goes on from the earliest root.  A function that is 0 at a
 * step's start has no root in it (a balanced curve keeps w' = 0).
 * The extrema can also sit at a breakpoint (w' and N jump where theta' does)
 * or at the stop, so both one-sided values at every breakpoint and the state
 * at the stop are candidates too.  A load maximum counts only where the sled
 * is in contact (A >= 0); at the edge of a lift-off (A = 0) the load |B| is
 * the contact part's supremum there, so it is a candidate too.  A curve's
 * ends are breakpoints, so every piece lies in one curve or in none, and each
 * curve's extrema (ta_speed_curve_extrema_of) are the run's candidates on its
 * pieces: found as exactly as the run's own.
 *
 * Cost: the curvature at a station is found by bisection over the curves
 * (ordered, not overlapping), so building the pieces is O(n log n) in the
 * number of curves and grade points, and the run is linear in the pieces.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ta_centreline.h"

enum { NSTATE = 2, NROOT = 5 };
enum { IW, IT };
#define MERGE_M 1e-9   /* breakpoints closer than this are one (stations are given to mm) */

/* One smooth piece [a, b]: G = G0 + dG (s - a), kappa = k0 + dk (s - a). */
typedef struct {
    double a, b;
    double G0, dG;
    double k0, dk;
    double z0;          /* height at a relative to the first station */
    long curve;         /* the curve it lies in (index in the centreline's curves), -1 in a straight */
} piece;

struct ta_speed_solver {
    ta_speed_settings settings;
    /* the run in progress */
    const piece *pc;
    double g, mu, drag_rate, w_stop;
    double h;           /* the step size to try next (carried across pieces) */
    long steps, rhs_evals;
    /* buffers reused across runs */
    piece *pieces;
    size_t cap_pieces;
    double *breaks;
    size_t cap_breaks;
    size_t *order;
    size_t cap_order;
    /* the last run's extrema per curve: during a run in w (m^2/s^2) and N/m
     * (m/s^2), -1 where there is none yet; scaled at its end */
    ta_speed_curve_extrema *curve_ext;
    size_t cap_curve_ext, n_curve_ext;
    char error[256];
};

/* ------------------------------------------------------------------ parameters */

void ta_speed_params_fastest(const ta_speed_model *m, double gravity_mps2, ta_speed_params *out)
{
    out->mass_kg = m->mass_kg.hi;
    out->friction_coeff = m->friction_coeff.lo;
    out->drag_area_m2 = m->drag_area_m2.lo;
    out->air_density_kgpm3 = m->air_density_kgpm3.lo;
    out->gravity_mps2 = gravity_mps2;
}

void ta_speed_params_slowest(const ta_speed_model *m, double gravity_mps2, ta_speed_params *out)
{
    out->mass_kg = m->mass_kg.lo;
    out->friction_coeff = m->friction_coeff.hi;
    out->drag_area_m2 = m->drag_area_m2.hi;
    out->air_density_kgpm3 = m->air_density_kgpm3.hi;
    out->gravity_mps2 = gravity_mps2;
}

void ta_speed_settings_defaults(ta_speed_settings *s)
{
    /* rtol 1e-8 gives the speed to ~1e-8 relative (make bench measures it
     * against rtol 1e-12); the atol applies to v^2 ~ 1-2000 m^2/s^2 and t ~ 1-60 s. */
    s->rel_tol = 1e-8;
    s->abs_tol = 1e-8;
    s->max_steps = 100000;
    s->stop_speed_mps = TA_SPEED_STOP_MPS;
}

/* ------------------------------------------------------------------ geometry */

double ta_centreline_length(const ta_centreline *c)
{
    return c->grade[c->n_grade - 1].station_m - c->grade[0].station_m;
}

double ta_centreline_grade(const ta_centreline *c, double s)
{
    const ta_grade_point *g = c->grade;
    size_t n = c->n_grade;
    if (s <= g[0].station_m)
        return g[0].grade_pct;
    if (s >= g[n - 1].station_m)
        return g[n - 1].grade_pct;
    size_t lo = 0, hi = n - 1;   /* g[lo].station <= s < g[hi].station */
    while (hi - lo > 1) {
        size_t mid = lo + (hi - lo) / 2;
        if (g[mid].station_m <= s)
            lo = mid;
        else
            hi = mid;
    }
    double f = (s - g[lo].station_m) / (g[hi].station_m - g[lo].station_m);
    return g[lo].grade_pct + f * (g[hi].grade_pct - g[lo].grade_pct);
}

static double curve_kappa(const ta_curve *cv, double s)
{
    double u = s - cv->start_m, L = cv->length_m, T = cv->transition_m;
    if (u < 0.0 || u > L)
        return 0.0;
    double k = 1.0 / cv->radius_m;
    if (T > 0.0 && u < T)
        return k * u / T;
    if (T > 0.0 && u > L - T)
        return k * (L - u) / T;
    return k;
}

/* The last curve starting at or before s, by bisection (the curves are
 * ordered and do not overlap); -1 before the first. */
static long last_curve_from(const ta_centreline *c, double s)
{
    size_t n = c->n_curves;
    if (n == 0 || s < c->curves[0].start_m)
        return -1;
    size_t lo = 0, hi = n;   /* curves[lo].start <= s < curves[hi].start (hi = n: none) */
    while (hi - lo > 1) {
        size_t mid = lo + (hi - lo) / 2;
        if (c->curves[mid].start_m <= s)
            lo = mid;
        else
            hi = mid;
    }
    return (long)lo;
}

double ta_centreline_curvature(const ta_centreline *c, double s)
{
    /* only the last curve starting at or before s and the one before it (which
     * may end exactly where it starts) can contain s */
    long last = last_curve_from(c, s);
    if (last < 0)
        return 0.0;
    size_t lo = (size_t)last;
    double k = curve_kappa(&c->curves[lo], s);
    if (lo > 0)
        k = fmax(k, curve_kappa(&c->curves[lo - 1], s));
    return k;
}

/* The curve holding station s (the last one starting at or before it, by
 * bisection, if s is within its length), -1 in a straight. */
static long curve_at(const ta_centreline *c, double s)
{
    long lo = last_curve_from(c, s);
    return lo >= 0 && s <= c->curves[lo].start_m + c->curves[lo].length_m ? lo : -1;
}

/* Height change over [a, b] of a grade linear from Ga to Gb (fractions):
 * -integral of sin theta = -(sqrt(1+Gb^2) - sqrt(1+Ga^2)) / G', written so that
 * it neither divides by G' nor cancels when G' is small. */
static double height_change(double a, double b, double Ga, double Gb)
{
    return -(b - a) * (Ga + Gb) / (sqrt(1.0 + Ga * Ga) + sqrt(1.0 + Gb * Gb));
}

/* ------------------------------------------------------------------ pieces */

static int cmp_double(const void *x, const void *y)
{
    double a = *(const double *)x, b = *(const double *)y;
    return (a > b) - (a < b);
}

static int grow(void **buf, size_t *cap, size_t need, size_t size)
{
    if (need <= *cap)
        return 0;
    size_t n = *cap ? *cap : 64;
    while (n < need)
        n *= 2;
    void *p = realloc(*buf, n * size);
    if (!p)
        return -1;
    *buf = p;
    *cap = n;
    return 0;
}

/* Split the centreline into smooth pieces.  Returns the count, 0 on no memory. */
static size_t build_pieces(ta_speed_solver *sv, const ta_centreline *c)
{
    size_t nb = c->n_grade + 4 * c->n_curves;
    if (grow((void **)&sv->breaks, &sv->cap_breaks, nb, sizeof *sv->breaks))
        return 0;
    double first = c->grade[0].station_m, last = c->grade[c->n_grade - 1].station_m;
    size_t k = 0;
    for (size_t i = 0; i < c->n_grade; i++)
        sv->breaks[k++] = c->grade[i].station_m;
    for (size_t i = 0; i < c->n_curves; i++) {
        const ta_curve *cv = &c->curves[i];
        double p[4] = { cv->start_m, cv->start_m + cv->transition_m,
                        cv->start_m + cv->length_m - cv->transition_m, cv->start_m + cv->length_m };
        for (int j = 0; j < 4; j++)
            if (p[j] > first && p[j] < last)
                sv->breaks[k++] = p[j];
    }
    qsort(sv->breaks, k, sizeof *sv->breaks, cmp_double);
    size_t m = 1;
    for (size_t i = 1; i < k; i++)
        if (sv->breaks[i] - sv->breaks[m - 1] > MERGE_M)
            sv->breaks[m++] = sv->breaks[i];
    sv->breaks[m - 1] = last;   /* a merged last break is the last station itself */

    if (grow((void **)&sv->pieces, &sv->cap_pieces, m - 1, sizeof *sv->pieces))
        return 0;
    double z = 0.0;
    for (size_t i = 0; i + 1 < m; i++) {
        piece *p = &sv->pieces[i];
        p->a = sv->breaks[i];
        p->b = sv->breaks[i + 1];
        double L = p->b - p->a;
        double Ga = ta_centreline_grade(c, p->a) / 100.0, Gb = ta_centreline_grade(c, p->b) / 100.0;
        p->G0 = Ga;
        p->dG = (Gb - Ga) / L;
        /* curvature from interior points: exact for a linear function and
         * blind to a jump at an end (a curve without transition) */
        double k1 = ta_centreline_curvature(c, p->a + 0.25 * L);
        double k3 = ta_centreline_curvature(c, p->a + 0.75 * L);
        p->dk = (k3 - k1) / (0.5 * L);
        p->k0 = k1 - p->dk * 0.25 * L;
        p->z0 = z;
        p->curve = curve_at(c, p->a + 0.5 * L);   /* curve ends are breakpoints: a piece is in one or none */
        z += height_change(p->a, p->b, Ga, Gb);
    }
    return m - 1;
}

/* ------------------------------------------------------------------ the mechanics */

typedef struct {
    double G, cos_t, sin_t;
    double dtheta, ddtheta;   /* theta', theta'' */
    double kappa;
    double A, B;              /* N/m = hypot(A, B): A = g cos theta - w theta', B = w kappa */
    double n_per_m;
    double dw;                /* d(w)/ds */
    double dA;                /* dA/ds */
} mech;

static void eval_mech(const ta_speed_solver *sv, const piece *p, double s, double w, mech *m)
{
    double u = s - p->a;
    m->G = p->G0 + p->dG * u;
    double q = 1.0 + m->G * m->G;
    m->cos_t = 1.0 / sqrt(q);
    m->sin_t = m->G * m->cos_t;
    m->dtheta = p->dG / q;
    m->ddtheta = -2.0 * m->G * p->dG * p->dG / (q * q);
    m->kappa = p->k0 + p->dk * u;
    m->A = sv->g * m->cos_t - w * m->dtheta;
    m->B = w * m->kappa;
    m->n_per_m = hypot(m->A, m->B);
    m->dw = 2.0 * sv->g * m->sin_t - 2.0 * sv->mu * m->n_per_m - sv->drag_rate * w;
}

/* dA/ds = -g sin theta theta' - w' theta' - w theta'' */
static double normal_slope(const ta_speed_solver *sv, double w, const mech *m)
{
    return -sv->g * m->sin_t * m->dtheta - m->dw * m->dtheta - w * m->ddtheta;
}

/* d(N^2/m^2)/ds / 2 = A A' + B B' */
static double load_slope(const ta_speed_solver *sv, const piece *p, double w, const mech *m)
{
    double dB = m->dw * m->kappa + w * p->dk;
    return m->A * normal_slope(sv, w, m) + m->B * dB;
}

/* y' = f(s, y); false where the state is outside the model (w <= 0: a trial
 * step overshot the stop) or the result is not finite. */
static bool rhs(ta_speed_solver *sv, double s, const double *y, double *d)
{
    sv->rhs_evals++;
    if (!(y[IW] > 0.0) || !isfinite(y[IW]))
        return false;
    mech m;
    eval_mech(sv, sv->pc, s, y[IW], &m);
    d[IW] = m.dw;
    d[IT] = 1.0 / sqrt(y[IW]);
    return isfinite(m.dw);
}

static void roots(const ta_speed_solver *sv, double s, const double *y, double *gout)
{
    mech m;
    eval_mech(sv, sv->pc, s, y[IW], &m);
    gout[0] = y[IW] - sv->w_stop;
    gout[1] = m.dw;
    gout[2] = load_slope(sv, sv->pc, y[IW], &m);
    gout[3] = m.A;
    gout[4] = normal_slope(sv, y[IW], &m);
}

/* ------------------------------------------------------------------ Dormand-Prince 5(4) */

static const double C2 = 1.0 / 5, C3 = 3.0 / 10, C4 = 4.0 / 5, C5 = 8.0 / 9;
static const double A21 = 1.0 / 5;
static const double A31 = 3.0 / 40, A32 = 9.0 / 40;
static const double A41 = 44.0 / 45, A42 = -56.0 / 15, A43 = 32.0 / 9;
static const double A51 = 19372.0 / 6561, A52 = -25360.0 / 2187, A53 = 64448.0 / 6561, A54 = -212.0 / 729;
static const double A61 = 9017.0 / 3168, A62 = -355.0 / 33, A63 = 46732.0 / 5247, A64 = 49.0 / 176,
                    A65 = -5103.0 / 18656;
static const double B1 = 35.0 / 384, B3 = 500.0 / 1113, B4 = 125.0 / 192, B5 = -2187.0 / 6784, B6 = 11.0 / 84;
/* b - b* (the 4th-order weights 5179/57600, 0, 7571/16695, 393/640,
 * -92097/339200, 187/2100, 1/40) */
static const double E1 = 71.0 / 57600, E3 = -71.0 / 16695, E4 = 71.0 / 1920, E5 = -17253.0 / 339200,
                    E6 = 22.0 / 525, E7 = -1.0 / 40;

/* One step of size h from (s, y) with k1 = f(s, y) given: the 5th-order
 * y_new and the weighted RMS norm of the error estimate into *err.  false
 * where a stage leaves the model. */
static bool dp_step(ta_speed_solver *sv, double s, const double *y, const double *k1, double h, double *y_new,
                    double *k7, double *err)
{
    double k2[NSTATE], k3[NSTATE], k4[NSTATE], k5[NSTATE], k6[NSTATE], z[NSTATE];
    for (int i = 0; i < NSTATE; i++)
        z[i] = y[i] + h * A21 * k1[i];
    if (!rhs(sv, s + C2 * h, z, k2))
        return false;
    for (int i = 0; i < NSTATE; i++)
        z[i] = y[i] + h * (A31 * k1[i] + A32 * k2[i]);
    if (!rhs(sv, s + C3 * h, z, k3))
        return false;
    for (int i = 0; i < NSTATE; i++)
        z[i] = y[i] + h * (A41 * k1[i] + A42 * k2[i] + A43 * k3[i]);
    if (!rhs(sv, s + C4 * h, z, k4))
        return false;
    for (int i = 0; i < NSTATE; i++)
        z[i] = y[i] + h * (A51 * k1[i] + A52 * k2[i] + A53 * k3[i] + A54 * k4[i]);
    if (!rhs(sv, s + C5 * h, z, k5))
        return false;
    for (int i = 0; i < NSTATE; i++)
        z[i] = y[i] + h * (A61 * k1[i] + A62 * k2[i] + A63 * k3[i] + A64 * k4[i] + A65 * k5[i]);
    if (!rhs(sv, s + h, z, k6))
        return false;
    for (int i = 0; i < NSTATE; i++)
        y_new[i] = y[i] + h * (B1 * k1[i] + B3 * k3[i] + B4 * k4[i] + B5 * k5[i] + B6 * k6[i]);
    if (!rhs(sv, s + h, y_new, k7))
        return false;
    double sum = 0.0;
    for (int i = 0; i < NSTATE; i++) {
        double e = h * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i]);
        double wt = sv->settings.abs_tol + sv->settings.rel_tol * fmax(fabs(y[i]), fabs(y_new[i]));
        sum += (e / wt) * (e / wt);
    }
    *err = sqrt(sum / NSTATE);
    return isfinite(*err);
}

/* Advance from (*s, y) towards target (> *s) by one accepted step, at most to
 * target, landing on it exactly when the step reaches it.  k1 = f(*s, y) on
 * entry and f at the new point on return; sv->h is the next step to try.
 * TA_ERR_NUMERIC when the step size underflows or the steps run out. */
static ta_status advance(ta_speed_solver *sv, double *s, double *y, double *k1, double target, long *budget)
{
    double y_new[NSTATE], k7[NSTATE], err = 0.0;
    for (;;) {
        double rest = target - *s;
        double h = fmin(sv->h, rest);
        bool last = h >= rest || rest - h < 1e-3 * h;   /* no sliver left before the target */
        if (last)
            h = rest;
        if (--*budget < 0) {
            snprintf(sv->error, sizeof sv->error,
                     "more than %ld steps without reaching the next output or breakpoint, at station %.6g m",
                     sv->settings.max_steps, *s);
            return TA_ERR_NUMERIC;
        }
        if (!(h > 1e-14 * fmax(fabs(*s), 1.0))) {
            snprintf(sv->error, sizeof sv->error, "the step size underflows at station %.6g m (v^2 %.3g m^2/s^2)",
                     *s, y[IW]);
            return TA_ERR_NUMERIC;
        }
        if (!dp_step(sv, *s, y, k1, h, y_new, k7, &err)) {
            sv->h = 0.25 * h;   /* a stage left the model: overshot the stop */
            continue;
        }
        double factor = err > 0.0 ? 0.9 * pow(err, -0.2) : 5.0;
        factor = fmin(5.0, fmax(0.2, factor));
        if (err > 1.0) {
            sv->h = h * fmin(factor, 0.9);
            continue;
        }
        sv->steps++;
        *s = last ? target : *s + h;
        memcpy(y, y_new, sizeof y_new);
        memcpy(k1, k7, sizeof k7);
        /* the step to try next: the controller's, not the cut one landing on a target */
        sv->h = last && h < sv->h ? sv->h : h * factor;
        return TA_OK;
    }
}

/* The state at s0 + u h (0 < u <= 1) by one fresh step from (s0, y0), and
 * the event functions there.  false when the step leaves the model. */
static bool state_at(ta_speed_solver *sv, double s0, const double *y0, const double *k0, double h, double u,
                     double *y, double *g)
{
    double k7[NSTATE], err;
    if (!dp_step(sv, s0, y0, k0, u * h, y, k7, &err))
        return false;
    roots(sv, s0 + u * h, y, g);
    return true;
}

static bool crosses(int k, double a, double b)
{
    static const int DIR[NROOT] = { -1, -1, -1, 0, 1 };   /* falling, falling, falling, either, rising */
    if (a == 0.0)
        return false;
    if (DIR[k] < 0)
        return a > 0.0 && b <= 0.0;
    if (DIR[k] > 0)
        return a < 0.0 && b >= 0.0;
    return (a > 0.0 && b <= 0.0) || (a < 0.0 && b >= 0.0);
}

/* The earliest root in the step from (s0, y0) to s1 whose event values are
 * g0 and g1: *u (fraction of the step), found[k] set for every function
 * rooted there.  false when there is none. */
static bool locate(ta_speed_solver *sv, double s0, const double *y0, const double *k0, double s1, const double *ga,
                   const double *gb, double *u_out, int *found)
{
    double h = s1 - s0, best = 2.0;
    double y[NSTATE], g[NROOT];
    double ub[NROOT];
    for (int k = 0; k < NROOT; k++) {
        ub[k] = 2.0;
        if (!crosses(k, ga[k], gb[k]))
            continue;
        /* Illinois: the false position with the stale end's value halved */
        double lo = 0.0, hi = 1.0, flo = ga[k], fhi = gb[k];
        int side = 0;
        for (int it = 0; it < 100 && (hi - lo) * h > 1e-9; it++) {
            double u = (flo * hi - fhi * lo) / (flo - fhi);
            if (!(u > lo && u < hi))
                u = 0.5 * (lo + hi);
            if (!state_at(sv, s0, y0, k0, h, u, y, g)) {
                hi = u;   /* beyond the stop: the root is before */
                fhi = flo > 0.0 ? -fabs(fhi) : fabs(fhi);
                continue;
            }
            if (crosses(k, flo, g[k]) || g[k] == 0.0) {
                hi = u;
                fhi = g[k];
                if (side == -1)
                    flo *= 0.5;
                side = -1;
            } else {
                lo = u;
                flo = g[k];
                if (side == 1)
                    fhi *= 0.5;
                side = 1;
            }
        }
        ub[k] = hi;
        best = fmin(best, hi);
    }
    if (best > 1.0)
        return false;
    for (int k = 0; k < NROOT; k++)
        found[k] = ub[k] <= best + 1e-9 / fabs(h);
    *u_out = best;
    return true;
}

/* ------------------------------------------------------------------ create and destroy */

ta_speed_solver *ta_speed_solver_create(const ta_speed_settings *settings, char *msg, size_t msg_len)
{
    ta_status st;
    return ta_speed_solver_create_status(settings, &st, msg, msg_len);
}

ta_speed_solver *ta_speed_solver_create_status(const ta_speed_settings *settings, ta_status *st, char *msg,
                                               size_t msg_len)
{
    ta_speed_settings set;
    if (settings)
        set = *settings;
    else
        ta_speed_settings_defaults(&set);
    if (!(set.rel_tol > 0.0 && set.rel_tol < 1.0 && set.abs_tol > 0.0 && isfinite(set.abs_tol) &&
          set.max_steps > 0 && set.stop_speed_mps > 0.0 && isfinite(set.stop_speed_mps))) {
        *st = ta_fail(msg, msg_len, TA_ERR_INPUT,
                      "speed solver settings out of range: rel_tol %g (in (0, 1)), abs_tol %g (> 0), max_steps "
                      "%ld (> 0), stop speed %g m/s (> 0)", set.rel_tol, set.abs_tol, set.max_steps,
                      set.stop_speed_mps);
        return NULL;
    }
    ta_speed_solver *sv = calloc(1, sizeof *sv);
    if (!sv) {
        *st = ta_fail(msg, msg_len, TA_ERR_NOMEM, "out of memory creating the speed solver");
        return NULL;
    }
    sv->settings = set;
    *st = TA_OK;
    return sv;
}

void ta_speed_solver_free(ta_speed_solver *sv)
{
    if (!sv)
        return;
    free(sv->pieces);
    free(sv->breaks);
    free(sv->order);
    free(sv->curve_ext);
    free(sv);
}

const char *ta_speed_error(const ta_speed_solver *sv) { return sv->error; }

const ta_speed_curve_extrema *ta_speed_curve_extrema_of(const ta_speed_solver *sv, size_t *n)
{
    *n = sv->n_curve_ext;
    return sv->n_curve_ext ? sv->curve_ext : NULL;
}

/* ------------------------------------------------------------------ the run */

const char *ta_speed_params_problem(const ta_speed_params *p, double *got)
{
    const char *bad = NULL;
    if (!(isfinite(p->mass_kg) && p->mass_kg > 0.0))
        bad = "mass must be > 0 kg", *got = p->mass_kg;
    else if (!(isfinite(p->friction_coeff) && p->friction_coeff >= 0.0 && p->friction_coeff <= 1.0))
        bad = "friction must be within [0, 1]", *got = p->friction_coeff;
    else if (!(isfinite(p->drag_area_m2) && p->drag_area_m2 >= 0.0))
        bad = "drag area must be >= 0 m^2", *got = p->drag_area_m2;
    else if (!(isfinite(p->air_density_kgpm3) && p->air_density_kgpm3 >= 0.0))
        bad = "air density must be >= 0 kg/m^3", *got = p->air_density_kgpm3;
    else if (!(isfinite(p->gravity_mps2) && p->gravity_mps2 > 0.0))
        bad = "gravity must be > 0 m/s^2", *got = p->gravity_mps2;
    return bad;
}

static ta_status check_params(ta_speed_solver *sv, const ta_centreline *c, const ta_speed_params *p)
{
    double got = 0.0;
    const char *bad = ta_speed_params_problem(p, &got);
    if (!bad && c->n_grade < 2)
        bad = "the centreline needs at least two grade points", got = (double)c->n_grade;
    else if (!bad && !(isfinite(c->start_speed_mps) && c->start_speed_mps > sv->settings.stop_speed_mps))
        bad = "the start speed must be above the stopping speed (the solver's stop_speed_mps, 0.01 m/s by "
              "default): at or below it the sled counts as stopped at the first station",
        got = c->start_speed_mps;
    for (size_t i = 1; !bad && i < c->n_grade; i++)
        if (!(c->grade[i].station_m - c->grade[i - 1].station_m > 1e3 * MERGE_M))
            bad = "grade stations must increase by more than 1e-6 m", got = c->grade[i].station_m;
    if (bad) {
        snprintf(sv->error, sizeof sv->error, "%s (got %g)", bad, got);
        return TA_ERR_INPUT;
    }
    return TA_OK;
}

static void fill_sample(const ta_speed_solver *sv, const piece *p, double s, double w, double t,
                        ta_speed_sample *out)
{
    mech m;
    eval_mech(sv, p, s, w, &m);
    out->station_m = s;
    out->speed_mps = sqrt(fmax(w, 0.0));
    out->time_s = t;
    out->g_load = m.n_per_m / sv->g;
    out->normal_g = m.A / sv->g;
    out->height_m = p->z0 + height_change(p->a, s, p->G0, m.G);
}

/* Outputs (samples and queries) walked in station order. */
typedef struct {
    double first, last, interval;
    long k;                         /* next sample index */
    bool last_done, sampling;
    ta_speed_sample_fn fn;
    void *ctx;
    ta_speed_query *q;
    const size_t *order;
    size_t nq, iq;                  /* next query in order */
} outputs;

static double next_sample_station(const outputs *o)
{
    if (!o->sampling || o->last_done)
        return INFINITY;
    if (o->interval > 0.0) {
        double x = o->first + (double)o->k * o->interval;
        if (x < o->last - MERGE_M)
            return x;
    } else if (o->k == 0) {
        return o->first;
    }
    return o->last;
}

static double next_output(const outputs *o)
{
    double x = next_sample_station(o);
    if (o->iq < o->nq)
        x = fmin(x, o->q[o->order[o->iq]].station_m);
    return x;
}

/* Emit every output at station x (within MERGE_M) from the state (w, t). */
static void emit_at(const ta_speed_solver *sv, outputs *o, const piece *p, double x, double w, double t)
{
    ta_speed_sample smp;
    fill_sample(sv, p, x, w, t, &smp);
    while (o->iq < o->nq && o->q[o->order[o->iq]].station_m <= x + MERGE_M) {
        ta_speed_query *q = &o->q[o->order[o->iq++]];
        q->reached = true;
        q->at = smp;
        q->at.station_m = q->station_m;
    }
    double xs = next_sample_station(o);
    if (xs <= x + MERGE_M) {
        smp.station_m = xs;
        if (xs >= o->last - MERGE_M)
            o->last_done = true;
        else
            o->k++;
        if (o->fn(&smp, o->ctx) != 0)
            o->sampling = false;
    }
}

typedef struct {
    double station;
    size_t index;
} keyed;

static int cmp_keyed(const void *x, const void *y)
{
    const keyed *a = x, *b = y;
    if (a->station != b->station)
        return (a->station > b->station) - (a->station < b->station);
    return (a->index > b->index) - (a->index < b->index);
}

static const size_t *sort_queries(ta_speed_solver *sv, const ta_speed_query *q, size_t n)
{
    if (grow((void **)&sv->order, &sv->cap_order, n ? n : 1, sizeof *sv->order))
        return NULL;
    bool sorted = true;
    for (size_t i = 0; i < n; i++) {
        sv->order[i] = i;
        sorted = sorted && (i == 0 || q[i - 1].station_m <= q[i].station_m);
    }
    if (sorted)
        return sv->order;   /* the usual case: sections and splits in station order */
    /* O(n log n) for any order (a track may have 100,000 sections): by station,
     * ties in input order */
    keyed *k = malloc(n * sizeof *k);
    if (!k)
        return NULL;
    for (size_t i = 0; i < n; i++)
        k[i] = (keyed){ q[i].station_m, i };
    qsort(k, n, sizeof *k, cmp_keyed);
    for (size_t i = 0; i < n; i++)
        sv->order[i] = k[i].index;
    free(k);
    return sv->order;
}

static void candidate(double value, double station, double *best, double *best_station)
{
    if (value > *best) {
        *best = value;
        *best_station = station;
    }
}

/* The extrema of one run, in m^2/s^2 and m/s^2 (scaled at the end). */
typedef struct {
    double w_max, w_max_at;
    double n_max, n_max_at;     /* the load, in contact only */
    double a_min, a_min_at;     /* the normal component A */
    bool lift_off;
    double lift_off_at;
} extrema;

/* The state (s, w) with its mechanics m as a candidate for every extremum,
 * the run's and (ce, NULL in a straight) its curve's.  edge: a root of A (the
 * edge of a lift-off), where the load counts as in contact whatever the sign
 * of A's rounding. */
static void candidates(extrema *e, ta_speed_curve_extrema *ce, double s, double w, const mech *m, bool edge)
{
    if (ce) {
        ce->reached = true;
        candidate(w, s, &ce->max_speed_mps, &ce->max_speed_station_m);
        if (m->A >= 0.0 || edge)
            candidate(edge ? fabs(m->B) : m->n_per_m, s, &ce->max_g_load, &ce->max_g_load_station_m);
    }
    candidate(w, s, &e->w_max, &e->w_max_at);
    if (m->A >= 0.0 || edge)
        candidate(edge ? fabs(m->B) : m->n_per_m, s, &e->n_max, &e->n_max_at);
    if (-m->A > -e->a_min) {
        e->a_min = m->A;
        e->a_min_at = s;
    }
    if (m->A < 0.0 && !edge && !e->lift_off) {
        e->lift_off = true;
        e->lift_off_at = s;
    }
}

ta_status ta_speed_predict(ta_speed_solver *sv, const ta_centreline *c, const ta_speed_params *p,
                           double sample_interval_m, ta_speed_sample_fn on_sample, void *ctx,
                           ta_speed_query *queries, size_t n_queries, ta_speed_result *out)
{
    sv->error[0] = '\0';
    memset(out, 0, sizeof *out);
    ta_status st = check_params(sv, c, p);
    if (st != TA_OK)
        return st;
    const double first = c->grade[0].station_m, last = c->grade[c->n_grade - 1].station_m;
    for (size_t i = 0; i < n_queries; i++) {
        queries[i].reached = false;
        if (!(queries[i].station_m >= first - MERGE_M && queries[i].station_m <= last + MERGE_M)) {
            snprintf(sv->error, sizeof sv->error, "station %g m is outside the centreline [%g, %g] m",
                     queries[i].station_m, first, last);
            return TA_ERR_INPUT;
        }
    }
    sv->n_curve_ext = 0;
    size_t np = build_pieces(sv, c);
    const size_t *order = sort_queries(sv, queries, n_queries);
    if (np == 0 || !order ||
        grow((void **)&sv->curve_ext, &sv->cap_curve_ext, c->n_curves ? c->n_curves : 1, sizeof *sv->curve_ext)) {
        snprintf(sv->error, sizeof sv->error, "out of memory");
        return TA_ERR_NOMEM;
    }
    sv->g = p->gravity_mps2;
    sv->mu = p->friction_coeff;
    sv->drag_rate = p->air_density_kgpm3 * p->drag_area_m2 / p->mass_kg;
    sv->w_stop = sv->settings.stop_speed_mps * sv->settings.stop_speed_mps;

    outputs o = { first, last, sample_interval_m, 0, false, on_sample != NULL, on_sample, ctx,
                  queries, order, n_queries, 0 };
    out->first_station_m = first;
    out->last_station_m = last;
    out->n_pieces = np;

    double y[NSTATE] = { c->start_speed_mps * c->start_speed_mps, 0.0 }, k1[NSTATE];
    extrema ex = { -1.0, first, -1.0, first, INFINITY, first, false, first };
    for (size_t i = 0; i < c->n_curves; i++)
        sv->curve_ext[i] = (ta_speed_curve_extrema){ false, -1.0, c->curves[i].start_m, -1.0, c->curves[i].start_m };
    sv->steps = sv->rhs_evals = 0;
    /* the first step: a few metres, or less on a short piece; the controller
     * takes it from there and the next pieces start with its last step */
    sv->h = 1.0;
    double s = first;

    for (size_t ip = 0; ip < np; ip++) {
        const piece *pc = &sv->pieces[ip];
        const bool final_piece = ip + 1 == np;
        sv->pc = pc;
        ta_speed_curve_extrema *ce = pc->curve >= 0 ? &sv->curve_ext[pc->curve] : NULL;
        mech m;
        eval_mech(sv, pc, pc->a, y[IW], &m);
        candidates(&ex, ce, pc->a, y[IW], &m, false);
        while (next_output(&o) <= pc->a + MERGE_M)
            emit_at(sv, &o, pc, next_output(&o), y[IW], y[IT]);

        s = pc->a;
        if (!rhs(sv, s, y, k1)) {
            snprintf(sv->error, sizeof sv->error, "the right-hand side is not finite at station %.6g m", s);
            return TA_ERR_NUMERIC;
        }
        double g_prev[NROOT];
        roots(sv, s, y, g_prev);
        long budget = sv->settings.max_steps;
        bool stopped = false;
        while (s < pc->b) {
            /* an output within MERGE_M of the piece's end is emitted at the
             * next piece's start (or below, after the final piece) */
            double x = next_output(&o);
            double target = x < pc->b - MERGE_M ? x : pc->b;
            if (target <= s + MERGE_M) {
                emit_at(sv, &o, pc, s, y[IW], y[IT]);   /* already there (a repeated station) */
                continue;
            }
            double s0 = s, y0[NSTATE], k0[NSTATE], g_new[NROOT];
            memcpy(y0, y, sizeof y0);
            memcpy(k0, k1, sizeof k0);
            if ((st = advance(sv, &s, y, k1, target, &budget)) != TA_OK)
                return st;
            roots(sv, s, y, g_new);
            double u;
            int found[NROOT] = { 0, 0, 0, 0, 0 };
            if (locate(sv, s0, y0, k0, s, g_prev, g_new, &u, found)) {
                /* the run goes on from the earliest root */
                double h = s - s0;
                if (u < 1.0 && !state_at(sv, s0, y0, k0, h, u, y, g_new)) {
                    snprintf(sv->error, sizeof sv->error, "the state at a root near %.6g m left the model",
                             s0 + u * h);
                    return TA_ERR_NUMERIC;
                }
                s = u < 1.0 ? s0 + u * h : s;
                if (!rhs(sv, s, y, k1)) {
                    snprintf(sv->error, sizeof sv->error, "the right-hand side is not finite at station %.6g m", s);
                    return TA_ERR_NUMERIC;
                }
                eval_mech(sv, pc, s, y[IW], &m);
                /* every kind of root is a candidate for every extremum: a
                 * candidate that is not an extremum never beats the true one */
                candidates(&ex, ce, s, y[IW], &m, found[3] != 0);
                if (found[3] && g_prev[3] > 0.0 && !ex.lift_off) {
                    ex.lift_off = true;   /* A falls through 0 here */
                    ex.lift_off_at = s;
                }
                memcpy(g_prev, g_new, sizeof g_prev);
                for (int k = 0; k < NROOT; k++)
                    if (found[k])
                        g_prev[k] = 0.0;   /* this root is behind: no second one from here */
                if (found[0]) {
                    stopped = true;
                    break;
                }
                continue;
            }
            memcpy(g_prev, g_new, sizeof g_prev);
            if (s < pc->b && s == target) {
                emit_at(sv, &o, pc, s, y[IW], y[IT]);
                budget = sv->settings.max_steps;   /* the bound is between outputs, as CVODE's per call */
            }
        }

        if (stopped) {
            /* w is smooth and falling through w_stop: extrapolate to w = 0 */
            eval_mech(sv, pc, s, y[IW], &m);
            double ds = m.dw < 0.0 ? y[IW] / -m.dw : 0.0;
            double s_stop = fmin(s + ds, pc->b);
            /* the stretch from the stop event to the standstill: the load
             * there is the largest where it rises towards the stop */
            candidates(&ex, ce, s, y[IW], &m, false);
            eval_mech(sv, pc, s_stop, 0.0, &m);
            candidates(&ex, ce, s_stop, 0.0, &m, false);
            if (o.sampling && !o.last_done) {
                /* v falls as sqrt(s_stop - s): the time to stop is 2 ds / v */
                ta_speed_sample smp;
                fill_sample(sv, pc, s_stop, 0.0, y[IT] + 2.0 * ds / sqrt(y[IW]), &smp);
                on_sample(&smp, ctx);
            }
            out->stopped = true;
            out->stopped_at_m = s_stop;
            out->finish_speed_mps = 0.0;
            break;
        }
        eval_mech(sv, pc, pc->b, y[IW], &m);
        candidates(&ex, ce, pc->b, y[IW], &m, false);
        if (final_piece) {
            while (next_output(&o) <= pc->b + MERGE_M)
                emit_at(sv, &o, pc, next_output(&o), y[IW], y[IT]);
            out->finish_time_s = y[IT];
            out->finish_speed_mps = sqrt(y[IW]);
        }
    }
    out->max_speed_mps = sqrt(ex.w_max);
    out->max_speed_station_m = ex.w_max_at;
    /* never in contact at all: no load to report (the lift-off says why) */
    out->max_g_load = ex.n_max >= 0.0 ? ex.n_max / sv->g : 0.0;
    out->max_g_load_station_m = ex.n_max_at;
    out->lift_off = ex.lift_off;
    out->lift_off_station_m = ex.lift_off ? ex.lift_off_at : NAN;
    out->min_normal_g = ex.a_min / sv->g;
    out->min_normal_station_m = ex.a_min_at;
    out->steps = sv->steps;
    out->rhs_evals = sv->rhs_evals;
    for (size_t i = 0; i < c->n_curves; i++) {
        ta_speed_curve_extrema *ce = &sv->curve_ext[i];
        ce->max_speed_mps = ce->reached ? sqrt(ce->max_speed_mps) : 0.0;
        ce->max_g_load = ce->max_g_load >= 0.0 ? ce->max_g_load / sv->g : 0.0;
    }
    if (!isfinite(out->max_speed_mps) || !isfinite(out->max_g_load) ||
        (!out->stopped && !isfinite(out->finish_time_s))) {
        snprintf(sv->error, sizeof sv->error, "the prediction produced a non-finite result");
        return TA_ERR_NUMERIC;
    }
    sv->n_curve_ext = c->n_curves;
    return TA_OK;
}
