/*
 * calibrate.c - friction and drag area fitted to split times (issue 11), as
 * Mossner et al. (2011) identified their model on Whistler timing.
 *
 * The fit: minimise S(p) = sum_i (t_pred(s_i; p) - t_i)^2 over p = (mu, C_d A)
 * (or one of them) with NLopt LN_BOBYQA inside [0, 0.1] x [0, 2] m^2, the
 * variables scaled to O(1) (mu / 0.005, C_d A / 0.1) so that one relative x
 * tolerance suits both.  The predictions use rtol 1e-11, so that S is smooth
 * far below the finite-difference steps of the Jacobian.
 *
 * Uncertainty: the Jacobian J_ij = d t_pred_i / d p_j by central differences
 * at the optimum (step 1e-4 of the parameter's scale), the residual variance
 * sigma^2 = S / (n - k), the covariance sigma^2 (J^T J)^-1 (the usual
 * linearised least-squares estimate); the maximum speed's standard error is
 * sqrt(g^T C g) with g = d v_max / d p by the same differences.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <nlopt.h>

#include "ta_speed.h"

static const double SCALE[2] = { 0.005, 0.1 };   /* typical friction, drag area (m^2) */
static const double UPPER[2] = { TA_CALIB_FRICTION_MAX, TA_CALIB_DRAG_AREA_MAX_M2 };
#define FD_STEP 1e-4        /* of SCALE: central differences for J and dv_max/dp */
#define BOUND_TOL 1e-6      /* of SCALE: a fitted value this close to a bound sits on it */
#define STOPPED_PENALTY 1e6 /* s^2 per split not reached: far above any real residual */

typedef struct {
    const ta_track *t;
    ta_speed_solver *sv;
    ta_speed_params base;
    int idx[2];             /* which parameter each optimisation variable is */
    int k;                  /* number of variables */
    ta_speed_query *q;
    int evals;
    nlopt_opt opt;
    ta_status st;           /* first failure inside the objective */
    char msg[256];
} fit_ctx;

static void set_param(ta_speed_params *p, int which, double v)
{
    if (which == 0)
        p->friction_coeff = v;
    else
        p->drag_area_m2 = v;
}

static double get_param(const ta_speed_params *p, int which)
{
    return which == 0 ? p->friction_coeff : p->drag_area_m2;
}

/* Predict the split times (into q) and the maximum speed at p. */
static ta_status predict(fit_ctx *f, const ta_speed_params *p, double *vmax)
{
    ta_speed_result r;
    for (size_t i = 0; i < f->t->n_timing; i++)
        f->q[i].station_m = f->t->timing[i].station_m;
    ta_status st = ta_speed_predict(f->sv, &f->t->centreline, p, 0.0, NULL, NULL, f->q, f->t->n_timing, &r);
    if (st != TA_OK && f->st == TA_OK) {
        f->st = st;
        snprintf(f->msg, sizeof f->msg, "%s", ta_speed_error(f->sv));
    }
    if (vmax)
        *vmax = r.max_speed_mps;
    return st;
}

static double objective(unsigned n, const double *x, double *grad, void *data)
{
    (void)n;
    (void)grad;   /* derivative-free */
    fit_ctx *f = data;
    f->evals++;
    ta_speed_params p = f->base;
    for (int j = 0; j < f->k; j++)
        set_param(&p, f->idx[j], x[j] * SCALE[f->idx[j]]);
    if (predict(f, &p, NULL) != TA_OK) {
        nlopt_force_stop(f->opt);
        return HUGE_VAL;
    }
    double s = 0.0;
    for (size_t i = 0; i < f->t->n_timing; i++) {
        if (!f->q[i].reached) {
            s += STOPPED_PENALTY;
            continue;
        }
        double r = f->q[i].at.time_s - f->t->timing[i].time_s;
        s += r * r;
    }
    return s;
}

void ta_calib_options_defaults(const ta_track *t, ta_calib_options *o)
{
    o->fit_friction = true;
    o->fit_drag_area = true;
    ta_track_speed_params(t, &o->base);
    o->base.friction_coeff = 0.5 * (t->speed_model.friction_coeff.lo + t->speed_model.friction_coeff.hi);
    o->base.drag_area_m2 = 0.5 * (t->speed_model.drag_area_m2.lo + t->speed_model.drag_area_m2.hi);
}

static const char *param_name(int which) { return which == 0 ? "friction" : "drag area"; }

ta_status ta_calibrate(const ta_track *t, const ta_calib_options *o, ta_calibration *out, char *msg,
                       size_t msg_len)
{
    memset(out, 0, sizeof *out);
    out->method = TA_CALIB_METHOD;
    out->friction_stderr = out->drag_area_stderr_m2 = out->max_speed_stderr_mps = NAN;
    if (!t->has_centreline) {
        return ta_fail(msg, msg_len, TA_ERR_INPUT, "track '%s' (%s) has no centreline", t->name, t->file);
    }
    if (t->n_timing < 2) {
        return ta_fail(msg, msg_len, TA_ERR_INPUT,
                     "track '%s' (%s) has %zu timing splits; calibration needs at least 2", t->name,
                 t->file, t->n_timing);
    }
    fit_ctx f = { 0 };
    f.t = t;
    f.base = o->base;
    if (o->fit_friction)
        f.idx[f.k++] = 0;
    if (o->fit_drag_area)
        f.idx[f.k++] = 1;
    if (f.k == 0) {
        return ta_fail(msg, msg_len, TA_ERR_INPUT, "nothing to fit: both friction and drag area are fixed");
    }
    out->fitted[0] = o->fit_friction;
    out->fitted[1] = o->fit_drag_area;
    out->n_splits = t->n_timing;

    ta_speed_settings set;
    ta_speed_settings_defaults(&set);
    set.rel_tol = 1e-11;
    set.abs_tol = 1e-11;
    char smsg[256];
    f.sv = ta_speed_solver_create(&set, smsg, sizeof smsg);
    f.q = calloc(t->n_timing, sizeof *f.q);
    out->predicted_s = calloc(t->n_timing, sizeof *out->predicted_s);
    nlopt_opt opt = nlopt_create(NLOPT_LN_BOBYQA, (unsigned)f.k);
    f.opt = opt;
    ta_status st = TA_OK;
    if (!f.sv || !f.q || !out->predicted_s || !opt) {
        st = ta_fail(msg, msg_len, f.sv ? TA_ERR_NOMEM : TA_ERR_NUMERIC, "%s", f.sv ? "out of memory" : smsg);
        goto done;
    }

    double x[2], lb[2] = { 0.0, 0.0 }, ub[2];
    for (int j = 0; j < f.k; j++) {
        int w = f.idx[j];
        ub[j] = UPPER[w] / SCALE[w];
        x[j] = fmin(fmax(get_param(&o->base, w) / SCALE[w], 0.05), ub[j]);
    }
    double best = HUGE_VAL;
    nlopt_set_lower_bounds(opt, lb);
    nlopt_set_upper_bounds(opt, ub);
    nlopt_set_min_objective(opt, objective, &f);
    nlopt_set_xtol_rel(opt, TA_CALIB_XTOL_REL);
    nlopt_set_maxeval(opt, TA_CALIB_MAX_EVALS);
    nlopt_result res = nlopt_optimize(opt, x, &best);
    out->evaluations = f.evals;
    if (f.st != TA_OK) {
        st = ta_fail(msg, msg_len, f.st == TA_ERR_INPUT ? TA_ERR_NUMERIC : f.st,
                     "the fit failed: a prediction failed: %s", f.msg);
        goto done;
    }
    if (res == NLOPT_MAXEVAL_REACHED || res < 0) {
        st = ta_fail(msg, msg_len, TA_ERR_NUMERIC, "the fit did not converge: NLopt %s after %d evaluations",
                 res == NLOPT_MAXEVAL_REACHED ? "reached its evaluation budget" : nlopt_result_to_string(res),
                 f.evals);
        goto done;
    }
    out->params = o->base;
    for (int j = 0; j < f.k; j++) {
        int w = f.idx[j];
        set_param(&out->params, w, x[j] * SCALE[w]);
        if (x[j] < BOUND_TOL || x[j] > ub[j] - BOUND_TOL) {
            st = ta_fail(msg, msg_len, TA_ERR_NUMERIC,
                         "the fit did not converge to an interior optimum: %s ended on its bound %g; "
                     "the splits do not determine it (fix it with an option, or check the splits)",
                     param_name(w), x[j] < BOUND_TOL ? 0.0 : UPPER[w]);
            goto done;
        }
    }

    /* residuals and the maximum speed at the optimum */
    double vmax = 0.0;
    if (predict(&f, &out->params, &vmax) != TA_OK) {
        st = ta_fail(msg, msg_len, TA_ERR_NUMERIC, "the prediction at the optimum failed: %s", f.msg);
        goto done;
    }
    size_t n = t->n_timing;
    double rss = 0.0;
    for (size_t i = 0; i < n; i++) {
        if (!f.q[i].reached) {
            st = ta_fail(msg, msg_len, TA_ERR_NUMERIC,
                         "the fitted sled stops before the split at %g m", t->timing[i].station_m);
            goto done;
        }
        out->predicted_s[i] = f.q[i].at.time_s;
        double r = out->predicted_s[i] - t->timing[i].time_s;
        rss += r * r;
    }
    out->rms_residual_s = sqrt(rss / (double)n);
    out->max_speed_mps = vmax;

    /* Jacobian and dv_max/dp by central differences */
    double *jac = calloc(2 * n, sizeof *jac);
    if (!jac) {
        st = ta_fail(msg, msg_len, TA_ERR_NOMEM, "out of memory");
        goto done;
    }
    double gv[2] = { 0.0, 0.0 };
    for (int j = 0; j < f.k && st == TA_OK; j++) {
        int w = f.idx[j];
        double h = FD_STEP * SCALE[w], v0 = get_param(&out->params, w), vp = 0.0, vm = 0.0;
        ta_speed_params pp = out->params, pm = out->params;
        set_param(&pp, w, v0 + h);
        set_param(&pm, w, v0 - h);
        double *tp = jac + (size_t)j * n;
        if (predict(&f, &pp, &vp) != TA_OK)
            st = TA_ERR_NUMERIC;
        for (size_t i = 0; st == TA_OK && i < n; i++)
            tp[i] = f.q[i].reached ? f.q[i].at.time_s : NAN;
        if (st == TA_OK && predict(&f, &pm, &vm) != TA_OK)
            st = TA_ERR_NUMERIC;
        for (size_t i = 0; st == TA_OK && i < n; i++)
            tp[i] = (tp[i] - (f.q[i].reached ? f.q[i].at.time_s : NAN)) / (2.0 * h);
        gv[j] = (vp - vm) / (2.0 * h);
    }
    /* J^T J and its inverse (1x1 or 2x2) */
    double a[2][2] = { { 0, 0 }, { 0, 0 } };
    for (int j = 0; j < f.k; j++)
        for (int l = 0; l < f.k; l++)
            for (size_t i = 0; i < n; i++)
                a[j][l] += jac[(size_t)j * n + i] * jac[(size_t)l * n + i];
    free(jac);
    if (st != TA_OK) {
        st = ta_fail(msg, msg_len, st, "the Jacobian at the optimum could not be computed: %s", f.msg);
        goto done;
    }
    double inv[2][2] = { { 0, 0 }, { 0, 0 } };
    if (f.k == 1) {
        if (!(a[0][0] > 0.0) || !isfinite(a[0][0])) {
            st = ta_fail(msg, msg_len, TA_ERR_NUMERIC,
                         "the split times do not depend on %s (zero Jacobian)", param_name(f.idx[0]));
            goto done;
        }
        inv[0][0] = 1.0 / a[0][0];
    } else {
        double det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
        if (!(det > 1e-12 * a[0][0] * a[1][1]) || !isfinite(det)) {
            st = ta_fail(msg, msg_len, TA_ERR_NUMERIC,
                         "friction and drag area cannot be told apart from these splits (singular "
                     "Jacobian); fix one of them with an option");
            goto done;
        }
        inv[0][0] = a[1][1] / det;
        inv[1][1] = a[0][0] / det;
        inv[0][1] = inv[1][0] = -a[0][1] / det;
    }
    out->has_stderr = n > (size_t)f.k;
    if (out->has_stderr) {
        double s2 = rss / (double)(n - (size_t)f.k);
        double var_v = 0.0;
        for (int j = 0; j < f.k; j++)
            for (int l = 0; l < f.k; l++) {
                out->covariance[f.idx[j]][f.idx[l]] = s2 * inv[j][l];
                var_v += gv[j] * s2 * inv[j][l] * gv[l];
            }
        if (o->fit_friction)
            out->friction_stderr = sqrt(out->covariance[0][0]);
        if (o->fit_drag_area)
            out->drag_area_stderr_m2 = sqrt(out->covariance[1][1]);
        out->max_speed_stderr_mps = sqrt(fmax(var_v, 0.0));
    }

done:
    if (opt)
        nlopt_destroy(opt);
    free(f.q);
    ta_speed_solver_free(f.sv);
    if (st != TA_OK)
        ta_calibration_free(out);
    return st;
}

void ta_calibration_free(ta_calibration *c)
{
    if (!c)
        return;
    free(c->predicted_s);
    c->predicted_s = NULL;
}
