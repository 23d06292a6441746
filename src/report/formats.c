/*
 * formats.c - the audit report formats, one row each (ta_report.h).
 *
 * A new format is one new file with its writer, declared and listed here:
 * `audit --format NAME`, `-o FILE`, the reports directory and the help text
 * all follow from this table.  A document format (one with headings, tables
 * and figures) is best written as a doc_markup instance, like audit_md.c.
 */
#include <string.h>

#include "ta_report.h"

static ta_status write_text(FILE *out, const ta_report_doc *doc) { return ta_write_audit_text(out, doc->run); }
static ta_status write_json(FILE *out, const ta_report_doc *doc) { return ta_write_audit_json(out, doc->run); }
static ta_status write_csv(FILE *out, const ta_report_doc *doc) { return ta_write_audit_csv(out, doc->run); }

/* The first row is the default; the order is the order of the help text. */
const ta_report_format ta_report_formats[] = {
    /* name    file extension  writer                 figures  figure files */
    {"text", "txt", write_text, false, false},
    {"json", "json", write_json, false, false},
    {"md", "md", ta_write_audit_md_doc, true, true},
    {"html", "html", ta_write_audit_html, true, false},
    {"csv", "csv", write_csv, false, false},
};
const size_t ta_report_format_count = sizeof ta_report_formats / sizeof ta_report_formats[0];

const ta_report_format *ta_report_format_find(const char *name)
{
    for (size_t i = 0; name && i < ta_report_format_count; i++)
        if (strcmp(ta_report_formats[i].name, name) == 0)
            return &ta_report_formats[i];
    return NULL;
}
