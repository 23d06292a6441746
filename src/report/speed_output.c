/*
 * speed_output.c - what `speed` and `calibrate` print: a track's speed
 * prediction as JSON, CSV or text, and a calibration as JSON or text
 * (ta_report.h).  The audit reports' speed block is speed_report.c's.
 */
#include <math.h>
#include <stdbool.h>
#include <stdio.h>

#include "../base/ta_text.h"
#include "facts.h"
#include "speed_report.h"
#include "ta_report.h"
#include "ta_speed.h"

/* ------------------------------------------------------------------ shared */

/* ------------------------------------------------------------------ speed */

void ta_write_speed_json(FILE *out, const ta_track *t, const ta_speed_prediction *p)
{
    ta_fact par[TA_SPEED_PARAM_FACTS], res[TA_SPEED_RESULT_FACTS];
    ta_speed_params_facts(&p->params, par);
    ta_speed_result_facts(&p->result, res);
    fputs("{\n", out);
    ta_facts_json(out, res, 2, "  ", ",\n", ",\n");     /* the maximum speed, */
    ta_facts_json(out, res + 8, 2, "  ", ",\n", ",\n"); /* the finish, */
    ta_facts_json(out, res + 2, 6, "  ", ",\n", ",\n"); /* the load, the normal load and lift-off */
    fputs("  \"parameters\": {", out);
    ta_facts_json(out, par, TA_SPEED_PARAM_FACTS, "", ", ", "},\n  \"stations\": ");
    ta_speed_samples_json(out, p, true, "");
    fputs(",\n  \"sections\": ", out);
    ta_speed_sections_json(out, t, p, "");
    fputs("\n}\n", out);
}

void ta_write_speed_csv(FILE *out, const ta_speed_prediction *p)
{
    fputs("station_m,speed_mps,time_s,g_load,normal_g\n", out);
    for (size_t i = 0; i < p->n_samples; i++) {
        const ta_speed_sample *s = &p->samples[i];
        fprintf(out, "%.10g,%.10g,%.10g,%.10g,%.10g\n", s->station_m, s->speed_mps, s->time_s, s->g_load,
                s->normal_g);
    }
}

static bool has_range(const ta_speed_model *m)
{
    return m->mass_kg.lo != m->mass_kg.hi || m->friction_coeff.lo != m->friction_coeff.hi ||
           m->drag_area_m2.lo != m->drag_area_m2.hi || m->air_density_kgpm3.lo != m->air_density_kgpm3.hi;
}

void ta_write_speed_text(FILE *out, const ta_track *t, const ta_speed_prediction *p)
{
    const bool ranged = has_range(&t->speed_model);
    const ta_speed_result *r = &p->result;
    char params[200];
    ta_track_name_text(out, "track: ", t);
    fprintf(out, "\ncentreline: %g m from station %g to %g m, start speed %g m/s, %zu curves\n",
            r->last_station_m - r->first_station_m, r->first_station_m, r->last_station_m,
            t->centreline.start_speed_mps, t->centreline.n_curves);
    fprintf(out, "parameters%s: %s\n", ranged ? " (the fastest end of every range)" : "",
            ta_speed_params_text(params, sizeof params, &p->params, true));
    fprintf(out, "max speed:  %.2f m/s (%.1f km/h) at station %.1f m\n", r->max_speed_mps, 3.6 * r->max_speed_mps,
            r->max_speed_station_m);
    fprintf(out, "max load:   %.2f g at station %.1f m (where the sled is on the ice)\n", r->max_g_load,
            r->max_g_load_station_m);
    fprintf(out, "min normal: %.2f g at station %.1f m (g cos theta - v^2 theta', over g)\n", r->min_normal_g,
            r->min_normal_station_m);
    if (r->lift_off)
        fprintf(out, "LIFT_OFF at station %.1f m: the normal component falls below 0 on a crest and the sled "
                     "leaves the ice; the point model does not follow a flight, so the prediction past it is "
                     "not physical\n", r->lift_off_station_m);
    if (r->stopped)
        fprintf(out, "the sled STOPS at station %.2f m, before the end of the centreline\n", r->stopped_at_m);
    else
        fprintf(out, "finish:     %.3f s at station %.1f m, %.2f m/s\n", r->finish_time_s, r->last_station_m,
                r->finish_speed_mps);
    bool any = false;
    for (size_t i = 0; i < t->n_sections; i++)
        any |= t->sections[i].has_station;
    if (any) {
        fputs("\nsections:\n  id                       station m   speed m/s    km/h   g-load\n", out);
        for (size_t i = 0; i < t->n_sections; i++) {
            if (!t->sections[i].has_station)
                continue;
            const ta_speed_query *q = &p->sections[i];
            fputs("  ", out);
            ta_text_field(out, t->sections[i].id, 24, 1); /* cut at a character, escaped */
            fprintf(out, " %9.1f   ", q->station_m);
            if (q->reached)
                fprintf(out, "%9.2f  %6.1f   %6.2f\n", q->at.speed_mps, 3.6 * q->at.speed_mps, q->at.g_load);
            else
                fputs("  not reached (the sled stops before it)\n", out);
        }
    }
    fprintf(out, "\nalong the centreline (every %g m):\n"
                 "  station m   speed m/s    km/h    time s   g-load  normal g\n", p->interval_m);
    for (size_t i = 0; i < p->n_samples; i++) {
        const ta_speed_sample *s = &p->samples[i];
        fprintf(out, "  %9.1f   %9.2f  %6.1f  %8.3f   %6.2f  %8.2f\n", s->station_m, s->speed_mps,
                3.6 * s->speed_mps, s->time_s, s->g_load, s->normal_g);
    }
}

/* ------------------------------------------------------------------ calibrate */

void ta_write_calibration_json(FILE *out, const ta_track *t, const ta_calibration *c)
{
    ta_fact cal[TA_CALIBRATION_FACTS];
    ta_calibration_facts(c, cal);
    fputs("{\n", out);
    ta_facts_json(out, cal, 5, "  ", ",\n", ",\n"); /* the fit */
    fputs("  \"residuals\": [", out);
    for (size_t i = 0; i < c->n_splits; i++) {
        const ta_fact r[] = {
            TA_FACT_N("station_m", t->timing[i].station_m), TA_FACT_N("measured_s", t->timing[i].time_s),
            TA_FACT_N("predicted_s", c->predicted_s[i]),
        };
        fputs(i ? ",\n    {" : "\n    {", out);
        ta_facts_json(out, r, TA_FACTS_N(r), "", ", ", "}");
    }
    fputs("\n  ],\n", out);
    ta_facts_json(out, cal + 6, TA_CALIBRATION_FACTS - 6, "  ", ",\n", "\n}\n"); /* its maximum speed on */
}

void ta_write_calibration_text(FILE *out, const ta_track *t, const ta_calibration *c)
{
    char se[2][32];
    ta_track_name_text(out, "track: ", t);
    fprintf(out, "\ncalibration on %zu split times: %s, %d predictions\n", c->n_splits, c->method, c->evaluations);
    fprintf(out, "fixed: mass %g kg, air density %g kg/m^3", c->params.mass_kg, c->params.air_density_kgpm3);
    if (!c->fitted[0])
        fprintf(out, ", friction %g", c->params.friction_coeff);
    if (!c->fitted[1])
        fprintf(out, ", drag area %g m^2", c->params.drag_area_m2);
    fputs("\n\n", out);
    if (c->fitted[0])
        fprintf(out, "friction:   %.6f +- %s\n", c->params.friction_coeff,
                ta_speed_report_stderr(se[0], sizeof se[0], "%.6f", c->friction_stderr));
    if (c->fitted[1])
        fprintf(out, "drag area:  %.6f +- %s m^2\n", c->params.drag_area_m2,
                ta_speed_report_stderr(se[1], sizeof se[1], "%.6f", c->drag_area_stderr_m2));
    char note[256];
    ta_calibration_uncertainty_note(c, note, sizeof note);
    fprintf(out, "(%s)\n", note);
    fputs("\n  station m   measured s  predicted s   residual s\n", out);
    for (size_t i = 0; i < c->n_splits; i++)
        fprintf(out, "  %9.1f   %10.3f   %10.4f   %+10.4f\n", t->timing[i].station_m, t->timing[i].time_s,
                c->predicted_s[i], c->predicted_s[i] - t->timing[i].time_s);
    fprintf(out, "rms residual: %.4f s\n", c->rms_residual_s);
    fprintf(out, "predicted max speed with these values: %.2f +- %s m/s (%.1f km/h) at station %.1f m\n",
            c->max_speed_mps, ta_speed_report_stderr(se[0], sizeof se[0], "%.2f", c->max_speed_stderr_mps),
            3.6 * c->max_speed_mps, c->max_speed_station_m);
    ta_calibration_extrapolation_note(c, note, sizeof note);
    if (note[0])
        fprintf(out, "(%s)\n", note);
}
