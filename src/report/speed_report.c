/*
 * speed_report.c - the speed prediction of a track in the audit reports
 * (issue 11): JSON, text and the SVG figures.  See speed_report.h.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../base/ta_text.h"
#include "facts.h"
#include "json.h"
#include "speed_report.h"
#include "svg_plot.h"
#include "ta_report.h"


/* ------------------------------------------------------------------ JSON */

void ta_speed_params_facts(const ta_speed_params *p, ta_fact *f)
{
    const ta_fact all[TA_SPEED_PARAM_FACTS] = {
        TA_FACT_N("mass_kg", p->mass_kg), TA_FACT_N("friction", p->friction_coeff),
        TA_FACT_N("drag_area_m2", p->drag_area_m2), TA_FACT_N("air_density_kgpm3", p->air_density_kgpm3),
        TA_FACT_N("gravity_mps2", p->gravity_mps2),
    };
    memcpy(f, all, sizeof all);
}

void ta_speed_result_facts(const ta_speed_result *r, ta_fact *f)
{
    const ta_fact all[TA_SPEED_RESULT_FACTS] = {
        TA_FACT_N("max_speed_mps", r->max_speed_mps), TA_FACT_N("max_speed_station_m", r->max_speed_station_m),
        TA_FACT_N("max_g_load", r->max_g_load), TA_FACT_N("max_g_load_station_m", r->max_g_load_station_m),
        TA_FACT_N("min_normal_g", r->min_normal_g), TA_FACT_N("min_normal_station_m", r->min_normal_station_m),
        TA_FACT_B("lift_off", r->lift_off), TA_FACT_N("lift_off_station_m", r->lift_off ? r->lift_off_station_m : NAN),
        TA_FACT_N("finish_time_s", r->stopped ? NAN : r->finish_time_s),
        TA_FACT_N("stopped_at_m", r->stopped ? r->stopped_at_m : NAN),
    };
    memcpy(f, all, sizeof all);
}

void ta_calibration_facts(const ta_calibration *c, ta_fact *f)
{
    const ta_fact all[TA_CALIBRATION_FACTS] = {
        TA_FACT_N("friction", c->params.friction_coeff), TA_FACT_N("friction_stderr", c->friction_stderr),
        TA_FACT_N("drag_area_m2", c->params.drag_area_m2), TA_FACT_N("drag_area_stderr_m2", c->drag_area_stderr_m2),
        TA_FACT_N("rms_residual_s", c->rms_residual_s), TA_FACT_I("splits", c->n_splits),
        TA_FACT_N("max_speed_mps", c->max_speed_mps), TA_FACT_N("max_speed_stderr_mps", c->max_speed_stderr_mps),
        TA_FACT_N("max_speed_station_m", c->max_speed_station_m), TA_FACT_N("last_split_m", c->last_split_m),
        TA_FACT_B("max_speed_extrapolated", c->max_speed_extrapolated), TA_FACT_I("degrees_of_freedom", c->dof),
        TA_FACT_N("t95", c->t95), TA_FACT_I("predictions", c->evaluations),
    };
    memcpy(f, all, sizeof all);
}

void ta_speed_sections_json(FILE *out, const ta_track *t, const ta_speed_prediction *p, const char *in)
{
    bool first = true;
    fputc('[', out);
    for (size_t i = 0; i < t->n_sections; i++) {
        if (!t->sections[i].has_station)
            continue;
        const ta_speed_query *q = &p->sections[i];
        const ta_fact f[] = {
            TA_FACT_S("id", t->sections[i].id), TA_FACT_N("station_m", q->station_m),
            TA_FACT_N("predicted_speed_mps", q->reached ? q->at.speed_mps : NAN),
            TA_FACT_N("g_load", q->reached ? q->at.g_load : NAN),
        };
        fprintf(out, "%s\n%s    {", first ? "" : ",", in);
        ta_facts_json(out, f, TA_FACTS_N(f), "", ", ", "}");
        first = false;
    }
    fprintf(out, first ? "]" : "\n%s  ]", in);
}

void ta_speed_samples_json(FILE *out, const ta_speed_prediction *p, bool normal_g, const char *in)
{
    fputc('[', out);
    for (size_t i = 0; i < p->n_samples; i++) {
        const ta_speed_sample *s = &p->samples[i];
        const ta_fact f[] = {
            TA_FACT_N("station_m", s->station_m), TA_FACT_N("speed_mps", s->speed_mps),
            TA_FACT_N("time_s", s->time_s), TA_FACT_N("g_load", s->g_load), TA_FACT_N("normal_g", s->normal_g),
        };
        fprintf(out, "%s\n%s    {", i ? "," : "", in);
        ta_facts_json(out, f, normal_g ? 5 : 4, "", ", ", "}");
    }
    fprintf(out, "\n%s  ]", in);
}

void ta_speed_report_json(FILE *out, const ta_track_audit *a, const ta_rules *r, const char *in)
{
    const ta_track *t = a->track;
    fprintf(out, "%s\"flags\": ", in);
    ta_flags_json(out, a->flags);
    fprintf(out, ",\n%s\"speed_prediction\": ", in);
    if (!a->has_speed_prediction) {
        fputs("null,\n", out);
        return;
    }
    const ta_speed_prediction *p = &a->speed_prediction;
    ta_fact par[TA_SPEED_PARAM_FACTS], res[TA_SPEED_RESULT_FACTS], cal[TA_CALIBRATION_FACTS];
    ta_speed_params_facts(&p->params, par);
    ta_speed_result_facts(&p->result, res);
    char in2[64];
    snprintf(in2, sizeof in2, "%s  ", in);
    fprintf(out, "{\n%s\"case\": \"fastest end of the speed_model ranges\",\n%s\"parameters\": {", in2, in2);
    ta_facts_json(out, par, 4, "", ", ", "},\n");
    for (size_t i = 0; i < 4; i++) { /* the maxima one a line: speed, load, normal load and lift-off, finish */
        static const size_t from[] = { 0, 2, 4, 8, 10 };
        fputs(in2, out);
        ta_facts_json(out, res + from[i], from[i + 1] - from[i], "", ", ", ",\n");
    }
    const ta_fact worst[] = {
        TA_FACT_N("worst_g_load_over_ranges", a->worst_g_load),
        TA_FACT_N("worst_g_load_station_m", a->worst_g_load_station_m),
        TA_FACT_S("worst_g_load_case", a->worst_g_load_slowest ? "slowest end" : "fastest end"),
    }, limits[] = {
        TA_FACT_N("max_speed_mps", r->has_max_speed ? r->max_speed_mps : NAN),
        TA_FACT_N("speed_checked_mps", a->speed_limit_checked ? a->speed_limit_basis_mps : NAN),
        TA_FACT_N("max_g_load", r->has_max_g_load ? r->max_g_load : NAN),
    }, design[] = {
        TA_FACT_N("design_max_mps", t->has_design_max ? t->design_max_mps : NAN),
        TA_FACT_N("tolerance", r->has_design_tolerance ? r->design_tolerance : NAN),
        TA_FACT_B("checked", a->design_checked),
    };
    fputs(in2, out);
    ta_facts_json(out, worst, TA_FACTS_N(worst), "", ", ", ",\n");
    fprintf(out, "%s\"limits\": {", in2);
    ta_facts_json(out, limits, TA_FACTS_N(limits), "", ", ", "},\n");
    fprintf(out, "%s\"design_speed\": {", in2);
    ta_facts_json(out, design, TA_FACTS_N(design), "", ", ", "},\n");
    fprintf(out, "%s\"sections\": ", in2);
    ta_speed_sections_json(out, t, p, in);
    fprintf(out, ",\n%s\"stations\": ", in2);
    ta_speed_samples_json(out, p, false, in);
    fprintf(out, ",\n%s\"calibration\": ", in2);
    if (a->has_calibration) {
        ta_calibration_facts(&a->calibration, cal);
        fputs("{", out);
        ta_facts_json(out, cal, 9, "", ", ", ", "); /* its fit, splits and maximum speed */
        ta_facts_json(out, cal + 10, 3, "", ", ", "}\n");
    } else if (a->calibration_error[0]) {
        const ta_fact error = TA_FACT_S("error", a->calibration_error);
        ta_facts_json(out, &error, 1, "{", "", "}\n");
    } else {
        fputs("null\n", out);
    }
    fprintf(out, "%s},\n", in);
}

/* ------------------------------------------------------------------ text */

const char *ta_speed_params_text(char *buf, size_t len, const ta_speed_params *p, bool with_g)
{
    int n = snprintf(buf, len, "mass %g kg, friction %g, drag area %g m^2, air density %g kg/m^3", p->mass_kg,
                     p->friction_coeff, p->drag_area_m2, p->air_density_kgpm3);
    if (with_g && n >= 0 && (size_t)n < len)
        snprintf(buf + n, len - (size_t)n, ", g %g m/s^2", p->gravity_mps2);
    return buf;
}

void ta_track_name_text(FILE *out, const char *prefix, const ta_track *t)
{
    fputs(prefix, out);
    ta_text_write(out, t->name);
    fputs(" (", out);
    ta_text_write(out, t->file);
    fputs(")", out);
}

const char *ta_speed_report_stderr(char *buf, size_t len, const char *fmt, double x)
{
    if (isfinite(x))
        snprintf(buf, len, fmt, x);
    else
        snprintf(buf, len, "n/a");
    return buf;
}

/* ------------------------------------------------------------------ figures */

const char *ta_speed_report_caption(ta_track_fig_kind kind)
{
    return kind == TA_TRACK_FIG_SPEED
               ? "Predicted speed against station (the fastest end of the speed model; the calibrated values "
                 "where the track has split times), with the limit, the design and measured speeds, and the "
                 "sections at their stations (numbered in file order). Lines join 5 m samples; the maximum "
                 "is found between them."
               : "Predicted load N/(m g) against station, with the rules' limit and the sections at their "
                 "stations (numbered in file order). Lines join 5 m samples; the maximum is found between "
                 "them, where the load peaks at the end of a curve's constant-radius part.";
}

ta_status ta_speed_report_svg(FILE *out, const ta_track_audit *a, const ta_rules *r, ta_track_fig_kind kind,
                           const char *id, int standalone)
{
    const ta_track *t = a->track;
    const ta_speed_prediction *p = &a->speed_prediction, *c = a->has_calibration ? &a->calibrated : NULL;
    size_t n = p->n_samples, nc = c ? c->n_samples : 0;
    double *x = malloc((n + nc + t->n_sections + 1) * sizeof *x);
    double *y = malloc((n + nc + 1) * sizeof *y);
    if (!x || !y) {
        free(x);
        free(y);
        return TA_ERR_NOMEM; /* a figure is never drawn without its curves */
    }
    double *xc = x + n, *yc = y + n, *ticks = x + n + nc;
    for (size_t i = 0; i < n; i++) {
        x[i] = p->samples[i].station_m;
        y[i] = kind == TA_TRACK_FIG_SPEED ? p->samples[i].speed_mps : p->samples[i].g_load;
    }
    for (size_t i = 0; i < nc; i++) {
        xc[i] = c->samples[i].station_m;
        yc[i] = kind == TA_TRACK_FIG_SPEED ? c->samples[i].speed_mps : c->samples[i].g_load;
    }
    size_t nt = 0;
    for (size_t i = 0; i < t->n_sections; i++)
        if (t->sections[i].has_station)
            ticks[nt++] = t->sections[i].station_m;

    svg_plot pl;
    memset(&pl, 0, sizeof pl);
    pl.id = id;
    pl.standalone = standalone != 0;
    pl.x_label = "station along the centreline (m)";
    pl.x_zero = true;
    pl.y_zero = true;
    pl.tick_x = ticks;
    pl.n_ticks = nt;
    pl.ticks_label = "sections at their stations (numbered in file order)";
    char lbl[4][128], note[64], mlabel[128];
    const ta_speed_result *res = &p->result;
    const bool speed = kind == TA_TRACK_FIG_SPEED;
    pl.title = speed ? "Speed along the centreline" : "Load along the centreline";
    pl.y_label = speed ? "speed (m/s)" : "load N/(m g)";
    pl.series[pl.n_series++] = (svg_series){ x, y, n, "predicted, fastest end of the speed model", 0 };
    if (c) {
        snprintf(lbl[0], sizeof lbl[0], "predicted, calibrated on %zu split times", a->calibration.n_splits);
        pl.series[pl.n_series++] = (svg_series){ xc, yc, nc, lbl[0], 1 };
    }
    /* the limits (rules), the design and the measured speeds: value, label, colour */
    const struct {
        bool has;
        double v;
        const char *fmt;
        int colour;
    } rules[] = {
        { speed && r->has_max_speed, r->max_speed_mps, "limit %.4g m/s (rules)", 3 },
        { speed && t->has_design_max, t->design_max_mps, "design speed %.4g m/s (speeds.design_max)", 4 },
        { speed && t->has_measured_max, t->measured_max_mps, "measured maximum %.4g m/s", 5 },
        { !speed && r->has_max_g_load, r->max_g_load, "limit %.3g g (rules)", 3 },
    };
    for (size_t i = 0; i < sizeof rules / sizeof *rules; i++)
        if (rules[i].has) {
            snprintf(lbl[pl.n_rules + 1], sizeof lbl[0], rules[i].fmt, rules[i].v);
            pl.rules[pl.n_rules] = (svg_rule){ false, rules[i].v, lbl[pl.n_rules + 1], rules[i].colour };
            pl.n_rules++;
        }
    const double top = speed ? res->max_speed_mps : res->max_g_load;
    const double at = speed ? res->max_speed_station_m : res->max_g_load_station_m;
    snprintf(note, sizeof note, speed ? "%.1f m/s" : "%.2f g", top);
    snprintf(mlabel, sizeof mlabel, speed ? "predicted maximum %.2f m/s at station %.0f m"
                                          : "predicted maximum %.2f g at station %.0f m", top, at);
    pl.marks[pl.n_marks++] = (svg_mark){ at, top, note, mlabel };
    ta_svg_plot_write(out, &pl);
    free(x);
    free(y);
    return TA_OK;
}
