/*
 * sensitivity.c - elasticities by central differences.  See ta_sensitivity.h.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ta_search.h"
#include "ta_sensitivity.h"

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

static ta_status zenith_of(sens_ctx *c, const ta_sim_input *in, double *h)
{
    ta_sim_result r;
    c->simulations++;
    ta_status st = ta_sim_run(c->sim, in, &r, 0.0, NULL, NULL);
    if (st != TA_OK) {
        return ta_fail(c->msg, c->msg_len, st, "sensitivity: %s", ta_sim_error(c->sim));
    }
    *h = r.zenith_height_m;
    return TA_OK;
}

/* Central difference of h_z in p with step h, at the input's angle. */
static ta_status derivative(sens_ctx *c, const ta_sim_input *base, int p, double h, double *d)
{
    double f[2];
    for (int k = 0; k < 2; k++) {
        ta_sim_input in;
        ta_status st = moved(c, base, p, k ? -h : h, &in);
        if (st == TA_OK)
            st = zenith_of(c, &in, &f[k]);
        if (st != TA_OK)
            return st;
    }
    *d = (f[0] - f[1]) / (2.0 * h);
    return TA_OK;
}

/* dh_z/dp at the input's angle, at steps h and h/2; stable when they agree. */
static ta_status gradient(sens_ctx *c, const ta_sim_input *base, int p, double *d, bool *stable)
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
    double d1 = 0.0, d2 = 0.0;
    ta_status st = derivative(c, base, p, h, &d1);
    if (st == TA_OK)
        st = derivative(c, base, p, 0.5 * h, &d2);
    *d = d2;
    *stable = st == TA_OK && fabs(d1 - d2) <= fmax(1e-2 * fabs(d2), 1e-9);
    return st;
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

    /* h_z at the nominal angle */
    ta_status st = zenith_of(&c, base, &out->zenith_height_m);
    const char *unit;
    for (int p = 0; st == TA_OK && p < out->count; p++) {
        double d;
        bool stable;
        st = gradient(&c, base, p, &d, &stable);
        if (st == TA_OK)
            elasticity(ta_sens_per_unit(out, p, &unit), nominal_of(base, p), out->zenith_height_m, d, stable,
                       1.0, &out->zenith[p]);
    }
    if (st != TA_OK)
        goto done;

    /* The critical angle gamma_c solves h_z(gamma_c, p) = h_w, so by the
     * implicit function theorem d gamma_c / dp = -(dh/dp) / (dh/dgamma) at
     * gamma_c: two gradients at the critical point instead of re-solving the
     * critical angle for every step.  Undefined where h_z is flat in gamma. */
    ta_critical cr;
    if (known_critical) {
        cr = *known_critical;
    } else {
        st = ta_critical_angle(sim, base, wall_height_m, TA_CRITICAL_MAX_DEG, &cr, msg, msg_len);
        c.simulations += cr.simulations;
    }
    if (st != TA_OK || !cr.found)
        goto done;
    out->has_critical = true;
    out->critical_angle_deg = cr.angle_deg;
    ta_sim_input at_crit = *base;
    at_crit.entry_angle_rad = cr.angle_deg * M_PI / 180.0;
    double dh_dgamma;
    bool stable_gamma;
    st = gradient(&c, &at_crit, TA_SENS_ANGLE, &dh_dgamma, &stable_gamma);
    if (st != TA_OK || dh_dgamma <= 0.0)
        goto done;
    for (int p = 0; st == TA_OK && p < out->count; p++) {
        if (p == TA_SENS_ANGLE)
            continue;
        double dh_dp;
        bool stable;
        st = gradient(&c, &at_crit, p, &dh_dp, &stable);
        if (st == TA_OK)
            elasticity(ta_sens_per_unit(out, p, &unit), nominal_of(base, p), at_crit.entry_angle_rad,
                       -dh_dp / dh_dgamma, stable && stable_gamma, 180.0 / M_PI, &out->critical[p]);
    }
done:
    out->simulations = c.simulations;
    return st;
}
