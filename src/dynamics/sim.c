/*
 * sim.c - the contact phase of a particle on a fillet, integrated by CVODE.
 *
 * State (6): y = (u, v, u', v', path length, friction work per unit mass).
 * Equations (physics.md section 3), for any ta_surface:
 *
 *     h     = r_uu u'^2 + 2 r_uv u'v' + r_vv v'^2
 *     N/m   = n . h + g n_z
 *     G q'' = -g (r_u . k, r_v . k) - (r_u . h, r_v . h) - mu (N/m) (r_u . vhat, r_v . vhat)
 *
 * Solver: CVODE with Adams-Moulton and the fixed-point nonlinear solver.  The
 * problem is small (6 states) and not stiff: the contact lasts ~0.04 s and the
 * fastest time scale is r / (s0 sin gamma) ~ 0.02 s, so an implicit BDF method
 * with Newton iterations and a Jacobian would only add cost.  Tolerances come
 * from ta_sim_settings; the defaults (rtol 1e-10, atol 1e-12) hold energy to
 * ~1e-10 relative over a contact.
 *
 * Events (CVODE root-finding, directions in brackets):
 *   g0 = N/m          (falling)  contact lost
 *   g1 = v - v_top    (rising)   top of fillet: the wall takes over, contact ends
 *   g2 = v            (falling)  back on the floor (CVODE reports no root at t0)
 *   g3 = |vel| - 1e-4 s0 (falling, with friction only)  the runner has stopped:
 *        Coulomb friction has no direction at rest and CVODE would chatter there
 *        until its step bound, so this is reported as an error at once
 *   g4 = v_end - v    (falling, surfaces that end only)  the end of a measured
 *        profile reached still in contact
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

#include "ta_sim.h"

enum { NSTATE = 6, NROOT = 5 };
#define STOP_FRACTION 1e-4 /* of s0: below this speed the runner has stopped (root g3) */
enum { IU, IV, IUP, IVP, IPATH, IFWORK };

struct ta_sim {
    SUNContext sunctx;
    void *cvode;
    N_Vector y;
    SUNNonlinearSolver nls;
    ta_sim_settings settings;
    const ta_sim_input *in; /* the input of the run in progress */
    long runs;
    char error[256];
};

/* ------------------------------------------------------------------ helpers */

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

const char *ta_event_name(ta_event e)
{
    switch (e) {
    case TA_EVENT_TOP_OF_FILLET: return "top_of_fillet";
    case TA_EVENT_CONTACT_LOST: return "contact_lost";
    case TA_EVENT_RETURNED_TO_FLOOR: return "returned_to_floor";
    case TA_EVENT_END_OF_SURFACE: return "end_of_profile";
    }
    return "unknown";
}

void ta_sim_input_defaults(ta_sim_input *in)
{
    memset(in, 0, sizeof *in);
    in->mass_kg = 110.0;
    in->friction_coeff = 0.0;
    in->com_fraction = 1.0;
    in->gravity_mps2 = TA_GRAVITY_MPS2;
}

void ta_sim_settings_defaults(ta_sim_settings *s)
{
    s->rel_tol = 1e-10;
    s->abs_tol = 1e-12;
    s->max_steps = 200000;
    s->max_time_s = 120.0; /* a fillet tens of metres high takes seconds to ride up and down */
}

/* ----------------------------------------------------------- the mechanics */

/* Kinematics and forces at one state: what the RHS, the roots and the result
 * all need.  Keeping it in one place means the normal force that stops the
 * integration is the same expression as the one reported. */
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

static int rhs(sunrealtype t, N_Vector yv, N_Vector ydot, void *user)
{
    (void)t;
    const ta_sim *sim = user;
    const double *y = N_VGetArrayPointer(yv);
    double *d = N_VGetArrayPointer(ydot);
    mechanics m;
    eval_mechanics(sim->in, y, &m);
    d[IU] = y[IUP];
    d[IV] = y[IVP];
    d[IUP] = m.udd;
    d[IVP] = m.vdd;
    d[IPATH] = m.speed;
    d[IFWORK] = sim->in->friction_coeff * fmax(m.n_per_m, 0.0) * m.speed;
    return isfinite(m.udd) && isfinite(m.vdd) ? 0 : 1; /* 1: recoverable, CVODE retries smaller */
}

static int roots(sunrealtype t, N_Vector yv, sunrealtype *gout, void *user)
{
    (void)t;
    const ta_sim *sim = user;
    const double *y = N_VGetArrayPointer(yv);
    mechanics m;
    eval_mechanics(sim->in, y, &m);
    gout[0] = m.n_per_m;
    gout[1] = y[IV] - sim->in->surface.v_top_rad;
    gout[2] = y[IV];
    gout[3] = sim->in->friction_coeff > 0.0 ? m.speed - STOP_FRACTION * sim->in->speed_mps : 1.0;
    gout[4] = sim->in->surface.has_v_end ? sim->in->surface.v_end - y[IV] : 1.0;
    return 0;
}

/* ------------------------------------------------------ create and destroy */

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

    const char *step = "SUNContext_Create";
    int flag = SUNContext_Create(NULL, &sim->sunctx);
    if (flag != 0)
        goto fail;
    step = "N_VNew_Serial";
    sim->y = N_VNew_Serial(NSTATE, sim->sunctx);
    if (!sim->y)
        goto fail;
    N_VConst(0.0, sim->y);
    step = "CVodeCreate";
    sim->cvode = CVodeCreate(CV_ADAMS, sim->sunctx);
    if (!sim->cvode)
        goto fail;
    step = "CVodeInit";
    if ((flag = CVodeInit(sim->cvode, rhs, 0.0, sim->y)) != CV_SUCCESS)
        goto fail;
    step = "CVodeSStolerances";
    if ((flag = CVodeSStolerances(sim->cvode, sim->settings.rel_tol, sim->settings.abs_tol)) != CV_SUCCESS)
        goto fail;
    step = "CVodeSetUserData";
    if ((flag = CVodeSetUserData(sim->cvode, sim)) != CV_SUCCESS)
        goto fail;
    step = "SUNNonlinSol_FixedPoint";
    sim->nls = SUNNonlinSol_FixedPoint(sim->y, 0, sim->sunctx);
    if (!sim->nls)
        goto fail;
    step = "CVodeSetNonlinearSolver";
    if ((flag = CVodeSetNonlinearSolver(sim->cvode, sim->nls)) != CV_SUCCESS)
        goto fail;
    step = "CVodeRootInit";
    if ((flag = CVodeRootInit(sim->cvode, NROOT, roots)) != CV_SUCCESS)
        goto fail;
    int dirs[NROOT] = {-1, +1, -1, -1, -1};
    step = "CVodeSetRootDirection";
    if ((flag = CVodeSetRootDirection(sim->cvode, dirs)) != CV_SUCCESS)
        goto fail;
    /* A sliding contact never grazes a root function without crossing it in a
     * way that matters; silence CVODE's warning about a zero at t0 (v = 0). */
    step = "CVodeSetNoInactiveRootWarn";
    if ((flag = CVodeSetNoInactiveRootWarn(sim->cvode)) != CV_SUCCESS)
        goto fail;
    step = "CVodeSetMaxNumSteps";
    if ((flag = CVodeSetMaxNumSteps(sim->cvode, sim->settings.max_steps)) != CV_SUCCESS)
        goto fail;
    /* CVODE prints its own error messages to stderr by default; the library must
     * not print, so errors are reported through return codes only. */
    step = "CVodeSetErrFile";
    if ((flag = CVodeSetErrFile(sim->cvode, NULL)) != CV_SUCCESS)
        goto fail;
    return sim;

fail:;
    char *name = flag ? CVodeGetReturnFlagName(flag) : NULL;   /* malloc'd by CVODE */
    ta_fail(msg, msg_len, TA_ERR_NUMERIC, "could not set up the CVODE integrator: %s failed (%s)", step,
            name ? name : "returned NULL");
    free(name);
    ta_sim_free(sim);
    return NULL;
}

void ta_sim_free(ta_sim *sim)
{
    if (!sim)
        return;
    if (sim->cvode)
        CVodeFree(&sim->cvode);
    if (sim->nls)
        SUNNonlinSolFree(sim->nls);
    if (sim->y)
        N_VDestroy(sim->y);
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

/* --------------------------------------------------------------- the run */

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

static ta_status fail_numeric(ta_sim *sim, const char *what, int flag, double t)
{
    char *name = CVodeGetReturnFlagName(flag);   /* malloc'd by CVODE: the caller frees it */
    ta_status st = ta_fail(sim->error, sizeof sim->error, TA_ERR_NUMERIC, "CVODE %s at t = %.6g s: %s", what, t,
                           name ? name : "unknown flag");
    free(name);
    return st;
}

ta_status ta_sim_run(ta_sim *sim, const ta_sim_input *in, ta_sim_result *out,
                     double sample_interval_s, ta_sim_sample_fn on_sample, void *ctx)
{
    sim->error[0] = '\0';
    memset(out, 0, sizeof *out);
    if (ta_sim_check_input(in, sim->error, sizeof sim->error) != TA_OK)
        return TA_ERR_INPUT;
    sim->runs++;
    sim->in = in;

    const ta_surface *s = &in->surface;
    const double s0 = in->speed_mps, gam = in->entry_angle_rad, g = in->gravity_mps2;
    double *y = N_VGetArrayPointer(sim->y);

    /* Initial conditions at O: speed s0 at angle gamma from r_u towards r_v. */
    ta_surface_frame f0;
    s->eval(s, 0.0, 0.0, &f0);
    y[IU] = 0.0;
    y[IV] = 0.0;
    y[IUP] = s0 * cos(gam) / sqrt(dot3(f0.r_u, f0.r_u));
    y[IVP] = s0 * sin(gam) / sqrt(dot3(f0.r_v, f0.r_v));
    y[IPATH] = y[IFWORK] = 0.0;

    mechanics m0;
    eval_mechanics(in, y, &m0);
    out->normal_force_entry_N = in->mass_kg * m0.n_per_m;
    const double energy0 = 0.5 * m0.speed * m0.speed + g * m0.f.r[2];
    const double momentum0 = axial_momentum(in, &m0);

    int flag = CVodeReInit(sim->cvode, 0.0, sim->y);
    if (flag != CV_SUCCESS)
        return fail_numeric(sim, "re-initialisation failed", flag, 0.0);
    /* A first step from the physics (the time to slide 1e-3 of the section's
     * length scale, the fillet radius for a quarter circle), not CVODE's
     * estimate, which depends on the first output time: with it, a run that
     * samples its history and one that does not take the same steps. */
    flag = CVodeSetInitStep(sim->cvode, 1e-3 * s->length_scale_m / s0);
    if (flag != CV_SUCCESS)
        return fail_numeric(sim, "initial step refused", flag, 0.0);

    int want_samples = sample_interval_s > 0.0 && on_sample != NULL;
    ta_sim_sample smp;
    if (want_samples) {
        fill_sample(in, 0.0, y, &smp);
        want_samples = on_sample(&smp, ctx) == 0;
    }

    /* Integrate to the first root.  Without sampling this is one CVode call to
     * the time bound; with sampling, CVODE interpolates (dense output) to each
     * sample time and the loop goes on until a root is returned. */
    double t = 0.0;
    long k = 0;
    for (;;) {
        double tout = sim->settings.max_time_s;
        if (want_samples) {
            double next = (double)(k + 1) * sample_interval_s;
            if (next < tout)
                tout = next;
        }
        flag = CVode(sim->cvode, tout, sim->y, &t, CV_NORMAL);
        if (flag == CV_ROOT_RETURN)
            break;
        if (flag < 0)
            return fail_numeric(sim, "integration failed", flag, t);
        long nsteps = 0;
        if ((flag = CVodeGetNumSteps(sim->cvode, &nsteps)) != CV_SUCCESS)
            return fail_numeric(sim, "step count unavailable", flag, t);
        if (t >= sim->settings.max_time_s || nsteps > sim->settings.max_steps) {
            return ta_fail(sim->error, sizeof sim->error, TA_ERR_NUMERIC,
                           "no contact event within %.3g s (%ld steps): the particle neither left the "
                           "fillet nor returned to the floor", t, nsteps);
        }
        k++;
        if (want_samples) {
            fill_sample(in, t, y, &smp);
            want_samples = on_sample(&smp, ctx) == 0;
        }
    }

    int found[NROOT] = {0, 0, 0, 0, 0};
    if ((flag = CVodeGetRootInfo(sim->cvode, found)) != CV_SUCCESS)
        return fail_numeric(sim, "root information unavailable", flag, t);
    if (found[3] && !found[1] && !found[2] && !found[4]) {
        return ta_fail(sim->error, sizeof sim->error, TA_ERR_NUMERIC,
                       "the runner stopped on the fillet at t = %.6g s (friction %g): it neither left the "
                       "fillet nor returned to the floor, and the model covers sliding only", t,
                       in->friction_coeff);
    }
    /* Several roots in one step: the geometric ones decide (at v = v_top the wall
     * takes over whatever N does; at v = 0 the floor does). */
    if (found[1])
        out->event = TA_EVENT_TOP_OF_FILLET;
    else if (found[4])
        out->event = TA_EVENT_END_OF_SURFACE;
    else if (found[2])
        out->event = TA_EVENT_RETURNED_TO_FLOOR;
    else
        out->event = TA_EVENT_CONTACT_LOST;

    if (want_samples) {
        fill_sample(in, t, y, &smp);
        on_sample(&smp, ctx);
    }

    mechanics m;
    eval_mechanics(in, y, &m);
    out->contact_time_s = t;
    out->release_u_rad = y[IU];
    /* back on the floor means v = 0 by definition; the root sits within
     * roundoff of it and would print as -0.0000 */
    out->release_latitude_rad = out->event == TA_EVENT_RETURNED_TO_FLOOR ? 0.0
                                : s->latitude                          ? s->latitude(s, y[IV])
                                                                       : y[IV];
    out->release_speed_mps = m.speed;
    out->normal_force_release_N = in->mass_kg * m.n_per_m;
    out->contact_path_length_m = y[IPATH];
    double energy = 0.5 * m.speed * m.speed + g * m.f.r[2] + y[IFWORK];
    out->energy_drift_rel = (energy - energy0) / energy0;
    double momentum = axial_momentum(in, &m);
    out->angular_momentum_drift_rel = momentum0 != 0.0 ? fabs(momentum - momentum0) / fabs(momentum0) : 0.0;
    if ((flag = CVodeGetNumSteps(sim->cvode, &out->steps)) != CV_SUCCESS ||
        (flag = CVodeGetNumRhsEvals(sim->cvode, &out->rhs_evals)) != CV_SUCCESS)
        return fail_numeric(sim, "statistics unavailable", flag, t);

    if (out->event != TA_EVENT_RETURNED_TO_FLOOR) {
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
    if (!isfinite(out->zenith_height_m) || !isfinite(out->contact_time_s) ||
        !isfinite(out->energy_drift_rel)) {
        return ta_fail(sim->error, sizeof sim->error, TA_ERR_NUMERIC,
                       "the simulation produced a non-finite result");
    }
    return TA_OK;
}
