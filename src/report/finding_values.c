/*
 * finding_values.c - the derived values of a finding (finding_values.h).
 */
#include <math.h>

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
}
