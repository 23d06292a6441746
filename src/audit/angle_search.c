/*
 * angle_search.c - critical entry angle and worst case over an envelope.
 * See ta_search.h for the method.  Every NLopt result code is checked: a
 * negative code is a numerical failure reported by name, never ignored.
 */
#include <math.h>
#include <stdio.h>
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

ta_status ta_critical_angle(ta_sim *sim, const ta_sim_input *base, double threshold_m, double max_deg,
                            ta_critical *out, char *msg, size_t msg_len)
{
    memset(out, 0, sizeof *out);
    if (!(isfinite(threshold_m) && isfinite(max_deg) && max_deg > 0.0 && max_deg < 90.0))
        return ta_fail(msg, msg_len, TA_ERR_INPUT,
                       "critical-angle search needs a finite threshold and 0 < max < 90 deg "
                       "(got threshold %g m, max %g deg)", threshold_m, max_deg);
    search_ctx c = {sim, base, threshold_m, TA_OK, 0, NULL};

    /* Scan for the first cell [lo, hi] with h_z(lo) < threshold <= h_z(hi). */
    const double first = 0.01; /* below any angle of interest; h_z there is ~0 */
    double lo = first, hi = -1.0;
    double h = eval_zenith(&c, lo);
    if (c.status != TA_OK) {
        sim_failure(&c, msg, msg_len, lo);
        return c.status;
    }
    if (h >= threshold_m) {
        out->found = true;
        out->angle_deg = lo;
        out->zenith_height_m = h;
        out->simulations = c.simulations;
        return TA_OK;
    }
    int n = (int)ceil(max_deg / TA_SCAN_STEP_DEG);
    for (int i = 1; i <= n; i++) {
        double a = fmin(i * TA_SCAN_STEP_DEG, max_deg);
        h = eval_zenith(&c, a);
        if (c.status != TA_OK) {
            sim_failure(&c, msg, msg_len, a);
            return c.status;
        }
        if (h >= threshold_m) {
            hi = a;
            break;
        }
        lo = a;
    }
    out->simulations = c.simulations;
    if (hi < 0.0)
        return TA_OK; /* never reached: no critical angle up to max_deg */

    /* Refine inside the bracket with COBYLA. */
    double x[1] = {hi}, fval = 0.0;
    ta_status st = refine_1d(&c, REFINE_CRITICAL, lo, hi, x, &fval, &out->nlopt_code, msg, msg_len);
    out->simulations = c.simulations;
    if (st != TA_OK)
        return st;

    /* COBYLA's answer may sit within its x tolerance on either side of the
     * crossing (measured against bisection: < 1e-7 deg, tests/test_search.c).
     * It is checked against the threshold: where h_z jumps across it (the
     * returned-to-floor / contact-lost boundary) COBYLA can stop at the
     * bracket's lower end, where h_z = 0.  Then bisection on the bracket,
     * keeping h_z(lo) < threshold <= h_z(hi), gives the answer. */
    double h_at = eval_zenith(&c, x[0]);
    if (c.status != TA_OK) {
        sim_failure(&c, msg, msg_len, x[0]);
        return c.status;
    }
    if (!(h_at >= threshold_m) || x[0] > hi || x[0] < lo) {
        double h_hi = NAN;
        while (hi - lo > TA_ANGLE_XTOL_DEG) {
            double mid = 0.5 * (lo + hi);
            if (mid <= lo || mid >= hi)
                break; /* no double between them */
            double hm = eval_zenith(&c, mid);
            if (c.status != TA_OK) {
                sim_failure(&c, msg, msg_len, mid);
                return c.status;
            }
            if (hm >= threshold_m) {
                hi = mid;
                h_hi = hm;
            } else {
                lo = mid;
            }
        }
        x[0] = hi;
        h_at = isnan(h_hi) ? eval_zenith(&c, hi) : h_hi;
        if (c.status != TA_OK) {
            sim_failure(&c, msg, msg_len, hi);
            return c.status;
        }
        out->bisected = true;
    }
    out->found = true;
    out->angle_deg = x[0];
    out->zenith_height_m = h_at;
    out->simulations = c.simulations;
    return TA_OK;
}

/* --------------------------------------------------- worst over an envelope */

static double objective_zenith(unsigned n, const double *x, double *grad, void *data)
{
    (void)n;
    (void)grad;
    return eval_zenith(data, x[0]);
}

ta_status ta_worst_in_envelope(ta_sim *sim, const ta_sim_input *base, double min_deg, double max_deg,
                               ta_worst *out, char *msg, size_t msg_len)
{
    memset(out, 0, sizeof *out);
    if (!(isfinite(min_deg) && isfinite(max_deg) && min_deg > 0.0 && min_deg <= max_deg && max_deg < 90.0))
        return ta_fail(msg, msg_len, TA_ERR_INPUT,
                       "entry-angle envelope must satisfy 0 < min <= max < 90 deg (got [%g, %g])", min_deg, max_deg);
    search_ctx c = {sim, base, 0.0, TA_OK, 0, NULL};
    int cells = (int)ceil((max_deg - min_deg) / TA_SCAN_STEP_DEG);
    if (cells < 1)
        cells = 1;
    double best_a = min_deg, best_h = -1.0;
    int best_i = 0;
    for (int i = 0; i <= cells; i++) {
        double a = i == cells ? max_deg : min_deg + (max_deg - min_deg) * i / cells;
        double h = eval_zenith(&c, a);
        if (c.status != TA_OK) {
            sim_failure(&c, msg, msg_len, a);
            return c.status;
        }
        if (h > best_h) {
            best_h = h;
            best_a = a;
            best_i = i;
        }
        if (min_deg == max_deg)
            break;
    }

    if (max_deg > min_deg) {
        double lo = min_deg + (max_deg - min_deg) * (best_i > 0 ? best_i - 1 : 0) / cells;
        double hi = min_deg + (max_deg - min_deg) * (best_i < cells ? best_i + 1 : cells) / cells;
        double x[1] = {best_a}, fval = 0.0;
        ta_status st = refine_1d(&c, REFINE_MAX_ZENITH, lo, hi, x, &fval, &out->nlopt_code, msg, msg_len);
        if (st != TA_OK)
            return st;
        if (fval > best_h) {
            best_h = fval;
            best_a = x[0];
        }
    }
    out->angle_deg = best_a;
    out->simulations = c.simulations + 1;
    if (ta_zenith_at(sim, base, best_a, &out->at_worst) != TA_OK) {
        sim_failure(&c, msg, msg_len, best_a);
        return TA_ERR_NUMERIC;
    }
    return TA_OK;
}
