/*
 * bench_ride_audit.c - cost of the audit with computed entry angles (issue 16).
 *
 *  0. tracks/example-design.yaml under rules/homologation.yaml (the steered
 *     sled over its driver-error box, every fillet location judged) on 2
 *     threads, one run (20-30 s of CPU): wall-clock and process CPU time,
 *     against issue 24's budget of 3 s wall on 2 threads;
 *  1. the passive point mass: the example as drawn for it
 *     (tests/data/tracks/example-point-mass.yaml) under
 *     rules/homologation-point-mass.yaml (entry_angles: computed: one nominal
 *     ride, one entry envelope per location, then the fillet checks at the
 *     computed contacts) on 2 threads: median wall-clock and process CPU time
 *     over NRUNS runs (the figures before the sled, comparable);
 *  2. where it goes: each section's envelope alone (one thread, thread CPU
 *     time) and its rides;
 *  3. the nominal ride shared: every section's envelope by
 *     ta_ride_envelope_of (each rides the track from the start to its window)
 *     against ta_ride_envelope_from one ta_ride_nominal (made once, its time
 *     included), thread CPU time, the median of NRUNS; the results must be
 *     identical field by field.
 * Run from the project root (make bench does).
 */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "bench_util.h"
#include "ta_audit.h"
#include "ta_model.h"
#include "ta_ride.h"

enum { NRUNS = 3 };
#define TARGET_S 2.0 /* issue 16: the example design under homologation rules, 2 threads */

static double clock_s(clockid_t id)
{
    struct timespec ts;
    clock_gettime(id, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static int fail(const char *what, ta_diag_list *d)
{
    fprintf(stderr, "bench_ride_audit: %s\n", what);
    ta_diag_print_all(stderr, d);
    return 1;
}

int main(void)
{
    ta_diag_list diags;
    ta_diag_init(&diags);
    ta_track t;
    ta_rules r;
    ta_sim *sim;
    if (ta_sim_create(NULL, &sim, NULL, 0) != TA_OK)
        return fail("cannot create the simulator", &diags);
    ta_audit_options opts;
    ta_audit_options_defaults(&opts);
    opts.threads = 2;
    {
        if (ta_track_load("tracks/example-design.yaml", &t, &diags) != TA_OK ||
            ta_rules_load("rules/homologation.yaml", &r, &diags) != TA_OK)
            return fail("cannot load the example design or the homologation rules", &diags);
        double w0 = clock_s(CLOCK_MONOTONIC), c0 = clock_s(CLOCK_PROCESS_CPUTIME_ID);
        ta_track_audit a;
        if (ta_audit_track(sim, &t, &r, &opts, &a, &diags) != TA_OK)
            return fail("the sled's audit failed", &diags);
        const double w = clock_s(CLOCK_MONOTONIC) - w0, c = clock_s(CLOCK_PROCESS_CPUTIME_ID) - c0;
        printf("sled: example design under rules/homologation.yaml (the steered sled, every location), 2 threads, "
               "one run: %.3f s wall, %.3f s CPU (issue 24's budget <= 3.0 s: %s); %zu PASS, %zu FAIL\n", w, c,
               w <= 3.0 ? "met" : "NOT MET", a.n_pass, a.n_fail);
        ta_track_audit_free(&a);
        ta_track_free(&t);
        ta_rules_free(&r);
    }
    if (ta_track_load("tests/data/tracks/example-point-mass.yaml", &t, &diags) != TA_OK ||
        ta_rules_load("rules/homologation-point-mass.yaml", &r, &diags) != TA_OK)
        return fail("cannot load the point mass's example or its homologation rules", &diags);
    double wall[NRUNS], cpu[NRUNS];
    size_t pass = 0, fail_n = 0;
    for (int k = 0; k < NRUNS; k++) {
        double w0 = clock_s(CLOCK_MONOTONIC), c0 = clock_s(CLOCK_PROCESS_CPUTIME_ID);
        ta_track_audit a;
        if (ta_audit_track(sim, &t, &r, &opts, &a, &diags) != TA_OK)
            return fail("the audit failed", &diags);
        wall[k] = clock_s(CLOCK_MONOTONIC) - w0;
        cpu[k] = clock_s(CLOCK_PROCESS_CPUTIME_ID) - c0;
        pass = a.n_pass;
        fail_n = a.n_fail;
        ta_track_audit_free(&a);
    }
    qsort(wall, NRUNS, sizeof *wall, cmp_double);
    qsort(cpu, NRUNS, sizeof *cpu, cmp_double);
    printf("example design (point mass) under rules/homologation-point-mass.yaml (computed entry angles), 2 threads: "
           "median %.3f s wall, "
           "%.3f s CPU over %d runs (target <= %.1f s: %s); %zu PASS, %zu FAIL\n",
           wall[NRUNS / 2], cpu[NRUNS / 2], NRUNS, TARGET_S, wall[NRUNS / 2] <= TARGET_S ? "met" : "NOT MET", pass,
           fail_n);

    ta_judged_items items;
    {
        ta_diag_list dj;
        ta_diag_init(&dj);
        if (ta_judged_items_make(&t, &r, &items, &dj) != TA_OK) {
            fprintf(stderr, "bench_ride_audit: the fillet locations: out of memory\n");
            return 1;
        }
        ta_diag_free(&dj);
    }
    for (size_t i = 0; i < items.n; i++) {
        const ta_section *s = &items.items[i];
        if (!s->has_station || !s->has_side)
            continue;
        ta_ride_envelope e;
        char msg[256];
        double c0 = clock_s(CLOCK_THREAD_CPUTIME_ID);
        if (ta_audit_entry_envelope(&t, NULL, s, &r, NULL, &e, msg, sizeof msg) != TA_OK) {
            fprintf(stderr, "bench_ride_audit: envelope of %s: %s\n", s->id, msg);
            return 1;
        }
        printf("  envelope of %-20s %-5s wall %6.1f-%6.1f m: %.3f s CPU, %d rides, %s\n", s->id, ta_side_name(s->side),
               s->station_from_m, s->station_to_m, clock_s(CLOCK_THREAD_CPUTIME_ID) - c0, e.rides,
               e.reached ? "reached" : "not reached");
        ta_ride_envelope_free(&e);
    }

    double t_of[NRUNS], t_from[NRUNS];
    for (int k = 0; k < NRUNS; k++) {
        double c0 = clock_s(CLOCK_THREAD_CPUTIME_ID);
        ta_ride_envelope e_of[64];
        size_t n = 0;
        char msg[256];
        for (size_t i = 0; i < items.n && n < 64; i++) {
            const ta_section *s = &items.items[i];
            if (!s->has_station || !s->has_side)
                continue;
            if (ta_ride_envelope_of(&t.centreline, &t.surface, &t.speed_model, TA_GRAVITY_MPS2, &r.ride,
                                    s->station_from_m, s->station_to_m, s->side, &e_of[n], msg, sizeof msg) != TA_OK) {
                fprintf(stderr, "bench_ride_audit: %s\n", msg);
                return 1;
            }
            ta_ride_envelope_free(&e_of[n++]);
        }
        t_of[k] = clock_s(CLOCK_THREAD_CPUTIME_ID) - c0;
        c0 = clock_s(CLOCK_THREAD_CPUTIME_ID);
        ta_ride_nominal *nom;
        if (ta_ride_nominal_create(&t.centreline, &t.surface, &t.speed_model, TA_GRAVITY_MPS2, &nom, msg,
                                   sizeof msg) != TA_OK) {
            fprintf(stderr, "bench_ride_audit: %s\n", msg);
            return 1;
        }
        n = 0;
        int same = 1;
        for (size_t i = 0; i < items.n && n < 64; i++) {
            const ta_section *s = &items.items[i];
            if (!s->has_station || !s->has_side)
                continue;
            ta_ride_envelope e;
            if (ta_ride_envelope_from(nom, &r.ride, s->station_from_m, s->station_to_m, s->side, &e, msg, sizeof msg) !=
                TA_OK) {
                fprintf(stderr, "bench_ride_audit: %s\n", msg);
                return 1;
            }
            const ta_ride_envelope *o = &e_of[n++];
            same &= e.reached == o->reached && e.worst_angle_deg == o->worst_angle_deg &&
                    e.speed_mps == o->speed_mps && e.station_m == o->station_m && e.rides == o->rides &&
                    e.lateral_offset_m == o->lateral_offset_m && e.lateral_speed_mps == o->lateral_speed_mps;
            ta_ride_envelope_free(&e);
        }
        ta_ride_nominal_free(nom);
        t_from[k] = clock_s(CLOCK_THREAD_CPUTIME_ID) - c0;
        if (!same) {
            fprintf(stderr, "bench_ride_audit: ta_ride_envelope_from differs from ta_ride_envelope_of\n");
            return 1;
        }
    }
    qsort(t_of, NRUNS, sizeof *t_of, cmp_double);
    qsort(t_from, NRUNS, sizeof *t_from, cmp_double);
    printf("every envelope, one thread: %.3f s CPU riding the track to each window (ta_ride_envelope_of), %.3f s "
           "from one nominal ride (ta_ride_envelope_from, its ride included); identical results\n",
           t_of[NRUNS / 2], t_from[NRUNS / 2]);
    ta_judged_items_free(&items);
    ta_sim_free(sim);
    ta_track_free(&t);
    ta_rules_free(&r);
    ta_diag_free(&diags);
    return 0;
}
