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

/* The tolerances and the worst case over the tolerance box (finding_values.h). */
static void worst_case_json(FILE *out, const char *in, const ta_finding *f, const ta_finding_facts *ff)
{
    const ta_worst_case *w = &f->worst_case;
    const ta_tolerances *t = &f->tol;
    const ta_fact tol[] = {
        TA_FACT_N("turn_radius_m", t->turn_radius_m), TA_FACT_N("fillet_radius_m", t->fillet_radius_m),
        TA_FACT_N("slope_rad", t->slope_rad), TA_FACT_N("exit_wall_height_m", t->exit_wall_height_m),
        TA_FACT_N("speed_mps", t->speed_mps),
    };
    fprintf(out, "%s\"tolerances\": {", in);
    ta_facts_json(out, tol, TA_FACTS_N(tol), "", ", ", "},\n");
    fprintf(out, "%s\"worst_case\": {", in);
    ta_facts_json(out, ff->fact + FV_WORST_CASE, FV_ENTRY - FV_WORST_CASE, "", ", ", "");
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

/* `"computed_entry": {...} | null,`: the ride envelope's worst contact (doc/physics.md section 10) */
static void entry_json(FILE *out, const char *in, const ta_finding *f, const ta_finding_facts *ff)
{
    fprintf(out, "%s\"computed_entry\": ", in);
    if (!f->has_computed_entry) {
        fputs("null,\n", out);
        return;
    }
    const ta_ride_envelope *e = &f->entry;
    const ta_fact *x = ff->fact + FV_ENTRY;
    const ta_fact facts[] = {
        x[1], x[2], x[3], TA_FACT_N("lateral_offset_m", e->reached ? e->lateral_offset_m : NAN),
        TA_FACT_N("lateral_speed_mps", e->reached ? e->lateral_speed_mps : NAN), TA_FACT_I("rides", e->rides),
        x[0], TA_FACT_S("side", ta_side_name(f->entry_side)), TA_FACT_B("from_nominal", e->from_nominal),
        TA_FACT_N("friction_coeff", e->reached ? e->friction_coeff : NAN),
        TA_FACT_N("drag_area_m2", e->reached ? e->drag_area_m2 : NAN), x[4], TA_FACT_I("starts", e->starts),
        TA_FACT_I("rides_left_track", e->rides_left_track), TA_FACT_I("rides_off_surface", e->rides_off_surface),
        x[5], x[6],
    };
    fputs("{", out);
    ta_facts_json(out, facts, TA_FACTS_N(facts), "", ", ", "");
    if (ff->v.entry_sled) { /* the sled's errors box point of that contact */
        fputs(", \"model\": \"sled\", ", out);
        ta_facts_json(out, x + 7, FV_REACH - FV_ENTRY_SLED, "", ", ", "");
    }
    fputs("},\n", out);
}

static void write_finding(FILE *out, const ta_finding *f, int last)
{
    const ta_section *s = f->section;
    const char *in = "          ";
    ta_finding_facts ff;
    ta_finding_facts_get(f, &ff);
    /* the JSON's order of the facts before its objects */
    static const unsigned char head[] = {
        FV_ID, FV_TURN, FV_VERDICT, FV_SIDE, FV_STATION, FV_STATION_FROM, FV_STATION_TO, FV_DERIVED, FV_CURVE,
        FV_SPEED, FV_CRITICAL, FV_CRITICAL_MAX, FV_WORST_ZENITH, FV_WORST_ANGLE, FV_WORST_EVENT, FV_LAUNCH,
        FV_LANDINGS, FV_LANDING_LOSS, FV_EXIT_WALL, FV_REQUIRED, FV_NOMINAL_REQUIRED, FV_CONTAINMENT,
        FV_HEIGHT_AT_WALL, FV_IMPACT_SPEED, FV_IMPACT_FALL,
    };
    fputs("        {\n", out);
    for (size_t i = 0; i < sizeof head; i++)
        ta_facts_json(out, &ff.fact[head[i]], 1, in, "", ",\n");
    fprintf(out, "%s\"geometry\": {", in);
    ta_facts_json(out, ff.fact + FV_GEOMETRY, FV_WORST_CASE - FV_GEOMETRY, "", ", ", "},\n");
    if (s->profile) { /* a measured cross-section: where from, and the fit (fit-profile's keys) */
        const char *in2 = "            ";
        const ta_fact src[] = {
            TA_FACT_S("file", s->profile_file), TA_FACT_S("sha256", s->profile_sha256),
            TA_FACT_N("normal_force_first_contact_N", ff.v.first_contact_N),
            TA_FACT_N("normal_force_first_contact_stderr_N", ff.v.first_contact_stderr_N),
        };
        fprintf(out, "%s\"profile\": {\n", in);
        ta_facts_json(out, src, s->profile_file ? 2 : 1, in2, ",\n", ",\n"); /* no file: inline, no digest */
        ta_facts_json(out, src + 2, 2, in2, ",\n", ",\n");
        ta_write_profile_fit_json(out, s->profile, in);
        fprintf(out, "%s},\n", in);
    }
    worst_case_json(out, in, f, &ff);
    if (f->has_sensitivity) {
        fprintf(out, "%s\"sensitivity\": {\n", in);
        ta_write_sensitivity_json(out, &f->sensitivity, in);
        fprintf(out, "%s},\n", in);
    } else {
        fprintf(out, "%s\"sensitivity\": null,\n", in);
    }
    entry_json(out, in, f, &ff);
    ta_facts_json(out, ff.fact + FV_REACH, 2, in, ",\n", ",\n"); /* a location no ride reaches */
    ta_facts_json(out, ff.fact + FV_SIMULATIONS, 1, in, "", ",\n");
    fprintf(out, "%s\"flags\": ", in);
    ta_flags_json(out, f->flags);
    fputs("\n", out);
    fputs(last ? "        }\n" : "        },\n", out);
}

ta_status ta_write_audit_json(FILE *out, const ta_audit_run *run)
{
    const ta_rules *r = run->rules;
    fputs("{\n  \"tool\": {\"name\": \"trackaudit\", \"version\": ", out);
    ta_json_string(out, run->tool_version);
    fputs("},\n  \"rules\": {\n", out);
    const bool computed = r->entry_angles == TA_ENTRY_COMPUTED;
    const ta_fact rules[] = {
        TA_FACT_S("name", r->name), TA_FACT_S("file", r->file),
        TA_FACT_S("speed_basis", ta_speed_basis_name(r->speed_basis)), TA_FACT_N("speed_factor", r->speed_factor),
        TA_FACT_N("speed_scale", run->speed_scale), TA_FACT_N("angle_min_deg", r->angle_min_deg),
        TA_FACT_N("angle_max_deg", r->angle_max_deg), TA_FACT_S("entry_angles", computed ? "computed" : "stated"),
    }, ride[] = {
        TA_FACT_N("window_m", r->ride.window_m), TA_FACT_N("lateral_offset_m", r->ride.lateral_offset_m),
        TA_FACT_N("steering_speed_mps", r->ride.steering_speed_mps),
    }, containment[] = {
        TA_FACT_S("criterion", r->criterion == TA_CRITERION_ZENITH ? "zenith" : "none"),
        TA_FACT_N("margin_m", r->margin_m), TA_FACT_N("com_fraction", r->com_fraction),
        TA_FACT_N("friction_coeff", r->friction_coeff),
        TA_FACT_S("bend_inside_fillets", r->bend_fillets_allowed ? "allowed" : "prohibited"),
    };
    ta_facts_json(out, rules, TA_FACTS_N(rules), "    ", ",\n", ",\n");
    if (computed) {
        fputs("    \"ride\": {", out);
        ta_facts_json(out, ride, TA_FACTS_N(ride), "", ", ", "},\n");
    }
    ta_facts_json(out, containment, TA_FACTS_N(containment), "    ", ",\n", "\n  },\n");
    fputs("  \"tracks\": [\n", out);
    for (size_t i = 0; i < run->n_tracks; i++) {
        const ta_track_audit *a = &run->tracks[i];
        fputs("    {\n", out);
        const ta_fact track[] = {
            TA_FACT_S("name", a->track->name), TA_FACT_S("file", a->track->file),
            TA_FACT_S("state", a->track->state), TA_FACT_S("verdict", ta_track_audit_passes(a) ? "PASS" : "FAIL"),
            TA_FACT_I("pass", a->n_pass), TA_FACT_I("fail", a->n_fail),
        };
        ta_facts_json(out, track, TA_FACTS_N(track), "      ", ",\n", ",\n");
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
    const ta_fact summary[] = {
        TA_FACT_S("verdict", failing ? "FAIL" : "PASS"), TA_FACT_I("tracks", run->n_tracks),
        TA_FACT_I("tracks_failing", failing), TA_FACT_I("sections", n), TA_FACT_I("pass", pass), TA_FACT_I("fail", fail),
    };
    fputs("  ],\n  \"summary\": {", out);
    ta_facts_json(out, summary, TA_FACTS_N(summary), "", ", ", "}\n}\n");
    return TA_OK; /* it allocates nothing */
}
