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

typedef struct {
    ta_sim *sim;
    double wall;
    long simulations;
    char *msg;
    size_t msg_len;
} sens_ctx;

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

static ta_status zenith_of(sens_ctx *c, const ta_sim_input *in, double *h)
{
    ta_sim_result r;
    c->simulations++;
    ta_status st = ta_sim_run(c->sim, in, &r, 0.0, NULL, NULL);
    if (st != TA_OK) {
        snprintf(c->msg, c->msg_len, "sensitivity: %s", ta_sim_error(c->sim));
        return st;
    }
    *h = r.zenith_height_m;
    return TA_OK;
}

static ta_status critical_of(sens_ctx *c, const ta_sim_input *in, double *angle, bool *found)
{
    ta_critical cr;
    ta_status st = ta_critical_angle(c->sim, in, c->wall, TA_CRITICAL_MAX_DEG, &cr, c->msg, c->msg_len);
    c->simulations += cr.simulations;
    *found = cr.found;
    *angle = cr.angle_deg;
    return st;
}

/* Central difference of f (zenith or critical) in p with step h. */
static ta_status derivative(sens_ctx *c, const ta_sim_input *base, ta_sens_param p, double h, int critical,
                            double *d, bool *ok)
{
    double f[2];
    *ok = true;
    for (int k = 0; k < 2; k++) {
        ta_sim_input in = moved(base, p, k ? -h : h);
        ta_status st;
        if (critical) {
            bool found;
            st = critical_of(c, &in, &f[k], &found);
            if (!found)
                *ok = false;
        } else {
            st = zenith_of(c, &in, &f[k]);
        }
        if (st != TA_OK)
            return st;
    }
    *d = (f[0] - f[1]) / (2.0 * h);
    return TA_OK;
}

static ta_status one(sens_ctx *c, const ta_sim_input *base, ta_sens_param p, int critical, double f0,
                     ta_sens_value *out)
{
    memset(out, 0, sizeof *out);
    double p0 = nominal_of(base, p);
    bool slope = p == TA_SENS_SLOPE;
    if (f0 == 0.0 || (!slope && p0 == 0.0))
        return TA_OK;
    double h = slope ? SLOPE_STEP : REL_STEP * fabs(p0);
    double d1, d2;
    bool ok1, ok2;
    ta_status st = derivative(c, base, p, h, critical, &d1, &ok1);
    if (st == TA_OK)
        st = derivative(c, base, p, 0.5 * h, critical, &d2, &ok2);
    if (st != TA_OK || !ok1 || !ok2)
        return st;
    double scale = slope ? 1.0 : p0 / f0;
    /* angle: the critical angle is in degrees, the input angle in radians; the
     * elasticity is dimensionless either way */
    double e1 = d1 * scale, e2 = d2 * scale;
    out->defined = true;
    out->value = e2;
    out->stable = fabs(e1 - e2) <= fmax(1e-2 * fabs(e2), 1e-3);
    return TA_OK;
}

ta_status ta_sensitivity_at(ta_sim *sim, const ta_sim_input *base, double wall_height_m, ta_sensitivity *out,
                            char *msg, size_t msg_len)
{
    memset(out, 0, sizeof *out);
    sens_ctx c = {sim, wall_height_m, 0, msg, msg_len};
    ta_status st = zenith_of(&c, base, &out->zenith_height_m);
    if (st == TA_OK)
        st = critical_of(&c, base, &out->critical_angle_deg, &out->has_critical);
    for (int p = 0; st == TA_OK && p < TA_SENS_COUNT; p++) {
        st = one(&c, base, (ta_sens_param)p, 0, out->zenith_height_m, &out->zenith[p]);
        if (st == TA_OK && p != TA_SENS_ANGLE && out->has_critical)
            st = one(&c, base, (ta_sens_param)p, 1, out->critical_angle_deg, &out->critical[p]);
    }
    out->simulations = c.simulations;
    return st;
}
