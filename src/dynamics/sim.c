/*
 * sim.c - the contact phase of a particle on a fillet, integrated by CVODE,
 * many trajectories per CVODE instance.
 *
 * State of one trajectory (NS = 5, or 6 with friction):
 *   y = (u, v, u', v', path length[, friction work per unit mass]).
 * Equations (doc/physics.md section 3), for any ta_surface:
 *
 *     h     = r_uu u'^2 + 2 r_uv u'v' + r_vv v'^2
 *     N/m   = n . h + g n_z
 *     G q'' = -g (r_u . k, r_v . k) - (r_u . h, r_v . h) - mu (N/m) (r_u . vhat, r_v . vhat)
 *
 * Solver: CVODE with Adams-Moulton and the fixed-point nonlinear solver
 * (ta_cvode.h).  The problem is small and not stiff: the contact lasts ~0.04 s
 * and the fastest time scale is r / (s0 sin gamma) ~ 0.02 s, so an implicit BDF
 * method with Newton iterations and a Jacobian would only add cost.
 *
 * Ensembles.  A batch of K inputs is one ODE system of K independent blocks of
 * NS states, integrated by one CVODE instance: CVODE's cost per step is mostly
 * per call, not per element, so K trajectories cost far less than K runs.  Two
 * changes keep every trajectory as accurate as a single run:
 *   - the error norm is the largest of the trajectories' weighted RMS norms, not
 *     the RMS over the whole vector (which would let one trajectory's error hide
 *     behind the others' small ones);
 *   - a finished trajectory is frozen: its error weights are zero
 *     (CVodeWFtolerances) and its derivatives are zero, so it no longer limits
 *     the step; nothing is re-initialised.
 * The padding of an ensemble larger than the batch is frozen from the start.
 *
 * Events, detected here rather than by CVODE's root finding (which re-evaluates
 * every trajectory's functions at every root return, K^2 work for K
 * trajectories).  CVODE takes one step at a time (CV_ONE_STEP); after each step
 * the event functions of each running trajectory are evaluated at the step's
 * end; a sign change in the direction given is located on CVODE's
 * interpolating polynomial (the Taylor coefficients from CVodeGetDky at the
 * step's end, evaluated for that trajectory's block only) by the Illinois
 * method, to CVODE's own root tolerance 100 u (|t| + |h|).  The functions
 * (directions in brackets):
 *   N/m           (falling) contact lost
 *   v - v_top     (rising)  top of fillet: the wall takes over, contact ends
 *   v             (falling) back on the floor; armed once v > 0 (it is 0 at O)
 *   |vel| - 1e-4 s0 (falling, with friction only) the runner has stopped:
 *                 Coulomb friction has no direction at rest, so this is an error
 *   v_end - v     (falling, surfaces that end only) the end of a measured
 *                 profile reached still in contact
 * Several in one step: the earliest decides; at one instant the geometric ones
 * win (at v = v_top the wall takes over whatever N does; at v = 0 the floor).
 * Another way for a surface to end is one more function in eval_events.
 *
 * Work bounds hold per trajectory: more than max_steps steps, or contact beyond
 * max_time_s (CVODE's stop time), fails that trajectory only.  If CVODE itself
 * fails on an ensemble, its running trajectories are re-run one by one, so that
 * only the one that cannot be integrated fails.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ta_cvode.h"
#include "ta_sim.h"

enum { NS_MAX = 6, NEVENT = 5, NCLASS = 7 }; /* ensemble capacities 1, 2, 4, ..., 64 */
enum { IU, IV, IUP, IVP, IPATH, IFWORK };
enum { EV_CONTACT, EV_TOP, EV_FLOOR, EV_STOPPED, EV_END };
#define STOP_FRACTION 1e-4 /* of s0: below this speed the runner has stopped */
#define QMAX 12            /* Adams' largest order */

/* One CVODE instance for ensembles of up to cap trajectories of ns states. */
typedef struct {
    int cap, ns;
    void *cvode;
    SUNNonlinearSolver nls;
    N_Vector y, work;
    N_Vector dky[QMAX + 1]; /* Taylor coefficients at the last step's end (lazily) */
} ensemble;

/* One trajectory of the batch in progress. */
typedef struct {
    const ta_sim_input *in;
    ta_sim_result *out;
    ta_status status;
    int running;
    int floor_armed;
    double h[NEVENT];  /* event functions at the last step's end, oriented: > 0 before the event */
    double energy0, momentum0;
    double atol[NS_MAX]; /* absolute tolerance per state (see integrate) */
    double t_back, n_back; /* N/m one step further back, for the grazing test */
    double n_rhs, speed_rhs; /* N/m and |vel| at the last right-hand side evaluation */
    int have_back;
} traj;

struct ta_sim {
    SUNContext sunctx;
    ta_sim_settings settings;
    ensemble ens[NCLASS][2]; /* [size class][ns 5 or 6] */
    ensemble *cur;           /* the ensemble integrating */
    traj tr[TA_SIM_BATCH_MAX];
    int n_tr;                /* trajectories in the current ensemble (the rest is padding) */
    long runs;
    int error_at;            /* batch index of the failure in error[], -1 if none */
    char error[256];
};

/* ------------------------------------------------------------------ helpers */

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

void ta_sim_input_defaults(ta_sim_input *in)
{
    memset(in, 0, sizeof *in);
    in->mass_kg = 110.0;
    in->friction_coeff = 0.0;
    in->com_fraction = 1.0;
    in->gravity_mps2 = TA_GRAVITY_MPS2;
}

void ta_sim_settings_for_accuracy(ta_sim_settings *s, double accuracy_rel)
{
    s->accuracy_rel = accuracy_rel;
    s->rel_tol = 0.05 * accuracy_rel;
    s->abs_tol = s->rel_tol;
}

void ta_sim_settings_defaults(ta_sim_settings *s)
{
    ta_sim_settings_for_accuracy(s, TA_SIM_ACCURACY_REL);
    s->max_steps = 200000;
    s->max_time_s = 120.0; /* a fillet tens of metres high takes seconds to ride up and down */
}

/* ----------------------------------------------------------- the mechanics */

/* Kinematics and forces at one state: what the RHS, the events and the result
 * all need.  Keeping it in one place means the normal force that ends the
 * contact is the same expression as the one reported. */
typedef struct {
    ta_surface_frame f;
    double vel[3];     /* world velocity, m/s */
    double speed;      /* |vel| */
    double n_per_m;    /* N/m, m/s^2 */
    double udd, vdd;   /* q'' */
} mechanics;

static void eval_mechanics(const ta_sim_input *in, const double *y, mechanics *m)
{
    const double up = y[IUP], vp = y[IVP], g = in->gravity_mps2;
    in->surface.eval(&in->surface, y[IU], y[IV], &m->f);
    const ta_surface_frame *f = &m->f;

    double h[3];
    for (int i = 0; i < 3; i++) {
        h[i] = f->r_uu[i] * up * up + 2.0 * f->r_uv[i] * up * vp + f->r_vv[i] * vp * vp;
        m->vel[i] = f->r_u[i] * up + f->r_v[i] * vp;
    }
    m->speed = sqrt(dot3(m->vel, m->vel));
    m->n_per_m = dot3(f->n, h) + g * f->n[2];

    double b_u = -g * f->r_u[2] - dot3(f->r_u, h);
    double b_v = -g * f->r_v[2] - dot3(f->r_v, h);
    if (in->friction_coeff > 0.0 && m->speed > 0.0 && m->n_per_m > 0.0) {
        double k = in->friction_coeff * m->n_per_m / m->speed;
        b_u -= k * dot3(f->r_u, m->vel);
        b_v -= k * dot3(f->r_v, m->vel);
    }
    double g11 = dot3(f->r_u, f->r_u), g12 = dot3(f->r_u, f->r_v), g22 = dot3(f->r_v, f->r_v);
    double det = g11 * g22 - g12 * g12;
    m->udd = (g22 * b_u - g12 * b_v) / det;
    m->vdd = (g11 * b_v - g12 * b_u) / det;
}

/* The event functions at one state, oriented so that each is > 0 before its
 * event and <= 0 once it has happened. */
static void eval_events(const ta_sim_input *in, const double *y, double h[NEVENT])
{
    mechanics m;
    eval_mechanics(in, y, &m);
    h[EV_CONTACT] = m.n_per_m;
    h[EV_TOP] = in->surface.v_top_rad - y[IV];
    h[EV_FLOOR] = y[IV];
    h[EV_STOPPED] = in->friction_coeff > 0.0 ? m.speed - STOP_FRACTION * in->speed_mps : 1.0;
    h[EV_END] = in->surface.has_v_end ? in->surface.v_end - y[IV] : 1.0;
}

static int rhs(sunrealtype t, N_Vector yv, N_Vector ydot, void *user)
{
    (void)t;
    ta_sim *sim = user;
    const int ns = sim->cur->ns, cap = sim->cur->cap;
    const double *y = NV_DATA_S(yv);
    double *d = NV_DATA_S(ydot);
    int bad = 0;
    for (int i = 0; i < cap; i++) {
        const double *yi = y + (size_t)i * ns;
        double *di = d + (size_t)i * ns;
        if (i >= sim->n_tr || !sim->tr[i].running) {
            for (int j = 0; j < ns; j++)
                di[j] = 0.0; /* frozen */
            continue;
        }
        const ta_sim_input *in = sim->tr[i].in;
        mechanics m;
        eval_mechanics(in, yi, &m);
        di[IU] = yi[IUP];
        di[IV] = yi[IVP];
        di[IUP] = m.udd;
        di[IVP] = m.vdd;
        di[IPATH] = m.speed;
        sim->tr[i].n_rhs = m.n_per_m;
        sim->tr[i].speed_rhs = m.speed;
        if (ns > IFWORK)
            di[IFWORK] = in->friction_coeff * fmax(m.n_per_m, 0.0) * m.speed;
        bad |= !(isfinite(m.udd) && isfinite(m.vdd));
    }
    return bad ? 1 : 0; /* 1: recoverable, CVODE retries with a smaller step */
}

/* Error weights: CVODE's scalar tolerances for running trajectories, zero for
 * finished ones and the padding. */
static int weights(N_Vector yv, N_Vector ewt, void *user)
{
    const ta_sim *sim = user;
    const int ns = sim->cur->ns, cap = sim->cur->cap;
    const double rtol = sim->settings.rel_tol;
    const double *y = NV_DATA_S(yv);
    double *w = NV_DATA_S(ewt);
    for (int i = 0; i < cap; i++) {
        int on = i < sim->n_tr && sim->tr[i].running;
        const double *atol = sim->tr[i].atol;
        for (int j = 0; j < ns; j++) {
            size_t k = (size_t)i * ns + (size_t)j;
            w[k] = on ? 1.0 / (rtol * fabs(y[k]) + atol[j]) : 0.0;
        }
    }
    return 0;
}

/* The largest weighted RMS norm over the trajectories (blocks of ns). */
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
        if (s > worst)
            worst = s;
    }
    return sqrt(worst / ns);
}

static sunrealtype wrms_blocks5(N_Vector x, N_Vector w) { return wrms_blocks(x, w, 5); }
static sunrealtype wrms_blocks6(N_Vector x, N_Vector w) { return wrms_blocks(x, w, 6); }

/* ------------------------------------------------------ create and destroy */

static void ensemble_free(ensemble *e)
{
    ta_cvode_free(&e->cvode, &e->nls);
    for (int k = 0; k <= QMAX; k++)
        if (e->dky[k])
            N_VDestroy(e->dky[k]);
    if (e->work)
        N_VDestroy(e->work);
    if (e->y)
        N_VDestroy(e->y);
    memset(e, 0, sizeof *e);
}

/* The ensemble for k trajectories of ns states, created on first use. */
static ensemble *ensemble_for(ta_sim *sim, int k, int ns)
{
    int c = 0;
    while ((1 << c) < k)
        c++;
    ensemble *e = &sim->ens[c][ns == NS_MAX];
    if (e->cvode)
        return e;
    e->cap = 1 << c;
    e->ns = ns;
    e->y = N_VNew_Serial((sunindextype)e->cap * ns, sim->sunctx);
    e->work = e->y ? N_VClone(e->y) : NULL;
    if (!e->y || !e->work) {
        ta_fail(sim->error, sizeof sim->error, TA_ERR_NOMEM, "out of memory for an ensemble of %d trajectories", e->cap);
        ensemble_free(e);
        return NULL;
    }
    N_VConst(0.0, e->y);
    /* compiled vector operations (ta_cvode_create) and the block norm;
     * CVODE's internal vectors are clones and inherit them */
    ta_cvode_fast_serial_ops(e->y);
    e->y->ops->nvwrmsnorm = ns == 5 ? wrms_blocks5 : wrms_blocks6;
    e->cvode = ta_cvode_create(sim->sunctx, rhs, e->y, sim, sim->settings.rel_tol, sim->settings.abs_tol,
                               sim->settings.max_steps, weights, &e->nls, sim->error, sizeof sim->error);
    if (!e->cvode) {
        ensemble_free(e);
        return NULL;
    }
    return e;
}

ta_sim *ta_sim_create(const ta_sim_settings *settings, char *msg, size_t msg_len)
{
    ta_sim *sim = calloc(1, sizeof *sim);
    if (!sim) {
        ta_fail(msg, msg_len, TA_ERR_NOMEM, "out of memory creating the simulator");
        return NULL;
    }
    if (settings)
        sim->settings = *settings;
    else
        ta_sim_settings_defaults(&sim->settings);
    int flag = SUNContext_Create(NULL, &sim->sunctx);
    if (flag != 0) {
        ta_fail(msg, msg_len, TA_ERR_NUMERIC, "could not set up the CVODE integrator: SUNContext_Create failed (%d)",
                flag);
        free(sim);
        return NULL;
    }
    /* the single-run ensemble now, so that a bad setting shows at once */
    if (!ensemble_for(sim, 1, 5)) {
        ta_fail(msg, msg_len, TA_ERR_NUMERIC, "%s", sim->error);
        ta_sim_free(sim);
        return NULL;
    }
    return sim;
}

void ta_sim_free(ta_sim *sim)
{
    if (!sim)
        return;
    for (int c = 0; c < NCLASS; c++)
        for (int j = 0; j < 2; j++)
            ensemble_free(&sim->ens[c][j]);
    if (sim->sunctx)
        SUNContext_Free(&sim->sunctx);
    free(sim);
}

const char *ta_sim_error(const ta_sim *sim) { return sim->error; }
long ta_sim_count(const ta_sim *sim) { return sim->runs; }
const ta_sim_settings *ta_sim_get_settings(const ta_sim *sim) { return &sim->settings; }

/* ------------------------------------------------------------- validation */

ta_status ta_sim_check_input(const ta_sim_input *in, char *msg, size_t msg_len)
{
    const ta_surface *s = &in->surface;
    if (!(isfinite(s->turn_radius_m) && s->turn_radius_m > 0.0)) {
        return ta_fail(msg, msg_len, TA_ERR_INPUT,
                       "turn radius must be a finite number > 0 m (got %g)", s->turn_radius_m);
    }
    if (!(isfinite(s->length_scale_m) && s->length_scale_m > 0.0 && s->length_scale_m < s->turn_radius_m)) {
        return ta_fail(msg, msg_len, TA_ERR_INPUT,
                       "the fillet's size (radius %g m) must be > 0 m and smaller than the turn radius %g m",
                       s->length_scale_m, s->turn_radius_m);
    }
    if (!(isfinite(s->slope_rad) && fabs(s->slope_rad) < 1.0)) {
        return ta_fail(msg, msg_len, TA_ERR_INPUT,
                       "slope must be a finite number within (-1, 1) rad (got %g)", s->slope_rad);
    }
    if (!(isfinite(in->speed_mps) && in->speed_mps > 0.0 && in->speed_mps <= 100.0)) {
        return ta_fail(msg, msg_len, TA_ERR_INPUT, "speed must be > 0 and <= 100 m/s (got %g)", in->speed_mps);
    }
    if (!(isfinite(in->entry_angle_rad) && in->entry_angle_rad > 0.0 && in->entry_angle_rad < M_PI / 2.0)) {
        return ta_fail(msg, msg_len, TA_ERR_INPUT, "entry angle must be within (0, 90) degrees (got %g deg)",
                       in->entry_angle_rad * 180.0 / M_PI);
    }
    if (!(isfinite(in->mass_kg) && in->mass_kg > 0.0)) {
        return ta_fail(msg, msg_len, TA_ERR_INPUT, "mass must be > 0 kg (got %g)", in->mass_kg);
    }
    if (!(isfinite(in->friction_coeff) && in->friction_coeff >= 0.0 && in->friction_coeff <= 1.0)) {
        return ta_fail(msg, msg_len, TA_ERR_INPUT,
                       "friction coefficient must be within [0, 1] (got %g)", in->friction_coeff);
    }
    if (!(isfinite(in->com_fraction) && in->com_fraction > 0.0 && in->com_fraction <= 1.0)) {
        return ta_fail(msg, msg_len, TA_ERR_INPUT,
                       "centre-of-mass fraction must be within (0, 1] (got %g)", in->com_fraction);
    }
    if (!(isfinite(in->gravity_mps2) && in->gravity_mps2 > 0.0)) {
        return ta_fail(msg, msg_len, TA_ERR_INPUT, "gravity must be > 0 m/s^2 (got %g)", in->gravity_mps2);
    }
    return TA_OK;
}

/* --------------------------------------------------------------- results */

static void fill_sample(const ta_sim_input *in, double t, const double *y, ta_sim_sample *s)
{
    mechanics m;
    eval_mechanics(in, y, &m);
    s->t_s = t;
    s->u_rad = y[IU];
    s->v_rad = y[IV];
    s->x_m = m.f.r[0];
    s->y_m = m.f.r[1];
    s->z_m = m.f.r[2];
    s->speed_mps = m.speed;
    s->vertical_speed_mps = m.vel[2];
    s->normal_force_N = in->mass_kg * m.n_per_m;
}

/* Angular momentum per unit mass about the turn axis, which passes through
 * (0, -R, *): L = x y' - (y + R) x'.  Equals -rho^2 u' on the torus. */
static double axial_momentum(const ta_sim_input *in, const mechanics *m)
{
    return m->f.r[0] * m->vel[1] - (m->f.r[1] + in->surface.turn_radius_m) * m->vel[0];
}

/* A trajectory's failure: its status, and the simulator's message if it is the
 * first failure of the batch (by index). */
static void traj_fail(ta_sim *sim, int i, int batch_index, ta_status st, const char *fmt, ...)
{
    traj *tr = &sim->tr[i];
    tr->running = 0;
    tr->status = st;
    memset(tr->out, 0, sizeof *tr->out);
    if (sim->error_at >= 0 && sim->error_at <= batch_index)
        return;
    sim->error_at = batch_index;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(sim->error, sizeof sim->error, fmt, ap);
    va_end(ap);
}

/* The result of trajectory i from its state y at release time t. */
static void finish(ta_sim *sim, int i, int batch_index, ta_event ev, double t, const double *y, long steps,
                   long rhs_evals)
{
    traj *tr = &sim->tr[i];
    const ta_sim_input *in = tr->in;
    const ta_surface *s = &in->surface;
    const double g = in->gravity_mps2;
    ta_sim_result *out = tr->out;
    tr->running = 0;

    mechanics m;
    eval_mechanics(in, y, &m);
    out->event = ev;
    out->contact_time_s = t;
    out->release_u_rad = y[IU];
    /* back on the floor means v = 0 by definition; the event sits within
     * roundoff of it and would print as -0.0000 */
    out->release_latitude_rad = ev == TA_EVENT_RETURNED_TO_FLOOR ? 0.0
                                : s->latitude                 ? s->latitude(s, y[IV])
                                                              : y[IV];
    out->release_speed_mps = m.speed;
    out->normal_force_release_N = in->mass_kg * m.n_per_m;
    out->contact_path_length_m = y[IPATH];
    double fwork = sim->cur->ns > IFWORK ? y[IFWORK] : 0.0;
    double energy = 0.5 * m.speed * m.speed + g * m.f.r[2] + fwork;
    out->energy_drift_rel = (energy - tr->energy0) / tr->energy0;
    double momentum = axial_momentum(in, &m);
    out->angular_momentum_drift_rel =
        tr->momentum0 != 0.0 ? fabs(momentum - tr->momentum0) / fabs(tr->momentum0) : 0.0;
    out->steps = steps;
    out->rhs_evals = rhs_evals;

    if (ev != TA_EVENT_RETURNED_TO_FLOOR) {
        /* Flight, measured against the local floor at the release longitude:
         * its normal n_f, the height along n_f, gravity's component g n_f.k. */
        ta_surface_frame floor;
        ta_surface_floor(s, y[IU], &floor);
        double rel[3] = {m.f.r[0] - floor.r[0], m.f.r[1] - floor.r[1], m.f.r[2] - floor.r[2]};
        double g_normal = g * floor.n[2];
        double vn = dot3(m.vel, floor.n);
        out->release_height_m = dot3(rel, floor.n);
        out->launch_vertical_speed_mps = vn;
        out->com_vertical_speed_mps = in->com_fraction * vn;
        double rise = fmax(out->com_vertical_speed_mps, 0.0);
        out->zenith_height_m = out->release_height_m + rise * rise / (2.0 * g_normal);
        out->time_to_zenith_s = rise / g_normal;
        double horizontal = sqrt(fmax(m.speed * m.speed - vn * vn, 0.0));
        out->distance_to_zenith_m = horizontal * out->time_to_zenith_s;
    }
    if (!isfinite(out->zenith_height_m) || !isfinite(out->contact_time_s) || !isfinite(out->energy_drift_rel))
        traj_fail(sim, i, batch_index, TA_ERR_NUMERIC, "the simulation produced a non-finite result");
}

/* ----------------------------------------------------- events on a step */

/* CVODE's interpolating polynomial of the last step, as Taylor coefficients at
 * its end t_n: y(t) = sum_k c_k (t - t_n)^k / k!. */
typedef struct {
    int ready, q;
    double tn;
} taylor;

static int taylor_prepare(ta_sim *sim, taylor *p, double tn)
{
    if (p->ready)
        return CV_SUCCESS;
    ensemble *e = sim->cur;
    int q = 0, flag = CVodeGetLastOrder(e->cvode, &q);
    if (flag != CV_SUCCESS)
        return flag;
    for (int k = 0; k <= q; k++) {
        if (!e->dky[k] && !(e->dky[k] = N_VClone(e->y)))
            return CV_MEM_FAIL;
        if ((flag = CVodeGetDky(e->cvode, tn, k, e->dky[k])) != CV_SUCCESS)
            return flag;
    }
    p->ready = 1;
    p->q = q;
    p->tn = tn;
    return CV_SUCCESS;
}

/* Trajectory i's block of the polynomial at t, into y[ns]. */
static void taylor_eval(const ta_sim *sim, const taylor *p, int i, double t, double *y)
{
    const ensemble *e = sim->cur;
    const double dt = t - p->tn;
    for (int j = 0; j < e->ns; j++) {
        size_t k0 = (size_t)i * e->ns + (size_t)j;
        double acc = NV_DATA_S(e->dky[p->q])[k0];
        for (int k = p->q - 1; k >= 0; k--)
            acc = NV_DATA_S(e->dky[k])[k0] + acc * dt / (double)(k + 1);
        y[j] = acc;
    }
}

/* The time in [ta, tb] where event function ev of trajectory i reaches 0,
 * given ha > 0 >= hb: the Illinois variant of regula falsi; returns the end
 * of the final bracket on the event side, as CVODE does. */
static double locate(const ta_sim *sim, const taylor *p, int i, int ev, double ta, double ha, double tb, double hb,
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
        double y[NS_MAX], h[NEVENT];
        taylor_eval(sim, p, i, t, y);
        eval_events(sim->tr[i].in, y, h);
        if (h[ev] <= 0.0) {
            tb = t;
            hb = h[ev];
            if (side == -1)
                ha *= 0.5;
            side = -1;
        } else {
            ta = t;
            ha = h[ev];
            if (side == +1)
                hb *= 0.5;
            side = +1;
        }
    }
    return tb;
}

/* Does the parabola through (t0, n0), (t1, n1), (t2, n2) have its minimum
 * inside (t1, t2), below half the smaller of n1 and n2?  Then N/m may have
 * dipped to 0 between two positive step-end values. */
static int grazing_dip(double t0, double n0, double t1, double n1, double t2, double n2)
{
    double d01 = (n1 - n0) / (t1 - t0), d12 = (n2 - n1) / (t2 - t1);
    double a = (d12 - d01) / (t2 - t0); /* n = n1 + d01' (t - t1) + a (t - t0)(t - t1) ... */
    if (!(a > 0.0))
        return 0;
    /* derivative of the Newton form n0 + d01 (t - t0) + a (t - t0)(t - t1) */
    double tv = 0.5 * (t0 + t1) - d01 / (2.0 * a);
    if (!(tv > t1 && tv < t2))
        return 0;
    double nv = n0 + d01 * (tv - t0) + a * (tv - t0) * (tv - t1);
    return nv < 0.5 * fmin(n1, n2);
}

/* The minimum of N/m of trajectory i over [ta, tb] on the interpolating
 * polynomial, by golden section; returns 1 with its time and value. */
static int min_contact(const ta_sim *sim, const taylor *p, int i, double ta, double tb, double *t_min, double *n_min)
{
    const double gr = 0.6180339887498949;
    double a = ta, b = tb, y[NS_MAX], h[NEVENT];
    double c = b - gr * (b - a), d = a + gr * (b - a);
    taylor_eval(sim, p, i, c, y);
    eval_events(sim->tr[i].in, y, h);
    double fc = h[EV_CONTACT];
    taylor_eval(sim, p, i, d, y);
    eval_events(sim->tr[i].in, y, h);
    double fd = h[EV_CONTACT];
    for (int it = 0; it < 40 && b - a > 1e-6 * (tb - ta); it++) {
        if (fc <= 0.0) { /* already below: that is enough for a bracket */
            *t_min = c;
            *n_min = fc;
            return 1;
        }
        if (fc < fd) {
            b = d;
            d = c;
            fd = fc;
            c = b - gr * (b - a);
            taylor_eval(sim, p, i, c, y);
            eval_events(sim->tr[i].in, y, h);
            fc = h[EV_CONTACT];
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + gr * (b - a);
            taylor_eval(sim, p, i, d, y);
            eval_events(sim->tr[i].in, y, h);
            fd = h[EV_CONTACT];
        }
    }
    *t_min = fc < fd ? c : d;
    *n_min = fmin(fc, fd);
    return 1;
}

/* After a step from t_prev to tn: the events of running trajectory i. */
static int check_events(ta_sim *sim, taylor *p, int i, int batch_index, double t_prev, double tn, double h_step,
                        const double *y_tn, long steps, long rhs_evals, double *t_event)
{
    traj *tr = &sim->tr[i];
    /* The event functions at the step's end.  N/m and |vel| come from the last
     * right-hand side evaluation, at the corrector's last iterate, which
     * differs from y(t_n) by less than the convergence test allows (a small
     * fraction of the tolerances): it decides only whether an event may have
     * happened; where it has, the events are located on exact evaluations. */
    double h[NEVENT];
    h[EV_CONTACT] = tr->n_rhs;
    h[EV_TOP] = tr->in->surface.v_top_rad - y_tn[IV];
    h[EV_FLOOR] = y_tn[IV];
    h[EV_STOPPED] = tr->in->friction_coeff > 0.0 ? tr->speed_rhs - STOP_FRACTION * tr->in->speed_mps : 1.0;
    h[EV_END] = tr->in->surface.has_v_end ? tr->in->surface.v_end - y_tn[IV] : 1.0;
    int crossed[NEVENT] = {0}, any = 0;
    for (int ev = 0; ev < NEVENT; ev++) {
        int armed = ev != EV_FLOOR || tr->floor_armed;
        crossed[ev] = armed && tr->h[ev] > 0.0 && h[ev] <= 0.0;
        any |= crossed[ev];
    }
    /* A grazing loss of contact: N/m can dip below 0 and rise again within
     * one step, positive at both ends.  The parabola through N at the last
     * three step ends flags a dip inside this step; then N's minimum on the
     * interpolating polynomial is found (golden section) and, if it is <= 0,
     * it ends the bracket. */
    double t_right = tn, n_right = h[EV_CONTACT];
    if (!crossed[EV_CONTACT] && tr->have_back && tr->h[EV_CONTACT] > 0.0 && h[EV_CONTACT] > 0.0 &&
        grazing_dip(tr->t_back, tr->n_back, t_prev, tr->h[EV_CONTACT], tn, h[EV_CONTACT])) {
        int flag = taylor_prepare(sim, p, tn);
        if (flag == CV_SUCCESS && min_contact(sim, p, i, t_prev, tn, &t_right, &n_right) && n_right <= 0.0) {
            crossed[EV_CONTACT] = 1;
            any = 1;
        } else {
            t_right = tn;
            n_right = h[EV_CONTACT];
        }
    }
    tr->t_back = t_prev;
    tr->n_back = tr->h[EV_CONTACT];
    tr->have_back = 1;
    if (!any) {
        if (!tr->floor_armed && h[EV_FLOOR] <= 0.0) {
            /* v never rose above the floor: back on it at once */
            finish(sim, i, batch_index, TA_EVENT_RETURNED_TO_FLOOR, tn, y_tn, steps, rhs_evals);
            *t_event = tn;
            return 1;
        }
        memcpy(tr->h, h, sizeof h);
        tr->floor_armed |= h[EV_FLOOR] > 0.0;
        return 0;
    }
    int flag = taylor_prepare(sim, p, tn);
    if (flag != CV_SUCCESS) {
        char msg[200];
        ta_cvode_message(msg, sizeof msg, "interpolation failed", flag, tn);
        traj_fail(sim, i, batch_index, TA_ERR_NUMERIC, "%s", msg);
        return 1;
    }
    const double ttol = 100.0 * 2.220446049250313e-16 * (fabs(tn) + fabs(h_step));
    double t_ev[NEVENT], first = tn;
    double ya[NS_MAX], ha[NEVENT];
    taylor_eval(sim, p, i, t_prev, ya);
    eval_events(tr->in, ya, ha);
    for (int ev = 0; ev < NEVENT; ev++) {
        if (!crossed[ev])
            continue;
        double tb = ev == EV_CONTACT ? t_right : tn, hb = ev == EV_CONTACT ? n_right : h[ev];
        t_ev[ev] = ha[ev] > 0.0 ? locate(sim, p, i, ev, t_prev, ha[ev], tb, hb, ttol) : t_prev;
        if (t_ev[ev] < first)
            first = t_ev[ev];
    }
    int found[NEVENT] = {0};
    for (int ev = 0; ev < NEVENT; ev++)
        found[ev] = crossed[ev] && t_ev[ev] <= first + ttol;
    double y[NS_MAX];
    taylor_eval(sim, p, i, first, y);
    *t_event = first;
    if (found[EV_STOPPED] && !found[EV_TOP] && !found[EV_FLOOR] && !found[EV_END]) {
        traj_fail(sim, i, batch_index, TA_ERR_NUMERIC,
                  "the runner stopped on the fillet at t = %.6g s (friction %g): it neither left the fillet "
                  "nor returned to the floor, and the model covers sliding only",
                  first, tr->in->friction_coeff);
        return 1;
    }
    ta_event ev = found[EV_TOP]     ? TA_EVENT_TOP_OF_FILLET
                  : found[EV_END]   ? TA_EVENT_END_OF_SURFACE
                  : found[EV_FLOOR] ? TA_EVENT_RETURNED_TO_FLOOR
                                    : TA_EVENT_CONTACT_LOST;
    finish(sim, i, batch_index, ev, first, y, steps, rhs_evals);
    return 1;
}

/* ----------------------------------------------------------- integration */

typedef struct {
    double interval_s;
    ta_sim_sample_fn fn;
    void *ctx;
    long next;   /* index of the next sample time */
    int on;
} sampler;

/* Emit the samples at k dt in (.., t_end) (strictly before t_end) of the
 * single trajectory, from CVODE's dense output. */
static int emit_samples(ta_sim *sim, sampler *sm, double t_end)
{
    while (sm->on) {
        double ts = (double)sm->next * sm->interval_s;
        if (!(ts < t_end))
            break;
        int flag = CVodeGetDky(sim->cur->cvode, ts, 0, sim->cur->work);
        if (flag != CV_SUCCESS)
            return flag;
        ta_sim_sample smp;
        fill_sample(sim->tr[0].in, ts, NV_DATA_S(sim->cur->work), &smp);
        sm->on = sm->fn(&smp, sm->ctx) == 0;
        sm->next++;
    }
    return CV_SUCCESS;
}

/* Integrate the n trajectories in[0..n) (valid inputs) as one ensemble; their
 * indices in the caller's batch are idx[].  Returns the number still running
 * when CVODE failed (their indices in idx[] are compacted into retry[]), 0
 * when every trajectory finished or failed on its own. */
static int integrate(ta_sim *sim, const ta_sim_input *in, const int *idx, int n, ta_sim_result *out,
                     ta_status *status, sampler *sm, int *retry)
{
    int ns = 5;
    for (int i = 0; i < n; i++)
        if (in[idx[i]].friction_coeff > 0.0)
            ns = NS_MAX;
    ensemble *e = ensemble_for(sim, n, ns);
    if (!e) {
        for (int i = 0; i < n; i++)
            status[idx[i]] = TA_ERR_NOMEM;
        if (sim->error_at < 0 || sim->error_at > idx[0])
            sim->error_at = idx[0];
        return 0;
    }
    sim->cur = e;
    sim->n_tr = n;
    double *y = NV_DATA_S(e->y);
    N_VConst(0.0, e->y);
    double h0 = INFINITY;
    for (int i = 0; i < n; i++) {
        traj *tr = &sim->tr[i];
        const ta_sim_input *ini = &in[idx[i]];
        memset(tr, 0, sizeof *tr);
        tr->in = ini;
        tr->out = &out[idx[i]];
        tr->running = 1;
        memset(tr->out, 0, sizeof *tr->out);
        const ta_surface *s = &ini->surface;
        const double s0 = ini->speed_mps, gam = ini->entry_angle_rad, g = ini->gravity_mps2;
        double *yi = y + (size_t)i * ns;
        /* Initial conditions at O: speed s0 at angle gamma from r_u towards r_v. */
        ta_surface_frame f0;
        s->eval(s, 0.0, 0.0, &f0);
        yi[IUP] = s0 * cos(gam) / sqrt(dot3(f0.r_u, f0.r_u));
        yi[IVP] = s0 * sin(gam) / sqrt(dot3(f0.r_v, f0.r_v));
        mechanics m0;
        eval_mechanics(ini, yi, &m0);
        tr->out->normal_force_entry_N = ini->mass_kg * m0.n_per_m;
        tr->energy0 = 0.5 * m0.speed * m0.speed + g * m0.f.r[2];
        tr->momentum0 = axial_momentum(ini, &m0);
        eval_events(ini, yi, tr->h);
        tr->floor_armed = 0;
        /* Absolute tolerances: abs_tol for every state, except that a grazing
         * entry, whose latitude never rises beyond about r v'(0)^2 / (2 g)
         * rad, gets the latitude's and its rate's scaled down to that rise:
         * otherwise a latitude below abs_tol would go uncontrolled and with it
         * the time back on the floor. */
        double rise = s->length_scale_m * yi[IVP] * yi[IVP] / (2.0 * g);
        for (int j = 0; j < NS_MAX; j++)
            tr->atol[j] = sim->settings.abs_tol * (j == IV || j == IVP ? fmin(1.0, rise) : 1.0);
        /* A first step from the physics (the time to slide 1e-3 of the
         * section's length scale, the fillet radius for a quarter circle), not
         * CVODE's estimate, which depends on the first output time. */
        h0 = fmin(h0, 1e-3 * s->length_scale_m / s0);
        /* Contact needs N > 0 from the start: where the surface at O already
         * curves away faster than gravity holds the runner (a wall face
         * leaning over the track), the runner is released at O itself. */
        if (!(m0.n_per_m > 0.0))
            finish(sim, i, idx[i], TA_EVENT_CONTACT_LOST, 0.0, yi, 0, 0);
    }

    const double t_max = sim->settings.max_time_s;
    int flag = CVodeReInit(e->cvode, 0.0, e->y);
    if (flag == CV_SUCCESS)
        flag = CVodeSetInitStep(e->cvode, h0);
    if (flag == CV_SUCCESS)
        flag = CVodeSetStopTime(e->cvode, t_max);
    if (flag != CV_SUCCESS) {
        char msg[200];
        ta_cvode_message(msg, sizeof msg, "set-up failed", flag, 0.0);
        for (int i = 0; i < n; i++)
            traj_fail(sim, i, idx[i], TA_ERR_NUMERIC, "%s", msg);
        return 0;
    }

    if (sm && sm->on) {
        ta_sim_sample smp;
        fill_sample(sim->tr[0].in, 0.0, y, &smp);
        sm->on = sm->fn(&smp, sm->ctx) == 0;
        sm->next = 1;
    }

    int running = 0;
    for (int i = 0; i < n; i++)
        running += sim->tr[i].running;
    long steps = 0;
    double t = 0.0;
    while (running > 0) {
        double t_prev = t;
        flag = CVode(e->cvode, t_max, e->y, &t, CV_ONE_STEP);
        if (flag < 0) {
            if (n == 1) {
                char msg[200];
                ta_cvode_message(msg, sizeof msg, "integration failed", flag, t);
                traj_fail(sim, 0, idx[0], TA_ERR_NUMERIC, "%s", msg);
                return 0;
            }
            int k = 0;
            for (int i = 0; i < n; i++)
                if (sim->tr[i].running)
                    retry[k++] = idx[i];
            return k;
        }
        steps++;
        long nrhs = 0;
        if (CVodeGetNumRhsEvals(e->cvode, &nrhs) != CV_SUCCESS)
            nrhs = 0;
        double h_step = t - t_prev;
        taylor p = {0, 0, 0.0};
        double t_single_event = INFINITY;
        for (int i = 0; i < n; i++) {
            if (!sim->tr[i].running)
                continue;
            double t_ev = t;
            if (check_events(sim, &p, i, idx[i], t_prev, t, h_step, y + (size_t)i * ns, steps, nrhs, &t_ev)) {
                running--;
                t_single_event = t_ev;
                continue;
            }
            if (steps >= sim->settings.max_steps || t >= t_max) {
                const char *why = steps >= sim->settings.max_steps ? "step bound reached (CV_TOO_MUCH_WORK)"
                                                                    : "time bound reached";
                traj_fail(sim, i, idx[i], TA_ERR_NUMERIC,
                          "no contact event within %.3g s (%ld steps): the particle neither left the fillet nor "
                          "returned to the floor; %s",
                          t, steps, why);
                running--;
            }
        }
        if (sm && sm->on) {
            double t_end = n == 1 && !sim->tr[0].running ? t_single_event : t;
            if (!(t_end <= t))
                t_end = t;
            /* samples before the event, then the release instant */
            if (emit_samples(sim, sm, n == 1 && !sim->tr[0].running ? t_end : nextafter(t, INFINITY)) !=
                CV_SUCCESS)
                sm->on = 0;
            if (!sim->tr[0].running && sim->tr[0].status == TA_OK && sm->on) {
                ta_sim_sample smp;
                double yr[NS_MAX];
                if (p.ready) {
                    taylor_eval(sim, &p, 0, t_end, yr);
                } else {
                    memcpy(yr, y, sizeof(double) * (size_t)ns);
                }
                fill_sample(sim->tr[0].in, t_end, yr, &smp);
                sm->fn(&smp, sm->ctx);
            }
        }
    }
    return 0;
}

static ta_status batch(ta_sim *sim, const ta_sim_input *in, size_t k, ta_sim_result *out, ta_status *status,
                       sampler *sm)
{
    sim->error[0] = '\0';
    sim->error_at = -1;
    int idx[TA_SIM_BATCH_MAX], retry[TA_SIM_BATCH_MAX];
    size_t pos = 0;
    while (pos < k) {
        int n = 0;
        for (; pos < k && n < TA_SIM_BATCH_MAX; pos++) {
            status[pos] = TA_OK;
            char msg[256];
            if (ta_sim_check_input(&in[pos], msg, sizeof msg) != TA_OK) {
                memset(&out[pos], 0, sizeof out[pos]);
                status[pos] = TA_ERR_INPUT;
                if (sim->error_at < 0 || sim->error_at > (int)pos) {
                    sim->error_at = (int)pos;
                    snprintf(sim->error, sizeof sim->error, "%s", msg);
                }
                continue;
            }
            sim->runs++;
            idx[n++] = (int)pos;
        }
        if (n == 0)
            continue;
        int n_retry = integrate(sim, in, idx, n, out, status, sm, retry);
        for (int i = 0; i < n; i++)
            status[idx[i]] = sim->tr[i].status;
        /* CVODE failed on the ensemble: its running trajectories one by one */
        for (int r = 0; r < n_retry; r++) {
            int one = retry[r];
            integrate(sim, in, &one, 1, out, status, NULL, NULL);
            status[one] = sim->tr[0].status;
        }
    }
    for (size_t i = 0; i < k; i++)
        if (status[i] != TA_OK)
            return status[i];
    sim->error[0] = '\0';
    return TA_OK;
}

ta_status ta_sim_run_batch(ta_sim *sim, const ta_sim_input *in, size_t k, ta_sim_result *out, ta_status *status)
{
    if (status)
        return batch(sim, in, k, out, status, NULL);
    ta_status local[TA_SIM_BATCH_MAX];
    ta_status first = TA_OK;
    char error[sizeof sim->error] = "";
    for (size_t pos = 0; pos < k; pos += TA_SIM_BATCH_MAX) {
        size_t n = k - pos < TA_SIM_BATCH_MAX ? k - pos : TA_SIM_BATCH_MAX;
        ta_status st = batch(sim, in + pos, n, out + pos, local, NULL);
        if (st != TA_OK && first == TA_OK) {
            first = st;
            memcpy(error, sim->error, sizeof error);
        }
    }
    memcpy(sim->error, error, sizeof error);
    return first;
}

ta_status ta_sim_run(ta_sim *sim, const ta_sim_input *in, ta_sim_result *out,
                     double sample_interval_s, ta_sim_sample_fn on_sample, void *ctx)
{
    sampler sm = {sample_interval_s, on_sample, ctx, 1, sample_interval_s > 0.0 && on_sample != NULL};
    ta_status st;
    ta_status status = batch(sim, in, 1, out, &st, sm.on ? &sm : NULL);
    return status;
}
