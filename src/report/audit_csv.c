/*
 * audit_csv.c - the audit as a table for a spreadsheet: one row per judged
 * item (a fillet location of a track), a header row first.
 *
 * The columns mirror the JSON report's keys for tracks[].sections[] (a nested
 * object's key prefixed with its name: geometry_slope_rad, worst_case_margin_m)
 * and carry their units in the name; numbers are written as in the JSON
 * (%.10g), so that the two read the same, and a JSON null is an empty field.
 * Flags are one field, separated by spaces.  Text from the inputs (track
 * names, section ids) is quoted as RFC 4180 says: a field holding a comma, a
 * double quote or a line break is enclosed in double quotes, each double
 * quote doubled.  Lines end in LF, as the other CSV outputs' do.
 */
#include <math.h>
#include <string.h>

#include "finding_values.h"
#include "json.h"
#include "ta_report.h"

typedef struct {
    FILE *out;
    bool header; /* write the columns' names, not a row's values */
    int n;       /* fields written on this line */
} csv_line;

static void field_text(FILE *out, const char *s)
{
    if (!s || !s[0])
        return;
    if (!strpbrk(s, ",\"\r\n")) {
        fputs(s, out);
        return;
    }
    fputc('"', out);
    for (const char *p = s; *p; p++) {
        if (*p == '"')
            fputc('"', out);
        fputc(*p, out);
    }
    fputc('"', out);
}

/* One column: its name on the header line, else its value (NULL: empty). */
static void col(csv_line *c, const char *name, const char *value)
{
    if (c->n++)
        fputc(',', c->out);
    field_text(c->out, c->header ? name : value);
}

static void col_number(csv_line *c, const char *name, double x)
{
    char buf[TA_JSON_NUMBER_LEN];
    col(c, name, ta_json_number_text(buf, sizeof buf, x));
}

static void col_bool(csv_line *c, const char *name, bool b)
{
    col(c, name, b ? "true" : "false");
}

static void col_long(csv_line *c, const char *name, long x)
{
    char buf[24];
    snprintf(buf, sizeof buf, "%ld", x);
    col(c, name, buf);
}

/* The finding's flags, separated by spaces ("" for none). */
static void col_flags(csv_line *c, const char *name, unsigned flags)
{
    char buf[512] = "";
    for (unsigned bit = 1; bit < (1u << TA_FLAG_COUNT); bit <<= 1) {
        if (!(flags & bit))
            continue;
        size_t used = strlen(buf);
        snprintf(buf + used, sizeof buf - used, "%s%s", used ? " " : "", ta_flag_name((ta_flag)bit));
    }
    col(c, name, buf);
}

/* One line: the header (c->header) or finding f of track a.  The names and
 * the values are written by the same calls, so that they never part. */
static void line(csv_line *c, const ta_track_audit *a, const ta_finding *f)
{
    const ta_section *s = f->section;
    ta_finding_values v;
    ta_finding_values_get(f, &v);
    const ta_ride_envelope *e = &f->entry;
    const bool entry = f->has_computed_entry, reached = entry && e->reached;
    c->n = 0;
    col(c, "track", a->track->name);
    col(c, "track_file", a->track->file);
    col(c, "track_verdict", ta_track_audit_passes(a) ? "PASS" : "FAIL");
    col(c, "id", s->id);
    col(c, "turn", s->turn);
    col(c, "side", s->has_side ? ta_side_name(s->side) : NULL);
    col_number(c, "station_m", v.station_m);
    col_number(c, "station_from_m", v.station_from_m);
    col_number(c, "station_to_m", v.station_to_m);
    col_bool(c, "derived", s->derived);
    col_number(c, "curve", s->curve > 0 ? s->curve : NAN);
    col(c, "verdict", f->pass ? "PASS" : "FAIL");
    col_flags(c, "flags", f->flags);
    col_number(c, "speed_mps", f->speed_mps);
    col_number(c, "critical_angle_deg", v.critical_angle_deg);
    col_number(c, "critical_search_max_deg", f->critical_search_max_deg);
    col_number(c, "worst_angle_deg", f->worst_angle_deg);
    col(c, "worst_event", v.worst_event);
    col_number(c, "worst_zenith_height_m", f->worst_zenith_height_m);
    col_number(c, "worst_launch_vertical_speed_mps", f->worst.launch_vertical_speed_mps);
    col_long(c, "landings", f->worst.landings);
    col_number(c, "landing_energy_loss_j", f->worst.landing_energy_loss_J);
    col_number(c, "exit_wall_height_m", f->exit_wall_height_m);
    col_number(c, "required_wall_height_m", f->required_wall_height_m);
    col_number(c, "nominal_required_wall_height_m", f->nominal_required_wall_height_m);
    col_number(c, "containment_margin_m", f->containment_margin_m);
    col_number(c, "height_at_exit_wall_m", v.height_at_exit_wall_m);
    col_number(c, "lateral_impact_speed_mps", f->lateral_impact_speed_mps);
    col_number(c, "impact_fall_height_m", f->impact_fall_height_m);
    col_number(c, "geometry_turn_radius_m", s->turn_radius_m);
    col_number(c, "geometry_fillet_radius_m", s->fillet_radius_m);
    col_number(c, "geometry_slope_rad", s->slope_rad);
    col_bool(c, "geometry_in_bend", s->in_bend);
    col_bool(c, "worst_case_computed", v.worst_case_computed);
    col_number(c, "worst_case_margin_m", v.worst_case_margin_m);
    col_number(c, "worst_case_zenith_height_m", v.worst_case_zenith_height_m);
    col_number(c, "worst_case_critical_angle_deg", v.worst_case_critical_angle_deg);
    /* the computed entry (rules entry_angles: computed); empty without one */
    col(c, "computed_entry_reached", entry ? (e->reached ? "true" : "false") : NULL);
    col_number(c, "computed_entry_worst_angle_deg", reached ? e->worst_angle_deg : NAN);
    col_number(c, "computed_entry_speed_mps", reached ? e->speed_mps : NAN);
    col_number(c, "computed_entry_station_m", reached ? e->station_m : NAN);
    col_number(c, "computed_entry_margin_deg",
               reached && f->has_critical ? f->critical_angle_deg - f->worst_angle_deg : NAN);
    /* the search's convergence (deg; judged: of h_z + margin - h_w, m) and, under the sled, the errors box point
     * of the worst contact (empty under the point mass, as the JSON has none) */
    col_number(c, "computed_entry_converged_deg", v.entry_converged_deg);
    col_number(c, "computed_entry_converged_m", v.entry_converged_m);
    col_number(c, "computed_entry_late_steer_s", v.entry_late_steer_s);
    col_number(c, "computed_entry_heading_kick_deg", v.entry_heading_kick_deg);
    col_number(c, "computed_entry_kick_station_m", v.entry_kick_station_m);
    col_number(c, "computed_entry_aim_offset_m", v.entry_aim_offset_m);
    col_number(c, "computed_entry_grip", v.entry_grip);
    col_number(c, "reach_margin_mps", v.reach_margin_mps);
    col_number(c, "reach_margin_limit_mps", v.reach_margin_limit_mps);
    /* a measured profile (issue 25; empty without one): the frame's tilt, levelled or not, and the units' warning */
    col_number(c, "profile_frame_tilt_deg", v.profile_frame_tilt_deg);
    col(c, "profile_frame_levelled", v.has_profile ? (v.profile_frame_levelled ? "true" : "false") : NULL);
    col(c, "profile_unit_warning", v.profile_unit_warning);
    col_long(c, "simulations", f->simulations);
    fputc('\n', c->out);
}

ta_status ta_write_audit_csv(FILE *out, const ta_audit_run *run)
{
    /* the header is written by line() on an empty finding, whose values it
     * never writes: the columns are named in one place */
    static const ta_track empty_track;
    static const ta_section empty_section;
    const ta_track_audit none = {.track = &empty_track};
    const ta_finding nothing = {.section = &empty_section};
    csv_line c = {out, true, 0};
    line(&c, &none, &nothing);
    c.header = false;
    for (size_t i = 0; i < run->n_tracks; i++)
        for (size_t k = 0; k < run->tracks[i].n_findings; k++)
            line(&c, &run->tracks[i], &run->tracks[i].findings[k]);
    return TA_OK; /* it allocates nothing */
}
