/*
 * audit_text.c - the audit as a terminal table and as Markdown.  Verdicts are
 * words (PASS / FAIL), never colour alone.
 */
#include <math.h>
#include <string.h>

#include "doc_common.h"
#include "ta_document.h"
#include "ta_report.h"
#include "ta_search.h"
#include "ta_solver.h"

static void critical_text(const ta_finding *f, char *buf, size_t len)
{
    if (f->flags & TA_FLAG_SQUARE_CORNER)
        snprintf(buf, len, "-");
    else if (f->has_critical)
        snprintf(buf, len, "%.2f", f->critical_angle_deg);
    else
        snprintf(buf, len, "none<=%.0f", f->critical_search_max_deg);
}

static void flags_text(unsigned flags, char *buf, size_t len)
{
    buf[0] = '\0';
    for (unsigned bit = 1; bit < (1u << TA_FLAG_COUNT); bit <<= 1) {
        if (!(flags & bit))
            continue;
        size_t used = strlen(buf);
        snprintf(buf + used, len - used, "%s%s", used ? " " : "", ta_flag_name((ta_flag)bit));
    }
    if (!buf[0])
        snprintf(buf, len, "-");
}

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
             doc_params_text(geom, sizeof geom, w->shape, w->at.geom, false), crit);
    return 1;
}

static const char *basis_text(ta_speed_basis b)
{
    return b == TA_SPEED_MEASURED_MAX ? "measured maximum" : b == TA_SPEED_DESIGN_MAX ? "design maximum"
                                                                                      : "section speed";
}

static void rules_line(FILE *out, const ta_audit_run *run, const char *bullet)
{
    const ta_rules *r = run->rules;
    fprintf(out, "%srules: %s (%s)\n", bullet, r->name, r->file);
    fprintf(out, "%sspeed: %s x %.3g", bullet, basis_text(r->speed_basis), r->speed_factor);
    if (run->speed_scale != 1.0)
        fprintf(out, " x what-if scale %.3g", run->speed_scale);
    fprintf(out, "; entry angles %.2f-%.2f deg; containment: %s", r->angle_min_deg, r->angle_max_deg,
            r->criterion == TA_CRITERION_ZENITH ? "zenith height vs exit wall" : "none");
    if (r->criterion == TA_CRITERION_ZENITH)
        fprintf(out, ", margin %.2f m, centre-of-mass fraction %.2f", r->margin_m, r->com_fraction);
    fprintf(out, "; inside-wall fillets in bends %s\n", r->bend_fillets_allowed ? "allowed" : "prohibited");
}

void ta_write_audit_text(FILE *out, const ta_audit_run *run)
{
    fprintf(out, "trackaudit %s\n", run->tool_version);
    rules_line(out, run, "");
    for (size_t i = 0; i < run->n_tracks; i++) {
        const ta_track_audit *a = &run->tracks[i];
        fprintf(out, "\n%s (%s)%s%s\n", a->track->name, a->track->file, *a->track->state ? ": " : "",
                a->track->state);
        fprintf(out, "  %-7s %-6s %-22s %7s %9s %9s %7s %8s %8s  %s\n", "verdict", "turn", "section", "speed",
                "critical", "worst h_z", "at", "wall", "needed", "flags");
        fprintf(out, "  %-7s %-6s %-22s %7s %9s %9s %7s %8s %8s\n", "", "", "", "m/s", "deg", "m", "deg", "m",
                "m");
        for (size_t k = 0; k < a->n_findings; k++) {
            const ta_finding *f = &a->findings[k];
            char crit[32], flags[256];
            critical_text(f, crit, sizeof crit);
            flags_text(f->flags, flags, sizeof flags);
            fprintf(out, "  %-7s %-6.6s %-22.22s %7.2f %9s %9.3f %7.2f %8.2f %8.2f  %s\n", f->pass ? "PASS" : "FAIL",
                    f->section->turn, f->section->id, f->speed_mps, crit, f->worst_zenith_height_m,
                    f->worst_angle_deg, f->exit_wall_height_m, f->required_wall_height_m, flags);
            char line[256];
            if (worst_case_text(f, line, sizeof line))
                fprintf(out, "          %s\n", line);
        }
    }
    size_t n, pass, fail;
    ta_audit_totals(run, &n, &pass, &fail);
    fprintf(out, "\nsummary: %zu sections, %zu PASS, %zu FAIL\n", n, pass, fail);
}

/* ------------------------------------------------------------ Markdown */

/* Text from input files: Markdown punctuation backslash-escaped, < > & as
 * entities (no raw HTML gets through), line breaks as spaces, so that it can
 * sit in a table cell, a heading or a list item. */
static void md_text(FILE *out, const char *s)
{
    for (; s && *s; s++) {
        switch (*s) {
        case '<': fputs("&lt;", out); break;
        case '>': fputs("&gt;", out); break;
        case '&': fputs("&amp;", out); break;
        case '\n': case '\r': case '\t': fputc(' ', out); break;
        case '|': case '`': case '*': case '_': case '[': case ']': case '\\': case '#': case '!': case '~':
            fputc('\\', out);
            fputc(*s, out);
            break;
        default:
            fputc((unsigned char)*s < 0x20 ? ' ' : *s, out);
        }
    }
}

static const char *md_verdict(bool pass)
{
    return pass ? "\xE2\x9C\x93 **PASS**" : "\xE2\x9C\x97 **FAIL**"; /* U+2713 check mark, U+2717 ballot x */
}

static void md_flags(FILE *out, unsigned flags)
{
    int any = 0;
    for (unsigned bit = 1; bit < (1u << TA_FLAG_COUNT); bit <<= 1)
        if (flags & bit)
            fprintf(out, "%s`%s`", any++ ? " " : "", ta_flag_name((ta_flag)bit));
    if (!any)
        fputs("none", out);
}

static void md_rules(FILE *out, const ta_audit_run *run)
{
    const ta_rules *r = run->rules;
    fputs("| item | value |\n|---|---|\n| rules | ", out);
    md_text(out, r->name);
    fputs(" (", out);
    md_text(out, r->file);
    fputs(")", out);
    if (r->description[0]) {
        fputs(": ", out);
        md_text(out, r->description);
    }
    fprintf(out, " |\n| audit speed | %s (`%s`) x %.3g", doc_basis_text(r->speed_basis), doc_basis_key(r->speed_basis),
            r->speed_factor);
    if (run->speed_scale != 1.0)
        fprintf(out, " x what-if scale %.3g", run->speed_scale);
    fprintf(out, " |\n| entry-angle envelope | %.2f-%.2f deg |\n", r->angle_min_deg, r->angle_max_deg);
    if (r->criterion == TA_CRITERION_ZENITH)
        fprintf(out, "| containment | zenith height + margin %.2f m must stay below the exit wall; centre-of-mass "
                     "fraction %.2f |\n", r->margin_m, r->com_fraction);
    else
        fputs("| containment | none checked (these rules have no criterion) |\n", out);
    fprintf(out, "| ice friction | mu = %.3g |\n", r->friction_coeff);
    fprintf(out, "| fillets | inside-wall fillets in bends %s", r->bend_fillets_allowed ? "allowed" : "prohibited");
    if (r->has_straight_fillet_radius)
        fprintf(out, "; in straights radius %.3f +- %.3f m", r->straight_fillet_radius_m, r->straight_fillet_tolerance_m);
    fprintf(out, " |\n| minimum tolerances | R +-%.3g m, r +-%.3g m, slope +-%.3g rad, exit wall +-%.3g m, speed "
                 "+-%.3g m/s |\n",
            r->min_tol.turn_radius_m, r->min_tol.fillet_radius_m, r->min_tol.slope_rad, r->min_tol.exit_wall_height_m,
            r->min_tol.speed_mps);
}

static void md_summary(FILE *out, const ta_report_doc *doc)
{
    const ta_audit_run *run = doc->run;
    size_t n, pass, fail;
    ta_audit_totals(run, &n, &pass, &fail);
    fprintf(out, "\n## Summary\n\n**%zu section%s: %zu PASS, %zu FAIL.**\n\n", n, n == 1 ? "" : "s", pass, fail);
    fputs("| # | verdict | track | turn | section | speed (m/s) | critical angle (deg) | worst h_z (m) | at (deg) | "
          "exit wall (m) | wall needed (m) | flags |\n|---:|---|---|---|---|---:|---:|---:|---:|---:|---:|---|\n", out);
    for (size_t i = 0; i < run->n_tracks; i++) {
        const ta_track_audit *a = &run->tracks[i];
        size_t off = ta_doc_section_offset(doc, i);
        for (size_t k = 0; k < a->n_findings; k++) {
            const ta_finding *f = &a->findings[k];
            char crit[32];
            critical_text(f, crit, sizeof crit);
            fprintf(out, "| %zu | %s | ", off + k + 1, md_verdict(f->pass));
            md_text(out, a->track->name);
            fputs(" | ", out);
            md_text(out, f->section->turn);
            fputs(" | ", out);
            md_text(out, f->section->id);
            fprintf(out, " | %.2f | %s | %.3f | %.2f | %.2f | %.2f | ", f->speed_mps, crit, f->worst_zenith_height_m,
                    f->worst_angle_deg, f->exit_wall_height_m, f->required_wall_height_m);
            md_flags(out, f->flags);
            fputs(" |\n", out);
        }
    }
}

static void md_results(FILE *out, const ta_finding *f, const ta_rules *r)
{
    fputs("\n#### Results\n\n", out);
    if (f->flags & TA_FLAG_SQUARE_CORNER) {
        fprintf(out, "- fillet: none (square corner): nothing is launched; the wall's impulse is horizontal\n"
                     "- lateral impact speed: %.2f m/s at %.2f deg, the envelope's largest angle\n"
                     "- equivalent fall height: %.2f m\n",
                f->lateral_impact_speed_mps, r->angle_max_deg, f->impact_fall_height_m);
    } else {
        const ta_sim_result *w = &f->worst;
        fprintf(out, "- speed simulated: %.2f m/s (%.1f km/h)\n", f->speed_mps, f->speed_mps * 3.6);
        if (f->has_critical)
            fprintf(out, "- critical angle: %.2f deg: the smallest entry angle whose zenith + margin reaches the %.2f m "
                         "exit wall\n", f->critical_angle_deg, f->exit_wall_height_m);
        else
            fprintf(out, "- critical angle: none up to %.0f deg: the exit wall is never reached\n",
                    f->critical_search_max_deg);
        fprintf(out, "- worst in the envelope: h_z %.3f m at %.2f deg (%s, contact %.1f ms, vertical launch speed "
                     "%.2f m/s, zenith after %.2f s and %.1f m)\n",
                f->worst_zenith_height_m, f->worst_angle_deg, doc_event_text(w->event), 1e3 * w->contact_time_s,
                w->launch_vertical_speed_mps, w->time_to_zenith_s, w->distance_to_zenith_m);
        fprintf(out, "- normal force: %.1f kN at first contact, %.1f kN at release\n", 1e-3 * w->normal_force_entry_N,
                1e-3 * w->normal_force_release_N);
    }
    fprintf(out, "%s%.2f m%s (exit wall %.2f m, margin %+.3f m", "- wall needed: ", f->required_wall_height_m,
            f->worst_case.computed ? " over the tolerances" : "", f->exit_wall_height_m, f->containment_margin_m);
    if (f->worst_case.computed)
        fprintf(out, "; at the nominal values %.2f m", f->nominal_required_wall_height_m);
    fputs(")\n", out);
    const ta_worst_case *wc = &f->worst_case;
    if (wc->computed) {
        char geom[160];
        fprintf(out, "- worst case over the tolerances: h_z %.3f m against the exit wall at its lowest, %.2f m "
                     "(margin %+.3f m), at %.2f deg, %.2f m/s, %s; ",
                wc->zenith_height_m, wc->at.exit_wall_height_m, wc->margin_m, wc->at.angle_deg, wc->at.speed_mps,
                doc_params_text(geom, sizeof geom, wc->shape, wc->at.geom, true));
        if (wc->has_critical)
            fprintf(out, "smallest critical angle found %.2f deg", wc->critical_angle_deg);
        else
            fprintf(out, "no critical angle up to %.0f deg", f->critical_search_max_deg);
        fprintf(out, " (%d parameters varied)\n", wc->dimensions);
    } else if (!(f->flags & TA_FLAG_SQUARE_CORNER)) {
        fputs("- worst case over the tolerances: no tolerances: the nominal result is the worst case\n", out);
    }
    fprintf(out, "- simulations: %ld\n", f->simulations);
}

static void md_inputs(FILE *out, const ta_track *t, const ta_finding *f, const ta_audit_run *run)
{
    const ta_section *s = f->section;
    const ta_rules *r = run->rules;
    fputs("\n#### Inputs\n\n| input | value | tolerance used | track | rules minimum | source |\n"
          "|---|---:|---:|---:|---:|---|\n", out);
    struct {
        const char *name, *unit;
        double value, used, section, rules;
        int d;
    } rows[] = {
        {"turn radius R", "m", s->turn_radius_m, f->tol.turn_radius_m, s->tol.turn_radius_m, r->min_tol.turn_radius_m, 2},
        {"fillet radius r", "m", s->fillet_radius_m, f->tol.fillet_radius_m, s->tol.fillet_radius_m,
         r->min_tol.fillet_radius_m, 3},
        {"floor slope beta", "rad", s->slope_rad, f->tol.slope_rad, s->tol.slope_rad, r->min_tol.slope_rad, 3},
        {"exit wall height h\\_w", "m", s->exit_wall_height_m, f->tol.exit_wall_height_m, s->tol.exit_wall_height_m,
         r->min_tol.exit_wall_height_m, 2},
    };
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        fprintf(out, "| %s | %.*f %s | +-%.*f %s | +-%.*f | +-%.*f | ", rows[i].name, rows[i].d, rows[i].value,
                rows[i].unit, rows[i].d, rows[i].used, rows[i].unit, rows[i].d, rows[i].section, rows[i].d,
                rows[i].rules);
        md_text(out, t->file);
        fprintf(out, ":%d:%d, section ", s->line, s->col);
        md_text(out, s->id);
        fputs(" |\n", out);
    }
    fprintf(out, "| audit speed s0 | %.2f m/s | +-%.2f m/s | +-%.2f | +-%.2f | %s (`%s` of ", f->speed_mps,
            f->tol.speed_mps, s->tol.speed_mps, r->min_tol.speed_mps, doc_basis_text(r->speed_basis),
            doc_basis_key(r->speed_basis));
    md_text(out, t->file);
    fprintf(out, ") x %.3g (rules)", r->speed_factor);
    if (run->speed_scale != 1.0)
        fprintf(out, " x what-if %.3g", run->speed_scale);
    fprintf(out, " |\n| inside wall of a bend | %s | | | | ", s->in_bend ? "yes" : "no (straight)");
    md_text(out, t->file);
    fprintf(out, ":%d:%d |\n", s->line, s->col);
    if (s->has_exit_wall_distance)
        fprintf(out, "| exit wall distance d | %.1f m | | | | information (the verdict uses the zenith height) |\n",
                s->exit_wall_distance_m);
    if (s->has_speed && r->speed_basis != TA_SPEED_SECTION)
        fprintf(out, "| section speed | %.2f m/s | | | | information (the rules take the %s) |\n", s->speed_mps,
                doc_basis_text(r->speed_basis));
}

static void md_todo(FILE *out, const ta_finding *f, const ta_section_figures *fig)
{
    fputs("\n#### Flags and what to do\n\n", out);
    if (!f->flags) {
        fputs("No flags: nothing to do.\n", out);
        return;
    }
    for (unsigned bit = 1; bit < (1u << TA_FLAG_COUNT); bit <<= 1) {
        if (!(f->flags & bit))
            continue;
        fprintf(out, "- `%s`: ", ta_flag_name((ta_flag)bit));
        doc_flag_advice(out, f, fig, (ta_flag)bit, "**", "**");
        fputc('\n', out);
    }
}

static void md_trail(FILE *out, const ta_report_doc *doc)
{
    const ta_audit_trail *t = doc->trail;
    const ta_audit_run *run = doc->run;
    fputs("\n## Audit trail\n\n| item | value |\n|---|---|\n| tool | trackaudit ", out);
    md_text(out, run->tool_version);
    fputs(" |\n| date (UTC) | ", out);
    md_text(out, t->date_utc);
    fputs(" |\n| rules file | ", out);
    md_text(out, t->rules.path);
    fprintf(out, ", SHA-256 `%s` |\n", t->rules.sha256);
    for (size_t i = 0; i < run->n_tracks; i++) {
        fputs("| track file | ", out);
        md_text(out, t->tracks[i].path);
        fprintf(out, ", SHA-256 `%s` |\n", t->tracks[i].sha256);
    }
    fprintf(out, "| contact phase | %s; rtol %.3g, atol %.3g, at most %ld steps and %.3g s per contact |\n",
            TA_SIM_METHOD, t->sim.rel_tol, t->sim.abs_tol, t->sim.max_steps, t->sim.max_time_s);
    fprintf(out, "| critical angle | scan every %.3g deg up to %.0f deg (or the envelope's top if higher), then %s "
                 "inside the first bracket to x tolerance %.3g deg (at most %d evaluations), checked against the "
                 "threshold, bisection on the bracket where the check fails |\n", TA_SCAN_STEP_DEG, TA_CRITICAL_MAX_DEG,
            TA_CRITICAL_METHOD, TA_ANGLE_XTOL_DEG, TA_CRITICAL_MAX_EVALS);
    fprintf(out, "| worst angle in the envelope | scan every %.3g deg, then %s polish around the best cell to x "
                 "tolerance %.3g deg (at most %d evaluations) |\n", TA_SCAN_STEP_DEG, TA_ENVELOPE_METHOD,
            TA_ANGLE_XTOL_DEG, TA_ENVELOPE_MAX_EVALS);
    fprintf(out, "| worst case over the tolerances | every corner of the box, %s (%d evaluations), %s polish (%d "
                 "evaluations), relative x tolerance %.3g |\n", TA_WC_GLOBAL_METHOD, TA_WC_DIRECT_EVALS,
            TA_WC_POLISH_METHOD, TA_WC_POLISH_EVALS, TA_WC_XTOL_REL);
    fprintf(out, "| figures | h\\_z at %d angles; %d samples over the contact at the worst angle; reference angle %g "
                 "deg |\n", TA_FIG_SWEEP_POINTS, TA_FIG_HISTORY_SAMPLES, TA_FIG_REFERENCE_ANGLE_DEG);
}

void ta_write_audit_md_doc(FILE *out, const ta_report_doc *doc)
{
    const ta_audit_run *run = doc->run;
    fputs("# trackaudit report\n\nLaunch by the inside-wall fillet (Hubbard, \"Luge Track Safety\"): each fillet "
          "location is simulated over the rules' entry-angle envelope and its flight compared with the exit wall.\n\n",
          out);
    md_rules(out, run);
    md_summary(out, doc);
    for (size_t i = 0; i < run->n_tracks; i++) {
        const ta_track_audit *a = &run->tracks[i];
        const ta_track *t = a->track;
        fputs("\n## ", out);
        md_text(out, t->name);
        fputs("\n\nFile ", out);
        md_text(out, t->file);
        if (t->state[0]) {
            fputs("; state: ", out);
            md_text(out, t->state);
        }
        fputs(".\n", out);
        if (t->n_sources) {
            fputs("\nSources named in the track file:\n\n", out);
            for (size_t s = 0; s < t->n_sources; s++) {
                fputs("- ", out);
                md_text(out, t->sources[s]);
                fputc('\n', out);
            }
        }
        size_t off = ta_doc_section_offset(doc, i);
        for (size_t k = 0; k < a->n_findings; k++) {
            const ta_finding *f = &a->findings[k];
            const ta_section_figures *fig = doc->figures ? &doc->figures[i][k] : NULL;
            fprintf(out, "\n### %zu. Turn ", off + k + 1);
            md_text(out, f->section->turn);
            fputs(", section ", out);
            md_text(out, f->section->id);
            fprintf(out, ": %s\n", md_verdict(f->pass));
            md_results(out, f, run->rules);
            if (fig && fig->available && doc->figure_base) {
                fputs("\n#### Figures\n", out);
                for (int kind = 0; kind < TA_FIG_KIND_COUNT; kind++) {
                    char name[256];
                    if (ta_figure_file_name(name, sizeof name, doc->figure_base, off + k + 1, f->section->id,
                                            (ta_fig_kind)kind) != 0)
                        continue;
                    fprintf(out, "\n![%s](%s)\n\n*%s*\n", ta_fig_kind_name((ta_fig_kind)kind), name,
                            doc_figure_caption((ta_fig_kind)kind));
                }
            } else if (fig && fig->available) {
                fputs("\n(Figures are written beside the report when it goes to a file.)\n", out);
            }
            md_inputs(out, t, f, run);
            md_todo(out, f, fig);
        }
    }
    if (doc->trail)
        md_trail(out, doc);
}

void ta_write_audit_md(FILE *out, const ta_audit_run *run)
{
    ta_report_doc doc = {run, NULL, NULL, NULL};
    ta_write_audit_md_doc(out, &doc);
}
