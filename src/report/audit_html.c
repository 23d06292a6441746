/*
 * audit_html.c - the audit as one self-contained HTML file (issue 5): inline
 * CSS and SVG, no scripts, no fonts or images fetched, printable.
 *
 * Order: summary table (one row per section), then per track its sections
 * (results, figures, inputs with sources and tolerances, flags and what to do),
 * then the audit trail.  Verdicts are a word and a symbol, never colour alone.
 * Every text from an input file goes through ta_xml_text.
 */
#include <string.h>

#include "doc_common.h"
#include "svg_plot.h"
#include "ta_search.h"
#include "ta_solver.h"

static const char CSS[] =
    "body{font-family:\"DejaVu Sans\",\"Liberation Sans\",Arial,Helvetica,sans-serif;color:#111;background:#fff;"
    "max-width:1320px;margin:0 auto;padding:16px 24px;line-height:1.4;font-size:15px}\n"
    "h1{font-size:26px;margin:8px 0}h2{font-size:21px;margin-top:28px;border-bottom:2px solid #111}"
    "h3{font-size:18px;margin:22px 0 8px}h4{font-size:15px;margin:14px 0 6px}\n"
    "table{border-collapse:collapse;margin:6px 0 12px}th,td{border:1px solid #999;padding:3px 7px;"
    "text-align:left;vertical-align:top}th{background:#eee}td.n{text-align:right;white-space:nowrap}"
    "td code{overflow-wrap:anywhere}\n"
    "code,.hash{font-family:\"DejaVu Sans Mono\",\"Liberation Mono\",monospace;font-size:13px}.hash{word-break:break-all}\n"
    ".v{font-weight:bold;white-space:nowrap;padding:1px 6px;border:2px solid;border-radius:4px}\n"
    ".v svg{vertical-align:-2px;margin-right:3px}\n"
    ".v.pass{color:#005a32;background:#e5f5ec;border-color:#005a32}"
    ".v.fail{color:#8b1a00;background:#fdeae4;border-color:#8b1a00}\n"
    ".figs{display:grid;grid-template-columns:repeat(auto-fill,minmax(600px,1fr));gap:12px}\n"
    "figure{margin:0;break-inside:avoid;page-break-inside:avoid}figure svg{max-width:100%;height:auto}"
    "figcaption{font-size:13px;color:#333;margin-top:2px}\n"
    "section.finding{border-top:1px solid #999;margin-top:18px}\n"
    ".note{color:#333;font-size:0.93em}\n"
    "@page{size:A4;margin:14mm}\n"
    "@media print{body{max-width:none;padding:0;font-size:10pt}table{font-size:8pt}th,td{padding:2px 4px}"
    "td code{font-size:7.5pt}.figs{display:block}"
    "figure{margin-bottom:8px}section.finding{break-before:page;page-break-before:always}"
    "a{color:inherit;text-decoration:none}th{background:#eee!important;-webkit-print-color-adjust:exact;"
    "print-color-adjust:exact}.v{-webkit-print-color-adjust:exact;print-color-adjust:exact}}\n";

#define esc ta_xml_text

static void verdict(FILE *out, bool pass)
{
    if (pass)
        fputs("<span class=\"v pass\"><svg width=\"14\" height=\"14\" viewBox=\"0 0 16 16\" aria-hidden=\"true\">"
              "<path d=\"M2.5 8.5l3.5 3.5 7.5-8\" fill=\"none\" stroke=\"currentColor\" stroke-width=\"2.6\"/>"
              "</svg>PASS</span>", out);
    else
        fputs("<span class=\"v fail\"><svg width=\"14\" height=\"14\" viewBox=\"0 0 16 16\" aria-hidden=\"true\">"
              "<path d=\"M3.5 3.5l9 9M12.5 3.5l-9 9\" fill=\"none\" stroke=\"currentColor\" stroke-width=\"2.6\"/>"
              "</svg>FAIL</span>", out);
}

static void flag_names(FILE *out, unsigned flags)
{
    int any = 0;
    for (unsigned bit = 1; bit < (1u << TA_FLAG_COUNT); bit <<= 1)
        if (flags & bit)
            fprintf(out, "%s<code>%s</code>", any++ ? " " : "", ta_flag_name((ta_flag)bit));
    if (!any)
        fputs("none", out);
}

static void critical_cell(FILE *out, const ta_finding *f)
{
    if (f->flags & TA_FLAG_SQUARE_CORNER)
        fputs("no fillet", out);
    else if (f->has_critical)
        fprintf(out, "%.2f", f->critical_angle_deg);
    else
        fprintf(out, "none up to %.0f", f->critical_search_max_deg);
}

/* ------------------------------------------------------------ header */

static void rules_block(FILE *out, const ta_audit_run *run)
{
    const ta_rules *r = run->rules;
    fputs("<table>\n<tr><th>rules</th><td>", out);
    esc(out, r->name);
    fputs(" (<code>", out);
    esc(out, r->file);
    fputs("</code>)", out);
    if (r->description[0]) {
        fputs("<br><span class=\"note\">", out);
        esc(out, r->description);
        fputs("</span>", out);
    }
    fprintf(out, "</td></tr>\n<tr><th>audit speed</th><td>%s (<code>%s</code>) &#215; %.3g", doc_basis_text(r->speed_basis),
            doc_basis_key(r->speed_basis), r->speed_factor);
    if (run->speed_scale != 1.0)
        fprintf(out, " &#215; what-if scale %.3g", run->speed_scale);
    fprintf(out, "</td></tr>\n<tr><th>entry-angle envelope</th><td>%.2f&#8211;%.2f deg</td></tr>\n", r->angle_min_deg,
            r->angle_max_deg);
    if (r->criterion == TA_CRITERION_ZENITH)
        fprintf(out, "<tr><th>containment</th><td>zenith height + margin %.2f m must stay below the exit wall; "
                     "centre-of-mass fraction %.2f</td></tr>\n", r->margin_m, r->com_fraction);
    else
        fputs("<tr><th>containment</th><td>none checked (these rules have no criterion)</td></tr>\n", out);
    fprintf(out, "<tr><th>ice friction</th><td>&#956; = %.3g</td></tr>\n", r->friction_coeff);
    fprintf(out, "<tr><th>fillets</th><td>inside-wall fillets in bends %s", r->bend_fillets_allowed ? "allowed" : "prohibited");
    if (r->has_straight_fillet_radius)
        fprintf(out, "; in straights radius %.3f &#177; %.3f m", r->straight_fillet_radius_m,
                r->straight_fillet_tolerance_m);
    fputs("</td></tr>\n", out);
    fprintf(out, "<tr><th>minimum tolerances</th><td>R &#177;%.3g m, r &#177;%.3g m, slope &#177;%.3g rad, exit wall "
                 "&#177;%.3g m, speed &#177;%.3g m/s</td></tr>\n</table>\n",
            r->min_tol.turn_radius_m, r->min_tol.fillet_radius_m, r->min_tol.slope_rad, r->min_tol.exit_wall_height_m,
            r->min_tol.speed_mps);
}

static void summary(FILE *out, const ta_report_doc *doc)
{
    const ta_audit_run *run = doc->run;
    size_t n, pass, fail;
    ta_audit_totals(run, &n, &pass, &fail);
    fprintf(out, "<h2 id=\"summary\">Summary</h2>\n<p><strong>%zu section%s: %zu PASS, %zu FAIL.</strong></p>\n", n,
            n == 1 ? "" : "s", pass, fail);
    fputs("<table>\n<tr><th>#</th><th>verdict</th><th>track</th><th>turn</th><th>section</th>"
          "<th>speed (m/s)</th><th>critical angle (deg)</th><th>worst h_z (m)</th><th>at (deg)</th>"
          "<th>exit wall (m)</th><th>wall needed (m)</th><th>flags</th></tr>\n", out);
    for (size_t i = 0; i < run->n_tracks; i++) {
        const ta_track_audit *a = &run->tracks[i];
        size_t off = ta_doc_section_offset(doc, i);
        for (size_t k = 0; k < a->n_findings; k++) {
            const ta_finding *f = &a->findings[k];
            fprintf(out, "<tr><td class=\"n\"><a href=\"#s%zu\">%zu</a></td><td>", off + k + 1, off + k + 1);
            verdict(out, f->pass);
            fputs("</td><td>", out);
            esc(out, a->track->name);
            fputs("</td><td>", out);
            esc(out, f->section->turn);
            fprintf(out, "</td><td><a href=\"#s%zu\">", off + k + 1);
            esc(out, f->section->id);
            fprintf(out, "</a></td><td class=\"n\">%.2f</td><td class=\"n\">", f->speed_mps);
            critical_cell(out, f);
            fprintf(out, "</td><td class=\"n\">%.3f</td><td class=\"n\">%.2f</td><td class=\"n\">%.2f</td>"
                         "<td class=\"n\">%.2f</td><td>", f->worst_zenith_height_m, f->worst_angle_deg,
                    f->exit_wall_height_m, f->required_wall_height_m);
            flag_names(out, f->flags);
            fputs("</td></tr>\n", out);
        }
    }
    fputs("</table>\n", out);
}

/* ----------------------------------------------------------- sections */

static void results(FILE *out, const ta_finding *f, const ta_rules *r)
{
    fputs("<h4>Results</h4>\n<table>\n", out);
    if (f->flags & TA_FLAG_SQUARE_CORNER) {
        fprintf(out, "<tr><th>fillet</th><td>none (square corner): nothing is launched; the wall's impulse is "
                     "horizontal</td></tr>\n<tr><th>lateral impact speed</th><td>%.2f m/s at %.2f deg, the "
                     "envelope's largest angle</td></tr>\n<tr><th>equivalent fall height</th><td>%.2f m</td></tr>\n",
                f->lateral_impact_speed_mps, r->angle_max_deg, f->impact_fall_height_m);
    } else {
        const ta_sim_result *w = &f->worst;
        fprintf(out, "<tr><th>speed simulated</th><td>%.2f m/s (%.1f km/h)</td></tr>\n", f->speed_mps, f->speed_mps * 3.6);
        fputs("<tr><th>critical angle</th><td>", out);
        if (f->has_critical)
            fprintf(out, "%.2f deg: the smallest entry angle whose zenith + margin reaches the %.2f m exit wall",
                    f->critical_angle_deg, f->exit_wall_height_m);
        else
            fprintf(out, "none up to %.0f deg: the exit wall is never reached", f->critical_search_max_deg);
        fputs("</td></tr>\n", out);
        fprintf(out, "<tr><th>worst in the envelope</th><td>h_z %.3f m at %.2f deg (%s, contact %.1f ms, vertical "
                     "launch speed %.2f m/s, zenith after %.2f s and %.1f m)</td></tr>\n",
                f->worst_zenith_height_m, f->worst_angle_deg, doc_event_text(w->event), 1e3 * w->contact_time_s,
                w->launch_vertical_speed_mps, w->time_to_zenith_s, w->distance_to_zenith_m);
        fprintf(out, "<tr><th>normal force</th><td>%.1f kN at first contact, %.1f kN at release</td></tr>\n",
                1e-3 * w->normal_force_entry_N, 1e-3 * w->normal_force_release_N);
    }
    fprintf(out, "%s%.2f m%s (exit wall %.2f m, margin %+.3f m", "<tr><th>wall needed</th><td>", f->required_wall_height_m,
            f->worst_case.computed ? " over the tolerances" : "", f->exit_wall_height_m, f->containment_margin_m);
    if (f->worst_case.computed)
        fprintf(out, "; at the nominal values %.2f m", f->nominal_required_wall_height_m);
    fputs(")</td></tr>\n", out);
    const ta_worst_case *wc = &f->worst_case;
    if (wc->computed) {
        char geom[160];
        fprintf(out, "<tr><th>worst case over the tolerances</th><td>h_z %.3f m against the exit wall at its lowest, "
                     "%.2f m (margin %+.3f m), at %.2f deg, %.2f m/s, %s; ",
                wc->zenith_height_m, wc->at.exit_wall_height_m, wc->margin_m, wc->at.angle_deg, wc->at.speed_mps,
                doc_params_text(geom, sizeof geom, wc->shape, wc->at.geom, true));
        if (wc->has_critical)
            fprintf(out, "smallest critical angle found %.2f deg", wc->critical_angle_deg);
        else
            fprintf(out, "no critical angle up to %.0f deg", f->critical_search_max_deg);
        fprintf(out, " (%d parameters varied)</td></tr>\n", wc->dimensions);
    } else if (!(f->flags & TA_FLAG_SQUARE_CORNER)) {
        fputs("<tr><th>worst case over the tolerances</th><td>no tolerances: the nominal result is the worst "
              "case</td></tr>\n", out);
    }
    fprintf(out, "<tr><th>simulations</th><td>%ld</td></tr>\n</table>\n", f->simulations);
}

static void tol_cells(FILE *out, double used, double section, double rules, const char *unit, int d)
{
    fprintf(out, "<td class=\"n\">&#177;%.*f %s</td><td class=\"n\">&#177;%.*f</td><td class=\"n\">&#177;%.*f</td>",
            d, used, unit, d, section, d, rules);
}

static void inputs(FILE *out, const ta_track *t, const ta_finding *f, const ta_audit_run *run)
{
    const ta_section *s = f->section;
    const ta_rules *r = run->rules;
    fputs("<h4>Inputs</h4>\n<table>\n<tr><th>input</th><th>value</th><th>tolerance used</th>"
          "<th>track</th><th>rules minimum</th><th>source</th></tr>\n", out);
    char where[64];
    snprintf(where, sizeof where, ":%d:%d", s->line, s->col);
    struct {
        const char *name, *unit;
        double value, used, section, rules;
        int d;
    } rows[] = {
        {"turn radius R", "m", s->turn_radius_m, f->tol.turn_radius_m, s->tol.turn_radius_m, r->min_tol.turn_radius_m, 2},
        {"fillet radius r", "m", s->fillet_radius_m, f->tol.fillet_radius_m, s->tol.fillet_radius_m,
         r->min_tol.fillet_radius_m, 3},
        {"floor slope &#946;", "rad", s->slope_rad, f->tol.slope_rad, s->tol.slope_rad, r->min_tol.slope_rad, 3},
        {"exit wall height h_w", "m", s->exit_wall_height_m, f->tol.exit_wall_height_m, s->tol.exit_wall_height_m,
         r->min_tol.exit_wall_height_m, 2},
    };
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        fprintf(out, "<tr><td>%s</td><td class=\"n\">%.*f %s</td>", rows[i].name, rows[i].d, rows[i].value, rows[i].unit);
        tol_cells(out, rows[i].used, rows[i].section, rows[i].rules, rows[i].unit, rows[i].d);
        fputs("<td><code>", out);
        esc(out, t->file);
        fprintf(out, "%s</code>, section <code>", where);
        esc(out, s->id);
        fputs("</code></td></tr>\n", out);
    }
    fprintf(out, "<tr><td>audit speed s<sub>0</sub></td><td class=\"n\">%.2f m/s</td>", f->speed_mps);
    tol_cells(out, f->tol.speed_mps, s->tol.speed_mps, r->min_tol.speed_mps, "m/s", 2);
    fprintf(out, "<td>%s (<code>%s</code>", doc_basis_text(r->speed_basis), doc_basis_key(r->speed_basis));
    fputs(" of <code>", out);
    esc(out, t->file);
    fprintf(out, "</code>) &#215; %.3g (rules)", r->speed_factor);
    if (run->speed_scale != 1.0)
        fprintf(out, " &#215; what-if %.3g", run->speed_scale);
    fputs("</td></tr>\n", out);
    fprintf(out, "<tr><td>inside wall of a bend</td><td>%s</td><td></td><td></td><td></td><td><code>", s->in_bend ? "yes" : "no (straight)");
    esc(out, t->file);
    fprintf(out, "%s</code></td></tr>\n", where);
    if (s->has_exit_wall_distance) {
        fprintf(out, "<tr><td>exit wall distance d</td><td class=\"n\">%.1f m</td><td></td><td></td><td></td>"
                     "<td>information (the verdict uses the zenith height)</td></tr>\n", s->exit_wall_distance_m);
    }
    if (s->has_speed && r->speed_basis != TA_SPEED_SECTION)
        fprintf(out, "<tr><td>section speed</td><td class=\"n\">%.2f m/s</td><td></td><td></td><td></td>"
                     "<td>information (the rules take the %s)</td></tr>\n", s->speed_mps, doc_basis_text(r->speed_basis));
    fputs("</table>\n", out);
}

static void todo(FILE *out, const ta_finding *f, const ta_section_figures *fig)
{
    fputs("<h4>Flags and what to do</h4>\n", out);
    if (!f->flags) {
        fputs("<p>No flags: nothing to do.</p>\n", out);
        return;
    }
    fputs("<ul>\n", out);
    for (unsigned bit = 1; bit < (1u << TA_FLAG_COUNT); bit <<= 1) {
        if (!(f->flags & bit))
            continue;
        fprintf(out, "<li><code>%s</code>: ", ta_flag_name((ta_flag)bit));
        doc_flag_advice(out, f, fig, (ta_flag)bit, "<strong>", "</strong>");
        fputs("</li>\n", out);
    }
    fputs("</ul>\n", out);
}

static void section_html(FILE *out, const ta_report_doc *doc, size_t i, size_t k)
{
    const ta_audit_run *run = doc->run;
    const ta_track_audit *a = &run->tracks[i];
    const ta_finding *f = &a->findings[k];
    const ta_section_figures *fig = doc->figures ? &doc->figures[i][k] : NULL;
    size_t number = ta_doc_section_offset(doc, i) + k + 1;
    fprintf(out, "<section class=\"finding\" id=\"s%zu\">\n<h3>%zu. Turn ", number, number);
    esc(out, f->section->turn);
    fputs(", section ", out);
    esc(out, f->section->id);
    fputs(" ", out);
    verdict(out, f->pass);
    fputs("</h3>\n", out);
    results(out, f, run->rules);
    if (fig && fig->available) {
        fputs("<h4>Figures</h4>\n<div class=\"figs\">\n", out);
        for (int kind = 0; kind < TA_FIG_KIND_COUNT; kind++) {
            fputs("<figure>\n", out);
            doc_figure(out, fig, f, number, (ta_fig_kind)kind, false);
            fprintf(out, "<figcaption>%s</figcaption>\n</figure>\n", doc_figure_caption((ta_fig_kind)kind));
        }
        fputs("</div>\n", out);
    }
    inputs(out, a->track, f, run);
    todo(out, f, fig);
    fputs("</section>\n", out);
}

/* -------------------------------------------------------------- trail */

static void trail(FILE *out, const ta_report_doc *doc)
{
    const ta_audit_trail *t = doc->trail;
    const ta_audit_run *run = doc->run;
    fputs("<h2 id=\"trail\">Audit trail</h2>\n<table>\n", out);
    fputs("<tr><th>tool</th><td>trackaudit ", out);
    esc(out, run->tool_version);
    fputs("</td></tr>\n<tr><th>date (UTC)</th><td>", out);
    esc(out, t->date_utc);
    fputs("</td></tr>\n<tr><th>rules file</th><td><code>", out);
    esc(out, t->rules.path);
    fprintf(out, "</code><br>SHA-256 <span class=\"hash\">%s</span></td></tr>\n", t->rules.sha256);
    for (size_t i = 0; i < run->n_tracks; i++) {
        fputs("<tr><th>track file</th><td><code>", out);
        esc(out, t->tracks[i].path);
        fprintf(out, "</code><br>SHA-256 <span class=\"hash\">%s</span></td></tr>\n", t->tracks[i].sha256);
    }
    fprintf(out, "<tr><th>contact phase</th><td>%s; rtol %.3g, atol %.3g, at most %ld steps and %.3g s per contact"
                 "</td></tr>\n", TA_SIM_METHOD, t->sim.rel_tol, t->sim.abs_tol, t->sim.max_steps, t->sim.max_time_s);
    fprintf(out, "<tr><th>critical angle</th><td>scan every %.3g deg up to %.0f deg (or the envelope's top if higher), "
                 "then %s inside the first bracket to x tolerance %.3g deg (at most %d evaluations), checked "
                 "against the threshold, bisection on the bracket where the check fails</td></tr>\n", TA_SCAN_STEP_DEG,
            TA_CRITICAL_MAX_DEG, TA_CRITICAL_METHOD, TA_ANGLE_XTOL_DEG, TA_CRITICAL_MAX_EVALS);
    fprintf(out, "<tr><th>worst angle in the envelope</th><td>scan every %.3g deg, then %s polish around the best "
                 "cell to x tolerance %.3g deg (at most %d evaluations)</td></tr>\n", TA_SCAN_STEP_DEG,
            TA_ENVELOPE_METHOD, TA_ANGLE_XTOL_DEG, TA_ENVELOPE_MAX_EVALS);
    fprintf(out, "<tr><th>worst case over the tolerances</th><td>every corner of the box, %s (%d evaluations), "
                 "%s polish (%d evaluations), relative x tolerance %.3g</td></tr>\n", TA_WC_GLOBAL_METHOD,
            TA_WC_DIRECT_EVALS, TA_WC_POLISH_METHOD, TA_WC_POLISH_EVALS, TA_WC_XTOL_REL);
    fprintf(out, "<tr><th>figures</th><td>h_z at %d angles; %d samples over the contact at the worst angle; "
                 "reference angle %g deg</td></tr>\n", TA_FIG_SWEEP_POINTS, TA_FIG_HISTORY_SAMPLES,
            TA_FIG_REFERENCE_ANGLE_DEG);
    fputs("</table>\n", out);
}

/* ------------------------------------------------------------ document */

void ta_write_audit_html(FILE *out, const ta_report_doc *doc)
{
    const ta_audit_run *run = doc->run;
    fputs("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
          "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>trackaudit report: ", out);
    for (size_t i = 0; i < run->n_tracks; i++) {
        if (i)
            fputs("; ", out);
        esc(out, run->tracks[i].track->name);
    }
    fprintf(out, "</title>\n<style>\n%s</style>\n</head>\n<body>\n", CSS);
    fputs("<h1>trackaudit report</h1>\n<p class=\"note\">Launch by the inside-wall fillet (Hubbard, &#8220;Luge "
          "Track Safety&#8221;): each fillet location is simulated over the rules' entry-angle envelope and its "
          "flight compared with the exit wall.</p>\n", out);
    rules_block(out, run);
    summary(out, doc);
    for (size_t i = 0; i < run->n_tracks; i++) {
        const ta_track *t = run->tracks[i].track;
        fputs("<h2>", out);
        esc(out, t->name);
        fputs("</h2>\n<p>File <code>", out);
        esc(out, t->file);
        fputs("</code>", out);
        if (t->state[0]) {
            fputs("; state: ", out);
            esc(out, t->state);
        }
        fputs(".</p>\n", out);
        if (t->n_sources) {
            fputs("<p>Sources named in the track file:</p>\n<ul>\n", out);
            for (size_t s = 0; s < t->n_sources; s++) {
                fputs("<li>", out);
                esc(out, t->sources[s]);
                fputs("</li>\n", out);
            }
            fputs("</ul>\n", out);
        }
        for (size_t k = 0; k < run->tracks[i].n_findings; k++)
            section_html(out, doc, i, k);
    }
    if (doc->trail)
        trail(out, doc);
    fputs("</body>\n</html>\n", out);
}
