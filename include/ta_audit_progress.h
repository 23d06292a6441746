/*
 * ta_audit_progress.h - ta_audit_track with a callback before each section,
 * so that the command line can show progress on long runs.  Same findings,
 * same diagnostics as ta_audit_track.
 *
 * (Stop-gap until ta_audit_track itself takes a callback: this audits the
 * track one section at a time through ta_audit_track.)
 */
#ifndef TA_AUDIT_PROGRESS_H
#define TA_AUDIT_PROGRESS_H

#include "ta_audit.h"

/* Called before section k (0-based) of n is audited. */
typedef void (*ta_progress_fn)(size_t k, size_t n, void *ctx);

ta_status ta_audit_track_progress(ta_sim *sim, const ta_track *track, const ta_rules *rules,
                                  const ta_audit_options *opts, ta_track_audit *out, ta_diag_list *diags,
                                  ta_progress_fn progress, void *ctx);

#endif
