/*
 * audit_json.c - the machine-readable audit report: per section its verdict,
 * zenith and wall heights, critical angle and flags, plus the inputs and the
 * details behind them; SI units named in every key, a non-finite number as
 * null.  Deterministic: the same inputs give the same bytes.
 */
#include <math.h>

#include "finding_values.h"
#include "json.h"
#include "ride_report.h"
#include "speed_report.h"
#include "ta_report.h"

/* The angle, the section's parameter vector under its shape's names and
 * units ("turn_radius_m", ...), the speed and the wall. */
static void params_json(FILE *out, const ta_shape *shape, const ta_params *p)
{
    ta_json_key_number(out, "{", "angle_deg", p->angle_deg, "");
    for (int i = 0; shape && i < shape->n_params; i++) { /* the key is NAME_UNIT */
        fprintf(out, ", \"%s_%s\": ", shape->params[i].name, shape->params[i].unit);
        ta_json_number(out, p->geom[i]);
    }
    ta_json_key_number(out, ", ", "speed_mps", p->speed_mps, "");
    ta_json_key_number(out, ", ", "exit_wall_height_m", p->exit_wall_height_m, "}");
}

/* The worst case over the tolerance box.  Without tolerances it is the
 * nominal result ("computed": false). */
static void worst_case_json(FILE *out, const char *in, const ta_finding *f)
{
    const ta_worst_case *w = &f->worst_case;
    const ta_tolerances *t = &f->tol;
    fprintf(out, "%s\"tolerances\": {", in);
    ta_json_key_number(out, "", "turn_radius_m", t->turn_radius_m, ", ");
    ta_json_key_number(out, "", "fillet_radius_m", t->fillet_radius_m, ", ");
    ta_json_key_number(out, "", "slope_rad", t->slope_rad, ", ");
    ta_json_key_number(out, "", "exit_wall_height_m", t->exit_wall_height_m, ", ");
    ta_json_key_number(out, "", "speed_mps", t->speed_mps, "},\n");
    ta_finding_values v;
    ta_finding_values_get(f, &v);
    fprintf(out, "%s\"worst_case\": {\"computed\": %s, ", in, w->computed ? "true" : "false");
    ta_json_key_number(out, "", "margin_m", v.worst_case_margin_m, ", ");
    ta_json_key_number(out, "", "zenith_height_m", v.worst_case_zenith_height_m, ", ");
    ta_json_key_number(out, "", "critical_angle_deg", v.worst_case_critical_angle_deg, "");
    if (w->computed) {
        fputs(", \"parameters\": ", out);
        params_json(out, w->shape, &w->at);
        if (w->has_critical) {
            fputs(", \"critical_parameters\": ", out);
            params_json(out, w->shape, &w->critical_at);
        }
        fprintf(out, ", \"dimensions\": %d, \"simulations\": %ld", w->dimensions, w->simulations);
    }
    fputs("},\n", out);
}

static void write_finding(FILE *out, const ta_finding *f, int last)
{
    const ta_section *s = f->section;
    const char *in = "          ";
    fputs("        {\n", out);
    ta_json_key_string(out, in, "id", s->id, ",\n");
    ta_json_key_string(out, in, "turn", s->turn, ",\n");
    ta_json_key_string(out, in, "verdict", f->pass ? "PASS" : "FAIL", ",\n");
    if (s->has_side)
        ta_json_key_string(out, in, "side", ta_side_name(s->side), ",\n");
    else
        fprintf(out, "%s\"side\": null,\n", in);
    ta_finding_values v;
    ta_finding_values_get(f, &v);
    ta_json_key_number(out, in, "station_m", v.station_m, ",\n");
    ta_json_key_number(out, in, "station_from_m", v.station_from_m, ",\n");
    ta_json_key_number(out, in, "station_to_m", v.station_to_m, ",\n");
    fprintf(out, "%s\"derived\": %s,\n", in, s->derived ? "true" : "false");
    if (s->curve > 0)
        fprintf(out, "%s\"curve\": %d,\n", in, s->curve);
    else
        fprintf(out, "%s\"curve\": null,\n", in);
    ta_json_key_number(out, in, "speed_mps", f->speed_mps, ",\n");
    ta_json_key_number(out, in, "critical_angle_deg", v.critical_angle_deg, ",\n");
    ta_json_key_number(out, in, "critical_search_max_deg", f->critical_search_max_deg, ",\n");
    ta_json_key_number(out, in, "worst_zenith_height_m", f->worst_zenith_height_m, ",\n");
    ta_json_key_number(out, in, "worst_angle_deg", f->worst_angle_deg, ",\n");
    ta_json_key_string(out, in, "worst_event", v.worst_event, ",\n");
    ta_json_key_number(out, in, "worst_launch_vertical_speed_mps", f->worst.launch_vertical_speed_mps, ",\n");
    fprintf(out, "%s\"landings\": %d,\n", in, f->worst.landings); /* re-contact at the worst angle */
    ta_json_key_number(out, in, "landing_energy_loss_j", f->worst.landing_energy_loss_J, ",\n");
    ta_json_key_number(out, in, "exit_wall_height_m", f->exit_wall_height_m, ",\n");
    ta_json_key_number(out, in, "required_wall_height_m", f->required_wall_height_m, ",\n");
    ta_json_key_number(out, in, "nominal_required_wall_height_m", f->nominal_required_wall_height_m, ",\n");
    ta_json_key_number(out, in, "containment_margin_m", f->containment_margin_m, ",\n");
    ta_json_key_number(out, in, "height_at_exit_wall_m", v.height_at_exit_wall_m, ",\n");
    ta_json_key_number(out, in, "lateral_impact_speed_mps", f->lateral_impact_speed_mps, ",\n");
    ta_json_key_number(out, in, "impact_fall_height_m", f->impact_fall_height_m, ",\n");
    fprintf(out, "%s\"geometry\": {", in);
    ta_json_key_number(out, "", "turn_radius_m", s->turn_radius_m, ", ");
    ta_json_key_number(out, "", "fillet_radius_m", s->fillet_radius_m, ", ");
    ta_json_key_number(out, "", "slope_rad", s->slope_rad, ", ");
    fprintf(out, "\"in_bend\": %s},\n", s->in_bend ? "true" : "false");
    if (s->profile) { /* a measured cross-section: where from, and the fit (fit-profile's keys) */
        fprintf(out, "%s\"profile\": {\n%s  \"file\": ", in, in);
        if (s->profile_file) {
            ta_json_string(out, s->profile_file);
            fprintf(out, ",\n%s  \"sha256\": ", in);
            ta_json_string(out, s->profile_sha256);
        } else {
            fputs("null", out);
        }
        fputs(",\n", out);
        {
            ta_sim_input d;
            ta_sim_input_defaults(&d);
            fprintf(out, "%s  \"normal_force_first_contact_N\": ", in);
            ta_json_number(out, ta_profile_first_contact_N(s->profile, f->speed_mps, f->worst_angle_deg * M_PI / 180.0,
                                                           d.mass_kg, d.gravity_mps2));
            fputs(",\n", out);
            fprintf(out, "%s  \"normal_force_first_contact_stderr_N\": ", in);
            ta_json_number(out, ta_profile_first_contact_stderr_N(s->profile, f->speed_mps,
                                                                  f->worst_angle_deg * M_PI / 180.0, d.mass_kg));
            fputs(",\n", out);
        }
        ta_write_profile_fit_json(out, s->profile, in);
        fprintf(out, "%s},\n", in);
    }
    worst_case_json(out, in, f);
    if (f->has_sensitivity) {
        fprintf(out, "%s\"sensitivity\": {\n", in);
        ta_write_sensitivity_json(out, &f->sensitivity, in);
        fprintf(out, "%s},\n", in);
    } else {
        fprintf(out, "%s\"sensitivity\": null,\n", in);
    }
    ta_ride_entry_json(out, f, in);
    /* the reach margin of a location no ride reaches (finding_values.h) */
    ta_json_key_number(out, in, "reach_margin_mps", v.reach_margin_mps, ",\n");
    ta_json_key_number(out, in, "reach_margin_limit_mps", v.reach_margin_limit_mps, ",\n");
    fprintf(out, "%s\"simulations\": %ld,\n", in, f->simulations);
    fprintf(out, "%s\"flags\": [", in);
    int first = 1;
    for (unsigned bit = 1; bit < (1u << TA_FLAG_COUNT); bit <<= 1) {
        if (!(f->flags & bit))
            continue;
        if (!first)
            fputs(", ", out);
        ta_json_string(out, ta_flag_name((ta_flag)bit));
        first = 0;
    }
    fputs("]\n", out);
    fputs(last ? "        }\n" : "        },\n", out);
}

ta_status ta_write_audit_json(FILE *out, const ta_audit_run *run)
{
    const ta_rules *r = run->rules;
    fputs("{\n  \"tool\": {\"name\": \"trackaudit\", \"version\": ", out);
    ta_json_string(out, run->tool_version);
    fputs("},\n  \"rules\": {\n", out);
    ta_json_key_string(out, "    ", "name", r->name, ",\n");
    ta_json_key_string(out, "    ", "file", r->file, ",\n");
    ta_json_key_string(out, "    ", "speed_basis", ta_speed_basis_name(r->speed_basis), ",\n");
    ta_json_key_number(out, "    ", "speed_factor", r->speed_factor, ",\n");
    ta_json_key_number(out, "    ", "speed_scale", run->speed_scale, ",\n");
    ta_json_key_number(out, "    ", "angle_min_deg", r->angle_min_deg, ",\n");
    ta_json_key_number(out, "    ", "angle_max_deg", r->angle_max_deg, ",\n");
    ta_json_key_string(out, "    ", "entry_angles", r->entry_angles == TA_ENTRY_COMPUTED ? "computed" : "stated",
                       ",\n");
    if (r->entry_angles == TA_ENTRY_COMPUTED) {
        ta_json_key_number(out, "    \"ride\": {", "window_m", r->ride.window_m, ", ");
        ta_json_key_number(out, "", "lateral_offset_m", r->ride.lateral_offset_m, ", ");
        ta_json_key_number(out, "", "steering_speed_mps", r->ride.steering_speed_mps, "},\n");
    }
    ta_json_key_string(out, "    ", "criterion", r->criterion == TA_CRITERION_ZENITH ? "zenith" : "none", ",\n");
    ta_json_key_number(out, "    ", "margin_m", r->margin_m, ",\n");
    ta_json_key_number(out, "    ", "com_fraction", r->com_fraction, ",\n");
    ta_json_key_number(out, "    ", "friction_coeff", r->friction_coeff, ",\n");
    fprintf(out, "    \"bend_inside_fillets\": \"%s\"\n  },\n", r->bend_fillets_allowed ? "allowed" : "prohibited");
    fputs("  \"tracks\": [\n", out);
    for (size_t i = 0; i < run->n_tracks; i++) {
        const ta_track_audit *a = &run->tracks[i];
        fputs("    {\n", out);
        ta_json_key_string(out, "      ", "name", a->track->name, ",\n");
        ta_json_key_string(out, "      ", "file", a->track->file, ",\n");
        ta_json_key_string(out, "      ", "state", a->track->state, ",\n");
        fprintf(out, "      \"verdict\": \"%s\",\n", ta_track_audit_passes(a) ? "PASS" : "FAIL");
        fprintf(out, "      \"pass\": %zu,\n      \"fail\": %zu,\n", a->n_pass, a->n_fail);
        ta_speed_report_json(out, a, r, "      ");
        ta_ride_report_json(out, a, "      ");
        fputs("      \"sections\": [\n", out);
        for (size_t k = 0; k < a->n_findings; k++)
            write_finding(out, &a->findings[k], k + 1 == a->n_findings);
        fputs("      ]\n", out);
        fputs(i + 1 < run->n_tracks ? "    },\n" : "    }\n", out);
    }
    size_t n, pass, fail;
    ta_audit_totals(run, &n, &pass, &fail);
    size_t failing = ta_audit_failing_tracks(run);
    fprintf(out, "  ],\n  \"summary\": {\"verdict\": \"%s\", \"tracks\": %zu, \"tracks_failing\": %zu, "
                 "\"sections\": %zu, \"pass\": %zu, \"fail\": %zu}\n}\n",
            failing ? "FAIL" : "PASS", run->n_tracks, failing, n, pass, fail);
    return TA_OK; /* it allocates nothing */
}
