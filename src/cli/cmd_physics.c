/*
 * cmd_physics.c - `simulate`, `sweep`, `critical` and `sensitivity`: the
 * engine on one cross-section given on the command line.  All results are
 * computed before anything is written, so an error leaves stdout empty; the
 * library's writers (ta_report.h) write them.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_error.h"
#include "commands.h"
#include "options.h"
#include "ta_model.h"
#include "ta_profile.h"
#include "ta_report.h"
#include "ta_search.h"
#include "ta_sim.h"

#define DEG2RAD (M_PI / 180.0)

/* The physical options shared by the three commands; indices into the table. */
enum { O_TURN, O_FILLET, O_PROFILE, O_SPEED, O_SLOPE, O_MASS, O_FRICTION, O_COM, O_FORMAT, N_PHYS };

#define PHYSICAL_OPTIONS(formats)                                                                                    \
    {.name = "--turn-radius", .kind = OPT_NUMBER, .unit = "m",                                                       \
     .help = "turn radius R at the section (with --profile: of the profile's y = 0)", .required = true, .min = 0,    \
     .max = 10000, .min_open = true},                                                                                \
    {.name = "--fillet-radius", .kind = OPT_NUMBER, .unit = "m",                                                     \
     .help = "fillet radius r of a quarter-circle fillet, smaller than R", .min = TA_MIN_FILLET_RADIUS_M,            \
     .max = 10000},                                                                                                  \
    {.name = "--profile", .kind = OPT_STRING, .unit = "",                                                            \
     .help = "measured cross-section, CSV y_m,z_m (instead of --fillet-radius)"},                                    \
    {.name = "--speed", .kind = OPT_NUMBER, .unit = "m/s", .help = "speed at first contact", .required = true,       \
     .min = 0, .max = 100, .min_open = true},                                                                        \
    {.name = "--slope", .kind = OPT_NUMBER, .unit = "rad", .help = "floor slope along the track, downhill positive", \
     .min = -0.5, .max = 0.5},                                                                                       \
    {.name = "--mass", .kind = OPT_NUMBER, .unit = "kg", .help = "mass of slider and sled (forces only)", .min = 0,  \
     .max = 1000, .min_open = true, .number = 110.0},                                                                \
    {.name = "--friction", .kind = OPT_NUMBER, .unit = "", .help = "ice friction coefficient", .min = 0,             \
     .max = 0.5},                                                                                                    \
    {.name = "--com-fraction", .kind = OPT_NUMBER, .unit = "",                                                       \
     .help = "share of the runner's launch speed the centre of mass gets", .min = 0, .max = 1, .min_open = true,     \
     .number = 1.0},                                                                                                 \
    {.name = "--format", .kind = OPT_CHOICE, .unit = "", .help = "output format", .choices = formats,                \
     .text = "text"}

/* The measured profile of --profile, if any: the surface points into it, so
 * it lives until the command returns (see the cmd_* wrappers at the end). */
static ta_profile *cli_profile;

/* The surface of --profile FILE at turn radius R0 and slope; 0 or an exit code. */
static int profile_surface(const char *command, const opt *o, ta_surface *s)
{
    ta_diag_list diags;
    ta_diag_init(&diags);
    ta_profile_points pts;
    ta_status st = ta_profile_csv_load(o[O_PROFILE].text, &pts, &diags);
    if (st != TA_OK) {
        cli_diags(&diags);
        ta_diag_free(&diags);
        return cli_exit_code(st);
    }
    ta_diag_free(&diags);
    char msg[512];
    st = ta_profile_create(pts.y_m, pts.z_m, pts.n, &cli_profile, msg, sizeof msg);
    ta_profile_points_free(&pts);
    if (st != TA_OK)
        return cli_fail(command, st, "--profile %s: %s", o[O_PROFILE].text, msg);
    if (ta_profile_surface(cli_profile, o[O_TURN].number, o[O_SLOPE].number, s, msg, sizeof msg) != TA_OK) {
        cli_error(command, "--profile %s: %s", o[O_PROFILE].text, msg);
        return CLI_EXIT_INPUT;
    }
    return 0;
}

/* Build the simulation input from parsed options: a quarter circle
 * (--fillet-radius, smaller than the turn radius) or a measured profile. */
static int input_from(const char *command, const opt *o, ta_sim_input *in)
{
    if (o[O_FILLET].seen == o[O_PROFILE].seen) {
        cli_error(command, "give the cross-section as --fillet-radius r or as --profile FILE.csv (%s)",
                     o[O_FILLET].seen ? "not both" : "neither was given");
        return 2;
    }
    if (o[O_PROFILE].seen) {
        ta_sim_input_defaults(in);
        int rc = profile_surface(command, o, &in->surface);
        if (rc != 0)
            return rc;
        in->speed_mps = o[O_SPEED].number;
        in->mass_kg = o[O_MASS].number;
        in->friction_coeff = o[O_FRICTION].number;
        in->com_fraction = o[O_COM].number;
        return 0;
    }
    if (o[O_FILLET].number >= o[O_TURN].number) {
        cli_error(command, "--fillet-radius: must be > 0 m and smaller than --turn-radius %g m (got %g)",
                     o[O_TURN].number, o[O_FILLET].number);
        return 2;
    }
    ta_sim_input_defaults(in);
    double p[TA_SHAPE_MAX_PARAMS] = {0};
    p[TA_PARAM_TURN_RADIUS] = o[O_TURN].number;
    p[TA_PARAM_FILLET_RADIUS] = o[O_FILLET].number;
    p[TA_PARAM_SLOPE] = o[O_SLOPE].number;
    char why[256];
    if (ta_surface_build(&ta_shape_quarter_circle, NULL, p, &in->surface, why, sizeof why) != TA_OK) {
        cli_error(command, "%s", why);
        return 2;
    }
    in->speed_mps = o[O_SPEED].number;
    in->mass_kg = o[O_MASS].number;
    in->friction_coeff = o[O_FRICTION].number;
    in->com_fraction = o[O_COM].number;
    return 0;
}

static ta_sim *make_sim(const char *command)
{
    char msg[256];
    ta_sim *sim;
    if (ta_sim_create(NULL, &sim, msg, sizeof msg) != TA_OK)
        cli_error(command, "%s", msg);
    return sim;
}

static int sim_failed(const char *command, ta_status st, const ta_sim *sim)
{
    return cli_fail(command, st, "%s", ta_sim_error(sim));
}

/* ------------------------------------------------------------- simulate */

/* What the entry point O does: h_z with O at either end of the
 * toe's band, dh_z/dO by central differences over +-1 mm (or the band, if
 * narrower), and the normal force at first contact from the curvature of
 * the points at the toe, m (w^2 kappa + g cos(floor)) with w = s0 sin(gamma). */
static ta_status entry_effect(ta_sim *sim, const ta_sim_input *in, ta_profile_entry_result *e)
{
    memset(e, 0, sizeof *e);
    const double band = ta_profile_entry_band_m(cli_profile), d = fmin(band, 1e-3);
    const double shifts[4] = {-band, band, -d, d};
    double h[4];
    for (int k = 0; k < 4; k++) {
        ta_sim_input x = *in;
        if (ta_surface_with_param(&in->surface, TA_PARAM_ENTRY_POINT, shifts[k], &x.surface, NULL, 0) != TA_OK)
            return TA_ERR_NUMERIC;
        ta_sim_result r;
        ta_status st = ta_sim_run(sim, &x, &r, 0.0, NULL, NULL);
        if (st != TA_OK)
            return st;
        h[k] = r.zenith_height_m;
    }
    e->zenith_band_lo_m = h[0];
    e->zenith_band_hi_m = h[1];
    e->dhz_dO = d > 0.0 ? (h[3] - h[2]) / (2.0 * d) : 0.0;
    e->normal_force_first_N =
        ta_profile_first_contact_N(cli_profile, in->speed_mps, in->entry_angle_rad, in->mass_kg, in->gravity_mps2);
    e->normal_force_first_stderr_N =
        ta_profile_first_contact_stderr_N(cli_profile, in->speed_mps, in->entry_angle_rad, in->mass_kg);
    return TA_OK;
}

#define MAX_SAMPLES 1000000  /* ~80 MB; a finer --sample-interval would run for minutes */
/* Finer than this is never useful (a contact lasts milliseconds, MAX_SAMPLES
 * caps the count) and, below ~1e-22 s, made CVODE's first output time land
 * inside its root tolerance at t0 so that the contact "ended" there. */
#define MIN_SAMPLE_INTERVAL_S 1e-9

static int simulate_command(int argc, char **argv)
{
    opt o[] = {
        PHYSICAL_OPTIONS("text|json|csv"),
        {.name = "--angle", .kind = OPT_NUMBER, .unit = "deg", .help = "entry angle from the along-track direction",
         .required = true, .min = TA_MIN_ENTRY_ANGLE_DEG, .max = 90, .max_open = true},
        {.name = "--sample-interval", .kind = OPT_NUMBER, .unit = "s",
         .help = "csv: time between samples of the contact phase", .min = MIN_SAMPLE_INTERVAL_S, .max = 1,
         .number = 0.0005},
    };
    const size_t n = sizeof o / sizeof o[0];
    bool help;
    if (opts_parse("simulate", o, n, argc, argv, 2, NULL, 0, NULL, &help) != 0)
        return 2;
    if (help) {
        opts_help("simulate", "--turn-radius R (--fillet-radius r | --profile FILE.csv) --speed S --angle DEG [options]",
                     "Simulate one runner contact with the fillet and its ballistic flight: CVODE, or on a level floor without\nfriction the exact level-floor reduction (doc/physics.md 4, 8).\n"
                     "csv prints the time history of the contact (the data behind the paper's Figs. 4, 5).",
                     o, n);
        return 0;
    }
    ta_sim_input in;
    int in_rc = input_from("simulate", o, &in);
    if (in_rc != 0)
        return in_rc;
    in.entry_angle_rad = o[N_PHYS].number * DEG2RAD;
    const char *format = o[O_FORMAT].text;
    int csv = strcmp(format, "csv") == 0;

    ta_sim *sim = make_sim("simulate");
    if (!sim)
        return 3;
    ta_sim_result res;
    ta_sample_list buf = {.max = MAX_SAMPLES};
    ta_status st = ta_sim_run(sim, &in, &res, csv ? o[N_PHYS + 1].number : 0.0, csv ? ta_sample_list_keep : NULL,
                              &buf);
    int rc = 0;
    if (st != TA_OK) {
        rc = sim_failed("simulate", st, sim);
    } else if (buf.full) {
        cli_error("simulate", "--sample-interval: the contact lasts %g s, more than %d samples of %g s; "
                     "use a larger --sample-interval", res.contact_time_s, MAX_SAMPLES, o[N_PHYS + 1].number);
        rc = 2;
    } else if (buf.oom) {
        rc = cli_fail("simulate", TA_ERR_NOMEM, "out of memory storing samples (use a larger --sample-interval)");
    } else if (csv) {
        ta_write_samples_csv(stdout, buf.items, buf.count);
    } else {
        ta_profile_entry_result ent;
        if (cli_profile && entry_effect(sim, &in, &ent) != TA_OK)
            rc = sim_failed("simulate", TA_ERR_NUMERIC, sim);
        else if (strcmp(format, "json") == 0)
            ta_write_simulate_profile_json(stdout, o[N_PHYS].number, &res, cli_profile, &ent);
        else {
            ta_write_sim_text(stdout, &in, &res);
            if (cli_profile)
                ta_write_profile_entry_text(stdout, cli_profile, &ent);
        }
    }
    ta_sample_list_free(&buf);
    ta_sim_free(sim);
    return rc;
}

/* ---------------------------------------------------------------- sweep */

static int sweep_command(int argc, char **argv)
{
    opt o[] = {
        PHYSICAL_OPTIONS("text|json|csv"),
        {.name = "--from", .kind = OPT_NUMBER, .unit = "deg", .help = "first entry angle",
         .min = TA_MIN_ENTRY_ANGLE_DEG, .max = 90, .max_open = true, .number = 0.1},
        {.name = "--to", .kind = OPT_NUMBER, .unit = "deg", .help = "last entry angle",
         .min = TA_MIN_ENTRY_ANGLE_DEG, .max = 90, .max_open = true, .number = 10.0},
        {.name = "--steps", .kind = OPT_INTEGER, .unit = "",
         .help = "number of angles (evenly spaced, both ends included)", .min = 1, .max = 100000, .number = 100},
    };
    const size_t n = sizeof o / sizeof o[0];
    bool help;
    if (opts_parse("sweep", o, n, argc, argv, 2, NULL, 0, NULL, &help) != 0)
        return 2;
    if (help) {
        opts_help("sweep", "--turn-radius R (--fillet-radius r | --profile FILE.csv) --speed S [--from DEG --to DEG --steps N]",
                     "Simulate a range of entry angles: the paper's Fig. 6 (release latitude, launch speed,\n"
                     "zenith height, contact time, and how contact ends).",
                     o, n);
        return 0;
    }
    ta_sim_input in;
    int in_rc = input_from("sweep", o, &in);
    if (in_rc != 0)
        return in_rc;
    double from = o[N_PHYS].number, to = o[N_PHYS + 1].number;
    size_t steps = (size_t)o[N_PHYS + 2].number;
    if (to < from) {
        cli_error("sweep", "--to: must be >= --from %g deg (got %g)", from, to);
        return 2;
    }
    double *angles = malloc(steps * sizeof *angles);
    ta_sim_result *rows = malloc(steps * sizeof *rows);
    ta_sim *sim = angles && rows ? make_sim("sweep") : NULL;
    int rc = 0;
    if (!sim) {
        if (!angles || !rows)
            cli_error("sweep", "out of memory");
        rc = cli_exit_code(TA_ERR_NOMEM);
    }
    if (rc == 0) {
        /* independent angles: one batch (ta_sim_run_batch) */
        for (size_t i = 0; i < steps; i++)
            angles[i] = steps == 1 ? from : from + (to - from) * (double)i / (double)(steps - 1);
        size_t bad = 0;
        ta_status st = ta_zenith_batch(sim, &in, angles, steps, rows, &bad);
        if (st != TA_OK)
            rc = cli_fail("sweep", st, "at --angle %g: %s", angles[bad], ta_sim_error(sim));
    }
    if (rc == 0) {
        const char *format = o[O_FORMAT].text;
        if (strcmp(format, "json") == 0)
            ta_write_sweep_json(stdout, angles, rows, steps);
        else if (strcmp(format, "csv") == 0)
            ta_write_sweep_csv(stdout, angles, rows, steps);
        else
            ta_write_sweep_text(stdout, &in, angles, rows, steps);
    }
    ta_sim_free(sim);
    free(angles);
    free(rows);
    return rc;
}

/* ------------------------------------------------------------- critical */

static int critical_command(int argc, char **argv)
{
    opt o[] = {
        PHYSICAL_OPTIONS("text|json"),
        {.name = "--wall-height", .kind = OPT_NUMBER, .unit = "m", .help = "exit wall height the flight must clear",
         .required = true, .min = 0, .max = 100, .min_open = true},
        {.name = "--max-angle", .kind = OPT_NUMBER, .unit = "deg", .help = "search the entry angle up to this",
         .min = 0, .max = 90, .min_open = true, .max_open = true, .number = TA_CRITICAL_MAX_DEG},
    };
    const size_t n = sizeof o / sizeof o[0];
    bool help;
    if (opts_parse("critical", o, n, argc, argv, 2, NULL, 0, NULL, &help) != 0)
        return 2;
    if (help) {
        opts_help("critical", "--turn-radius R (--fillet-radius r | --profile FILE.csv) --speed S --wall-height H [options]",
                     "Find the smallest entry angle at which the zenith height reaches the exit wall height\n"
                     "(coarse scan, then NLopt LN_COBYLA inside the first bracket, to 1e-7 deg).",
                     o, n);
        return 0;
    }
    ta_sim_input in;
    int in_rc = input_from("critical", o, &in);
    if (in_rc != 0)
        return in_rc;
    ta_sim *sim = make_sim("critical");
    if (!sim)
        return 3;
    ta_critical c;
    char msg[512];
    double wall = o[N_PHYS].number, max_deg = o[N_PHYS + 1].number;
    ta_status st = ta_critical_angle(sim, &in, wall, max_deg, &c, msg, sizeof msg);
    ta_sim_free(sim);
    if (st != TA_OK)
        return cli_fail("critical", st, "%s", msg);
    if (strcmp(o[O_FORMAT].text, "json") == 0)
        ta_write_critical_json(stdout, &c, wall, max_deg);
    else
        ta_write_critical_text(stdout, &c, wall, max_deg);
    return 0;
}

/* ---------------------------------------------------------- sensitivity */

static int sensitivity_command(int argc, char **argv)
{
    opt o[] = {
        PHYSICAL_OPTIONS("text|json"),
        {.name = "--angle", .kind = OPT_NUMBER, .unit = "deg", .help = "nominal entry angle", .required = true,
         .min = TA_MIN_ENTRY_ANGLE_DEG, .max = 90, .max_open = true},
        {.name = "--wall-height", .kind = OPT_NUMBER, .unit = "m",
         .help = "exit wall height, for the critical angle", .min = 0, .max = 100, .min_open = true, .number = 1.0},
    };
    /* the central differences step the speed up by TA_SENS_REL_STEP */
    o[O_SPEED].max = TA_SENS_MAX_SPEED_MPS;
    const size_t n = sizeof o / sizeof o[0];
    bool help;
    if (opts_parse("sensitivity", o, n, argc, argv, 2, NULL, 0, NULL, &help) != 0)
        return 2;
    if (help) {
        opts_help("sensitivity", "--turn-radius R (--fillet-radius r | --profile FILE.csv) --speed S --angle DEG [--wall-height H]",
                     "Elasticities (% change per % change) of the zenith height and of the critical angle with\n"
                     "respect to each parameter, by central differences checked at two step sizes.\n"
                     "For the slope (often 0) derivatives are given instead: dh_z/dbeta in m/rad and\n"
                     "dgamma_c/dbeta in deg/rad.",
                     o, n);
        return 0;
    }
    ta_sim_input in;
    int in_rc = input_from("sensitivity", o, &in);
    if (in_rc != 0)
        return in_rc;
    in.entry_angle_rad = o[N_PHYS].number * DEG2RAD;
    ta_sim *sim = make_sim("sensitivity");
    if (!sim)
        return 3;
    ta_sensitivity s;
    char msg[512];
    ta_status st = ta_sensitivity_at(sim, &in, o[N_PHYS + 1].number, NULL, &s, msg, sizeof msg);
    ta_sim_free(sim);
    if (st != TA_OK)
        return cli_fail("sensitivity", st, "%s", msg);
    if (strcmp(o[O_FORMAT].text, "json") == 0) {
        printf("{\n");
        ta_write_sensitivity_json(stdout, &s, "");
        printf("}\n");
        return 0;
    }
    ta_write_sensitivity_text(stdout, &s, o[N_PHYS].number, o[N_PHYS + 1].number);
    return 0;
}

/* ------------------------------------------------------------ wrappers */

/* Each command, then the profile its input pointed into is freed. */
static int with_profile(int (*command)(int, char **), int argc, char **argv)
{
    int rc = command(argc, argv);
    ta_profile_free(cli_profile);
    cli_profile = NULL;
    return rc;
}

int cmd_simulate(int argc, char **argv) { return with_profile(simulate_command, argc, argv); }
int cmd_sweep(int argc, char **argv) { return with_profile(sweep_command, argc, argv); }
int cmd_critical(int argc, char **argv) { return with_profile(critical_command, argc, argv); }
int cmd_sensitivity(int argc, char **argv) { return with_profile(sensitivity_command, argc, argv); }
