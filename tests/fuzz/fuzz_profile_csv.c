/*
 * fuzz_profile_csv.c - libFuzzer harness for the profile CSV reader
 * (ta_profile_csv_parse) and, on what it accepts, the profile built from the
 * points (ta_profile_create: noise, rounding, smoothing, entry point, shape
 * checks).
 *
 * Any input must give TA_OK with finite points that pass the checks, or an
 * error with at least one diagnostic; a profile that is created must have a
 * finite fit, noise and entry point; never a crash, a hang, a leak or a
 * sanitizer report.
 */
#include <assert.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "fuzz_loader.h"
#include "ta_profile.h"

/* Profiles larger than this are parsed but not built (the build is O(n) per
 * smoothing trial: a 100,000-point input would slow the fuzzer to a crawl
 * without reaching new code). */
#define FUZZ_BUILD_MAX_POINTS 2000

static void check_points(const ta_profile_points *p)
{
    assert(p->n >= TA_PROFILE_MIN_POINTS && p->n <= TA_PROFILE_MAX_POINTS);
    for (size_t i = 0; i < p->n; i++) {
        assert(isfinite(p->y_m[i]) && isfinite(p->z_m[i]));
        assert(p->line[i] >= 1 && p->col[i] >= 1);
    }
    if (p->n > FUZZ_BUILD_MAX_POINTS)
        return;
    ta_profile *pr = NULL;
    char msg[256];
    ta_status st = ta_profile_create(p->y_m, p->z_m, p->n, &pr, msg, sizeof msg);
    if (st != TA_OK) {
        assert(msg[0] != '\0');
        return;
    }
    const ta_profile_fit *f = ta_profile_get_fit(pr);
    assert(isfinite(f->fillet_radius_m) && f->fillet_radius_m >= TA_PROFILE_MIN_RADIUS_M);
    assert(isfinite(ta_profile_noise_m(pr)) && ta_profile_noise_m(pr) >= 0.0);
    assert(isfinite(ta_profile_entry_y(pr)) && isfinite(ta_profile_entry_z(pr)));
    ta_profile_free(pr);
}

FUZZ_LOADER(ta_profile_points, ta_profile_csv_parse, check_points, ta_profile_points_free)
