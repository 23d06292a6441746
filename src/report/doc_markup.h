/*
 * doc_markup.h - the audit document is written once, by the walker
 * (doc_walk.c), through this small markup interface; audit_html.c and
 * audit_md.c are its two instances.  Internal to src/report/.
 *
 * The walker decides what the document says and in which order; an instance
 * decides only how a heading, a paragraph, a list, a key/value block, a
 * table, a figure, a symbol and an escaped piece of input text look.  Strings
 * are written as they are, and a string left NULL writes nothing; a pair
 * {open, close} wraps what the walker writes between them.
 */
#ifndef TA_DOC_MARKUP_H
#define TA_DOC_MARKUP_H

#include <stdbool.h>
#include <stdio.h>

#include "ta_report.h"

/* Characters and separators a format may spell its own way (doc_markup.sym);
 * where it leaves one NULL the walker writes the plain spelling given here. */
typedef enum {
    DOC_TIMES,       /* "x" */
    DOC_PLUSMINUS,   /* "+-" */
    DOC_DASH,        /* "-" in a range */
    DOC_MU,          /* "mu", the friction coefficient */
    DOC_BETA,        /* "beta", the slope */
    DOC_S0,          /* "s0", the audit speed */
    DOC_LQUOTE,      /* '"' */
    DOC_RQUOTE,      /* '"' */
    DOC_BREAK,       /* ", " between a file name and its digest */
    DOC_VERDICT_SEP, /* ": " between a section's heading and its verdict */
    DOC_SYM_COUNT
} doc_sym;

typedef enum { DOC_CELL_TEXT, DOC_CELL_NUM } doc_cell;

typedef struct {
    const char *title; /* written as it is (no escaping) */
    doc_cell kind;     /* numbers are right-aligned */
} doc_column;

typedef enum {
    DOC_KV_TABLE, /* a two-column table: rules, audit trail */
    DOC_KV_LIST   /* a list of "key: value" lines, or a table where the format has no such list */
} doc_kv;

typedef struct {
    const char *open, *close;
} doc_span;

typedef struct doc_markup {
    /* --- inline */
    void (*text)(FILE *out, const char *s); /* escape: any text that comes from an input file */
    const char *sym[DOC_SYM_COUNT];
    doc_span code;    /* a name the program defines: flag, file key */
    doc_span literal; /* a name quoted from the input: file name, section id (text() inside) */
    doc_span strong;
    doc_span hash;    /* a SHA-256 digest */
    void (*verdict)(FILE *out, bool pass);
    void (*aside)(FILE *out, const char *text); /* a remark after a value (the rules' description) */
    doc_span link;    /* link.open is a printf format taking the section number */
    /* The summary's critical-angle cell without a number: no fillet, and none
     * found (a printf format taking the search's upper bound in degrees). */
    const char *no_fillet_cell, *no_critical_cell;

    /* --- blocks */
    void (*begin)(FILE *out, const ta_report_doc *doc); /* everything before the first heading; may be NULL */
    const char *end;
    void (*heading)(FILE *out, int level, const char *id); /* opens a heading; id may be NULL */
    void (*heading_end)(FILE *out, int level);
    doc_span para, note; /* a paragraph; a paragraph of lesser weight */
    doc_span list, item;
    doc_span kv_block[2], kv_key[2]; /* by doc_kv: the block; the key (written between).  No
                                        kv_key[DOC_KV_LIST]: lists are written as tables */
    const char *kv_end[2];            /* ends a key's value */
    void (*table)(FILE *out, const doc_column *cols, size_t n); /* opens a table, with its header */
    const char *table_end;
    doc_span row;
    const char *cell[2]; /* opens a cell, by doc_cell */
    const char *cell_end, *cell_empty;
    const char *section_open; /* one section's block: printf format taking its number */
    const char *section_close;

    /* --- figures */
    bool (*can_show_figures)(const ta_report_doc *doc); /* false: a note says where they are; NULL: always */
    doc_span figures;
    void (*figure)(FILE *out, const ta_report_doc *doc, const ta_section_figures *fig, const ta_finding *f,
                   size_t number, ta_fig_kind kind, const char *caption);
    /* a track's figure (speed or load against station); track indexes
     * doc->run->tracks; TA_ERR_NOMEM when it cannot be drawn */
    ta_status (*track_figure)(FILE *out, const ta_report_doc *doc, size_t track, ta_track_fig_kind kind,
                         const char *caption);
} doc_markup;

/* The whole audit document of doc through m. */
ta_status ta_doc_walk(FILE *out, const doc_markup *m, const ta_report_doc *doc);

/* One part of it alone (the terminal text's, audit_text.c): the rules, a
 * track's speed and load along the centreline, its ride over the surface, or
 * the notes of finding k's results (the worst case over the tolerances, the
 * rides, the reach margin, the landings).  track indexes doc->run->tracks;
 * only the notes take k, and the rules neither. */
typedef enum { TA_DOC_PART_RULES, TA_DOC_PART_SPEED, TA_DOC_PART_RIDE, TA_DOC_PART_NOTES } ta_doc_part;
ta_status ta_doc_walk_part(FILE *out, const doc_markup *m, const ta_report_doc *doc, ta_doc_part part, size_t track,
                           size_t k);

#endif
