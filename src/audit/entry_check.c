/*
 * entry_check.c - whether a survey places the entry point O to what h_z
 * needs (issue 25: h_z within 3 % of the exact curve's, or refused with a
 * reason; doc/physics.md section 8, "The toe of a flat fillet").
 *
 * The toe's fit gives O with a standard error (ta_profile_entry_stderr_m).
 * h_z moves with O, by about s0^2 cos^2(gamma) / (g R_O) per metre of it
 * (4.2 m/m at 8 deg and 39.81 m/s) on most fillets, much less on some flat
 * ones: the engine's own h_z at O moved by the error is taken, not the
 * closed form.  The survey is refused when moving O by one standard error
 * either way moves h_z by more than TA_ENTRY_HZ_REL of h_z at O: h_z's
 * standard error from the toe alone is then over what the audit holds h_z
 * to.  (The probable error, 0.6745 standard errors, left two of issue 25's
 * defect matrix 3.3 and 3.8 % low and 8 of the 90 noisy entry surveys 1-2 %
 * off the band's reference, against 1 and 2 here.)
 */
#include <math.h>
#include <stdio.h>

#include "ta_audit.h"
#include "ta_profile.h"

ta_status ta_entry_check(ta_sim *sim, const ta_sim_input *in, const ta_profile *p, double zenith_height_m,
                         char *msg, size_t msg_len)
{
    if (msg_len)
        msg[0] = '\0';
    const double d = fmin(ta_profile_entry_stderr_m(p), ta_profile_entry_band_m(p));
    if (!(d > 0.0))
        return TA_OK;
    double h[2];
    for (int k = 0; k < 2; k++) {
        ta_sim_input x = *in;
        ta_status st = ta_surface_with_param(&in->surface, TA_PARAM_ENTRY_POINT, k ? d : -d, &x.surface, msg,
                                             msg_len);
        if (st != TA_OK)
            return st;
        ta_sim_result r;
        st = ta_sim_run(sim, &x, &r, 0.0, NULL, NULL);
        if (st != TA_OK) {
            if (msg_len)
                snprintf(msg, msg_len, "O moved by %.3g m: %s", k ? d : -d, ta_sim_error(sim));
            return st;
        }
        h[k] = r.zenith_height_m;
    }
    const double spread = fmax(fabs(h[0] - zenith_height_m), fabs(h[1] - zenith_height_m));
    if (spread <= TA_ENTRY_HZ_REL * fmax(zenith_height_m, 0.0))
        return TA_OK;
    if (msg_len)
        snprintf(msg, msg_len,
                 "the survey does not place the toe to what h_z needs: O is at +-%.1f mm (one standard error of the "
                 "toe's fit; noise %.2g m), and O moved by %.1f mm either way gives h_z %.4g and %.4g m against %.4g m "
                 "at O (%.4g m/s, %.4g deg), more than %.0f %% of it; survey the toe more densely or more precisely",
                 1e3 * ta_profile_entry_stderr_m(p), ta_profile_noise_m(p), 1e3 * d,
                 h[0], h[1], zenith_height_m, in->speed_mps, in->entry_angle_rad * 57.29577951308232,
                 100.0 * TA_ENTRY_HZ_REL);
    return TA_ERR_INPUT;
}
