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

static const char *file_kind(mode_t m);

ta_status ta_input_read(const char *path, ta_input *out, ta_diag_list *diags)
{
    memset(out, 0, sizeof *out);
    const bool is_stdin = strcmp(path, "-") == 0;
    out->name = is_stdin ? TA_STDIN_NAME : path;
    char msg[256];
    /* the type before the open: a device or a socket is never opened (opening
     * one can block or act); a regular file or a pipe (a FIFO, process
     * substitution's /dev/fd/N) the user named is read */
    struct stat pre;
    if (!is_stdin && stat(path, &pre) == 0 && !S_ISREG(pre.st_mode) && !S_ISFIFO(pre.st_mode) &&
        !S_ISDIR(pre.st_mode)) {
        ta_diag_add(diags, out->name, 0, 0, "", "is %s, not a regular file or a pipe: nothing was read from it",
                    file_kind(pre.st_mode));
        return TA_ERR_INPUT;
    }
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

static const char *file_kind(mode_t m)
{
    return S_ISDIR(m) ? "a directory" : S_ISFIFO(m) ? "a FIFO (named pipe)" : S_ISCHR(m) ? "a character device"
         : S_ISBLK(m) ? "a block device" : S_ISSOCK(m) ? "a socket" : "not a regular file";
}

/* Is the resolved path real inside the resolved folder dir? */
static bool is_inside(const char *real, const char *dir)
{
    size_t n = strlen(dir);
    if (n == 1 && dir[0] == '/')
        return true;
    return strncmp(real, dir, n) == 0 && real[n] == '/';
}

ta_status ta_input_read_regular(const char *path, const char *inside_dir, ta_input *out, char *msg,
                                size_t msg_len)
{
    memset(out, 0, sizeof *out);
    out->name = path;
    if (strcmp(path, "-") == 0)
        return ta_fail(msg, msg_len, TA_ERR_INPUT, "'-' (standard input) is not read here: name a file");
    /* the type before the open: opening a device or a FIFO can block or act */
    struct stat st;
    if (stat(path, &st) != 0)
        return ta_fail(msg, msg_len, TA_ERR_IO, "cannot open %s: %s", path, strerror(errno));
    if (!S_ISREG(st.st_mode))
        return ta_fail(msg, msg_len, TA_ERR_INPUT, "%s is %s, not a regular file: nothing was read from it", path,
                       file_kind(st.st_mode));
    if (inside_dir) {
        char *dir = realpath(inside_dir, NULL);
        char *real = dir ? realpath(path, NULL) : NULL;
        if (!real) {
            int e = errno;
            free(dir);
            return ta_fail(msg, msg_len, e == ENOMEM ? TA_ERR_NOMEM : TA_ERR_IO, "cannot resolve %s: %s", path,
                           strerror(e));
        }
        bool inside = is_inside(real, dir);
        struct stat rst;
        bool same = stat(real, &rst) == 0 && rst.st_dev == st.st_dev && rst.st_ino == st.st_ino;
        ta_status s = TA_OK;
        if (!inside)
            s = ta_fail(msg, msg_len, TA_ERR_INPUT,
                        "%s leads outside the folder %s (it is %s, through a symbolic link)", path, dir, real);
        else if (!same)
            s = ta_fail(msg, msg_len, TA_ERR_IO, "%s changed while it was being opened", path);
        free(real);
        free(dir);
        if (s != TA_OK)
            return s;
    }
    int fd = open(path, O_RDONLY | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0)
        return ta_fail(msg, msg_len, TA_ERR_IO, "cannot open %s: %s", path, strerror(errno));
    /* the same file as the one checked (not swapped since), and still regular */
    struct stat fst;
    if (fstat(fd, &fst) != 0 || !S_ISREG(fst.st_mode) || fst.st_dev != st.st_dev || fst.st_ino != st.st_ino) {
        close(fd);
        return ta_fail(msg, msg_len, TA_ERR_IO, "%s changed while it was being opened", path);
    }
    ta_status s = ta_input_read_fd(fd, &out->data, &out->len, msg, msg_len);
    close(fd);
    if (s != TA_OK)
        return s;
    out->dev = fst.st_dev;
    out->ino = fst.st_ino;
    out->regular = true;
    ta_sha256_hex(out->data, out->len, out->sha256);
    return TA_OK;
}

ta_status ta_input_read_file(const char *path, ta_input *out, ta_diag_list *diags)
{
    char msg[512];
    ta_status st = ta_input_read_regular(path, NULL, out, msg, sizeof msg);
    if (st != TA_OK)
        ta_diag_add(diags, path, 0, 0, "", "%s", msg);
    return st;
}

void ta_input_free(ta_input *in)
{
    free(in->data);
    memset(in, 0, sizeof *in);
}
