/*
 * ta_diag.h - diagnostics with a location, formatted like a compiler's:
 *
 *   tracks/x.yaml:12:7: error: /turns/0/sections/2/fillet_radius: must be >= 0 and
 *   smaller than turn_radius (got 40)
 *
 * Loaders collect every error of a file into a ta_diag_list (not just the first)
 * and return TA_ERR_INPUT; the command line prints them.  Library code never prints.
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

/* "file:line:col: error: path: message" (parts that are unknown are left out). */
void ta_diag_print(FILE *out, const ta_diag *d);
void ta_diag_print_all(FILE *out, const ta_diag_list *l);

#endif
