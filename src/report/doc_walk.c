/*
 * doc_walk.c - the audit document, written once: what it says and in which
 * order, through a doc_markup (doc_markup.h) that knows how it looks.
 *
 *   head, rules, summary
 *   per track: heading, file, sources; the speed and load along the
 *     centreline, the ride over the surface (its figures: the plan view...),
 *     the table of curves
 *     per section: heading and verdict, then the parts of SECTION_PARTS
 *                  (results, figures, inputs, flags and what to do)
 *   audit trail
 *
 * Adding to the document:
 *   - a part of every section's block (e.g. a speed profile): write one
 *     function `static void part_NAME(const walk *w)` below, using the w_*
 *     helpers and the markup (w->m), and add it to SECTION_PARTS where it
 *     belongs in the reading order;
 *   - a part of the whole document: likewise, one `static void doc_NAME(const
 *     walk *w)` and one entry in DOC_PARTS.
 * Both the HTML and the Markdown report then have it; neither instance
 * changes unless the part needs markup they lack.
 */
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "../audit/ta_solver.h"
#include "doc_common.h"
#include "doc_markup.h"
#include "finding_values.h"
#include "ride_report.h"
#include "speed_report.h"
#include "ta_search.h"

typedef struct {
    FILE *out;
    const doc_markup *m;
    const ta_report_doc *doc;
    /* the section being written (per-section parts only) */
    size_t track, k, number;
    const ta_track *t;
    const ta_finding *f;
    const ta_section_figures *fig;
    ta_status *status;  /* the first failure (out of memory): the document is not whole */
} walk;

/* ------------------------------------------------------------ helpers */

/* Keep the first failure of the document. */
static void w_status(const walk *w, ta_status st)
{
    if (st != TA_OK && *w->status == TA_OK)
        *w->status = st;
}

/* An instance leaves a string NULL where its format writes nothing. */
static void w_put(const walk *w, const char *s)
{
    if (s)
        fputs(s, w->out);
}
static void w_text(const walk *w, const char *s) { w->m->text(w->out, s); }
/* A symbol as the format spells it, or in plain ASCII where it leaves it NULL. */
static const char *sym(const walk *w, doc_sym s)
{
    static const char *const PLAIN[DOC_SYM_COUNT] = {"x", "+-", "-", "mu", "beta", "s0", "\"", "\"", ", ", ": "};
    return w->m->sym[s] ? w->m->sym[s] : PLAIN[s];
}
static void w_sym(const walk *w, doc_sym s) { w_put(w, sym(w, s)); }

#if defined(__GNUC__)
__attribute__((format(printf, 2, 3)))
#endif
static void w_printf(const walk *w, const char *fmt, ...)
{
    if (!fmt)
        return;
    va_list ap;
    va_start(ap, fmt);
    vfprintf(w->out, fmt, ap);
    va_end(ap);
}

/* s wrapped in a span, escaped (input text) or as it is (program names). */
static void w_span(const walk *w, doc_span sp, const char *s, bool escape)
{
    w_put(w, sp.open);
    if (escape)
        w_text(w, s);
    else
        w_put(w, s);
    w_put(w, sp.close);
}
static void w_code(const walk *w, const char *s) { w_span(w, w->m->code, s, false); }
static void w_literal(const walk *w, const char *s) { w_span(w, w->m->literal, s, true); }

static void w_heading(const walk *w, int level, const char *id, const char *title)
{
    w->m->heading(w->out, level, id);
    w_put(w, title);
    w->m->heading_end(w->out, level);
}

/* A key/value block: w_kv_begin, then per key w_key ... w_key_end.  A format
 * that has no list style (no kv_key[DOC_KV_LIST]) writes lists as tables. */
static doc_kv kv_style(const walk *w, doc_kv style)
{
    return w->m->kv_key[style].open ? style : DOC_KV_TABLE;
}
static void w_kv_begin(const walk *w, doc_kv style) { w_put(w, w->m->kv_block[kv_style(w, style)].open); }
static void w_kv_end(const walk *w, doc_kv style) { w_put(w, w->m->kv_block[kv_style(w, style)].close); }
static void w_key(const walk *w, doc_kv style, const char *key)
{
    w_span(w, w->m->kv_key[kv_style(w, style)], key, false);
}
static void w_key_end(const walk *w, doc_kv style) { w_put(w, w->m->kv_end[kv_style(w, style)]); }

static void w_cell(const walk *w, doc_cell kind) { w_put(w, w->m->cell[kind]); }
static void w_cell_end(const walk *w) { w_put(w, w->m->cell_end); }

/* One fact of a key/value block or a table: its key (or cell) around the
 * value as printf writes it, as it is (put) or escaped (text, from the input). */
#if defined(__GNUC__)
__attribute__((format(printf, 4, 5)))
#endif
static void w_kvf(const walk *w, doc_kv style, const char *key, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    w_key(w, style, key);
    vfprintf(w->out, fmt, ap);
    w_key_end(w, style);
    va_end(ap);
}
static void w_kv_text(const walk *w, doc_kv style, const char *key, const char *s)
{
    w_key(w, style, key);
    w_text(w, s);
    w_key_end(w, style);
}
#if defined(__GNUC__)
__attribute__((format(printf, 3, 4)))
#endif
static void w_cellf(const walk *w, doc_cell kind, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    w_cell(w, kind);
    vfprintf(w->out, fmt, ap);
    w_cell_end(w);
    va_end(ap);
}
static void w_cell_put(const walk *w, doc_cell kind, const char *s)
{
    w_cell(w, kind);
    w_put(w, s);
    w_cell_end(w);
}
static void w_cell_text(const walk *w, doc_cell kind, const char *s)
{
    w_cell(w, kind);
    w_text(w, s);
    w_cell_end(w);
}
static void w_empty_cells(const walk *w, int n)
{
    for (int i = 0; i < n; i++)
        w_put(w, w->m->cell_empty);
}

static void w_flags(const walk *w, unsigned flags)
{
    int any = 0;
    for (unsigned bit = 1; bit < (1u << TA_FLAG_COUNT); bit <<= 1) {
        if (!(flags & bit))
            continue;
        if (any++)
            w_put(w, " ");
        w_code(w, ta_flag_name((ta_flag)bit));
    }
    if (!any)
        w_put(w, "none");
}

/* ------------------------------------------------------ document parts */

static void doc_head(const walk *w)
{
    if (w->m->begin)
        w->m->begin(w->out, w->doc);
    w_heading(w, 1, NULL, "trackaudit report");
    w_put(w, w->m->note.open);
    w_put(w, "Launch by the inside-wall fillet (Hubbard, ");
    w_sym(w, DOC_LQUOTE);
    w_put(w, "Luge Track Safety");
    w_sym(w, DOC_RQUOTE);
    if (w->doc->run->rules->entry_angles == TA_ENTRY_COMPUTED)
        w_put(w, "): each fillet location is simulated at the entry angle and speed its ride envelope computes "
                 "(the worst contact the track's own geometry sends into it) and its flight compared with the exit "
                 "wall.");
    else
        w_put(w, "): each fillet location is simulated over the rules' entry-angle envelope and its flight compared "
                 "with the exit wall.");
    w_put(w, w->m->note.close);
}

static void doc_rules(const walk *w)
{
    const ta_audit_run *run = w->doc->run;
    const ta_rules *r = run->rules;
    const doc_kv T = DOC_KV_TABLE;
    w_kv_begin(w, T);
    w_key(w, T, "rules");
    w_text(w, r->name);
    w_put(w, " (");
    w_literal(w, r->file);
    w_put(w, ")");
    if (r->description[0])
        w->m->aside(w->out, r->description);
    w_key_end(w, T);

    w_key(w, T, "audit speed");
    w_printf(w, "%s (", ta_speed_basis_text(r->speed_basis));
    w_code(w, ta_speed_basis_source(r->speed_basis));
    w_printf(w, ") %s %.3g", sym(w, DOC_TIMES), r->speed_factor);
    if (run->speed_scale != 1.0)
        w_printf(w, " %s what-if scale %.3g", sym(w, DOC_TIMES), run->speed_scale);
    w_key_end(w, T);

    if (r->entry_angles == TA_ENTRY_COMPUTED) {
        w_kvf(w, T, "entry angles",
              "computed: the worst contact of each location's ride envelope (doc/physics.md section 10), its "
              "angle and speed; rides start %g m before the location (and %g m apart along a longer one) "
              "from the nominal ride, lateral offset %s%g m, steering %s%g m/s, friction and drag area over "
              "the speed model's ranges; every contact on the location's wall between its ends counts. "
              "Sections without a station: %.2f%s%.2f deg",
              r->ride.window_m, r->ride.window_m, sym(w, DOC_PLUSMINUS), r->ride.lateral_offset_m,
              sym(w, DOC_PLUSMINUS), r->ride.steering_speed_mps, r->angle_min_deg, sym(w, DOC_DASH), r->angle_max_deg);
    } else {
        w_kvf(w, T, "entry-angle envelope", "%.2f%s%.2f deg", r->angle_min_deg, sym(w, DOC_DASH), r->angle_max_deg);
    }

    w_key(w, T, "containment");
    if (r->criterion == TA_CRITERION_ZENITH)
        w_printf(w, "zenith height + margin %.2f m must stay below the exit wall; centre-of-mass fraction %.2f",
                 r->margin_m, r->com_fraction);
    else
        w_put(w, "none checked (these rules have no criterion)");
    w_key_end(w, T);

    w_kvf(w, T, "ice friction", "%s = %.3g", sym(w, DOC_MU), r->friction_coeff);

    w_key(w, T, "fillets");
    w_printf(w, "inside-wall fillets in bends %s", r->bend_fillets_allowed ? "allowed" : "prohibited");
    if (r->has_straight_fillet_radius)
        w_printf(w, "; in straights radius %.3f %s %.3f m", r->straight_fillet_radius_m, sym(w, DOC_PLUSMINUS),
                 r->straight_fillet_tolerance_m);
    w_key_end(w, T);

    const char *pm = sym(w, DOC_PLUSMINUS);
    w_kvf(w, T, "minimum tolerances", "R %s%.3g m, r %s%.3g m, slope %s%.3g rad, exit wall %s%.3g m, speed %s%.3g m/s",
          pm, r->min_tol.turn_radius_m, pm, r->min_tol.fillet_radius_m, pm, r->min_tol.slope_rad, pm,
          r->min_tol.exit_wall_height_m, pm, r->min_tol.speed_mps);

    if (r->has_max_speed || r->has_max_g_load || r->has_design_tolerance) {
        w_key(w, T, "track limits");
        const char *sep = "";
        if (r->has_max_speed) {
            w_printf(w, "maximum speed %.4g m/s (predicted or measured)", r->max_speed_mps);
            sep = "; ";
        }
        if (r->has_max_g_load) {
            w_printf(w, "%smaximum load %.3g g (predicted)", sep, r->max_g_load);
            sep = "; ";
        }
        if (r->has_design_tolerance)
            w_printf(w, "%sdesign speed at most %.3g%% below the predicted maximum", sep, 100.0 * r->design_tolerance);
        w_key_end(w, T);
    }
    w_kv_end(w, T);
}

static void doc_summary(const walk *w)
{
    const ta_audit_run *run = w->doc->run;
    const doc_markup *m = w->m;
    size_t n, pass, fail;
    ta_audit_totals(run, &n, &pass, &fail);
    w_heading(w, 2, "summary", "Summary");
    w_put(w, m->para.open);
    w_put(w, m->strong.open);
    w_printf(w, "%zu section%s: %zu PASS, %zu FAIL.", n, n == 1 ? "" : "s", pass, fail);
    w_put(w, m->strong.close);
    w_put(w, m->para.close);
    for (size_t i = 0; i < run->n_tracks; i++) {
        const ta_track_audit *a = &run->tracks[i];
        if (!(a->flags & TA_TRACK_FAILING_FLAGS))
            continue;
        w_put(w, m->para.open);
        w_put(w, m->strong.open);
        w_text(w, a->track->name);
        w_put(w, " fails the track-level checks:");
        w_put(w, m->strong.close);
        w_put(w, " ");
        w_flags(w, a->flags);
        w_put(w, m->para.close);
    }
    static const doc_column cols[] = {
        {"#", DOC_CELL_NUM}, {"verdict", DOC_CELL_TEXT}, {"track", DOC_CELL_TEXT}, {"turn", DOC_CELL_TEXT},
        {"section", DOC_CELL_TEXT}, {"speed (m/s)", DOC_CELL_NUM}, {"critical angle (deg)", DOC_CELL_NUM},
        {"worst h_z (m)", DOC_CELL_NUM}, {"at (deg)", DOC_CELL_NUM}, {"exit wall (m)", DOC_CELL_NUM},
        {"wall needed (m)", DOC_CELL_NUM}, {"flags", DOC_CELL_TEXT},
    };
    /* computed entry angles: the computed angle beside the critical one, and the margin between */
    static const doc_column ccols[] = {
        {"#", DOC_CELL_NUM}, {"verdict", DOC_CELL_TEXT}, {"track", DOC_CELL_TEXT}, {"turn", DOC_CELL_TEXT},
        {"section", DOC_CELL_TEXT}, {"speed (m/s)", DOC_CELL_NUM}, {"computed entry angle (deg)", DOC_CELL_NUM},
        {"critical angle (deg)", DOC_CELL_NUM}, {"margin (deg)", DOC_CELL_NUM}, {"worst h_z (m)", DOC_CELL_NUM},
        {"exit wall (m)", DOC_CELL_NUM}, {"wall needed (m)", DOC_CELL_NUM}, {"flags", DOC_CELL_TEXT},
    };
    const bool computed = run->rules->entry_angles == TA_ENTRY_COMPUTED;
    if (computed)
        m->table(w->out, ccols, sizeof ccols / sizeof ccols[0]);
    else
        m->table(w->out, cols, sizeof cols / sizeof cols[0]);
    for (size_t i = 0; i < run->n_tracks; i++) {
        const ta_track_audit *a = &run->tracks[i];
        size_t off = ta_doc_section_offset(w->doc, i);
        for (size_t k = 0; k < a->n_findings; k++) {
            const ta_finding *f = &a->findings[k];
            size_t number = off + k + 1;
            w_put(w, m->row.open);
            w_cell(w, DOC_CELL_NUM);
            w_printf(w, m->link.open, number);
            w_printf(w, "%zu", number);
            w_put(w, m->link.close);
            w_cell_end(w);
            w_cell(w, DOC_CELL_TEXT);
            m->verdict(w->out, f->pass);
            w_cell_end(w);
            w_cell_text(w, DOC_CELL_TEXT, a->track->name);
            w_cell_text(w, DOC_CELL_TEXT, f->section->turn);
            w_cell(w, DOC_CELL_TEXT);
            w_printf(w, m->link.open, number);
            w_text(w, f->section->id);
            w_put(w, m->link.close);
            w_cell_end(w);
            w_cellf(w, DOC_CELL_NUM, "%.2f", f->speed_mps);
            char angle[32], crit[48], margin[32];
            ta_finding_critical_text(crit, sizeof crit, f, m->no_fillet_cell, m->no_critical_cell);
            if (computed) { /* the computed angle, the critical one, and the margin between */
                w_cell_put(w, DOC_CELL_NUM, ta_ride_angle_text(angle, sizeof angle, f));
                w_cell_put(w, DOC_CELL_NUM, crit);
                w_cell_put(w, DOC_CELL_NUM, ta_ride_margin_text(margin, sizeof margin, f));
            } else {
                w_cell_put(w, DOC_CELL_NUM, crit);
            }
            /* h_z, the worst angle (stated entry angles only), the exit wall, the wall needed */
            const double nums[] = {f->worst_zenith_height_m, f->worst_angle_deg, f->exit_wall_height_m,
                                   f->required_wall_height_m};
            for (int c = 0; c < 4; c++)
                if (!(computed && c == 1))
                    w_cellf(w, DOC_CELL_NUM, c == 0 ? "%.3f" : "%.2f", nums[c]);
            w_cell(w, DOC_CELL_TEXT);
            w_flags(w, f->flags);
            w_cell_end(w);
            w_put(w, m->row.close);
        }
    }
    w_put(w, m->table_end);
}

static void doc_trail(const walk *w)
{
    const ta_audit_trail *t = w->doc->trail;
    const ta_audit_run *run = w->doc->run;
    const doc_kv T = DOC_KV_TABLE;
    if (!t)
        return;
    w_heading(w, 2, "trail", "Audit trail");
    w_kv_begin(w, T);
    w_key(w, T, "tool");
    w_put(w, "trackaudit ");
    w_text(w, run->tool_version);
    w_key_end(w, T);
    w_kv_text(w, T, "date (UTC)", t->date_utc);
    for (size_t i = 0; i <= run->n_tracks; i++) {
        const ta_trail_file *file = i == 0 ? &t->rules : &t->tracks[i - 1];
        w_key(w, T, i == 0 ? "rules file" : "track file");
        w_literal(w, file->path);
        w_sym(w, DOC_BREAK);
        w_put(w, "SHA-256 ");
        w_span(w, w->m->hash, file->sha256, false);
        w_key_end(w, T);
        /* the measured profiles that track reads from CSV files, hashed as read */
        const ta_track *tr = i == 0 ? NULL : run->tracks[i - 1].track;
        for (size_t k = 0; tr && k < tr->n_sections; k++) {
            const ta_section *sec = &tr->sections[k];
            if (!sec->profile_file)
                continue;
            w_key(w, T, "profile file");
            w_literal(w, sec->profile_file);
            w_sym(w, DOC_BREAK);
            w_put(w, "SHA-256 ");
            w_span(w, w->m->hash, sec->profile_sha256, false);
            w_key_end(w, T);
        }
    }
    w_key(w, T, "contact phase");
    w_printf(w, "%s; accuracy target %.3g relative on h_z and s_lz (%.3g m below h_z 0.1 m): rtol %.3g, atol %.3g, "
                "at most %ld steps and %.3g s per contact", TA_SIM_METHOD, t->sim.accuracy_rel, TA_SIM_ACCURACY_ABS_M,
             t->sim.rel_tol, t->sim.abs_tol, t->sim.max_steps, t->sim.max_time_s);
    if (t->sim.level_floor_reduction)
        w_printf(w, "; on a level floor without friction %s", TA_LEVEL_FLOOR_METHOD);
    w_key_end(w, T);
    w_kvf(w, T, "critical angle",
          "scan every %.3g deg up to %.0f deg (or the envelope's top if higher), then %s inside the first "
          "bracket to x tolerance %.3g deg (at most %d evaluations), checked against the threshold, bisection "
          "on the bracket where the check fails",
          TA_SCAN_STEP_DEG, TA_CRITICAL_MAX_DEG, TA_CRITICAL_METHOD, TA_ANGLE_XTOL_DEG, TA_CRITICAL_MAX_EVALS);
    w_kvf(w, T, "worst angle in the envelope",
          "scan every %.3g deg, then %s polish around the best cell to x tolerance %.3g deg (at most %d "
          "evaluations)",
          TA_SCAN_STEP_DEG, TA_ENVELOPE_METHOD, TA_ANGLE_XTOL_DEG, TA_ENVELOPE_MAX_EVALS);
    w_kvf(w, T, "worst case over the tolerances",
          "every corner of the box, %s (%d evaluations), %s polish (%d evaluations), relative x tolerance %.3g",
          TA_WC_GLOBAL_METHOD, TA_WC_DIRECT_EVALS, TA_WC_POLISH_METHOD, TA_WC_POLISH_EVALS, TA_WC_XTOL_REL);
    w_key(w, T, "figures");
    w_text(w, "h_z");
    w_printf(w, " at %d angles; %d samples over the contact at the worst angle; reference angle %g deg",
             TA_FIG_SWEEP_POINTS, TA_FIG_HISTORY_SAMPLES, TA_FIG_REFERENCE_ANGLE_DEG);
    w_key_end(w, T);
    w_kv_end(w, T);
}

/* ------------------------------------------------------- section parts */

/* What the tolerances, the ride and the flight add to a finding's results:
 * the worst case over the tolerance box, the envelope's rides that left the
 * track, the reach margin of a location no ride reaches, the landings before
 * the launch (the terminal text's lines under a section's row, too). */
static void finding_notes(const walk *w)
{
    const ta_finding *f = w->f;
    const doc_kv L = DOC_KV_LIST;
    const ta_worst_case *wc = &f->worst_case;
    if (wc->computed) {
        char geom[160];
        w_key(w, L, "worst case over the tolerances");
        w_printf(w, "h_z %.3f m against the exit wall at its lowest, %.2f m (margin %+.3f m), at %.2f deg, %.2f m/s, "
                    "%s; ",
                 wc->zenith_height_m, wc->at.exit_wall_height_m, wc->margin_m, wc->at.angle_deg, wc->at.speed_mps,
                 ta_doc_params_text(geom, sizeof geom, wc->shape, wc->at.geom, true));
        if (wc->has_critical)
            w_printf(w, "smallest critical angle found %.2f deg", wc->critical_angle_deg);
        else
            w_printf(w, "no critical angle up to %.0f deg", f->critical_search_max_deg);
        w_printf(w, " (%d parameters varied)", wc->dimensions);
        w_key_end(w, L);
    }
    const ta_ride_envelope *e = &f->entry;
    if (f->has_computed_entry && e->rides_left_track > 0)
        w_kvf(w, L, "rides that left the track", "%d of its %d, before its end (their points: the track's %s / %s); "
              "its contacts are the other rides'", e->rides_left_track, e->rides,
              ta_flag_name(TA_FLAG_BANK_OVERTOPPED), ta_flag_name(TA_FLAG_AIRBORNE));
    if (f->has_computed_entry && !e->reached && e->reach_limit_mps > 0.0) {
        if (e->reach_found)
            w_kvf(w, L, "reach margin", "a lateral speed of %.3f m/s (the box: %s%.3g m/s) meets this wall at the "
                  "critical angle", e->reach_margin_mps, sym(w, DOC_PLUSMINUS), w->doc->run->rules->ride.steering_speed_mps);
        else
            w_kvf(w, L, "reach margin", "more than %.3g m/s (no lateral speed up to 5x the box's meets this wall at "
                  "the critical angle)", e->reach_limit_mps);
    }
    if (f->worst.landings > 0)
        w_kvf(w, L, "re-contact", "%d landing%s before the launch at the worst angle, %.1f J taken (doc/physics.md 8)",
              f->worst.landings, f->worst.landings == 1 ? "" : "s", f->worst.landing_energy_loss_J);
}

static void part_results(const walk *w)
{
    const ta_finding *f = w->f;
    const doc_kv L = DOC_KV_LIST;
    w_heading(w, 4, NULL, "Results");
    w_kv_begin(w, L);
    if (f->has_computed_entry) {
        const ta_ride_envelope *e = &f->entry;
        w_key(w, L, "computed entry");
        if (e->reached) {
            w_printf(w, "worst contact %.2f deg at %.2f m/s on the %s wall at station %.1f m (section at %.1f m); from "
                        "lateral offset %+.3f m and lateral speed %+.3f m/s, friction %.4g, drag area %.4g m^2; %d rides",
                     e->worst_angle_deg, e->speed_mps, ta_side_name(f->entry_side), e->station_m,
                     f->section->station_m, e->lateral_offset_m, e->lateral_speed_mps, e->friction_coeff,
                     e->drag_area_m2, e->rides);
            if (!(f->flags & TA_FLAG_SQUARE_CORNER)) {
                char margin[32];
                ta_ride_margin_text(margin, sizeof margin, f);
                w_printf(w, "; margin to the critical angle %s deg", margin);
            }
        } else {
            w_printf(w, "not reached: no ride of %d touches the %s wall between stations %.1f and %.1f m", e->rides,
                     ta_side_name(f->entry_side), f->section->station_from_m, f->section->station_to_m);
        }
        if (!e->from_nominal)
            w_put(w, " (the nominal ride left the track before the window: the rides started on the centreline at "
                     "the speed model's speed there)");
        w_key_end(w, L);
    }
    if (f->flags & TA_FLAG_NOT_REACHED) {
        w_kvf(w, L, "speed", "%.2f m/s (the rules' basis: the critical angle below is for information)", f->speed_mps);
        w_key(w, L, "critical angle");
        if (f->flags & TA_FLAG_SQUARE_CORNER)
            w_put(w, "none (square corner)");
        else if (f->has_critical)
            w_printf(w, "%.2f deg", f->critical_angle_deg);
        else
            w_printf(w, "none up to %.0f deg", f->critical_search_max_deg);
        w_key_end(w, L);
    } else if (f->flags & TA_FLAG_SQUARE_CORNER) {
        w_kvf(w, L, "fillet", "%s", "none (square corner): nothing is launched; the wall's impulse is horizontal");
        w_kvf(w, L, "lateral impact speed", "%.2f m/s at %.2f deg, %s", f->lateral_impact_speed_mps, f->angle_hi_deg,
              f->has_computed_entry ? "the computed entry angle" : "the envelope's largest angle");
        w_kvf(w, L, "equivalent fall height", "%.2f m", f->impact_fall_height_m);
    } else {
        const ta_sim_result *s = &f->worst;
        w_kvf(w, L, "speed simulated", "%.2f m/s (%.1f km/h)", f->speed_mps, f->speed_mps * 3.6);
        w_key(w, L, "critical angle");
        if (f->has_critical)
            w_printf(w, "%.2f deg: the smallest entry angle whose zenith + margin reaches the %.2f m exit wall",
                     f->critical_angle_deg, f->exit_wall_height_m);
        else
            w_printf(w, "none up to %.0f deg: the exit wall is never reached", f->critical_search_max_deg);
        w_key_end(w, L);
        w_kvf(w, L, f->has_computed_entry ? "at the computed entry" : "worst in the envelope",
              "h_z %.3f m at %.2f deg (%s, contact %.1f ms, vertical launch speed %.2f m/s, zenith after "
              "%.2f s and %.1f m)",
              f->worst_zenith_height_m, f->worst_angle_deg, ta_event_text(s->event), 1e3 * s->contact_time_s,
              s->launch_vertical_speed_mps, s->time_to_zenith_s, s->distance_to_zenith_m);
        w_key(w, L, "normal force");
        if (f->section->profile) {
            /* a measured profile: at first contact from the curvature of the
             * points at the toe, which the smoothing spline rounds */
            ta_finding_values v;
            ta_finding_values_get(f, &v);
            const double n1 = v.first_contact_N, n1se = v.first_contact_stderr_N;
            /* +- two standard errors; a figure the survey does not pin to
             * TA_PROFILE_TOE_FORCE_REL is said to be one (issue 25 item 6) */
            w_printf(w, "%.1f +- %.1f kN at first contact (the toe's curvature %.2f 1/m%s; the smoothed curve gives "
                        "%.1f kN), %.1f kN at release",
                     1e-3 * n1, 2e-3 * n1se, ta_profile_toe_curvature(f->section->profile),
                     2.0 * n1se <= TA_PROFILE_TOE_FORCE_REL * n1 ? "" : ", not pinned by the survey",
                     1e-3 * s->normal_force_entry_N, 1e-3 * s->normal_force_release_N);
        } else {
            w_printf(w, "%.1f kN at first contact, %.1f kN at release", 1e-3 * s->normal_force_entry_N,
                     1e-3 * s->normal_force_release_N);
        }
        w_key_end(w, L);
    }
    w_key(w, L, "wall needed");
    w_printf(w, "%.2f m%s (exit wall %.2f m, margin %+.3f m", f->required_wall_height_m,
             f->worst_case.computed ? " over the tolerances" : "", f->exit_wall_height_m, f->containment_margin_m);
    if (f->worst_case.computed)
        w_printf(w, "; at the nominal values %.2f m", f->nominal_required_wall_height_m);
    w_put(w, ")");
    w_key_end(w, L);
    finding_notes(w);
    if (!f->worst_case.computed && !(f->flags & (TA_FLAG_SQUARE_CORNER | TA_FLAG_NOT_REACHED)))
        w_kvf(w, L, "worst case over the tolerances", "%s", "no tolerances: the nominal result is the worst case");
    w_kvf(w, L, "simulations", "%ld", f->simulations);
    w_kv_end(w, L);
}

static void part_figures(const walk *w)
{
    const doc_markup *m = w->m;
    if (!w->fig || !w->fig->available)
        return;
    if (m->can_show_figures && !m->can_show_figures(w->doc)) {
        w_put(w, m->para.open);
        w_put(w, "(Figures are written beside the report when it goes to a file.)");
        w_put(w, m->para.close);
        return;
    }
    w_heading(w, 4, NULL, "Figures");
    w_put(w, m->figures.open);
    for (int kind = 0; kind < TA_FIG_KIND_COUNT; kind++)
        if (ta_fig_applies(w->fig, (ta_fig_kind)kind))
            m->figure(w->out, w->doc, w->fig, w->f, w->number, (ta_fig_kind)kind,
                      ta_doc_figure_caption((ta_fig_kind)kind));
    w_put(w, m->figures.close);
}

/* "file:line:col" of the section, as a literal */
static void source_cell(const walk *w)
{
    const ta_section *s = w->f->section;
    w_put(w, w->m->literal.open);
    w_text(w, w->t->file);
    w_printf(w, ":%d:%d", s->line, s->col);
    w_put(w, w->m->literal.close);
}

/* An input row with a value and a remark, no tolerances. */
static void info_row(const walk *w, const char *name, const char *value, const char *remark)
{
    w_put(w, w->m->row.open);
    w_cell_put(w, DOC_CELL_TEXT, name);
    w_cell_put(w, DOC_CELL_NUM, value);
    w_empty_cells(w, 3);
    w_cell_put(w, DOC_CELL_TEXT, remark);
    w_put(w, w->m->row.close);
}

static void part_inputs(const walk *w)
{
    const ta_finding *f = w->f;
    const ta_section *s = f->section;
    const ta_audit_run *run = w->doc->run;
    const ta_rules *r = run->rules;
    const doc_markup *m = w->m;
    const char *pm = sym(w, DOC_PLUSMINUS);
    w_heading(w, 4, NULL, "Inputs");
    static const doc_column cols[] = {
        {"input", DOC_CELL_TEXT},         {"value", DOC_CELL_NUM},         {"tolerance used", DOC_CELL_NUM},
        {"track", DOC_CELL_NUM},          {"rules minimum", DOC_CELL_NUM}, {"source", DOC_CELL_TEXT},
    };
    m->table(w->out, cols, sizeof cols / sizeof cols[0]);
    struct {
        const char *name, *unit;
        doc_sym symbol;   /* after the name; DOC_SYM_COUNT: none */
        const char *text; /* after the name, escaped; NULL: none */
        double value, used, section, rules;
        int d;
    } rows[] = {
        {"turn radius R", "m", DOC_SYM_COUNT, NULL, s->turn_radius_m, f->tol.turn_radius_m, s->tol.turn_radius_m,
         r->min_tol.turn_radius_m, 2},
        {s->profile ? "fillet radius r (fitted to the profile)" : "fillet radius r", "m", DOC_SYM_COUNT, NULL,
         s->fillet_radius_m, f->tol.fillet_radius_m, s->tol.fillet_radius_m, r->min_tol.fillet_radius_m, 3},
        {"floor slope ", "rad", DOC_BETA, NULL, s->slope_rad, f->tol.slope_rad, s->tol.slope_rad,
         r->min_tol.slope_rad, 3},
        {"exit wall height ", "m", DOC_SYM_COUNT, "h_w", s->exit_wall_height_m, f->tol.exit_wall_height_m,
         s->tol.exit_wall_height_m, r->min_tol.exit_wall_height_m, 2},
        {"audit speed ", "m/s", DOC_S0, NULL, f->speed_mps, f->tol.speed_mps, s->tol.speed_mps,
         r->min_tol.speed_mps, 2},
    };
    const size_t n_rows = sizeof rows / sizeof rows[0];
    for (size_t i = 0; i < n_rows; i++) {
        w_put(w, m->row.open);
        w_cell(w, DOC_CELL_TEXT);
        w_put(w, rows[i].name);
        if (rows[i].symbol != DOC_SYM_COUNT)
            w_sym(w, rows[i].symbol);
        if (rows[i].text)
            w_text(w, rows[i].text);
        w_cell_end(w);
        w_cellf(w, DOC_CELL_NUM, "%.*f %s", rows[i].d, rows[i].value, rows[i].unit);
        w_cellf(w, DOC_CELL_NUM, "%s%.*f %s", pm, rows[i].d, rows[i].used, rows[i].unit);
        w_cellf(w, DOC_CELL_NUM, "%s%.*f", pm, rows[i].d, rows[i].section);
        w_cellf(w, DOC_CELL_NUM, "%s%.*f", pm, rows[i].d, rows[i].rules);
        w_cell(w, DOC_CELL_TEXT);
        if (i + 1 == n_rows)
            break; /* the audit speed's source, the rules' basis: below */
        source_cell(w);
        w_put(w, ", section ");
        w_literal(w, s->id);
        w_cell_end(w);
        w_put(w, m->row.close);
    }
    if (f->has_computed_entry && f->entry.reached) {
        w_printf(w, "the worst computed contact's speed, %.2f m/s (the ride envelope) %s %.3g (rules)", f->entry.speed_mps,
                 sym(w, DOC_TIMES), r->speed_factor);
    } else {
        w_printf(w, "%s (", ta_speed_basis_text(r->speed_basis));
        w_code(w, ta_speed_basis_source(r->speed_basis));
        w_put(w, " of ");
        w_literal(w, w->t->file);
        w_printf(w, ") %s %.3g (rules)", sym(w, DOC_TIMES), r->speed_factor);
    }
    if (run->speed_scale != 1.0)
        w_printf(w, " %s what-if %.3g", sym(w, DOC_TIMES), run->speed_scale);
    w_cell_end(w);
    w_put(w, m->row.close);

    w_put(w, m->row.open);
    w_cell_put(w, DOC_CELL_TEXT, "inside wall of a bend");
    w_cell_put(w, DOC_CELL_TEXT, s->in_bend ? "yes" : "no (straight)");
    w_empty_cells(w, 3);
    w_cell(w, DOC_CELL_TEXT);
    source_cell(w);
    w_cell_end(w);
    w_put(w, m->row.close);

    /* a measured cross-section: where it comes from and what the fit says */
    char value[64], why[320];
    if (s->profile) {
        const ta_profile_fit *fit = ta_profile_get_fit(s->profile);
        w_put(w, m->row.open);
        w_cell_put(w, DOC_CELL_TEXT, "cross-section");
        w_cellf(w, DOC_CELL_TEXT, "measured profile, %zu points", fit->n_points);
        w_empty_cells(w, 3);
        w_cell(w, DOC_CELL_TEXT);
        if (s->profile_file) {
            w_literal(w, s->profile_file);
            w_printf(w, " (sha256 %.12s...)", s->profile_sha256);
        } else {
            source_cell(w);
            w_put(w, " (inline)");
        }
        w_cell_end(w);
        w_put(w, m->row.close);
        snprintf(value, sizeof value, "%s%.4f m", pm, fit->fillet_radius_stderr_m);
        snprintf(why, sizeof why, "standard error of the fitted radius; %.3g times it is a measured tolerance "
                 "(rules' profile_coverage_factor)", r->profile_coverage_factor);
        info_row(w, "fitted radius, standard error", value, why);
        snprintf(value, sizeof value, "%.4f", fit->non_circularity);
        info_row(w, "non-circularity", value,
                 "largest distance of the smooth curve from the fitted circle along the fillet, over r");
        snprintf(value, sizeof value, "%.4f m", fit->rms_residual_m);
        snprintf(why, sizeof why, "of the points from the fitted floor, circle and wall; survey noise estimated "
                 "%.2g m (scatter %.2g m, rounding step %.2g m; sets the smoothing)", ta_profile_noise_m(s->profile),
                 ta_profile_scatter_m(s->profile), ta_profile_rounding_m(s->profile));
        info_row(w, "RMS residual", value, why);
        ta_finding_values v;
        ta_finding_values_get(f, &v);
        snprintf(value, sizeof value, "(%.4f, %.4f) m", v.profile_entry_y_m, v.profile_entry_z_m);
        snprintf(why, sizeof why, "where the profile leaves the floor, station %.4f m along the curve, band %s%.4f m "
                 "(a tolerance: the worst case moves O over it); the entry angle is the heading at O, from the "
                 "along-track direction towards the wall", ta_profile_entry_station_m(s->profile), pm,
                 ta_profile_entry_band_m(s->profile));
        info_row(w, "entry point O (y, z)", value, why);
        /* the scanner frame and the units (issue 25; finding_values.h, as every format) */
        ta_finding_frame_tilt_text(&v, value, sizeof value, why, sizeof why);
        info_row(w, "scanner frame tilt", value, why);
        if (v.profile_unit_warning[0])
            info_row(w, "units of the points", "warning", v.profile_unit_warning);
    }

    /* rows for information only: the verdict does not use them */
    if (s->has_exit_wall_distance) {
        snprintf(value, sizeof value, "%.1f m", s->exit_wall_distance_m);
        info_row(w, "exit wall distance d", value, "information (the verdict uses the zenith height)");
    }
    if (s->has_speed && r->speed_basis != TA_SPEED_SECTION) {
        snprintf(value, sizeof value, "%.2f m/s", s->speed_mps);
        snprintf(why, sizeof why, "information (the rules take the %s)", ta_speed_basis_text(r->speed_basis));
        info_row(w, "section speed", value, why);
    }
    w_put(w, m->table_end);
}

static void part_todo(const walk *w)
{
    const doc_markup *m = w->m;
    const ta_finding *f = w->f;
    w_heading(w, 4, NULL, "Flags and what to do");
    if (!f->flags) {
        w_put(w, m->para.open);
        w_put(w, "No flags: nothing to do.");
        w_put(w, m->para.close);
        return;
    }
    w_put(w, m->list.open);
    for (unsigned bit = 1; bit < (1u << TA_FLAG_COUNT); bit <<= 1) {
        if (!(f->flags & bit))
            continue;
        w_put(w, m->item.open);
        w_code(w, ta_flag_name((ta_flag)bit));
        w_put(w, ": ");
        ta_doc_flag_advice(w->out, f, w->fig, (ta_flag)bit, m->strong.open, m->strong.close);
        w_put(w, m->item.close);
    }
    w_put(w, m->list.close);
}

/* What every section's block holds after its heading, in reading order. */
static void (*const SECTION_PARTS[])(const walk *w) = {
    part_results,
    part_figures,
    part_inputs,
    part_todo,
};

/* ------------------------------------------------------------- tracks */

static void section_block(walk *w)
{
    const doc_markup *m = w->m;
    w_printf(w, m->section_open, w->number);
    m->heading(w->out, 3, NULL);
    w_printf(w, "%zu. Turn ", w->number);
    w_text(w, w->f->section->turn);
    w_put(w, ", section ");
    w_text(w, w->f->section->id);
    w_sym(w, DOC_VERDICT_SEP);
    m->verdict(w->out, w->f->pass);
    m->heading_end(w->out, 3);
    for (size_t p = 0; p < sizeof SECTION_PARTS / sizeof SECTION_PARTS[0]; p++)
        SECTION_PARTS[p](w);
    w_put(w, m->section_close);
}

/* ------------------------------------------------------------- a track's speed */

/* "within" / the flag / "not checked" */
static void w_check(const walk *w, bool checked, bool exceeded, ta_flag flag)
{
    if (!checked)
        w_put(w, "not checked");
    else if (exceeded)
        w_code(w, ta_flag_name(flag));
    else
        w_put(w, "within");
}

/* The track's figures first..last (in the document, or a note that they
 * are written beside it when they cannot be); a figure that cannot be drawn
 * fails the document (w_status). */
static void track_figures(const walk *w, size_t track, ta_track_fig_kind first, ta_track_fig_kind last)
{
    const doc_markup *m = w->m;
    if (m->can_show_figures && !m->can_show_figures(w->doc)) {
        w_put(w, m->para.open);
        w_put(w, "(Figures are written beside the report when it goes to a file.)");
        w_put(w, m->para.close);
        return;
    }
    w_put(w, m->figures.open);
    for (int kind = (int)first; kind <= (int)last; kind++) /* the ride's captions give the speed's too */
        w_status(w, m->track_figure(w->out, w->doc, track, (ta_track_fig_kind)kind,
                                    ta_ride_report_caption((ta_track_fig_kind)kind)));
    w_put(w, m->figures.close);
}

/* The speed prediction along a track's centreline: the parameters,
 * maxima, limits, design speed, calibration, sections and the two figures. */
static void track_speed(const walk *w, size_t track)
{
    const doc_markup *m = w->m;
    const ta_track_audit *a = &w->doc->run->tracks[track];
    const ta_rules *r = w->doc->run->rules;
    const ta_track *t = a->track;
    const doc_kv L = DOC_KV_LIST;
    if (!a->has_speed_prediction) {
        if (a->flags & TA_FLAG_SPEED_LIMIT_EXCEEDED) {
            w_put(w, m->para.open);
            w_code(w, ta_flag_name(TA_FLAG_SPEED_LIMIT_EXCEEDED));
            w_printf(w, ": the measured maximum %.2f m/s is above the rules' limit %.4g m/s; ", t->measured_max_mps,
                     r->max_speed_mps);
            w_put(w, ta_flag_advice(TA_FLAG_SPEED_LIMIT_EXCEEDED));
            w_put(w, m->para.close);
        }
        return;
    }
    const ta_speed_prediction *p = &a->speed_prediction;
    const ta_speed_result *res = &p->result;
    w_heading(w, 3, NULL, "Speed and load along the centreline");
    w_put(w, m->para.open);
    char params[160];
    w_printf(w, "Predicted by trackaudit (doc/physics.md section 9, after Mossner et al. 2011) at the fastest end "
                "of the track's speed model: %s.", ta_speed_params_text(params, sizeof params, &p->params, false));
    w_put(w, m->para.close);
    w_kv_begin(w, L);
    w_kvf(w, L, "predicted maximum speed", "%.2f m/s (%.1f km/h) at station %.1f m", res->max_speed_mps,
          3.6 * res->max_speed_mps, res->max_speed_station_m);
    w_key(w, L, "predicted maximum load");
    w_printf(w, "%.2f g at station %.1f m", res->max_g_load, res->max_g_load_station_m);
    if (res->lift_off) {
        w_put(w, " where the sled is on the ice; ");
        w_code(w, ta_flag_name(TA_FLAG_LIFT_OFF));
        w_printf(w, " at station %.1f m: the normal component g cos theta - v^2 theta' falls to %.2f g (station "
                    "%.1f m) and the sled leaves the ice; past it the prediction is not physical",
                 res->lift_off_station_m, res->min_normal_g, res->min_normal_station_m);
    }
    if (a->worst_g_load_slowest)
        w_printf(w, "; over the speed model's ranges %.2f g at station %.1f m, at the slowest end (a crest: more "
                    "speed lightens the load there)", a->worst_g_load, a->worst_g_load_station_m);
    w_key_end(w, L);
    w_key(w, L, res->stopped ? "the sled stops" : "finish");
    if (res->stopped)
        w_printf(w, "at station %.1f m, before the end of the centreline (%.1f m)", res->stopped_at_m,
                 res->last_station_m);
    else
        w_printf(w, "%.3f s at station %.1f m, %.2f m/s", res->finish_time_s, res->last_station_m,
                 res->finish_speed_mps);
    w_key_end(w, L);
    w_key(w, L, "speed limit");
    if (r->has_max_speed)
        w_printf(w, "%.4g m/s (rules) against %.2f m/s, the higher of the predicted and measured maxima: ",
                 r->max_speed_mps, a->speed_limit_basis_mps);
    else
        w_put(w, "none in the rules: ");
    w_check(w, a->speed_limit_checked, a->flags & TA_FLAG_SPEED_LIMIT_EXCEEDED, TA_FLAG_SPEED_LIMIT_EXCEEDED);
    w_key_end(w, L);
    w_key(w, L, "load limit");
    if (r->has_max_g_load)
        w_printf(w, "%.3g g (rules): ", r->max_g_load);
    else
        w_put(w, "none in the rules: ");
    w_check(w, a->g_load_checked, a->flags & TA_FLAG_G_LOAD_EXCEEDED, TA_FLAG_G_LOAD_EXCEEDED);
    w_key_end(w, L);
    if (t->has_design_max) {
        w_key(w, L, "design speed");
        w_printf(w, "%.2f m/s, %.1f%% %s the prediction", t->design_max_mps,
                 100.0 * fabs(1.0 - t->design_max_mps / res->max_speed_mps),
                 t->design_max_mps < res->max_speed_mps ? "below" : "above");
        if (r->has_design_tolerance)
            w_printf(w, " (the rules allow %.3g%% below): ", 100.0 * r->design_tolerance);
        else
            w_put(w, " (no tolerance in the rules): ");
        w_check(w, a->design_checked, a->flags & TA_FLAG_DESIGN_SPEED_BELOW_PREDICTED,
                TA_FLAG_DESIGN_SPEED_BELOW_PREDICTED);
        w_key_end(w, L);
    }
    if (a->has_calibration) {
        const ta_calibration *c = &a->calibration;
        char se[3][32], note[256];
        ta_speed_report_stderr(se[0], sizeof se[0], "%.6f", c->friction_stderr);
        ta_speed_report_stderr(se[1], sizeof se[1], "%.5f", c->drag_area_stderr_m2);
        ta_speed_report_stderr(se[2], sizeof se[2], "%.2f", c->max_speed_stderr_mps);
        w_key(w, L, "calibration");
        w_printf(w, "on %zu split times (%s): friction %.6f ", c->n_splits, c->method, c->params.friction_coeff);
        w_sym(w, DOC_PLUSMINUS);
        w_printf(w, " %s, drag area %.5f ", se[0], c->params.drag_area_m2);
        w_sym(w, DOC_PLUSMINUS);
        w_printf(w, " %s m^2, rms residual %.4f s; maximum speed with these values %.2f ", se[1], c->rms_residual_s,
                 c->max_speed_mps);
        w_sym(w, DOC_PLUSMINUS);
        w_printf(w, " %s m/s (information: the audit takes the fastest end); ", se[2]);
        ta_calibration_uncertainty_note(c, note, sizeof note);
        w_text(w, note);
        ta_calibration_extrapolation_note(c, note, sizeof note);
        if (note[0]) {
            w_put(w, "; ");
            w_text(w, note);
        }
        w_key_end(w, L);
    } else if (a->calibration_error[0]) {
        w_key(w, L, "calibration");
        w_put(w, "failed: ");
        w_text(w, a->calibration_error);
        w_key_end(w, L);
    }
    w_kv_end(w, L);

    size_t n_st = 0;
    for (size_t i = 0; i < t->n_sections; i++)
        n_st += t->sections[i].has_station;
    if (n_st) {
        static const doc_column COLS[] = {
            {"#", DOC_CELL_NUM}, {"section", DOC_CELL_TEXT}, {"station (m)", DOC_CELL_NUM},
            {"predicted speed (m/s)", DOC_CELL_NUM}, {"load (g)", DOC_CELL_NUM},
        };
        m->table(w->out, COLS, sizeof COLS / sizeof COLS[0]);
        size_t num = 0;
        for (size_t i = 0; i < t->n_sections; i++) {
            if (!t->sections[i].has_station)
                continue;
            const ta_speed_query *q = &p->sections[i];
            w_put(w, m->row.open);
            w_cellf(w, DOC_CELL_NUM, "%zu", ++num);
            w_cell_text(w, DOC_CELL_TEXT, t->sections[i].id);
            w_cellf(w, DOC_CELL_NUM, "%.1f", q->station_m);
            w_cell(w, DOC_CELL_NUM);
            if (q->reached)
                w_printf(w, "%.2f", q->at.speed_mps);
            else
                w_put(w, "not reached");
            w_cell_end(w);
            w_cell(w, DOC_CELL_NUM);
            if (q->reached)
                w_printf(w, "%.2f", q->at.g_load);
            w_cell_end(w);
            w_put(w, m->row.close);
        }
        w_put(w, m->table_end);
    }
    if (a->flags & TA_TRACK_FAILING_FLAGS) {
        w_put(w, m->list.open);
        for (unsigned bit = 1; bit < (1u << TA_FLAG_COUNT); bit <<= 1) {
            if (!(a->flags & bit))
                continue;
            w_put(w, m->item.open);
            w_code(w, ta_flag_name((ta_flag)bit));
            w_put(w, " (the track fails): ");
            w_put(w, ta_flag_advice((ta_flag)bit));
            w_put(w, m->item.close);
        }
        w_put(w, m->list.close);
    }
    track_figures(w, track, TA_TRACK_FIG_SPEED, TA_TRACK_FIG_LOAD);
}

/* The ride over the track surface (computed entry angles, doc/physics.md
 * section 10): the nominal ride, what the rides saw, and the three figures. */
static void track_ride(const walk *w, size_t track)
{
    const doc_markup *m = w->m;
    const ta_track_audit *a = &w->doc->run->tracks[track];
    if (!a->has_ride)
        return;
    const ta_ride_result *n = &a->ride;
    const doc_kv L = DOC_KV_LIST;
    w_heading(w, 3, NULL, "The ride over the track surface");
    w_put(w, m->para.open);
    w_put(w, w->doc->run->rules->ride.model == TA_RIDE_SLED
                 ? "The steered sled (doc/physics.md section 11) ridden over the whole surface (section 10): the "
                   "centreline carrying "
                 : "A point mass ridden over the whole surface (doc/physics.md section 10): the centreline carrying ");
    w_put(w, "cross-sections of floor, corner arcs and walls. The nominal ride starts at the first station at "
             "lateral 0, at the fastest end of the speed model; each section's entry envelope starts rides from "
             "its state before the section.");
    w_put(w, m->para.close);
    w_kv_begin(w, L);
    w_kvf(w, L, "nominal ride", "ends (%s) at station %.1f m; %zu contact%s", ta_ride_end_name(n->end), n->end_station_m,
          n->n_contacts, n->n_contacts == 1 ? "" : "s");
    size_t *order = malloc((n->n_banks + 1) * sizeof *order);
    if (!order) { /* never the ride without its banks */
        w_status(w, TA_ERR_NOMEM);
        return;
    }
    size_t nb = ta_ride_bank_order(n, order, n->n_banks);
    for (size_t i = 0; i < nb; i++) {
        const ta_ride_bank *b = &n->banks[order[i]];
        if (b->from_m > n->end_station_m)
            continue; /* after the ride's end: not ridden */
        w_kvf(w, L, "bank", "%s, stations %.1f%s%.1f m: highest %.2f m at station %.1f m, wall %.2f m",
              ta_side_name(b->side), b->from_m, sym(w, DOC_DASH), b->to_m, b->max_height_m, b->max_height_station_m,
              b->wall_height_m);
    }
    free(order);
    for (size_t i = 0; i < n->n_contacts; i++) {
        const ta_ride_contact *c = &n->contacts[i];
        w_kvf(w, L, "contact", "%s wall at station %.1f m: %.2f deg at %.2f m/s", ta_side_name(c->side), c->station_m,
              c->entry_angle_deg, c->speed_mps);
    }
    for (size_t i = 0; i < a->n_ride_events; i++) {
        const ta_ride_event *e = &a->ride_events[i];
        w_key(w, L, e->kind == TA_RIDE_END_OVERTOPPED ? "over a wall" : "off the ice");
        w_code(w, ta_flag_name(e->kind == TA_RIDE_END_OVERTOPPED ? TA_FLAG_BANK_OVERTOPPED : TA_FLAG_AIRBORNE));
        if (e->kind == TA_RIDE_END_OVERTOPPED)
            w_printf(w, ": the %s wall at station %.1f m, rising %.3f m above its top", ta_side_name(e->side),
                     e->station_m, e->by_m);
        else
            w_printf(w, ": at station %.1f m", e->station_m);
        if (e->section < 0) {
            w_put(w, ", the nominal ride");
        } else {
            w_put(w, ", a ride of the envelope of section ");
            w_literal(w, a->findings[e->section].section->id);
        }
        w_put(w, " (the track fails): ");
        w_put(w, ta_flag_advice(e->kind == TA_RIDE_END_OVERTOPPED ? TA_FLAG_BANK_OVERTOPPED : TA_FLAG_AIRBORNE));
        w_key_end(w, L);
    }
    w_kv_end(w, L);
    track_figures(w, track, TA_TRACK_FIG_PLAN, TA_TRACK_FIG_ENTRY);
}

/* The curves of a track's centreline, one row each: its geometry, the
 * speed prediction's highest speed and load in it (ta_speed_curve_extrema,
 * found between samples) and, with a ride, the bank the nominal ride rides
 * there: its highest point on it and the wall there (ta_ride_bank). */
static void track_curves(const walk *w, size_t track)
{
    const doc_markup *m = w->m;
    const ta_track_audit *a = &w->doc->run->tracks[track];
    const ta_track *t = a->track;
    const ta_centreline *c = &t->centreline;
    if (!t->has_centreline || c->n_curves == 0 || !a->has_speed_prediction)
        return;
    const ta_speed_prediction *p = &a->speed_prediction;
    const bool ride = a->has_ride;
    const ta_ride_result *n = &a->ride;
    size_t *order = NULL, nb = 0;
    if (ride) {
        order = malloc((n->n_banks + 1) * sizeof *order);
        if (!order) { /* never the table without its banks */
            w_status(w, TA_ERR_NOMEM);
            return;
        }
        nb = ta_ride_bank_order(n, order, n->n_banks);
    }
    w_heading(w, 3, NULL, "Curves");
    w_put(w, m->para.open);
    w_put(w, ride ? "Each curve of the centreline, numbered in its order (as on the plan view and in the ids of the "
                    "fillet locations the audit derives, curveN-SIDE-STATIONm): "
                  : "Each curve of the centreline, numbered in its order: ");
    w_put(w, "the highest speed and load the speed prediction gives over its stations (doc/physics.md section 9, the "
             "fastest end of the speed model; found between samples)");
    if (ride) {
        w_put(w, ", and the bank the nominal ride rides in it: the highest point it reaches on that bank (above the "
                 "floor) and the wall's height there.");
    } else if (t->has_surface) {
        w_put(w, ". These rules do not ride the track surface (their entry angles are stated): the height the nominal "
                 "ride reaches on each bank is in the report under rules with ");
        w_code(w, "entry_angles: computed");
        w_put(w, " and in ");
        w_code(w, "trackaudit ride");
        w_put(w, ".");
    } else {
        w_put(w, ".");
    }
    w_put(w, m->para.close);
    static const doc_column COLS[] = {
        {"curve", DOC_CELL_NUM}, {"direction", DOC_CELL_TEXT}, {"stations (m)", DOC_CELL_NUM},
        {"radius (m)", DOC_CELL_NUM}, {"highest predicted speed (m/s)", DOC_CELL_NUM},
        {"highest load (g)", DOC_CELL_NUM}, {"bank", DOC_CELL_TEXT}, {"highest point on the bank (m)", DOC_CELL_NUM},
        {"at station (m)", DOC_CELL_NUM}, {"wall there (m)", DOC_CELL_NUM},
    };
    m->table(w->out, COLS, ride ? 10 : 6);
    for (size_t i = 0; i < c->n_curves; i++) {
        const ta_curve *cv = &c->curves[i];
        double from = cv->start_m, to = cv->start_m + cv->length_m;
        w_put(w, m->row.open);
        w_cellf(w, DOC_CELL_NUM, "%zu", i + 1);
        w_cell_put(w, DOC_CELL_TEXT, cv->direction == TA_CURVE_LEFT ? "left" : "right");
        w_cellf(w, DOC_CELL_NUM, "%.1f%s%.1f", from, sym(w, DOC_DASH), to);
        w_cellf(w, DOC_CELL_NUM, "%.1f", cv->radius_m);
        const ta_speed_curve_extrema *e = i < p->n_curves ? &p->curves[i] : NULL;
        if (e && e->reached) {
            w_cellf(w, DOC_CELL_NUM, "%.2f", e->max_speed_mps);
            w_cellf(w, DOC_CELL_NUM, "%.2f", e->max_g_load);
        } else {
            w_cell_put(w, DOC_CELL_NUM, "not reached");
            w_empty_cells(w, 1);
        }
        if (ride) {
            long k = ta_ride_curve_bank(n, order, nb, from, to);
            w_cell(w, DOC_CELL_TEXT);
            if (k >= 0)
                w_put(w, ta_side_name(n->banks[k].side));
            else
                w_put(w, from > n->end_station_m ? "not ridden" : "none");
            w_cell_end(w);
            if (k >= 0) {
                const ta_ride_bank *b = &n->banks[k];
                const double v[3] = {b->max_height_m, b->max_height_station_m, b->wall_height_m};
                for (int j = 0; j < 3; j++) {
                    w_cellf(w, DOC_CELL_NUM, j == 1 ? "%.1f" : "%.2f", v[j]);
                }
            } else {
                w_empty_cells(w, 3);
            }
        }
        w_put(w, m->row.close);
    }
    w_put(w, m->table_end);
    free(order);
}

static void doc_tracks(const walk *w0)
{
    const ta_audit_run *run = w0->doc->run;
    const doc_markup *m = w0->m;
    for (size_t i = 0; i < run->n_tracks; i++) {
        walk w = *w0;
        const ta_track_audit *a = &run->tracks[i];
        const ta_track *t = a->track;
        m->heading(w.out, 2, NULL);
        w_text(&w, t->name);
        m->heading_end(w.out, 2);
        w_put(&w, m->para.open);
        w_put(&w, "File ");
        w_literal(&w, t->file);
        if (t->state[0]) {
            w_put(&w, "; state: ");
            w_text(&w, t->state);
        }
        w_put(&w, ".");
        w_put(&w, m->para.close);
        if (t->n_sources) {
            w_put(&w, m->para.open);
            w_put(&w, "Sources named in the track file:");
            w_put(&w, m->para.close);
            w_put(&w, m->list.open);
            for (size_t s = 0; s < t->n_sources; s++)
                w_span(&w, m->item, t->sources[s], true);
            w_put(&w, m->list.close);
        }
        track_speed(&w, i);
        track_ride(&w, i);
        track_curves(&w, i);
        size_t off = ta_doc_section_offset(w.doc, i);
        for (size_t k = 0; k < a->n_findings; k++) {
            w.track = i;
            w.k = k;
            w.number = off + k + 1;
            w.t = t;
            w.f = &a->findings[k];
            w.fig = w.doc->figures ? &w.doc->figures[i][k] : NULL;
            section_block(&w);
        }
    }
}

/* The document, in reading order. */
static void (*const DOC_PARTS[])(const walk *w) = {
    doc_head,
    doc_rules,
    doc_summary,
    doc_tracks,
    doc_trail,
};

ta_status ta_doc_walk_part(FILE *out, const doc_markup *m, const ta_report_doc *doc, ta_doc_part part, size_t track,
                           size_t k)
{
    ta_status st = TA_OK;
    walk w = {out, m, doc, track, k, 0, NULL, NULL, NULL, &st};
    if (part == TA_DOC_PART_RULES)
        doc_rules(&w);
    else if (part == TA_DOC_PART_SPEED)
        track_speed(&w, track);
    else if (part == TA_DOC_PART_RIDE)
        track_ride(&w, track);
    else {
        w.f = &doc->run->tracks[track].findings[k];
        finding_notes(&w);
    }
    return st;
}

ta_status ta_doc_walk(FILE *out, const doc_markup *m, const ta_report_doc *doc)
{
    ta_status st = TA_OK;
    walk w = {out, m, doc, 0, 0, 0, NULL, NULL, NULL, &st};
    for (size_t p = 0; p < sizeof DOC_PARTS / sizeof DOC_PARTS[0]; p++)
        DOC_PARTS[p](&w);
    w_put(&w, m->end);
    return st;
}
