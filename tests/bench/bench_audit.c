/*
 * bench_audit.c - cost of the audit.
 *
 *  1. The full audit of the bundled tracks (every .yaml file in tracks/ under
 *     rules/containment.yaml, tolerances included): loading and auditing,
 *     median wall-clock and process CPU time over NRUNS runs (one thread),
 *     and simulations per section.
 *  2. A synthetic track of 10,000 sections (parsed from generated YAML, no
 *     tolerances, varied geometry) on 2 threads: wall-clock and process CPU
 *     time and peak resident memory (getrusage).  On a loaded machine the wall
 *     time is noisy; the CPU time is the work.
 * Run from the project root (make bench does).
 */
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>

#include "bench_util.h"
#include "ta_audit.h"
#include "ta_model.h"

enum { NRUNS = 5, MAX_TRACKS = 64, BIG_SECTIONS = 10000 };

static double clock_s(clockid_t id)
{
    struct timespec ts;
    clock_gettime(id, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static double now_s(void) { return clock_s(CLOCK_MONOTONIC); }
static double cpu_s(void) { return clock_s(CLOCK_PROCESS_CPUTIME_ID); }

static int cmp_str(const void *a, const void *b) { return strcmp(*(char *const *)a, *(char *const *)b); }

static int fail(const char *what, ta_diag_list *d)
{
    fprintf(stderr, "bench_audit: %s\n", what);
    ta_diag_print_all(stderr, d);
    return 1;
}

int main(void)
{
    char *paths[MAX_TRACKS];
    int n = 0;
    DIR *dir = opendir("tracks");
    if (!dir) {
        fprintf(stderr, "bench_audit: run from the project root\n");
        return 1;
    }
    struct dirent *e;
    while ((e = readdir(dir)) && n < MAX_TRACKS) {
        size_t len = strlen(e->d_name);
        if (len > 5 && strcmp(e->d_name + len - 5, ".yaml") == 0) {
            paths[n] = malloc(len + 8);
            snprintf(paths[n], len + 8, "tracks/%s", e->d_name);
            n++;
        }
    }
    closedir(dir);
    qsort(paths, (size_t)n, sizeof *paths, cmp_str);

    ta_diag_list diags;
    ta_diag_init(&diags);
    ta_sim *sim;
    if (ta_sim_create(NULL, &sim, NULL, 0) != TA_OK)
        return fail("cannot create the simulator", &diags);
    double times[NRUNS], cpu[NRUNS];
    long sims = 0;
    size_t sections = 0;
    for (int run = 0; run < NRUNS; run++) {
        double t0 = now_s(), c0 = cpu_s();
        ta_rules rules;
        if (ta_rules_load("rules/containment.yaml", &rules, &diags) != TA_OK)
            return fail("cannot load rules", &diags);
        sims = 0;
        sections = 0;
        for (int i = 0; i < n; i++) {
            ta_track t;
            ta_track_audit a;
            if (ta_track_load(paths[i], &t, &diags) != TA_OK)
                return fail("cannot load a track", &diags);
            if (ta_audit_track(sim, &t, &rules, NULL, &a, &diags) != TA_OK)
                return fail("audit failed", &diags);
            for (size_t k = 0; k < a.n_findings; k++)
                sims += a.findings[k].simulations;
            sections += a.n_findings;
            ta_track_audit_free(&a);
            ta_track_free(&t);
        }
        ta_rules_free(&rules);
        times[run] = now_s() - t0;
        cpu[run] = cpu_s() - c0;
    }
    qsort(times, NRUNS, sizeof *times, cmp_double);
    qsort(cpu, NRUNS, sizeof *cpu, cmp_double);
    printf("audit of the bundled tracks (%d files, %zu sections, with tolerances): median %.3f s wall, %.3f s CPU "
           "over %d runs; %.0f simulations per section on average (%ld in all)\n",
           n, sections, times[NRUNS / 2], cpu[NRUNS / 2], NRUNS, (double)sims / (double)sections, sims);

    /* 10,000 sections: make bench-full only (make bench sets BENCH_QUICK) */
    if (getenv("BENCH_QUICK")) {
        ta_sim_free(sim);
        for (int i = 0; i < n; i++)
            free(paths[i]);
        ta_diag_free(&diags);
        return 0;
    }
    size_t cap = (size_t)BIG_SECTIONS * 260 + 1024, len = 0;
    char *yaml = malloc(cap);
    len += (size_t)snprintf(yaml + len, cap - len,
                            "name: synthetic 10000-section track (benchmark)\nspeeds: {measured_max: 35.0}\nturns:\n");
    for (int i = 0; i < BIG_SECTIONS; i++) {
        if (i % 100 == 0)
            len += (size_t)snprintf(yaml + len, cap - len, "  - name: \"T%d\"\n    sections:\n", i / 100);
        len += (size_t)snprintf(yaml + len, cap - len,
                                "      - {id: s%d, turn_radius: %.1f, fillet_radius: %.3f, slope: %.3f, in_bend: %s, "
                                "exit_wall_height: %.2f}\n",
                                i, 15.0 + (i * 7) % 66, (i % 4) * 0.05, ((i % 25) - 12) * 0.01,
                                i % 3 ? "true" : "false", 0.8 + (i % 9) * 0.3);
    }
    double t0 = now_s(), c0 = cpu_s();
    ta_track big;
    ta_rules rules;
    if (ta_rules_load("rules/containment.yaml", &rules, &diags) != TA_OK ||
        ta_track_parse("synthetic.yaml", yaml, len, &big, &diags) != TA_OK)
        return fail("cannot load the synthetic track", &diags);
    double t_load = now_s() - t0;
    ta_track_audit a;
    ta_audit_options opts;
    ta_audit_options_defaults(&opts);
    opts.threads = 2; /* the machine's two cores */
    if (ta_audit_track(sim, &big, &rules, &opts, &a, &diags) != TA_OK)
        return fail("synthetic audit failed", &diags);
    double t_all = now_s() - t0, c_all = cpu_s() - c0;
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    printf("audit of %d sections on 2 threads: %.1f s wall, %.1f s CPU (load %.3f s), %zu FAIL; peak resident memory "
           "%.1f MiB\n",
           BIG_SECTIONS, t_all, c_all, t_load, a.n_fail, (double)ru.ru_maxrss / 1024.0);
    ta_track_audit_free(&a);
    ta_track_free(&big);
    ta_rules_free(&rules);
    free(yaml);
    ta_sim_free(sim);
    for (int i = 0; i < n; i++)
        free(paths[i]);
    ta_diag_free(&diags);
    return 0;
}
