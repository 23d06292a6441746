/*
 * angle_search.c - critical entry angle and worst case over an envelope.
 * See ta_search.h for the method.  Every NLopt result code is checked: a
 * negative code is a numerical failure reported by name, never ignored.
 *
 * The scans are independent simulations and run as batches (ta_sim_run_batch:
 * one CVODE ensemble for many angles); the refinements are sequential and use
 * single runs.  When the envelope and the critical angle are searched together
 * (ta_angle_searches) every scan angle is simulated once.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <nlopt.h>

#include "ta_search.h"
#include "ta_solver.h"

/* State shared with the NLopt callbacks.  A failed simulation stops NLopt
 * (nlopt_force_stop) and its status is carried out here. */
typedef struct {
    ta_sim *sim;
    const ta_sim_input *base;
    double threshold_m;
    ta_status status;
    long simulations;
    nlopt_opt opt;
} search_ctx;

ta_status ta_zenith_at(ta_sim *sim, const ta_sim_input *base, double angle_deg, ta_sim_result *out)
{
    ta_sim_input in = *base;
    in.entry_angle_rad = angle_deg * M_PI / 180.0;
    return ta_sim_run(sim, &in, out, 0.0, NULL, NULL);
}

static double eval_zenith(search_ctx *c, double angle_deg)
{
    ta_sim_result r;
    c->simulations++;
    ta_status st = ta_zenith_at(c->sim, c->base, angle_deg, &r);
    if (st != TA_OK) {
        if (c->status == TA_OK)
            c->status = st;
        if (c->opt)
            nlopt_force_stop(c->opt);
        return 0.0;
    }
    return r.zenith_height_m;
}

static void sim_failure(search_ctx *c, char *msg, size_t len, double angle_deg)
{
    ta_fail(msg, len, c->status, "simulation failed at entry angle %.6g deg: %s", angle_deg, ta_sim_error(c->sim));
}

static ta_status nlopt_failure(nlopt_result code, const char *what, char *msg, size_t len)
{
    return ta_fail(msg, len, TA_ERR_NUMERIC, "NLopt %s failed: %s (code %d)", what, nlopt_result_to_string(code),
                   (int)code);
}

const char *ta_nlopt_result_name(int code)
{
    return nlopt_result_to_string((nlopt_result)code);
}

/* One-dimensional NLopt refinement on [lo, hi] from *x.  The critical angle
 * minimises the angle under the containment constraint (COBYLA); the
 * envelope maximises the zenith height (BOBYQA).  *code gets NLopt's result. */
typedef enum { REFINE_CRITICAL, REFINE_MAX_ZENITH } refine_kind;

static double objective_angle(unsigned n, const double *x, double *grad, void *data);
static double constraint_contained(unsigned n, const double *x, double *grad, void *data);
static double objective_zenith(unsigned n, const double *x, double *grad, void *data);

static ta_status refine_1d(search_ctx *c, refine_kind kind, double lo, double hi, double *x, double *fval,
                           int *code_out, char *msg, size_t len)
{
    nlopt_opt opt = nlopt_create(kind == REFINE_CRITICAL ? NLOPT_LN_COBYLA : NLOPT_LN_BOBYQA, 1);
    if (!opt)
        return nlopt_failure(NLOPT_OUT_OF_MEMORY, "set-up", msg, len);
    c->opt = opt;
    double step[1] = {(hi - lo) / 4.0};
    nlopt_result code = nlopt_set_lower_bounds1(opt, lo);
    if (code > 0) code = nlopt_set_upper_bounds1(opt, hi);
    if (kind == REFINE_CRITICAL) {
        if (code > 0) code = nlopt_set_min_objective(opt, objective_angle, c);
        if (code > 0) code = nlopt_add_inequality_constraint(opt, constraint_contained, c, 0.0);
    } else {
        if (code > 0) code = nlopt_set_max_objective(opt, objective_zenith, c);
    }
    if (code > 0) code = nlopt_set_xtol_abs1(opt, TA_ANGLE_XTOL_DEG);
    if (code > 0) code = nlopt_set_initial_step(opt, step);
    if (code > 0) code = nlopt_set_maxeval(opt, kind == REFINE_CRITICAL ? TA_CRITICAL_MAX_EVALS : TA_ENVELOPE_MAX_EVALS);
    if (code > 0)
        code = nlopt_optimize(opt, x, fval);
    nlopt_destroy(opt);
    c->opt = NULL;
    *code_out = (int)code;
    if (c->status != TA_OK) {
        sim_failure(c, msg, len, x[0]);
        return c->status;
    }
    if (code < 0)
        return nlopt_failure(code, kind == REFINE_CRITICAL ? "critical-angle refinement" : "envelope refinement",
                             msg, len);
    return TA_OK;
}

/* ------------------------------------------------------------ batches */

ta_status ta_zenith_batch(ta_sim *sim, const ta_sim_input *base, const double *angle_deg, size_t n,
                          ta_sim_result *out, size_t *failed_at)
{
    ta_status st = TA_OK;
    enum { CHUNK = TA_SIM_BATCH_MAX };
    ta_sim_input in[CHUNK];
    ta_status status[CHUNK];
    for (size_t pos = 0; pos < n; pos += CHUNK) {
        size_t k = n - pos < CHUNK ? n - pos : CHUNK;
        for (size_t i = 0; i < k; i++) {
            in[i] = *base;
            in[i].entry_angle_rad = angle_deg[pos + i] * M_PI / 180.0;
        }
        st = ta_sim_run_batch(sim, in, k, out + pos, status);
        if (st != TA_OK) {
            for (size_t i = 0; i < k; i++)
                if (status[i] != TA_OK) {
                    if (failed_at)
                        *failed_at = pos + i;
                    break;
                }
            return st;
        }
    }
    return TA_OK;
}

/* Scan values: h_z at angles simulated so far, sorted, looked up exactly. */
typedef struct {
    double *angle, *h;
    size_t n, cap;
} scan_table;

static int table_find(const scan_table *t, double a, double *h)
{
    size_t lo = 0, hi = t->n;
    while (lo < hi) {
        size_t mid = (lo + hi) / 2;
        if (t->angle[mid] < a)
            lo = mid + 1;
        else
            hi = mid;
    }
    if (lo < t->n && t->angle[lo] == a) {
        *h = t->h[lo];
        return 1;
    }
    return 0;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Simulate the angles of a[0..n) not yet in the table, as one batch, and add
 * them.  On failure the message names the angle. */
static ta_status table_add(search_ctx *c, scan_table *t, const double *a, size_t n, char *msg, size_t len)
{
    double *todo = malloc((n ? n : 1) * sizeof *todo);
    ta_sim_result *r = malloc((n ? n : 1) * sizeof *r);
    double *na = realloc(t->angle, (t->n + n + 1) * sizeof *na);
    if (na)
        t->angle = na;
    double *nh = realloc(t->h, (t->n + n + 1) * sizeof *nh);
    if (nh)
        t->h = nh;
    if (!todo || !r || !na || !nh) {
        free(todo);
        free(r);
        return ta_fail(msg, len, TA_ERR_NOMEM, "out of memory for an angle scan of %zu angles", n);
    }
    size_t k = 0;
    double h;
    for (size_t i = 0; i < n; i++)
        if (!table_find(t, a[i], &h) && (k == 0 || todo[k - 1] != a[i]))
            todo[k++] = a[i];
    qsort(todo, k, sizeof *todo, cmp_double);
    size_t w = 0; /* drop duplicates left after sorting */
    for (size_t i = 0; i < k; i++)
        if (w == 0 || todo[w - 1] != todo[i])
            todo[w++] = todo[i];
    k = w;
    size_t bad = 0;
    ta_status st = ta_zenith_batch(c->sim, c->base, todo, k, r, &bad);
    c->simulations += (long)k;
    if (st != TA_OK) {
        if (c->status == TA_OK)
            c->status = st;
        sim_failure(c, msg, len, todo[bad]);
    } else {
        for (size_t i = 0; i < k; i++) {
            t->angle[t->n + i] = todo[i];
            t->h[t->n + i] = r[i].zenith_height_m;
        }
        t->n += k;
        /* merge: both runs sorted */
        for (size_t i = t->n - k; i < t->n; i++) {
            double av = t->angle[i], hv = t->h[i];
            size_t j = i;
            while (j > 0 && t->angle[j - 1] > av) {
                t->angle[j] = t->angle[j - 1];
                t->h[j] = t->h[j - 1];
                j--;
            }
            t->angle[j] = av;
            t->h[j] = hv;
        }
    }
    free(todo);
    free(r);
    return st;
}

static void table_free(scan_table *t)
{
    free(t->angle);
    free(t->h);
}

/* ----------------------------------------------------------- critical angle */

/* COBYLA: minimise gamma ... */
static double objective_angle(unsigned n, const double *x, double *grad, void *data)
{
    (void)n;
    (void)grad;
    (void)data;
    return x[0];
}

/* ... subject to threshold - h_z(gamma) <= 0 */
static double constraint_contained(unsigned n, const double *x, double *grad, void *data)
{
    (void)n;
    (void)grad;
    search_ctx *c = data;
    return c->threshold_m - eval_zenith(c, x[0]);
}

/* The critical-angle scan grid: 0.01 deg (below any angle of interest; h_z
 * there is ~0), then every TA_SCAN_STEP_DEG up to max_deg. */
static size_t critical_grid_size(double max_deg) { return (size_t)ceil(max_deg / TA_SCAN_STEP_DEG) + 1; }

static double critical_grid(size_t i, double max_deg)
{
    return i == 0 ? 0.01 : fmin((double)i * TA_SCAN_STEP_DEG, max_deg);
}

enum { CRIT_CHUNK = 32 }; /* scan angles simulated per batch beyond what is known */
enum { CRIT_ROUND = 4 };  /* grid angles per input and round of ta_smallest_critical_angle */

/* Scan for the first cell [lo, hi] with h_z(lo) < threshold <= h_z(hi),
 * simulating the grid CRIT_CHUNK angles at a time beyond the table.  *state:
 * 0 not reached, 1 reached at the first grid angle (*hi), 2 bracketed. */
static ta_status critical_scan(search_ctx *c, scan_table *t, double max_deg, int *state, double *lo, double *hi,
                               double *h_hi, char *msg, size_t len)
{
    size_t n = critical_grid_size(max_deg);
    *state = 0;
    double prev = 0.0;
    for (size_t i = 0; i < n; i++) {
        double a = critical_grid(i, max_deg), h;
        if (!table_find(t, a, &h)) {
            double chunk[CRIT_CHUNK];
            size_t k = 0;
            for (size_t j = i; j < n && k < CRIT_CHUNK; j++)
                chunk[k++] = critical_grid(j, max_deg);
            ta_status st = table_add(c, t, chunk, k, msg, len);
            if (st != TA_OK)
                return st;
            if (!table_find(t, a, &h))
                return TA_ERR_NUMERIC; /* cannot happen: just added */
        }
        if (h >= c->threshold_m) {
            *state = i == 0 ? 1 : 2;
            *lo = prev;
            *hi = a;
            *h_hi = h;
            return TA_OK;
        }
        prev = a;
    }
    return TA_OK;
}

/* Refine a bracket with COBYLA and fill *out. */
static ta_status critical_refine(search_ctx *c, double lo, double hi, ta_critical *out, char *msg, size_t len)
{
    double x[1] = {hi}, fval = 0.0;
    ta_status st = refine_1d(c, REFINE_CRITICAL, lo, hi, x, &fval, &out->nlopt_code, msg, len);
    out->simulations = c->simulations;
    if (st != TA_OK)
        return st;
    /* COBYLA's answer may sit within its x tolerance on either side of the
     * crossing (measured against bisection: < 1e-7 deg, tests/test_search.c).
     * It is checked against the threshold: where h_z jumps across it (the
     * returned-to-floor / contact-lost boundary) COBYLA can stop at the
     * bracket's lower end, where h_z = 0.  Then bisection on the bracket,
     * keeping h_z(lo) < threshold <= h_z(hi), gives the answer. */
    double h_at = eval_zenith(c, x[0]);
    if (c->status != TA_OK) {
        sim_failure(c, msg, len, x[0]);
        return c->status;
    }
    if (!(h_at >= c->threshold_m) || x[0] > hi || x[0] < lo) {
        double h_hi = NAN;
        while (hi - lo > TA_ANGLE_XTOL_DEG) {
            double mid = 0.5 * (lo + hi);
            if (mid <= lo || mid >= hi)
                break; /* no double between them */
            double hm = eval_zenith(c, mid);
            if (c->status != TA_OK) {
                sim_failure(c, msg, len, mid);
                return c->status;
            }
            if (hm >= c->threshold_m) {
                hi = mid;
                h_hi = hm;
            } else {
                lo = mid;
            }
        }
        x[0] = hi;
        h_at = isnan(h_hi) ? eval_zenith(c, hi) : h_hi;
        if (c->status != TA_OK) {
            sim_failure(c, msg, len, hi);
            return c->status;
        }
        out->bisected = true;
    }
    out->found = true;
    out->angle_deg = x[0];
    out->zenith_height_m = h_at;
    out->simulations = c->simulations;
    return TA_OK;
}

static ta_status check_critical_args(double threshold_m, double max_deg, char *msg, size_t msg_len)
{
    if (!(isfinite(threshold_m) && isfinite(max_deg) && max_deg > 0.0 && max_deg < 90.0))
        return ta_fail(msg, msg_len, TA_ERR_INPUT,
                       "critical-angle search needs a finite threshold and 0 < max < 90 deg "
                       "(got threshold %g m, max %g deg)", threshold_m, max_deg);
    return TA_OK;
}

/* The critical angle from a scan table (simulating what it lacks). */
static ta_status critical_from(search_ctx *c, scan_table *t, double max_deg, ta_critical *out, char *msg,
                               size_t msg_len)
{
    int state;
    double lo = 0.0, hi = 0.0, h_hi = 0.0;
    long before = c->simulations;
    ta_status st = critical_scan(c, t, max_deg, &state, &lo, &hi, &h_hi, msg, msg_len);
    out->simulations = c->simulations - before;
    if (st != TA_OK || state == 0)
        return st; /* never reached: no critical angle up to max_deg */
    if (state == 1) {
        out->found = true;
        out->angle_deg = hi;
        out->zenith_height_m = h_hi;
        return TA_OK;
    }
    long scanned = c->simulations;
    st = critical_refine(c, lo, hi, out, msg, msg_len);
    out->simulations = scanned - before + (c->simulations - scanned);
    return st;
}

ta_status ta_critical_angle(ta_sim *sim, const ta_sim_input *base, double threshold_m, double max_deg,
                            ta_critical *out, char *msg, size_t msg_len)
{
    memset(out, 0, sizeof *out);
    ta_status st = check_critical_args(threshold_m, max_deg, msg, msg_len);
    if (st != TA_OK)
        return st;
    search_ctx c = {sim, base, threshold_m, TA_OK, 0, NULL};
    scan_table t = {NULL, NULL, 0, 0};
    st = critical_from(&c, &t, max_deg, out, msg, msg_len);
    table_free(&t);
    return st;
}

/* ------------------------------------------------ warm start (doc/physics.md 12) */

double ta_zenith_bound_m(const ta_sim_input *in, double angle_deg)
{
    const ta_surface *s = &in->surface;
    if (s->shape != &ta_shape_quarter_circle || s->slope_rad != 0.0 || in->friction_coeff != 0.0 ||
        !(in->com_fraction <= 1.0) || !(in->gravity_mps2 > 0.0))
        return INFINITY;
    double sg = sin(angle_deg * M_PI / 180.0);
    return in->speed_mps * in->speed_mps * sg * sg / (2.0 * in->gravity_mps2);
}

/* Can the simulated h_z reach thr where the bound is b?  The simulation is
 * within TA_SIM_ACCURACY_REL (+ TA_SIM_ACCURACY_ABS_M) of the model; ten
 * times that is the margin. */
static bool bound_may_reach(double b, double thr)
{
    return b * (1.0 + 10.0 * TA_SIM_ACCURACY_REL) + 10.0 * TA_SIM_ACCURACY_ABS_M >= thr;
}

/* The level-floor bound's first grid index that may reach thr: proven below
 * it on a level quarter circle without friction, an estimate elsewhere (the
 * bound of the same section levelled, friction ignored). */
static size_t bound_first_index(const ta_sim_input *in, double thr, double max_deg, size_t grid)
{
    ta_sim_input level = *in;
    level.surface.slope_rad = 0.0;
    level.friction_coeff = 0.0;
    for (size_t g = 0; g < grid; g++)
        if (bound_may_reach(ta_zenith_bound_m(&level, critical_grid(g, max_deg)), thr))
            return g;
    return grid;
}

enum { WARM_CELLS = 2 }; /* a monotone-class scan starts this many cells below the bound's index */

/* Where input *in's scan may start.  *verify: the start rests on the
 * monotonicity of doc/physics.md section 12, so h_z at the start must be
 * below the threshold (else the scan falls back to 0.01 deg). */
static size_t warm_start_index(const ta_sim_input *in, double thr, double max_deg, size_t grid, bool *verify)
{
    *verify = false;
    const ta_surface *s = &in->surface;
    if (!(thr > 0.0) || s->shape != &ta_shape_quarter_circle)
        return 0; /* a measured profile: h_z is not monotone (section 12), the full scan */
    size_t g = bound_first_index(in, thr, max_deg, grid);
    if (isfinite(ta_zenith_bound_m(in, 1.0)))
        return g; /* proven: h_z < thr at every grid angle below */
    if (g >= grid)
        g = grid - 1;
    g = g > WARM_CELLS ? g - WARM_CELLS : 0;
    *verify = g > 0;
    return g;
}

ta_status ta_smallest_critical_angle(ta_sim *sim, const ta_sim_input *inputs, size_t n, double threshold_m,
                                     double max_deg, size_t *which, ta_critical *out, long *simulations,
                                     char *msg, size_t msg_len)
{
    memset(out, 0, sizeof *out);
    *simulations = 0;
    ta_status st = check_critical_args(threshold_m, max_deg, msg, msg_len);
    if (st != TA_OK || n == 0)
        return st;
    /* The smallest first crossing over the inputs is the first grid angle at
     * which any input reaches the threshold, so the inputs are scanned in
     * lockstep, CRIT_ROUND grid angles of each per round (one batch, angle by
     * angle so that an ensemble holds similar contacts), until a round has a
     * crossing; the inputs that cross later cannot hold the smallest.
     * Warm start (doc/physics.md section 12): input p's scan begins at
     * start[p], below which h_z < threshold is proven (a level quarter circle
     * without friction: the bound ta_zenith_bound_m) or follows from the
     * monotonicity of h_z once h_z(start[p]) < threshold is checked (a
     * sloped quarter circle, friction); a check that fails sends the input
     * back to the full scan from 0.01 deg.  Measured profiles always scan in
     * full.  The brackets, and so the answer, are the full scan's. */
    size_t grid = critical_grid_size(max_deg);
    size_t cap = n * (CRIT_ROUND > 1 ? CRIT_ROUND : 1);
    int *state = calloc(n, sizeof *state);
    size_t *first = calloc(n, sizeof *first); /* grid index of the first angle reaching the threshold */
    size_t *start = calloc(n, sizeof *start);
    bool *verify = calloc(n, sizeof *verify);
    ta_sim_input *in = malloc(cap * sizeof *in);
    ta_sim_result *r = malloc(cap * sizeof *r);
    ta_status *stat = malloc(cap * sizeof *stat);
    size_t *owner = malloc(cap * sizeof *owner), *gidx = malloc(cap * sizeof *gidx);
    if (!state || !first || !start || !verify || !in || !r || !stat || !owner || !gidx) {
        st = ta_fail(msg, msg_len, TA_ERR_NOMEM, "out of memory for %zu critical-angle scans", n);
        goto done;
    }
    /* the starts; the monotone ones checked in one batch */
    size_t k = 0;
    for (size_t p = 0; p < n; p++) {
        start[p] = warm_start_index(&inputs[p], threshold_m, max_deg, grid, &verify[p]);
        if (verify[p]) {
            in[k] = inputs[p];
            in[k].entry_angle_rad = critical_grid(start[p], max_deg) * M_PI / 180.0;
            owner[k] = p;
            gidx[k] = start[p];
            k++;
        }
    }
    bool crossed = false;
    for (int pass = 0; pass < 2; pass++) {
        if (pass == 1) { /* the rounds: every input from its start */
            size_t g0 = grid;
            for (size_t p = 0; p < n; p++)
                g0 = start[p] < g0 ? start[p] : g0;
            for (; g0 < grid && !crossed && st == TA_OK; g0 += CRIT_ROUND) {
                k = 0;
                for (size_t g = g0; g < grid && g < g0 + CRIT_ROUND; g++)
                    for (size_t p = 0; p < n; p++)
                        if (g >= start[p]) {
                            in[k] = inputs[p];
                            in[k].entry_angle_rad = critical_grid(g, max_deg) * M_PI / 180.0;
                            owner[k] = p;
                            gidx[k] = g;
                            k++;
                        }
                if (k == 0)
                    continue;
                st = ta_sim_run_batch(sim, in, k, r, stat);
                *simulations += (long)k;
                if (st != TA_OK)
                    break;
                for (size_t i = 0; i < k; i++) {
                    size_t p = owner[i];
                    if (!state[p] && r[i].zenith_height_m >= threshold_m) {
                        state[p] = 1;
                        first[p] = gidx[i];
                        crossed = true;
                    }
                }
            }
        } else if (k > 0) { /* the checks */
            st = ta_sim_run_batch(sim, in, k, r, stat);
            *simulations += (long)k;
            for (size_t i = 0; i < k && st == TA_OK; i++) {
                size_t p = owner[i];
                if (r[i].zenith_height_m >= threshold_m) {
                    start[p] = 0; /* the bracket failed: the full scan */
                    out->warm_fallbacks++;
                } else {
                    start[p]++; /* known below the threshold */
                }
            }
        }
        if (st != TA_OK) {
            for (size_t i = 0; i < k; i++)
                if (stat[i] != TA_OK) {
                    ta_fail(msg, msg_len, st, "simulation failed at entry angle %.6g deg: %s",
                            critical_grid(gidx[i], max_deg), ta_sim_error(sim));
                    break;
                }
            goto done;
        }
    }
    /* Each input's critical angle lies in its bracket [grid(first - 1),
     * grid(first)]; only inputs whose bracket starts below the smallest
     * bracket end can hold the smallest, so only those are refined. */
    double min_hi = INFINITY;
    for (size_t p = 0; p < n; p++)
        if (state[p])
            min_hi = fmin(min_hi, critical_grid(first[p], max_deg));
    bool have = false;
    int fallbacks = out->warm_fallbacks;
    for (size_t p = 0; p < n && st == TA_OK; p++) {
        if (!state[p])
            continue;
        double hi = critical_grid(first[p], max_deg), lo = first[p] ? critical_grid(first[p] - 1, max_deg) : hi;
        if (first[p] > 0 && !(lo < min_hi))
            continue;
        ta_critical cr;
        memset(&cr, 0, sizeof cr);
        search_ctx c = {sim, &inputs[p], threshold_m, TA_OK, 0, NULL};
        if (first[p] == 0) {
            cr.found = true;
            cr.angle_deg = hi;
            st = ta_zenith_at(sim, &inputs[p], hi, &r[0]);
            c.simulations++;
            if (st != TA_OK)
                sim_failure(&c, msg, msg_len, hi);
            cr.zenith_height_m = r[0].zenith_height_m;
        } else {
            st = critical_refine(&c, lo, hi, &cr, msg, msg_len);
        }
        *simulations += c.simulations;
        if (st == TA_OK && (!have || cr.angle_deg < out->angle_deg)) {
            have = true;
            *out = cr;
            *which = p;
        }
    }
    out->warm_fallbacks = fallbacks;
done:
    free(state);
    free(first);
    free(start);
    free(verify);
    free(in);
    free(r);
    free(stat);
    free(owner);
    free(gidx);
    return st;
}

/* --------------------------------------------------- worst over an envelope */

static double objective_zenith(unsigned n, const double *x, double *grad, void *data)
{
    (void)n;
    (void)grad;
    return eval_zenith(data, x[0]);
}

static ta_status check_envelope_args(double min_deg, double max_deg, char *msg, size_t msg_len)
{
    if (!(isfinite(min_deg) && isfinite(max_deg) && min_deg > 0.0 && min_deg <= max_deg && max_deg < 90.0))
        return ta_fail(msg, msg_len, TA_ERR_INPUT,
                       "entry-angle envelope must satisfy 0 < min <= max < 90 deg (got [%g, %g])", min_deg, max_deg);
    return TA_OK;
}

static int envelope_cells(double min_deg, double max_deg)
{
    int cells = (int)ceil((max_deg - min_deg) / TA_SCAN_STEP_DEG);
    return cells < 1 ? 1 : cells;
}

static double envelope_grid(int i, int cells, double min_deg, double max_deg)
{
    return i == cells ? max_deg : min_deg + (max_deg - min_deg) * i / cells;
}

/* The envelope's scan angles, to be simulated with the others of a search. */
static size_t envelope_angles(double min_deg, double max_deg, double *a)
{
    if (min_deg == max_deg) {
        a[0] = min_deg;
        return 1;
    }
    int cells = envelope_cells(min_deg, max_deg);
    for (int i = 0; i <= cells; i++)
        a[i] = envelope_grid(i, cells, min_deg, max_deg);
    return (size_t)cells + 1;
}

/* The worst case over the envelope from a table that holds its scan angles. */
static ta_status envelope_from(search_ctx *c, const scan_table *t, double min_deg, double max_deg, ta_worst *out,
                               char *msg, size_t msg_len)
{
    int cells = envelope_cells(min_deg, max_deg);
    double best_a = min_deg, best_h = -1.0;
    int best_i = 0;
    for (int i = 0; i <= cells; i++) {
        double a = envelope_grid(i, cells, min_deg, max_deg), h = 0.0;
        if (min_deg == max_deg)
            a = min_deg;
        if (!table_find(t, a, &h))
            return TA_ERR_NUMERIC; /* cannot happen: the caller simulated them */
        if (h > best_h) {
            best_h = h;
            best_a = a;
            best_i = i;
        }
        if (min_deg == max_deg)
            break;
    }

    long before = c->simulations;
    if (max_deg > min_deg) {
        double lo = min_deg + (max_deg - min_deg) * (best_i > 0 ? best_i - 1 : 0) / cells;
        double hi = min_deg + (max_deg - min_deg) * (best_i < cells ? best_i + 1 : cells) / cells;
        double x[1] = {best_a}, fval = 0.0;
        ta_status st = refine_1d(c, REFINE_MAX_ZENITH, lo, hi, x, &fval, &out->nlopt_code, msg, msg_len);
        if (st != TA_OK)
            return st;
        if (fval > best_h) {
            best_h = fval;
            best_a = x[0];
        }
    }
    out->angle_deg = best_a;
    out->simulations += c->simulations - before + 1;
    if (ta_zenith_at(c->sim, c->base, best_a, &out->at_worst) != TA_OK) {
        sim_failure(c, msg, msg_len, best_a);
        return TA_ERR_NUMERIC;
    }
    return TA_OK;
}

ta_status ta_worst_in_envelope(ta_sim *sim, const ta_sim_input *base, double min_deg, double max_deg,
                               ta_worst *out, char *msg, size_t msg_len)
{
    memset(out, 0, sizeof *out);
    ta_status st = check_envelope_args(min_deg, max_deg, msg, msg_len);
    if (st != TA_OK)
        return st;
    search_ctx c = {sim, base, 0.0, TA_OK, 0, NULL};
    scan_table t = {NULL, NULL, 0, 0};
    double *a = malloc(((size_t)envelope_cells(min_deg, max_deg) + 1) * sizeof *a);
    if (!a) {
        return ta_fail(msg, msg_len, TA_ERR_NOMEM, "out of memory for the envelope scan");
    }
    size_t n = envelope_angles(min_deg, max_deg, a);
    st = table_add(&c, &t, a, n, msg, msg_len);
    out->simulations = c.simulations;
    if (st == TA_OK)
        st = envelope_from(&c, &t, min_deg, max_deg, out, msg, msg_len);
    free(a);
    table_free(&t);
    return st;
}

ta_status ta_angle_searches(ta_sim *sim, const ta_sim_input *base, double min_deg, double max_deg,
                            double threshold_m, double critical_max_deg, ta_worst *worst, ta_critical *crit,
                            char *msg, size_t msg_len)
{
    memset(worst, 0, sizeof *worst);
    memset(crit, 0, sizeof *crit);
    ta_status st = check_envelope_args(min_deg, max_deg, msg, msg_len);
    if (st == TA_OK)
        st = check_critical_args(threshold_m, critical_max_deg, msg, msg_len);
    if (st != TA_OK)
        return st;
    /* One batch: the envelope's scan and the critical scan's angles up to the
     * envelope's end (the critical scan goes on in batches if it must). */
    size_t n_env = (size_t)envelope_cells(min_deg, max_deg) + 1, n_crit = critical_grid_size(critical_max_deg);
    double *a = malloc((n_env + n_crit) * sizeof *a);
    if (!a) {
        return ta_fail(msg, msg_len, TA_ERR_NOMEM, "out of memory for the angle scans");
    }
    size_t n = envelope_angles(min_deg, max_deg, a);
    for (size_t i = 0; i < n_crit; i++) {
        double g = critical_grid(i, critical_max_deg);
        if (g <= max_deg)
            a[n++] = g;
    }
    search_ctx c = {sim, base, threshold_m, TA_OK, 0, NULL};
    scan_table t = {NULL, NULL, 0, 0};
    st = table_add(&c, &t, a, n, msg, msg_len);
    free(a);
    worst->simulations = c.simulations;
    if (st == TA_OK)
        st = envelope_from(&c, &t, min_deg, max_deg, worst, msg, msg_len);
    if (st == TA_OK) {
        search_ctx cc = {sim, base, threshold_m, TA_OK, 0, NULL};
        st = critical_from(&cc, &t, critical_max_deg, crit, msg, msg_len);
    }
    table_free(&t);
    return st;
}
