/*
 * worst_case.c - the worst case over measurement tolerances (issue 4).
 *
 * Unknowns: the entry angle (over the rules' envelope), each named parameter of
 * the section's parameter vector (turn radius, fillet radius, slope) and the
 * speed, each nominal +- the tolerance of that name.  The exit
 * wall height only enters as h_w - tol, so it is taken at its lowest.  The
 * objective is h_z; the worst case maximises it.
 *
 * Method, deterministic and with fixed budgets so that the same input gives the
 * same numbers to the last digit:
 *   1. every corner of the box (h_z is monotone in speed and angle over most of
 *      the envelope, so corners are where the worst case usually sits);
 *   2. DIRECT-L over the box, TA_WC_DIRECT_EVALS evaluations, each iteration's
 *      points as one batch (direct_search);
 *   3. NLopt LN_BOBYQA from the best point so far, TA_WC_POLISH_EVALS evaluations.
 * Every evaluation competes for the maximum, so the result is at least as bad
 * as every corner and every point DIRECT tried.
 *
 * The smallest critical angle over the box is searched at the corners of the
 * parameter box (angle excluded) and at the worst point: a heuristic, not a
 * global minimum, and reported as such.
 */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <nlopt.h>

#include "ta_audit.h"
#include "ta_search.h"
#include "ta_solver.h"

double ta_tolerance_of(const ta_tolerances *t, const char *name)
{
    static const struct {
        const char *name;
        size_t offset;
    } KEYS[] = {
        {"turn_radius", offsetof(ta_tolerances, turn_radius_m)},
        {"fillet_radius", offsetof(ta_tolerances, fillet_radius_m)},
        {"slope", offsetof(ta_tolerances, slope_rad)},
        {"exit_wall_height", offsetof(ta_tolerances, exit_wall_height_m)},
        {"speed", offsetof(ta_tolerances, speed_mps)},
        {"entry_point", offsetof(ta_tolerances, entry_point_m)},
    };
    for (size_t i = 0; i < sizeof KEYS / sizeof KEYS[0]; i++)
        if (strcmp(KEYS[i].name, name) == 0)
            return *(const double *)((const char *)t + KEYS[i].offset);
    return 0.0;
}

/* The search vector: the angle, the section's parameter vector (its shape
 * names the entries: turn radius, fillet radius, slope for the quarter circle),
 * the speed.  NPAR is its largest size. */
#define NPAR (2 + TA_SHAPE_MAX_PARAMS)

typedef struct {
    ta_sim *sim;
    const ta_sim_input *base;
    int n_geom;       /* entries of the parameter vector: full[1 .. n_geom] */
    int n_full;       /* 2 + n_geom; the speed is full[n_full - 1] */
    double nominal[NPAR], lo[NPAR], hi[NPAR];
    int active[NPAR]; /* indices of the parameters that vary */
    int n_active;
    double best_h;
    double best[NPAR];
    long simulations;
    ta_status status;
    nlopt_opt opt;
} wc_ctx;

static void to_full(const wc_ctx *c, const double *x, double *full)
{
    memcpy(full, c->nominal, sizeof c->nominal);
    for (int k = 0; k < c->n_active; k++) {
        int i = c->active[k];
        full[i] = fmin(fmax(x[k], c->lo[i]), c->hi[i]);
    }
}

/* The input at a point of the search vector. */
static int input_at(const wc_ctx *c, const double *full, ta_sim_input *in, char *msg, size_t len)
{
    const ta_surface *s = &c->base->surface;
    *in = *c->base;
    in->speed_mps = full[c->n_full - 1];
    return ta_surface_build(s->shape, s->shape_data, &full[1], &in->surface, msg, len);
}

static double zenith_full(wc_ctx *c, const double *full)
{
    ta_sim_input in;
    ta_sim_result r;
    c->simulations++;
    char msg[256];
    if (input_at(c, full, &in, msg, sizeof msg) != 0 || ta_zenith_at(c->sim, &in, full[0], &r) != TA_OK) {
        if (c->status == TA_OK)
            c->status = TA_ERR_NUMERIC;
        if (c->opt)
            nlopt_force_stop(c->opt);
        return 0.0;
    }
    if (r.zenith_height_m > c->best_h) {
        c->best_h = r.zenith_height_m;
        memcpy(c->best, full, sizeof c->best);
    }
    return r.zenith_height_m;
}

static double objective(unsigned n, const double *x, double *grad, void *data)
{
    (void)n;
    (void)grad;
    wc_ctx *c = data;
    double full[NPAR];
    to_full(c, x, full);
    return zenith_full(c, full);
}

static ta_status run_nlopt(wc_ctx *c, nlopt_algorithm alg, int maxeval, double *x, char *msg, size_t len)
{
    double lb[NPAR], ub[NPAR];
    for (int k = 0; k < c->n_active; k++) {
        lb[k] = c->lo[c->active[k]];
        ub[k] = c->hi[c->active[k]];
    }
    nlopt_opt opt = nlopt_create(alg, (unsigned)c->n_active);
    if (!opt)
        return ta_fail(msg, len, TA_ERR_NOMEM, "NLopt: out of memory");
    c->opt = opt;
    nlopt_result code = nlopt_set_lower_bounds(opt, lb);
    if (code > 0) code = nlopt_set_upper_bounds(opt, ub);
    if (code > 0) code = nlopt_set_max_objective(opt, objective, c);
    if (code > 0) code = nlopt_set_maxeval(opt, maxeval);
    if (code > 0) code = nlopt_set_xtol_rel(opt, TA_WC_XTOL_REL);
    double f = 0.0;
    if (code > 0)
        code = nlopt_optimize(opt, x, &f);
    nlopt_destroy(opt);
    c->opt = NULL;
    if (c->status != TA_OK) {
        return ta_fail(msg, len, c->status,
                       "a simulation failed during the worst-case search: %s", ta_sim_error(c->sim));
    }
    /* ROUNDOFF_LIMITED: the polish stalled on a flat or noisy objective (a
     * measured profile's spline); the point it returns is still the best it
     * evaluated, and the search keeps the best of every point anyway */
    if (code < 0 && code != NLOPT_ROUNDOFF_LIMITED)
        return ta_fail(msg, len, TA_ERR_NUMERIC, "NLopt %s failed in the worst-case search: %s",
                       nlopt_algorithm_name(alg), nlopt_result_to_string(code));
    return TA_OK;
}

/* ------------------------------------------------- batched DIRECT-L */

/* DIRECT (Jones, Perttunen and Stuckman 1993) in its locally biased form
 * DIRECT-L (Gablonsky and Kelley 2001): the box scaled to the unit cube is
 * divided into hyperrectangles, each sampled at its centre; every iteration
 * divides the "potentially optimal" ones (the best of each size on the lower
 * right convex hull of size against value, size = longest side, at most one per
 * size) by sampling their centre +- a third of a longest side along every
 * longest side, splitting first where the samples are best.  The samples of
 * one iteration are independent and run as one batch (NLopt's GN_DIRECT_L
 * would ask for them one at a time).  Minimises -h_z. */
enum { DIRECT_MAX_RECT = TA_WC_DIRECT_EVALS + 2 * NPAR + 2, DIRECT_MAX_PTS = TA_WC_DIRECT_EVALS };

typedef struct {
    double x[NPAR]; /* centre, unit cube, active dimensions */
    int level[NPAR]; /* side along dimension k is 3^-level[k] */
    double f;
} drect;

/* DIRECT-L's work area (heap: some 200 kB) */
typedef struct {
    drect rect[DIRECT_MAX_RECT];
    double pts[DIRECT_MAX_PTS][NPAR]; /* one iteration's samples: within the budget */
    double fv[DIRECT_MAX_PTS];
    double full[DIRECT_MAX_PTS][NPAR];
    ta_sim_input in[DIRECT_MAX_PTS];
    ta_sim_result r[DIRECT_MAX_PTS];
} direct_work;

static int drect_min_level(const drect *r, int n)
{
    int m = r->level[0];
    for (int k = 1; k < n; k++)
        if (r->level[k] < m)
            m = r->level[k];
    return m;
}

/* Simulate the unit-cube points u[0..n) as one batch; f[i] = -h_z. */
static ta_status direct_eval(wc_ctx *c, direct_work *wk, int n, char *msg, size_t len)
{
    const double (*u)[NPAR] = (const double (*)[NPAR])wk->pts;
    double (*full)[NPAR] = wk->full, *f = wk->fv;
    ta_sim_input *in = wk->in;
    ta_sim_result *r = wk->r;
    for (int i = 0; i < n; i++) {
        double x[NPAR];
        for (int k = 0; k < c->n_active; k++) {
            int a = c->active[k];
            x[k] = c->lo[a] + (c->hi[a] - c->lo[a]) * u[i][k];
        }
        to_full(c, x, full[i]);
        if (input_at(c, full[i], &in[i], msg, len) != 0)
            return TA_ERR_NUMERIC;
        in[i].entry_angle_rad = full[i][0] * M_PI / 180.0;
    }
    ta_status st = ta_sim_run_batch(c->sim, in, (size_t)n, r, NULL);
    c->simulations += n;
    if (st != TA_OK)
        return ta_fail(msg, len, st, "a simulation failed during the worst-case search: %s", ta_sim_error(c->sim));
    for (int i = 0; i < n; i++) {
        if (r[i].zenith_height_m > c->best_h) {
            c->best_h = r[i].zenith_height_m;
            memcpy(c->best, full[i], sizeof c->best);
        }
        f[i] = -r[i].zenith_height_m;
    }
    return TA_OK;
}

static ta_status direct_search(wc_ctx *c, int budget, char *msg, size_t len)
{
    const int n = c->n_active;
    direct_work *wk = calloc(1, sizeof *wk);
    if (!wk)
        return ta_fail(msg, len, TA_ERR_NOMEM, "out of memory for the worst-case search");
    drect *rect = wk->rect;
    double (*pts)[NPAR] = wk->pts, *fv = wk->fv;
    int nr = 1, evals = 1;
    for (int k = 0; k < n; k++) {
        rect[0].x[k] = 0.5;
        rect[0].level[k] = 0;
        pts[0][k] = 0.5;
    }
    ta_status st = direct_eval(c, wk, 1, msg, len);
    if (st != TA_OK)
        goto done;
    rect[0].f = fv[0];
    while (evals < budget) {
        /* the best rectangle of each size (size = longest side = 3^-min level) */
        int best_of[64], n_sizes = 0, size_level[64];
        double f_min = rect[0].f;
        for (int i = 0; i < nr; i++) {
            if (rect[i].f < f_min)
                f_min = rect[i].f;
            int l = drect_min_level(&rect[i], n), g;
            for (g = 0; g < n_sizes && size_level[g] != l; g++)
                ;
            if (g == n_sizes) {
                if (n_sizes == 64)
                    continue;
                size_level[n_sizes] = l;
                best_of[n_sizes++] = i;
            } else if (rect[i].f < rect[best_of[g]].f) {
                best_of[g] = i;
            }
        }
        /* potentially optimal: some K > 0 makes it the best of f - K d, by at
         * least 1e-4 |f_min| below f_min (Jones' epsilon) */
        int chosen[64], n_chosen = 0;
        for (int g = 0; g < n_sizes; g++) {
            double dg = pow(3.0, -size_level[g]), fg = rect[best_of[g]].f;
            double k_lo = 0.0, k_hi = INFINITY;
            for (int h = 0; h < n_sizes; h++) {
                if (h == g)
                    continue;
                double dh = pow(3.0, -size_level[h]), fh = rect[best_of[h]].f;
                if (dh < dg)
                    k_lo = fmax(k_lo, (fg - fh) / (dg - dh));
                else
                    k_hi = fmin(k_hi, (fh - fg) / (dh - dg));
            }
            if (!(k_lo <= k_hi && k_hi > 0.0))
                continue;
            if (isfinite(k_hi) && !(fg - k_hi * dg <= f_min - 1e-4 * fabs(f_min)))
                continue;
            chosen[n_chosen++] = best_of[g];
        }
        if (n_chosen == 0)
            break;
        /* sample every chosen rectangle along its longest sides, within budget */
        int np = 0, first_pt[64], n_dims[64], dims[64][NPAR], n_div = 0;
        for (int j = 0; j < n_chosen; j++) {
            drect *r = &rect[chosen[j]];
            int l = drect_min_level(r, n), nd = 0;
            for (int k = 0; k < n; k++)
                if (r->level[k] == l)
                    dims[n_div][nd++] = k;
            if (evals + np + 2 * nd > budget || np + 2 * nd > DIRECT_MAX_PTS ||
                nr + np + 2 * nd > DIRECT_MAX_RECT)
                break;
            double delta = pow(3.0, -(l + 1));
            first_pt[n_div] = np;
            n_dims[n_div] = nd;
            for (int q = 0; q < nd; q++)
                for (int sgn = 0; sgn < 2; sgn++) {
                    memcpy(pts[np], r->x, sizeof pts[np]);
                    pts[np][dims[n_div][q]] += sgn ? -delta : delta;
                    np++;
                }
            chosen[n_div++] = chosen[j];
        }
        if (n_div == 0)
            break;
        st = direct_eval(c, wk, np, msg, len);
        if (st != TA_OK)
            goto done;
        evals += np;
        /* divide: along the longest sides in order of the better sample */
        for (int j = 0; j < n_div; j++) {
            drect *r = &rect[chosen[j]];
            int nd = n_dims[j], order[NPAR];
            double w[NPAR];
            for (int q = 0; q < nd; q++) {
                order[q] = q;
                w[q] = fmin(fv[first_pt[j] + 2 * q], fv[first_pt[j] + 2 * q + 1]);
            }
            for (int a = 1; a < nd; a++) /* insertion sort: stable, ties keep dimension order */
                for (int b = a; b > 0 && w[order[b]] < w[order[b - 1]]; b--) {
                    int t = order[b];
                    order[b] = order[b - 1];
                    order[b - 1] = t;
                }
            for (int q = 0; q < nd; q++) {
                int k = dims[j][order[q]];
                r->level[k]++;
                for (int sgn = 0; sgn < 2; sgn++) {
                    drect *child = &rect[nr++];
                    *child = *r;
                    memcpy(child->x, pts[first_pt[j] + 2 * order[q] + sgn], sizeof child->x);
                    child->f = fv[first_pt[j] + 2 * order[q] + sgn];
                }
            }
        }
    }
done:
    free(wk);
    return st;
}

static void params_from(const wc_ctx *c, const double *full, double wall, ta_params *p)
{
    memset(p, 0, sizeof *p);
    p->angle_deg = full[0];
    memcpy(p->geom, &full[1], (size_t)c->n_geom * sizeof *full);
    p->speed_mps = full[c->n_full - 1];
    p->exit_wall_height_m = wall;
}

ta_status ta_worst_case_search(ta_sim *sim, const ta_sim_input *base, const ta_params *nominal,
                               const ta_tolerances *tol, double angle_min_deg, double angle_max_deg,
                               double margin_m, ta_worst_case *out, char *msg, size_t msg_len)
{
    memset(out, 0, sizeof *out);
    wc_ctx c;
    memset(&c, 0, sizeof c);
    c.sim = sim;
    c.base = base;
    c.best_h = -1.0;
    c.status = TA_OK;
    const ta_surface *surf = &base->surface;
    const ta_shape *shape = surf->shape;
    c.n_geom = shape->n_params;
    c.n_full = 2 + c.n_geom;
    /* nominal and half-widths: the angle (its envelope), each named parameter
     * of the section's vector with the tolerance of that name, the speed */
    double half[NPAR];
    c.nominal[0] = nominal->angle_deg;
    half[0] = 0.0;
    for (int i = 0; i < c.n_geom; i++) {
        c.nominal[1 + i] = surf->params[i];
        half[1 + i] = ta_tolerance_of(tol, shape->params[i].name);
    }
    c.nominal[c.n_full - 1] = nominal->speed_mps;
    half[c.n_full - 1] = tol->speed_mps;
    for (int i = 0; i < c.n_full; i++) {
        c.lo[i] = c.nominal[i] - half[i];
        c.hi[i] = c.nominal[i] + half[i];
    }
    c.lo[0] = angle_min_deg;
    c.hi[0] = angle_max_deg;
    /* keep the box physical: the shape's own domain, speeds the engine accepts */
    shape->clamp_box(surf->shape_data, &c.lo[1], &c.hi[1]);
    c.lo[c.n_full - 1] = fmax(c.lo[c.n_full - 1], 0.1);
    c.hi[c.n_full - 1] = fmin(c.hi[c.n_full - 1], TA_MAX_SPEED_MPS);
    for (int i = 0; i < c.n_full; i++)
        if (c.hi[i] > c.lo[i])
            c.active[c.n_active++] = i;

    double wall_lo = nominal->exit_wall_height_m - tol->exit_wall_height_m;
    bool any_tolerance = c.n_active > 1 || (c.n_active == 1 && c.active[0] != 0) || tol->exit_wall_height_m > 0;
    if (!any_tolerance)
        return TA_OK; /* nothing varies but the angle: the nominal search is the worst case */
    out->computed = true;
    out->shape = shape;
    out->dimensions = c.n_active;

    /* 0. the nominal point (its angle is the nominal worst), so the worst case
     * can never come out below the nominal result, and 1. every corner: one
     * batch, in this order (the first of equal maxima wins, as in a loop) */
    enum { MAXPTS = (1 << NPAR) + 1 };
    int n_corners = 1 << c.n_active;
    struct corners {
        double pts[MAXPTS][NPAR];
        ta_sim_input ins[MAXPTS];
        ta_sim_result res[MAXPTS];
        ta_status stat[MAXPTS];
    } *cw = calloc(1, sizeof *cw);
    if (!cw)
        return ta_fail(msg, msg_len, TA_ERR_NOMEM, "out of memory for the tolerance-box corners");
    double (*pts)[NPAR] = cw->pts;
    ta_sim_input *ins = cw->ins;
    ta_sim_result *res = cw->res;
    ta_status *stat = cw->stat;
    ta_status st = TA_OK;
    memcpy(pts[0], c.nominal, sizeof pts[0]);
    for (int m = 0; m < n_corners; m++) {
        double x[NPAR];
        for (int k = 0; k < c.n_active; k++)
            x[k] = (m >> k) & 1 ? c.hi[c.active[k]] : c.lo[c.active[k]];
        to_full(&c, x, pts[m + 1]);
    }
    for (int m = 0; m <= n_corners; m++) {
        if (input_at(&c, pts[m], &ins[m], msg, msg_len) != 0) {
            st = TA_ERR_NUMERIC;
            goto out;
        }
        ins[m].entry_angle_rad = pts[m][0] * M_PI / 180.0;
    }
    ta_status bst = ta_sim_run_batch(sim, ins, (size_t)n_corners + 1, res, stat);
    c.simulations += n_corners + 1;
    if (bst != TA_OK) {
        st = ta_fail(msg, msg_len, bst, "a simulation failed at %s: %s",
                       stat[0] != TA_OK ? "the nominal point" : "a tolerance-box corner", ta_sim_error(sim));
        goto out;
    }
    for (int m = 0; m <= n_corners; m++)
        if (res[m].zenith_height_m > c.best_h) {
            c.best_h = res[m].zenith_height_m;
            memcpy(c.best, pts[m], sizeof c.best);
        }
    /* 2. global search, 3. local polish from the best point */
    if (c.n_active > 0) {
        double x[NPAR];
        for (int k = 0; k < c.n_active; k++)
            x[k] = 0.5 * (c.lo[c.active[k]] + c.hi[c.active[k]]);
        st = direct_search(&c, TA_WC_DIRECT_EVALS, msg, msg_len);
        if (st != TA_OK)
            goto out;
        for (int k = 0; k < c.n_active; k++)
            x[k] = c.best[c.active[k]];
        st = run_nlopt(&c, NLOPT_LN_BOBYQA, TA_WC_POLISH_EVALS, x, msg, msg_len);
        if (st != TA_OK)
            goto out;
    }
    out->zenith_height_m = c.best_h;
    out->margin_m = wall_lo - (c.best_h + margin_m);
    params_from(&c, c.best, wall_lo, &out->at);

    /* smallest critical angle: corners of the parameter box and the worst
     * point, their scans as batches (ta_smallest_critical_angle) */
    int n_par_active = 0, par_idx[NPAR];
    for (int k = 0; k < c.n_active; k++)
        if (c.active[k] != 0)
            par_idx[n_par_active++] = c.active[k];
    int n_pc = 1 << n_par_active;
    for (int m = 0; m <= n_pc; m++) {
        double *full = pts[m];
        if (m < n_pc) {
            memcpy(full, c.nominal, sizeof pts[m]);
            for (int k = 0; k < n_par_active; k++)
                full[par_idx[k]] = (m >> k) & 1 ? c.hi[par_idx[k]] : c.lo[par_idx[k]];
        } else {
            memcpy(full, c.best, sizeof pts[m]);
        }
        if (input_at(&c, full, &ins[m], msg, msg_len) != 0) {
            st = TA_ERR_NUMERIC;
            goto out;
        }
    }
    size_t which = 0;
    ta_critical crit;
    long sims = 0;
    st = ta_smallest_critical_angle(sim, ins, (size_t)n_pc + 1, wall_lo - margin_m,
                                              ta_critical_search_max_deg(angle_max_deg), &which, &crit, &sims, msg,
                                              msg_len);
    c.simulations += sims;
    if (st != TA_OK)
        goto out;
    if (crit.found) {
        out->has_critical = true;
        out->critical_angle_deg = crit.angle_deg;
        pts[which][0] = crit.angle_deg;
        params_from(&c, pts[which], wall_lo, &out->critical_at);
    }
    out->simulations = c.simulations;
out:
    free(cw);
    return st;
}
