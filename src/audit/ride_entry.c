/*
 * ride_entry.c - the computed entry of the audit (rules entry_angles: computed;
 * doc/physics.md section 10): the nominal ride of a track, each section's
 * entry envelope, the inputs they need, and the track-level flags of what the
 * rides saw (BANK_OVERTOPPED, AIRBORNE).
 *
 * The ride itself (the surface, the motion, the envelope's search) is
 * src/ride/ (ta_ride.h); this file only decides what the audit asks of it.
 * The nominal ride is the one every envelope starts from (the speed model's
 * fastest end from the start at lateral 0): ridden once per track without
 * samples for the envelopes (ta_ride_nominal_create), and once with them here
 * for the report's figures and the nominal ride's own flags (samples change
 * the integrator's steps, so the two are kept apart: the envelopes' starts
 * stay what a ride from the start gives).
 */
#include <stdlib.h>
#include <string.h>

#include "ta_audit.h"

void ta_audit_ride_model(const ta_track *t, const ta_rules *r, ta_ride_model_setup *out)
{
    memset(out, 0, sizeof *out);
    out->model = r ? r->ride.model : TA_RIDE_POINT_MASS;
    ta_ride_sled sd;
    ta_ride_sled_defaults(&sd);
    out->driver = r ? r->ride.driver : sd.driver;
    out->grip = t->grip;
    out->slip_speed_mps = t->grip_slip_speed_mps;
}

ta_status ta_audit_nominal_ride(const ta_track *t, const ta_rules *r, ta_ride_result *out, char *msg,
                                size_t msg_len)
{
    memset(out, 0, sizeof *out);
    if (!t->has_centreline || !t->has_surface)
        return ta_fail(msg, msg_len, TA_ERR_INPUT, "the track has no surface to ride");
    ta_ride_start st;
    memset(&st, 0, sizeof st);
    st.station_m = t->centreline.grade[0].station_m;
    st.lateral_m = 0.0;
    st.speed_mps = t->centreline.start_speed_mps;
    st.lateral_speed_mps = 0.0;
    ta_speed_params_fastest(&t->speed_model, TA_GRAVITY_MPS2, &st.params);
    st.sample_interval_m = TA_RIDE_AUDIT_SAMPLE_M;
    st.stop_station_m = 0.0; /* to the finish */
    st.stop_at_contact = false;
    /* the rules' model: the sled's nominal has no driver error and the grip's lowest end (as the envelopes') */
    ta_ride_model_setup m;
    ta_audit_ride_model(t, r, &m);
    st.model = m.model;
    ta_ride_sled_defaults(&st.sled);
    st.sled.driver = m.driver;
    st.sled.grip = m.grip.lo;
    st.sled.slip_speed_mps = m.slip_speed_mps;
    return ta_ride_run(&t->centreline, &t->surface, &st, out, msg, msg_len);
}

ta_status ta_audit_entry_envelope(const ta_track *t, const ta_ride_nominal *nominal, const ta_section *s,
                                  const ta_rules *r, const ta_contact_judge *judge, ta_ride_envelope *out, char *msg,
                                  size_t msg_len)
{
    memset(out, 0, sizeof *out);
    if (!t->has_centreline || !t->has_surface || !s->has_station || !s->has_side)
        return ta_fail(msg, msg_len, TA_ERR_INPUT, "section '%s': no surface, station or side to ride to", s->id);
    /* a location's stations; a declared point section's own station */
    double from = s->station_from_m, to = s->station_to_m;
    if (!(to >= from) || (from == 0.0 && to == 0.0))
        from = to = s->station_m;
    if (nominal)
        return ta_ride_envelope_judged(nominal, &r->ride, from, to, s->side, judge, out, msg, msg_len);
    return ta_ride_envelope_of(&t->centreline, &t->surface, &t->speed_model, TA_GRAVITY_MPS2, &r->ride, from, to,
                               s->side, out, msg, msg_len);
}

ta_status ta_audit_reach_margin(const ta_track *t, const ta_ride_nominal *nominal, const ta_section *s,
                                const ta_rules *r, double angle_deg, ta_ride_envelope *entry, char *msg, size_t msg_len)
{
    double from = s->station_from_m, to = s->station_to_m;
    if (!(to >= from) || (from == 0.0 && to == 0.0))
        from = to = s->station_m;
    (void)t;
    ta_ride_envelope m;
    ta_status st = ta_ride_reach_margin(nominal, &r->ride, from, to, s->side, angle_deg, &m, msg, msg_len);
    if (st != TA_OK)
        return st;
    entry->reach_found = m.reach_found;
    entry->reach_margin_mps = m.reach_margin_mps;
    entry->reach_limit_mps = m.reach_limit_mps;
    entry->rides += m.rides;
    return TA_OK;
}

ta_status ta_audit_check_ride(const ta_track *t, const ta_rules *r, ta_diag_list *diags)
{
    if (r->entry_angles != TA_ENTRY_COMPUTED)
        return TA_OK;
    if (!t->has_centreline || !t->has_surface) {
        /* the track as a whole: no position in it to point at */
        ta_diag_add(diags, t->file, 0, 0, t->has_centreline ? "/centreline/cross_sections" : "/centreline",
                    "missing: rules '%s' (%s) compute the entry angles by riding the track surface "
                    "(entry_angles: computed), which needs centreline.floor_width and centreline.cross_sections",
                    r->name, r->file);
        return TA_ERR_INPUT;
    }
    ta_status st = TA_OK;
    /* The rules bound the offset without knowing the track (at most 1 m); on
     * this track a start that far off the centreline must still be on the
     * floor, or the envelope starts sleds up on a wall and reports angles no
     * run arriving on the floor can have (46-62 deg with 10 m).  The floor
     * width is the same at every station, so this is the narrowest floor. */
    const double half_w = 0.5 * t->surface.floor_width_m;
    if (r->ride.lateral_offset_m > half_w) {
        ta_diag_add(diags, t->file, 0, 0, "/centreline/floor_width",
                    "track '%s': rules '%s' (%s) ride.lateral_offset_m %g m starts rides beyond the floor (floor_width "
                    "%g m: at most %g m off the centreline); lower ride.lateral_offset_m or widen the floor",
                    t->name, r->name, r->file, r->ride.lateral_offset_m, t->surface.floor_width_m, half_w);
        st = TA_ERR_INPUT;
    }
    for (size_t i = 0; i < t->n_sections; i++) {
        const ta_section *s = &t->sections[i];
        if (!s->has_station || s->has_side)
            continue;
        ta_diag_add(diags, t->file, s->line, s->col, "",
                    "section '%s' at station %g m is %s: rules '%s' (%s) ride to its fillet "
                    "(entry_angles: computed) and need its wall: give side: left | right", s->id, s->station_m,
                    ta_track_curve_of(t, s->station_m, s->station_m) == 0 ? "in a straight"
                                                                           : "in a curve but says in_bend: false",
                    r->name, r->file);
        st = TA_ERR_INPUT;
    }
    return st;
}

static int add_event(ta_track_audit *a, size_t *cap, ta_ride_event e)
{
    if (a->n_ride_events == *cap) {
        size_t n = *cap ? 2 * *cap : 8;
        ta_ride_event *p = realloc(a->ride_events, n * sizeof *p);
        if (!p)
            return -1;
        a->ride_events = p;
        *cap = n;
    }
    a->ride_events[a->n_ride_events++] = e;
    return 0;
}

ta_status ta_audit_ride_events(ta_track_audit *a, char *msg, size_t msg_len)
{
    if (!a->has_ride)
        return TA_OK;
    size_t cap = 0;
    const ta_ride_result *n = &a->ride;
    int bad = 0;
    if (n->end == TA_RIDE_END_OVERTOPPED)
        bad |= add_event(a, &cap, (ta_ride_event){TA_RIDE_END_OVERTOPPED, -1, n->end_station_m, n->end_side,
                                                  n->overtop_by_m});
    if (n->end == TA_RIDE_END_AIRBORNE)
        bad |= add_event(a, &cap, (ta_ride_event){TA_RIDE_END_AIRBORNE, -1, n->end_station_m, TA_SIDE_LEFT, 0.0});
    for (size_t i = 0; i < a->n_findings; i++) {
        const ta_finding *f = &a->findings[i];
        if (!f->has_computed_entry)
            continue;
        const ta_ride_envelope *e = &f->entry;
        if (e->overtopped)
            bad |= add_event(a, &cap, (ta_ride_event){TA_RIDE_END_OVERTOPPED, (long)i, e->overtop_station_m,
                                                      e->overtop_side, e->overtop_by_m});
        if (e->airborne)
            bad |= add_event(a, &cap, (ta_ride_event){TA_RIDE_END_AIRBORNE, (long)i, e->airborne_station_m,
                                                      TA_SIDE_LEFT, 0.0});
    }
    if (bad)
        return ta_fail(msg, msg_len, TA_ERR_NOMEM, "out of memory for the rides' events");
    for (size_t i = 0; i < a->n_ride_events; i++)
        a->flags |= a->ride_events[i].kind == TA_RIDE_END_OVERTOPPED ? TA_FLAG_BANK_OVERTOPPED : TA_FLAG_AIRBORNE;
    return TA_OK;
}
