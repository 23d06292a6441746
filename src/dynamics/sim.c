/*
 * sim.c - the contact phase of a particle on a fillet: its mechanics, the
 * right-hand side, the events that end the contact, the results and their
 * checks.  It is a model of the ensemble engine (ta_ensemble.h,
 * src/dynamics/ensemble.c), which integrates many trajectories per CVODE
 * instance and locates their events.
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
 * The events (event_values), each > 0 before it happens:
 *   N/m           contact lost; grazing: N can dip to 0 and back within a step
 *   v_top - v     top of fillet: the wall takes over, contact ends
 *   v             back on the floor; from zero: armed once v > 0 (it is 0 at O)
 *   |vel| - 1e-4 s0 (with friction only) the runner has stopped: Coulomb
 *                 friction has no direction at rest, so this is an error
 *   v_end - v     (surfaces that end only) the end of a measured profile
 *                 reached still in contact
 * Several at one instant: the geometric ones win (at v = v_top the wall takes
 * over whatever N does; at v = 0 the floor).  Another way for a surface to end
 * is one more function in event_values.
 *
 * A trajectory that fails (bad input, a work bound, CVODE) gets its status
 * and a zeroed result; the others of its batch finish.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "landing.h"
#include "level_floor.h"
#include "ta_ensemble.h"
#include "ta_sim.h"

enum { NS_MAX = 6, NEVENT = 5 };
enum { IU, IV, IUP, IVP, IPATH, IFWORK };
enum { EV_CONTACT, EV_TOP, EV_FLOOR, EV_STOPPED, EV_END };
#define EV_BIT(e) (1u << (e))
#define STOP_FRACTION 1e-4 /* of s0: below this speed the runner has stopped */
#define MAX_LANDINGS 10000 /* landings of one contact before it is called an error */
_Static_assert(TA_SIM_BATCH_MAX == TA_ENSEMBLE_MAX, "a batch's ensemble is the engine's");
_Static_assert(NS_MAX <= TA_ENSEMBLE_NS_MAX && NEVENT <= TA_ENSEMBLE_EVENTS_MAX, "the engine holds the particle");

/* Where a contact resumes after a landing (doc/physics.md section 8). */
typedef struct {
    int item;
    double y[NS_MAX];     /* the landing state: (u, v, u', v') of the landing, path and friction work so far */
    double t0_s;          /* time from O to the landing */
    long steps0, evals0;  /* work before it */
    double energy0, momentum0;
    double loss_per_kg;   /* the landings' losses so far, J/kg */
    int landings;
} resume;

/* The particle's part of one trajectory of the run in progress (the engine
 * keeps the rest). */
typedef struct {
    const ta_sim_input *in;
    ta_sim_result *out;
    int item;
    double energy0, momentum0;
    double n_rhs, speed_rhs; /* N/m and |vel| at the last right-hand side evaluation */
    /* the phases before this one (all 0 on the first): */
    double t0_s, loss_per_kg;
    long steps0, evals0;
    int landed;              /* finish found a landing: res is where the contact resumes */
    resume res;
} traj;

struct ta_sim {
    ta_sim_settings settings;
    ta_ensemble *engine;
    traj tr[TA_SIM_BATCH_MAX]; /* by the engine's slot */
    const ta_sim_input *in;    /* the batch in progress: its items */
    ta_sim_result *out;
    int ns;                    /* states of the ensemble in progress */
    ta_sim_sample_fn on_sample;
    void *sample_ctx;
    /* landings: the contacts to resume after this round, and those being resumed */
    resume pending[TA_SIM_BATCH_MAX], resuming[TA_SIM_BATCH_MAX];
    int n_pending, n_resuming;
    long runs;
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
    /* every field: one added later must not be left to the caller's stack
     * (no_recontact was, and re-contact was then on or off at random) */
    *s = (ta_sim_settings){ 0 };
    ta_sim_settings_for_accuracy(s, TA_SIM_ACCURACY_REL);
    s->max_steps = 200000;
    s->max_time_s = 120.0; /* a fillet tens of metres high takes seconds to ride up and down */
    s->level_floor_reduction = 1;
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

/* The event functions at state y, given N/m and |vel| there, oriented so that
 * each is > 0 before its event and <= 0 once it has happened. */
static void event_values(const ta_sim_input *in, const double *y, double n_per_m, double speed, double *h)
{
    h[EV_CONTACT] = n_per_m;
    h[EV_TOP] = in->surface.v_top_rad - y[IV];
    h[EV_FLOOR] = y[IV];
    h[EV_STOPPED] = in->friction_coeff > 0.0 ? speed - STOP_FRACTION * in->speed_mps : 1.0;
    h[EV_END] = in->surface.has_v_end ? in->surface.v_end - y[IV] : 1.0;
}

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

/* The result of the trajectory in slot i from its state y at release time t;
 * 0 if it is not finite. */
static int finish(ta_sim *sim, int i, ta_event ev, double t, const double *y, long steps, long rhs_evals)
{
    traj *tr = &sim->tr[i];
    const ta_sim_input *in = tr->in;
    const ta_surface *s = &in->surface;
    const double g = in->gravity_mps2;
    ta_sim_result *out = tr->out;

    mechanics m;
    eval_mechanics(in, y, &m);
    tr->landed = 0;
    out->event = ev;
    t += tr->t0_s;
    steps += tr->steps0;
    rhs_evals += tr->evals0;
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
    double fwork = sim->ns > IFWORK ? y[IFWORK] : 0.0;
    double energy = 0.5 * m.speed * m.speed + g * m.f.r[2] + fwork + tr->loss_per_kg;
    out->energy_drift_rel = (energy - tr->energy0) / tr->energy0;
    out->landings = tr->res.landings;
    out->landing_energy_loss_J = in->mass_kg * tr->loss_per_kg;
    double momentum = axial_momentum(in, &m);
    out->angular_momentum_drift_rel =
        tr->momentum0 != 0.0 ? fabs(momentum - tr->momentum0) / fabs(tr->momentum0) : 0.0;
    out->steps = steps;
    out->rhs_evals = rhs_evals;

    /* no flight (an earlier phase's, before a landing, is not this one's) */
    out->release_height_m = out->launch_vertical_speed_mps = out->com_vertical_speed_mps = 0.0;
    out->zenith_height_m = out->time_to_zenith_s = out->distance_to_zenith_m = 0.0;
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
    int ok = isfinite(out->zenith_height_m) && isfinite(out->contact_time_s) && isfinite(out->energy_drift_rel);
    ta_landing land;
    if (ok && ev == TA_EVENT_CONTACT_LOST && !sim->settings.no_recontact && ta_flight_landing(in, y, &land)) {
        /* the flight meets the surface before its zenith: the contact resumes there */
        resume *r = &tr->res;
        r->item = tr->item;
        memcpy(r->y, land.y, sizeof land.y);
        r->y[IPATH] = y[IPATH];
        r->y[IFWORK] = sim->ns > IFWORK ? y[IFWORK] : 0.0;
        r->t0_s = t + land.t_s;
        r->steps0 = steps;
        r->evals0 = rhs_evals + land.evals;
        r->energy0 = tr->energy0;
        r->momentum0 = tr->momentum0;
        r->loss_per_kg = tr->loss_per_kg + land.loss_per_kg;
        r->landings++;
        tr->landed = isfinite(r->y[IUP]) && isfinite(r->y[IVP]) ? 1 : -1;
    }
    return ok;
}

/* Take up the trajectory of r in slot: its landing state and what the
 * phases before it left (time, work, losses, the conserved quantities). */
static void resume_traj(ta_sim *sim, int slot, const resume *r, int ns, double *yi)
{
    traj *tr = &sim->tr[slot];
    memset(tr, 0, sizeof *tr);
    tr->in = &sim->in[r->item];
    tr->out = &sim->out[r->item];
    tr->item = r->item;
    tr->res = *r;
    tr->energy0 = r->energy0;
    tr->momentum0 = r->momentum0;
    tr->t0_s = r->t0_s;
    tr->steps0 = r->steps0;
    tr->evals0 = r->evals0;
    tr->loss_per_kg = r->loss_per_kg;
    for (int j = 0; j < ns; j++)
        yi[j] = r->y[j];
}

/* ------------------------------------------------- the engine's callbacks */

/* Start the trajectory of item in slot: its initial state at O (speed s0 at
 * angle gamma from r_u towards r_v), the normal force there and the
 * conserved quantities the result is checked against. */
static void start_traj(ta_sim *sim, int slot, int item, int ns, double *yi)
{
    traj *tr = &sim->tr[slot];
    const ta_sim_input *ini = &sim->in[item];
    memset(tr, 0, sizeof *tr);
    tr->in = ini;
    tr->out = &sim->out[item];
    tr->item = item;
    memset(tr->out, 0, sizeof *tr->out);
    const ta_surface *s = &ini->surface;
    const double s0 = ini->speed_mps, gam = ini->entry_angle_rad, g = ini->gravity_mps2;
    for (int j = 0; j < ns; j++)
        yi[j] = 0.0;
    ta_surface_frame f0;
    s->eval(s, 0.0, 0.0, &f0);
    yi[IUP] = s0 * cos(gam) / sqrt(dot3(f0.r_u, f0.r_u));
    yi[IVP] = s0 * sin(gam) / sqrt(dot3(f0.r_v, f0.r_v));
    mechanics m0;
    eval_mechanics(ini, yi, &m0);
    tr->out->normal_force_entry_N = ini->mass_kg * m0.n_per_m;
    tr->energy0 = 0.5 * m0.speed * m0.speed + g * m0.f.r[2];
    tr->momentum0 = axial_momentum(ini, &m0);
}

static double model_init(void *ctx, int slot, int item, int ns, double *yi, double *atol)
{
    ta_sim *sim = ctx;
    const resume *res = NULL;
    for (int j = 0; j < sim->n_resuming && !res; j++)
        if (sim->resuming[j].item == item)
            res = &sim->resuming[j];
    if (res)
        resume_traj(sim, slot, res, ns, yi);
    else
        start_traj(sim, slot, item, ns, yi);
    const ta_sim_input *ini = &sim->in[item];
    const ta_surface *s = &ini->surface;
    const double s0 = ini->speed_mps, g = ini->gravity_mps2;
    /* Absolute tolerances: abs_tol for every state, except that a grazing
     * entry, whose latitude never rises beyond about r v'(0)^2 / (2 g)
     * rad, gets the latitude's and its rate's scaled down to that rise:
     * otherwise a latitude below abs_tol would go uncontrolled and with it
     * the time back on the floor. */
    double rise = res ? 1.0 : s->length_scale_m * yi[IVP] * yi[IVP] / (2.0 * g);
    for (int j = 0; j < ns; j++)
        atol[j] = sim->settings.abs_tol * (j == IV || j == IVP ? fmin(1.0, rise) : 1.0);
    const double scale = s->shape ? s->shape->tol_scale : 0.0;
    if (scale > 0.0 && scale < 1.0 && sim->settings.accuracy_rel > 0.0) { /* tolerances set by hand stay */
        ta_ensemble_scale_rel_tol(sim->engine, slot, scale);
        for (int j = 0; j < ns; j++)
            atol[j] *= scale;
    }
    /* A first step from the physics (the time to slide 1e-3 of the
     * section's length scale, the fillet radius for a quarter circle), not
     * CVODE's estimate, which depends on the first output time. */
    return 1e-3 * s->length_scale_m / s0;
}

static int model_rhs(void *ctx, int slot, int ns, const double *yi, double *di)
{
    ta_sim *sim = ctx;
    traj *tr = &sim->tr[slot];
    const ta_sim_input *in = tr->in;
    mechanics m;
    eval_mechanics(in, yi, &m);
    di[IU] = yi[IUP];
    di[IV] = yi[IVP];
    di[IUP] = m.udd;
    di[IVP] = m.vdd;
    di[IPATH] = m.speed;
    tr->n_rhs = m.n_per_m;
    tr->speed_rhs = m.speed;
    if (ns > IFWORK)
        di[IFWORK] = in->friction_coeff * fmax(m.n_per_m, 0.0) * m.speed;
    return !(isfinite(m.udd) && isfinite(m.vdd));
}

/* At a step's end N/m and |vel| come from the last right-hand side
 * evaluation, at the corrector's last iterate, which differs from y(t_n) by
 * less than the convergence test allows (a small fraction of the tolerances):
 * they decide only whether an event may have happened; where it has, the
 * engine locates it on exact evaluations. */
static void model_events(void *ctx, int slot, const double *y, int exact, double *h)
{
    const traj *tr = &((const ta_sim *)ctx)->tr[slot];
    if (!exact) {
        event_values(tr->in, y, tr->n_rhs, tr->speed_rhs, h);
        return;
    }
    mechanics m;
    eval_mechanics(tr->in, y, &m);
    event_values(tr->in, y, m.n_per_m, m.speed, h);
}

static void model_event(void *ctx, int slot, unsigned found, double t, const double *y, long steps, long rhs_evals)
{
    ta_sim *sim = ctx;
    if ((found & EV_BIT(EV_STOPPED)) && !(found & (EV_BIT(EV_TOP) | EV_BIT(EV_FLOOR) | EV_BIT(EV_END)))) {
        ta_ensemble_fail(sim->engine, slot, TA_ERR_NUMERIC,
                         "the runner stopped on the fillet at t = %.6g s (friction %g): it neither left the fillet "
                         "nor returned to the floor, and the model covers sliding only",
                         t, sim->tr[slot].in->friction_coeff);
        return;
    }
    ta_event ev = found & EV_BIT(EV_TOP)     ? TA_EVENT_TOP_OF_FILLET
                  : found & EV_BIT(EV_END)   ? TA_EVENT_END_OF_SURFACE
                  : found & EV_BIT(EV_FLOOR) ? TA_EVENT_RETURNED_TO_FLOOR
                                             : TA_EVENT_CONTACT_LOST;
    if (!finish(sim, slot, ev, t, y, steps, rhs_evals)) {
        ta_ensemble_fail(sim->engine, slot, TA_ERR_NUMERIC, "the simulation produced a non-finite result");
        return;
    }
    const traj *tr = &sim->tr[slot];
    if (tr->landed < 0 || (tr->landed && tr->res.landings > MAX_LANDINGS)) {
        ta_ensemble_fail(sim->engine, slot, TA_ERR_NUMERIC,
                         tr->landed < 0 ? "a landing after a release gave a non-finite state"
                                        : "more than %d landings after releases on the fillet: the runner never "
                                          "slides clear of a stretch where the normal force falls to 0",
                         MAX_LANDINGS);
        return;
    }
    if (tr->landed) {
        int j = 0;
        while (j < sim->n_pending && sim->pending[j].item != tr->item)
            j++;
        if (j == sim->n_pending && j < TA_SIM_BATCH_MAX)
            sim->n_pending++;
        if (j < TA_SIM_BATCH_MAX)
            sim->pending[j] = tr->res;
    }
}

static int model_sample(void *ctx, double t, const double *y)
{
    ta_sim *sim = ctx;
    ta_sim_sample smp;
    fill_sample(sim->tr[0].in, t, y, &smp);
    return sim->on_sample(&smp, sim->sample_ctx);
}

static const ta_ensemble_model PARTICLE = {
    .n_events = NEVENT,
    .grazing = EV_BIT(EV_CONTACT),
    .from_zero = EV_BIT(EV_FLOOR),
    .no_event = "no contact event",
    .no_event_why = "the particle neither left the fillet nor returned to the floor",
    .init = model_init,
    .rhs = model_rhs,
    .events = model_events,
    .on_event = model_event,
    .sample = model_sample,
};

/* ------------------------------------------------------ create and destroy */

ta_status ta_sim_create(const ta_sim_settings *settings, ta_sim **out, char *msg, size_t msg_len)
{
    *out = NULL;
    ta_sim *sim = calloc(1, sizeof *sim);
    if (!sim)
        return ta_fail(msg, msg_len, TA_ERR_NOMEM, "out of memory creating the simulator");
    if (settings)
        sim->settings = *settings;
    else
        ta_sim_settings_defaults(&sim->settings);
    const ta_ensemble_settings es = {sim->settings.rel_tol, sim->settings.abs_tol, sim->settings.max_steps,
                                     sim->settings.max_time_s};
    /* the single-run ensemble now, so that a bad setting shows at once */
    ta_status st = ta_ensemble_create(&PARTICLE, sim, &es, 5, &sim->engine, msg, msg_len);
    if (st != TA_OK) {
        free(sim);
        return st;
    }
    *out = sim;
    return TA_OK;
}

void ta_sim_free(ta_sim *sim)
{
    if (!sim)
        return;
    ta_ensemble_free(sim->engine);
    free(sim);
}

const char *ta_sim_error(const ta_sim *sim) { return sim->error; }
long ta_sim_count(const ta_sim *sim) { return sim->runs; }
const ta_sim_settings *ta_sim_get_settings(const ta_sim *sim) { return &sim->settings; }

/* ----------------------------------------------------------------- runs */

/* One contact by the level-floor reduction (level_floor.c): its release
 * state, finished as an integrated one would be (the same result code). */
static ta_status reduce(ta_sim *sim, int item)
{
    double y0[NS_MAX];
    sim->ns = 5;
    start_traj(sim, 0, item, sim->ns, y0);
    ta_level_floor_release rel;
    char msg[256];
    ta_status st = ta_level_floor_contact(&sim->in[item], y0[IUP], y0[IVP], sim->settings.max_time_s, &rel, msg,
                                          sizeof msg);
    /* each landing resumes the contact from its state, by the same reduction */
    while (st == TA_OK) {
        if (!finish(sim, 0, rel.event, rel.t_s, rel.y, 0, rel.evals)) {
            st = TA_ERR_NUMERIC;
            snprintf(msg, sizeof msg, "the simulation produced a non-finite result");
            break;
        }
        sim->out[item].reduced = true;
        traj *tr = &sim->tr[0];
        if (!tr->landed)
            break;
        if (tr->landed < 0 || tr->res.landings > MAX_LANDINGS) {
            st = TA_ERR_NUMERIC;
            snprintf(msg, sizeof msg, "%s",
                     tr->landed < 0 ? "a landing after a release gave a non-finite state"
                                    : "too many landings after releases on the fillet: the runner never slides "
                                      "clear of a stretch where the normal force falls to 0");
            break;
        }
        resume r = tr->res;
        resume_traj(sim, 0, &r, sim->ns, y0);
        st = ta_level_floor_resume(&sim->in[item], y0, sim->settings.max_time_s, &rel, msg, sizeof msg);
    }
    if (st != TA_OK) {
        memset(&sim->out[item], 0, sizeof sim->out[item]);
        ta_ensemble_note(sim->engine, item, "%s", msg);
    }
    return st;
}

static ta_status batch(ta_sim *sim, const ta_sim_input *in, size_t k, ta_sim_result *out, ta_status *status,
                       double sample_interval_s)
{
    ta_ensemble_clear_error(sim->engine);
    sim->in = in;
    sim->out = out;
    int idx[TA_SIM_BATCH_MAX];
    ta_status st[TA_SIM_BATCH_MAX];
    size_t pos = 0;
    while (pos < k) {
        int n = 0;
        for (; pos < k && n < TA_SIM_BATCH_MAX; pos++) {
            status[pos] = TA_OK;
            char msg[256];
            if (ta_sim_check_input(&in[pos], msg, sizeof msg) != TA_OK) {
                memset(&out[pos], 0, sizeof out[pos]);
                status[pos] = TA_ERR_INPUT;
                ta_ensemble_note(sim->engine, (int)pos, "%s", msg);
                continue;
            }
            sim->runs++;
            if (sim->settings.level_floor_reduction && sample_interval_s <= 0.0 && ta_level_floor_applies(&in[pos])) {
                status[pos] = reduce(sim, (int)pos);
                continue;
            }
            idx[n++] = (int)pos;
        }
        if (n == 0)
            continue;
        sim->ns = 5;
        for (int i = 0; i < n; i++)
            if (in[idx[i]].friction_coeff > 0.0)
                sim->ns = NS_MAX;
        sim->n_pending = 0;
        ta_ensemble_run(sim->engine, n, sim->ns, idx, st, sample_interval_s);
        /* the contacts whose flights landed resume, round after round, until
         * every flight clears the surface (or a trajectory fails) */
        while (sim->n_pending > 0) {
            int idx2[TA_SIM_BATCH_MAX];
            ta_status st2[TA_SIM_BATCH_MAX];
            sim->n_resuming = sim->n_pending;
            memcpy(sim->resuming, sim->pending, (size_t)sim->n_pending * sizeof sim->pending[0]);
            sim->n_pending = 0;
            for (int j = 0; j < sim->n_resuming; j++)
                idx2[j] = sim->resuming[j].item;
            ta_ensemble_run(sim->engine, sim->n_resuming, sim->ns, idx2, st2, 0.0);
            for (int j = 0; j < sim->n_resuming; j++)
                for (int i = 0; i < n; i++)
                    if (idx[i] == idx2[j])
                        st[i] = st2[j];
            sim->n_resuming = 0;
        }
        for (int i = 0; i < n; i++) {
            status[idx[i]] = st[i];
            if (st[i] != TA_OK)
                memset(&out[idx[i]], 0, sizeof out[idx[i]]);
        }
    }
    snprintf(sim->error, sizeof sim->error, "%s", ta_ensemble_error(sim->engine));
    for (size_t i = 0; i < k; i++)
        if (status[i] != TA_OK)
            return status[i];
    sim->error[0] = '\0';
    return TA_OK;
}

ta_status ta_sim_run_batch(ta_sim *sim, const ta_sim_input *in, size_t k, ta_sim_result *out, ta_status *status)
{
    if (status)
        return batch(sim, in, k, out, status, 0.0);
    ta_status local[TA_SIM_BATCH_MAX];
    ta_status first = TA_OK;
    char error[sizeof sim->error] = "";
    for (size_t pos = 0; pos < k; pos += TA_SIM_BATCH_MAX) {
        size_t n = k - pos < TA_SIM_BATCH_MAX ? k - pos : TA_SIM_BATCH_MAX;
        ta_status st = batch(sim, in + pos, n, out + pos, local, 0.0);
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
    int sampling = sample_interval_s > 0.0 && on_sample != NULL;
    sim->on_sample = on_sample;
    sim->sample_ctx = ctx;
    ta_status st;
    ta_status first = batch(sim, in, 1, out, &st, sampling ? sample_interval_s : 0.0);
    /* The samples come from the integrator; where the reduction holds, the
     * result is still the reduction's, so that a sampled run (a figure)
     * gives the numbers of the unsampled one (the audit). */
    if (first == TA_OK && sampling && sim->settings.level_floor_reduction && ta_level_floor_applies(in))
        first = batch(sim, in, 1, out, &st, 0.0);
    return first;
}
