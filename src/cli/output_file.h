/*
 * output_file.h - the files a run writes, as one set: all or nothing.
 *
 *   1. before the work: output_set_guard() names every input (device and
 *      inode: an output never replaces an input, however it is spelt);
 *      output_set_check_target() checks an -o path, output_set_lock_dir() a
 *      reports directory (writable, and locked with flock on DIR/.trackaudit.lock
 *      so that two runs never interleave: the second waits, saying so);
 *   2. output_set_open() / output_set_close() per file: a temporary file
 *      NAME.tmp.XXXXXX beside each regular target (created 0666 & ~umask, or
 *      with the mode of the file it replaces), flushed, fsync'd and closed
 *      with every error checked.  A character device, a FIFO or a path under
 *      /dev or /proc (/dev/stdout) is written directly, as `sort -o` does; a
 *      symlink is followed and its target replaced;
 *   3. output_set_commit(): only when every file was written (and each
 *      temporary fsync'd, at its close), rename them all into place with
 *      SIGINT, SIGTERM, SIGHUP and SIGPIPE held, remove the figures of
 *      sections that no longer exist (output_set_own()), and fsync the
 *      directory of every renamed file, each directory once (a failure there
 *      is reported, exit 2: the files are in place but may not survive a
 *      power cut; EINVAL, a file system that cannot sync a directory, is not
 *      a failure).  A failure before the renames leaves every target as it
 *      was; a signal at any time leaves no temporary file behind.
 *
 * What the rename phase can still leave behind after a crash or a power cut
 * (SIGKILL, a kernel panic): renames are atomic one by one, not as a set, so a
 * mix of new and old files, the temporaries not yet renamed, and stale
 * figures not yet removed.  Each file is either complete old or complete new
 * (fsync before rename).  The window is the time of the renames, tens of
 * microseconds for a reports directory (README.md, "Output files").
 *
 * Every function prints its own error (cli_error) and returns an exit code;
 * after the first error the set refuses further files and commits nothing.
 */
#ifndef TA_CLI_OUTPUT_FILE_H
#define TA_CLI_OUTPUT_FILE_H

#include <stdio.h>
#include <sys/types.h>

typedef struct output_set output_set;

/* A new, empty set; NULL after printing an error (out of memory). */
output_set *output_set_create(const char *command);

/* An input of the run, by identity: no output may replace it. */
int output_set_guard(output_set *s, const char *name, dev_t dev, ino_t ino);

/* An -o target, checked before the work: not an input, not a directory, in a
 * writable directory (or a writable device/FIFO).  needs_regular: refuse a
 * device or FIFO (a Markdown report puts its figures beside the file). */
int output_set_check_target(output_set *s, const char *path, int needs_regular);

/* A reports directory, before the work: it exists and is writable; take its
 * lock (waits for another run holding it, with a message on stderr). */
int output_set_lock_dir(output_set *s, const char *dir);

/* Start writing path (copied).  Returns the stream, or NULL after an error. */
FILE *output_set_open(output_set *s, const char *path);
/* Finish the file opened last: flush, fsync (a temporary; a file written
 * directly is not synced), close, every error checked. */
int output_set_close(output_set *s);

/* Files in dir named PREFIX*SUFFIX belong to this set: at commit, those that
 * the set did not write are removed (figures of sections that no longer
 * exist).  match (may be NULL) must also accept the name's middle part. */
int output_set_own(output_set *s, const char *dir, const char *prefix, const char *suffix,
                   int (*match)(const char *middle, size_t len));

/* Rename every file into place; 0, or the exit code after an error. */
int output_set_commit(output_set *s);

/* Discard what was not committed (temporaries removed), unlock, free. */
void output_set_free(output_set *s);

/* stdout, checked as GNU coreutils' close_stdout does: 0, or an error message
 * ("write error on standard output: ...") and 2. */
int output_close_stdout(void);

/* At start-up: a closed descriptor 0, 1 or 2 is reopened on /dev/null (1
 * read-only, so that writes to a closed stdout fail rather than land in the
 * first file the run opens). */
void output_guard_std_fds(void);

#endif
