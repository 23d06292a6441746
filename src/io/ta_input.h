/*
 * ta_input.h - an input file read once into memory.  The loaders parse that
 * buffer and the audit trail hashes the same buffer, so what is hashed is what
 * was parsed, and pipes, FIFOs and process substitution work (a second read of
 * a pipe finds it empty).  "-" is standard input.
 *
 * The file's type and size are checked before it is read: a directory is
 * refused, a device or a socket is refused before it is opened, a regular file
 * larger than TA_MAX_FILE_BYTES is refused without reading it, a pipe is read
 * up to one byte past the limit.
 *
 * Internal to the library (src/): not installed, not part of the API of
 * include/trackaudit.h.
 */
#ifndef TA_INPUT_H
#define TA_INPUT_H

#include <stdbool.h>
#include <stddef.h>
#include <sys/types.h>

#include "ta_sha256.h"
#include "ta_status.h"

#define TA_STDIN_NAME "<stdin>" /* how "-" is named in messages and the audit trail */

typedef struct {
    const char *name;   /* the path as given, or TA_STDIN_NAME for "-" (not owned) */
    char *data;         /* the bytes read, NUL-terminated (len excludes it) */
    size_t len;
    dev_t dev;          /* identity of what was read (fstat), so that an output */
    ino_t ino;          /*   can refuse to replace an input however it is spelt */
    bool regular;       /* a regular file (dev/ino name it on disk) */
    char sha256[TA_SHA256_HEX_LEN + 1]; /* of data[0..len) */
} ta_input;

/* Read path ("-": standard input) once.  TA_OK, or TA_ERR_IO / TA_ERR_INPUT /
 * TA_ERR_NOMEM with one diagnostic "NAME: error: ..." added to diags. */
ta_status ta_input_read(const char *path, ta_input *out, ta_diag_list *diags);

/* Read an open descriptor (the same checks); the message goes to msg. */
ta_status ta_input_read_fd(int fd, char **data, size_t *len, char *msg, size_t msg_len);

/* Read a file that another input names (a track's profile_file): it must be
 * a regular file, checked before it is opened and again on the open
 * descriptor (opened non-blocking), so that a FIFO, a device, a directory or
 * "-" is refused and nothing ever waits; with inside_dir non-NULL, the file
 * must also lie inside that folder once every symbolic link is resolved.
 * TA_OK, or TA_ERR_IO / TA_ERR_INPUT / TA_ERR_NOMEM with the reason in msg
 * (no file name in it: the caller locates it). */
ta_status ta_input_read_regular(const char *path, const char *inside_dir, ta_input *out, char *msg,
                                size_t msg_len);

/* Read a file found on the data search path (a bundled track, the default or a
 * named rule set): as ta_input_read_regular, with no folder, so that a FIFO, a
 * device or anything but a regular file there is refused without opening it
 * (never a hang); the diagnostic goes to diags. */
ta_status ta_input_read_file(const char *path, ta_input *out, ta_diag_list *diags);

void ta_input_free(ta_input *in);

#endif
