/*
 * finding_values.c - the derived values of a finding (finding_values.h).
 */
#include <math.h>
#include <stdio.h>

#include "finding_values.h"

void ta_finding_values_get(const ta_finding *f, ta_finding_values *v)
{
    const ta_section *s = f->section;
    const bool interval = s->station_to_m > s->station_from_m;
    v->station_m = s->has_station ? s->station_m : NAN;
    v->station_from_m = s->has_station ? (interval ? s->station_from_m : s->station_m) : NAN;
    v->station_to_m = s->has_station ? (interval ? s->station_to_m : s->station_m) : NAN;
    v->worst_event = (f->flags & TA_FLAG_SQUARE_CORNER) ? "square_corner" : ta_event_name(f->worst.event);
    v->critical_angle_deg = f->has_critical ? f->critical_angle_deg : NAN;
    v->height_at_exit_wall_m = f->has_height_at_exit_wall ? f->height_at_exit_wall_m : NAN;
    const ta_worst_case *w = &f->worst_case;
    v->worst_case_computed = w->computed;
    v->worst_case_margin_m = w->computed ? w->margin_m : f->containment_margin_m;
    v->worst_case_zenith_height_m = w->computed ? w->zenith_height_m : f->worst_zenith_height_m;
    v->worst_case_critical_angle_deg = (w->computed ? w->has_critical : f->has_critical)
                                           ? (w->computed ? w->critical_angle_deg : f->critical_angle_deg)
                                           : NAN;
    const ta_ride_envelope *e = &f->entry;
    const bool margin = f->has_computed_entry && !e->reached && e->reach_limit_mps > 0.0;
    v->reach_margin_mps = margin && e->reach_found ? e->reach_margin_mps : NAN;
    v->reach_margin_limit_mps = margin ? e->reach_limit_mps : NAN;
    const bool entry = f->has_computed_entry, reached = entry && e->reached;
    v->entry_converged_deg = entry ? e->converged_deg : NAN;
    v->entry_converged_m = entry && e->judged ? e->converged_value : NAN;
    v->entry_sled = entry && e->model == TA_RIDE_SLED;
    const bool box = v->entry_sled && reached;
    v->entry_late_steer_s = box ? e->late_steer_s : NAN;
    v->entry_heading_kick_deg = box ? e->kick_deg : NAN;
    v->entry_kick_station_m = box && e->kick_deg != 0.0 ? e->kick_station_m : NAN;
    v->entry_aim_offset_m = box ? e->aim_offset_m : NAN;
    v->entry_grip = box ? e->grip : NAN;
    const ta_profile *p = s->profile;
    v->has_profile = p != NULL;
    v->profile_frame_tilt_deg = p ? ta_profile_frame_tilt_found_rad(p) * (180.0 / M_PI) : NAN;
    v->profile_frame_levelled = p && ta_profile_frame_tilt_rad(p) != 0.0;
    v->profile_unit_warning[0] = '\0';
    if (p)
        ta_profile_unit_warning(p, v->profile_unit_warning, sizeof v->profile_unit_warning);
}

void ta_finding_frame_tilt_text(const ta_finding_values *v, char *value, size_t vlen, char *remark, size_t rlen)
{
    if (!vlen || !rlen)
        return;
    value[0] = remark[0] = '\0';
    if (!v->has_profile)
        return;
    const double t = fabs(v->profile_frame_tilt_deg) < 5e-4 ? 0.0 : v->profile_frame_tilt_deg; /* no -0.000 */
    snprintf(value, vlen, "%+.3f deg", t);
    if (v->profile_frame_levelled)
        snprintf(remark, rlen, "levelled (the floor and the wall turned alike; the points turned back about the "
                 "origin)");
    else if (v->profile_frame_tilt_deg != 0.0)
        snprintf(remark, rlen, "not levelled (under 3 standard errors or %.2f deg)",
                 TA_PROFILE_MIN_TILT_RAD * (180.0 / M_PI));
    else
        snprintf(remark, rlen, "not levelled (the floor and the wall lines show none)");
}
