/*
 * speed_checks.c - what the audit takes from the speed prediction (issue 11):
 * the predicted speed bases, the speed and load limits, and the check of the
 * design speed against the prediction (the Whistler flag).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ta_audit.h"

bool ta_track_audit_passes(const ta_track_audit *a)
{
    return a->n_fail == 0 && !(a->flags & TA_TRACK_FAILING_FLAGS);
}

ta_status ta_audit_prediction(const ta_track *t, ta_speed_prediction *out, ta_diag_list *diags)
{
    char msg[512];
    ta_status st = ta_speed_prediction_compute(t, NULL, TA_SPEED_DEFAULT_INTERVAL_M, NULL, out, msg, sizeof msg);
    if (st != TA_OK)
        ta_diag_add(diags, t->file, 0, 0, t->has_centreline ? "/centreline" : "",
                    "the speed prediction failed: %s", msg);
    return st;
}

void ta_audit_track_checks(const ta_track *t, const ta_rules *r, const ta_speed_prediction *p, ta_track_audit *out)
{
    out->flags = 0;
    /* the limit applies to the fastest known maximum: predicted or measured */
    double vmax = -1.0;
    if (p)
        vmax = p->result.max_speed_mps;
    if (t->has_measured_max)
        vmax = fmax(vmax, t->measured_max_mps);
    out->speed_limit_checked = r->has_max_speed && vmax > 0.0;
    out->speed_limit_basis_mps = vmax > 0.0 ? vmax : 0.0;
    if (out->speed_limit_checked && vmax > r->max_speed_mps)
        out->flags |= TA_FLAG_SPEED_LIMIT_EXCEEDED;
    out->g_load_checked = r->has_max_g_load && p;
    if (out->g_load_checked && fmax(p->result.max_g_load, out->worst_g_load) > r->max_g_load)
        out->flags |= TA_FLAG_G_LOAD_EXCEEDED;
    /* whatever the rules: the fastest end lifts off wherever any parameter
     * choice does (A = g cos theta - w theta' falls with w where theta' > 0,
     * and w is largest at the fastest end everywhere) */
    if (p && p->result.lift_off)
        out->flags |= TA_FLAG_LIFT_OFF;
    out->design_checked = r->has_design_tolerance && t->has_design_max && p;
    if (out->design_checked && t->design_max_mps < p->result.max_speed_mps * (1.0 - r->design_tolerance))
        out->flags |= TA_FLAG_DESIGN_SPEED_BELOW_PREDICTED;
}

ta_status ta_audit_worst_load(const ta_track *t, const ta_speed_prediction *p, ta_track_audit *out, ta_diag_list *diags)
{
    out->worst_g_load = p->result.max_g_load;
    out->worst_g_load_station_m = p->result.max_g_load_station_m;
    out->worst_g_load_slowest = false;
    ta_speed_params slow;
    ta_speed_params_slowest(&t->speed_model, p->params.gravity_mps2, &slow);
    if (memcmp(&slow, &p->params, sizeof slow) == 0)
        return TA_OK;   /* no ranges: one case */
    char msg[256];
    ta_status cst;
    ta_speed_solver *sv = ta_speed_solver_create_status(NULL, &cst, msg, sizeof msg);
    if (!sv) {
        ta_diag_add(diags, t->file, 0, 0, "/centreline", "%s", msg);
        return cst;
    }
    ta_speed_result r;
    ta_status st = ta_speed_predict(sv, &t->centreline, &slow, 0.0, NULL, NULL, NULL, 0, &r);
    if (st != TA_OK)
        ta_diag_add(diags, t->file, 0, 0, "/centreline", "the slowest-end speed prediction failed: %s",
                    ta_speed_error(sv));
    else if (r.max_g_load > out->worst_g_load) {
        out->worst_g_load = r.max_g_load;
        out->worst_g_load_station_m = r.max_g_load_station_m;
        out->worst_g_load_slowest = true;
    }
    ta_speed_solver_free(sv);
    return st;
}

ta_status ta_predicted_basis_speed(const ta_track *t, const ta_section *s, const ta_rules *r,
                                   const ta_speed_prediction *p, double *speed, ta_diag_list *diags)
{
    const char *basis = r->speed_basis == TA_SPEED_PREDICTED_MAX ? "predicted_max" : "predicted_local";
    if (!t->has_centreline || !p) {
        ta_diag_add(diags, t->file, 0, 0, "", "track '%s' has no centreline: rules '%s' (%s) take the speed "
                    "from the prediction along it (speed.basis: %s)", t->name, r->name, r->file, basis);
        return TA_ERR_INPUT;
    }
    if (r->speed_basis == TA_SPEED_PREDICTED_MAX) {
        *speed = p->result.max_speed_mps;
        return TA_OK;
    }
    size_t i = (size_t)(s - t->sections);
    if (!s->has_station) {
        ta_diag_add(diags, t->file, s->line, s->col, "", "section '%s' has no station: rules '%s' (%s) take the "
                    "speed from the prediction at each section's station (speed.basis: %s)", s->id, r->name,
                    r->file, basis);
        return TA_ERR_INPUT;
    }
    if (!p->sections[i].reached) {
        ta_diag_add(diags, t->file, s->line, s->col, "", "section '%s' at station %g m is never reached: the "
                    "predicted sled stops at %g m", s->id, s->station_m, p->result.stopped_at_m);
        return TA_ERR_INPUT;
    }
    *speed = p->sections[i].at.speed_mps;
    return TA_OK;
}

ta_status ta_audit_calibration(const ta_track *t, ta_track_audit *out, ta_diag_list *diags)
{
    out->calibration_error[0] = '\0';
    if (!t->has_centreline || t->n_timing < 2)
        return TA_OK;
    ta_calib_options o;
    ta_calib_options_defaults(t, &o);
    ta_status st = ta_calibrate(t, &o, &out->calibration, out->calibration_error, sizeof out->calibration_error);
    if (st == TA_ERR_NOMEM) {
        ta_diag_add(diags, t->file, 0, 0, "/timing", "out of memory calibrating");
        return st;
    }
    if (st != TA_OK)
        return TA_OK;   /* the reason is in calibration_error; the audit goes on */
    char msg[512];
    st = ta_speed_prediction_compute(t, &out->calibration.params, TA_SPEED_DEFAULT_INTERVAL_M, NULL, &out->calibrated,
                                  msg, sizeof msg);
    if (st != TA_OK) {
        ta_calibration_free(&out->calibration);
        snprintf(out->calibration_error, sizeof out->calibration_error,
                 "the prediction at the calibrated values failed: %.200s", msg);
        return st == TA_ERR_NOMEM ? st : TA_OK;
    }
    out->has_calibration = true;
    return TA_OK;
}
