/*
 * bench_sim.c - wall-clock cost of one contact simulation and of an angle sweep.
 *
 * Parameters: the paper's Table 1 (R 38 m, r 0.125 m, s0 39.81 m/s), entry
 * angle varied over 3-12 deg across runs, floor slope 0 and 0.1.
 *
 * Tolerance: the loosest relative tolerance (absolute tolerance equal to it;
 * the states are O(0.01) to O(40)) such that it and every tighter candidate
 * give the launch vertical speed within 1e-6 relative of ta_closed_form_torus
 * at every benchmarked angle on the level floor.  The error is not monotone
 * in the tolerance, hence "and every tighter candidate".
 *
 * Cost: CLOCK_MONOTONIC around each ta_sim_run; the median over NRUNS runs.
 * A sweep is 100 angles 0.1-10 deg on the level floor; median over NSWEEPS.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "ta_sim.h"

enum { NANGLES = 200, NRUNS = 2000, NSWEEPS = 30, SWEEP_POINTS = 100 };

static const double R_M = 38.0, FILLET_M = 0.125, SPEED_MPS = 39.81;
static const double ERR_TARGET = 1e-6;

static double now_us(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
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

static ta_sim_input input(double slope, double angle)
{
    ta_sim_input in;
    ta_sim_input_defaults(&in);
    ta_surface_for_slope(&in.surface, R_M, FILLET_M, slope);
    in.speed_mps = SPEED_MPS;
    in.entry_angle_rad = angle * M_PI / 180.0;
    return in;
}

static ta_sim *make_sim(const ta_sim_settings *st)
{
    char msg[256];
    ta_sim *sim = ta_sim_create(st, msg, sizeof msg);
    if (!sim) {
        fprintf(stderr, "bench_sim: %s\n", msg);
        exit(1);
    }
    return sim;
}

static void run_or_die(ta_sim *sim, const ta_sim_input *in, ta_sim_result *res)
{
    if (ta_sim_run(sim, in, res, 0.0, NULL, NULL) != TA_OK) {
        fprintf(stderr, "bench_sim: %s\n", ta_sim_error(sim));
        exit(1);
    }
}

/* Worst relative error of s_lz against the closed form over the angle set. */
static double worst_error(const ta_sim_settings *st, const double *oracle)
{
    ta_sim *sim = make_sim(st);
    double worst = 0.0;
    for (int i = 0; i < NANGLES; i++) {
        ta_sim_input in = input(0.0, angle_deg(i));
        ta_sim_result res;
        run_or_die(sim, &in, &res);
        double e = oracle[i] != 0.0 ? fabs(res.launch_vertical_speed_mps / oracle[i] - 1.0)
                                    : fabs(res.launch_vertical_speed_mps);
        if (e > worst)
            worst = e;
    }
    ta_sim_free(sim);
    return worst;
}

/* Median cost of one simulation over NRUNS runs cycling through the angles. */
static void time_simulations(const ta_sim_settings *st, double slope, const char *label)
{
    static double cost[NRUNS];
    ta_sim *sim = make_sim(st);
    ta_sim_result res;
    double steps = 0.0, rhs = 0.0;
    for (int i = 0; i < 100; i++) { /* warm up caches and the branch predictor */
        ta_sim_input in = input(slope, angle_deg(i % NANGLES));
        run_or_die(sim, &in, &res);
    }
    for (int i = 0; i < NRUNS; i++) {
        ta_sim_input in = input(slope, angle_deg(i % NANGLES));
        double t0 = now_us();
        run_or_die(sim, &in, &res);
        cost[i] = now_us() - t0;
        steps += (double)res.steps;
        rhs += (double)res.rhs_evals;
    }
    ta_sim_free(sim);
    printf("simulation (slope %g, %s): median %.1f us over %d runs (mean %.1f CVODE steps, %.1f rhs evals)\n", slope,
           label, median(cost, NRUNS), NRUNS, steps / NRUNS, rhs / NRUNS);
}

static void time_sweep(const ta_sim_settings *st, const char *label)
{
    static double cost[NSWEEPS];
    ta_sim *sim = make_sim(st);
    ta_sim_result res;
    for (int k = 0; k < NSWEEPS; k++) {
        double t0 = now_us();
        for (int i = 1; i <= SWEEP_POINTS; i++) {
            ta_sim_input in = input(0.0, 0.1 * i);
            run_or_die(sim, &in, &res);
        }
        cost[k] = now_us() - t0;
    }
    ta_sim_free(sim);
    printf("sweep of %d angles 0.1-10 deg (slope 0, %s): median %.2f ms over %d sweeps\n", SWEEP_POINTS, label,
           median(cost, NSWEEPS) * 1e-3, NSWEEPS);
}

int main(void)
{
    /* The oracle: closed-form s_lz at every benchmarked angle (level floor). */
    static double oracle[NANGLES];
    for (int i = 0; i < NANGLES; i++) {
        ta_sim_result cf;
        if (ta_closed_form_torus(R_M, FILLET_M, SPEED_MPS, angle_deg(i) * M_PI / 180.0, TA_GRAVITY_MPS2, 1.0, &cf) !=
            TA_OK) {
            fprintf(stderr, "bench_sim: closed form failed\n");
            return 1;
        }
        oracle[i] = cf.launch_vertical_speed_mps;
    }

    /* Tightest to loosest; keep the last one that (with all before it) passes. */
    static const double candidates[] = {1e-8, 5e-8, 1e-7, 2e-7, 3e-7, 5e-7, 1e-6, 2e-6, 5e-6, 1e-5};
    ta_sim_settings chosen, st;
    ta_sim_settings_defaults(&chosen);
    double chosen_err = worst_error(&chosen, oracle);
    for (size_t i = 0; i < sizeof candidates / sizeof candidates[0]; i++) {
        ta_sim_settings_defaults(&st);
        st.rel_tol = st.abs_tol = candidates[i];
        double e = worst_error(&st, oracle);
        if (e > ERR_TARGET)
            break;
        chosen = st;
        chosen_err = e;
    }
    ta_sim_settings defaults;
    ta_sim_settings_defaults(&defaults);
    double default_err = worst_error(&defaults, oracle);

    char label[64], dlabel[64];
    snprintf(label, sizeof label, "rtol %g", chosen.rel_tol);
    snprintf(dlabel, sizeof dlabel, "defaults rtol %g atol %g", defaults.rel_tol, defaults.abs_tol);
    printf("tolerance: rtol %g, atol %g, the loosest with s_lz within %g of the closed form at %d angles 3-12 deg "
           "(slope 0): max relative error %.2e (defaults: %.2e)\n",
           chosen.rel_tol, chosen.abs_tol, ERR_TARGET, NANGLES, chosen_err, default_err);
    time_simulations(&chosen, 0.0, label);
    time_simulations(&chosen, 0.1, label);
    time_simulations(&defaults, 0.0, dlabel);
    time_simulations(&defaults, 0.1, dlabel);
    time_sweep(&chosen, label);
    time_sweep(&defaults, dlabel);
    return 0;
}
