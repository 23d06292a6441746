/*
 * audit_html.c - the audit as one self-contained HTML file: inline
 * CSS and SVG, no scripts, no fonts or images fetched, printable.
 *
 * This file says only how the document looks in HTML (a doc_markup
 * instance); what it says, and in which order, is doc_walk.c's.  Verdicts are
 * a word and a symbol, never colour alone.  Every text from an input file goes
 * through ta_svg_xml_text.
 */
#include "doc_common.h"
#include "doc_markup.h"
#include "ride_report.h"
#include "speed_report.h"
#include "svg_plot.h"

static const char CSS[] =
    "body{font-family:\"DejaVu Sans\",\"Liberation Sans\",Arial,Helvetica,sans-serif;color:#111;background:#fff;"
    "max-width:1320px;margin:0 auto;padding:16px 24px;line-height:1.4;font-size:15px}\n"
    "h1{font-size:26px;margin:8px 0}h2{font-size:21px;margin-top:28px;border-bottom:2px solid #111}"
    "h3{font-size:18px;margin:22px 0 8px}h4{font-size:15px;margin:14px 0 6px}\n"
    "table{border-collapse:collapse;margin:6px 0 12px}th,td{border:1px solid #999;padding:3px 7px;"
    "text-align:left;vertical-align:top}th{background:#eee}td.n{text-align:right;white-space:nowrap}"
    "td code{overflow-wrap:anywhere}\n"
    "code,.hash{font-family:\"DejaVu Sans Mono\",\"Liberation Mono\",monospace;font-size:13px}.hash{word-break:break-all}\n"
    ".v{font-weight:bold;white-space:nowrap;padding:1px 6px;border:2px solid;border-radius:4px}\n"
    ".v svg{vertical-align:-2px;margin-right:3px}\n"
    ".v.pass{color:#005a32;background:#e5f5ec;border-color:#005a32}"
    ".v.fail{color:#8b1a00;background:#fdeae4;border-color:#8b1a00}\n"
    ".figs{display:grid;grid-template-columns:repeat(auto-fill,minmax(600px,1fr));gap:12px}\n"
    "figure{margin:0;break-inside:avoid;page-break-inside:avoid}figure svg{max-width:100%;height:auto}"
    "figcaption{font-size:13px;color:#333;margin-top:2px}\n"
    "section.finding{border-top:1px solid #999;margin-top:18px}\n"
    ".note{color:#333;font-size:0.93em}\n"
    "@page{size:A4;margin:14mm}\n"
    "@media print{body{max-width:none;padding:0;font-size:10pt}table{font-size:8pt}th,td{padding:2px 4px}"
    "td code{font-size:7.5pt}.figs{display:block}"
    "figure{margin-bottom:8px}section.finding{break-before:page;page-break-before:always}"
    "a{color:inherit;text-decoration:none}th{background:#eee!important;-webkit-print-color-adjust:exact;"
    "print-color-adjust:exact}.v{-webkit-print-color-adjust:exact;print-color-adjust:exact}}\n";

static void verdict(FILE *out, bool pass)
{
    if (pass)
        fputs("<span class=\"v pass\"><svg width=\"14\" height=\"14\" viewBox=\"0 0 16 16\" aria-hidden=\"true\">"
              "<path d=\"M2.5 8.5l3.5 3.5 7.5-8\" fill=\"none\" stroke=\"currentColor\" stroke-width=\"2.6\"/>"
              "</svg>PASS</span>", out);
    else
        fputs("<span class=\"v fail\"><svg width=\"14\" height=\"14\" viewBox=\"0 0 16 16\" aria-hidden=\"true\">"
              "<path d=\"M3.5 3.5l9 9M12.5 3.5l-9 9\" fill=\"none\" stroke=\"currentColor\" stroke-width=\"2.6\"/>"
              "</svg>FAIL</span>", out);
}

static void aside(FILE *out, const char *text)
{
    fputs("<br><span class=\"note\">", out);
    ta_svg_xml_text(out, text);
    fputs("</span>", out);
}

static void begin(FILE *out, const ta_report_doc *doc)
{
    const ta_audit_run *run = doc->run;
    fputs("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
          "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>trackaudit report: ", out);
    for (size_t i = 0; i < run->n_tracks; i++) {
        if (i)
            fputs("; ", out);
        ta_svg_xml_text(out, run->tracks[i].track->name);
    }
    fprintf(out, "</title>\n<style>\n%s</style>\n</head>\n<body>\n", CSS);
}

static void heading(FILE *out, int level, const char *id)
{
    if (id)
        fprintf(out, "<h%d id=\"%s\">", level, id);
    else
        fprintf(out, "<h%d>", level);
}

static void heading_end(FILE *out, int level)
{
    fprintf(out, "</h%d>\n", level);
}

static void table(FILE *out, const doc_column *cols, size_t n)
{
    fputs("<table>\n<tr>", out);
    for (size_t i = 0; i < n; i++)
        fprintf(out, "<th>%s</th>", cols[i].title);
    fputs("</tr>\n", out);
}

/* Inline SVG: the report is one self-contained file. */
static void figure(FILE *out, const ta_report_doc *doc, const ta_section_figures *fig, const ta_finding *f,
                   size_t number, ta_fig_kind kind, const char *caption)
{
    (void)doc;
    fputs("<figure>\n", out);
    ta_doc_figure(out, fig, f, number, kind, false);
    fprintf(out, "<figcaption>%s</figcaption>\n</figure>\n", caption);
}

static ta_status track_figure(FILE *out, const ta_report_doc *doc, size_t track, ta_track_fig_kind kind,
                              const char *caption)
{
    char id[32];
    snprintf(id, sizeof id, "c%zu-%s", track + 1, ta_track_fig_kind_name(kind));
    fputs("<figure>\n", out);
    ta_status st = ta_track_figure_svg(out, &doc->run->tracks[track], doc->run->rules, kind, id, 0);
    fprintf(out, "<figcaption>%s</figcaption>\n</figure>\n", caption);
    return st;
}

static const doc_markup HTML = {
    .text = ta_svg_xml_text,
    .sym = {
        [DOC_TIMES] = "&#215;",
        [DOC_PLUSMINUS] = "&#177;",
        [DOC_DASH] = "&#8211;",
        [DOC_MU] = "&#956;",
        [DOC_BETA] = "&#946;",
        [DOC_S0] = "s<sub>0</sub>",
        [DOC_LQUOTE] = "&#8220;",
        [DOC_RQUOTE] = "&#8221;",
        [DOC_BREAK] = "<br>",
        [DOC_VERDICT_SEP] = " ",
    },
    .code = {"<code>", "</code>"},
    .literal = {"<code>", "</code>"},
    .strong = {"<strong>", "</strong>"},
    .hash = {"<span class=\"hash\">", "</span>"},
    .verdict = verdict,
    .aside = aside,
    .link = {"<a href=\"#s%zu\">", "</a>"},
    .no_fillet_cell = "no fillet",
    .no_critical_cell = "none up to %.0f",
    .begin = begin,
    .end = "</body>\n</html>\n",
    .heading = heading,
    .heading_end = heading_end,
    .para = {"<p>", "</p>\n"},
    .note = {"<p class=\"note\">", "</p>\n"},
    .list = {"<ul>\n", "</ul>\n"},
    .item = {"<li>", "</li>\n"},
    /* no list of "key: value" lines: key/value blocks are all tables */
    .kv_block[DOC_KV_TABLE] = {"<table>\n", "</table>\n"},
    .kv_key[DOC_KV_TABLE] = {"<tr><th>", "</th><td>"},
    .kv_end[DOC_KV_TABLE] = "</td></tr>\n",
    .table = table,
    .table_end = "</table>\n",
    .row = {"<tr>", "</tr>\n"},
    .cell = {[DOC_CELL_TEXT] = "<td>", [DOC_CELL_NUM] = "<td class=\"n\">"},
    .cell_end = "</td>",
    .cell_empty = "<td></td>",
    .section_open = "<section class=\"finding\" id=\"s%zu\">\n",
    .section_close = "</section>\n",
    .figures = {"<div class=\"figs\">\n", "</div>\n"},
    .figure = figure,
    .track_figure = track_figure,
};

ta_status ta_write_audit_html(FILE *out, const ta_report_doc *doc)
{
    return ta_doc_walk(out, &HTML, doc);
}
