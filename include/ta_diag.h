/*
 * ta_diag.h - diagnostics with a location, formatted like a compiler's:
 *
 *   tracks/x.yaml:12:7: error: /turns/0/sections/2/fillet_radius: must be >= 0 and
 *   smaller than turn_radius (got 40)
 *
 * Loaders collect every error of a file into a ta_diag_list (not just the first)
 * and return TA_ERR_INPUT; the command line prints them (src/cli/cli_error.c,
 * the one place an error reaches the user).  Library code never prints: it
 * renders a diagnostic only onto a stream its caller gives.
 */
#ifndef TA_DIAG_H
#define TA_DIAG_H

#include <stddef.h>
#include <stdio.h>

typedef struct {
    char *file;    /* path as given by the user; "" if none */
    int line, col; /* 1-based; 0 if unknown (e.g. a missing file) */
    char *path;    /* JSON-pointer-like location in the document ("/turns/0/name"); "" for the whole file */
    char *message; /* what is wrong and what is allowed, with the offending value */
} ta_diag;

typedef struct {
    ta_diag *items;
    size_t count, cap;
} ta_diag_list;

void ta_diag_init(ta_diag_list *l);
void ta_diag_free(ta_diag_list *l);

/* Append one error.  Out of memory is recorded as a final error that says so. */
void ta_diag_add(ta_diag_list *l, const char *file, int line, int col, const char *path,
                 const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 6, 7)))
#endif
    ;

/* The one rendering of an error: "file:line:col: error: path: message" (parts
 * that are unknown are left out).  The command line gives its own messages the
 * same shape with "trackaudit COMMAND" as the file. */
void ta_diag_print(FILE *out, const ta_diag *d);
void ta_diag_print_all(FILE *out, const ta_diag_list *l);
/* Text quoted from the input, escaped for a terminal (ta_text.h). */
void ta_diag_print_text(FILE *out, const char *s);

/* "Did you mean": the name in names[0..n) closest to word (at most 2 edits,
 * counting a swap of neighbours as one, and fewer edits than the name is
 * long), or NULL.  The first of equally close names wins. */
const char *ta_suggest(const char *word, const char *const *names, size_t n);

#endif
