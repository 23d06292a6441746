/*
 * input.c - read an input file once (ta_input.h).
 */
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "ta_input.h"
#include "ta_model.h"

ta_status ta_input_read_fd(int fd, char **data, size_t *len, char *msg, size_t msg_len)
{
    *data = NULL;
    *len = 0;
    struct stat st;
    if (fstat(fd, &st) != 0) {
        return ta_fail(msg, msg_len, TA_ERR_IO, "cannot read: %s", strerror(errno));
    }
    /* type and size first: nothing is read from a directory or from a regular
     * file that is known to be too large (a sparse 1 TB file costs nothing) */
    if (S_ISDIR(st.st_mode)) {
        return ta_fail(msg, msg_len, TA_ERR_IO, "cannot read: %s", strerror(EISDIR));
    }
    if (S_ISREG(st.st_mode) && st.st_size > (off_t)TA_MAX_FILE_BYTES) {
        return ta_fail(msg, msg_len, TA_ERR_INPUT,
                     "file is too large (%lld bytes; the limit is %u bytes)", (long long)st.st_size,
                 TA_MAX_FILE_BYTES);
    }
    /* everything else is read to EOF, at most one byte past the limit */
    size_t cap = 0, n = 0;
    char *p = NULL;
    for (;;) {
        if (n + 1 >= cap) {
            size_t ncap = cap ? cap * 2 : 65536;
            if (ncap > (size_t)TA_MAX_FILE_BYTES + 2)
                ncap = (size_t)TA_MAX_FILE_BYTES + 2;
            if (ncap == cap)
                break; /* one byte more than the limit was read: too large */
            char *q = realloc(p, ncap);
            if (!q) {
                free(p);
                return ta_fail(msg, msg_len, TA_ERR_NOMEM, "out of memory reading the file");
            }
            p = q;
            cap = ncap;
        }
        ssize_t got = read(fd, p + n, cap - 1 - n);
        if (got < 0 && errno == EINTR)
            continue;
        if (got < 0) {
            int e = errno;
            free(p);
            return ta_fail(msg, msg_len, TA_ERR_IO, "cannot read: %s", strerror(e));
        }
        if (got == 0)
            break;
        n += (size_t)got;
    }
    if (n > TA_MAX_FILE_BYTES) {
        free(p);
        return ta_fail(msg, msg_len, TA_ERR_INPUT,
                     "file is too large (more than %u bytes)", TA_MAX_FILE_BYTES);
    }
    if (!p) {
        p = malloc(1);
        if (!p) {
            return ta_fail(msg, msg_len, TA_ERR_NOMEM, "out of memory reading the file");
        }
    }
    p[n] = '\0';
    *data = p;
    *len = n;
    return TA_OK;
}

ta_status ta_input_read(const char *path, ta_input *out, ta_diag_list *diags)
{
    memset(out, 0, sizeof *out);
    const bool is_stdin = strcmp(path, "-") == 0;
    out->name = is_stdin ? TA_STDIN_NAME : path;
    char msg[256];
    int fd = is_stdin ? STDIN_FILENO : open(path, O_RDONLY | O_NOCTTY);
    if (fd < 0) {
        ta_diag_add(diags, out->name, 0, 0, "", "cannot open: %s", strerror(errno));
        return TA_ERR_IO;
    }
    struct stat st;
    if (fstat(fd, &st) == 0) {
        out->dev = st.st_dev;
        out->ino = st.st_ino;
        out->regular = S_ISREG(st.st_mode);
    }
    ta_status s = ta_input_read_fd(fd, &out->data, &out->len, msg, sizeof msg);
    if (!is_stdin)
        close(fd);
    if (s != TA_OK) {
        ta_diag_add(diags, out->name, 0, 0, "", "%s", msg);
        return s;
    }
    ta_sha256_hex(out->data, out->len, out->sha256);
    return TA_OK;
}

void ta_input_free(ta_input *in)
{
    free(in->data);
    memset(in, 0, sizeof *in);
}
