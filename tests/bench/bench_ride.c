/*
 * bench_ride.c - CPU cost of the ride (issue 16): one nominal ride of the
 * example design, and the entry envelope of one section.
 *
 * Track: the example design as drawn for the point mass
 * (tests/data/tracks/example-point-mass.yaml: 16 curves, 19 grade points, its
 * 0.5 m banks, which the point mass rides to the finish) stretched to 1,400 m like bench_speed (every
 * station x 1400/1350: grade, curves, cross-sections, sections).  The nominal
 * ride starts at the first station on the centreline at the fastest end of
 * the speed model, samples every 5 m, and rides to the finish.  The envelope
 * is that of the section whose fillet the nominal ride meets hardest (the
 * largest entry angle), on that wall, with the rules' default ride block.
 * Cost: CLOCK_THREAD_CPUTIME_ID (the machine is shared: CPU time, not wall
 * time), the median of NRIDES rides and of NENV envelopes.  Targets (issue
 * 16): a ride <= 20 ms, an envelope <= 0.2 s.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "bench_util.h"
#include "ta_model.h"
#include "ta_ride.h"
#include "ta_sim.h"
#include "ta_speed.h"

enum { NRIDES = 40, NENV = 5 };
#define LENGTH_M 1400.0

int main(void)
{
    ta_track t;
    ta_diag_list d;
    ta_diag_init(&d);
    if (ta_track_load("tests/data/tracks/example-point-mass.yaml", &t, &d) != TA_OK || !t.has_surface) {
        fprintf(stderr, "bench_ride: cannot load tests/data/tracks/example-point-mass.yaml with its cross-sections\n");
        return 1;
    }
    ta_diag_free(&d);
    ta_centreline *c = &t.centreline;
    double f = LENGTH_M / ta_centreline_length(c);
    for (size_t i = 0; i < c->n_grade; i++)
        c->grade[i].station_m *= f;
    for (size_t i = 0; i < c->n_curves; i++) {
        c->curves[i].start_m *= f;
        c->curves[i].length_m *= f;
        c->curves[i].transition_m *= f;
    }
    for (size_t i = 0; i < t.surface.n_sections; i++)
        t.surface.sections[i].station_m *= f;

    ta_ride_start st = { .station_m = c->grade[0].station_m, .speed_mps = c->start_speed_mps,
                         .sample_interval_m = 5.0 };
    ta_track_speed_params(&t, &st.params);
    ta_ride_result r;
    char msg[256];
    double times[NRIDES];
    for (int i = 0; i < NRIDES; i++) {
        double t0 = cpu_us();
        if (ta_ride_run(c, &t.surface, &st, &r, msg, sizeof msg) != TA_OK) {
            fprintf(stderr, "bench_ride: %s\n", msg);
            return 1;
        }
        times[i] = cpu_us() - t0;
        if (i + 1 < NRIDES)
            ta_ride_result_free(&r);
    }
    printf("bench_ride: one nominal ride, %.0f m, %zu curves, %zu cross-sections, 5 m samples: %s at %.1f m, "
           "%zu contacts\n",
           LENGTH_M, c->n_curves, t.surface.n_sections, ta_ride_end_name(r.end), r.end_station_m, r.n_contacts);
    printf("  median %.2f ms CPU over %d rides (%ld steps, %ld RHS evaluations); target <= 20 ms\n",
           median(times, NRIDES) * 1e-3, NRIDES, r.steps, r.rhs_evals);

    /* the hardest contact of the nominal ride */
    size_t k = 0;
    for (size_t i = 1; i < r.n_contacts; i++)
        if (r.contacts[i].entry_angle_deg > r.contacts[k].entry_angle_deg)
            k = i;
    if (r.n_contacts == 0) {
        fprintf(stderr, "bench_ride: the nominal ride meets no fillet\n");
        return 1;
    }
    double station = round(r.contacts[k].station_m);
    ta_side side = r.contacts[k].side;
    ta_ride_result_free(&r);
    ta_ride_rules rules;
    ta_ride_rules_defaults(&rules);
    double et[NENV];
    ta_ride_envelope e = { 0 };
    for (int i = 0; i < NENV; i++) {
        double t0 = cpu_us();
        ta_ride_envelope_free(&e);
        if (ta_ride_envelope_of(c, &t.surface, &t.speed_model, TA_GRAVITY_MPS2, &rules, station - 10.0, station + 10.0,
                                side, &e, msg, sizeof msg) != TA_OK) {
            fprintf(stderr, "bench_ride: %s\n", msg);
            return 1;
        }
        et[i] = cpu_us() - t0;
    }
    ta_ride_envelope_free(&e);
    printf("bench_ride: the entry envelope of stations %.0f +- 10 m, %s wall (window %g m, +-%g m, +-%g m/s): worst %.2f deg "
           "at %.2f m/s, %d rides\n",
           station, ta_side_name(side), rules.window_m, rules.lateral_offset_m, rules.steering_speed_mps,
           e.worst_angle_deg, e.speed_mps, e.rides);
    printf("  median %.1f ms CPU over %d envelopes; target <= 200 ms\n", median(et, NENV) * 1e-3, NENV);
    ta_track_free(&t);
    return 0;
}
