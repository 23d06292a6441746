/*
 * ta_status.h - status codes shared by every layer, the one way library
 * code reports an error, and diagnostics located in an input file.  Library
 * code never prints and never exits: it returns one of these and, where the
 * caller gave a buffer, a message saying what failed and where (ta_fail).
 * Errors tied to a place in an input file go into a ta_diag_list instead
 * (below).  The command line maps a status to its exit code in one table
 * (src/cli/cli_error.c).
 */
#ifndef TA_STATUS_H
#define TA_STATUS_H

#include <stddef.h>
#include <stdio.h>

typedef enum {
    TA_OK = 0,
    TA_ERR_INPUT = 2,   /* bad file, bad argument, physically impossible value */
    TA_ERR_NUMERIC = 3, /* the solver or optimiser failed; the message says why */
    TA_ERR_NOMEM = 4,   /* allocation failed */
    TA_ERR_IO = 5       /* a file could not be read or written */
} ta_status;

/* Format the message of a failure into msg (msg_len bytes, always terminated;
 * msg may be NULL or msg_len 0 when the caller wants only the status) and
 * return st, so that a failure is one statement:
 *
 *     return ta_fail(msg, msg_len, TA_ERR_NUMERIC, "NLopt %s failed: %s", what, why);
 *
 * Context is added by the caller that knows it, by formatting the callee's
 * message into its own ("figures: %s", inner). */
ta_status ta_fail(char *msg, size_t msg_len, ta_status st, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

/* ---- diagnostics --------------------------------------------------------
 * Errors with a location, formatted like a compiler's:
 *
 *   tracks/x.yaml:12:7: error: /turns/0/sections/2/fillet_radius: must be >= 0 and
 *   smaller than turn_radius (got 40)
 *
 * Loaders collect every error of a file into a ta_diag_list (not just the first)
 * and return TA_ERR_INPUT; the command line prints them (src/cli/cli_error.c,
 * the one place an error reaches the user).  Library code never prints: it
 * renders a diagnostic only onto a stream its caller gives.
 */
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
/* Text quoted from the input, escaped for a terminal (src/base/text.c). */
void ta_diag_print_text(FILE *out, const char *s);

/* "Did you mean": the name in names[0..n) closest to word (at most 2 edits,
 * counting a swap of neighbours as one, and fewer edits than the name is
 * long), or NULL.  The first of equally close names wins. */
const char *ta_suggest(const char *word, const char *const *names, size_t n);

#endif
