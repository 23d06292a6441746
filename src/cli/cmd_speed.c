/*
 * cmd_speed.c - `speed` (the predicted speed and load along a track's
 * centreline) and `calibrate` (friction and drag area fitted to the track's
 * split times).  Everything is computed before anything is written, so an
 * error leaves stdout empty.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_error.h"
#include "commands.h"
#include "options.h"
#include "ta_report.h"
#include "ta_speed.h"
#include "ta_text.h"

/* The speed-model overrides both commands take; indices into their tables. */
enum { O_FRICTION, O_DRAG, O_MASS, O_RHO, N_MODEL };

#define MODEL_OPTIONS(what)                                                                                    \
    {"--friction", OPT_NUMBER, "", "ice friction coefficient " what, false, 0, 0.1, false, false, NULL, false, \
     NAN, NULL},                                                                                               \
    {"--drag-area", OPT_NUMBER, "m^2", "drag area C_d A " what, false, 0, 2, false, false, NULL, false, NAN,    \
     NULL},                                                                                                    \
    {"--mass", OPT_NUMBER, "kg", "mass of sled and slider (overrides speed_model)", false, 1, 1000, false,     \
     false, NULL, false, NAN, NULL},                                                                           \
    {"--air-density", OPT_NUMBER, "kg/m^3", "air density (overrides speed_model)", false, 0.5, 1.6, false,    \
     false, NULL, false, NAN, NULL}

/* An option given on the command line replaces the speed_model's value or range. */
static void apply_overrides(const opt *o, ta_track *t)
{
    ta_param_range *r[N_MODEL] = { &t->speed_model.friction_coeff, &t->speed_model.drag_area_m2,
                                   &t->speed_model.mass_kg, &t->speed_model.air_density_kgpm3 };
    for (int i = 0; i < N_MODEL; i++)
        if (o[i].seen)
            r[i]->lo = r[i]->hi = o[i].number;
}

/* Load one track that has a centreline: 0, or 2 after printing why not. */
static int load_track(const char *command, const char *path, const ta_track_load_options *lo, ta_track *t)
{
    ta_diag_list diags;
    ta_diag_init(&diags);
    ta_status st = ta_track_load_opt(path, lo, t, &diags);
    cli_diags(&diags);
    ta_diag_free(&diags);
    if (st != TA_OK)
        return 2;
    if (!t->has_centreline) {
        cli_error(command, "%s: track '%s' has no centreline (see tracks/README.md, \"The centreline\")", path,
                     t->name);
        ta_track_free(t);
        return 2;
    }
    return 0;
}

/* The start both commands share: parse the options, answer --help, take exactly
 * one TRACK.yaml and load it.  Returns -1 when the command goes on with *t
 * loaded, else the exit code (0 after --help, 2 on a usage or input error). */
static int parse_and_load(const char *command, const char *blurb, opt *o, size_t n, int argc, char **argv,
                          ta_track *t)
{
    bool help;
    const char *pos[2];
    size_t n_pos = 0;
    if (opts_parse(command, o, n, argc, argv, 2, pos, 2, &n_pos, &help) != 0)
        return 2;
    if (help) {
        opts_help(command, "TRACK.yaml [options]", blurb, o, n);
        return 0;
    }
    if (n_pos != 1) {
        cli_error(command, "expected one TRACK.yaml (got %zu)", n_pos);
        return 2;
    }
    const opt *anywhere = opt_find(o, n, OPT_ALLOW_OUTSIDE_PROFILES_NAME);
    ta_track_load_options lo = {anywhere && anywhere->seen};
    return load_track(command, pos[0], &lo, t) != 0 ? 2 : -1;
}

static void text_number(FILE *out, const char *fmt, double x)
{
    if (isfinite(x))
        fprintf(out, fmt, x);
    else
        fputs("n/a", out);
}

static void write_params_json(FILE *out, const ta_speed_params *p, const char *indent)
{
    fprintf(out, "%s\"parameters\": {\"mass_kg\": ", indent);
    ta_json_number(out, p->mass_kg);
    fputs(", \"friction\": ", out);
    ta_json_number(out, p->friction_coeff);
    fputs(", \"drag_area_m2\": ", out);
    ta_json_number(out, p->drag_area_m2);
    fputs(", \"air_density_kgpm3\": ", out);
    ta_json_number(out, p->air_density_kgpm3);
    fputs(", \"gravity_mps2\": ", out);
    ta_json_number(out, p->gravity_mps2);
    fputs("}", out);
}

/* ------------------------------------------------------------------ speed */

static void speed_json(FILE *out, const ta_track *t, const ta_speed_profile *p)
{
    const ta_speed_result *r = &p->result;
    fputs("{\n  \"max_speed_mps\": ", out);
    ta_json_number(out, r->max_speed_mps);
    fputs(",\n  \"max_speed_station_m\": ", out);
    ta_json_number(out, r->max_speed_station_m);
    fputs(",\n  \"finish_time_s\": ", out);
    ta_json_number(out, r->stopped ? NAN : r->finish_time_s);
    fputs(",\n  \"stopped_at_m\": ", out);
    ta_json_number(out, r->stopped ? r->stopped_at_m : NAN);
    fputs(",\n  \"max_g_load\": ", out);
    ta_json_number(out, r->max_g_load);
    fputs(",\n  \"max_g_load_station_m\": ", out);
    ta_json_number(out, r->max_g_load_station_m);
    fputs(",\n  \"min_normal_g\": ", out);
    ta_json_number(out, r->min_normal_g);
    fputs(",\n  \"min_normal_station_m\": ", out);
    ta_json_number(out, r->min_normal_station_m);
    fprintf(out, ",\n  \"lift_off\": %s,\n  \"lift_off_station_m\": ", r->lift_off ? "true" : "false");
    ta_json_number(out, r->lift_off ? r->lift_off_station_m : NAN);
    fputs(",\n", out);
    write_params_json(out, &p->params, "  ");
    fputs(",\n  \"stations\": [", out);
    for (size_t i = 0; i < p->n_samples; i++) {
        const ta_speed_sample *s = &p->samples[i];
        fputs(i ? ",\n    {\"station_m\": " : "\n    {\"station_m\": ", out);
        ta_json_number(out, s->station_m);
        fputs(", \"speed_mps\": ", out);
        ta_json_number(out, s->speed_mps);
        fputs(", \"time_s\": ", out);
        ta_json_number(out, s->time_s);
        fputs(", \"g_load\": ", out);
        ta_json_number(out, s->g_load);
        fputs(", \"normal_g\": ", out);
        ta_json_number(out, s->normal_g);
        fputs("}", out);
    }
    fputs("\n  ],\n  \"sections\": [", out);
    int first = 1;
    for (size_t i = 0; i < t->n_sections; i++) {
        if (!t->sections[i].has_station)
            continue;
        const ta_speed_query *q = &p->sections[i];
        fputs(first ? "\n    {\"id\": " : ",\n    {\"id\": ", out);
        first = 0;
        ta_json_string(out, t->sections[i].id);
        fputs(", \"station_m\": ", out);
        ta_json_number(out, q->station_m);
        fputs(", \"predicted_speed_mps\": ", out);
        ta_json_number(out, q->reached ? q->at.speed_mps : NAN);
        fputs(", \"g_load\": ", out);
        ta_json_number(out, q->reached ? q->at.g_load : NAN);
        fputs("}", out);
    }
    fputs(first ? "]\n}\n" : "\n  ]\n}\n", out);
}

static void speed_csv(FILE *out, const ta_speed_profile *p)
{
    fputs("station_m,speed_mps,time_s,g_load,normal_g\n", out);
    for (size_t i = 0; i < p->n_samples; i++) {
        const ta_speed_sample *s = &p->samples[i];
        fprintf(out, "%.10g,%.10g,%.10g,%.10g,%.10g\n", s->station_m, s->speed_mps, s->time_s, s->g_load,
                s->normal_g);
    }
}

static void write_params_text(FILE *out, const ta_speed_params *p)
{
    fprintf(out, "mass %g kg, friction %g, drag area %g m^2, air density %g kg/m^3, g %g m/s^2\n", p->mass_kg,
            p->friction_coeff, p->drag_area_m2, p->air_density_kgpm3, p->gravity_mps2);
}

/* "track: NAME (FILE)", both from the input: escaped for the terminal (ta_text.h) */
static void write_track_line(FILE *out, const ta_track *t)
{
    fputs("track: ", out);
    ta_text_write(out, t->name);
    fputs(" (", out);
    ta_text_write(out, t->file);
    fputs(")\n", out);
}

static void speed_text(FILE *out, const ta_track *t, const ta_speed_profile *p, bool ranged)
{
    const ta_speed_result *r = &p->result;
    write_track_line(out, t);
    fprintf(out, "centreline: %g m from station %g to %g m, start speed %g m/s, %zu curves\n",
            r->last_station_m - r->first_station_m, r->first_station_m, r->last_station_m,
            t->centreline.start_speed_mps, t->centreline.n_curves);
    fputs(ranged ? "parameters (the fastest end of every range): " : "parameters: ", out);
    write_params_text(out, &p->params);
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

static bool has_range(const ta_speed_model *m)
{
    return m->mass_kg.lo != m->mass_kg.hi || m->friction_coeff.lo != m->friction_coeff.hi ||
           m->drag_area_m2.lo != m->drag_area_m2.hi || m->air_density_kgpm3.lo != m->air_density_kgpm3.hi;
}

int cmd_speed(int argc, char **argv)
{
    opt o[] = {
        MODEL_OPTIONS("(overrides speed_model)"),
        {"--sample-interval", OPT_NUMBER, "m", "distance between samples (text: 50 m unless given)", false, 0.01,
         10000, false, false, NULL, false, TA_SPEED_DEFAULT_INTERVAL_M, NULL},
        {"--format", OPT_CHOICE, "", "output format", false, 0, 0, false, false, "text|json|csv", false, 0, "text"},
        OPT_ALLOW_OUTSIDE_PROFILES,
    };
    enum { O_INTERVAL = N_MODEL, O_FORMAT };
    const size_t n = sizeof o / sizeof o[0];
    ta_track t;
    int early = parse_and_load("speed",
                               "Predict speed, time and load (N / m g) along the track's centreline (doc/physics.md section 9,\n"
                               "Mossner et al. 2011).  Where the speed_model gives a range, the fastest end is used:\n"
                               "lowest friction, drag area and air density, highest mass.",
                               o, n, argc, argv, &t);
    if (early >= 0)
        return early;
    apply_overrides(o, &t);
    const char *format = o[O_FORMAT].text;
    bool text = strcmp(format, "text") == 0;
    double interval = o[O_INTERVAL].seen || !text ? o[O_INTERVAL].number : 50.0;

    ta_speed_profile p;
    char msg[512];
    ta_status st = ta_speed_profile_compute(&t, NULL, interval, NULL, &p, msg, sizeof msg);
    int rc = 0;
    if (st != TA_OK) {
        cli_error("speed", "%s: %s", t.file, msg);
        rc = cli_exit_code(st);
    } else if (strcmp(format, "json") == 0) {
        speed_json(stdout, &t, &p);
    } else if (strcmp(format, "csv") == 0) {
        speed_csv(stdout, &p);
    } else {
        speed_text(stdout, &t, &p, has_range(&t.speed_model));
    }
    ta_speed_profile_free(&p);
    ta_track_free(&t);
    return rc;
}

/* ------------------------------------------------------------------ calibrate */

static void calibrate_json(FILE *out, const ta_track *t, const ta_calibration *c)
{
    fputs("{\n  \"friction\": ", out);
    ta_json_number(out, c->params.friction_coeff);
    fputs(",\n  \"friction_stderr\": ", out);
    ta_json_number(out, c->friction_stderr);
    fputs(",\n  \"drag_area_m2\": ", out);
    ta_json_number(out, c->params.drag_area_m2);
    fputs(",\n  \"drag_area_stderr_m2\": ", out);
    ta_json_number(out, c->drag_area_stderr_m2);
    fputs(",\n  \"rms_residual_s\": ", out);
    ta_json_number(out, c->rms_residual_s);
    fputs(",\n  \"residuals\": [", out);
    for (size_t i = 0; i < c->n_splits; i++) {
        fputs(i ? ",\n    {\"station_m\": " : "\n    {\"station_m\": ", out);
        ta_json_number(out, t->timing[i].station_m);
        fputs(", \"measured_s\": ", out);
        ta_json_number(out, t->timing[i].time_s);
        fputs(", \"predicted_s\": ", out);
        ta_json_number(out, c->predicted_s[i]);
        fputs("}", out);
    }
    fputs("\n  ],\n  \"max_speed_mps\": ", out);
    ta_json_number(out, c->max_speed_mps);
    fputs(",\n  \"max_speed_stderr_mps\": ", out);
    ta_json_number(out, c->max_speed_stderr_mps);
    fputs(",\n  \"max_speed_station_m\": ", out);
    ta_json_number(out, c->max_speed_station_m);
    fputs(",\n  \"last_split_m\": ", out);
    ta_json_number(out, c->last_split_m);
    fprintf(out, ",\n  \"max_speed_extrapolated\": %s", c->max_speed_extrapolated ? "true" : "false");
    fprintf(out, ",\n  \"degrees_of_freedom\": %d", c->dof);
    fputs(",\n  \"t95\": ", out);
    ta_json_number(out, c->t95);
    fprintf(out, ",\n  \"predictions\": %d", c->evaluations);
    fputs("\n}\n", out);
}

static void calibrate_text(FILE *out, const ta_track *t, const ta_calibration *c)
{
    write_track_line(out, t);
    fprintf(out, "calibration on %zu split times: %s, %d predictions\n", c->n_splits, c->method, c->evaluations);
    fprintf(out, "fixed: mass %g kg, air density %g kg/m^3", c->params.mass_kg, c->params.air_density_kgpm3);
    if (!c->fitted[0])
        fprintf(out, ", friction %g", c->params.friction_coeff);
    if (!c->fitted[1])
        fprintf(out, ", drag area %g m^2", c->params.drag_area_m2);
    fputs("\n\n", out);
    if (c->fitted[0]) {
        fprintf(out, "friction:   %.6f +- ", c->params.friction_coeff);
        text_number(out, "%.6f", c->friction_stderr);
        fputs("\n", out);
    }
    if (c->fitted[1]) {
        fprintf(out, "drag area:  %.6f +- ", c->params.drag_area_m2);
        text_number(out, "%.6f", c->drag_area_stderr_m2);
        fputs(" m^2\n", out);
    }
    char note[256];
    ta_calibration_uncertainty_note(c, note, sizeof note);
    fprintf(out, "(%s)\n", note);
    fputs("\n  station m   measured s  predicted s   residual s\n", out);
    for (size_t i = 0; i < c->n_splits; i++)
        fprintf(out, "  %9.1f   %10.3f   %10.4f   %+10.4f\n", t->timing[i].station_m, t->timing[i].time_s,
                c->predicted_s[i], c->predicted_s[i] - t->timing[i].time_s);
    fprintf(out, "rms residual: %.4f s\n", c->rms_residual_s);
    fprintf(out, "predicted max speed with these values: %.2f +- ", c->max_speed_mps);
    text_number(out, "%.2f", c->max_speed_stderr_mps);
    fprintf(out, " m/s (%.1f km/h) at station %.1f m\n", 3.6 * c->max_speed_mps, c->max_speed_station_m);
    ta_calibration_extrapolation_note(c, note, sizeof note);
    if (note[0])
        fprintf(out, "(%s)\n", note);
}

int cmd_calibrate(int argc, char **argv)
{
    opt o[] = {
        MODEL_OPTIONS("(fixed at this value, not fitted)"),
        {"--format", OPT_CHOICE, "", "output format", false, 0, 0, false, false, "text|json", false, 0, "text"},
        OPT_ALLOW_OUTSIDE_PROFILES,
    };
    enum { O_FORMAT = N_MODEL };
    const size_t n = sizeof o / sizeof o[0];
    ta_track t;
    int early = parse_and_load("calibrate",
                               "Fit friction and drag area (or one of them, the other fixed by its option) to the track's\n"
                               "timing splits: least squares with NLopt, standard errors from the Jacobian at the optimum,\n"
                               "and the predicted maximum speed with its propagated uncertainty.  Exit 3 when the fit\n"
                               "does not converge.",
                               o, n, argc, argv, &t);
    if (early >= 0)
        return early;
    if (t.n_timing < 2) {
        cli_error("calibrate", "%s: track '%s' has no timing splits (at least 2 are needed)", t.file, t.name);
        ta_track_free(&t);
        return 2;
    }
    apply_overrides(o, &t);
    ta_calib_options co;
    ta_calib_options_defaults(&t, &co);
    co.fit_friction = !o[O_FRICTION].seen;
    co.fit_drag_area = !o[O_DRAG].seen;
    int rc = 0;
    if (!co.fit_friction && !co.fit_drag_area) {
        cli_error("calibrate", "--friction and --drag-area both given: nothing left to fit");
        ta_track_free(&t);
        return 2;
    }
    ta_calibration c;
    char msg[512];
    ta_status st = ta_calibrate(&t, &co, &c, msg, sizeof msg);
    if (st != TA_OK) {
        cli_error("calibrate", "%s: %s", t.file, msg);
        rc = cli_exit_code(st);
    } else if (strcmp(o[O_FORMAT].text, "json") == 0) {
        calibrate_json(stdout, &t, &c);
    } else {
        calibrate_text(stdout, &t, &c);
    }
    ta_calibration_free(&c);
    ta_track_free(&t);
    return rc;
}
