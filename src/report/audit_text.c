/*
 * audit_text.c - the audit as a terminal table.  Verdicts are words
 * (PASS / FAIL), never colour alone.
 */
#include <math.h>
#include <string.h>

#include "../audit/ta_solver.h"
#include "../base/ta_text.h"
#include "doc_common.h"
#include "finding_values.h"
#include "ride_report.h"
#include "speed_report.h"
#include "ta_report.h"
#include "ta_search.h"

/* One line on the worst case over the tolerance box; 0 if there is none. */
static int worst_case_text(const ta_finding *f, char *buf, size_t len)
{
    const ta_worst_case *w = &f->worst_case;
    if (!w->computed)
        return 0;
    char crit[32];
    snprintf(crit, sizeof crit, "none<=%.0f", f->critical_search_max_deg);
    if (w->has_critical)
        snprintf(crit, sizeof crit, "%.2f deg", w->critical_angle_deg);
    char geom[160];
    snprintf(buf, len, "over tolerances: h_z %.3f m vs wall %.2f m (margin %+.3f m) at %.2f deg, %.2f m/s, %s; "
             "critical %s",
             w->zenith_height_m, w->at.exit_wall_height_m, w->margin_m, w->at.angle_deg, w->at.speed_mps,
             ta_doc_params_text(geom, sizeof geom, w->shape, w->at.geom, false), crit);
    return 1;
}

static void rules_line(FILE *out, const ta_audit_run *run, const char *bullet)
{
    const ta_rules *r = run->rules;
    /* names from the input files are escaped for the terminal (ta_text.h) */
    fprintf(out, "%srules: ", bullet);
    ta_text_write(out, r->name);
    fputs(" (", out);
    ta_text_write(out, r->file);
    fputs(")\n", out);
    fprintf(out, "%sspeed: %s x %.3g", bullet, ta_speed_basis_text(r->speed_basis), r->speed_factor);
    if (run->speed_scale != 1.0)
        fprintf(out, " x what-if scale %.3g", run->speed_scale);
    if (r->entry_angles == TA_ENTRY_COMPUTED)
        fprintf(out, "; entry angles computed by the ride (the worst contact's angle and speed; %.2f-%.2f deg where "
                     "a section has no station)", r->angle_min_deg, r->angle_max_deg);
    else
        fprintf(out, "; entry angles %.2f-%.2f deg", r->angle_min_deg, r->angle_max_deg);
    fprintf(out, "; containment: %s", r->criterion == TA_CRITERION_ZENITH ? "zenith height vs exit wall" : "none");
    if (r->criterion == TA_CRITERION_ZENITH)
        fprintf(out, ", margin %.2f m, centre-of-mass fraction %.2f", r->margin_m, r->com_fraction);
    fprintf(out, "; inside-wall fillets in bends %s\n", r->bend_fillets_allowed ? "allowed" : "prohibited");
}

ta_status ta_write_audit_text(FILE *out, const ta_audit_run *run)
{
    ta_status st = TA_OK;
    fprintf(out, "trackaudit %s\n", run->tool_version);
    rules_line(out, run, "");
    for (size_t i = 0; i < run->n_tracks; i++) {
        const ta_track_audit *a = &run->tracks[i];
        fputc('\n', out);
        ta_track_name_text(out, "", a->track);
        if (*a->track->state) {
            fputs(": ", out);
            ta_text_write(out, a->track->state);
        }
        fputc('\n', out);
        const bool computed = run->rules->entry_angles == TA_ENTRY_COMPUTED;
        if (computed) {
            fprintf(out, "  %-7s %-6s %-22s %-5s %15s %7s %11s %9s %7s %9s %8s %8s  %s\n", "verdict", "turn",
                    "section", "side", "stations", "speed", "computed", "critical", "margin", "worst h_z", "wall",
                    "needed", "flags");
            fprintf(out, "  %-7s %-6s %-22s %-5s %15s %7s %11s %9s %7s %9s %8s %8s\n", "", "", "", "", "m", "m/s",
                    "deg", "deg", "deg", "m", "m", "m");
        } else {
            fprintf(out, "  %-7s %-6s %-22s %7s %9s %9s %7s %8s %8s  %s\n", "verdict", "turn", "section", "speed",
                    "critical", "worst h_z", "at", "wall", "needed", "flags");
            fprintf(out, "  %-7s %-6s %-22s %7s %9s %9s %7s %8s %8s\n", "", "", "", "m/s", "deg", "m", "deg", "m",
                    "m");
        }
        for (size_t k = 0; k < a->n_findings; k++) {
            const ta_finding *f = &a->findings[k];
            char crit[32], flags[256];
            ta_finding_critical_text(crit, sizeof crit, f, "-", "none<=%.0f");
            ta_flags_text(flags, sizeof flags, f->flags, ~0u, " ", "-");
            /* the turn and id columns: escaped, cut at a character boundary */
            fprintf(out, "  %-7s ", f->pass ? "PASS" : "FAIL");
            const ta_section *sec = f->section;
            if (*sec->turn || sec->curve <= 0) {
                ta_text_field(out, *sec->turn ? sec->turn : "-", 6, 1);
            } else {
                char c[16];
                snprintf(c, sizeof c, "c%d", sec->curve);   /* a location of the surface: its curve */
                ta_text_field(out, c, 6, 1);
            }
            fputc(' ', out);
            ta_text_field(out, sec->id, 22, 1);
            if (computed) {
                char stations[48];
                if (sec->station_to_m > sec->station_from_m)
                    snprintf(stations, sizeof stations, "%.1f-%.1f", sec->station_from_m, sec->station_to_m);
                else if (sec->has_station)
                    snprintf(stations, sizeof stations, "%.1f", sec->station_m);
                else
                    snprintf(stations, sizeof stations, "-");
                fprintf(out, " %-5s %15s", sec->has_side ? ta_side_name(sec->side) : "-", stations);
                char angle[32], margin[32];
                fprintf(out, " %7.2f %11s %9s %7s %9.3f %8.2f %8.2f  %s\n", f->speed_mps,
                        ta_ride_angle_text(angle, sizeof angle, f), crit, ta_ride_margin_text(margin, sizeof margin, f),
                        f->worst_zenith_height_m, f->exit_wall_height_m, f->required_wall_height_m, flags);
            } else {
                fprintf(out, " %7.2f %9s %9.3f %7.2f %8.2f %8.2f  %s\n", f->speed_mps, crit, f->worst_zenith_height_m,
                        f->worst_angle_deg, f->exit_wall_height_m, f->required_wall_height_m, flags);
            }
            char line[256];
            if (worst_case_text(f, line, sizeof line))
                fprintf(out, "          %s\n", line);
            const ta_ride_envelope *e = &f->entry;
            if (f->has_computed_entry && e->rides_left_track > 0)
                fprintf(out, "          %d of its %d rides left the track before its end (their points: the track's "
                        "BANK_OVERTOPPED / AIRBORNE below); its contacts are the other rides'\n", e->rides_left_track, e->rides);
            if (f->has_computed_entry && !e->reached && e->reach_limit_mps > 0.0) {
                if (e->reach_found)
                    fprintf(out, "          reach margin: a lateral speed of %.3f m/s (the box: +-%.3g m/s) meets this "
                            "wall at the critical angle\n", e->reach_margin_mps, run->rules->ride.steering_speed_mps);
                else
                    fprintf(out, "          reach margin: > %.3g m/s (no lateral speed up to 5x the box's meets this "
                            "wall at the critical angle)\n", e->reach_limit_mps);
            }
            if (f->worst.landings > 0)
                fprintf(out, "          re-contact: %d landing%s before the launch at the worst angle, %.1f J taken "
                        "(doc/physics.md 8)\n", f->worst.landings, f->worst.landings == 1 ? "" : "s",
                        f->worst.landing_energy_loss_J);
            if (f->section->profile) {
                /* the measured entry point: where the entry angle is taken, and the band the box covers */
                const ta_profile *p = f->section->profile;
                ta_finding_values v; /* finding_values.h, as every format: O, the scanner frame and the units */
                ta_finding_values_get(f, &v);
                fprintf(out, "          profile: entry point O (%.4f, %.4f) m, station %.4f m +- %.4f m (the toe's "
                        "band, in the tolerances); entry angle = heading at O\n", v.profile_entry_y_m,
                        v.profile_entry_z_m, ta_profile_entry_station_m(p), ta_profile_entry_band_m(p));
                char tilt[32], done[256];
                ta_finding_frame_tilt_text(&v, tilt, sizeof tilt, done, sizeof done);
                fprintf(out, "          profile: scanner frame tilt %s, %s\n", tilt, done);
                if (v.profile_unit_warning[0])
                    fprintf(out, "          profile: warning: %s\n", v.profile_unit_warning);
            }
        }
        ta_speed_report_text(out, a, run->rules);
        ta_status rs = ta_ride_report_text(out, a, run->rules);
        if (st == TA_OK)
            st = rs;
    }
    size_t n, pass, fail;
    ta_audit_totals(run, &n, &pass, &fail);
    fprintf(out, "\nsummary: %zu sections, %zu PASS, %zu FAIL", n, pass, fail);
    for (size_t i = 0; i < run->n_tracks; i++) {
        const ta_track_audit *a = &run->tracks[i];
        fputs("; track ", out);
        ta_text_write(out, a->track->name);   /* escaped for the terminal (ta_text.h) */
        fprintf(out, ": %s", ta_track_audit_passes(a) ? "PASS" : "FAIL");
        if (ta_track_audit_passes(a))
            continue;
        char flags[512];
        ta_flags_text(flags, sizeof flags, a->flags, TA_TRACK_FAILING_FLAGS, ", ", "");
        if (a->n_fail)
            fprintf(out, " (%zu section%s%s", a->n_fail, a->n_fail == 1 ? "" : "s", flags[0] ? ", " : "");
        fprintf(out, "%s%s)", a->n_fail ? "" : " (", flags);
    }
    fputs("\n", out);
    return st;
}
