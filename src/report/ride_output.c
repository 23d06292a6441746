/*
 * ride_output.c - what `ride` prints (ta_report.h): one ride over the track
 * surface as JSON, CSV (its samples) or text, each contact matched to the
 * track's section on that wall nearest it within the contact window.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../base/ta_text.h"
#include "facts.h"
#include "json.h"
#include "ride_report.h"
#include "speed_report.h"
#include "ta_report.h"
#include "ta_ride.h"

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
    const ta_ride_start *start;
    const ta_ride_result *r;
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

/* A sample's facts: the point mass's six, then the sled's (its heading, slip
 * and steering, and the line its driver follows: section 11's q_ref at the
 * sample's speed); the JSON's stations and the CSV's rows. */
#define RIDE_SAMPLE_FACTS 11
static size_t sample_facts(const ta_ride_sample *s, bool sled, ta_fact *f)
{
    const ta_fact all[RIDE_SAMPLE_FACTS] = {
        TA_FACT_N("station_m", s->station_m), TA_FACT_N("time_s", s->time_s), TA_FACT_N("lateral_m", s->lateral_m),
        TA_FACT_N("height_m", s->height_m), TA_FACT_N("speed_mps", s->speed_mps), TA_FACT_N("g_load", s->g_load),
        TA_FACT_N("heading_deg", s->heading_deg), TA_FACT_N("slip_mps", s->slip_mps),
        TA_FACT_N("steering_rad_s", s->steering_rad_s), TA_FACT_N("line_ref_lateral_m", s->line_ref_lateral_m),
        TA_FACT_N("line_ref_height_m", s->line_ref_height_m),
    };
    memcpy(f, all, sizeof all);
    return sled ? RIDE_SAMPLE_FACTS : 6; /* the point mass's keep the output of before the sled */
}

static void ride_json(FILE *out, const ride_run *w)
{
    const ta_ride_result *r = w->r;
    const ta_ride_start *st = w->start;
    const bool sled = st->model == TA_RIDE_SLED;
    const ta_fact end[] = {
        TA_FACT_S("kind", ta_ride_end_name(r->end)), TA_FACT_N("station_m", r->end_station_m),
        /* over a wall: which, and how far above its top the sled would rise */
        TA_FACT_S("side", ta_side_name(r->end_side)), TA_FACT_N("overtop_by_m", r->overtop_by_m),
    };
    fputs("{\n  \"end\": {", out);
    ta_facts_json(out, end, r->end == TA_RIDE_END_OVERTOPPED ? 4 : 2, "", ", ", "");
    fputs("},\n  \"contacts\": [", out);
    for (size_t i = 0; i < r->n_contacts; i++) {
        const ta_ride_contact *c = &r->contacts[i];
        fputs(i ? ",\n    {" : "\n    {", out);
        ta_ride_contact_json(out, c);
        const ta_section *s = contact_section(w, c);
        const ta_fact section = TA_FACT_S("section", s ? s->id : NULL);
        ta_facts_json(out, &section, 1, ", ", "", "}");
    }
    fputs(r->n_contacts ? "\n  ],\n  \"banks\": [" : "],\n  \"banks\": [", out);
    for (size_t i = 0; i < r->n_banks; i++) {
        fputs(i ? ",\n    " : "\n    ", out);
        ta_ride_bank_json(out, &r->banks[i]);
    }
    fputs(r->n_banks ? "\n  ],\n  \"stations\": [" : "],\n  \"stations\": [", out);
    for (size_t i = 0; i < r->n_samples; i++) {
        ta_fact f[RIDE_SAMPLE_FACTS];
        fputs(i ? ",\n    {" : "\n    {", out);
        ta_facts_json(out, f, sample_facts(&r->samples[i], sled, f), "", ", ", "}");
    }
    fputs(r->n_samples ? "\n  ],\n  \"parameters\": {" : "],\n  \"parameters\": {", out);
    const ta_ride_sled *sl = &st->sled;
    ta_fact speed[TA_SPEED_PARAM_FACTS];
    ta_speed_params_facts(&st->params, speed);
    const ta_fact start[] = {
        TA_FACT_N("from_m", st->station_m), TA_FACT_N("speed_mps", st->speed_mps),
        TA_FACT_N("lateral_offset_m", st->lateral_m), TA_FACT_N("lateral_speed_mps", st->lateral_speed_mps),
    }, run[] = {
        TA_FACT_N("sample_interval_m", st->sample_interval_m), TA_FACT_N("contact_window_m", w->window_m),
    }, model[] = {
        TA_FACT_N("grip", sl->grip), TA_FACT_N("grip_slip_speed_mps", sl->slip_speed_mps),
        TA_FACT_N("lag_s", sl->driver.lag_s), TA_FACT_N("anticipation_s", sl->driver.anticipation_s),
        TA_FACT_N("preview_s", sl->driver.preview_s), TA_FACT_N("look_ahead_min_m", sl->driver.look_ahead_min_m),
        TA_FACT_N("yaw_rate_max_rad_s", sl->driver.yaw_rate_max_rad_s),
        TA_FACT_N("line_floor_margin_m", sl->driver.line_floor_margin_m),
        TA_FACT_N("line_top_margin_m", sl->driver.line_top_margin_m),
        TA_FACT_N("line_min_inclination_deg", sl->driver.line_min_inclination_deg),
        TA_FACT_N("late_steer_s", sl->errors.late_steer_s), TA_FACT_N("heading_kick_deg", sl->errors.heading_kick_deg),
        TA_FACT_N("kick_station_m", sl->errors.kick_station_m), TA_FACT_N("offset_m", sl->errors.offset_m),
    };
    ta_facts_json(out, start, TA_FACTS_N(start), "", ", ", ", ");
    ta_facts_json(out, speed, TA_SPEED_PARAM_FACTS, "", ", ", ", ");
    ta_facts_json(out, run, TA_FACTS_N(run), "", ", ", "");
    if (sled) { /* the sled's, after "model": "sled" */
        fputs(", \"model\": \"sled\", ", out);
        ta_facts_json(out, model, TA_FACTS_N(model), "", ", ", "");
    }
    fputs("}\n}\n", out);
}

static void ride_csv(FILE *out, const ta_ride_result *r, bool sled)
{
    ta_fact f[RIDE_SAMPLE_FACTS];
    const ta_ride_sample none = { 0 };
    int n = 0;
    ta_facts_csv(out, f, sample_facts(&none, sled, f), true, "", &n);
    fputc('\n', out);
    for (size_t i = 0; i < r->n_samples; i++) {
        n = 0;
        ta_facts_csv(out, f, sample_facts(&r->samples[i], sled, f), false, "", &n);
        fputc('\n', out);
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
    const ta_ride_result *r = w->r;
    const ta_ride_start *st = w->start;
    char params[200];
    ta_track_name_text(out, "track: ", t);
    fprintf(out, "\nride: from station %.1f m at %.2f m/s, lateral offset %+.2f m, lateral speed %+.2f m/s "
                 "(left positive)\n",
            st->station_m, st->speed_mps, st->lateral_m, st->lateral_speed_mps);
    fprintf(out, "parameters: %s\n", ta_speed_params_text(params, sizeof params, &st->params, true));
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

/* ------------------------------------------------------------------ the writers */

/* The run the writers share; its sections by station are the only thing they
 * allocate, before anything is written. */
static ta_status ride_write(FILE *out, const ta_track *t, const ta_ride_start *st, const ta_ride_result *r,
                            double window_m, void (*write)(FILE *out, const ride_run *w))
{
    ride_run w = { .t = t, .start = st, .r = r, .window_m = window_m };
    w.walled = walled_sections(t, &w.n_walled);
    if (!w.walled)
        return TA_ERR_NOMEM;
    write(out, &w);
    free(w.walled);
    return TA_OK;
}

ta_status ta_write_ride_json(FILE *out, const ta_track *t, const ta_ride_start *st, const ta_ride_result *r,
                             double window_m)
{
    return ride_write(out, t, st, r, window_m, ride_json);
}

ta_status ta_write_ride_csv(FILE *out, const ta_ride_start *st, const ta_ride_result *r)
{
    ride_csv(out, r, st->model == TA_RIDE_SLED);
    return TA_OK; /* it allocates nothing */
}

ta_status ta_write_ride_text(FILE *out, const ta_track *t, const ta_ride_start *st, const ta_ride_result *r,
                             double window_m)
{
    return ride_write(out, t, st, r, window_m, ride_text);
}
