/*
 * sensitivity.c - elasticities by central differences.  See ta_sensitivity.h.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ta_search.h"
#include "ta_sensitivity.h"

#define REL_STEP 1e-3
#define SLOPE_STEP 1e-3 /* rad, absolute */

const char *ta_sens_param_name(ta_sens_param p)
{
    static const char *names[TA_SENS_COUNT] = {"speed", "angle", "turn_radius", "fillet_radius", "slope"};
    return p < TA_SENS_COUNT ? names[p] : "unknown";
}

/* The input with parameter p moved by delta. */
static ta_sim_input moved(const ta_sim_input *base, ta_sens_param p, double delta)
{
    ta_sim_input in = *base;
    ta_surface *s = &in.surface;
    double R = s->turn_radius_m, r = s->fillet_radius_m, beta = s->slope_rad;
    switch (p) {
    case TA_SENS_SPEED: in.speed_mps += delta; break;
    case TA_SENS_ANGLE: in.entry_angle_rad += delta; break;
    case TA_SENS_TURN_RADIUS: R += delta; break;
    case TA_SENS_FILLET_RADIUS: r += delta; break;
    case TA_SENS_SLOPE: beta += delta; break;
    case TA_SENS_COUNT: break;
    }
    ta_surface_for_slope(s, R, r, beta);
    return in;
}

static double nominal_of(const ta_sim_input *in, ta_sens_param p)
{
    switch (p) {
    case TA_SENS_SPEED: return in->speed_mps;
    case TA_SENS_ANGLE: return in->entry_angle_rad;
    case TA_SENS_TURN_RADIUS: return in->surface.turn_radius_m;
    case TA_SENS_FILLET_RADIUS: return in->surface.fillet_radius_m;
    case TA_SENS_SLOPE: return in->surface.slope_rad;
    case TA_SENS_COUNT: break;
    }
    return 0.0;
}

/* The simulations of a sensitivity analysis are independent: they are
 * planned first and run as one batch. */
enum { MAX_PLAN = 64 };
typedef struct {
    ta_sim_input in[MAX_PLAN];
    ta_sim_result out[MAX_PLAN];
    int n;
} plan;

static int plan_add(plan *pl, const ta_sim_input *in)
{
    pl->in[pl->n] = *in;
    return pl->n++;
}

/* A gradient: dh_z/dp at the input's angle by central differences at steps h
 * and h/2 (the runs at +h, -h, +h/2, -h/2); stable when the two agree. */
typedef struct {
    int idx[4];
    double h;
} gradient_plan;

static void plan_gradient(plan *pl, const ta_sim_input *base, ta_sens_param p, gradient_plan *g)
{
    double p0 = nominal_of(base, p);
    double h = p == TA_SENS_SLOPE ? SLOPE_STEP : REL_STEP * fabs(p0);
    /* keep p0 +- h inside the model's domain: the angle below 90 deg, the
     * fillet radius below the turn radius and the turn radius above it */
    const ta_surface *s = &base->surface;
    if (p == TA_SENS_ANGLE)
        h = fmin(h, 0.5 * (M_PI / 2.0 - p0));
    if (p == TA_SENS_FILLET_RADIUS || p == TA_SENS_TURN_RADIUS)
        h = fmin(h, 0.25 * (s->turn_radius_m - s->fillet_radius_m));
    g->h = h;
    const double steps[4] = {h, -h, 0.5 * h, -0.5 * h};
    for (int k = 0; k < 4; k++) {
        ta_sim_input in = moved(base, p, steps[k]);
        g->idx[k] = plan_add(pl, &in);
    }
}

static void gradient_of(const plan *pl, const gradient_plan *g, double *d, bool *stable)
{
    const ta_sim_result *r = pl->out;
    double d1 = (r[g->idx[0]].zenith_height_m - r[g->idx[1]].zenith_height_m) / (2.0 * g->h);
    double h2 = 0.5 * g->h;
    double d2 = (r[g->idx[2]].zenith_height_m - r[g->idx[3]].zenith_height_m) / (2.0 * h2);
    *d = d2;
    *stable = fabs(d1 - d2) <= fmax(1e-2 * fabs(d2), 1e-9);
}

/* Elasticity from a derivative: dimensionless, or per rad for the slope. */
static void elasticity(ta_sens_param p, double p0, double f0, double d, bool stable, ta_sens_value *out)
{
    memset(out, 0, sizeof *out);
    if (f0 == 0.0 || (p != TA_SENS_SLOPE && p0 == 0.0))
        return;
    out->defined = true;
    out->value = p == TA_SENS_SLOPE ? d : d * p0 / f0;
    out->stable = stable;
}

ta_status ta_sensitivity_at(ta_sim *sim, const ta_sim_input *base, double wall_height_m,
                            const ta_critical *known_critical, ta_sensitivity *out, char *msg, size_t msg_len)
{
    memset(out, 0, sizeof *out);
    ta_status st = TA_OK;

    /* The critical angle gamma_c solves h_z(gamma_c, p) = h_w, so by the
     * implicit function theorem d gamma_c / dp = -(dh/dp) / (dh/dgamma) at
     * gamma_c: two gradients at the critical point instead of re-solving the
     * critical angle for every step.  Undefined where h_z is flat in gamma. */
    ta_critical cr;
    if (known_critical) {
        cr = *known_critical;
    } else {
        st = ta_critical_angle(sim, base, wall_height_m, TA_CRITICAL_MAX_DEG, &cr, msg, msg_len);
        out->simulations += cr.simulations;
        if (st != TA_OK)
            return st;
    }

    /* h_z at the nominal angle and its gradients there; at the critical point
     * the gradients in gamma and in the other parameters: one batch */
    plan local;
    plan *pl = &local;
    pl->n = 0;
    int nominal = plan_add(pl, base);
    gradient_plan gz[TA_SENS_COUNT], gc[TA_SENS_COUNT];
    for (int p = 0; p < TA_SENS_COUNT; p++)
        plan_gradient(pl, base, (ta_sens_param)p, &gz[p]);
    ta_sim_input at_crit = *base;
    if (cr.found) {
        at_crit.entry_angle_rad = cr.angle_deg * M_PI / 180.0;
        for (int p = 0; p < TA_SENS_COUNT; p++)
            plan_gradient(pl, &at_crit, (ta_sens_param)p, &gc[p]);
    }
    st = ta_sim_run_batch(sim, pl->in, (size_t)pl->n, pl->out, NULL);
    out->simulations += pl->n;
    if (st != TA_OK) {
        snprintf(msg, msg_len, "sensitivity: %s", ta_sim_error(sim));
        return st;
    }

    out->zenith_height_m = pl->out[nominal].zenith_height_m;
    for (int p = 0; p < TA_SENS_COUNT; p++) {
        double d;
        bool stable;
        gradient_of(pl, &gz[p], &d, &stable);
        elasticity((ta_sens_param)p, nominal_of(base, (ta_sens_param)p), out->zenith_height_m, d, stable,
                   &out->zenith[p]);
    }
    if (!cr.found)
        return TA_OK;
    out->has_critical = true;
    out->critical_angle_deg = cr.angle_deg;
    double dh_dgamma;
    bool stable_gamma;
    gradient_of(pl, &gc[TA_SENS_ANGLE], &dh_dgamma, &stable_gamma);
    if (dh_dgamma <= 0.0)
        return TA_OK;
    for (int p = 0; p < TA_SENS_COUNT; p++) {
        if (p == TA_SENS_ANGLE)
            continue;
        double dh_dp;
        bool stable;
        gradient_of(pl, &gc[p], &dh_dp, &stable);
        elasticity((ta_sens_param)p, nominal_of(base, (ta_sens_param)p), at_crit.entry_angle_rad,
                   -dh_dp / dh_dgamma, stable && stable_gamma, &out->critical[p]);
    }
    return TA_OK;
}
