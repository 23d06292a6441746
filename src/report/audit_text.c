/*
 * audit_text.c - the audit as a terminal table, one row a section, and the
 * rules, each track's speed and ride and each section's notes as the
 * document walker writes them (doc_walk.c) through a plain-text instance of
 * its markup.  Verdicts are words (PASS / FAIL), never colour alone.
 */
#include <math.h>
#include <string.h>

#include "../base/ta_text.h"
#include "doc_markup.h"
#include "finding_values.h"
#include "ride_report.h"
#include "speed_report.h"
#include "ta_report.h"

/* ------------------------------------------------------------ the text markup */

/* The rules and each track's speed and ride are the document's own parts
 * (doc_walk.c), written through this plain-text instance of its markup: a
 * key/value line each fact, tables as rows of cells between bars, input text
 * escaped for the terminal (ta_text.h). */
static void text_escaped(FILE *out, const char *s) { ta_text_write(out, s); }

static void text_aside(FILE *out, const char *s)
{
    fputs(": ", out);
    ta_text_write(out, s);
}

static void text_heading(FILE *out, int level, const char *id)
{
    (void)level;
    (void)id;
    fputs("\n  ", out);
}

static void text_heading_end(FILE *out, int level)
{
    (void)level;
    fputs(":\n", out);
}

static void text_table(FILE *out, const doc_column *cols, size_t n)
{
    fputs("    |", out);
    for (size_t i = 0; i < n; i++)
        fprintf(out, " %s |", cols[i].title);
    fputc('\n', out);
}

#define TEXT_INTERVAL_M 50.0 /* the speed's table: every 50 m (the 5 m samples, thinned) */

/* The speed figure in text: the predicted speed and load every
 * TEXT_INTERVAL_M (the sections' own are the speed block's table; the other
 * figures have no text). */
static ta_status text_track_figure(FILE *out, const ta_report_doc *doc, size_t track, ta_track_fig_kind kind,
                                   const char *caption)
{
    (void)caption;
    const ta_speed_prediction *p = &doc->run->tracks[track].speed_prediction;
    if (kind != TA_TRACK_FIG_SPEED)
        return TA_OK;
    fputs("    station m  speed m/s   g-load\n", out);
    double next = p->result.first_station_m;
    for (size_t i = 0; i < p->n_samples; i++) {
        const ta_speed_sample *s = &p->samples[i];
        if (s->station_m + 1e-9 < next && i + 1 < p->n_samples)
            continue;
        next = s->station_m + TEXT_INTERVAL_M;
        fprintf(out, "    %9.1f  %9.2f  %7.2f\n", s->station_m, s->speed_mps, s->g_load);
    }
    return TA_OK;
}

/* A track's blocks list their facts 4 columns in, a section's notes under
 * its row 10 columns in. */
#define TEXT_MARKUP(list_indent)                                                                                   \
    {                                                                                                              \
        .text = text_escaped, .aside = text_aside, .heading = text_heading, .heading_end = text_heading_end,      \
        .para = {"    ", "\n"}, .item = {"    ", "\n"},                                                            \
        .kv_key = {[DOC_KV_TABLE] = {"", ": "}, [DOC_KV_LIST] = {list_indent, ": "}},                             \
        .kv_end = {[DOC_KV_TABLE] = "\n", [DOC_KV_LIST] = "\n"}, .table = text_table, .row = {"    |", "\n"},     \
        .cell = {[DOC_CELL_TEXT] = " ", [DOC_CELL_NUM] = " "}, .cell_end = " |", .cell_empty = " |",             \
        .track_figure = text_track_figure,                                                                         \
    }
/* sym, code, literal: the plain spellings */
static const doc_markup TEXT = TEXT_MARKUP("    "), NOTES = TEXT_MARKUP("          ");

ta_status ta_write_audit_text(FILE *out, const ta_audit_run *run)
{
    const ta_report_doc doc = { .run = run };
    fprintf(out, "trackaudit %s\n", run->tool_version);
    ta_status st = ta_doc_walk_part(out, &TEXT, &doc, TA_DOC_PART_RULES, 0, 0);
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
            ta_status ns = ta_doc_walk_part(out, &NOTES, &doc, TA_DOC_PART_NOTES, i, k);
            if (st == TA_OK)
                st = ns;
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
        for (ta_doc_part part = TA_DOC_PART_SPEED; part <= TA_DOC_PART_RIDE; part++) {
            ta_status ps = ta_doc_walk_part(out, &TEXT, &doc, part, i, 0);
            if (st == TA_OK)
                st = ps;
        }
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
