/*
 * bench_ride_sled.c - CPU cost of the steered sled (doc/physics.md section
 * 11) against the point mass (section 10), in one run (issue 26: one sled
 * ride of the example design at most 3x the point mass's).
 *
 * Track: the example design as drawn for the point mass
 * (tests/data/tracks/example-point-mass.yaml, not stretched: its figures are
 * those of doc/physics.md section 11, "Cost"; both models on one surface).  Both rides start at the first
 * station at the track's start speed with the fastest end of the speed model,
 * sample every 5 m, and ride to their end: the point mass to the finish, the
 * nominal sled (section 11's defaults) to wherever it ends (it overtops curve
 * 14's wall at 1,178 m today).  The rides alternate, point mass then sled,
 * so that the machine's load falls on both alike; the cost of each is the
 * median of NRIDES of its rides (CLOCK_THREAD_CPUTIME_ID: CPU time, the
 * machine is shared) and the ratio is of the two medians.  Steps and
 * right-hand sides are CVODE's.
 */
#include <stdio.h>
#include <stdlib.h>

#include "bench_util.h"
#include "ta_model.h"
#include "ta_ride.h"
#include "ta_sim.h"
#include "ta_speed.h"

enum { NRIDES = 21, NRIDES_QUICK = 7 };

int main(void)
{
    ta_track t;
    ta_diag_list d;
    ta_diag_init(&d);
    if (ta_track_load("tests/data/tracks/example-point-mass.yaml", &t, &d) != TA_OK || !t.has_surface) {
        fprintf(stderr, "bench_ride_sled: cannot load tests/data/tracks/example-point-mass.yaml with its cross-sections\n");
        return 1;
    }
    ta_diag_free(&d);
    const ta_centreline *c = &t.centreline;   /* the point mass's example first, then the redrawn one */
    const int n = getenv("BENCH_QUICK") ? NRIDES_QUICK : NRIDES;
    ta_ride_start st = { .station_m = c->grade[0].station_m, .speed_mps = c->start_speed_mps,
                         .sample_interval_m = 5.0 };
    ta_track_speed_params(&t, &st.params);
    ta_ride_sled_defaults(&st.sled);
    double tp[NRIDES], ts[NRIDES];
    ta_ride_result rp = { 0 }, rs = { 0 };
    char msg[256];
    for (int i = 0; i < n; i++) {
        ta_ride_result_free(&rp);
        ta_ride_result_free(&rs);
        st.model = TA_RIDE_POINT_MASS;
        double t0 = cpu_us();
        ta_status a = ta_ride_run(c, &t.surface, &st, &rp, msg, sizeof msg);
        tp[i] = cpu_us() - t0;
        st.model = TA_RIDE_SLED;
        t0 = cpu_us();
        ta_status b = a == TA_OK ? ta_ride_run(c, &t.surface, &st, &rs, msg, sizeof msg) : a;
        ts[i] = cpu_us() - t0;
        if (a != TA_OK || b != TA_OK) {
            fprintf(stderr, "bench_ride_sled: %s\n", msg);
            return 1;
        }
    }
    const double mp = median(tp, n), ms = median(ts, n);
    printf("bench_ride_sled: the example design, 5 m samples: point mass %s at %.1f m, sled %s at %.1f m\n",
           ta_ride_end_name(rp.end), rp.end_station_m, ta_ride_end_name(rs.end), rs.end_station_m);
    printf("  point mass median %.2f ms CPU over %d rides (%ld steps, %ld RHS evaluations)\n", mp * 1e-3, n, rp.steps,
           rp.rhs_evals);
    printf("  sled median %.2f ms CPU over %d rides (%ld steps, %ld RHS evaluations)\n", ms * 1e-3, n, rs.steps,
           rs.rhs_evals);
    printf("  sled / point mass: %.2fx (same run); target <= 3x\n", ms / mp);
    ta_ride_result_free(&rp);
    ta_ride_result_free(&rs);
    ta_track_free(&t);

    /* the sled on the example as drawn for it (tracks/example-design.yaml: 1.5-2.5 m banks), to the finish,
     * against the point mass's ride of the surface drawn for it (the median above) */
    ta_diag_init(&d);
    if (ta_track_load("tracks/example-design.yaml", &t, &d) != TA_OK || !t.has_surface) {
        fprintf(stderr, "bench_ride_sled: cannot load tracks/example-design.yaml with its cross-sections\n");
        return 1;
    }
    ta_diag_free(&d);
    c = &t.centreline;
    st.station_m = c->grade[0].station_m;
    st.speed_mps = c->start_speed_mps;
    ta_track_speed_params(&t, &st.params);
    st.model = TA_RIDE_SLED;
    for (int i = 0; i < n; i++) {
        ta_ride_result_free(&rs);
        double t0 = cpu_us();
        ta_status b = ta_ride_run(c, &t.surface, &st, &rs, msg, sizeof msg);
        ts[i] = cpu_us() - t0;
        if (b != TA_OK) {
            fprintf(stderr, "bench_ride_sled: %s\n", msg);
            return 1;
        }
    }
    const double mr = median(ts, n);
    printf("  redrawn: the sled on tracks/example-design.yaml %s at %.1f m, median %.2f ms CPU (%ld steps), %.2fx the "
           "point mass's ride of the surface drawn for it\n", ta_ride_end_name(rs.end), rs.end_station_m, mr * 1e-3,
           rs.steps, mr / mp);
    ta_ride_result_free(&rs);
    ta_track_free(&t);
    return 0;
}
