/*
 * cmd_speed.c - `speed` (the predicted speed and load along a track's
 * centreline) and `calibrate` (friction and drag area fitted to the track's
 * split times): their options and the dispatch; the writers are
 * src/report/speed_output.c's.  Everything is computed before anything is
 * written, so an error leaves stdout empty.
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

/* The speed-model overrides both commands take; indices into their tables. */
enum { O_FRICTION, O_DRAG, O_MASS, O_RHO, N_MODEL };

#define MODEL_OPTIONS(what)                                                                                 \
    {.name = "--friction", .kind = OPT_NUMBER, .unit = "", .help = "ice friction coefficient " what, .min = 0, \
     .max = 0.1, .number = NAN},                                                                            \
    {.name = "--drag-area", .kind = OPT_NUMBER, .unit = "m^2", .help = "drag area C_d A " what, .min = 0,     \
     .max = 2, .number = NAN},                                                                              \
    {.name = "--mass", .kind = OPT_NUMBER, .unit = "kg", .help = "mass of sled and slider (overrides speed_model)", \
     .min = 1, .max = 1000, .number = NAN},                                                                 \
    {.name = "--air-density", .kind = OPT_NUMBER, .unit = "kg/m^3", .help = "air density (overrides speed_model)", \
     .min = 0.5, .max = 1.6, .number = NAN}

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

int cmd_speed(int argc, char **argv)
{
    opt o[] = {
        MODEL_OPTIONS("(overrides speed_model)"),
        {.name = "--sample-interval", .kind = OPT_NUMBER, .unit = "m",
         .help = "distance between samples (text: 50 m unless given)", .min = 0.01, .max = 10000,
         .number = TA_SPEED_DEFAULT_INTERVAL_M},
        {.name = "--format", .kind = OPT_CHOICE, .unit = "", .help = "output format", .choices = "text|json|csv",
         .text = "text"},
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

    ta_speed_prediction p;
    char msg[512];
    ta_status st = ta_speed_prediction_compute(&t, NULL, interval, NULL, &p, msg, sizeof msg);
    int rc = 0;
    if (st != TA_OK) {
        cli_error("speed", "%s: %s", t.file, msg);
        rc = cli_exit_code(st);
    } else if (strcmp(format, "json") == 0) {
        ta_write_speed_json(stdout, &t, &p);
    } else if (strcmp(format, "csv") == 0) {
        ta_write_speed_csv(stdout, &p);
    } else {
        ta_write_speed_text(stdout, &t, &p);
    }
    ta_speed_prediction_free(&p);
    ta_track_free(&t);
    return rc;
}

/* ------------------------------------------------------------------ calibrate */

int cmd_calibrate(int argc, char **argv)
{
    opt o[] = {
        MODEL_OPTIONS("(fixed at this value, not fitted)"),
        {.name = "--format", .kind = OPT_CHOICE, .unit = "", .help = "output format", .choices = "text|json",
         .text = "text"},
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
        ta_write_calibration_json(stdout, &t, &c);
    } else {
        ta_write_calibration_text(stdout, &t, &c);
    }
    ta_calibration_free(&c);
    ta_track_free(&t);
    return rc;
}
