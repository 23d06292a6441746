/*
 * finding_values.c - the derived values of a finding (finding_values.h).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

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
    v->profile_entry_y_m = v->profile_entry_z_m = v->first_contact_N = v->first_contact_stderr_N = NAN;
    if (p) {
        ta_sim_input d;
        ta_sim_input_defaults(&d);
        const double y = ta_profile_entry_y(p), z = ta_profile_entry_z(p), gam = f->worst_angle_deg * M_PI / 180.0;
        v->profile_entry_y_m = fabs(y) < 5e-5 ? 0.0 : y;
        v->profile_entry_z_m = fabs(z) < 5e-5 ? 0.0 : z;
        v->first_contact_N = ta_profile_first_contact_N(p, f->speed_mps, gam, d.mass_kg, d.gravity_mps2);
        v->first_contact_stderr_N = ta_profile_first_contact_stderr_N(p, f->speed_mps, gam, d.mass_kg);
    }
    v->profile_frame_tilt_deg = p ? ta_profile_frame_tilt_found_rad(p) * (180.0 / M_PI) : NAN;
    v->profile_frame_levelled = p && ta_profile_frame_tilt_rad(p) != 0.0;
    v->profile_unit_warning[0] = '\0';
    if (p)
        ta_profile_unit_warning(p, v->profile_unit_warning, sizeof v->profile_unit_warning);
}

void ta_finding_facts_get(const ta_finding *f, ta_finding_facts *ff)
{
    const ta_section *s = f->section;
    const ta_ride_envelope *e = &f->entry;
    const bool entry = f->has_computed_entry, reached = entry && e->reached;
    const ta_finding_values *v = &ff->v;
    ta_finding_values_get(f, &ff->v);
    const ta_fact facts[FV_COUNT] = {
        TA_FACT_S("id", s->id), TA_FACT_S("turn", s->turn),
        TA_FACT_S("side", s->has_side ? ta_side_name(s->side) : NULL),
        TA_FACT_N("station_m", v->station_m), TA_FACT_N("station_from_m", v->station_from_m),
        TA_FACT_N("station_to_m", v->station_to_m), TA_FACT_B("derived", s->derived),
        TA_FACT_N("curve", s->curve > 0 ? s->curve : NAN), TA_FACT_S("verdict", f->pass ? "PASS" : "FAIL"),
        TA_FACT_S("flags", ta_flags_text(ff->flags, sizeof ff->flags, f->flags, ~0u, " ", "")),
        TA_FACT_N("speed_mps", f->speed_mps), TA_FACT_N("critical_angle_deg", v->critical_angle_deg),
        TA_FACT_N("critical_search_max_deg", f->critical_search_max_deg),
        TA_FACT_N("worst_angle_deg", f->worst_angle_deg), TA_FACT_S("worst_event", v->worst_event),
        TA_FACT_N("worst_zenith_height_m", f->worst_zenith_height_m),
        TA_FACT_N("worst_launch_vertical_speed_mps", f->worst.launch_vertical_speed_mps),
        TA_FACT_I("landings", f->worst.landings), /* re-contact at the worst angle */
        TA_FACT_N("landing_energy_loss_j", f->worst.landing_energy_loss_J),
        TA_FACT_N("exit_wall_height_m", f->exit_wall_height_m),
        TA_FACT_N("required_wall_height_m", f->required_wall_height_m),
        TA_FACT_N("nominal_required_wall_height_m", f->nominal_required_wall_height_m),
        TA_FACT_N("containment_margin_m", f->containment_margin_m),
        TA_FACT_N("height_at_exit_wall_m", v->height_at_exit_wall_m),
        TA_FACT_N("lateral_impact_speed_mps", f->lateral_impact_speed_mps),
        TA_FACT_N("impact_fall_height_m", f->impact_fall_height_m),
        /* FV_GEOMETRY */
        TA_FACT_N("turn_radius_m", s->turn_radius_m), TA_FACT_N("fillet_radius_m", s->fillet_radius_m),
        TA_FACT_N("slope_rad", s->slope_rad), TA_FACT_B("in_bend", s->in_bend),
        /* FV_WORST_CASE: over the tolerance box (without tolerances the nominal result, computed false) */
        TA_FACT_B("computed", v->worst_case_computed), TA_FACT_N("margin_m", v->worst_case_margin_m),
        TA_FACT_N("zenith_height_m", v->worst_case_zenith_height_m),
        TA_FACT_N("critical_angle_deg", v->worst_case_critical_angle_deg),
        /* FV_ENTRY: the computed entry (rules entry_angles: computed); none without one */
        TA_FACT_B_IF("reached", entry, e->reached), TA_FACT_N("worst_angle_deg", reached ? e->worst_angle_deg : NAN),
        TA_FACT_N("speed_mps", reached ? e->speed_mps : NAN), TA_FACT_N("station_m", reached ? e->station_m : NAN),
        TA_FACT_N("margin_deg", reached && f->has_critical ? f->critical_angle_deg - f->worst_angle_deg : NAN),
        /* the search's convergence (deg; judged: the rise of h_z + margin - h_w, the figure it maximises, m) */
        TA_FACT_N("converged_deg", v->entry_converged_deg), TA_FACT_N("converged_m", v->entry_converged_m),
        /* FV_ENTRY_SLED: the sled's errors box point of the worst contact (doc/physics.md section 11) */
        TA_FACT_N("late_steer_s", v->entry_late_steer_s), TA_FACT_N("heading_kick_deg", v->entry_heading_kick_deg),
        TA_FACT_N("kick_station_m", v->entry_kick_station_m), TA_FACT_N("aim_offset_m", v->entry_aim_offset_m),
        TA_FACT_N("grip", v->entry_grip),
        /* FV_REACH: the reach margin of a location no ride reaches */
        TA_FACT_N("reach_margin_mps", v->reach_margin_mps), TA_FACT_N("reach_margin_limit_mps", v->reach_margin_limit_mps),
        /* FV_PROFILE: a measured profile (issue 25; none without one) */
        TA_FACT_N("profile_frame_tilt_deg", v->profile_frame_tilt_deg),
        TA_FACT_B_IF("profile_frame_levelled", v->has_profile, v->profile_frame_levelled),
        TA_FACT_S("profile_unit_warning", v->profile_unit_warning),
        TA_FACT_I("simulations", f->simulations),
    };
    memcpy(ff->fact, facts, sizeof facts);
}

const char *ta_finding_critical_text(char *buf, size_t len, const ta_finding *f, const char *no_fillet,
                                     const char *no_critical)
{
    if (f->flags & TA_FLAG_SQUARE_CORNER)
        snprintf(buf, len, "%s", no_fillet ? no_fillet : "");
    else if (f->has_critical)
        snprintf(buf, len, "%.2f", f->critical_angle_deg);
    else if (no_critical)
        snprintf(buf, len, no_critical, f->critical_search_max_deg);
    else
        buf[0] = '\0';
    return buf;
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
