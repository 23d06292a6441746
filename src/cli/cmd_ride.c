/*
 * cmd_ride.c - `ride`: one point mass (doc/physics.md section 10) or the
 * steered sled (section 11, --model sled) over the whole track surface, from
 * the start or from --from STATION at the section 9 model's speed there.
 * Everything is computed before anything is written, so an error leaves
 * stdout empty; the writers are src/report/ride_output.c's.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_error.h"
#include "commands.h"
#include "datadir.h"
#include "options.h"
#include "ta_report.h"
#include "ta_ride.h"
#include "ta_speed.h"

#define CMD "ride"

/* ------------------------------------------------------------------ the command */

/* The section 9 model's speed at station `at` with the ride's parameters. */
static int speed_at(const ta_track *t, const ta_speed_params *p, double at, double *v)
{
    char msg[512];
    ta_speed_solver *sv = ta_speed_solver_create(NULL, msg, sizeof msg);
    if (!sv)
        return cli_fail(CMD, TA_ERR_NOMEM, "%s", msg);
    ta_speed_query q = { .station_m = at };
    ta_speed_result res;
    ta_status st = ta_speed_predict(sv, &t->centreline, p, 0.0, NULL, NULL, &q, 1, &res);
    int rc = 0;
    if (st != TA_OK)
        rc = cli_fail(CMD, st, "%s: the speed model: %s", t->file, ta_speed_error(sv));
    else if (!q.reached)
        rc = cli_fail(CMD, TA_ERR_INPUT, "--from: the sled stops at station %g m, before %g m", res.stopped_at_m, at);
    else
        *v = q.at.speed_mps;
    ta_speed_solver_free(sv);
    return rc;
}

int cmd_ride(int argc, char **argv)
{
    opt o[] = {
        {.name = "--from", .kind = OPT_NUMBER, .unit = "m",
         .help = "start station (default: the first grade station, at the start speed)", .min = -1e5, .max = 1e5,
         .number = NAN},
        {.name = "--lateral-offset", .kind = OPT_NUMBER, .unit = "m",
         .help = "start offset on the floor, positive left", .min = -10, .max = 10},
        {.name = "--lateral-speed", .kind = OPT_NUMBER, .unit = "m/s", .help = "start lateral speed, positive left",
         .min = -30, .max = 30},
        {.name = "--friction", .kind = OPT_NUMBER, .unit = "",
         .help = "ice friction coefficient (default: the speed_model's fastest end)", .min = 0, .max = 0.1,
         .number = NAN},
        {.name = "--drag-area", .kind = OPT_NUMBER, .unit = "m^2",
         .help = "drag area C_d A (default: the speed_model's fastest end)", .min = 0, .max = 2, .number = NAN},
        {.name = "--sample-interval", .kind = OPT_NUMBER, .unit = "m", .help = "distance between samples",
         .min = 0.01, .max = 10000, .number = 5.0},
        {.name = "--format", .kind = OPT_CHOICE, .unit = "", .help = "output format", .choices = "text|json|csv",
         .text = "text"},
        {.name = "--rules", .kind = OPT_STRING, .unit = "FILE|NAME",
         .help = "rule set (a file, or the NAME of one on the data path) whose ride.contact_window_m matches "
                 "contacts to sections (default: the ride block's default, 10 m), and whose ride.model and "
                 "ride.driver the ride takes"},
        {.name = "--model", .kind = OPT_CHOICE, .unit = "",
         .help = "the passive point mass (section 10) or the steered sled (section 11); default: the rules' "
                 "ride.model, else point_mass",
         .choices = "point_mass|sled", .text = "point_mass"},
        {.name = "--grip", .kind = OPT_NUMBER, .unit = "",
         .help = "sled: the runners' grip mu_lat (default: the speed_model's grip, its lowest end)", .min = 0,
         .max = TA_RIDE_GRIP_MAX, .number = NAN},
        {.name = "--slip-speed", .kind = OPT_NUMBER, .unit = "m/s",
         .help = "sled: the grip's slip speed v_c (default: the speed_model's grip_slip_speed, 0.1)",
         .min = TA_RIDE_SLIP_SPEED_MIN_MPS, .max = TA_RIDE_SLIP_SPEED_MAX_MPS, .number = NAN},
        {.name = "--lag", .kind = OPT_NUMBER, .unit = "s",
         .help = "sled: the driver's steering lag tau (default: the rules' ride.driver.lag_s, 0.2)",
         .min = TA_RIDE_LAG_MIN_S, .max = TA_RIDE_TIME_MAX_S, .number = NAN},
        {.name = "--anticipation", .kind = OPT_NUMBER, .unit = "s",
         .help = "sled: the lag the driver's feed-forward anticipates tau_a (default: ride.driver.anticipation_s, "
                 "0.2; 0: an uncompensated lag)",
         .min = 0, .max = TA_RIDE_TIME_MAX_S, .number = NAN},
        {.name = "--late-steer", .kind = OPT_NUMBER, .unit = "s",
         .help = "sled: the feed-forward this late (< 0: early)", .min = -TA_RIDE_TIME_MAX_S,
         .max = TA_RIDE_TIME_MAX_S},
        {.name = "--heading-kick", .kind = OPT_NUMBER, .unit = "deg",
         .help = "sled: a heading kick towards the curve's inside at --kick-station", .min = -TA_RIDE_HEADING_ERROR_MAX_DEG,
         .max = TA_RIDE_HEADING_ERROR_MAX_DEG},
        {.name = "--kick-station", .kind = OPT_NUMBER, .unit = "m", .help = "sled: where the heading kick happens",
         .min = -1e5, .max = 1e5, .number = NAN},
        {.name = "--offset", .kind = OPT_NUMBER, .unit = "m",
         .help = "sled: the driver's aim this far up the outer bank", .min = -TA_RIDE_OFFSET_MAX_M,
         .max = TA_RIDE_OFFSET_MAX_M},
    };
    enum { O_FROM, O_OFFSET, O_LSPEED, O_FRICTION, O_DRAG, O_INTERVAL, O_FORMAT, O_RULES, O_MODEL, O_GRIP, O_SLIP,
           O_LAG, O_ANTICIPATION, O_LATE, O_KICK, O_KICK_AT, O_AIM_OFFSET };
    const size_t n = sizeof o / sizeof o[0];
    bool help;
    const char *pos[2];
    size_t n_pos = 0;
    if (opts_parse(CMD, o, n, argc, argv, 2, pos, 2, &n_pos, &help) != 0)
        return 2;
    if (help) {
        opts_help(CMD, "TRACK.yaml [options]",
                  "Ride one point mass over the whole track surface (doc/physics.md section 10), or with\n"
                  "--model sled the steered sled of section 11 (runners that grip, a driver who follows the\n"
                  "quasi-static line; the --grip ... --offset options are its): the\n"
                  "centreline of section 9 carrying the cross-sections of centreline.cross_sections.\n"
                  "Gravity, the normal force, ice friction and drag; the line through each curve, the\n"
                  "highest point on each bank against its wall, and each contact with a fillet (station,\n"
                  "side, speed, entry angle).  Ends at the finish, or where the sled overtops a wall, leaves\n"
                  "the ice (airborne) or stops.  Contacts are matched to the track's sections on that wall\n"
                  "within the rules' ride.contact_window_m (--rules; without it the default, 10 m).",
                  o, n);
        return 0;
    }
    if (n_pos != 1)
        return cli_fail(CMD, TA_ERR_INPUT, "expected one TRACK.yaml (got %zu)", n_pos);
    /* the contact window: the rules' ride block (its default without one) */
    ta_ride_rules rules;
    ta_ride_rules_defaults(&rules);
    ta_ride_rules_model_defaults(&rules);
    ta_diag_list diags;
    ta_diag_init(&diags);
    if (o[O_RULES].seen) {
        ta_rules rs;
        bool by_name, nomem;
        char *found = cli_rules_resolve(o[O_RULES].text, &by_name, &nomem);
        if (nomem)
            return cli_fail(CMD, TA_ERR_NOMEM, "out of memory");
        ta_status rst = ta_rules_load(found ? found : o[O_RULES].text, &rs, &diags);
        free(found);
        cli_diags(&diags);
        ta_diag_free(&diags);
        if (rst != TA_OK)
            return cli_exit_code(rst);
        rules = rs.ride;
        ta_rules_free(&rs);
        ta_diag_init(&diags);
    }
    ta_track t;
    ta_status ls = ta_track_load(pos[0], &t, &diags);
    cli_diags(&diags);
    ta_diag_free(&diags);
    if (ls != TA_OK)
        return cli_exit_code(ls);
    int rc = 0;
    if (!t.has_centreline)
        rc = cli_fail(CMD, TA_ERR_INPUT, "%s: track '%s' has no centreline (see tracks/README.md, \"The centreline\")",
                      t.file, t.name);
    else if (!t.has_surface)
        rc = cli_fail(CMD, TA_ERR_INPUT,
                      "%s: track '%s' has no centreline.cross_sections and centreline.floor_width (the ride's "
                      "surface; see tracks/README.md, \"The track surface\")",
                      t.file, t.name);
    if (rc) {
        ta_track_free(&t);
        return rc;
    }
    ta_ride_start start;
    memset(&start, 0, sizeof start);
    ta_ride_start *st = &start;
    ta_ride_result ride;
    ta_track_speed_params(&t, &st->params);
    /* + 0.0: a "-0" given makes 0, not "-0" in the text and csv */
    if (o[O_FRICTION].seen)
        st->params.friction_coeff = o[O_FRICTION].number + 0.0;
    if (o[O_DRAG].seen)
        st->params.drag_area_m2 = o[O_DRAG].number + 0.0;
    const ta_centreline *c = &t.centreline;
    const double first = c->grade[0].station_m, last = c->grade[c->n_grade - 1].station_m;
    const double half_w = 0.5 * t.surface.floor_width_m;
    st->station_m = o[O_FROM].seen ? o[O_FROM].number + 0.0 : first;
    st->lateral_m = o[O_OFFSET].number + 0.0;
    st->lateral_speed_mps = o[O_LSPEED].number + 0.0;
    st->sample_interval_m = o[O_INTERVAL].number;
    st->speed_mps = c->start_speed_mps;
    /* the model: --model, else the rules'; the sled's parameters: the options,
     * else the track's grip and the rules' driver */
    st->model = o[O_MODEL].seen ? (strcmp(o[O_MODEL].text, "sled") == 0 ? TA_RIDE_SLED : TA_RIDE_POINT_MASS)
                                : rules.model;
    ta_ride_sled_defaults(&st->sled);
    st->sled.grip = o[O_GRIP].seen ? o[O_GRIP].number + 0.0 : t.grip.lo;
    st->sled.slip_speed_mps = o[O_SLIP].seen ? o[O_SLIP].number : t.grip_slip_speed_mps;
    st->sled.driver = rules.driver;
    if (o[O_LAG].seen)
        st->sled.driver.lag_s = o[O_LAG].number;
    if (o[O_ANTICIPATION].seen)
        st->sled.driver.anticipation_s = o[O_ANTICIPATION].number + 0.0;
    st->sled.errors.late_steer_s = o[O_LATE].number + 0.0;
    st->sled.errors.heading_kick_deg = o[O_KICK].number + 0.0;
    st->sled.errors.kick_station_m = o[O_KICK_AT].seen ? o[O_KICK_AT].number + 0.0 : 0.0;
    st->sled.errors.offset_m = o[O_AIM_OFFSET].number + 0.0;
    static const int sled_only[] = { O_GRIP, O_SLIP, O_LAG, O_ANTICIPATION, O_LATE, O_KICK, O_KICK_AT, O_AIM_OFFSET };
    for (size_t i = 0; i < sizeof sled_only / sizeof *sled_only && !rc; i++)
        if (o[sled_only[i]].seen && st->model != TA_RIDE_SLED)
            rc = cli_fail(CMD, TA_ERR_INPUT, "%s: only for the sled (--model sled, or rules with ride.model: sled)",
                          o[sled_only[i]].name);
    if (!rc && o[O_KICK].seen != o[O_KICK_AT].seen)
        rc = cli_fail(CMD, TA_ERR_INPUT, "%s: needs %s too", o[O_KICK].seen ? "--heading-kick" : "--kick-station",
                      o[O_KICK].seen ? "--kick-station" : "--heading-kick");
    if (rc)
        ;
    else if (!(st->station_m >= first && st->station_m < last))
        rc = cli_fail(CMD, TA_ERR_INPUT, "--from: must be inside the centreline [%g, %g) m (got %.10g)", first, last,
                      st->station_m);
    else if (fabs(st->lateral_m) > half_w)
        rc = cli_fail(CMD, TA_ERR_INPUT, "--lateral-offset: must be on the floor, within +-%.10g m (got %.10g)", half_w,
                      st->lateral_m);
    else if ((last - st->station_m) / st->sample_interval_m > 1e6)
        rc = cli_fail(CMD, TA_ERR_INPUT, "--sample-interval: gives more than 1,000,000 samples (got %g m)",
                      st->sample_interval_m);
    else if (st->station_m > first)
        rc = speed_at(&t, &st->params, st->station_m, &st->speed_mps);
    if (!rc && !(fabs(st->lateral_speed_mps) < st->speed_mps))
        rc = cli_fail(CMD, TA_ERR_INPUT, "--lateral-speed: must be smaller than the speed %.10g m/s at the start (got %.10g)",
                      st->speed_mps, st->lateral_speed_mps);
    if (!rc) {
        char msg[512];
        ta_status s = ta_ride_run(c, &t.surface, st, &ride, msg, sizeof msg);
        if (s != TA_OK)
            rc = cli_fail(CMD, s, "%s: %s", t.file, msg);
    }
    if (!rc) {
        /* the writers allocate before they write: a failure leaves stdout empty */
        const char *format = o[O_FORMAT].text;
        const double window = rules.contact_window_m;
        ta_status ws = strcmp(format, "json") == 0  ? ta_write_ride_json(stdout, &t, st, &ride, window)
                       : strcmp(format, "csv") == 0 ? ta_write_ride_csv(stdout, st, &ride)
                                                    : ta_write_ride_text(stdout, &t, st, &ride, window);
        if (ws != TA_OK)
            rc = cli_fail(CMD, ws, "out of memory");
        ta_ride_result_free(&ride);
    }
    ta_track_free(&t);
    return rc;
}
