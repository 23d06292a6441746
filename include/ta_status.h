/*
 * ta_status.h - status codes shared by every layer, and the one way library
 * code reports an error.  Library code never prints and never exits: it
 * returns one of these and, where the caller gave a buffer, a message saying
 * what failed and where (ta_fail).  Errors tied to a place in an input file
 * go into a ta_diag_list instead (ta_diag.h).  The command line maps a status
 * to its exit code in one table (src/cli/cli_error.c).
 */
#ifndef TA_STATUS_H
#define TA_STATUS_H

#include <stddef.h>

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

#endif
