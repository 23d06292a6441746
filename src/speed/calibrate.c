/*
 * calibrate.c - friction and drag area fitted to split times (issue 11), as
 * Mossner et al. (2011) identified their model on Whistler timing.
 *
 * The fit: minimise S(p) = sum_i r_i(p)^2, r_i = t_pred(s_i; p) - t_i, over
 * p = (mu, C_d A) (or one of them) inside [0, 0.1] x [0, 2] m^2, by
 * Levenberg-Marquardt: at x (the variables scaled to O(1), mu / 0.005 and
 * C_d A / 0.1) solve (J^T J + lambda diag(J^T J)) d = -J^T r, accept x + d
 * (clamped into the box) when it lowers S and shrink lambda, else grow lambda
 * and solve again.  J_ij = d t_pred_i / d x_j by forward differences (step
 * 1e-4 of the scale), so one iteration costs k + 1 predictions; the problem
 * is nearly linear (split times are smooth and close to linear in mu and
 * C_d A), so from the middle of the ranges it converges in about 3 iterations.
 * It stops when the step is below 1e-9 of the scale.  The predictions use
 * rtol 1e-11: the differences (about 5e-4 s per step) then carry ~1e-6
 * relative integration noise and the step's truncation error is ~1e-4 relative.
 *
 * Uncertainty: the Jacobian of the last iteration (at the optimum to the step
 * tolerance) gives the usual linearised least-squares covariance
 * sigma^2 (J^T J)^-1 with sigma^2 = S / (n - k); the maximum speed's standard
 * error is sqrt(g^T C g) with g = d v_max / d p by the same differences.
 * With n - k degrees of freedom the 95% interval is t_{0.975, n-k} standard
 * errors wide (Student's t): 12.7 for 1 degree of freedom, 1.96 in the limit.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ta_speed.h"

static const double SCALE[2] = { 0.005, 0.1 };   /* typical friction, drag area (m^2) */
static const double UPPER[2] = { TA_CALIB_FRICTION_MAX, TA_CALIB_DRAG_AREA_MAX_M2 };
#define FD_STEP 1e-4        /* of SCALE: forward differences for J and dv_max/dp */
#define BOUND_TOL 1e-6      /* of SCALE: a fitted value this close to a bound sits on it */
#define XTOL 1e-9           /* of SCALE: a step this small has converged */
#define LAMBDA0 1e-9        /* Marquardt's damping, relative to diag(J^T J): nearly Gauss-Newton */
#define LAMBDA_MAX 1e12     /* beyond it no step lowers S: the fit is stuck */
#define MAX_ITER 100

typedef struct {
    const ta_track *t;
    ta_speed_solver *sv;
    ta_speed_params base;
    int idx[2];             /* which parameter each optimisation variable is */
    int k;                  /* number of variables */
    ta_speed_query *q;
    int evals;
    char msg[256];          /* the last failed prediction's reason */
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

static const char *param_name(int which) { return which == 0 ? "friction" : "drag area"; }

static ta_speed_params params_at(const fit_ctx *f, const double *x)
{
    ta_speed_params p = f->base;
    for (int j = 0; j < f->k; j++)
        set_param(&p, f->idx[j], x[j] * SCALE[f->idx[j]]);
    return p;
}

/* Predict the split times at x into t_out (n), the maximum speed into *vmax and
 * its station into *vmax_at (either may be NULL).  Returns the status; a split
 * the sled never reaches is TA_ERR_INPUT with *unreached its index. */
static ta_status predict(fit_ctx *f, const double *x, double *t_out, double *vmax, double *vmax_at,
                         size_t *unreached)
{
    ta_speed_params p = params_at(f, x);
    ta_speed_result r;
    size_t n = f->t->n_timing;
    for (size_t i = 0; i < n; i++)
        f->q[i].station_m = f->t->timing[i].station_m;
    f->evals++;
    ta_status st = ta_speed_predict(f->sv, &f->t->centreline, &p, 0.0, NULL, NULL, f->q, n, &r);
    if (st != TA_OK) {
        snprintf(f->msg, sizeof f->msg, "%s", ta_speed_error(f->sv));
        return st == TA_ERR_INPUT ? TA_ERR_NUMERIC : st;
    }
    for (size_t i = 0; i < n; i++) {
        if (!f->q[i].reached) {
            if (unreached)
                *unreached = i;
            return TA_ERR_INPUT;
        }
        t_out[i] = f->q[i].at.time_s;
    }
    if (vmax)
        *vmax = r.max_speed_mps;
    if (vmax_at)
        *vmax_at = r.max_speed_station_m;
    return TA_OK;
}

static double sum_sq(const fit_ctx *f, const double *tp)
{
    double s = 0.0;
    for (size_t i = 0; i < f->t->n_timing; i++) {
        double r = tp[i] - f->t->timing[i].time_s;
        s += r * r;
    }
    return s;
}

/* Solve the k x k system a d = b (k = 1 or 2).  Returns false when singular. */
static bool solve(int k, double a[2][2], const double *b, double *d)
{
    if (k == 1) {
        if (!(a[0][0] > 0.0) || !isfinite(a[0][0]))
            return false;
        d[0] = b[0] / a[0][0];
        return true;
    }
    double det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
    if (!(det > 1e-12 * a[0][0] * a[1][1]) || !isfinite(det))
        return false;
    d[0] = (a[1][1] * b[0] - a[0][1] * b[1]) / det;
    d[1] = (a[0][0] * b[1] - a[1][0] * b[0]) / det;
    return true;
}

double ta_student_t95(int dof)
{
    /* t_{0.975, dof}: the two-sided 95% quantile of Student's t to 6 decimals
     * (the standard tables; tests/test_calibrate.c checks each against the
     * CDF); beyond 30 the Cornish-Fisher expansion about z = 1.959964, whose
     * first omitted term is below 1e-6 there */
    static const double T[30] = { 12.706205, 4.302653, 3.182446, 2.776445, 2.570582, 2.446912, 2.364624,
                                  2.306004,  2.262157, 2.228139, 2.200985, 2.178813, 2.160369, 2.144787,
                                  2.131450,  2.119905, 2.109816, 2.100922, 2.093024, 2.085963, 2.079614,
                                  2.073873,  2.068658, 2.063899, 2.059539, 2.055529, 2.051831, 2.048407,
                                  2.045230,  2.042272 };
    if (dof < 1)
        return NAN;
    if (dof <= 30)
        return T[dof - 1];
    double z = 1.959963985, n = (double)dof, z2 = z * z;
    return z + z * (z2 + 1.0) / (4.0 * n) + z * ((5.0 * z2 + 16.0) * z2 + 3.0) / (96.0 * n * n) +
           z * (((3.0 * z2 + 19.0) * z2 + 17.0) * z2 - 15.0) / (384.0 * n * n * n);
}

void ta_calib_options_defaults(const ta_track *t, ta_calib_options *o)
{
    o->fit_friction = true;
    o->fit_drag_area = true;
    ta_track_speed_params(t, &o->base);
    o->base.friction_coeff = 0.5 * (t->speed_model.friction_coeff.lo + t->speed_model.friction_coeff.hi);
    o->base.drag_area_m2 = 0.5 * (t->speed_model.drag_area_m2.lo + t->speed_model.drag_area_m2.hi);
}

/* "friction within [0, 0.1] and drag area within [0, 2] m^2" for the fitted ones */
static void ranges_text(const fit_ctx *f, char *buf, size_t len)
{
    if (f->k == 2)
        snprintf(buf, len, "no friction within [0, %g] and drag area within [0, %g] m^2", UPPER[0], UPPER[1]);
    else
        snprintf(buf, len, "no %s within [0, %g]%s", param_name(f->idx[0]), UPPER[f->idx[0]],
                 f->idx[0] == 1 ? " m^2" : "");
}

/* "friction 0.0045, drag area 0.085 m^2" at x */
static void point_text(const fit_ctx *f, const double *x, char *buf, size_t len)
{
    ta_speed_params p = params_at(f, x);
    snprintf(buf, len, "friction %.6g, drag area %.6g m^2", p.friction_coeff, p.drag_area_m2);
}

ta_status ta_calibrate(const ta_track *t, const ta_calib_options *o, ta_calibration *out, char *msg,
                       size_t msg_len)
{
    memset(out, 0, sizeof *out);
    out->method = TA_CALIB_METHOD;
    out->friction_stderr = out->drag_area_stderr_m2 = out->max_speed_stderr_mps = NAN;
    out->t95 = NAN;
    if (!t->has_centreline) {
        return ta_fail(msg, msg_len, TA_ERR_INPUT, "track '%s' (%s) has no centreline", t->name, t->file);
    }
    if (t->n_timing < 2) {
        return ta_fail(msg, msg_len, TA_ERR_INPUT,
                       "track '%s' (%s) has %zu timing splits; calibration needs at least 2", t->name, t->file,
                       t->n_timing);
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
    const size_t n = t->n_timing;
    out->n_splits = n;
    out->last_split_m = t->timing[n - 1].station_m;

    ta_speed_settings set;
    ta_speed_settings_defaults(&set);
    set.rel_tol = 1e-11;
    set.abs_tol = 1e-11;
    char smsg[256] = "";
    ta_status st = TA_OK;
    f.sv = ta_speed_solver_create_status(&set, &st, smsg, sizeof smsg);
    f.q = calloc(n, sizeof *f.q);
    out->predicted_s = calloc(n, sizeof *out->predicted_s);
    /* work: t at x, t at the trial point, and k columns of t at x + h e_j */
    double *work = calloc((2 + 2) * n, sizeof *work);
    if (!f.sv || !f.q || !out->predicted_s || !work) {
        st = f.sv ? ta_fail(msg, msg_len, TA_ERR_NOMEM, "out of memory calibrating")
                  : ta_fail(msg, msg_len, st, "%s", smsg);
        goto done;
    }
    double *tx = work, *ttry = work + n, *tj[2] = { work + 2 * n, work + 3 * n };
    char where[160], range[160];
    ranges_text(&f, range, sizeof range);

    double x[2], ub[2];
    for (int j = 0; j < f.k; j++) {
        int w = f.idx[j];
        ub[j] = UPPER[w] / SCALE[w];
        x[j] = fmin(fmax(get_param(&o->base, w) / SCALE[w], 0.05), ub[j]);
    }
    size_t unreached = 0;
    double vmax = 0.0, vmax_at = 0.0, vj[2] = { 0.0, 0.0 };
    st = predict(&f, x, tx, &vmax, &vmax_at, &unreached);
    if (st == TA_ERR_INPUT) {
        /* the sled stops before a split at the start values: start from the
         * fastest corner of the box instead (no friction, no drag: the sled
         * goes furthest there, by the comparison argument of ta_centreline.h) */
        for (int j = 0; j < f.k; j++)
            x[j] = 0.0;
        st = predict(&f, x, tx, &vmax, &vmax_at, &unreached);
    }
    if (st == TA_ERR_INPUT) {
        point_text(&f, x, where, sizeof where);
        st = ta_fail(msg, msg_len, TA_ERR_NUMERIC,
                     "%s fit these splits: even at %s the sled stops before the split at %g m", range, where,
                     t->timing[unreached].station_m);
        goto done;
    }
    if (st != TA_OK) {
        st = ta_fail(msg, msg_len, st, "the fit failed: a prediction failed: %s", f.msg);
        goto done;
    }
    double S = sum_sq(&f, tx);
    double lambda = LAMBDA0;
    double jtj[2][2] = { { 0, 0 }, { 0, 0 } };
    bool converged = false, stuck = false;
    int iter = 0;
    for (; iter < MAX_ITER && !converged && !stuck; iter++) {
        /* the Jacobian at x by forward differences */
        for (int j = 0; j < f.k; j++) {
            double xp[2] = { x[0], x[1] };
            /* step inwards at the upper bound, so that the point stays in the box */
            double h = x[j] + FD_STEP <= ub[j] ? FD_STEP : -FD_STEP;
            xp[j] += h;
            st = predict(&f, xp, tj[j], &vj[j], NULL, &unreached);
            if (st != TA_OK) {
                point_text(&f, xp, where, sizeof where);
                st = st == TA_ERR_INPUT
                         ? ta_fail(msg, msg_len, TA_ERR_NUMERIC,
                                   "%s fit these splits: at %s the sled stops before the split at %g m "
                                   "(rms residual %.4g s at the best point found)",
                                   range, where, t->timing[unreached].station_m, sqrt(S / (double)n))
                         : ta_fail(msg, msg_len, st, "the fit failed: a prediction failed: %s", f.msg);
                goto done;
            }
            for (size_t i = 0; i < n; i++)
                tj[j][i] = (tj[j][i] - tx[i]) / h;
            vj[j] = (vj[j] - vmax) / h;
        }
        double g[2] = { 0.0, 0.0 };
        for (int j = 0; j < f.k; j++) {
            for (size_t i = 0; i < n; i++)
                g[j] += tj[j][i] * (tx[i] - t->timing[i].time_s);
            for (int l = 0; l < f.k; l++) {
                jtj[j][l] = 0.0;
                for (size_t i = 0; i < n; i++)
                    jtj[j][l] += tj[j][i] * tj[l][i];
            }
        }
        /* a variable on its bound whose descent points out of the box is held
         * there (the active set); the others take the step */
        bool active[2] = { false, false };
        int n_free = 0, free_j = 0;
        for (int j = 0; j < f.k; j++) {
            active[j] = (x[j] <= BOUND_TOL && g[j] > 0.0) || (x[j] >= ub[j] - BOUND_TOL && g[j] < 0.0);
            if (!active[j]) {
                n_free++;
                free_j = j;
            }
        }
        /* damped steps until one lowers S */
        for (;;) {
            double a[2][2] = { { jtj[0][0] * (1.0 + lambda), jtj[0][1] },
                               { jtj[1][0], jtj[1][1] * (1.0 + lambda) } };
            double b[2] = { -g[0], -g[1] }, d[2] = { 0.0, 0.0 };
            bool ok = true;
            if (n_free == f.k)
                ok = solve(f.k, a, b, d);
            else if (n_free == 1)
                ok = a[free_j][free_j] > 0.0 && isfinite(a[free_j][free_j]) &&
                     (d[free_j] = b[free_j] / a[free_j][free_j], true);
            if (!ok) {
                stuck = true;   /* a singular J^T J: reported below */
                break;
            }
            double xt[2] = { x[0], x[1] }, step = 0.0;
            for (int j = 0; j < f.k; j++) {
                xt[j] = fmin(fmax(x[j] + d[j], 0.0), ub[j]);
                step = fmax(step, fabs(xt[j] - x[j]));
            }
            if (step <= XTOL) {
                converged = true;   /* no step left to take: x is the optimum */
                break;
            }
            double vt = 0.0, vt_at = 0.0;
            st = predict(&f, xt, ttry, &vt, &vt_at, &unreached);
            if (st != TA_OK && st != TA_ERR_INPUT) {
                st = ta_fail(msg, msg_len, st, "the fit failed: a prediction failed: %s", f.msg);
                goto done;
            }
            double St = st == TA_OK ? sum_sq(&f, ttry) : INFINITY;   /* a stop is rejected */
            st = TA_OK;
            if (St < S) {
                memcpy(x, xt, sizeof x);
                memcpy(tx, ttry, n * sizeof *tx);
                vmax = vt;
                vmax_at = vt_at;
                S = St;
                lambda = fmax(lambda * 0.1, 1e-12);
                break;
            }
            lambda = fmax(lambda * 10.0, 1e-6);
            if (lambda > LAMBDA_MAX) {
                stuck = true;
                break;
            }
        }
    }
    out->evaluations = f.evals;
    out->iterations = iter;
    const double rms = sqrt(S / (double)n);
    point_text(&f, x, where, sizeof where);
    if (!converged) {
        double e[2] = { 1.0, 1.0 }, tmp[2];
        if (!solve(f.k, jtj, e, tmp))
            st = ta_fail(msg, msg_len, TA_ERR_NUMERIC,
                         "%s fit these splits: the split times do not tell the parameters apart (singular "
                         "Jacobian at %s, rms residual %.4g s); fix one of them with an option",
                         range, where, rms);
        else if (iter >= MAX_ITER)
            st = ta_fail(msg, msg_len, TA_ERR_NUMERIC,
                         "%s fit these splits: no convergence in %d iterations (at %s, rms residual %.4g s)",
                         range, MAX_ITER, where, rms);
        else
            st = ta_fail(msg, msg_len, TA_ERR_NUMERIC,
                         "%s fit these splits: no step from %s lowers the residual (rms %.4g s) without "
                         "stopping the sled before a split",
                         range, where, rms);
        goto done;
    }
    out->params = params_at(&f, x);
    for (int j = 0; j < f.k; j++) {
        int w = f.idx[j];
        if (x[j] < BOUND_TOL || x[j] > ub[j] - BOUND_TOL) {
            st = ta_fail(msg, msg_len, TA_ERR_NUMERIC,
                         "%s fit these splits: the least-squares fit ends with %s on its bound %g (%s, rms "
                         "residual %.4g s); check the splits, or fix %s with an option",
                         range, param_name(w), x[j] < BOUND_TOL ? 0.0 : UPPER[w], where, rms, param_name(w));
            goto done;
        }
    }
    memcpy(out->predicted_s, tx, n * sizeof *tx);
    out->rms_residual_s = rms;
    out->max_speed_mps = vmax;
    out->max_speed_station_m = vmax_at;
    /* beyond the last split the splits say nothing: the speed there is the model's */
    out->max_speed_extrapolated = vmax_at > out->last_split_m + 1e-6;

    /* the covariance from the last Jacobian, in the parameters' own units */
    double inv[2][2] = { { 0, 0 }, { 0, 0 } };
    for (int l = 0; l < f.k; l++) {
        double e[2] = { l == 0, l == 1 }, col[2];
        if (!solve(f.k, jtj, e, col)) {
            st = ta_fail(msg, msg_len, TA_ERR_NUMERIC,
                         "%s fit these splits with an uncertainty: the split times do not tell the parameters "
                         "apart (singular Jacobian at %s, rms residual %.4g s); fix one of them with an option",
                         range, where, rms);
            goto done;
        }
        /* x_j = p_j / SCALE_j: C_p = diag(SCALE) C_x diag(SCALE) */
        for (int j = 0; j < f.k; j++)
            inv[j][l] = col[j] * SCALE[f.idx[j]] * SCALE[f.idx[l]];
    }
    out->dof = (int)(n - (size_t)f.k);
    out->has_stderr = out->dof > 0;
    if (out->has_stderr) {
        double s2 = S / (double)out->dof;
        double var_v = 0.0;
        for (int j = 0; j < f.k; j++)
            for (int l = 0; l < f.k; l++) {
                out->covariance[f.idx[j]][f.idx[l]] = s2 * inv[j][l];
                var_v += (vj[j] / SCALE[f.idx[j]]) * s2 * inv[j][l] * (vj[l] / SCALE[f.idx[l]]);
            }
        if (o->fit_friction)
            out->friction_stderr = sqrt(out->covariance[0][0]);
        if (o->fit_drag_area)
            out->drag_area_stderr_m2 = sqrt(out->covariance[1][1]);
        out->max_speed_stderr_mps = sqrt(fmax(var_v, 0.0));
        out->t95 = ta_student_t95(out->dof);
    }

done:
    free(work);
    free(f.q);
    ta_speed_solver_free(f.sv);
    if (st != TA_OK)
        ta_calibration_free(out);
    return st;
}

void ta_calibration_uncertainty_note(const ta_calibration *c, char *buf, size_t len)
{
    int k = (int)c->fitted[0] + (int)c->fitted[1];
    if (!c->has_stderr)
        snprintf(buf, len, "no standard errors: %zu splits fit %d parameter%s exactly and leave no degree of "
                 "freedom for an uncertainty", c->n_splits, k, k == 1 ? "" : "s");
    else
        snprintf(buf, len, "standard errors (1 sigma) on %d degree%s of freedom: the 95%% interval is +- %.3g "
                 "standard errors (Student's t)%s", c->dof, c->dof == 1 ? "" : "s", c->t95,
                 c->dof <= 2 ? ", and with so few splits the standard errors are themselves rough" : "");
}

void ta_calibration_extrapolation_note(const ta_calibration *c, char *buf, size_t len)
{
    if (c->max_speed_extrapolated)
        snprintf(buf, len, "the maximum speed lies at station %.1f m, beyond the last split (%.1f m): it is "
                 "extrapolated by the model, not constrained by the splits", c->max_speed_station_m,
                 c->last_split_m);
    else if (len)
        buf[0] = '\0';
}

void ta_calibration_free(ta_calibration *c)
{
    if (!c)
        return;
    free(c->predicted_s);
    c->predicted_s = NULL;
}
