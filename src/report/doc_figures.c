/*
 * doc_figures.c - the four figures of a section as SVG, inline in the HTML
 * report or as files beside the Markdown one (ta_report.h has the data):
 *   zenith  h_z against the entry angle, exit wall, envelope, critical angle (Fig. 6c)
 *   force   normal force against time over the contact at the worst angle (Fig. 4)
 *   vspeed  vertical speed against time, same run (Fig. 4)
 *   path    height above the floor and distance across, against distance along track (Fig. 5)
 *   profile the measured cross-section: points, smooth curve, fitted circle, release point
 * and any figure, a section's or a track's (ride_report.c's ta_track_figure_svg),
 * as a file of its own.
 */
#include <string.h>

#include "doc_common.h"
#include "ride_report.h"
#include "svg_plot.h"

void ta_doc_figure(FILE *out, const ta_section_figures *fig, const ta_finding *f, size_t number, ta_fig_kind kind,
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
        if (f->has_computed_entry) {
            /* the computed entry: one angle, the worst contact of the ride envelope */
            snprintf(l[4], sizeof l[4], "worst computed entry angle %.2f deg (the ride, %s wall)",
                     fig->envelope_max_deg, ta_side_name(f->entry_side));
            p.rules[p.n_rules++] = (svg_rule){true, fig->envelope_max_deg, l[4], 3};
            snprintf(l[5], sizeof l[5], "at the computed entry: h_z %.2f m at %.2f deg", fig->worst.zenith_height_m,
                     fig->worst.angle_deg);
        } else {
            p.has_band = true;
            p.band_lo = fig->envelope_min_deg;
            p.band_hi = fig->envelope_max_deg;
            snprintf(l[4], sizeof l[4], "entry-angle envelope %.2f-%.2f deg (rules)", fig->envelope_min_deg,
                     fig->envelope_max_deg);
            p.band_label = l[4];
            snprintf(l[5], sizeof l[5], "worst in envelope: h_z %.2f m at %.2f deg", fig->worst.zenith_height_m,
                     fig->worst.angle_deg);
        }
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
            snprintf(l[2], sizeof l[2], "release (%s) at %.1f ms: N %.1f kN", ta_event_text(fig->history.event),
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
                     ta_event_text(fig->history.event), fig->time_ms[e], fig->normal_speed_mps[e]);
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
            snprintf(l[2], sizeof l[2], "release (%s) at x %.2f m, height %.3f m", ta_event_text(fig->history.event),
                     fig->along_m[e], fig->height_m[e]);
            snprintf(m[0], sizeof m[0], "release at x %.2f m", fig->along_m[e]);
            p.marks[p.n_marks++] = (svg_mark){fig->along_m[e], fig->height_m[e], m[0], l[2]};
        }
        break;
    }
    case TA_FIG_PROFILE: {
        if (!fig->has_profile)
            return;
        snprintf(title, sizeof title, "%.60s: measured cross-section", sid);
        p.x_label = "across, towards the inside wall, y (m)";
        p.y_label = "height z (m)";
        snprintf(l[0], sizeof l[0], "surveyed points (%zu near the fillet, joined)", fig->n_profile_points);
        p.series[p.n_series++] =
            (svg_series){fig->profile_y_m, fig->profile_z_m, fig->n_profile_points, l[0], 5};
        p.series[p.n_series++] =
            (svg_series){fig->curve_y_m, fig->curve_z_m, fig->n_curve, "smooth curve simulated (smoothing spline)", 0};
        snprintf(l[1], sizeof l[1], "fitted floor, circle r %.3f +- %.3f m and wall", fig->fit_radius_m,
                 fig->fit_radius_stderr_m);
        p.series[p.n_series++] = (svg_series){fig->circle_y_m, fig->circle_z_m, TA_FIG_CURVE_POINTS, l[1], 1};
        snprintf(l[2], sizeof l[2], "left the ice (%s) at %.2f deg: y %.3f m, z %.3f m",
                 ta_event_text(fig->history.event), fig->history_angle_deg, fig->release_y_m, fig->release_z_m);
        snprintf(m[0], sizeof m[0], "release at %.2f deg", fig->history_angle_deg);
        p.marks[p.n_marks++] = (svg_mark){fig->release_y_m, fig->release_z_m, m[0], l[2]};
        break;
    }
    case TA_FIG_KIND_COUNT:
        return;
    }
    ta_svg_plot_write(out, &p);
}

void ta_write_figure_svg(FILE *out, const ta_report_doc *doc, size_t track, size_t k, ta_fig_kind kind)
{
    if (!doc->figures || track >= doc->run->n_tracks || k >= doc->run->tracks[track].n_findings)
        return;
    ta_doc_figure(out, &doc->figures[track][k], &doc->run->tracks[track].findings[k],
               ta_doc_section_offset(doc, track) + k + 1, kind, true);
}

ta_status ta_write_track_figure_svg(FILE *out, const ta_report_doc *doc, size_t track, ta_track_fig_kind kind)
{
    if (track >= doc->run->n_tracks || !ta_track_fig_applies(&doc->run->tracks[track], kind))
        return TA_OK;
    char id[32];
    snprintf(id, sizeof id, "c%zu-%s", track + 1, ta_track_fig_kind_name(kind));
    return ta_track_figure_svg(out, &doc->run->tracks[track], doc->run->rules, kind, id, 1);
}
