/*
 * ta_document.h - the full audit report: an audit run, the data of its
 * figures and its audit trail, written as one self-contained HTML file or as
 * Markdown with the figures as SVG files beside it.
 *
 * Like every writer (ta_report.h) these format what the audit computed and
 * compute nothing.  The output depends only on the document: the date is the
 * one the caller puts in the trail (SOURCE_DATE_EPOCH when set), so the same
 * inputs give byte-identical reports.  Text from input files is escaped.
 */
#ifndef TA_DOCUMENT_H
#define TA_DOCUMENT_H

#include <stdbool.h>
#include <stdio.h>

#include "ta_figures.h"
#include "ta_report.h"
#include "ta_sha256.h"
#include "ta_sim.h"

/* One input file and the digest of its bytes. */
typedef struct {
    const char *path;                    /* as given */
    char sha256[TA_SHA256_HEX_LEN + 1];  /* lowercase hex, as sha256sum prints it */
} ta_trail_file;

/* What a reviewer needs to reproduce the run. */
typedef struct {
    const char *date_utc;                /* ISO 8601, UTC: "2024-01-01T00:00:00Z" */
    ta_trail_file rules;
    const ta_trail_file *tracks;         /* tracks[i] for run->tracks[i] */
    ta_sim_settings sim;                 /* integrator settings used */
} ta_audit_trail;

typedef struct {
    const ta_audit_run *run;
    const ta_audit_trail *trail;                 /* NULL: no trail section */
    ta_section_figures *const *figures;          /* figures[i][k] for run->tracks[i].findings[k]; NULL: none */
    const char *figure_base;                     /* Markdown: figure files are named after this
                                                    (ta_figure_file_name); NULL: no figure links */
} ta_report_doc;

typedef enum { TA_FIG_ZENITH, TA_FIG_FORCE, TA_FIG_VSPEED, TA_FIG_PATH, TA_FIG_PROFILE, TA_FIG_KIND_COUNT } ta_fig_kind;

/* The figure kind is drawn for this section: every kind for a section with
 * figures, the profile only for a measured cross-section. */
bool ta_fig_applies(const ta_section_figures *fig, ta_fig_kind kind);

const char *ta_fig_kind_name(ta_fig_kind k); /* "zenith", "force", "vspeed", "path", "profile" */

/* Deterministic, filesystem-safe name of one figure file:
 *   BASE-N-ID-KIND.svg
 * N the section's 1-based number in the report (across all its tracks), ID the
 * section id with every byte outside [A-Za-z0-9._] replaced by '_' (a '-' too)
 * and cut to 40 bytes, BASE with every byte outside [A-Za-z0-9._-] replaced by
 * '_' and cut to 100 bytes.  ID and KIND hold no '-', so a name is read from
 * the right unambiguously: figures of different tracks never share a name
 * (track a, section b-1-c and track a-1-b, section c: a-1-b_1_c-... and
 * a-1-b-1-c-...).  Returns 0, or -1 if buf is too small. */
int ta_figure_file_name(char *buf, size_t len, const char *base, size_t number, const char *section_id,
                        ta_fig_kind kind);
/* "BASE-" as ta_figure_file_name spells it: every figure of that base starts so. */
int ta_figure_name_prefix(char *buf, size_t len, const char *base);
/* Whether rest (len bytes, after the prefix and before ".svg") has the shape
 * N-ID-KIND of a figure name, so that it belongs to that base and no other. */
int ta_figure_name_rest(const char *rest, size_t len);

/* The figures of a track with a centreline: speed and load against
 * station.  Their files are BASE-N-centreline-KIND.svg, N the track's 1-based
 * number in the report and KIND "speed" or "load" (kinds no section figure
 * has, so the names never meet a section's). */
/* With a ride (rules entry_angles: computed, doc/physics.md section 10) a track
 * also has: the plan view with the nominal ride's line ("plan"), the height
 * reached on each wall against station with the walls' heights ("walls"), and
 * each section's worst computed entry angle against its critical angle ("entry"). */
typedef enum {
    TA_TRACK_FIG_SPEED, TA_TRACK_FIG_LOAD, TA_TRACK_FIG_PLAN, TA_TRACK_FIG_WALLS, TA_TRACK_FIG_ENTRY,
    TA_TRACK_FIG_KIND_COUNT
} ta_track_fig_kind;
const char *ta_track_fig_kind_name(ta_track_fig_kind k); /* "speed", "load", "plan", "walls", "entry" */
/* The figure is drawn for this track: speed and load with a prediction, the
 * ride's three with a ride. */
bool ta_track_fig_applies(const ta_track_audit *a, ta_track_fig_kind k);
int ta_track_figure_file_name(char *buf, size_t len, const char *base, size_t track_number, ta_track_fig_kind kind);
/* A track's figure as a standalone SVG file (nothing when it does not apply). */
ta_status ta_write_track_figure_svg(FILE *out, const ta_report_doc *doc, size_t track, ta_track_fig_kind kind);

/* Total sections before track i: section k of track i is number offset + k + 1. */
size_t ta_doc_section_offset(const ta_report_doc *doc, size_t track);

/* TA_OK, or TA_ERR_NOMEM when a part could not be written (a figure, the
 * ride's banks): the document is not whole and must not be kept. */
ta_status ta_write_audit_html(FILE *out, const ta_report_doc *doc);
ta_status ta_write_audit_md_doc(FILE *out, const ta_report_doc *doc);

/* An audit report format: the table is src/report/formats.c. */
typedef struct {
    const char *name;      /* the --format value: "html" */
    const char *extension; /* of its file in the reports directory, without the dot: "html", "txt" */
    ta_status (*write)(FILE *out, const ta_report_doc *doc); /* TA_OK, or why it is not whole */
    bool needs_figures;    /* the figures are computed for it (doc->figures) */
    bool figure_files;     /* its figures are SVG files beside the report (named after doc->figure_base) */
} ta_report_format;

extern const ta_report_format ta_report_formats[]; /* the first is the default */
extern const size_t ta_report_format_count;

/* The format called name, or NULL. */
const ta_report_format *ta_report_format_find(const char *name);

/* One figure of section k of track i as a standalone SVG file (nothing is
 * written for a section whose figures are not available). */
void ta_write_figure_svg(FILE *out, const ta_report_doc *doc, size_t track, size_t k, ta_fig_kind kind);

#endif
