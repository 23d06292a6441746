/*
 * doc_common.c - figures and wording shared by the HTML and Markdown reports.
 *
 * The four figures of a section (ta_figures.h has the data):
 *   zenith  h_z against the entry angle, exit wall, envelope, critical angle (Fig. 6c)
 *   force   normal force against time over the contact at the worst angle (Fig. 4)
 *   vspeed  vertical speed against time, same run (Fig. 4)
 *   path    height above the floor and distance across, against distance along track (Fig. 5)
 */
#include <ctype.h>
#include <string.h>

#include "doc_common.h"
#include "svg_plot.h"

static const char *const KIND_NAME[TA_FIG_KIND_COUNT] = {"zenith", "force", "vspeed", "path"};

const char *ta_fig_kind_name(ta_fig_kind k)
{
    return k < TA_FIG_KIND_COUNT ? KIND_NAME[k] : "unknown";
}

const char *doc_figure_caption(ta_fig_kind kind)
{
    switch (kind) {
    case TA_FIG_ZENITH:
        return "Zenith height of the flight against the entry angle, with the exit wall, the rules' entry-angle "
               "envelope and the critical angle (cf. the paper's Fig. 6c).";
    case TA_FIG_FORCE:
        return "Normal force of the ice on the runner during the contact at the envelope's worst angle "
               "(cf. the paper's Fig. 4).";
    case TA_FIG_VSPEED:
        return "Speed off the floor during the same contact (the vertical speed on a level floor); its value at "
               "release sets the flight (cf. the paper's Fig. 4).";
    case TA_FIG_PATH:
        return "Path up the fillet in the same contact: height above the floor and distance across from the "
               "fillet's toe, against distance along the track (a projection of the paper's Fig. 5).";
    case TA_FIG_KIND_COUNT: break;
    }
    return "";
}

const char *doc_params_text(char *buf, size_t len, const ta_shape *shape, const double *geom, bool all_units)
{
    size_t used = 0;
    buf[0] = '\0';
    for (int i = 0; shape && i < shape->n_params && used < len; i++) {
        const ta_shape_param *p = &shape->params[i];
        bool unit = all_units || strcmp(p->unit, "m") == 0;
        int k = snprintf(buf + used, len - used, "%s%s %.*f%s%s", i ? ", " : "", p->symbol, p->decimals, geom[i],
                         unit ? " " : "", unit ? p->unit : "");
        if (k < 0)
            break;
        used += (size_t)k;
    }
    return buf;
}

const char *doc_event_text(ta_event e)
{
    switch (e) {
    case TA_EVENT_TOP_OF_FILLET: return "top of fillet";
    case TA_EVENT_CONTACT_LOST: return "contact lost";
    case TA_EVENT_RETURNED_TO_FLOOR: return "back on the floor";
    case TA_EVENT_END_OF_SURFACE: return "end of the measured profile";
    }
    return "unknown";
}

const char *doc_basis_text(ta_speed_basis b)
{
    switch (b) {
    case TA_SPEED_MEASURED_MAX: return "measured maximum";
    case TA_SPEED_DESIGN_MAX: return "design maximum";
    case TA_SPEED_SECTION: return "section speed";
    case TA_SPEED_PREDICTED_MAX: return "predicted maximum";
    case TA_SPEED_PREDICTED_LOCAL: return "predicted speed at the section";
    }
    return "unknown";
}

const char *doc_basis_key(ta_speed_basis b)
{
    switch (b) {
    case TA_SPEED_MEASURED_MAX: return "speeds.measured_max";
    case TA_SPEED_DESIGN_MAX: return "speeds.design_max";
    case TA_SPEED_SECTION: return "speed";
    case TA_SPEED_PREDICTED_MAX: return "centreline: predicted maximum";
    case TA_SPEED_PREDICTED_LOCAL: return "centreline: prediction at station";
    }
    return "unknown";
}

/* ------------------------------------------------------- file names */

static size_t safe_copy(char *dst, size_t cap, const char *src, size_t max)
{
    size_t n = 0;
    for (; src && *src && n < max && n + 1 < cap; src++, n++) {
        unsigned char c = (unsigned char)*src;
        dst[n] = (isalnum(c) && c < 128) || c == '.' || c == '_' || c == '-' ? (char)c : '_';
    }
    if (n == 0 && cap > 1)
        dst[n++] = '_';
    dst[n] = '\0';
    return n;
}

int ta_figure_name_prefix(char *buf, size_t len, const char *base)
{
    char b[128];
    safe_copy(b, sizeof b, base, 100);
    /* a leading '.' would hide the file */
    if (b[0] == '.')
        b[0] = '_';
    int n = snprintf(buf, len, "%s-", b);
    return n < 0 || (size_t)n >= len ? -1 : 0;
}

int ta_figure_file_name(char *buf, size_t len, const char *base, size_t number, const char *section_id,
                        ta_fig_kind kind)
{
    char b[136], id[48];
    if (ta_figure_name_prefix(b, sizeof b, base) != 0)
        return -1;
    safe_copy(id, sizeof id, section_id, 40);
    /* no '-' in the id: the name then reads unambiguously from the right */
    for (char *p = id; *p; p++)
        if (*p == '-')
            *p = '_';
    int n = snprintf(buf, len, "%s%zu-%s-%s.svg", b, number, id, ta_fig_kind_name(kind));
    return n < 0 || (size_t)n >= len ? -1 : 0;
}

int ta_figure_name_rest(const char *rest, size_t len)
{
    size_t i = 0;
    while (i < len && rest[i] >= '0' && rest[i] <= '9')
        i++;
    if (i == 0 || i == len || rest[i] != '-')
        return 0;
    const char *last = NULL;
    for (size_t k = i + 1; k < len; k++)
        if (rest[k] == '-') {
            if (last)
                return 0; /* more than one '-' after N: another base's figure */
            last = rest + k;
        }
    if (!last)
        return 0;
    size_t kl = len - (size_t)(last + 1 - rest);
    for (int k = 0; k < TA_FIG_KIND_COUNT; k++)
        if (strlen(KIND_NAME[k]) == kl && strncmp(last + 1, KIND_NAME[k], kl) == 0)
            return 1;
    return 0;
}

size_t ta_doc_section_offset(const ta_report_doc *doc, size_t track)
{
    size_t n = 0;
    for (size_t i = 0; i < track && i < doc->run->n_tracks; i++)
        n += doc->run->tracks[i].n_findings;
    return n;
}

/* ---------------------------------------------------------- figures */

void doc_figure(FILE *out, const ta_section_figures *fig, const ta_finding *f, size_t number, ta_fig_kind kind,
                bool standalone)
{
    if (!fig || !fig->available)
        return;
    svg_plot p;
    memset(&p, 0, sizeof p);
    p.standalone = standalone;
    char id[48], title[160];
    snprintf(id, sizeof id, "f%zu-%s", number, ta_fig_kind_name(kind));
    p.id = id;
    p.title = title;
    const char *sid = f->section->id;
    /* label buffers: every text the plot holds lives here until it is written */
    char l[8][160], m[4][80];
    double xs[TA_FIG_SWEEP_POINTS], ys[TA_FIG_SWEEP_POINTS];

    switch (kind) {
    case TA_FIG_ZENITH: {
        snprintf(title, sizeof title, "%.60s: zenith height vs entry angle", sid);
        size_t n = fig->n_sweep < TA_FIG_SWEEP_POINTS ? fig->n_sweep : TA_FIG_SWEEP_POINTS;
        for (size_t i = 0; i < n; i++) {
            xs[i] = fig->sweep[i].angle_deg;
            ys[i] = fig->sweep[i].zenith_height_m;
        }
        p.x_label = "entry angle (deg)";
        p.y_label = "zenith height h_z (m)";
        p.x_zero = p.y_zero = true;
        snprintf(l[0], sizeof l[0], "zenith height h_z at %.2f m/s", f->speed_mps);
        p.series[p.n_series++] = (svg_series){xs, ys, n, l[0], 0};
        snprintf(l[1], sizeof l[1], "exit wall %.2f m", fig->exit_wall_height_m);
        p.rules[p.n_rules++] = (svg_rule){false, fig->exit_wall_height_m, l[1], 1};
        if (fig->threshold_m != fig->exit_wall_height_m) {
            snprintf(l[2], sizeof l[2], "exit wall minus margin %.2f m", fig->threshold_m);
            p.rules[p.n_rules++] = (svg_rule){false, fig->threshold_m, l[2], 4};
        }
        if (fig->has_critical) {
            snprintf(l[3], sizeof l[3], "critical angle %.2f deg", fig->critical_angle_deg);
            p.rules[p.n_rules++] = (svg_rule){true, fig->critical_angle_deg, l[3], 2};
        }
        p.has_band = true;
        p.band_lo = fig->envelope_min_deg;
        p.band_hi = fig->envelope_max_deg;
        snprintf(l[4], sizeof l[4], "entry-angle envelope %.2f-%.2f deg (rules)", fig->envelope_min_deg,
                 fig->envelope_max_deg);
        p.band_label = l[4];
        snprintf(l[5], sizeof l[5], "worst in envelope: h_z %.2f m at %.2f deg", fig->worst.zenith_height_m,
                 fig->worst.angle_deg);
        snprintf(m[0], sizeof m[0], "h_z %.2f m at %.2f deg", fig->worst.zenith_height_m, fig->worst.angle_deg);
        p.marks[p.n_marks++] = (svg_mark){fig->worst.angle_deg, fig->worst.zenith_height_m, m[0], l[5]};
        if (fig->has_reference) {
            snprintf(l[6], sizeof l[6], "h_z %.2f m at %g deg (the paper's accident angle)",
                     fig->reference.zenith_height_m, fig->reference.angle_deg);
            snprintf(m[1], sizeof m[1], "h_z %.2f m at %g deg", fig->reference.zenith_height_m, fig->reference.angle_deg);
            p.marks[p.n_marks++] = (svg_mark){fig->reference.angle_deg, fig->reference.zenith_height_m, m[1], l[6]};
        }
        break;
    }
    case TA_FIG_FORCE: {
        snprintf(title, sizeof title, "%.60s: normal force vs time at %.2f deg", sid, fig->history_angle_deg);
        p.x_label = "time from first contact (ms)";
        p.y_label = "normal force N (kN)";
        p.x_zero = p.y_zero = true;
        snprintf(l[0], sizeof l[0], "normal force N at %.2f deg, %.2f m/s", fig->history_angle_deg, f->speed_mps);
        p.series[p.n_series++] = (svg_series){fig->time_ms, fig->normal_force_kN, fig->n_samples, l[0], 0};
        snprintf(l[1], sizeof l[1], "runner's weight m g %.2f kN", fig->weight_kN);
        p.rules[p.n_rules++] = (svg_rule){false, fig->weight_kN, l[1], 5};
        if (fig->n_samples > 0) {
            size_t e = fig->n_samples - 1;
            snprintf(l[2], sizeof l[2], "release (%s) at %.1f ms: N %.1f kN", doc_event_text(fig->history.event),
                     fig->time_ms[e], fig->normal_force_kN[e]);
            snprintf(m[0], sizeof m[0], "%.1f kN at release", fig->normal_force_kN[e]);
            p.marks[p.n_marks++] = (svg_mark){fig->time_ms[e], fig->normal_force_kN[e], m[0], l[2]};
        }
        break;
    }
    case TA_FIG_VSPEED: {
        snprintf(title, sizeof title, "%.60s: vertical speed vs time at %.2f deg", sid, fig->history_angle_deg);
        p.x_label = "time from first contact (ms)";
        p.y_label = f->section->slope_rad != 0.0 ? "speed (m/s)" : "vertical speed (m/s)";
        p.x_zero = p.y_zero = true;
        p.series[p.n_series++] =
            (svg_series){fig->time_ms, fig->normal_speed_mps, fig->n_samples, "speed off the floor (along its normal)", 0};
        if (f->section->slope_rad != 0.0)
            p.series[p.n_series++] =
                (svg_series){fig->time_ms, fig->vertical_speed_mps, fig->n_samples, "world vertical speed dz/dt", 3};
        if (fig->n_samples > 0) {
            size_t e = fig->n_samples - 1;
            snprintf(l[2], sizeof l[2], "launch (%s) at %.1f ms: %.2f m/s off the floor",
                     doc_event_text(fig->history.event), fig->time_ms[e], fig->normal_speed_mps[e]);
            snprintf(m[0], sizeof m[0], "%.2f m/s at release", fig->normal_speed_mps[e]);
            p.marks[p.n_marks++] = (svg_mark){fig->time_ms[e], fig->normal_speed_mps[e], m[0], l[2]};
        }
        break;
    }
    case TA_FIG_PATH: {
        snprintf(title, sizeof title, "%.60s: path up the fillet at %.2f deg", sid, fig->history_angle_deg);
        p.x_label = "along the track from the entry point, x (m)";
        p.y_label = "distance (m)";
        p.x_zero = p.y_zero = true;
        p.series[p.n_series++] = (svg_series){fig->along_m, fig->height_m, fig->n_samples, "height above the floor", 0};
        p.series[p.n_series++] =
            (svg_series){fig->along_m, fig->across_m, fig->n_samples, "across from the fillet's toe, towards the inside wall", 1};
        snprintf(l[1], sizeof l[1], "top of the fillet %.3f m above the floor", fig->fillet_height_m);
        p.rules[p.n_rules++] = (svg_rule){false, fig->fillet_height_m, l[1], 2};
        if (fig->n_samples > 0) {
            size_t e = fig->n_samples - 1;
            snprintf(l[2], sizeof l[2], "release (%s) at x %.2f m, height %.3f m", doc_event_text(fig->history.event),
                     fig->along_m[e], fig->height_m[e]);
            snprintf(m[0], sizeof m[0], "release at x %.2f m", fig->along_m[e]);
            p.marks[p.n_marks++] = (svg_mark){fig->along_m[e], fig->height_m[e], m[0], l[2]};
        }
        break;
    }
    case TA_FIG_KIND_COUNT:
        return;
    }
    svg_plot_write(out, &p);
}

void ta_write_figure_svg(FILE *out, const ta_report_doc *doc, size_t track, size_t k, ta_fig_kind kind)
{
    if (!doc->figures || track >= doc->run->n_tracks || k >= doc->run->tracks[track].n_findings)
        return;
    doc_figure(out, &doc->figures[track][k], &doc->run->tracks[track].findings[k],
               ta_doc_section_offset(doc, track) + k + 1, kind, true);
}

void doc_flag_advice(FILE *out, const ta_finding *f, const ta_section_figures *fig, ta_flag flag,
                     const char *strong, const char *end_strong)
{
    (void)fig; /* the finding carries the requirement over the tolerances */
    fputs(ta_flag_advice(flag), out);
    if (flag == TA_FLAG_NOT_CONTAINED) {
        fprintf(out, ". Required exit wall: %s%.2f m%s%s (now %.2f m", strong, f->required_wall_height_m, end_strong,
                f->worst_case.computed ? " over the tolerances" : "", f->exit_wall_height_m);
        if (f->worst_case.computed)
            fprintf(out, "; at the nominal values alone %.2f m", f->nominal_required_wall_height_m);
        fputc(')', out);
    }
    if (flag == TA_FLAG_FAILS_WITHIN_TOLERANCE)
        fprintf(out, ". Worst case: h_z %.3f m at %.2f deg and %.2f m/s against a %.2f m wall (margin %+.3f m)",
                f->worst_case.zenith_height_m, f->worst_case.at.angle_deg, f->worst_case.at.speed_mps,
                f->worst_case.at.exit_wall_height_m, f->worst_case.margin_m);
    if (flag == TA_FLAG_SQUARE_CORNER)
        fprintf(out, " (%.1f m/s, equivalent to a %.2f m fall)", f->lateral_impact_speed_mps, f->impact_fall_height_m);
    fputc('.', out);
}
