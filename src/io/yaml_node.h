/*
 * yaml_node.h - internal to src/io, the bottom of its YAML layers: a parsed
 * document as a small tree with 1-based source positions, the context where
 * a file's errors go, and how a value is shown in a message (yaml_node.c).
 * yaml_tree.c builds the tree (yaml_tree.h); yaml_fields.c reads typed,
 * validated fields from it (yaml_fields.h).  Each layer includes only the
 * ones below it.
 */
#ifndef TA_IO_YAML_NODE_H
#define TA_IO_YAML_NODE_H

#include <stdbool.h>
#include <stddef.h>

#include "ta_status.h"

/* ---- the tree ---------------------------------------------------------------- */

typedef enum { YF_SCALAR, YF_SEQ, YF_MAP } yf_kind;

typedef struct yf_node yf_node;
struct yf_node {
    yf_kind kind;
    int line, col;          /* 1-based start mark of the node */
    bool plain;             /* scalar written without quotes (or block style) */
    bool reported;          /* an error was already given for it (alias): stay quiet */
    char *text;             /* scalar content, NUL-terminated ("" for others) */
    size_t len;             /* its length in bytes (may contain NULs) */
    yf_node **kids;      /* sequence: the items; mapping: key, value, key, value... */
    size_t n_kids, cap;
};

/* ---- the context: where errors go ---------------------------------------------- */

#define YF_MAX_ERRORS 200u   /* per file; the rest are counted, not recorded */
#define YF_PATH_MAX 128      /* enough for the longest path the loaders build */

typedef struct {
    const char *file;
    ta_diag_list *diags;
    size_t first;           /* index of this file's first diagnostic in diags */
    size_t n_errors;        /* errors reported, including suppressed ones */
    bool nomem;             /* an allocation failed (the status becomes TA_ERR_NOMEM) */
    bool profiles_anywhere; /* a track's profile_file may lie outside its folder (ta_track_load_options) */
} yf_ctx;

void ta_yf_ctx_init(yf_ctx *c, const char *file, ta_diag_list *diags);
/* Report an error at a node's start (at == NULL: no position). */
void ta_yf_error(yf_ctx *c, const yf_node *at, const char *path, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;
/* Sort this file's diagnostics into file order and note suppressed ones. */
void ta_yf_ctx_finish(yf_ctx *c);

/* ---- messages: how a value is shown ------------------------------------------------ */

#define YF_SHOW_MAX 40                      /* bytes of a value quoted back in a message */
#define YF_SHOW_BUF (2 * YF_SHOW_MAX + 8)   /* the buffer ta_yf_show_text needs for them */

/* Short, printable rendering of a scalar for messages (quoted if it was). */
void ta_yf_show(char *out, size_t size, const yf_node *n);
/* Printable copy of at most YF_SHOW_MAX bytes of s (len bytes), cut on a UTF-8
 * boundary; size must allow twice that plus 8 (YF_SHOW_BUF). */
void ta_yf_show_text(char *out, size_t size, const char *s, size_t len);
/* "a mapping", "a sequence", "a scalar" */
const char *ta_yf_kind_name(const yf_node *n);

#endif
