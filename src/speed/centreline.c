/*
 * centreline.c - speed, time and load along a centreline (doc/physics.md section 9),
 * integrated by CVODE in the station s.
 *
 * States: w = v^2 (m^2/s^2) and t (s).  Between consecutive breakpoints (grade
 * stations, curve ends, transition ends) the grade G = tan theta and the plan
 * curvature kappa are linear in s, so the right-hand side is smooth on each
 * piece; CVODE is re-initialised at every breakpoint and never steps across
 * one (CVodeSetStopTime), which is what keeps its error control honest at the
 * kinks of theta' and kappa'.
 *
 * Solver: Adams-Moulton with the fixed-point nonlinear solver.  The problem is
 * not stiff: its only decay rates are the drag rate rho C_d A / m ~ 1e-3 /m and
 * mu kappa ~ 1e-3 /m, far slower than the pieces' lengths of metres.
 *
 * Events (CVODE root-finding, all falling):
 *   g0 = w - v_stop^2   the sled has stopped (uphill outrun): a result
 *   g1 = dw/ds          a local maximum of the speed between samples
 *   g2 = d(N^2)/ds / 2  a local maximum of the load between samples
 * The maxima can also sit at a breakpoint (w' and N jump where theta' does),
 * so both one-sided values at every breakpoint are candidates too.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include "ta_centreline.h"
#include "ta_cvode.h"

enum { NSTATE = 2, NROOT = 3 };
enum { IW, IT };
#define MERGE_M 1e-9   /* breakpoints closer than this are one (stations are given to mm) */

/* One smooth piece [a, b]: G = G0 + dG (s - a), kappa = k0 + dk (s - a). */
typedef struct {
    double a, b;
    double G0, dG;
    double k0, dk;
    double z0;          /* height at a relative to the first station */
} piece;

struct ta_speed_solver {
    SUNContext sunctx;
    void *cvode;
    N_Vector y;
    SUNNonlinearSolver nls;
    ta_speed_settings settings;
    /* the run in progress */
    const piece *pc;
    double g, mu, drag_rate, w_stop;
    /* buffers reused across runs */
    piece *pieces;
    size_t cap_pieces;
    double *breaks;
    size_t cap_breaks;
    size_t *order;
    size_t cap_order;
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
    s->stop_speed_mps = 0.01;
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

double ta_centreline_curvature(const ta_centreline *c, double s)
{
    double k = 0.0;
    for (size_t i = 0; i < c->n_curves; i++)
        k = fmax(k, curve_kappa(&c->curves[i], s));
    return k;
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

/* d(N^2/m^2)/ds / 2 = A A' + B B' */
static double load_slope(const ta_speed_solver *sv, const piece *p, double w, const mech *m)
{
    double dA = -sv->g * m->sin_t * m->dtheta - m->dw * m->dtheta - w * m->ddtheta;
    double dB = m->dw * m->kappa + w * p->dk;
    return m->A * dA + m->B * dB;
}

static int rhs(sunrealtype s, N_Vector yv, N_Vector ydot, void *user)
{
    const ta_speed_solver *sv = user;
    const double *y = N_VGetArrayPointer(yv);
    double *d = N_VGetArrayPointer(ydot);
    if (!(y[IW] > 0.0))
        return 1;   /* recoverable: a trial step overshot the stop; CVODE retries smaller */
    mech m;
    eval_mech(sv, sv->pc, s, y[IW], &m);
    d[IW] = m.dw;
    d[IT] = 1.0 / sqrt(y[IW]);
    return isfinite(m.dw) ? 0 : 1;
}

static int roots(sunrealtype s, N_Vector yv, sunrealtype *gout, void *user)
{
    const ta_speed_solver *sv = user;
    const double *y = N_VGetArrayPointer(yv);
    mech m;
    eval_mech(sv, sv->pc, s, y[IW], &m);
    gout[0] = y[IW] - sv->w_stop;
    gout[1] = m.dw;
    gout[2] = load_slope(sv, sv->pc, y[IW], &m);
    return 0;
}

/* ------------------------------------------------------------------ create and destroy */

ta_speed_solver *ta_speed_solver_create(const ta_speed_settings *settings, char *msg, size_t msg_len)
{
    ta_speed_solver *sv = calloc(1, sizeof *sv);
    if (!sv) {
        ta_fail(msg, msg_len, TA_ERR_INPUT, "out of memory creating the speed solver");
        return NULL;
    }
    if (settings)
        sv->settings = *settings;
    else
        ta_speed_settings_defaults(&sv->settings);

    const char *step = "SUNContext_Create";
    int flag = SUNContext_Create(NULL, &sv->sunctx);
    if (flag != 0)
        goto fail;
    step = "N_VNew_Serial";
    sv->y = N_VNew_Serial(NSTATE, sv->sunctx);
    if (!sv->y)
        goto fail;
    N_VConst(1.0, sv->y);
    /* the project's CVODE set-up (ta_cvode.h): Adams, fixed point, silent,
     * compiled vector operations */
    sv->cvode = ta_cvode_create(sv->sunctx, rhs, sv->y, sv, sv->settings.rel_tol, sv->settings.abs_tol,
                                sv->settings.max_steps, NULL, &sv->nls, msg, msg_len);
    if (!sv->cvode) {
        ta_speed_solver_free(sv);
        return NULL;
    }
    step = "CVodeRootInit";
    if ((flag = CVodeRootInit(sv->cvode, NROOT, roots)) != CV_SUCCESS)
        goto fail;
    int dirs[NROOT] = { -1, -1, -1 };
    step = "CVodeSetRootDirection";
    if ((flag = CVodeSetRootDirection(sv->cvode, dirs)) != CV_SUCCESS)
        goto fail;
    /* w' or the load slope can be exactly 0 at a piece's start (a balanced curve) */
    step = "CVodeSetNoInactiveRootWarn";
    if ((flag = CVodeSetNoInactiveRootWarn(sv->cvode)) != CV_SUCCESS)
        goto fail;
    return sv;

fail:;
    char *name = flag ? CVodeGetReturnFlagName(flag) : NULL;
    ta_fail(msg, msg_len, TA_ERR_INPUT, "could not set up the CVODE integrator: %s failed (%s)", step,
            name ? name : "returned NULL");
    free(name);
    ta_speed_solver_free(sv);
    return NULL;
}

void ta_speed_solver_free(ta_speed_solver *sv)
{
    if (!sv)
        return;
    if (sv->cvode)
        CVodeFree(&sv->cvode);
    if (sv->nls)
        SUNNonlinSolFree(sv->nls);
    if (sv->y)
        N_VDestroy(sv->y);
    if (sv->sunctx)
        SUNContext_Free(&sv->sunctx);
    free(sv->pieces);
    free(sv->breaks);
    free(sv->order);
    free(sv);
}

const char *ta_speed_error(const ta_speed_solver *sv) { return sv->error; }

/* ------------------------------------------------------------------ the run */

static ta_status fail_numeric(ta_speed_solver *sv, const char *what, int flag, double s)
{
    char *name = CVodeGetReturnFlagName(flag);
    snprintf(sv->error, sizeof sv->error, "CVODE %s at station %.6g m: %s", what, s, name ? name : "unknown flag");
    free(name);
    return TA_ERR_NUMERIC;
}

static ta_status check_params(ta_speed_solver *sv, const ta_centreline *c, const ta_speed_params *p)
{
    const char *bad = NULL;
    double got = 0.0;
    if (!(isfinite(p->mass_kg) && p->mass_kg > 0.0))
        bad = "mass must be > 0 kg", got = p->mass_kg;
    else if (!(isfinite(p->friction_coeff) && p->friction_coeff >= 0.0 && p->friction_coeff <= 1.0))
        bad = "friction must be within [0, 1]", got = p->friction_coeff;
    else if (!(isfinite(p->drag_area_m2) && p->drag_area_m2 >= 0.0))
        bad = "drag area must be >= 0 m^2", got = p->drag_area_m2;
    else if (!(isfinite(p->air_density_kgpm3) && p->air_density_kgpm3 >= 0.0))
        bad = "air density must be >= 0 kg/m^3", got = p->air_density_kgpm3;
    else if (!(isfinite(p->gravity_mps2) && p->gravity_mps2 > 0.0))
        bad = "gravity must be > 0 m/s^2", got = p->gravity_mps2;
    else if (!(c->n_grade >= 2 && isfinite(c->start_speed_mps) && c->start_speed_mps > sv->settings.stop_speed_mps))
        bad = "the centreline needs two grade points and a start speed above the stopping speed",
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

static const size_t *sort_queries(ta_speed_solver *sv, const ta_speed_query *q, size_t n)
{
    if (grow((void **)&sv->order, &sv->cap_order, n ? n : 1, sizeof *sv->order))
        return NULL;
    for (size_t i = 0; i < n; i++)
        sv->order[i] = i;
    /* insertion sort: queries are few (sections, splits) and often sorted already */
    for (size_t i = 1; i < n; i++) {
        size_t v = sv->order[i], j = i;
        while (j > 0 && q[sv->order[j - 1]].station_m > q[v].station_m) {
            sv->order[j] = sv->order[j - 1];
            j--;
        }
        sv->order[j] = v;
    }
    return sv->order;
}

static void candidate(double value, double station, double *best, double *best_station)
{
    if (value > *best) {
        *best = value;
        *best_station = station;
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
    size_t np = build_pieces(sv, c);
    const size_t *order = sort_queries(sv, queries, n_queries);
    if (np == 0 || !order) {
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

    double *y = N_VGetArrayPointer(sv->y);
    y[IW] = c->start_speed_mps * c->start_speed_mps;
    y[IT] = 0.0;
    double w_max = -1.0, w_max_at = first, n_max = -1.0, n_max_at = first;
    long steps_total = 0, rhs_total = 0;
    double s = first;

    for (size_t ip = 0; ip < np; ip++) {
        const piece *pc = &sv->pieces[ip];
        const bool final_piece = ip + 1 == np;
        sv->pc = pc;
        mech m;
        eval_mech(sv, pc, pc->a, y[IW], &m);
        candidate(y[IW], pc->a, &w_max, &w_max_at);
        candidate(m.n_per_m, pc->a, &n_max, &n_max_at);
        while (next_output(&o) <= pc->a + MERGE_M)
            emit_at(sv, &o, pc, next_output(&o), y[IW], y[IT]);

        int flag = CVodeReInit(sv->cvode, pc->a, sv->y);
        if (flag == CV_SUCCESS)
            flag = CVodeSetStopTime(sv->cvode, pc->b);
        if (flag != CV_SUCCESS)
            return fail_numeric(sv, "re-initialisation failed", flag, pc->a);

        bool stopped = false;
        s = pc->a;
        for (;;) {
            double x = next_output(&o);
            if (x <= s + MERGE_M && x < pc->b - MERGE_M) {
                emit_at(sv, &o, pc, s, y[IW], y[IT]);   /* already there (a repeated station) */
                continue;
            }
            flag = CVode(sv->cvode, fmin(x, pc->b), sv->y, &s, CV_NORMAL);
            if (flag < 0)
                return fail_numeric(sv, "integration failed", flag, s);
            if (flag == CV_ROOT_RETURN) {
                int found[NROOT] = { 0, 0, 0 };
                if ((flag = CVodeGetRootInfo(sv->cvode, found)) != CV_SUCCESS)
                    return fail_numeric(sv, "root information unavailable", flag, s);
                eval_mech(sv, pc, s, y[IW], &m);
                if (found[1])
                    candidate(y[IW], s, &w_max, &w_max_at);
                if (found[2])
                    candidate(m.n_per_m, s, &n_max, &n_max_at);
                if (found[0]) {
                    stopped = true;
                    break;
                }
                continue;
            }
            /* an output within MERGE_M of the piece's end is emitted at the
             * next piece's start (or below, after the final piece) */
            if (s >= pc->b - MERGE_M) {
                s = pc->b;
                break;
            }
            emit_at(sv, &o, pc, s, y[IW], y[IT]);
        }
        long ns = 0, nr = 0;
        if ((flag = CVodeGetNumSteps(sv->cvode, &ns)) != CV_SUCCESS ||
            (flag = CVodeGetNumRhsEvals(sv->cvode, &nr)) != CV_SUCCESS)
            return fail_numeric(sv, "statistics unavailable", flag, s);
        steps_total += ns;
        rhs_total += nr;

        if (stopped) {
            /* w is smooth and falling through w_stop: extrapolate to w = 0 */
            eval_mech(sv, pc, s, y[IW], &m);
            double ds = m.dw < 0.0 ? y[IW] / -m.dw : 0.0;
            double s_stop = fmin(s + ds, pc->b);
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
        candidate(y[IW], pc->b, &w_max, &w_max_at);
        candidate(m.n_per_m, pc->b, &n_max, &n_max_at);
        if (final_piece) {
            while (next_output(&o) <= pc->b + MERGE_M)
                emit_at(sv, &o, pc, next_output(&o), y[IW], y[IT]);
            out->finish_time_s = y[IT];
            out->finish_speed_mps = sqrt(y[IW]);
        }
    }
    out->max_speed_mps = sqrt(w_max);
    out->max_speed_station_m = w_max_at;
    out->max_g_load = n_max / sv->g;
    out->max_g_load_station_m = n_max_at;
    out->steps = steps_total;
    out->rhs_evals = rhs_total;
    if (!isfinite(out->max_speed_mps) || !isfinite(out->max_g_load) ||
        (!out->stopped && !isfinite(out->finish_time_s))) {
        snprintf(sv->error, sizeof sv->error, "the prediction produced a non-finite result");
        return TA_ERR_NUMERIC;
    }
    return TA_OK;
}
