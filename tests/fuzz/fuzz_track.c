/*
 * fuzz_track.c - libFuzzer harness for the track loader (ta_track_parse).
 *
 * Any input must give TA_OK with a track that honours ta_model.h's invariants,
 * or an error with at least one diagnostic; never a crash, a hang, a leak or a
 * sanitizer report.  The diagnostics are formatted too (to /dev/null), since
 * they quote the offending input.
 */
#include <assert.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "fuzz_loader.h"
#include "ta_model.h"

static void check_track(const ta_track *t)
{
    assert(t->n_sections > 0 && t->n_sections <= TA_MAX_SECTIONS);
    for (size_t i = 0; i < t->n_sections; i++) {
        const ta_section *s = &t->sections[i];
        assert(s->id && s->turn);
        assert(isfinite(s->turn_radius_m) && s->turn_radius_m > 0.0);
        assert(isfinite(s->fillet_radius_m) && s->fillet_radius_m >= 0.0 &&
               s->fillet_radius_m < s->turn_radius_m);
        assert(isfinite(s->slope_rad) && fabs(s->slope_rad) <= 0.35);
        assert(isfinite(s->exit_wall_height_m) && s->exit_wall_height_m > 0.0);
        assert(!s->has_speed || (s->speed_mps > 0.0 && s->speed_mps <= 60.0));
    }
}

FUZZ_LOADER(ta_track, ta_track_parse, check_track, ta_track_free)
