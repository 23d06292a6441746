/*
 * output_file.c - temporary file + rename.
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli_error.h"
#include "output_file.h"

int output_open(output_file *o, const char *path)
{
    memset(o, 0, sizeof *o);
    size_t len = strlen(path);
    o->path = malloc(len + 1);
    o->tmp_path = malloc(len + 16);
    if (!o->path || !o->tmp_path) {
        output_discard(o);
        return cli_fail(NULL, TA_ERR_NOMEM, "out of memory");
    }
    memcpy(o->path, path, len + 1);
    snprintf(o->tmp_path, len + 16, "%s.tmp.XXXXXX", path);
    int fd = mkstemp(o->tmp_path);
    if (fd < 0) {
        cli_error(NULL, "cannot write %s: %s", path, strerror(errno));
        free(o->tmp_path);
        o->tmp_path = NULL;
        output_discard(o);
        return 2;
    }
    o->fp = fdopen(fd, "w");
    if (!o->fp) {
        cli_error(NULL, "cannot write %s: %s", path, strerror(errno));
        close(fd);
        output_discard(o);
        return 2;
    }
    return 0;
}

int output_finish(output_file *o)
{
    int bad = ferror(o->fp);
    if (fflush(o->fp) != 0)
        bad = 1;
    int err = errno;
    if (fclose(o->fp) != 0)
        bad = 1;
    o->fp = NULL;
    if (bad) {
        cli_error(NULL, "cannot write %s: %s", o->path, strerror(err ? err : EIO));
        output_discard(o);
        return 2;
    }
    return 0;
}

int output_commit(output_file *o)
{
    if (rename(o->tmp_path, o->path) != 0) {
        cli_error(NULL, "cannot write %s: %s", o->path, strerror(errno));
        output_discard(o);
        return 2;
    }
    free(o->tmp_path);
    o->tmp_path = NULL;
    output_discard(o);
    return 0;
}

void output_discard(output_file *o)
{
    if (o->fp) {
        fclose(o->fp);
        o->fp = NULL;
    }
    if (o->tmp_path) {
        unlink(o->tmp_path);
        free(o->tmp_path);
        o->tmp_path = NULL;
    }
    free(o->path);
    o->path = NULL;
}
