/*
 * entry_check.c - whether a survey gives h_z to what the audit holds it to
 * (issue 25: h_z within 3 % of the exact curve's, or refused with a reason;
 * doc/physics.md section 8, "The toe of a flat fillet" and "The curve where
 * contact is lost").
 *
 * Two sources of h_z's error from the survey's noise, each as a standard
 * error of h_z, combined in quadrature:
 *
 * The toe.  The toe's fit gives O with a standard error
 * (ta_profile_entry_stderr_m).  h_z moves with O, by about s0^2 cos^2(gamma)
 * / (g R_O) per metre of it (4.2 m/m at 8 deg and 39.81 m/s) on most
 * fillets, much less on some flat ones: the engine's own h_z at O moved by
 * the error either way is taken, not the closed form, and the larger change
 * is the toe's part.  (The probable error, 0.6745 standard errors, left two
 * of issue 25's defect matrix 3.3 and 3.8 % low and 8 of the 90 noisy entry
 * surveys 1-2 % off the band's reference, against 1 and 2 with one standard
 * error.)
 *
 * The curve.  h_z depends on the start and on the curve where the normal
 * force reaches 0 (on a level floor the energy and L = rho^2 u' fix the
 * runner's state at every point: section 4), 4-11 cm up a flat fillet, where
 * the fitted tangent and curvature carry the survey's noise through the
 * smoothing.  Its part is measured, not modelled: TA_ENTRY_REFITS synthetic
 * surveys are drawn from the fitted curve (its values at the survey's own
 * points, plus Gaussian scatter of the survey's estimated scatter in each
 * coordinate, written to the survey's rounding step; a fixed seed, so the
 * decision is reproducible), each is fitted by the same pipeline and run from
 * the point nearest the survey's start; the root mean square of their h_z
 * about the survey's h_z (spread and mean shift together) is h_z's error
 * from the curve that the survey's noise cannot pin (a parametric
 * bootstrap).  A refit the tool refuses is left out (a sharp toe the
 * smoothed curve rounds further); an exact survey (no noise, no rounding)
 * has none.
 *
 * The survey is refused when the two together exceed TA_ENTRY_HZ_REL of h_z
 * at O: h_z's standard error from the survey is then over what the audit
 * holds h_z to.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "ta_audit.h"
#include "ta_profile.h"
#include "../base/ta_random.h"

#define TA_ENTRY_REFITS 16 /* synthetic surveys for the curve's part: its RMS to about 18 % */

/* The curve's part (see the top): *rms of the refits' h_z about h_z, *used
 * the refits that ran. */
static ta_status curve_spread(ta_sim *sim, const ta_sim_input *in, const ta_profile *p, double zenith_height_m,
                              double *rms, int *used, int *simulations, char *msg, size_t msg_len)
{
    *rms = 0.0;
    *used = 0;
    const double scatter = ta_profile_scatter_m(p), step = ta_profile_rounding_m(p);
    const size_t n = ta_profile_n_points(p);
    if (!(ta_profile_noise_m(p) > 0.0) || n == 0)
        return TA_OK;
    double *y = malloc(2 * n * sizeof *y);
    if (!y)
        return ta_fail(msg, msg_len, TA_ERR_NOMEM, "out of memory for %zu synthetic survey points", n);
    double *z = y + n;
    /* the start: O, or where the caller moved it */
    const ta_section_curve *c = ta_profile_curve(p);
    double yz[6];
    c->eval(c->ctx, c->t_origin + in->surface.params[TA_PARAM_ENTRY_POINT], yz);
    unsigned long long seed = 0x5eed25ULL;
    double s2 = 0.0;
    for (int k = 0; k < TA_ENTRY_REFITS; k++) {
        for (size_t i = 0; i < n; i++) {
            ta_profile_smoothed_point(p, i, &y[i], &z[i]);
            y[i] += scatter * ta_unit_normal(&seed);
            z[i] += scatter * ta_unit_normal(&seed);
            if (step > 0.0) {
                y[i] = nearbyint(y[i] / step) * step;
                z[i] = nearbyint(z[i] / step) * step;
            }
        }
        ta_profile *q = NULL;
        char m2[256];
        if (ta_profile_create(y, z, n, &q, m2, sizeof m2) != TA_OK)
            continue;
        ta_sim_input x = *in;
        ta_surface s;
        ta_status st = ta_profile_surface(q, in->surface.params[TA_PARAM_TURN_RADIUS],
                                          in->surface.params[TA_PARAM_SLOPE], &s, m2, sizeof m2);
        if (st == TA_OK)
            st = ta_surface_with_param(&s, TA_PARAM_ENTRY_POINT, ta_profile_station_near(q, yz[0], yz[3]),
                                       &x.surface, m2, sizeof m2);
        ta_sim_result r;
        if (st == TA_OK) {
            st = ta_sim_run(sim, &x, &r, 0.0, NULL, NULL);
            ++*simulations;
        }
        ta_profile_free(q);
        if (st != TA_OK)
            continue;
        const double d = r.zenith_height_m - zenith_height_m;
        s2 += d * d;
        ++*used;
    }
    free(y);
    if (*used)
        *rms = sqrt(s2 / *used);
    return TA_OK;
}

ta_status ta_entry_check(ta_sim *sim, const ta_sim_input *in, const ta_profile *p, double zenith_height_m,
                         int *simulations, char *msg, size_t msg_len)
{
    int count = 0;
    if (!simulations)
        simulations = &count;
    *simulations = 0;
    if (msg_len)
        msg[0] = '\0';
    const double d = fmin(ta_profile_entry_stderr_m(p), ta_profile_entry_band_m(p));
    double h[2] = {zenith_height_m, zenith_height_m};
    for (int k = 0; k < 2 && d > 0.0; k++) {
        ta_sim_input x = *in;
        ta_status st = ta_surface_with_param(&in->surface, TA_PARAM_ENTRY_POINT, k ? d : -d, &x.surface, msg,
                                             msg_len);
        if (st != TA_OK)
            return st;
        ta_sim_result r;
        st = ta_sim_run(sim, &x, &r, 0.0, NULL, NULL);
        ++*simulations;
        if (st != TA_OK) {
            if (msg_len)
                snprintf(msg, msg_len, "O moved by %.3g m: %s", k ? d : -d, ta_sim_error(sim));
            return st;
        }
        h[k] = r.zenith_height_m;
    }
    const double limit = TA_ENTRY_HZ_REL * fmax(zenith_height_m, 0.0);
    const double spread = fmax(fabs(h[0] - zenith_height_m), fabs(h[1] - zenith_height_m));
    if (spread > limit) {
        if (msg_len)
            snprintf(msg, msg_len,
                     "the survey does not place the toe to what h_z needs: O is at +-%.1f mm (one standard error of "
                     "the toe's fit; noise %.2g m), and O moved by %.1f mm either way gives h_z %.4g and %.4g m "
                     "against %.4g m at O (%.4g m/s, %.4g deg), more than %.0f %% of it; survey the toe more densely "
                     "or more precisely",
                     1e3 * ta_profile_entry_stderr_m(p), ta_profile_noise_m(p), 1e3 * d, h[0], h[1], zenith_height_m,
                     in->speed_mps, in->entry_angle_rad * 57.29577951308232, 100.0 * TA_ENTRY_HZ_REL);
        return TA_ERR_INPUT;
    }
    double rms;
    int used;
    ta_status st = curve_spread(sim, in, p, zenith_height_m, &rms, &used, simulations, msg, msg_len);
    if (st != TA_OK)
        return st;
    if (hypot(spread, rms) <= limit)
        return TA_OK;
    char rel[64];
    if (zenith_height_m > 0.0)
        snprintf(rel, sizeof rel, "%.1f %% of h_z", 100.0 * hypot(spread, rms) / zenith_height_m);
    else
        snprintf(rel, sizeof rel, "%.2g m, h_z 0", hypot(spread, rms));
    if (msg_len)
        snprintf(msg, msg_len,
                 "the survey does not pin the curve to what h_z needs: h_z's standard error from the survey is %s, "
                 "more than %.0f %%: the toe's %.2g m (O moved by one standard error, %.1f mm) and the curve's "
                 "%.2g m (the RMS of h_z over %d refits of surveys drawn from the fitted curve with the survey's noise, "
                 "%.2g m), against %.4g m at O (%.4g m/s, %.4g deg); survey the fillet more densely or more precisely",
                 rel, 100.0 * TA_ENTRY_HZ_REL, spread, 1e3 * d, rms, used,
                 ta_profile_noise_m(p), zenith_height_m, in->speed_mps, in->entry_angle_rad * 57.29577951308232);
    return TA_ERR_INPUT;
}
