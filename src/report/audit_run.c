/*
 * audit_run.c - an audit run as every writer sees it: its totals, and the
 * numbering of its sections across tracks.
 */
#include "ta_report.h"

void ta_audit_totals(const ta_audit_run *run, size_t *sections, size_t *pass, size_t *fail)
{
    *sections = *pass = *fail = 0;
    for (size_t i = 0; i < run->n_tracks; i++) {
        *sections += run->tracks[i].n_findings;
        *pass += run->tracks[i].n_pass;
        *fail += run->tracks[i].n_fail;
    }
}

size_t ta_audit_failing_tracks(const ta_audit_run *run)
{
    size_t n = 0;
    for (size_t i = 0; i < run->n_tracks; i++)
        n += !ta_track_audit_passes(&run->tracks[i]);
    return n;
}

size_t ta_doc_section_offset(const ta_report_doc *doc, size_t track)
{
    size_t n = 0;
    for (size_t i = 0; i < track && i < doc->run->n_tracks; i++)
        n += doc->run->tracks[i].n_findings;
    return n;
}
