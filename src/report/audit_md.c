/*
 * audit_md.c - the audit as Markdown (GitHub-flavoured tables), its figures
 * as SVG files beside it.
 *
 * This file says only how the document looks in Markdown (a doc_markup
 * instance); what it says, and in which order, is doc_walk.c's.  Every block
 * starts with a blank line, so blocks never run together; the title, the
 * first line of the file, does not.
 */
#include "doc_markup.h"

/* Text from input files: Markdown punctuation backslash-escaped, < > & as
 * entities (no raw HTML gets through), line breaks as spaces, so that it can
 * sit in a table cell, a heading or a list item. */
static void md_text(FILE *out, const char *s)
{
    for (; s && *s; s++) {
        switch (*s) {
        case '<': fputs("&lt;", out); break;
        case '>': fputs("&gt;", out); break;
        case '&': fputs("&amp;", out); break;
        case '\n': case '\r': case '\t': fputc(' ', out); break;
        case '|': case '`': case '*': case '_': case '[': case ']': case '\\': case '#': case '!': case '~':
            fputc('\\', out);
            fputc(*s, out);
            break;
        default:
            fputc((unsigned char)*s < 0x20 ? ' ' : *s, out);
        }
    }
}

static void verdict(FILE *out, bool pass)
{
    fputs(pass ? "\xE2\x9C\x93 **PASS**" : "\xE2\x9C\x97 **FAIL**", out); /* U+2713 check mark, U+2717 ballot x */
}

static void aside(FILE *out, const char *text)
{
    fputs(": ", out);
    md_text(out, text);
}

static void heading(FILE *out, int level, const char *id)
{
    (void)id;
    if (level > 1)
        fputc('\n', out);
    for (int i = 0; i < level; i++)
        fputc('#', out);
    fputc(' ', out);
}

static void heading_end(FILE *out, int level)
{
    (void)level;
    fputc('\n', out);
}

static void table(FILE *out, const doc_column *cols, size_t n)
{
    fputs("\n|", out);
    for (size_t i = 0; i < n; i++)
        fprintf(out, " %s |", cols[i].title);
    fputs("\n|", out);
    for (size_t i = 0; i < n; i++)
        fputs(cols[i].kind == DOC_CELL_NUM ? "---:|" : "---|", out);
    fputc('\n', out);
}

/* Figures are files beside the report, so they need its name. */
static bool has_figure_files(const ta_report_doc *doc)
{
    return doc->figure_base != NULL;
}

static void figure(FILE *out, const ta_report_doc *doc, const ta_section_figures *fig, const ta_finding *f,
                   size_t number, ta_fig_kind kind, const char *caption)
{
    (void)fig;
    char name[256];
    if (ta_figure_file_name(name, sizeof name, doc->figure_base, number, f->section->id, kind) != 0)
        return;
    fprintf(out, "\n![%s](%s)\n\n*%s*\n", ta_fig_kind_name(kind), name, caption);
}

static ta_status track_figure(FILE *out, const ta_report_doc *doc, size_t track, ta_track_fig_kind kind,
                              const char *caption)
{
    char name[256];
    if (ta_track_figure_file_name(name, sizeof name, doc->figure_base, track + 1, kind) != 0)
        return TA_OK; /* no file name for it: no figure file either (doc_figures.c) */
    fprintf(out, "\n![%s](%s)\n\n*%s*\n", ta_track_fig_kind_name(kind), name, caption);
    return TA_OK;
}

static const doc_markup MD = {
    .text = md_text,
    /* sym: the plain spellings */
    .code = {"`", "`"},
    /* literal: as plain (escaped) text */
    .strong = {"**", "**"},
    .hash = {"`", "`"},
    .verdict = verdict,
    .aside = aside,
    /* the summary keeps the terminal table's short words */
    .no_fillet_cell = "-",
    .no_critical_cell = "none<=%.0f",
    .heading = heading,
    .heading_end = heading_end,
    .para = {"\n", "\n"},
    .note = {"\n", "\n"},
    .list.open = "\n",
    .item = {"- ", "\n"},
    .kv_block = {[DOC_KV_TABLE].open = "\n| item | value |\n|---|---|\n", [DOC_KV_LIST].open = "\n"},
    .kv_key = {[DOC_KV_TABLE] = {"| ", " | "}, [DOC_KV_LIST] = {"- ", ": "}},
    .kv_end = {[DOC_KV_TABLE] = " |\n", [DOC_KV_LIST] = "\n"},
    .table = table,
    .row = {"|", "\n"},
    .cell = {[DOC_CELL_TEXT] = " ", [DOC_CELL_NUM] = " "},
    .cell_end = " |",
    .cell_empty = " |",
    .can_show_figures = has_figure_files,
    .figure = figure,
    .track_figure = track_figure,
};

ta_status ta_write_audit_md_doc(FILE *out, const ta_report_doc *doc)
{
    return ta_doc_walk(out, &MD, doc);
}
