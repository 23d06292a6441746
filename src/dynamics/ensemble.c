/*
 * ensemble.c - many independent trajectories as one CVODE system, each ended
 * by its own events.  The method, the callbacks and their contract are in
 * ta_ensemble.h.
 *
 * Why one system: CVODE's cost per step is mostly per call, not per element,
 * so K trajectories in one instance cost far less than K runs.  Two changes
 * keep every trajectory as accurate as a single run: the block norm (the
 * largest of the blocks' weighted RMS norms, not the RMS over the whole
 * vector, which would let one trajectory's error hide behind the others'
 * small ones) and freezing (a finished trajectory's weights and derivatives
 * are zero, CVodeWFtolerances; nothing is re-initialised).
 *
 * Why events here rather than CVODE's root finding: CVODE re-evaluates every
 * trajectory's functions at every root return, K^2 work for K trajectories.
 * Here each running trajectory's functions are evaluated at each step's end
 * and located on its own block of the interpolating polynomial.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../base/ta_assert.h"
#include "ta_cvode.h"
#include "ta_ensemble.h"

enum { NCLASS = 7 }; /* capacities 1, 2, 4, ..., 64 */
_Static_assert(1 << (NCLASS - 1) == TA_ENSEMBLE_MAX, "size classes up to TA_ENSEMBLE_MAX");
#define QMAX 12 /* Adams' largest order */

/* One CVODE instance for ensembles of up to cap trajectories of ns states. */
typedef struct {
    int cap, ns;
    void *cvode;
    SUNNonlinearSolver nls;
    N_Vector y, work;
    N_Vector dky[QMAX + 1]; /* Taylor coefficients at the last step's end (lazily) */
} instance;

/* The engine's part of one trajectory of the run in progress. */
typedef struct {
    int item;          /* the caller's index (orders the messages) */
    ta_status status;
    int running;
    unsigned armed;    /* from_zero events that have been > 0 at a step end */
    double h[TA_ENSEMBLE_EVENTS_MAX];      /* event functions at the last step's end */
    double h_back[TA_ENSEMBLE_EVENTS_MAX]; /* ... one step further back (the grazing test) */
    double t_back;
    int have_back;
    double atol[TA_ENSEMBLE_NS_MAX];       /* absolute tolerance per state (the model's) */
    double rtol;                           /* relative tolerance: settings.rel_tol unless the model lowers it */
} slot_state;

struct ta_ensemble {
    const ta_ensemble_model *m;
    void *ctx;
    ta_ensemble_settings settings;
    SUNContext sunctx;
    instance inst[NCLASS][TA_ENSEMBLE_NS_MAX]; /* [size class][ns - 1] */
    instance *cur;                             /* the instance integrating */
    slot_state sl[TA_ENSEMBLE_MAX];
    int n;                                     /* trajectories in cur (the rest is padding) */
    int error_at;                              /* item of the failure in error[], -1 if none */
    char error[256];
};

/* ------------------------------------------------------------ errors */

static void keep_error(ta_ensemble *e, int item, const char *fmt, va_list ap)
{
    if (e->error_at >= 0 && e->error_at <= item)
        return;
    e->error_at = item;
    vsnprintf(e->error, sizeof e->error, fmt, ap);
}

void ta_ensemble_scale_rel_tol(ta_ensemble *e, int slot, double factor)
{
    if (factor > 0.0 && factor < 1.0)
        e->sl[slot].rtol = e->settings.rel_tol * factor;
}

void ta_ensemble_fail(ta_ensemble *e, int slot, ta_status st, const char *fmt, ...)
{
    slot_state *s = &e->sl[slot];
    s->running = 0;
    s->status = st;
    va_list ap;
    va_start(ap, fmt);
    keep_error(e, s->item, fmt, ap);
    va_end(ap);
}

void ta_ensemble_note(ta_ensemble *e, int item, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    keep_error(e, item, fmt, ap);
    va_end(ap);
}

void ta_ensemble_clear_error(ta_ensemble *e)
{
    e->error[0] = '\0';
    e->error_at = -1;
}

const char *ta_ensemble_error(const ta_ensemble *e) { return e->error; }

/* ------------------------------------------- CVODE's view of the ensemble */

static int rhs(sunrealtype t, N_Vector yv, N_Vector ydot, void *user)
{
    (void)t;
    ta_ensemble *e = user;
    const int ns = e->cur->ns, cap = e->cur->cap;
    TA_ASSERT(e->n <= cap && N_VGetLength(yv) == (sunindextype)cap * ns);
    const double *y = NV_DATA_S(yv);
    double *d = NV_DATA_S(ydot);
    int bad = 0;
    for (int i = 0; i < cap; i++) {
        double *di = d + (size_t)i * ns;
        if (i >= e->n || !e->sl[i].running) {
            for (int j = 0; j < ns; j++)
                di[j] = 0.0; /* frozen */
            continue;
        }
        bad |= e->m->rhs(e->ctx, i, ns, y + (size_t)i * ns, di) != 0;
    }
    return bad ? 1 : 0; /* 1: recoverable, CVODE retries with a smaller step */
}

/* Error weights: 1 / (rtol |y| + atol) for running trajectories, zero for
 * finished ones and the padding. */
static int weights(N_Vector yv, N_Vector ewt, void *user)
{
    const ta_ensemble *e = user;
    const int ns = e->cur->ns, cap = e->cur->cap;
    const double *y = NV_DATA_S(yv);
    double *w = NV_DATA_S(ewt);
    for (int i = 0; i < cap; i++) {
        int on = i < e->n && e->sl[i].running;
        const double *atol = e->sl[i].atol, rtol = on ? e->sl[i].rtol : 0.0;
        for (int j = 0; j < ns; j++) {
            size_t k = (size_t)i * ns + (size_t)j;
            w[k] = on ? 1.0 / (rtol * fabs(y[k]) + atol[j]) : 0.0;
        }
    }
    return 0;
}

/* The largest weighted RMS norm over the trajectories (blocks of ns); a NaN
 * stays, so that it fails the error test as it would in the RMS norm. */
static sunrealtype wrms_blocks(N_Vector x, N_Vector w, int ns)
{
    const sunindextype n = N_VGetLength(x);
    const double *xd = NV_DATA_S(x), *wd = NV_DATA_S(w);
    double worst = 0.0;
    for (sunindextype b = 0; b + ns <= n; b += ns) {
        double s = 0.0;
        for (int j = 0; j < ns; j++) {
            double p = xd[b + j] * wd[b + j];
            s += p * p;
        }
        if (s > worst || isnan(s))
            worst = s;
        if (isnan(worst))
            break;
    }
    return sqrt(worst / ns);
}

/* CVODE's norm takes no user data: one function per block size */
#define WRMS(k) \
    static sunrealtype wrms_blocks##k(N_Vector x, N_Vector w) { return wrms_blocks(x, w, k); }
WRMS(1) WRMS(2) WRMS(3) WRMS(4) WRMS(5) WRMS(6) WRMS(7) WRMS(8)
static sunrealtype (*const WRMS_OF[TA_ENSEMBLE_NS_MAX])(N_Vector, N_Vector) = {
    wrms_blocks1, wrms_blocks2, wrms_blocks3, wrms_blocks4, wrms_blocks5, wrms_blocks6, wrms_blocks7, wrms_blocks8};
_Static_assert(TA_ENSEMBLE_NS_MAX == 8, "one norm per block size");

/* ------------------------------------------------------ create and destroy */

static void instance_free(instance *x)
{
    ta_cvode_free(&x->cvode, &x->nls);
    for (int k = 0; k <= QMAX; k++)
        if (x->dky[k])
            N_VDestroy(x->dky[k]);
    if (x->work)
        N_VDestroy(x->work);
    if (x->y)
        N_VDestroy(x->y);
    memset(x, 0, sizeof *x);
}

/* The instance for k trajectories of ns states in *out, made on first use;
 * on failure its status, with the reason in msg. */
static ta_status instance_for(ta_ensemble *e, int k, int ns, instance **out, char *msg, size_t msg_len)
{
    int c = 0;
    while ((1 << c) < k)
        c++;
    instance *x = &e->inst[c][ns - 1];
    *out = x;
    if (x->cvode)
        return TA_OK;
    *out = NULL;
    x->cap = 1 << c;
    x->ns = ns;
    x->y = N_VNew_Serial((sunindextype)x->cap * ns, e->sunctx);
    x->work = x->y ? ta_cvode_clone(x->y) : NULL;
    if (!x->y || !x->work) {
        instance_free(x);
        return ta_fail(msg, msg_len, TA_ERR_NOMEM, "out of memory for an ensemble of %d trajectories", 1 << c);
    }
    N_VConst(0.0, x->y);
    /* compiled vector operations (ta_cvode_create) and the block norm;
     * CVODE's internal vectors are clones and inherit them */
    ta_cvode_fast_serial_ops(x->y);
    x->y->ops->nvwrmsnorm = WRMS_OF[ns - 1];
    x->cvode = ta_cvode_create(e->sunctx, rhs, x->y, e, e->settings.rel_tol, e->settings.abs_tol,
                               e->settings.max_steps, weights, &x->nls, msg, msg_len);
    if (!x->cvode) {
        instance_free(x);
        return TA_ERR_NUMERIC;
    }
    *out = x;
    return TA_OK;
}

ta_status ta_ensemble_create(const ta_ensemble_model *m, void *ctx, const ta_ensemble_settings *s, int ns_first,
                             ta_ensemble **out, char *msg, size_t msg_len)
{
    *out = NULL;
    if (!(m->n_events >= 1 && m->n_events <= TA_ENSEMBLE_EVENTS_MAX && ns_first >= 1 &&
          ns_first <= TA_ENSEMBLE_NS_MAX && ((m->grazing | m->from_zero) >> m->n_events) == 0))
        return ta_fail(msg, msg_len, TA_ERR_INPUT,
                       "an ensemble model needs 1 to %d events (its flags naming only those) and 1 to %d states",
                       TA_ENSEMBLE_EVENTS_MAX, TA_ENSEMBLE_NS_MAX);
    ta_ensemble *e = calloc(1, sizeof *e);
    if (!e)
        return ta_fail(msg, msg_len, TA_ERR_NOMEM, "out of memory creating the simulator");
    e->m = m;
    e->ctx = ctx;
    e->settings = *s;
    ta_ensemble_clear_error(e);
    int flag = SUNContext_Create(NULL, &e->sunctx);
    if (flag != 0) {
        free(e);
        return ta_fail(msg, msg_len, TA_ERR_NUMERIC,
                       "could not set up the CVODE integrator: SUNContext_Create failed (%d)", flag);
    }
    instance *x;
    ta_status st = instance_for(e, 1, ns_first, &x, msg, msg_len);
    if (st != TA_OK) {
        ta_ensemble_free(e);
        return st;
    }
    *out = e;
    return TA_OK;
}

void ta_ensemble_free(ta_ensemble *e)
{
    if (!e)
        return;
    for (int c = 0; c < NCLASS; c++)
        for (int j = 0; j < TA_ENSEMBLE_NS_MAX; j++)
            instance_free(&e->inst[c][j]);
    if (e->sunctx)
        SUNContext_Free(&e->sunctx);
    free(e);
}

/* ----------------------------------------------------- events on a step */

/* CVODE's interpolating polynomial of the last step, as Taylor coefficients at
 * its end t_n: y(t) = sum_k c_k (t - t_n)^k / k!. */
typedef struct {
    int ready, q;
    double tn;
} taylor;

static int taylor_prepare(ta_ensemble *e, taylor *p, double tn)
{
    if (p->ready)
        return CV_SUCCESS;
    instance *x = e->cur;
    int q = 0, flag = CVodeGetLastOrder(x->cvode, &q);
    if (flag != CV_SUCCESS)
        return flag;
    for (int k = 0; k <= q; k++) {
        if (!x->dky[k] && !(x->dky[k] = ta_cvode_clone(x->y)))
            return CV_MEM_FAIL;
        if ((flag = CVodeGetDky(x->cvode, tn, k, x->dky[k])) != CV_SUCCESS)
            return flag;
    }
    p->ready = 1;
    p->q = q;
    p->tn = tn;
    return CV_SUCCESS;
}

/* The trajectory in slot fails: the polynomial could not be had (flag from taylor_prepare). */
static void taylor_failed(ta_ensemble *e, int slot, int flag, double tn)
{
    if (flag == CV_MEM_FAIL) {
        ta_ensemble_fail(e, slot, TA_ERR_NOMEM, "out of memory for the interpolating polynomial at t = %.6g s", tn);
        return;
    }
    char msg[200];
    ta_cvode_message(msg, sizeof msg, "interpolation failed", flag, tn);
    ta_ensemble_fail(e, slot, TA_ERR_NUMERIC, "%s", msg);
}

/* The block of slot i of the polynomial at t, into y[ns]. */
static void taylor_eval(const ta_ensemble *e, const taylor *p, int i, double t, double *y)
{
    const instance *x = e->cur;
    const double dt = t - p->tn;
    for (int j = 0; j < x->ns; j++) {
        size_t k0 = (size_t)i * x->ns + (size_t)j;
        double acc = NV_DATA_S(x->dky[p->q])[k0];
        for (int k = p->q - 1; k >= 0; k--)
            acc = NV_DATA_S(x->dky[k])[k0] + acc * dt / (double)(k + 1);
        y[j] = acc;
    }
}

/* Event function ev of slot i at t on the polynomial. */
static double event_at(const ta_ensemble *e, const taylor *p, int i, int ev, double t)
{
    double y[TA_ENSEMBLE_NS_MAX], h[TA_ENSEMBLE_EVENTS_MAX];
    taylor_eval(e, p, i, t, y);
    e->m->events(e->ctx, i, y, 1, h);
    return h[ev];
}

/* The time in [ta, tb] where event function ev of slot i reaches 0, given
 * ha > 0 >= hb: the Illinois variant of regula falsi; returns the end of the
 * final bracket on the event side, as CVODE does. */
static double locate(const ta_ensemble *e, const taylor *p, int i, int ev, double ta, double ha, double tb, double hb,
                     double ttol)
{
    int side = 0;
    for (int it = 0; it < 100 && tb - ta > ttol; it++) {
        double t = tb - hb * (tb - ta) / (hb - ha);
        /* keep the trial point inside the bracket by at least half the tolerance */
        double lo = ta + 0.5 * ttol, hi = tb - 0.5 * ttol;
        if (!(t > lo))
            t = lo;
        if (!(t < hi))
            t = hi;
        double h = event_at(e, p, i, ev, t);
        if (h <= 0.0) {
            tb = t;
            hb = h;
            if (side == -1)
                ha *= 0.5;
            side = -1;
        } else {
            ta = t;
            ha = h;
            if (side == +1)
                hb *= 0.5;
            side = +1;
        }
    }
    return tb;
}

/* Does the parabola through (t0, n0), (t1, n1), (t2, n2) have its minimum
 * inside (t1, t2), below half the smaller of n1 and n2?  Then the function
 * may have dipped to 0 between two positive step-end values. */
static int grazing_dip(double t0, double n0, double t1, double n1, double t2, double n2)
{
    /* Newton form n(t) = n0 + d01 (t - t0) + a (t - t0)(t - t1), with the
     * divided differences d01 = n[t0, t1] and a = n[t0, t1, t2] */
    double d01 = (n1 - n0) / (t1 - t0), d12 = (n2 - n1) / (t2 - t1);
    double a = (d12 - d01) / (t2 - t0);
    if (!(a > 0.0))
        return 0;
    /* n'(tv) = d01 + a (2 tv - t0 - t1) = 0 */
    double tv = 0.5 * (t0 + t1) - d01 / (2.0 * a);
    if (!(tv > t1 && tv < t2))
        return 0;
    double nv = n0 + d01 * (tv - t0) + a * (tv - t0) * (tv - t1);
    return nv < 0.5 * fmin(n1, n2);
}

/* The minimum of event function ev of slot i over [ta, tb] on the
 * polynomial, by golden section; its time and value. */
static void min_event(const ta_ensemble *e, const taylor *p, int i, int ev, double ta, double tb, double *t_min,
                      double *h_min)
{
    const double gr = 0.6180339887498949;
    double a = ta, b = tb;
    double c = b - gr * (b - a), d = a + gr * (b - a);
    double fc = event_at(e, p, i, ev, c);
    double fd = event_at(e, p, i, ev, d);
    for (int it = 0; it < 40 && b - a > 1e-6 * (tb - ta); it++) {
        if (fc <= 0.0) { /* already below: that is enough for a bracket */
            *t_min = c;
            *h_min = fc;
            return;
        }
        if (fc < fd) {
            b = d;
            d = c;
            fd = fc;
            c = b - gr * (b - a);
            fc = event_at(e, p, i, ev, c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + gr * (b - a);
            fd = event_at(e, p, i, ev, d);
        }
    }
    *t_min = fc < fd ? c : d;
    *h_min = fmin(fc, fd);
}

/* After a step from t_prev to tn: the events of running slot i.  Returns 1
 * when the trajectory ended (finished or failed) with its time in *t_event.
 * Runs for every trajectory at every step: the sets of events are bit masks,
 * and only the events a flag names are looked at for it. */
static int check_events(ta_ensemble *e, taylor *p, int i, double t_prev, double tn, double h_step,
                        const double *y_tn, long steps, long rhs_evals, double *t_event)
{
    const ta_ensemble_model *m = e->m;
    const int ne = m->n_events;
    TA_ASSERT(i >= 0 && i < e->n && e->n <= e->cur->cap);
    slot_state *s = &e->sl[i];
    double h[TA_ENSEMBLE_EVENTS_MAX];
    m->events(e->ctx, i, y_tn, 0, h);
    const unsigned armed = ~m->from_zero | s->armed;
    unsigned crossed = 0;
    for (int ev = 0; ev < ne; ev++)
        if ((armed >> ev & 1u) && s->h[ev] > 0.0 && h[ev] <= 0.0)
            crossed |= 1u << ev;
    /* A grazing event: positive at both ends of the step, it may have dipped
     * below 0 inside it.  The parabola through its last three step-end values
     * flags a dip; then its minimum on the polynomial is found and, if <= 0,
     * it ends the bracket (t_dip, h_dip). */
    double t_dip[TA_ENSEMBLE_EVENTS_MAX], h_dip[TA_ENSEMBLE_EVENTS_MAX];
    unsigned dipped = 0;
    for (unsigned g = s->have_back ? m->grazing & ~crossed : 0; g; g &= g - 1) {
        const int ev = __builtin_ctz(g);
        if (!(s->h[ev] > 0.0 && h[ev] > 0.0 && grazing_dip(s->t_back, s->h_back[ev], t_prev, s->h[ev], tn, h[ev])))
            continue;
        int flag = taylor_prepare(e, p, tn);
        if (flag != CV_SUCCESS) {
            /* without the polynomial a dip cannot be ruled out: no quiet guess */
            taylor_failed(e, i, flag, tn);
            return 1;
        }
        min_event(e, p, i, ev, t_prev, tn, &t_dip[ev], &h_dip[ev]);
        if (h_dip[ev] <= 0.0)
            dipped |= 1u << ev;
    }
    crossed |= dipped;
    s->t_back = t_prev;
    for (unsigned g = m->grazing; g; g &= g - 1)
        s->h_back[__builtin_ctz(g)] = s->h[__builtin_ctz(g)];
    s->have_back = 1;
    if (!crossed) {
        for (unsigned z = m->from_zero & ~s->armed; z; z &= z - 1) {
            const int ev = __builtin_ctz(z);
            if (h[ev] <= 0.0) {
                /* never rose above 0: it happens at once */
                s->running = 0;
                m->on_event(e->ctx, i, 1u << ev, tn, y_tn, steps, rhs_evals);
                *t_event = tn;
                return 1;
            }
        }
        memcpy(s->h, h, sizeof(double) * (size_t)ne);
        for (unsigned z = m->from_zero & ~s->armed; z; z &= z - 1)
            if (h[__builtin_ctz(z)] > 0.0)
                s->armed |= z & -z;
        return 0;
    }
    int flag = taylor_prepare(e, p, tn);
    if (flag != CV_SUCCESS) {
        taylor_failed(e, i, flag, tn);
        return 1;
    }
    const double ttol = 100.0 * 2.220446049250313e-16 * (fabs(tn) + fabs(h_step));
    double t_ev[TA_ENSEMBLE_EVENTS_MAX], first = tn;
    double ya[TA_ENSEMBLE_NS_MAX], ha[TA_ENSEMBLE_EVENTS_MAX];
    taylor_eval(e, p, i, t_prev, ya);
    m->events(e->ctx, i, ya, 1, ha);
    for (unsigned c = crossed; c; c &= c - 1) {
        const int ev = __builtin_ctz(c);
        const int dip = dipped >> ev & 1u;
        t_ev[ev] = ha[ev] > 0.0 ? locate(e, p, i, ev, t_prev, ha[ev], dip ? t_dip[ev] : tn, dip ? h_dip[ev] : h[ev], ttol)
                                : t_prev;
        if (t_ev[ev] < first)
            first = t_ev[ev];
    }
    unsigned found = 0;
    for (unsigned c = crossed; c; c &= c - 1)
        if (t_ev[__builtin_ctz(c)] <= first + ttol)
            found |= c & -c;
    double y[TA_ENSEMBLE_NS_MAX];
    taylor_eval(e, p, i, first, y);
    *t_event = first;
    s->running = 0;
    m->on_event(e->ctx, i, found, first, y, steps, rhs_evals);
    return 1;
}

/* ----------------------------------------------------------- integration */

typedef struct {
    double interval_s;
    long next; /* index of the next sample time */
    int on;
} sampler;

/* Emit the samples at k dt in (.., t_end) (strictly before t_end) of the
 * single trajectory, from CVODE's dense output. */
static int emit_samples(ta_ensemble *e, sampler *sm, double t_end)
{
    while (sm->on) {
        double ts = (double)sm->next * sm->interval_s;
        if (!(ts < t_end))
            break;
        int flag = CVodeGetDky(e->cur->cvode, ts, 0, e->cur->work);
        if (flag != CV_SUCCESS)
            return flag;
        sm->on = e->m->sample(e->ctx, ts, NV_DATA_S(e->cur->work)) == 0;
        sm->next++;
    }
    return CV_SUCCESS;
}

/* Integrate the n trajectories item[0..n) as one ensemble.  Returns the
 * number still running when CVODE failed (their items compacted into
 * retry[]), 0 when every trajectory finished or failed on its own. */
static int integrate(ta_ensemble *e, int n, int ns, const int *item, sampler *sm, int *retry)
{
    for (int i = 0; i < n; i++) {
        slot_state *s = &e->sl[i];
        memset(s, 0, sizeof *s);
        s->item = item[i];
        s->running = 1;
    }
    instance *x;
    char why[256];
    ta_status st = instance_for(e, n, ns, &x, why, sizeof why);
    if (st != TA_OK) {
        for (int i = 0; i < n; i++)
            ta_ensemble_fail(e, i, st, "%s", why);
        return 0;
    }
    e->cur = x;
    e->n = n;
    double *y = NV_DATA_S(x->y);
    N_VConst(0.0, x->y);
    double h0 = INFINITY;
    for (int i = 0; i < n; i++) {
        slot_state *s = &e->sl[i];
        double *yi = y + (size_t)i * ns;
        s->rtol = e->settings.rel_tol;
        h0 = fmin(h0, e->m->init(e->ctx, i, item[i], ns, yi, s->atol));
        e->m->events(e->ctx, i, yi, 1, s->h);
        /* An event whose function is already <= 0 at the start (other than
         * one that starts at 0) has happened there: the trajectory ends at
         * t = 0 (a contact whose normal force is <= 0 at entry).
         * A sign change from > 0 would never come. */
        unsigned at_start = 0;
        for (int ev = 0; ev < e->m->n_events; ev++)
            if (!(e->m->from_zero >> ev & 1u) && !(s->h[ev] > 0.0))
                at_start |= 1u << ev;
        if (at_start) {
            s->running = 0;
            e->m->on_event(e->ctx, i, at_start, 0.0, yi, 0, 0);
        }
    }

    const double t_max = e->settings.max_time_s;
    int flag = CVodeReInit(x->cvode, 0.0, x->y);
    if (flag == CV_SUCCESS)
        flag = CVodeSetInitStep(x->cvode, h0);
    if (flag == CV_SUCCESS)
        flag = CVodeSetStopTime(x->cvode, t_max);
    if (flag != CV_SUCCESS) {
        char msg[200];
        ta_cvode_message(msg, sizeof msg, "set-up failed", flag, 0.0);
        for (int i = 0; i < n; i++)
            ta_ensemble_fail(e, i, TA_ERR_NUMERIC, "%s", msg);
        return 0;
    }

    if (sm && sm->on) {
        sm->on = e->m->sample(e->ctx, 0.0, y) == 0;
        sm->next = 1;
    }

    int running = 0;
    for (int i = 0; i < n; i++)
        running += e->sl[i].running;
    long steps = 0;
    double t = 0.0;
    while (running > 0) {
        double t_prev = t;
        flag = CVode(x->cvode, t_max, x->y, &t, CV_ONE_STEP);
        if (flag < 0) {
            if (n == 1) {
                char msg[200];
                ta_cvode_message(msg, sizeof msg, "integration failed", flag, t);
                ta_ensemble_fail(e, 0, TA_ERR_NUMERIC, "%s", msg);
                return 0;
            }
            int k = 0;
            for (int i = 0; i < n; i++)
                if (e->sl[i].running)
                    retry[k++] = item[i];
            return k;
        }
        steps++;
        long nrhs = 0;
        if (CVodeGetNumRhsEvals(x->cvode, &nrhs) != CV_SUCCESS)
            nrhs = 0;
        double h_step = t - t_prev;
        taylor p = {0, 0, 0.0};
        double t_single_event = INFINITY;
        for (int i = 0; i < n; i++) {
            if (!e->sl[i].running)
                continue;
            double t_ev = t;
            if (check_events(e, &p, i, t_prev, t, h_step, y + (size_t)i * ns, steps, nrhs, &t_ev)) {
                running--;
                t_single_event = t_ev;
                continue;
            }
            if (steps >= e->settings.max_steps || t >= t_max) {
                const char *why_bound = steps >= e->settings.max_steps ? "step bound reached (CV_TOO_MUCH_WORK)"
                                                                        : "time bound reached";
                ta_ensemble_fail(e, i, TA_ERR_NUMERIC, "%s within %.3g s (%ld steps): %s; %s", e->m->no_event, t,
                                 steps, e->m->no_event_why, why_bound);
                running--;
            }
        }
        if (sm && sm->on) {
            double t_end = n == 1 && !e->sl[0].running ? t_single_event : t;
            if (!(t_end <= t))
                t_end = t;
            /* samples before the event, then the event instant */
            if (emit_samples(e, sm, n == 1 && !e->sl[0].running ? t_end : nextafter(t, INFINITY)) != CV_SUCCESS)
                sm->on = 0;
            if (!e->sl[0].running && e->sl[0].status == TA_OK && sm->on) {
                double yr[TA_ENSEMBLE_NS_MAX];
                if (p.ready) {
                    taylor_eval(e, &p, 0, t_end, yr);
                } else {
                    memcpy(yr, y, sizeof(double) * (size_t)ns);
                }
                e->m->sample(e->ctx, t_end, yr);
            }
        }
    }
    return 0;
}

ta_status ta_ensemble_run(ta_ensemble *e, int n, int ns, const int *item, ta_status *status,
                          double sample_interval_s)
{
    if (n <= 0)
        return TA_OK;
    if (n > TA_ENSEMBLE_MAX || ns < 1 || ns > TA_ENSEMBLE_NS_MAX) {
        for (int i = 0; i < n; i++) {
            status[i] = TA_ERR_INPUT;
            ta_ensemble_note(e, item[i], "an ensemble holds 1 to %d trajectories of 1 to %d states (got %d of %d)",
                             TA_ENSEMBLE_MAX, TA_ENSEMBLE_NS_MAX, n, ns);
        }
        return TA_ERR_INPUT;
    }
    sampler sm = {sample_interval_s, 1, n == 1 && sample_interval_s > 0.0 && e->m->sample != NULL};
    int retry[TA_ENSEMBLE_MAX];
    int n_retry = integrate(e, n, ns, item, sm.on ? &sm : NULL, retry);
    for (int i = 0; i < n; i++)
        status[i] = e->sl[i].status;
    /* CVODE failed on the ensemble: its running trajectories one by one */
    for (int r = 0; r < n_retry; r++) {
        int slot = 0;
        while (item[slot] != retry[r])
            slot++;
        integrate(e, 1, ns, &retry[r], NULL, NULL);
        status[slot] = e->sl[0].status;
    }
    for (int i = 0; i < n; i++)
        if (status[i] != TA_OK)
            return status[i];
    return TA_OK;
}
