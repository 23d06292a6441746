/*
 * audit_progress.c - ta_audit_track one section at a time (ta_audit_progress.h).
 *
 * ta_audit_track checks the speed of every section before it simulates any, so
 * that all missing speeds are reported at once.  That pass is kept: the whole
 * track is first audited as a copy whose fillets are square corners, which
 * runs the same speed checks and no simulation at all.  Then each section is
 * audited as a one-section view of the track; its finding points into the
 * caller's track, as ta_audit_track's do.
 */
#include <stdlib.h>
#include <string.h>

#include "ta_audit_progress.h"

ta_status ta_audit_track_progress(ta_sim *sim, const ta_track *track, const ta_rules *rules,
                                  const ta_audit_options *opts, ta_track_audit *out, ta_diag_list *diags,
                                  ta_progress_fn progress, void *ctx)
{
    memset(out, 0, sizeof *out);
    size_t n = track->n_sections;

    /* 1. speeds of every section, no simulation */
    ta_section *square = malloc((n ? n : 1) * sizeof *square);
    if (!square) {
        ta_diag_add(diags, track->file, 0, 0, "", "out of memory for %zu sections", n);
        return TA_ERR_NOMEM;
    }
    if (n)
        memcpy(square, track->sections, n * sizeof *square);
    for (size_t i = 0; i < n; i++)
        square[i].fillet_radius_m = 0.0;
    ta_track t = *track;
    t.sections = square;
    ta_track_audit pre;
    ta_status st = ta_audit_track(sim, &t, rules, opts, &pre, diags);
    free(square);
    if (st != TA_OK)
        return st;
    ta_track_audit_free(&pre);

    /* 2. each section */
    out->track = track;
    out->findings = calloc(n ? n : 1, sizeof *out->findings);
    if (!out->findings) {
        ta_diag_add(diags, track->file, 0, 0, "", "out of memory for %zu sections", n);
        return TA_ERR_NOMEM;
    }
    for (size_t i = 0; i < n; i++) {
        if (progress)
            progress(i, n, ctx);
        ta_track one = *track;
        one.sections = &track->sections[i];
        one.n_sections = 1;
        ta_track_audit a;
        st = ta_audit_track(sim, &one, rules, opts, &a, diags);
        if (st != TA_OK) {
            ta_track_audit_free(out);
            return st;
        }
        out->findings[i] = a.findings[0];
        out->n_findings++;
        out->n_pass += a.n_pass;
        out->n_fail += a.n_fail;
        ta_track_audit_free(&a);
    }
    return TA_OK;
}
