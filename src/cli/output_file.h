/*
 * output_file.h - reports are written atomically: to a temporary file in the
 * target's directory, then renamed into place once complete.  A failed run
 * never leaves a half-written report, and a set of reports is committed
 * together (all renamed only after all were written).
 */
#ifndef TA_CLI_OUTPUT_FILE_H
#define TA_CLI_OUTPUT_FILE_H

#include <stdio.h>

typedef struct {
    char *path;     /* final name */
    char *tmp_path; /* temporary name, NULL once renamed or discarded */
    FILE *fp;       /* write here */
} output_file;

/* Open a temporary file beside path.  Returns 0, or prints an error and returns
 * the exit code (2, or 3 when out of memory). */
int output_open(output_file *o, const char *path);
/* Flush and close; returns 0, or prints an error, discards and returns 2. */
int output_finish(output_file *o);
/* Rename into place; returns 0, or prints an error and returns 2. */
int output_commit(output_file *o);
/* Remove the temporary file, if any, and free. */
void output_discard(output_file *o);

#endif
