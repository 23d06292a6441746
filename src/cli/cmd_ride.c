/*
 * cmd_ride.c - `ride`: one point mass (doc/physics.md section 10) or the
 * steered sled (section 11, --model sled) over the whole track surface, from
 * the start or from --from STATION at the section 9 model's speed there.
 * Everything is computed before anything is written, so an error leaves
 * stdout empty.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../base/ta_text.h"
#include "../report/json.h"
#include "cli_error.h"
#include "commands.h"
#include "datadir.h"
#include "options.h"
#include "ta_report.h"
#include "ta_ride.h"
#include "ta_speed.h"

#define CMD "ride"

/* A section that can match a contact: it has a station and a wall. */
typedef struct {
    double station_m;
    ta_side side;
    size_t index;               /* in the track's sections */
} walled_section;

static int cmp_walled(const void *x, const void *y)
{
    const walled_section *a = x, *b = y;
    if (a->station_m != b->station_m)
        return a->station_m < b->station_m ? -1 : 1;
    return (a->index > b->index) - (a->index < b->index);
}

/* Those sections sorted by station (then by their order in the file); NULL
 * only when out of memory. */
static walled_section *walled_sections(const ta_track *t, size_t *n)
{
    walled_section *w = malloc((t->n_sections ? t->n_sections : 1) * sizeof *w);
    *n = 0;
    if (!w)
        return NULL;
    for (size_t i = 0; i < t->n_sections; i++) {
        /* the wall as the loader resolved it (a given side, else the inside of
         * the curve holding the station: the rule the audit uses too) */
        const ta_section *s = &t->sections[i];
        if (s->has_station && s->has_side)
            w[(*n)++] = (walled_section){ s->station_m, s->side, i };
    }
    qsort(w, *n, sizeof *w, cmp_walled);
    return w;
}

typedef struct {
    const ta_track *t;
    ta_ride_start start;
    ta_ride_result r;
    double window_m;
    walled_section *walled;     /* sorted by station */
    size_t n_walled;
} ride_run;

/* The section on that side nearest a contact within the window (the first in
 * the file among equally near ones), or NULL: a binary search for the
 * window's start, since a ride can have thousands of contacts and a track
 * 100,000 sections. */
static const ta_section *contact_section(const ride_run *w, const ta_ride_contact *c)
{
    size_t lo = 0, hi = w->n_walled;   /* the first with station >= contact - window */
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (w->walled[mid].station_m < c->station_m - w->window_m)
            lo = mid + 1;
        else
            hi = mid;
    }
    const walled_section *best = NULL;
    double best_d = INFINITY;
    for (size_t i = lo; i < w->n_walled && w->walled[i].station_m <= c->station_m + w->window_m; i++) {
        const walled_section *ws = &w->walled[i];
        double d = fabs(ws->station_m - c->station_m);
        if (ws->side != c->side || d > w->window_m)
            continue;
        if (d < best_d || (d == best_d && ws->index < best->index)) {
            best = ws;
            best_d = d;
        }
    }
    return best ? &w->t->sections[best->index] : NULL;
}

/* ------------------------------------------------------------------ json and csv */

static void ride_json(FILE *out, const ride_run *w)
{
    const ta_ride_result *r = &w->r;
    const ta_ride_start *st = &w->start;
    fputs("{\n  \"end\": {\"kind\": ", out);
    ta_json_string(out, ta_ride_end_name(r->end));
    fputs(", \"station_m\": ", out);
    ta_json_number(out, r->end_station_m);
    if (r->end == TA_RIDE_END_OVERTOPPED) {   /* which wall, and how far above its top the sled would rise */
        fputs(", \"side\": ", out);
        ta_json_string(out, ta_side_name(r->end_side));
        fputs(", \"overtop_by_m\": ", out);
        ta_json_number(out, r->overtop_by_m);
    }
    fputs("},\n  \"contacts\": [", out);
    for (size_t i = 0; i < r->n_contacts; i++) {
        const ta_ride_contact *c = &r->contacts[i];
        fputs(i ? ",\n    {\"station_m\": " : "\n    {\"station_m\": ", out);
        ta_json_number(out, c->station_m);
        fputs(", \"side\": ", out);
        ta_json_string(out, ta_side_name(c->side));
        fputs(", \"speed_mps\": ", out);
        ta_json_number(out, c->speed_mps);
        fputs(", \"entry_angle_deg\": ", out);
        ta_json_number(out, c->entry_angle_deg);
        fputs(", \"section\": ", out);
        const ta_section *s = contact_section(w, c);
        if (s)
            ta_json_string(out, s->id);
        else
            fputs("null", out);
        fputs("}", out);
    }
    fputs(r->n_contacts ? "\n  ],\n  \"banks\": [" : "],\n  \"banks\": [", out);
    for (size_t i = 0; i < r->n_banks; i++) {
        const ta_ride_bank *b = &r->banks[i];
        fputs(i ? ",\n    {\"from_m\": " : "\n    {\"from_m\": ", out);
        ta_json_number(out, b->from_m);
        fputs(", \"to_m\": ", out);
        ta_json_number(out, b->to_m);
        fputs(", \"side\": ", out);
        ta_json_string(out, ta_side_name(b->side));
        fputs(", \"max_height_m\": ", out);
        ta_json_number(out, b->max_height_m);
        fputs(", \"wall_height_m\": ", out);
        ta_json_number(out, b->wall_height_m);
        fputs("}", out);
    }
    fputs(r->n_banks ? "\n  ],\n  \"stations\": [" : "],\n  \"stations\": [", out);
    for (size_t i = 0; i < r->n_samples; i++) {
        const ta_ride_sample *s = &r->samples[i];
        fputs(i ? ",\n    {\"station_m\": " : "\n    {\"station_m\": ", out);
        ta_json_number(out, s->station_m);
        fputs(", \"time_s\": ", out);
        ta_json_number(out, s->time_s);
        fputs(", \"lateral_m\": ", out);
        ta_json_number(out, s->lateral_m);
        fputs(", \"height_m\": ", out);
        ta_json_number(out, s->height_m);
        fputs(", \"speed_mps\": ", out);
        ta_json_number(out, s->speed_mps);
        fputs(", \"g_load\": ", out);
        ta_json_number(out, s->g_load);
        if (st->model == TA_RIDE_SLED) {
            fputs(", \"heading_deg\": ", out);
            ta_json_number(out, s->heading_deg);
            fputs(", \"slip_mps\": ", out);
            ta_json_number(out, s->slip_mps);
            fputs(", \"steering_rad_s\": ", out);
            ta_json_number(out, s->steering_rad_s);
        }
        fputs("}", out);
    }
    fputs(r->n_samples ? "\n  ],\n  \"parameters\": {\"from_m\": " : "],\n  \"parameters\": {\"from_m\": ", out);
    ta_json_number(out, st->station_m);
    fputs(", \"speed_mps\": ", out);
    ta_json_number(out, st->speed_mps);
    fputs(", \"lateral_offset_m\": ", out);
    ta_json_number(out, st->lateral_m);
    fputs(", \"lateral_speed_mps\": ", out);
    ta_json_number(out, st->lateral_speed_mps);
    fputs(", \"mass_kg\": ", out);
    ta_json_number(out, st->params.mass_kg);
    fputs(", \"friction\": ", out);
    ta_json_number(out, st->params.friction_coeff);
    fputs(", \"drag_area_m2\": ", out);
    ta_json_number(out, st->params.drag_area_m2);
    fputs(", \"air_density_kgpm3\": ", out);
    ta_json_number(out, st->params.air_density_kgpm3);
    fputs(", \"gravity_mps2\": ", out);
    ta_json_number(out, st->params.gravity_mps2);
    fputs(", \"sample_interval_m\": ", out);
    ta_json_number(out, st->sample_interval_m);
    fputs(", \"contact_window_m\": ", out);
    ta_json_number(out, w->window_m);
    if (st->model == TA_RIDE_SLED) {
        const ta_ride_sled *sl = &st->sled;
        const struct {
            const char *key;
            double v;
        } kv[] = {
            { "grip", sl->grip },
            { "grip_slip_speed_mps", sl->slip_speed_mps },
            { "lag_s", sl->driver.lag_s },
            { "anticipation_s", sl->driver.anticipation_s },
            { "preview_s", sl->driver.preview_s },
            { "look_ahead_min_m", sl->driver.look_ahead_min_m },
            { "yaw_rate_max_rad_s", sl->driver.yaw_rate_max_rad_s },
            { "line_floor_margin_m", sl->driver.line_floor_margin_m },
            { "line_top_margin_m", sl->driver.line_top_margin_m },
            { "line_min_inclination_deg", sl->driver.line_min_inclination_deg },
            { "late_steer_s", sl->errors.late_steer_s },
            { "heading_kick_deg", sl->errors.heading_kick_deg },
            { "kick_station_m", sl->errors.kick_station_m },
            { "offset_m", sl->errors.offset_m },
        };
        fputs(", \"model\": \"sled\"", out);
        for (size_t i = 0; i < sizeof kv / sizeof *kv; i++) {
            fprintf(out, ", \"%s\": ", kv[i].key);
            ta_json_number(out, kv[i].v);
        }
    }
    fputs("}\n}\n", out);
}

/* A csv field as ta_json_number writes a number: no "-0", and an empty field
 * (never "nan") for a value that is not finite. */
static void csv_number(FILE *out, double x, const char *after)
{
    if (isfinite(x))
        fprintf(out, "%.10g", x == 0.0 ? 0.0 : x);
    fputs(after, out);
}

static void ride_csv(FILE *out, const ta_ride_result *r, bool sled)
{
    fputs(sled ? "station_m,time_s,lateral_m,height_m,speed_mps,g_load,heading_deg,slip_mps,steering_rad_s\n"
               : "station_m,time_s,lateral_m,height_m,speed_mps,g_load\n",
          out);
    for (size_t i = 0; i < r->n_samples; i++) {
        const ta_ride_sample *s = &r->samples[i];
        csv_number(out, s->station_m, ",");
        csv_number(out, s->time_s, ",");
        csv_number(out, s->lateral_m, ",");
        csv_number(out, s->height_m, ",");
        csv_number(out, s->speed_mps, ",");
        csv_number(out, s->g_load, sled ? "," : "\n");
        if (sled) {
            csv_number(out, s->heading_deg, ",");
            csv_number(out, s->slip_mps, ",");
            csv_number(out, s->steering_rad_s, "\n");
        }
    }
}

/* ------------------------------------------------------------------ text */

static const char *end_text(const ta_ride_result *r)
{
    switch (r->end) {
    case TA_RIDE_END_FINISH: return "reached the finish (the last grade station)";
    case TA_RIDE_END_OVERTOPPED: return "OVERTOPPED a wall: the sled leaves the track";
    case TA_RIDE_END_AIRBORNE: return "AIRBORNE: the surface falls away under the sled";
    case TA_RIDE_END_STOPPED: return "stopped";
    case TA_RIDE_END_CONTACT: return "ended at its first contact";
    case TA_RIDE_END_STATION: return "reached the stop station";
    }
    return "ended";
}

static void ride_text(FILE *out, const ride_run *w)
{
    const ta_track *t = w->t;
    const ta_ride_result *r = &w->r;
    const ta_ride_start *st = &w->start;
    /* the name and the file as a terminal shows them safely (ta_text.h) */
    fputs("track: ", out);
    ta_text_write(out, t->name);
    fputs(" (", out);
    ta_text_write(out, t->file);
    fputs(")\n", out);
    fprintf(out, "ride: from station %.1f m at %.2f m/s, lateral offset %+.2f m, lateral speed %+.2f m/s "
                 "(left positive)\n",
            st->station_m, st->speed_mps, st->lateral_m, st->lateral_speed_mps);
    fprintf(out, "parameters: mass %g kg, friction %g, drag area %g m^2, air density %g kg/m^3, g %g m/s^2\n",
            st->params.mass_kg, st->params.friction_coeff, st->params.drag_area_m2, st->params.air_density_kgpm3,
            st->params.gravity_mps2);
    if (st->model == TA_RIDE_SLED) {
        const ta_ride_sled *sl = &st->sled;
        fprintf(out, "model: the steered sled (doc/physics.md section 11): grip %g, slip speed %g m/s; driver: lag %g s, "
                     "anticipation %g s, preview %g s, look-ahead >= %g m, yaw rate <= %g rad/s\n",
                sl->grip, sl->slip_speed_mps, sl->driver.lag_s, sl->driver.anticipation_s, sl->driver.preview_s,
                sl->driver.look_ahead_min_m, sl->driver.yaw_rate_max_rad_s);
        fprintf(out, "driver errors: late steer %g s, offset %g m", sl->errors.late_steer_s, sl->errors.offset_m);
        if (sl->errors.heading_kick_deg != 0.0)
            fprintf(out, ", heading kick %g deg towards the inside at station %g m", sl->errors.heading_kick_deg,
                    sl->errors.kick_station_m);
        fputs("\n", out);
    }
    if (r->end == TA_RIDE_END_STOPPED && r->end_speed_mps > 0.0)   /* stopped along the track, not across it */
        fprintf(out, "end: stopped going forward at station %.2f m, %.2f s, still moving across the track at %.2f m/s "
                     "(it slides back from there, which the ride does not follow)",
                r->end_station_m, r->end_time_s, r->end_speed_mps);
    else
        fprintf(out, "end: %s at station %.2f m, %.2f s, %.2f m/s", end_text(r), r->end_station_m, r->end_time_s,
                r->end_speed_mps);
    if (r->end == TA_RIDE_END_OVERTOPPED)
        fprintf(out, "; the %s wall, rising %.2f m above it", ta_side_name(r->end_side), r->overtop_by_m);
    fputs("\n", out);

    /* the line through each curve, from the samples inside it */
    const ta_centreline *c = &t->centreline;
    if (c->n_curves) {
        fprintf(out, "\nthe line through each curve (y: offset from the centreline, + left; every %g m):\n",
                st->sample_interval_m);
        fputs("  curve  from m    to m  turns  radius m   y in m   y out m   outwards y m  highest m  at m\n", out);
        for (size_t i = 0; i < c->n_curves; i++) {
            const ta_curve *cv = &c->curves[i];
            double a = cv->start_m, b = cv->start_m + cv->length_m, sg = cv->direction == TA_CURVE_LEFT ? -1 : 1;
            const ta_ride_sample *in = NULL, *outp = NULL, *far = NULL, *high = NULL;
            /* the samples are in station order: start at the first inside the
             * curve (a scan of all samples per curve is quadratic) */
            size_t lo = 0, hi = r->n_samples;
            while (lo < hi) {
                size_t mid = lo + (hi - lo) / 2;
                if (r->samples[mid].station_m < a)
                    lo = mid + 1;
                else
                    hi = mid;
            }
            for (size_t k = lo; k < r->n_samples && r->samples[k].station_m <= b; k++) {
                const ta_ride_sample *s = &r->samples[k];
                if (!in)
                    in = s;
                outp = s;
                if (!far || sg * s->lateral_m > sg * far->lateral_m)
                    far = s;
                if (!high || s->height_m > high->height_m)
                    high = s;
            }
            fprintf(out, "  %5zu %7.1f %7.1f  %-5s %9.1f", i + 1, a, b,
                    cv->direction == TA_CURVE_LEFT ? "left" : "right", cv->radius_m);
            if (!in && (b < st->station_m || a > r->end_station_m))
                fputs("   (not ridden)\n", out);
            else if (!in)   /* ridden between two samples */
                fputs("   (no sample inside: a shorter --sample-interval shows it)\n", out);
            else
                fprintf(out, "  %+7.2f  %+8.2f  %+13.2f  %9.2f  %6.1f\n", in->lateral_m, outp->lateral_m,
                        far->lateral_m, high->height_m, high->station_m);
        }
    }
    if (r->n_banks) {
        fputs("\nbanks (corner radius >= 0.5 m): the highest point reached against the wall\n", out);
        fputs("  side    from m    to m  highest m    at m  wall m  below the top m\n", out);
        for (size_t i = 0; i < r->n_banks; i++) {
            const ta_ride_bank *b = &r->banks[i];
            double below = b->wall_height_m - b->max_height_m;   /* < 0 only when overtopped */
            fprintf(out, "  %-5s %8.1f %7.1f  %9.2f %7.1f  %6.2f  %15.2f\n", ta_side_name(b->side), b->from_m,
                    b->to_m, b->max_height_m, b->max_height_station_m, b->wall_height_m,
                    fabs(below) < 0.005 ? 0.0 : below);
        }
    }
    fputs("\ncontacts with a fillet (its toe crossed outwards; the lateral speed into the wall is then lost):\n", out);
    if (!r->n_contacts)
        fputs("  none\n", out);
    else
        fputs("  station m  side   speed m/s  entry angle deg  lateral m/s  section\n", out);
    for (size_t i = 0; i < r->n_contacts; i++) {
        const ta_ride_contact *ct = &r->contacts[i];
        const ta_section *s = contact_section(w, ct);
        fprintf(out, "  %9.2f  %-5s  %9.2f  %15.2f  %11.2f  ", ct->station_m, ta_side_name(ct->side),
                ct->speed_mps, ct->entry_angle_deg, ct->lateral_speed_mps);
        ta_text_write(out, s ? s->id : "-");
        fputs("\n", out);
    }
}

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
    ride_run w = { .t = &t };
    w.walled = walled_sections(&t, &w.n_walled);
    if (!w.walled) {
        ta_track_free(&t);
        return cli_fail(CMD, TA_ERR_NOMEM, "out of memory");
    }
    w.window_m = rules.contact_window_m;
    ta_ride_start *st = &w.start;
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
        ta_status s = ta_ride_run(c, &t.surface, st, &w.r, msg, sizeof msg);
        if (s != TA_OK)
            rc = cli_fail(CMD, s, "%s: %s", t.file, msg);
    }
    if (!rc) {
        const char *format = o[O_FORMAT].text;
        if (strcmp(format, "json") == 0)
            ride_json(stdout, &w);
        else if (strcmp(format, "csv") == 0)
            ride_csv(stdout, &w.r, st->model == TA_RIDE_SLED);
        else
            ride_text(stdout, &w);
        ta_ride_result_free(&w.r);
    }
    free(w.walled);
    ta_track_free(&t);
    return rc;
}
