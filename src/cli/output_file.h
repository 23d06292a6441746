/*
 * output_file.h - the command line's side of a run's output set (ta_output.h,
 * which does the writing): the signal handler that leaves no temporary file
 * behind, the note while waiting for another run's lock, and the set's
 * failures as messages and exit codes.
 */
#ifndef TA_CLI_OUTPUT_FILE_H
#define TA_CLI_OUTPUT_FILE_H

#include "../io/ta_output.h"

/* A new set for command, whose waits and warnings are printed as notes and
 * errors of command; SIGINT, SIGTERM, SIGHUP and SIGPIPE remove every
 * temporary before they end the run.  NULL after printing an error. */
ta_output_set *cli_output_create(const char *command);

/* 0 when st is TA_OK, else the set's message printed (after prefix, "" for
 * none: "-o ") and the exit code of st. */
int cli_output_rc(const char *command, const ta_output_set *s, ta_status st, const char *prefix);

/* stdout closed, every error checked: 0, or the message ("write error on
 * standard output: ...") and 2. */
int cli_output_close_stdout(void);

#endif
