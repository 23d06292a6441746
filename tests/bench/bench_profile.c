/*
 * bench_profile.c - the cost of one simulation on a measured profile next to
 * one on the torus it stands for, and the cost of reading a profile (fit and
 * smoothing spline).
 *
 * Profiles: the synthetic Whistler survey (tracks/profiles/whistler-t16-exit.csv:
 * 171 points 1 cm apart, 1 mm noise) and the exact quarter circle 5 mm apart
 * (tests/data/profiles/quarter-circle-5mm.csv); torus: R 38 m, r 0.125 m.
 * Same speed (39.81 m/s) and angles (3-12 deg, cycled over 200), engine
 * defaults.  Thread CPU time, medians over NRUNS runs.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "ta_profile.h"
#include "ta_sim.h"

enum { NANGLES = 200, NRUNS = 2000, NLOADS = 21 };

static double cpu_us(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec * 1e6 + (double)ts.tv_nsec * 1e-3;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

static double angle_deg(int i) { return 3.0 + 9.0 * i / (NANGLES - 1); }

/* Median CPU per run and mean CVODE steps on a surface. */
static void time_surface(ta_sim *sim, const ta_surface *s, const char *what)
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
    printf("  %-44s median %6.1f us CPU per simulation (mean %.0f CVODE steps)\n", what, median(cost, NRUNS),
           steps / NRUNS);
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

int main(void)
{
    char msg[256];
    ta_sim *sim = ta_sim_create(NULL, msg, sizeof msg);
    if (!sim) {
        fprintf(stderr, "bench_profile: %s\n", msg);
        return 1;
    }
    printf("profile vs torus, 39.81 m/s, 3-12 deg:\n");
    ta_surface torus;
    ta_surface_torus(&torus, 38.0, 0.125);
    time_surface(sim, &torus, "torus R 38 m, r 0.125 m");
    const char *files[2] = {"tracks/profiles/whistler-t16-exit.csv", "tests/data/profiles/quarter-circle-5mm.csv"};
    const double R0[2] = {37.875, 38.0};
    for (int k = 0; k < 2; k++) {
        double load_us;
        ta_profile *p = load(files[k], &load_us);
        ta_surface s;
        if (ta_profile_surface(p, R0[k], 0.0, &s, msg, sizeof msg) != 0) {
            fprintf(stderr, "bench_profile: %s\n", msg);
            return 1;
        }
        char what[160];
        snprintf(what, sizeof what, "profile %s (%zu points)", k ? "quarter circle, exact" : "Whistler, synthetic",
                 ta_profile_n_points(p));
        time_surface(sim, &s, what);
        printf("  %-44s median %6.1f us CPU (check, fit, noise, spline, entry point)\n", "  reading it", load_us);
        ta_profile_free(p);
    }
    ta_sim_free(sim);
    return 0;
}
