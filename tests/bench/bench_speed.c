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
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bench_util.h"
#include "ta_speed.h"

enum { NRUNS = 400, MAXS = 400 };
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
    ta_track_free(&t);
    return 0;
}
