/*
 * sensitivity.c - elasticities by central differences.  See ta_search.h.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ta_search.h"

#define REL_STEP TA_SENS_REL_STEP

typedef struct {
    ta_sim *sim;
    double wall;
    long simulations;
    char *msg;
    size_t msg_len;
} sens_ctx;

const char *ta_sens_name(const ta_sensitivity *s, int p)
{
    if (p == TA_SENS_SPEED)
        return "speed";
    if (p == TA_SENS_ANGLE)
        return "angle";
    if (s->shape && p >= TA_SENS_GEOM && p < s->count)
        return s->shape->params[p - TA_SENS_GEOM].name;
    return "unknown";
}

int ta_sens_per_unit(const ta_sensitivity *s, int p, const char **unit)
{
    if (!s->shape || p < TA_SENS_GEOM || p >= s->count || !s->shape->params[p - TA_SENS_GEOM].per_unit)
        return 0;
    *unit = s->shape->params[p - TA_SENS_GEOM].unit;
    return 1;
}

static const ta_shape_param *geom_param(const ta_sim_input *in, int p)
{
    return p >= TA_SENS_GEOM ? &in->surface.shape->params[p - TA_SENS_GEOM] : NULL;
}

/* The input with parameter p moved by delta. */
static ta_status moved(sens_ctx *c, const ta_sim_input *base, int p, double delta, ta_sim_input *in)
{
    *in = *base;
    if (p == TA_SENS_SPEED) {
        in->speed_mps += delta;
    } else if (p == TA_SENS_ANGLE) {
        in->entry_angle_rad += delta;
    } else {
        int i = p - TA_SENS_GEOM;
        char why[256];
        if (ta_surface_with_param(&base->surface, i, base->surface.params[i] + delta, &in->surface, why,
                                  sizeof why) != 0) {
            snprintf(c->msg, c->msg_len, "sensitivity: %s", why);
            return TA_ERR_NUMERIC;
        }
    }
    return TA_OK;
}

static double nominal_of(const ta_sim_input *in, int p)
{
    if (p == TA_SENS_SPEED)
        return in->speed_mps;
    if (p == TA_SENS_ANGLE)
        return in->entry_angle_rad;
    return in->surface.params[p - TA_SENS_GEOM];
}

/* The simulations of a sensitivity analysis are independent: they are
 * planned first and run as one batch (ta_sim_run_batch). */
enum { MAX_PLAN = 1 + 2 * TA_SENS_MAX * 4 };
typedef struct {
    ta_sim_input in[MAX_PLAN];
    ta_sim_result out[MAX_PLAN];
    int n;
} plan;

/* A gradient: dh_z/dp at the input's angle by central differences at steps h
 * and h/2 (the runs at +h, -h, +h/2, -h/2); stable when the two agree. */
typedef struct {
    int idx[4];
    double h;
} gradient_plan;

static ta_status plan_gradient(sens_ctx *c, plan *pl, const ta_sim_input *base, int p, gradient_plan *g)
{
    double p0 = nominal_of(base, p);
    const ta_shape_param *gp = geom_param(base, p);
    double h = gp && gp->abs_step > 0.0 ? gp->abs_step : REL_STEP * fabs(p0);
    /* keep p0 +- h inside the model's domain: the angle below 90 deg, the
     * geometric parameters where their shape says (for the quarter circle the
     * fillet radius below the turn radius and the turn radius above it) */
    const ta_surface *s = &base->surface;
    if (p == TA_SENS_ANGLE)
        h = fmin(h, 0.5 * (M_PI / 2.0 - p0));
    if (gp)
        h = fmin(h, s->shape->max_step(s->shape_data, s->params, p - TA_SENS_GEOM));
    g->h = h;
    const double steps[4] = {h, -h, 0.5 * h, -0.5 * h};
    for (int k = 0; k < 4; k++) {
        ta_status st = moved(c, base, p, steps[k], &pl->in[pl->n]);
        if (st != TA_OK)
            return st;
        g->idx[k] = pl->n++;
    }
    return TA_OK;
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

/* Elasticity from a derivative: dimensionless, or for a parameter given per
 * unit the derivative itself times f_unit (1 for h_z: m per unit; 180/pi for
 * the critical angle, which d is in rad of: deg per unit, as it is reported). */
static void elasticity(int per_unit, double p0, double f0, double d, bool stable, double f_unit,
                       ta_sens_value *out)
{
    memset(out, 0, sizeof *out);
    if (f0 == 0.0 || (!per_unit && p0 == 0.0))
        return;
    out->defined = true;
    out->value = per_unit ? d * f_unit : d * p0 / f0;
    out->stable = stable;
}

ta_status ta_sensitivity_at(ta_sim *sim, const ta_sim_input *base, double wall_height_m,
                            const ta_critical *known_critical, ta_sensitivity *out, char *msg, size_t msg_len)
{
    memset(out, 0, sizeof *out);
    sens_ctx c = {sim, wall_height_m, 0, msg, msg_len};
    out->shape = base->surface.shape;
    out->count = TA_SENS_GEOM + out->shape->n_params;

    /* The critical angle gamma_c solves h_z(gamma_c, p) = h_w, so by the
     * implicit function theorem d gamma_c / dp = -(dh/dp) / (dh/dgamma) at
     * gamma_c: two gradients at the critical point instead of re-solving the
     * critical angle for every step.  Undefined where h_z is flat in gamma. */
    ta_status st = TA_OK;
    ta_critical cr;
    if (known_critical) {
        cr = *known_critical;
    } else {
        st = ta_critical_angle(sim, base, wall_height_m, TA_CRITICAL_MAX_DEG, &cr, msg, msg_len);
        out->simulations += cr.simulations;
        if (st != TA_OK)
            return st;
    }

    /* h_z at the nominal angle and its gradients there, and at the critical
     * point the gradients in gamma and in the other parameters: one batch */
    plan *pl = malloc(sizeof *pl);
    if (!pl)
        return ta_fail(msg, msg_len, TA_ERR_NOMEM, "sensitivity: out of memory");
    pl->n = 0;
    int nominal = pl->n;
    pl->in[pl->n++] = *base;
    gradient_plan gz[TA_SENS_MAX], gc[TA_SENS_MAX];
    for (int p = 0; st == TA_OK && p < out->count; p++)
        st = plan_gradient(&c, pl, base, p, &gz[p]);
    ta_sim_input at_crit = *base;
    if (cr.found) {
        at_crit.entry_angle_rad = cr.angle_deg * M_PI / 180.0;
        for (int p = 0; st == TA_OK && p < out->count; p++)
            st = plan_gradient(&c, pl, &at_crit, p, &gc[p]);
    }
    if (st == TA_OK) {
        st = ta_sim_run_batch(sim, pl->in, (size_t)pl->n, pl->out, NULL);
        out->simulations += pl->n;
        if (st != TA_OK)
            ta_fail(msg, msg_len, st, "sensitivity: %s", ta_sim_error(sim));
    }
    if (st != TA_OK)
        goto done;

    const char *unit;
    out->zenith_height_m = pl->out[nominal].zenith_height_m;
    for (int p = 0; p < out->count; p++) {
        double d;
        bool stable;
        gradient_of(pl, &gz[p], &d, &stable);
        elasticity(ta_sens_per_unit(out, p, &unit), nominal_of(base, p), out->zenith_height_m, d, stable, 1.0,
                   &out->zenith[p]);
    }
    if (!cr.found)
        goto done;
    out->has_critical = true;
    out->critical_angle_deg = cr.angle_deg;
    double dh_dgamma;
    bool stable_gamma;
    gradient_of(pl, &gc[TA_SENS_ANGLE], &dh_dgamma, &stable_gamma);
    if (dh_dgamma <= 0.0)
        goto done;
    for (int p = 0; p < out->count; p++) {
        if (p == TA_SENS_ANGLE)
            continue;
        double dh_dp;
        bool stable;
        gradient_of(pl, &gc[p], &dh_dp, &stable);
        elasticity(ta_sens_per_unit(out, p, &unit), nominal_of(base, p), at_crit.entry_angle_rad,
                   -dh_dp / dh_dgamma, stable && stable_gamma, 180.0 / M_PI, &out->critical[p]);
    }
done:
    free(pl);
    return st;
}
