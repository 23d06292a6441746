/*
 * cli_error.h - every error the user sees goes out through here: one line on
 * stderr, shaped like a compiler's,
 *
 *   tracks/x.yaml:12:7: error: /turns/0/name: must be a string (got 7)
 *   trackaudit sweep: error: --to: must be >= --from 4 deg (got 2)
 *
 * (a located diagnostic from a loader, or a message of the command line's own
 * with "trackaudit COMMAND" where the file would be), and the one table from
 * ta_status to the process's exit code.
 */
#ifndef CLI_ERROR_H
#define CLI_ERROR_H

#include "ta_status.h"

/* Exit codes (also in README.md and commands.h):
 *   0 success (audit: every section passes)   1 audit: some section fails
 *   2 the input cannot be used: a bad argument or file, or a file that cannot
 *     be read or written (TA_ERR_INPUT, TA_ERR_IO)
 *   3 valid input, but the run could not be completed: the solver or the
 *     optimiser failed, or memory ran out (TA_ERR_NUMERIC, TA_ERR_NOMEM) */
enum { CLI_EXIT_OK = 0, CLI_EXIT_FAILS = 1, CLI_EXIT_INPUT = 2, CLI_EXIT_RUN = 3 };

/* The exit code for a status (the one table). */
int cli_exit_code(ta_status st);

/* "trackaudit COMMAND: error: message" ("trackaudit: error: ..." when command is NULL). */
void cli_error(const char *command, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* cli_error, then return cli_exit_code(st): `return cli_fail("sweep", st, "%s", msg);` */
int cli_fail(const char *command, ta_status st, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* "trackaudit COMMAND: note: message": information, not an error (a wait). */
void cli_note(const char *command, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Every diagnostic of a list, in order. */
void cli_diags(const ta_diag_list *l);

#endif
