/*
 * profile_fit.c - floor line + wall line + circular fillet fitted to a
 * measured profile by least squares on the geometric distance (issue 12).
 *
 * Parameters x = (y_C, z_C, a_f, a_w, r): the corner C where the floor line
 * meets the wall line, the floor's cross slope a_f (positive rising towards
 * the wall), the wall's lean a_w (positive when its top leans away from the
 * track) and the fillet radius r.  With the floor direction away from the wall
 * d_f = (-cos a_f, -sin a_f) and the wall direction upwards
 * d_w = (sin a_w, cos a_w), the interior angle is theta = pi/2 + a_f + a_w; the
 * arc of radius r tangent to both lines has its centre on the bisector at
 * r / sin(theta/2) from C and meets the lines at L = r / tan(theta/2) from C.
 *
 * The residual of a point is its signed distance from that composite curve
 * (floor ray, arc, wall ray: the smallest in magnitude; positive on the track
 * side).  The curve is C1, so the residuals are C1 in x near the optimum,
 * which is what the Gauss linearisation behind the standard errors needs.
 *
 * Minimiser: NLopt LN_BOBYQA (derivative-free, quadratic models suit a sum of
 * squares) from two starting points (floor and wall lines through the first
 * and last quarter, and tenth, of the points), the better kept.  Standard
 * errors: cov = s^2 (J^T J)^-1 with s^2 = RSS / (n - 5) and J the Jacobian of
 * the residuals by central differences, the textbook nonlinear least-squares
 * estimate; tests/test_profile.c checks it against the scatter of 200 seeded
 * fits.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <nlopt.h>

#include "ta_profile.h"

enum { P_YC, P_ZC, P_AF, P_AW, P_R, NP };
#define FIT_MAX_EVALS 20000
#define FIT_GN_STEPS 10
#define FIT_ANGLE_BOUND 0.6 /* rad: floors and walls further from level / plumb than ~34 deg are not a fillet */

/* sqrt(a^2 + b^2): the coordinates are metres, far from overflow, and
 * libm's hypot costs several times more in the fit's inner loop. */
static inline double len2(double a, double b)
{
    return sqrt(a * a + b * b);
}

typedef struct {
    const double *y, *z;
    size_t n;
    int evals;
} fit_ctx;

typedef struct {
    double df[2], dw[2], nf[2], nw[2];
    double tf[2], tw[2], centre[2];
    double r;
} geometry;

static void geometry_of(const double *x, geometry *g)
{
    g->df[0] = -cos(x[P_AF]);
    g->df[1] = -sin(x[P_AF]);
    g->dw[0] = sin(x[P_AW]);
    g->dw[1] = cos(x[P_AW]);
    g->nf[0] = -sin(x[P_AF]);
    g->nf[1] = cos(x[P_AF]);
    g->nw[0] = -cos(x[P_AW]);
    g->nw[1] = sin(x[P_AW]);
    double half = 0.5 * (M_PI / 2.0 + x[P_AF] + x[P_AW]);
    double L = x[P_R] / tan(half), D = x[P_R] / sin(half);
    double b[2] = {g->df[0] + g->dw[0], g->df[1] + g->dw[1]};
    double bl = len2(b[0], b[1]);
    for (int i = 0; i < 2; i++) {
        g->tf[i] = (i ? x[P_ZC] : x[P_YC]) + L * g->df[i];
        g->tw[i] = (i ? x[P_ZC] : x[P_YC]) + L * g->dw[i];
        g->centre[i] = (i ? x[P_ZC] : x[P_YC]) + D * b[i] / bl;
    }
    g->r = x[P_R];
}

/* Signed distance of (py, pz) from the composite curve, positive on the track side. */
static double residual(const geometry *g, double py, double pz)
{
    double best = HUGE_VAL;
    /* floor ray from the toe along d_f (clamped to the toe) */
    double q[2] = {py - g->tf[0], pz - g->tf[1]};
    double s = q[0] * g->df[0] + q[1] * g->df[1];
    double h = q[0] * g->nf[0] + q[1] * g->nf[1];
    double d = s >= 0.0 ? h : copysign(len2(q[0], q[1]), h);
    best = d;
    double sf = s;
    /* wall ray from the top of the fillet along d_w */
    q[0] = py - g->tw[0];
    q[1] = pz - g->tw[1];
    s = q[0] * g->dw[0] + q[1] * g->dw[1];
    h = q[0] * g->nw[0] + q[1] * g->nw[1];
    d = s >= 0.0 ? h : copysign(len2(q[0], q[1]), h);
    if (fabs(d) < fabs(best))
        best = d;
    /* the arc, for points in its sector (behind both tangent points' normals) */
    if (sf < 0.0 && s < 0.0) {
        d = g->r - len2(py - g->centre[0], pz - g->centre[1]);
        if (fabs(d) < fabs(best))
            best = d;
    }
    return best;
}

static double rss(const double *x, const fit_ctx *c)
{
    geometry g;
    geometry_of(x, &g);
    double sum = 0.0;
    for (size_t i = 0; i < c->n; i++) {
        double e = residual(&g, c->y[i], c->z[i]);
        sum += e * e;
    }
    return sum;
}

static double objective(unsigned n, const double *x, double *grad, void *data)
{
    (void)n;
    (void)grad;
    fit_ctx *c = data;
    c->evals++;
    return rss(x, c);
}

/* Least-squares line b = p + q a through points [from, to). */
static void line_fit(const double *a, const double *b, size_t from, size_t to, double *p, double *q)
{
    double sa = 0, sb = 0, saa = 0, sab = 0, m = (double)(to - from);
    for (size_t i = from; i < to; i++) {
        sa += a[i];
        sb += b[i];
        saa += a[i] * a[i];
        sab += a[i] * b[i];
    }
    double den = m * saa - sa * sa;
    *q = fabs(den) > 1e-300 ? (m * sab - sa * sb) / den : 0.0;
    *p = (sb - *q * sa) / m;
}

/* Starting point: floor through the first `part` of the points, wall through the last. */
static void start_point(const fit_ctx *c, double part, double *x)
{
    size_t k = (size_t)ceil(part * (double)c->n);
    if (k < 2)
        k = 2;
    double zf0, zf1, yw0, yw1;
    line_fit(c->y, c->z, 0, k, &zf0, &zf1);        /* z = zf0 + zf1 y */
    line_fit(c->z, c->y, c->n - k, c->n, &yw0, &yw1); /* y = yw0 + yw1 z */
    /* corner: z = zf0 + zf1 (yw0 + yw1 z) */
    double den = 1.0 - zf1 * yw1;
    double zc = fabs(den) > 1e-12 ? (zf0 + zf1 * yw0) / den : zf0;
    double yc = yw0 + yw1 * zc;
    x[P_YC] = yc;
    x[P_ZC] = zc;
    x[P_AF] = fmax(fmin(atan(zf1), FIT_ANGLE_BOUND), -FIT_ANGLE_BOUND);
    x[P_AW] = fmax(fmin(atan(yw1), FIT_ANGLE_BOUND), -FIT_ANGLE_BOUND);
    double dmin = HUGE_VAL;
    for (size_t i = 0; i < c->n; i++)
        dmin = fmin(dmin, len2(c->y[i] - yc, c->z[i] - zc));
    double half = 0.5 * (M_PI / 2.0 + x[P_AF] + x[P_AW]);
    x[P_R] = fmax(dmin / (1.0 / sin(half) - 1.0), 1e-3);
}

static nlopt_result minimise(fit_ctx *c, const double *lb, const double *ub, double *x, double *f)
{
    nlopt_opt opt = nlopt_create(NLOPT_LN_BOBYQA, NP);
    if (!opt)
        return NLOPT_OUT_OF_MEMORY;
    nlopt_result code = nlopt_set_lower_bounds(opt, lb);
    if (code > 0) code = nlopt_set_upper_bounds(opt, ub);
    if (code > 0) code = nlopt_set_min_objective(opt, objective, c);
    if (code > 0) code = nlopt_set_maxeval(opt, FIT_MAX_EVALS);
    if (code > 0) code = nlopt_set_xtol_rel(opt, 1e-12);
    if (code > 0) code = nlopt_set_ftol_rel(opt, 1e-15);
    double step[NP] = {0.01, 0.01, 0.01, 0.01, 0.1 * x[P_R]};
    if (code > 0) code = nlopt_set_initial_step(opt, step);
    if (code > 0) {
        for (int i = 0; i < NP; i++)
            x[i] = fmin(fmax(x[i], lb[i]), ub[i]);
        code = nlopt_optimize(opt, x, f);
    }
    nlopt_destroy(opt);
    return code;
}

/* Jacobian of the residuals at x by central differences (n x NP, row major). */
static void jacobian(const double *x, const double *y, const double *z, size_t n, double *J)
{
    const double scale[NP] = {1e-2, 1e-2, 1e-3, 1e-3, 1e-2};
    for (int j = 0; j < NP; j++) {
        double h = 1e-5 * fmax(fabs(x[j]), scale[j]), xp[NP], xm[NP];
        memcpy(xp, x, sizeof xp);
        memcpy(xm, x, sizeof xm);
        xp[j] += h;
        xm[j] -= h;
        geometry gp, gm;
        geometry_of(xp, &gp);
        geometry_of(xm, &gm);
        for (size_t i = 0; i < n; i++)
            J[i * NP + j] = (residual(&gp, y[i], z[i]) - residual(&gm, y[i], z[i])) / (2.0 * h);
    }
}

/* Invert the symmetric positive definite 5x5 matrix a in place (Gauss-Jordan
 * with partial pivoting).  Returns 0, or -1 if singular. */
static int invert(double a[NP][NP])
{
    double inv[NP][NP];
    for (int i = 0; i < NP; i++)
        for (int j = 0; j < NP; j++)
            inv[i][j] = i == j;
    for (int col = 0; col < NP; col++) {
        int piv = col;
        for (int i = col + 1; i < NP; i++)
            if (fabs(a[i][col]) > fabs(a[piv][col]))
                piv = i;
        if (!(fabs(a[piv][col]) > 0.0))
            return -1;
        for (int j = 0; j < NP; j++) {
            double t = a[col][j];
            a[col][j] = a[piv][j];
            a[piv][j] = t;
            t = inv[col][j];
            inv[col][j] = inv[piv][j];
            inv[piv][j] = t;
        }
        double d = a[col][col];
        for (int j = 0; j < NP; j++) {
            a[col][j] /= d;
            inv[col][j] /= d;
        }
        for (int i = 0; i < NP; i++) {
            if (i == col)
                continue;
            double m = a[i][col];
            for (int j = 0; j < NP; j++) {
                a[i][j] -= m * a[col][j];
                inv[i][j] -= m * inv[col][j];
            }
        }
    }
    memcpy(a, inv, sizeof inv);
    return 0;
}

ta_status ta_profile_fit_points(const double *y_m, const double *z_m, size_t n, ta_profile_fit *out, char *msg,
                                size_t msg_len)
{
    memset(out, 0, sizeof *out);
    out->n_points = n;
    if (n < TA_PROFILE_MIN_POINTS) {
        return ta_fail(msg, msg_len, TA_ERR_INPUT,
                     "a fit needs at least %d points (got %zu)", TA_PROFILE_MIN_POINTS, n);
    }
    fit_ctx c = {y_m, z_m, n, 0};
    double ymin = HUGE_VAL, ymax = -HUGE_VAL, zmin = HUGE_VAL, zmax = -HUGE_VAL;
    for (size_t i = 0; i < n; i++) {
        ymin = fmin(ymin, y_m[i]);
        ymax = fmax(ymax, y_m[i]);
        zmin = fmin(zmin, z_m[i]);
        zmax = fmax(zmax, z_m[i]);
    }
    double span = fmax(ymax - ymin, zmax - zmin);
    const double lb[NP] = {ymin - span, zmin - span, -FIT_ANGLE_BOUND, -FIT_ANGLE_BOUND, 1e-6};
    const double ub[NP] = {ymax + span, zmax + span, FIT_ANGLE_BOUND, FIT_ANGLE_BOUND, 2.0 * span + 1e-3};

    const double parts[2] = {0.25, 0.10};
    double best[NP], best_f = HUGE_VAL;
    nlopt_result last = NLOPT_FAILURE;
    for (int k = 0; k < 2; k++) {
        double x[NP], f = HUGE_VAL;
        start_point(&c, parts[k], x);
        nlopt_result code = minimise(&c, lb, ub, x, &f);
        if (code == NLOPT_OUT_OF_MEMORY) {
            return ta_fail(msg, msg_len, TA_ERR_NOMEM, "NLopt: out of memory in the profile fit");
        }
        last = code;
        if (code > 0 && f < best_f) {
            best_f = f;
            memcpy(best, x, sizeof best);
        }
    }
    out->evaluations = c.evals;
    if (!(best_f < HUGE_VAL)) {
        return ta_fail(msg, msg_len, TA_ERR_NUMERIC,
                     "the profile fit failed: NLopt %s", nlopt_result_to_string(last));
    }

    /* Jacobian of the residuals by central differences */
    double *J = malloc(n * NP * sizeof *J);
    if (!J) {
        return ta_fail(msg, msg_len, TA_ERR_NOMEM, "out of memory in the profile fit");
    }
    /* Gauss-Newton from NLopt's optimum: the direction of the radius is the
     * flattest of the sum of squares (the floor and wall points do not see r),
     * and BOBYQA's trust region can stop short along it by a fraction of a
     * standard error, which would add scatter the standard error does not
     * account for.  A few Gauss-Newton steps settle it to rounding. */
    double jtj[NP][NP];
    for (int it = 0;; it++) {
        jacobian(best, y_m, z_m, n, J);
        double g[NP] = {0};
        geometry gb;
        geometry_of(best, &gb);
        for (int a = 0; a < NP; a++)
            for (int b = 0; b < NP; b++) {
                double s = 0.0;
                for (size_t i = 0; i < n; i++)
                    s += J[i * NP + a] * J[i * NP + b];
                jtj[a][b] = s;
            }
        for (size_t i = 0; i < n; i++) {
            double e = residual(&gb, y_m[i], z_m[i]);
            for (int a = 0; a < NP; a++)
                g[a] += J[i * NP + a] * e;
        }
        if (it == FIT_GN_STEPS)
            break;
        double inv[NP][NP];
        memcpy(inv, jtj, sizeof inv);
        if (invert(inv) != 0)
            break;
        double x[NP];
        for (int a = 0; a < NP; a++) {
            double d = 0.0;
            for (int b = 0; b < NP; b++)
                d += inv[a][b] * g[b];
            x[a] = fmin(fmax(best[a] - d, lb[a]), ub[a]);
        }
        double f = rss(x, &c);
        if (!(f < best_f))
            break;
        best_f = f;
        memcpy(best, x, sizeof best);
    }
    free(J);
    double s2 = best_f / (double)(n - NP);
    double se[NP] = {0};
    if (invert(jtj) == 0)
        for (int j = 0; j < NP; j++)
            se[j] = sqrt(fmax(s2 * jtj[j][j], 0.0));
    else
        for (int j = 0; j < NP; j++)
            se[j] = HUGE_VAL; /* the points do not determine the parameters */

    geometry g;
    geometry_of(best, &g);
    out->fillet_radius_m = best[P_R];
    out->fillet_radius_stderr_m = se[P_R];
    out->floor_z_m = best[P_ZC];
    out->floor_cross_slope_rad = best[P_AF];
    out->wall_y_m = best[P_YC];
    out->wall_lean_rad = best[P_AW];
    out->stderr_floor_z_m = se[P_ZC];
    out->stderr_floor_cross_slope_rad = se[P_AF];
    out->stderr_wall_y_m = se[P_YC];
    out->stderr_wall_lean_rad = se[P_AW];
    out->rms_residual_m = sqrt(best_f / (double)n);
    out->toe_y_m = g.tf[0];
    out->toe_z_m = g.tf[1];
    out->top_y_m = g.tw[0];
    out->top_z_m = g.tw[1];
    out->centre_y_m = g.centre[0];
    out->centre_z_m = g.centre[1];
    return TA_OK;
}
