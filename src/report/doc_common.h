/*
 * doc_common.h - what the HTML and Markdown reports share (internal to
 * src/report/): the figures as SVG, and wording both use.
 */
#ifndef TA_DOC_COMMON_H
#define TA_DOC_COMMON_H

#include <stdbool.h>
#include <stdio.h>

#include "ta_report.h"

/* Figure `kind` of one section; number is the section's number in the report
 * (used for unique ids and the title). */
void ta_doc_figure(FILE *out, const ta_section_figures *fig, const ta_finding *f, size_t number, ta_fig_kind kind,
                bool standalone);

/* One-line caption of a figure kind, with the paper's figure it mirrors. */
const char *ta_doc_figure_caption(ta_fig_kind kind);

/* The flag's advice followed by the finding's figures for it (required wall,
 * worst case, impact speed), ending with a full stop; `strong` and `end_strong`
 * wrap the key number ("<strong>", "</strong>" or "**", "**"). */
void ta_doc_flag_advice(FILE *out, const ta_finding *f, const ta_section_figures *fig, ta_flag flag,
                     const char *strong, const char *end_strong);

/* A parameter vector as reports write it: "R 38.00 m, r 0.125 m, slope 0.000 rad"
 * (each entry's symbol, value to its decimals, unit; with all_units false,
 * units other than metres are left out).  Returns buf. */
const char *ta_doc_params_text(char *buf, size_t len, const ta_shape *shape, const double *geom, bool all_units);


#endif
