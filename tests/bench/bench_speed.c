/*
 * bench_speed.c - CPU cost of one full-track speed prediction (issue 11).
 *
 * Track: tracks/example-design.yaml's centreline (16 curves, 19 grade points)
 * stretched to 1,400 m (every station x 1400/1350), at the fastest end of its
 * speed model, with queries at its 8 section stations and samples every 5 m.
 *
 * Tolerance: the loosest CVODE relative tolerance (absolute tolerance equal to
 * it) such that it and every tighter candidate give the speed within 1e-6
 * relative of a reference run at rtol 1e-13 at every 5 m sample and at the
 * maximum.  Cost: CLOCK_THREAD_CPUTIME_ID around each ta_speed_predict (the
 * machine is shared: CPU time, not wall time), the median of NRUNS runs.
 *
 * Scaling (issue 19: linear in curves and grade points): a synthetic
 * centreline of N curves, one every 30 m (20 m long, radius 40-60 m, 5 m
 * transitions), and a grade point every 50 m (alternately 10% and 7%), 5 m
 * samples kept; N = 5,000, 20,000, 100,000, the median of 3 runs (1 at
 * 100,000 or where the size before projects past 5 s), a size skipped when
 * the one before it projects past 60 s.
 *
 * Calibration (issue 19): ta_calibrate on tracks/example-design.yaml's splits
 * with its defaults, the median of 21 runs, with its predictions and standard
 * errors (target: at most 25 predictions and 20 ms).
 *
 * Only the API both this code and the code before the issue-19 work share is
 * used, so that `make bench BENCH_BASE=COMMIT` runs the same file on both.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bench_util.h"
#include "ta_speed.h"

enum { NRUNS = 400, MAXS = 400 };   /* keep() stores the first MAXS speeds only */
#define LENGTH_M 1400.0
#define ERR_TARGET 1e-6

typedef struct {
    double v[MAXS];
    size_t n;
} speeds;

static int keep(const ta_speed_sample *s, void *ctx)
{
    speeds *sp = ctx;
    if (sp->n < MAXS)
        sp->v[sp->n++] = s->speed_mps;
    return 0;
}

static ta_speed_solver *solver(double rtol)
{
    ta_speed_settings st;
    ta_speed_settings_defaults(&st);
    st.rel_tol = st.abs_tol = rtol;
    char msg[256];
    ta_speed_solver *sv = ta_speed_solver_create(&st, msg, sizeof msg);
    if (!sv) {
        fprintf(stderr, "bench_speed: %s\n", msg);
        exit(1);
    }
    return sv;
}

static void run(ta_speed_solver *sv, const ta_track *t, const ta_speed_params *p, ta_speed_query *q, size_t nq,
                speeds *out, ta_speed_result *r)
{
    out->n = 0;
    if (ta_speed_predict(sv, &t->centreline, p, 5.0, keep, out, q, nq, r) != TA_OK) {
        fprintf(stderr, "bench_speed: %s\n", ta_speed_error(sv));
        exit(1);
    }
}

static double worst_error(const speeds *a, const ta_speed_result *ra, const speeds *ref,
                          const ta_speed_result *rr)
{
    double e = fabs(ra->max_speed_mps - rr->max_speed_mps) / rr->max_speed_mps;
    for (size_t i = 0; i < ref->n && i < a->n; i++)
        e = fmax(e, fabs(a->v[i] - ref->v[i]) / ref->v[i]);
    return a->n == ref->n ? e : INFINITY;
}

int main(void)
{
    ta_track t;
    ta_diag_list d;
    ta_diag_init(&d);
    if (ta_track_load("tracks/example-design.yaml", &t, &d) != TA_OK || !t.has_centreline) {
        fprintf(stderr, "bench_speed: cannot load tracks/example-design.yaml with its centreline\n");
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
    ta_speed_query q[64];
    size_t nq = 0;
    for (size_t i = 0; i < t.n_sections && nq < 64; i++)
        if (t.sections[i].has_station)
            q[nq++].station_m = t.sections[i].station_m * f;
    ta_speed_params p;
    ta_track_speed_params(&t, &p);

    static speeds ref, cur;
    ta_speed_result rref, r;
    ta_speed_solver *sv = solver(1e-13);
    run(sv, &t, &p, q, nq, &ref, &rref);
    ta_speed_solver_free(sv);

    const double cands[] = { 1e-4, 3e-5, 1e-5, 3e-6, 1e-6, 3e-7, 1e-7, 3e-8, 1e-8, 1e-9, 1e-10 };
    const int nc = (int)(sizeof cands / sizeof *cands);
    double err[16];
    for (int k = 0; k < nc; k++) {
        sv = solver(cands[k]);
        run(sv, &t, &p, q, nq, &cur, &r);
        err[k] = worst_error(&cur, &r, &ref, &rref);
        ta_speed_solver_free(sv);
    }
    int chosen = nc - 1;
    for (int k = nc - 1; k >= 0 && err[k] <= ERR_TARGET; k--)
        chosen = k;
    ta_speed_settings defaults;
    ta_speed_settings_defaults(&defaults);

    printf("bench_speed: one full-track prediction, %.0f m, %zu curves, %zu grade points, %zu queries, 5 m samples\n",
           LENGTH_M, c->n_curves, c->n_grade, nq);
    for (int k = 0; k < nc; k++)
        printf("  rtol %-7.0e worst relative speed error %.2e%s\n", cands[k], err[k],
               k == chosen ? "   <- loosest within 1e-6 (and all tighter)" : "");
    double rtols[2] = { cands[chosen], defaults.rel_tol };
    const char *names[2] = { "loosest within 1e-6", "default settings" };
    for (int m = 0; m < 2; m++) {
        sv = solver(rtols[m]);
        double *times = malloc(NRUNS * sizeof *times);
        for (int i = 0; i < NRUNS; i++) {
            double t0 = cpu_us();
            run(sv, &t, &p, q, nq, &cur, &r);
            times[i] = cpu_us() - t0;
        }
        qsort(times, NRUNS, sizeof *times, cmp_double);
        printf("  %s (rtol %.0e): median %.3f ms CPU over %d runs (%zu pieces, %ld steps, %ld RHS evaluations); "
               "target < 5 ms\n", names[m], rtols[m], times[NRUNS / 2] * 1e-3, NRUNS, r.n_pieces, r.steps,
               r.rhs_evals);
        free(times);
        ta_speed_solver_free(sv);
    }

    /* ---- scaling in the number of curves ---- */
    printf("bench_speed: cost against the number of curves (a curve every 30 m, a grade point every 50 m, 5 m "
           "samples)\n");
    double prev_ms = 0.0;
    int prev_n = 0;
    const int sizes[3] = { 5000, 20000, 100000 };
    for (int k = 0; k < 3; k++) {
        int nc = sizes[k];
        double quad_ms = prev_ms * ((double)nc / prev_n) * ((double)nc / prev_n);
        if (prev_n && quad_ms > 60e3 && prev_ms * ((double)nc / prev_n) > 60e3 / 8) {
            printf("  %6d curves: skipped (%.0f ms at %d: quadratic growth would take minutes)\n", nc, prev_ms,
                   prev_n);
            continue;
        }
        double len = 30.0 * nc + 30.0;
        size_t ng = (size_t)(len / 50.0) + 2;
        ta_grade_point *g = malloc(ng * sizeof *g);
        ta_curve *cv = malloc((size_t)nc * sizeof *cv);
        if (!g || !cv)
            return 1;
        for (size_t i = 0; i < ng; i++)
            g[i] = (ta_grade_point){ i + 1 == ng ? len : 50.0 * (double)i, i % 2 ? 7.0 : 10.0 };
        for (int i = 0; i < nc; i++)
            cv[i] = (ta_curve){ 10.0 + 30.0 * i, 20.0, 40.0 + 20.0 * (i % 3) / 2.0, 5.0,
                                i % 2 ? TA_CURVE_LEFT : TA_CURVE_RIGHT };
        ta_centreline big = { 5.0, g, ng, cv, (size_t)nc };
        static speeds sink;
        sv = solver(defaults.rel_tol);
        int runs = nc >= 100000 || (prev_n && quad_ms > 5e3) ? 1 : 3;   /* a slow size once */
        double times[3];
        for (int i = 0; i < runs; i++) {
            sink.n = 0;
            double t0 = cpu_us();
            if (ta_speed_predict(sv, &big, &p, 5.0, keep, &sink, NULL, 0, &r) != TA_OK) {
                fprintf(stderr, "bench_speed: %s\n", ta_speed_error(sv));
                return 1;
            }
            times[i] = cpu_us() - t0;
        }
        double ms = median(times, runs) * 1e-3;
        printf("  %6d curves, %6zu grade points, %.0f km: %9.1f ms CPU (%s of %d; %zu pieces, %ld steps; "
               "%.2f us per piece)%s\n", nc, ng, len * 1e-3, ms, runs > 1 ? "median" : "one", runs, r.n_pieces,
               r.steps, 1e3 * ms / (double)r.n_pieces, nc == 100000 ? "; target <= 2 s" : "");
        ta_speed_solver_free(sv);
        free(g);
        free(cv);
        prev_ms = ms;
        prev_n = nc;
    }

    /* ---- calibration of the example ---- */
    ta_track ex;
    ta_diag_init(&d);
    if (ta_track_load("tracks/example-design.yaml", &ex, &d) != TA_OK) {
        fprintf(stderr, "bench_speed: cannot load tracks/example-design.yaml\n");
        return 1;
    }
    ta_diag_free(&d);
    ta_calib_options co;
    ta_calib_options_defaults(&ex, &co);
    enum { NCAL = 21 };
    double ct[NCAL];
    ta_calibration cal;
    for (int i = 0; i < NCAL; i++) {
        char msg[512];
        double t0 = cpu_us();
        if (ta_calibrate(&ex, &co, &cal, msg, sizeof msg) != TA_OK) {
            fprintf(stderr, "bench_speed: %s\n", msg);
            return 1;
        }
        ct[i] = cpu_us() - t0;
        if (i + 1 < NCAL)
            ta_calibration_free(&cal);
    }
    printf("bench_speed: calibration of tracks/example-design.yaml (%zu splits): median %.2f ms CPU of %d, %d "
           "predictions (target <= 25 and 20 ms); friction %.9f +- %.6e, drag area %.9f +- %.6e m^2, max speed "
           "%.4f +- %.6f m/s\n", cal.n_splits, median(ct, NCAL) * 1e-3, NCAL, cal.evaluations,
           cal.params.friction_coeff, cal.friction_stderr, cal.params.drag_area_m2, cal.drag_area_stderr_m2,
           cal.max_speed_mps, cal.max_speed_stderr_mps);
    ta_calibration_free(&cal);
    ta_track_free(&ex);
    ta_track_free(&t);
    return 0;
}
