/*
 * bench_profile.c - the cost of one simulation on a measured profile next to
 * one on the torus it stands for, and the cost of reading a profile (fit and
 * smoothing spline).
 *
 * Profiles: the synthetic Whistler survey (tracks/profiles/whistler-t16-exit.csv:
 * 171 points 1 cm apart, 1 mm noise) and the exact quarter circle 5 mm apart
 * (tests/data/profiles/quarter-circle-5mm.csv); torus: R 38 m, r 0.125 m.
 * Same speed (39.81 m/s) and angles (3-12 deg, cycled over 200), engine
 * defaults.  Thread CPU time, medians over NRUNS runs.  Also the accuracy of
 * each profile at the defaults against an rtol 1e-12 run on the same curve
 * (worst over 3-12 deg by 1 deg, as a fraction of the 1e-6 target: the oracle
 * of tests/test_profile_speed.c) and its cost against the torus's.
 * Each case twice: with the defaults (on this level floor the level-floor
 * reduction, src/dynamics/level_floor.c) and integrated (level_floor_reduction
 * = 0: what a sloped floor or friction costs).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "bench_util.h"
#include "ta_profile.h"
#include "ta_sim.h"

enum { NANGLES = 200, NRUNS = 2000, NLOADS = 21 };

static double angle_deg(int i) { return 3.0 + 9.0 * i / (NANGLES - 1); }

/* Worst |h_z - h_z(rtol 1e-12)| over 3-12 deg as a fraction of the target. */
static double accuracy(ta_sim *sim, ta_sim *ref, const ta_surface *s)
{
    double worst = 0.0;
    for (int a = 3; a <= 12; a++) {
        ta_sim_input in;
        ta_sim_input_defaults(&in);
        in.surface = *s;
        in.speed_mps = 39.81;
        in.entry_angle_rad = a * M_PI / 180.0;
        ta_sim_result r, rr;
        if (ta_sim_run(sim, &in, &r, 0.0, NULL, NULL) != TA_OK || ta_sim_run(ref, &in, &rr, 0.0, NULL, NULL) != TA_OK) {
            fprintf(stderr, "bench_profile: %s %s\n", ta_sim_error(sim), ta_sim_error(ref));
            exit(1);
        }
        double h = rr.zenith_height_m;
        worst = fmax(worst, fabs(r.zenith_height_m - h) / (h < 0.1 ? TA_SIM_ACCURACY_ABS_M : TA_SIM_ACCURACY_REL * h));
    }
    return worst;
}

/* Median CPU per run and mean CVODE steps on a surface. */
static double time_surface(ta_sim *sim, const ta_surface *s, const char *what)
{
    static double cost[NRUNS];
    double steps = 0.0;
    ta_sim_input in;
    ta_sim_input_defaults(&in);
    in.surface = *s;
    in.speed_mps = 39.81;
    ta_sim_result r;
    for (int i = 0; i < NRUNS + 100; i++) {
        in.entry_angle_rad = angle_deg(i % NANGLES) * M_PI / 180.0;
        double t0 = cpu_us();
        if (ta_sim_run(sim, &in, &r, 0.0, NULL, NULL) != TA_OK) {
            fprintf(stderr, "bench_profile: %s\n", ta_sim_error(sim));
            exit(1);
        }
        if (i >= 100) { /* the first hundred warm up */
            cost[i - 100] = cpu_us() - t0;
            steps += (double)r.steps;
        }
    }
    double med = median(cost, NRUNS);
    printf("  %-44s median %6.1f us CPU per simulation (mean %.0f CVODE steps)\n", what, med, steps / NRUNS);
    return med;
}

static ta_profile *load(const char *path, double *load_us)
{
    ta_profile_points pts;
    ta_diag_list d;
    ta_diag_init(&d);
    if (ta_profile_csv_load(path, &pts, &d) != TA_OK) {
        ta_diag_print_all(stderr, &d);
        exit(1);
    }
    ta_diag_free(&d);
    double cost[NLOADS];
    ta_profile *p = NULL;
    char msg[256];
    for (int k = 0; k < NLOADS; k++) {
        ta_profile_free(p);
        double t0 = cpu_us();
        if (ta_profile_create(pts.y_m, pts.z_m, pts.n, &p, msg, sizeof msg) != TA_OK) {
            fprintf(stderr, "bench_profile: %s: %s\n", path, msg);
            exit(1);
        }
        cost[k] = cpu_us() - t0;
    }
    ta_profile_points_free(&pts);
    *load_us = median(cost, NLOADS);
    return p;
}

static ta_sim *make(int reduction, double rtol)
{
    char msg[256];
    ta_sim_settings st;
    ta_sim_settings_defaults(&st);
    st.level_floor_reduction = reduction;
    if (rtol > 0.0) {
        st.accuracy_rel = 0.0;
        st.rel_tol = st.abs_tol = rtol;
    }
    ta_sim *sim;
    if (ta_sim_create(&st, &sim, msg, sizeof msg) != TA_OK) {
        fprintf(stderr, "bench_profile: %s\n", msg);
        exit(1);
    }
    return sim;
}

int main(void)
{
    char msg[256];
    ta_sim *sim[2] = {make(1, 0.0), make(0, 0.0)}, *ref = make(0, 1e-12);
    const char *how[2] = {"reduction", "integrated"};
    printf("profile vs torus, 39.81 m/s, 3-12 deg; reduction: the defaults on this level floor (level-floor "
           "reduction), integrated: every contact integrated (a sloped floor, friction):\n");
    ta_surface torus;
    ta_surface_torus(&torus, 38.0, 0.125);
    double us_torus[2];
    for (int m = 0; m < 2; m++) {
        char what[96];
        snprintf(what, sizeof what, "torus R 38 m, r 0.125 m, %s", how[m]);
        us_torus[m] = time_surface(sim[m], &torus, what);
    }
    const char *files[2] = {"tracks/profiles/whistler-t16-exit.csv", "tests/data/profiles/quarter-circle-5mm.csv"};
    const double R0[2] = {37.875, 38.0};
    for (int k = 0; k < 2; k++) {
        double load_us;
        ta_profile *p = load(files[k], &load_us);
        ta_surface s;
        if (ta_profile_surface(p, R0[k], 0.0, &s, msg, sizeof msg) != TA_OK) {
            fprintf(stderr, "bench_profile: %s\n", msg);
            return 1;
        }
        for (int m = 0; m < 2; m++) {
            char what[160];
            snprintf(what, sizeof what, "profile %s (%zu points), %s", k ? "quarter circle, exact" : "Whistler, synthetic",
                     ta_profile_n_points(p), how[m]);
            double us = time_surface(sim[m], &s, what);
            printf("  %-44s %s: %.2fx the torus; h_z error %.2g of the 1e-6 target against rtol 1e-12\n", "  ", how[m],
                   us / us_torus[m], accuracy(sim[m], ref, &s));
        }
        printf("  %-44s median %6.1f us CPU (check, fit, noise, spline, entry point)\n", "  reading it", load_us);
        ta_profile_free(p);
    }
    for (int m = 0; m < 2; m++)
        ta_sim_free(sim[m]);
    ta_sim_free(ref);
    return 0;
}
