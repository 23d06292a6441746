/*
 * audit_csv.c - the audit as a table for a spreadsheet: one row per judged
 * item (a fillet location of a track), a header row first.
 *
 * The columns mirror the JSON report's keys for tracks[].sections[] (a nested
 * object's key prefixed with its name: geometry_slope_rad, worst_case_margin_m)
 * and carry their units in the name; numbers are written as in the JSON
 * (%.10g), so that the two read the same, and a JSON null is an empty field.
 * Flags are one field, separated by spaces.  Text from the inputs (track
 * names, section ids) is quoted as RFC 4180 says: a field holding a comma, a
 * double quote or a line break is enclosed in double quotes, each double
 * quote doubled.  Lines end in LF, as the other CSV outputs' do.
 */
#include "finding_values.h"
#include "ta_report.h"

/* One line: the header or finding f of track a.  The names and the values
 * come from the same facts (finding_values.h), so that they never part. */
static void line(FILE *out, bool header, const ta_track_audit *a, const ta_finding *f)
{
    ta_finding_facts ff;
    ta_finding_facts_get(f, &ff);
    const ta_fact track[] = {
        TA_FACT_S("track", a->track->name), TA_FACT_S("track_file", a->track->file),
        TA_FACT_S("track_verdict", ta_track_audit_passes(a) ? "PASS" : "FAIL"),
    };
    /* the objects of the JSON's section, their keys prefixed with the object's name */
    static const struct {
        int from, to;
        const char *prefix;
    } parts[] = {
        { 0, FV_GEOMETRY, "" }, { FV_GEOMETRY, FV_WORST_CASE, "geometry_" },
        { FV_WORST_CASE, FV_ENTRY, "worst_case_" }, { FV_ENTRY, FV_REACH, "computed_entry_" },
        { FV_REACH, FV_COUNT, "" },
    };
    int n = 0;
    ta_facts_csv(out, track, TA_FACTS_N(track), header, "", &n);
    for (size_t i = 0; i < TA_FACTS_N(parts); i++)
        ta_facts_csv(out, ff.fact + parts[i].from, (size_t)(parts[i].to - parts[i].from), header, parts[i].prefix, &n);
    fputc('\n', out);
}

ta_status ta_write_audit_csv(FILE *out, const ta_audit_run *run)
{
    /* the header is written by line() on an empty finding, whose values it
     * never writes: the columns are named in one place */
    static const ta_track empty_track;
    static const ta_section empty_section;
    const ta_track_audit none = {.track = &empty_track};
    const ta_finding nothing = {.section = &empty_section};
    line(out, true, &none, &nothing);
    for (size_t i = 0; i < run->n_tracks; i++)
        for (size_t k = 0; k < run->tracks[i].n_findings; k++)
            line(out, false, &run->tracks[i], &run->tracks[i].findings[k]);
    return TA_OK; /* it allocates nothing */
}
