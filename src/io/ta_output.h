/*
 * ta_output.h - the files a run writes, as one set: all or nothing.  The
 * write half of ta_input.h.
 *
 *   1. before the work: ta_output_guard() names every input (device and
 *      inode: an output never replaces an input, however it is spelt);
 *      ta_output_check_target() checks a single target path,
 *      ta_output_check_dir() a reports directory (it is one, writable) and
 *      ta_output_lock_dir() locks it with flock on DIR/.trackaudit.lock, so
 *      that two runs never interleave: the second waits, and the on_wait
 *      hook is told before it does;
 *   2. ta_output_open() / ta_output_close() per file: a temporary file
 *      NAME.tmp.XXXXXX beside each regular target (created 0666 & ~umask, or
 *      with the mode of the file it replaces); at its close it is flushed,
 *      fsync'd and closed, every error checked.  A character device, a FIFO
 *      or a path under /dev or /proc (/dev/stdout) is written directly, as
 *      `sort -o` does (flushed and closed, not synced); a symlink is
 *      followed and its target replaced;
 *   3. ta_output_commit(): only when every file was written (each temporary
 *      fsync'd at its close), rename them all into place with the held
 *      signals blocked (ta_output_hold_signals), remove the files of owned
 *      names that the set did not write (ta_output_own), and fsync the
 *      directory of every renamed file, each directory once (a failure there
 *      is an error: the files are in place but may not survive a power cut;
 *      EINVAL, a file system that cannot sync a directory, is not).  A
 *      failure before the renames leaves every target as it was.
 *
 * What the rename phase can still leave behind after a crash or a power cut
 * (SIGKILL, a kernel panic): renames are atomic one by one, not as a set, so a
 * mix of new and old files, the temporaries not yet renamed, and stale
 * figures not yet removed.  Each file is either complete old or complete new
 * (fsync before rename).  The window is the time of the renames, tens of
 * microseconds for a reports directory (HACKING.md, "Output files").
 *
 * Errors: every function returns a ta_status; the first failure is sticky
 * (the set refuses further files and commits nothing) and its message is
 * ta_output_error().  Nothing here prints; a failure that does not stop the
 * set (a stale file that cannot be removed) goes to the on_warning hook.
 *
 * Internal to the library (src/): not installed, not part of the API of
 * include/trackaudit.h.
 */
#ifndef TA_OUTPUT_H
#define TA_OUTPUT_H

#include <signal.h>
#include <stdbool.h>
#include <stdio.h>
#include <sys/types.h>

#include "ta_status.h"

typedef struct ta_output_set ta_output_set;

/* What the caller is told while a set works; any member may be NULL. */
typedef struct {
    /* Another run holds the lock of dir (lock_path): the set waits for it now. */
    void (*on_wait)(void *ctx, const char *dir, const char *lock_path);
    /* A failure that does not stop the set (the message says what failed). */
    void (*on_warning)(void *ctx, const char *message);
    void *ctx;
} ta_output_hooks;

/* A new, empty set (hooks copied; NULL: none).  new files get 0666 & ~umask,
 * the umask of this call.  TA_OK, or TA_ERR_NOMEM with *out NULL and the
 * message in msg. */
ta_status ta_output_create(const ta_output_hooks *hooks, ta_output_set **out, char *msg, size_t msg_len);

/* An input of the run, by identity: no output may replace it or remove it. */
ta_status ta_output_guard(ta_output_set *s, const char *name, dev_t dev, ino_t ino);

/* A target path given by the user (-o), checked before the work: not an
 * input, not a directory, in a writable directory (or a writable device or
 * FIFO).  needs_regular: refuse a device or FIFO (a report whose figures are
 * written beside it).  The message starts with path. */
ta_status ta_output_check_target(ta_output_set *s, const char *path, bool needs_regular);

/* A reports directory, before the work: it exists, is a directory and takes
 * new files (the message starts with dir). */
ta_status ta_output_check_dir(ta_output_set *s, const char *dir);
/* Take the directory's lock, held until ta_output_free (waits for another
 * run holding it, after calling on_wait). */
ta_status ta_output_lock_dir(ta_output_set *s, const char *dir);

/* Start writing path (copied): *fp is the stream, NULL after an error. */
ta_status ta_output_open(ta_output_set *s, const char *path, FILE **fp);
/* Finish the file opened last (see 2. above). */
ta_status ta_output_close(ta_output_set *s);

/* Files in dir named PREFIX*SUFFIX belong to this set: at commit, those that
 * the set did not write are removed (figures of sections that no longer
 * exist).  match (may be NULL) must also accept the name's middle part. */
ta_status ta_output_own(ta_output_set *s, const char *dir, const char *prefix, const char *suffix,
                        int (*match)(const char *middle, size_t len));

/* A writer's failure (st != TA_OK: the file it wrote is not whole, e.g. out of
 * memory) stops the set as its own errors do: nothing is committed, why is
 * the message.  Returns the set's status. */
ta_status ta_output_abandon(ta_output_set *s, ta_status st, const char *why);

/* Rename every file into place (see 3. above). */
ta_status ta_output_commit(ta_output_set *s);

/* The set's first failure (TA_OK: none) and its message ("" when none). */
ta_status ta_output_status(const ta_output_set *s);
const char *ta_output_error(const ta_output_set *s);

/* Discard what was not committed (temporaries removed), unlock, free. */
void ta_output_free(ta_output_set *s);

/* ---- temporaries and signals ----------------------------------------------
 * Every temporary that exists is on one process-wide list.  A signal handler
 * of the program may call ta_output_remove_temps() (async-signal-safe: it
 * only unlinks) to leave none behind.  The signals in set (copied) are held
 * while the list changes and during the renames of a commit, so that such a
 * handler never sees the list half-changed and a signal never splits a set
 * by choice: it is delivered once the set is complete.  By default no signal
 * is held. */
void ta_output_hold_signals(const sigset_t *set);
void ta_output_remove_temps(void);

/* ---- the standard streams ------------------------------------------------- */

/* Flush and close stream, as GNU coreutils' close_stdout does: TA_OK, or
 * TA_ERR_IO with the reason in msg (strerror: "No space left on device"). */
ta_status ta_output_close_stream(FILE *stream, char *msg, size_t msg_len);

/* At start-up: a closed descriptor 0, 1 or 2 is reopened on /dev/null (0 and
 * 1 read-only, so that writes to a closed stdout fail rather than land in
 * the first file the run opens). */
void ta_output_guard_std_fds(void);

#endif
