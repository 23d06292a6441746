/*
 * bench_sim.c - accuracy and cost of the contact simulation: one run, a batch,
 * an angle sweep.
 *
 * Accuracy: the 64 closed-form cases of tests/test_invariants.c (same seed and
 * ranges), at the default settings; the error of h_z and s_lz as a fraction of
 * the accuracy target (1e-6 relative, or 1e-7 m of h_z below 0.1 m; see
 * ta_sim.h), worst over the cases.
 *
 * Cost: thread CPU time (CLOCK_THREAD_CPUTIME_ID), so that the other processes
 * on a shared machine do not count; medians.  Parameters: the paper's Table 1
 * (R 38 m, r 0.125 m, s0 39.81 m/s), entry angle 3-12 deg.
 *   - single simulation: one ta_sim_run, NRUNS runs cycling through 200 angles;
 *   - batch: ta_sim_run_batch of K angles spread over 3-12 deg, per trajectory;
 *   - sweep: 100 angles 0.1-10 deg, one batch call (where the library has one).
 *
 * The same source builds against an older library without ta_sim_run_batch
 * (make bench BENCH_BASE=commit compares): there a batch and a sweep are
 * loops of single runs.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bench_util.h"
#include "ta_sim.h"

enum { NANGLES = 200, NRUNS = 2000, NSWEEPS = 30, SWEEP_POINTS = 100, NCASES = 64, MAXK = 256 };

static const double R_M = 38.0, FILLET_M = 0.125, SPEED_MPS = 39.81;

static double angle_deg(int i) { return 3.0 + 9.0 * i / (NANGLES - 1); }

static ta_sim_input input(double R, double r, double slope, double speed, double angle)
{
    ta_sim_input in;
    ta_sim_input_defaults(&in);
    ta_surface_for_slope(&in.surface, R, r, slope);
    in.speed_mps = speed;
    in.entry_angle_rad = angle * M_PI / 180.0;
    return in;
}

static void die(ta_sim *sim)
{
    fprintf(stderr, "bench_sim: %s\n", ta_sim_error(sim));
    exit(1);
}

static void run_or_die(ta_sim *sim, const ta_sim_input *in, ta_sim_result *res)
{
    if (ta_sim_run(sim, in, res, 0.0, NULL, NULL) != TA_OK)
        die(sim);
}

static void batch_or_die(ta_sim *sim, const ta_sim_input *in, int k, ta_sim_result *res)
{
#ifdef TA_SIM_BATCH_MAX
    if (ta_sim_run_batch(sim, in, (size_t)k, res, NULL) != TA_OK)
        die(sim);
#else
    for (int i = 0; i < k; i++)
        run_or_die(sim, &in[i], &res[i]);
#endif
}

/* ------------------------------------------------------------- accuracy */

static uint64_t lcg_state;

static double lcg_uniform(double lo, double hi)
{
    lcg_state = lcg_state * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * (double)(lcg_state >> 11) / 9007199254740992.0;
}

static void accuracy(ta_sim *sim)
{
    lcg_state = 20100212; /* tests/test_invariants.c's seed */
    ta_sim_input in[NCASES];
    ta_sim_result single[NCASES], batch[NCASES];
    for (int i = 0; i < NCASES; i++) {
        double a = lcg_uniform(3.0, 15.0), s = lcg_uniform(25.0, 45.0), R = lcg_uniform(15.0, 80.0),
               r = lcg_uniform(0.05, 0.3);
        in[i] = input(R, r, 0.0, s, a);
        run_or_die(sim, &in[i], &single[i]);
    }
    batch_or_die(sim, in, NCASES, batch);
    double worst[2][2] = {{0, 0}, {0, 0}}; /* [single, batch][h_z, s_lz] */
    for (int i = 0; i < NCASES; i++) {
        ta_sim_result cf;
        const ta_surface *sf = &in[i].surface;
        if (ta_closed_form_torus(sf->turn_radius_m, sf->fillet_radius_m, in[i].speed_mps, in[i].entry_angle_rad,
                                 TA_GRAVITY_MPS2, 1.0, &cf, NULL, 0) != TA_OK) {
            fprintf(stderr, "bench_sim: closed form failed\n");
            exit(1);
        }
        if (cf.launch_vertical_speed_mps == 0.0)
            continue;
        double h = cf.zenith_height_m, s = cf.launch_vertical_speed_mps;
        double h_tol = h >= 0.1 ? 1e-6 * h : 1e-7, s_tol = h >= 0.1 ? 1e-6 * s : 1e-7 * TA_GRAVITY_MPS2 / s;
        for (int k = 0; k < 2; k++) {
            const ta_sim_result *r = k ? &batch[i] : &single[i];
            worst[k][0] = fmax(worst[k][0], fabs(r->zenith_height_m - h) / h_tol);
            worst[k][1] = fmax(worst[k][1], fabs(r->launch_vertical_speed_mps - s) / s_tol);
        }
    }
    const ta_sim_settings *st = ta_sim_get_settings(sim);
    printf("accuracy (rtol %g, atol %g), 64 closed-form cases, worst error / target (1e-6 rel; 1e-7 m below "
           "h_z 0.1 m): single h_z %.2f s_lz %.2f; batch h_z %.2f s_lz %.2f\n",
           st->rel_tol, st->abs_tol, worst[0][0], worst[0][1], worst[1][0], worst[1][1]);
}

/* ----------------------------------------------------------------- cost */

static void time_single(ta_sim *sim, double slope)
{
    static double cost[NRUNS];
    ta_sim_result res;
    double steps = 0.0;
    for (int i = 0; i < 100; i++) { /* warm up caches and the branch predictor */
        ta_sim_input in = input(R_M, FILLET_M, slope, SPEED_MPS, angle_deg(i % NANGLES));
        run_or_die(sim, &in, &res);
    }
    for (int i = 0; i < NRUNS; i++) {
        ta_sim_input in = input(R_M, FILLET_M, slope, SPEED_MPS, angle_deg(i % NANGLES));
        double t0 = cpu_us();
        run_or_die(sim, &in, &res);
        cost[i] = cpu_us() - t0;
        steps += (double)res.steps;
    }
    printf("single simulation (slope %g): median %.1f us CPU over %d runs (mean %.1f CVODE steps)\n", slope,
           median(cost, NRUNS), NRUNS, steps / NRUNS);
}

static void time_batch(ta_sim *sim, int k)
{
    enum { REPS = 21 };
    static ta_sim_input in[MAXK];
    static ta_sim_result res[MAXK];
    double cost[REPS];
    for (int i = 0; i < k; i++)
        in[i] = input(R_M, FILLET_M, 0.0, SPEED_MPS, 3.0 + 9.0 * i / (k > 1 ? k - 1 : 1));
    batch_or_die(sim, in, k, res);
    for (int r = 0; r < REPS; r++) {
        double t0 = cpu_us();
        batch_or_die(sim, in, k, res);
        cost[r] = (cpu_us() - t0) / k;
    }
    double steps = 0.0;
    for (int i = 0; i < k; i++)
        steps = fmax(steps, (double)res[i].steps);
    printf("batch of K = %3d (3-12 deg): median %.1f us CPU per trajectory over %d batches (%.0f CVODE steps)\n", k,
           median(cost, REPS), REPS, steps);
}

static void time_sweep(ta_sim *sim)
{
    double cost[NSWEEPS];
    ta_sim_input in[SWEEP_POINTS];
    ta_sim_result res[SWEEP_POINTS];
    for (int i = 0; i < SWEEP_POINTS; i++)
        in[i] = input(R_M, FILLET_M, 0.0, SPEED_MPS, 0.1 * (i + 1));
    for (int k = 0; k < NSWEEPS; k++) {
        double t0 = cpu_us();
        batch_or_die(sim, in, SWEEP_POINTS, res);
        cost[k] = cpu_us() - t0;
    }
    printf("sweep of %d angles 0.1-10 deg: median %.2f ms CPU over %d sweeps\n", SWEEP_POINTS,
           median(cost, NSWEEPS) * 1e-3, NSWEEPS);
}

int main(void)
{
    char msg[256];
    /* the integrator on every contact: this is the engine's benchmark */
    ta_sim_settings st;
    ta_sim_settings_defaults(&st);
    st.level_floor_reduction = 0;
    /* and reduced, the defaults: the level floor by the level-floor reduction */
    ta_sim *sim, *reduced = NULL;
    if (ta_sim_create(&st, &sim, msg, sizeof msg) != TA_OK ||
        ta_sim_create(NULL, &reduced, msg, sizeof msg) != TA_OK) {
        fprintf(stderr, "bench_sim: %s\n", msg);
        return 1;
    }
    accuracy(sim);
    printf("level-floor reduction: ");
    accuracy(reduced);
    printf("level-floor reduction: ");
    time_single(reduced, 0.0);
    ta_sim_free(reduced);
    time_single(sim, 0.0);
    time_single(sim, 0.1);
    const int ks[] = {8, 32, 64, 128, 256};
    for (size_t i = 0; i < sizeof ks / sizeof ks[0]; i++)
        time_batch(sim, ks[i]);
    time_sweep(sim);
    ta_sim_free(sim);
    return 0;
}
