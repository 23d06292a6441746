/*
 * output.c - a run's output files as one all-or-nothing set (ta_output.h).
 */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "ta_output.h"

#define LOCK_NAME ".trackaudit.lock"

typedef struct {
    char *path;      /* final name (a symlink's target once resolved) */
    char *tmp_path;  /* temporary beside it; NULL when written directly or once renamed */
    FILE *fp;        /* open while being written */
    bool renamed;    /* the temporary was renamed into place */
} out_file;

typedef struct {
    char *dir, *prefix, *suffix;
    int (*match)(const char *middle, size_t len);
} owned_names;

typedef struct {
    char *name;
    dev_t dev;
    ino_t ino;
} guard;

struct ta_output_set {
    ta_output_hooks hooks;
    ta_status rc;            /* first failure, sticky */
    char *msg;               /* its message (malloc'd; NULL: none, or no memory for it) */
    out_file *files;
    size_t n, cap;
    guard *guards;
    size_t n_guards;
    owned_names *owned;
    size_t n_owned;
    int lock_fd;             /* -1: no directory lock */
    mode_t new_mode;         /* 0666 & ~umask */
};

/* ------------------------------------------------- temporaries, signals */

/* The temporaries that exist right now, for a signal handler: it unlinks
 * them (ta_output_remove_temps).  The list only changes with the held
 * signals blocked. */
static const char **volatile temps;
static volatile sig_atomic_t n_temps;
static size_t cap_temps;
static sigset_t held;
static bool held_set;

void ta_output_hold_signals(const sigset_t *set)
{
    held = *set;
    held_set = true;
}

void ta_output_remove_temps(void)
{
    for (sig_atomic_t i = 0; i < n_temps; i++)
        if (temps[i])
            unlink(temps[i]);
    n_temps = 0;
}

static void block_signals(sigset_t *old)
{
    sigset_t none;
    sigemptyset(&none);
    pthread_sigmask(SIG_BLOCK, held_set ? &held : &none, old);
}

static void restore_signals(const sigset_t *old)
{
    pthread_sigmask(SIG_SETMASK, old, NULL);
}

static bool temp_add(const char *path)
{
    sigset_t old;
    block_signals(&old); /* the handler never sees the list half-grown */
    bool ok = (size_t)n_temps < cap_temps;
    if (!ok) {
        size_t cap = cap_temps ? 2 * cap_temps : 64;
        const char **p = realloc((void *)temps, cap * sizeof *p);
        if (p) {
            temps = p;
            cap_temps = cap;
            ok = true;
        }
    }
    if (ok) {
        temps[n_temps] = path;
        n_temps = n_temps + 1;
    }
    restore_signals(&old);
    return ok;
}

static void temp_remove(const char *path)
{
    sigset_t old;
    block_signals(&old);
    for (sig_atomic_t i = 0; i < n_temps; i++)
        if (temps[i] == path) {
            temps[i] = temps[n_temps - 1];
            n_temps = n_temps - 1;
            break;
        }
    restore_signals(&old);
}

/* -------------------------------------------------------------- helpers */

static char *dup_str(const char *s)
{
    size_t n = strlen(s) + 1;
    char *p = malloc(n);
    if (p)
        memcpy(p, s, n);
    return p;
}

/* The directory part of path ("." for a bare name), malloc'd. */
static char *dir_of(const char *path)
{
    const char *slash = strrchr(path, '/');
    if (!slash)
        return dup_str(".");
    size_t n = slash == path ? 1 : (size_t)(slash - path);
    char *d = malloc(n + 1);
    if (d) {
        memcpy(d, path, n);
        d[n] = '\0';
    }
    return d;
}

/* A message formatted into a new string (NULL: out of memory). */
static char *format_v(const char *fmt, va_list ap)
{
    va_list aq;
    va_copy(aq, ap);
    int n = vsnprintf(NULL, 0, fmt, aq);
    va_end(aq);
    char *m = n >= 0 ? malloc((size_t)n + 1) : NULL;
    if (m)
        vsnprintf(m, (size_t)n + 1, fmt, ap);
    return m;
}

#if defined(__GNUC__)
#define PRINTF_LIKE(f, a) __attribute__((format(printf, f, a)))
#else
#define PRINTF_LIKE(f, a)
#endif

/* Record the set's first failure (the later ones follow from it). */
static ta_status fail(ta_output_set *s, ta_status st, const char *fmt, ...) PRINTF_LIKE(3, 4);
static ta_status fail(ta_output_set *s, ta_status st, const char *fmt, ...)
{
    if (s->rc == TA_OK) {
        va_list ap;
        va_start(ap, fmt);
        s->rc = st;
        s->msg = format_v(fmt, ap);
        va_end(ap);
    }
    return s->rc;
}

static ta_status oom(ta_output_set *s)
{
    return fail(s, TA_ERR_NOMEM, "out of memory");
}

ta_status ta_output_abandon(ta_output_set *s, ta_status st, const char *why)
{
    if (st == TA_OK)
        return s->rc;
    return fail(s, st, "%s", why && *why ? why : "a file could not be written whole");
}

/* A failure that does not stop the set, to the on_warning hook. */
static void warn(ta_output_set *s, const char *fmt, ...) PRINTF_LIKE(2, 3);
static void warn(ta_output_set *s, const char *fmt, ...)
{
    if (!s->hooks.on_warning)
        return;
    va_list ap;
    va_start(ap, fmt);
    char *m = format_v(fmt, ap);
    va_end(ap);
    s->hooks.on_warning(s->hooks.ctx, m ? m : "out of memory");
    free(m);
}
/* A path written directly rather than replaced: a device, a FIFO, a socket,
 * or a name under /dev or /proc (/dev/stdout, /proc/self/fd/1: even when they
 * lead to a regular file, that file is the caller's descriptor). */
static bool written_directly(const char *path, const struct stat *st, bool exists)
{
    if (strncmp(path, "/dev/", 5) == 0 || strncmp(path, "/proc/", 6) == 0)
        return true;
    /* a link into /dev or /proc (to /proc/self/fd/1) is a descriptor too */
    char target[PATH_MAX];
    ssize_t n = readlink(path, target, sizeof target - 1);
    if (n > 0) {
        target[n] = '\0';
        if (strncmp(target, "/dev/", 5) == 0 || strncmp(target, "/proc/", 6) == 0)
            return true;
    }
    return exists && !S_ISREG(st->st_mode);
}

/* The descriptor a path names when it is one of this process's own:
 * /dev/stdout, /dev/stderr, /dev/fd/N, /proc/self/fd/N, or a symlink to one.
 * Writing through a dup of it keeps the caller's offset and O_APPEND (a fresh
 * open of /dev/stdout would write over a file redirected with >>).  -1: none. */
static int own_fd(const char *path)
{
    char target[PATH_MAX];
    ssize_t n = readlink(path, target, sizeof target - 1);
    const char *p = path;
    if (n > 0 && strncmp(path, "/dev/", 5) != 0 && strncmp(path, "/proc/", 6) != 0) {
        target[n] = '\0';
        p = target; /* one level: a user's link to /proc/self/fd/1 */
    }
    if (strcmp(p, "/dev/stdout") == 0)
        return STDOUT_FILENO;
    if (strcmp(p, "/dev/stderr") == 0)
        return STDERR_FILENO;
    const char *num = strncmp(p, "/dev/fd/", 8) == 0 ? p + 8 : strncmp(p, "/proc/self/fd/", 14) == 0 ? p + 14 : NULL;
    if (!num || !*num)
        return -1;
    char *end;
    long fd = strtol(num, &end, 10);
    return *end == '\0' && fd >= 0 && fd <= INT_MAX && fcntl((int)fd, F_GETFD) != -1 ? (int)fd : -1;
}

static const guard *guarded(const ta_output_set *s, const struct stat *st)
{
    for (size_t i = 0; i < s->n_guards; i++)
        if (s->guards[i].dev == st->st_dev && s->guards[i].ino == st->st_ino)
            return &s->guards[i];
    return NULL;
}


/* ---------------------------------------------------------------- public */

ta_status ta_output_create(const ta_output_hooks *hooks, ta_output_set **out, char *msg, size_t msg_len)
{
    *out = NULL;
    ta_output_set *s = calloc(1, sizeof *s);
    if (!s)
        return ta_fail(msg, msg_len, TA_ERR_NOMEM, "out of memory");
    if (hooks)
        s->hooks = *hooks;
    s->lock_fd = -1;
    mode_t mask = umask(0);
    umask(mask);
    s->new_mode = 0666 & ~mask;
    *out = s;
    return TA_OK;
}

ta_status ta_output_status(const ta_output_set *s)
{
    return s->rc;
}

const char *ta_output_error(const ta_output_set *s)
{
    return s->rc == TA_OK ? "" : s->msg ? s->msg : "out of memory";
}

ta_status ta_output_guard(ta_output_set *s, const char *name, dev_t dev, ino_t ino)
{
    guard *g = realloc(s->guards, (s->n_guards + 1) * sizeof *g);
    if (!g)
        return oom(s);
    s->guards = g;
    g[s->n_guards].name = dup_str(name);
    if (!g[s->n_guards].name)
        return oom(s);
    g[s->n_guards].dev = dev;
    g[s->n_guards].ino = ino;
    s->n_guards++;
    return s->rc;
}

ta_status ta_output_check_target(ta_output_set *s, const char *path, bool needs_regular)
{
    if (s->rc)
        return s->rc;
    struct stat st, lst;
    bool exists = stat(path, &st) == 0;
    if (!exists && lstat(path, &lst) == 0 && S_ISLNK(lst.st_mode))
        return fail(s, TA_ERR_IO, "%s: a symbolic link to nothing", path);
    if (exists) {
        const guard *g = guarded(s, &st);
        if (g)
            return fail(s, TA_ERR_INPUT, "%s: is the input %s; refusing to replace it", path, g->name);
        if (S_ISDIR(st.st_mode))
            return fail(s, TA_ERR_IO, "%s: %s", path, strerror(EISDIR));
    }
    if (written_directly(path, &st, exists)) {
        if (needs_regular)
            return fail(s, TA_ERR_INPUT,
                        "%s: a Markdown report needs a regular file (its figures are written beside it)", path);
        if (exists && access(path, W_OK) != 0)
            return fail(s, TA_ERR_IO, "%s: %s", path, strerror(errno));
        return TA_OK;
    }
    /* a regular file, or a new one: its directory (a symlink's target's) must take a new file */
    char *real = exists ? realpath(path, NULL) : NULL;
    char *dir = dir_of(real ? real : path);
    free(real);
    if (!dir)
        return oom(s);
    struct stat dst;
    int bad = stat(dir, &dst) != 0 ? errno : !S_ISDIR(dst.st_mode) ? ENOTDIR : access(dir, W_OK | X_OK) != 0 ? errno : 0;
    free(dir);
    if (bad)
        return fail(s, TA_ERR_IO, "%s: cannot write in its directory: %s", path, strerror(bad));
    return TA_OK;
}

ta_status ta_output_check_dir(ta_output_set *s, const char *dir)
{
    if (s->rc)
        return s->rc;
    struct stat st;
    if (stat(dir, &st) != 0)
        return fail(s, TA_ERR_IO, "%s: %s", dir, strerror(errno));
    if (!S_ISDIR(st.st_mode))
        return fail(s, TA_ERR_IO, "%s: %s", dir, strerror(ENOTDIR));
    if (access(dir, W_OK | X_OK) != 0)
        return fail(s, TA_ERR_IO, "%s: %s", dir, strerror(errno));
    return TA_OK;
}

ta_status ta_output_lock_dir(ta_output_set *s, const char *dir)
{
    if (s->rc)
        return s->rc;
    size_t need = strlen(dir) + sizeof LOCK_NAME + 1;
    char *lock = malloc(need);
    if (!lock)
        return oom(s);
    snprintf(lock, need, "%s/%s", dir, LOCK_NAME);
    int fd = open(lock, O_RDWR | O_CREAT | O_CLOEXEC, s->new_mode);
    if (fd < 0) {
        fail(s, TA_ERR_IO, "cannot create the lock file %s: %s", lock, strerror(errno));
        free(lock);
        return s->rc;
    }
    /* Another run holds it: wait for it (it finishes, or it is killed and the
     * kernel releases its lock), and say so first, so that a wait is never silent. */
    if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
        if (errno != EWOULDBLOCK) {
            fail(s, TA_ERR_IO, "cannot lock %s: %s", lock, strerror(errno));
            close(fd);
            free(lock);
            return s->rc;
        }
        if (s->hooks.on_wait)
            s->hooks.on_wait(s->hooks.ctx, dir, lock);
        int r;
        while ((r = flock(fd, LOCK_EX)) != 0 && errno == EINTR)
            ;
        if (r != 0) {
            fail(s, TA_ERR_IO, "cannot lock %s: %s", lock, strerror(errno));
            close(fd);
            free(lock);
            return s->rc;
        }
    }
    free(lock);
    s->lock_fd = fd;
    return TA_OK;
}

ta_status ta_output_open(ta_output_set *s, const char *path, FILE **fp)
{
    *fp = NULL;
    if (s->rc)
        return s->rc;
    for (size_t i = 0; i < s->n; i++)
        if (strcmp(s->files[i].path, path) == 0)
            return fail(s, TA_ERR_INPUT, "two outputs of this run are named %s (rename a track or section)", path);
    if (s->n == s->cap) {
        size_t cap = s->cap ? 2 * s->cap : 16;
        out_file *p = realloc(s->files, cap * sizeof *p);
        if (!p)
            return oom(s);
        s->files = p;
        s->cap = cap;
    }
    out_file *f = &s->files[s->n];
    memset(f, 0, sizeof *f);
    struct stat st;
    bool exists = stat(path, &st) == 0;
    const guard *g = exists ? guarded(s, &st) : NULL;
    if (g)
        return fail(s, TA_ERR_INPUT, "%s: is the input %s; refusing to replace it", path, g->name);
    if (written_directly(path, &st, exists)) {
        f->path = dup_str(path);
        if (!f->path)
            return oom(s);
        s->n++;
        int own = own_fd(path);
        int fd = own >= 0 ? dup(own) : open(path, O_WRONLY | O_NOCTTY | O_CLOEXEC | (exists ? 0 : O_CREAT), s->new_mode);
        if (fd < 0 || !(f->fp = fdopen(fd, "w"))) {
            int err = errno;
            if (fd >= 0)
                close(fd);
            return fail(s, TA_ERR_IO, "cannot write %s: %s", path, strerror(err));
        }
        *fp = f->fp;
        return TA_OK;
    }
    /* a symlink is followed: its target is replaced, not the link */
    f->path = exists ? realpath(path, NULL) : dup_str(path);
    if (!f->path)
        return oom(s);
    s->n++;
    size_t len = strlen(f->path) + 16;
    f->tmp_path = malloc(len);
    if (!f->tmp_path)
        return oom(s);
    snprintf(f->tmp_path, len, "%s.tmp.XXXXXX", f->path);
    sigset_t old;
    block_signals(&old); /* the temporary exists only while it is listed */
    int fd = mkstemp(f->tmp_path);
    int err = errno;
    bool listed = fd >= 0 && temp_add(f->tmp_path);
    restore_signals(&old);
    if (fd < 0 || !listed) {
        if (fd >= 0) {
            close(fd);
            unlink(f->tmp_path);
        }
        free(f->tmp_path);
        f->tmp_path = NULL;
        return fail(s, fd < 0 ? TA_ERR_IO : TA_ERR_NOMEM, "cannot write %s: %s", f->path,
                    fd < 0 ? strerror(err) : "out of memory");
    }
    /* mkstemp makes 0600: a new file gets 0666 & ~umask, a replaced one keeps its mode */
    if (fchmod(fd, exists ? (st.st_mode & 07777) : s->new_mode) != 0 || !(f->fp = fdopen(fd, "w"))) {
        err = errno;
        if (!f->fp)
            close(fd);
        return fail(s, TA_ERR_IO, "cannot write %s: %s", f->path, strerror(err));
    }
    *fp = f->fp;
    return TA_OK;
}

ta_status ta_output_close(ta_output_set *s)
{
    if (s->n == 0 || !s->files[s->n - 1].fp)
        return s->rc;
    out_file *f = &s->files[s->n - 1];
    errno = 0;
    int flushed = fflush(f->fp);
    int bad = flushed != 0 || ferror(f->fp) ? (errno ? errno : EIO) : 0;
    /* a temporary reaches the disk before it may replace anything (a file
     * written directly, a FIFO or a terminal, has nothing to sync) */
    if (!bad && f->tmp_path && fsync(fileno(f->fp)) != 0)
        bad = errno;
    if (fclose(f->fp) != 0 && !bad)
        bad = errno ? errno : EIO;
    f->fp = NULL;
    if (bad)
        return fail(s, TA_ERR_IO, "cannot write %s: %s", f->path, strerror(bad));
    return s->rc;
}

ta_status ta_output_own(ta_output_set *s, const char *dir, const char *prefix, const char *suffix,
                        int (*match)(const char *middle, size_t len))
{
    owned_names *o = realloc(s->owned, (s->n_owned + 1) * sizeof *o);
    if (!o)
        return oom(s);
    s->owned = o;
    o = &s->owned[s->n_owned++];
    o->dir = dup_str(dir);
    o->prefix = dup_str(prefix);
    o->suffix = dup_str(suffix);
    o->match = match;
    if (!o->dir || !o->prefix || !o->suffix)
        return oom(s);
    return s->rc;
}
/* Is dir/name one of the set's files? */
static bool in_set(const ta_output_set *s, const char *dir, const char *name)
{
    size_t dl = strlen(dir), nl = strlen(name);
    for (size_t i = 0; i < s->n; i++) {
        const char *p = s->files[i].path;
        const char *base = strrchr(p, '/');
        base = base ? base + 1 : p;
        if (strcmp(base, name) != 0)
            continue;
        size_t pdl = (size_t)(base - p);
        if (pdl == 0 ? strcmp(dir, ".") == 0 : pdl - 1 == dl && strncmp(p, dir, dl) == 0)
            return true;
        /* the same directory spelt differently (a resolved symlink): compare identities */
        struct stat a, b;
        char *pd = dir_of(p);
        bool same = pd && stat(pd, &a) == 0 && stat(dir, &b) == 0 && a.st_dev == b.st_dev && a.st_ino == b.st_ino;
        free(pd);
        if (same)
            return true;
    }
    (void)nl;
    return false;
}

/* Remove the owned names the set did not write; errors are reported, not fatal. */
static void remove_stale(ta_output_set *s)
{
    for (size_t k = 0; k < s->n_owned; k++) {
        const owned_names *o = &s->owned[k];
        DIR *d = opendir(o->dir);
        if (!d)
            continue;
        size_t pl = strlen(o->prefix), sl = strlen(o->suffix);
        struct dirent *e;
        while ((e = readdir(d)) != NULL) {
            size_t nl = strlen(e->d_name);
            if (nl < pl + sl || strncmp(e->d_name, o->prefix, pl) != 0 || strcmp(e->d_name + nl - sl, o->suffix) != 0)
                continue;
            if (o->match && !o->match(e->d_name + pl, nl - pl - sl))
                continue;
            if (in_set(s, o->dir, e->d_name))
                continue;
            size_t need = strlen(o->dir) + nl + 2;
            char *p = malloc(need);
            if (!p)
                break;
            snprintf(p, need, "%s/%s", o->dir, e->d_name);
            struct stat st;
            if (stat(p, &st) == 0 && guarded(s, &st)) { /* an input is never removed, whatever its name */
                free(p);
                continue;
            }
            if (unlink(p) != 0 && errno != ENOENT)
                warn(s, "cannot remove the stale %s: %s", p, strerror(errno));
            free(p);
        }
        closedir(d);
    }
}

/* fsync the directory of every renamed file, each directory once, so that the
 * renames reach the disk.  A file system that cannot sync a directory
 * (EINVAL: some network and FUSE file systems) is not an error; any other
 * failure is, as the new names may not survive a power cut. */
static void sync_dirs(ta_output_set *s)
{
    char **done = calloc(s->n ? s->n : 1, sizeof *done);
    size_t n_done = 0;
    if (!done) {
        oom(s);
        return;
    }
    for (size_t i = 0; i < s->n; i++) {
        if (!s->files[i].renamed)
            continue;
        char *dir = dir_of(s->files[i].path);
        if (!dir) {
            oom(s);
            break;
        }
        bool seen = false;
        for (size_t k = 0; k < n_done && !seen; k++)
            seen = strcmp(done[k], dir) == 0;
        if (seen) {
            free(dir);
            continue;
        }
        done[n_done++] = dir;
        int fd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
        if (fd < 0 || (fsync(fd) != 0 && errno != EINVAL)) {
            int err = errno;
            fail(s, TA_ERR_IO, "the files are in place, but their directory %s cannot be synced to disk: %s", dir,
                 strerror(err));
        }
        if (fd >= 0)
            close(fd);
    }
    for (size_t k = 0; k < n_done; k++)
        free(done[k]);
    free(done);
}

ta_status ta_output_commit(ta_output_set *s)
{
    if (s->rc)
        return s->rc;
    for (size_t i = 0; i < s->n; i++)
        if (s->files[i].fp && ta_output_close(s) != TA_OK)
            return s->rc;
    /* every temporary was fsync'd when it was closed (ta_output_close) */
    /* The rename phase: the held signals wait, so that a signal now neither
     * leaves a half-renamed set by choice nor a temporary; it is delivered
     * once the set is complete. */
    sigset_t old;
    block_signals(&old);
    for (size_t i = 0; i < s->n && s->rc == TA_OK; i++) {
        out_file *f = &s->files[i];
        if (!f->tmp_path)
            continue;
        if (rename(f->tmp_path, f->path) != 0) {
            fail(s, TA_ERR_IO, "cannot write %s: %s", f->path, strerror(errno));
            break;
        }
        f->renamed = true;
        temp_remove(f->tmp_path);
        free(f->tmp_path);
        f->tmp_path = NULL;
    }
    if (s->rc == TA_OK)
        remove_stale(s);
    sync_dirs(s);
    restore_signals(&old);
    return s->rc;
}

void ta_output_free(ta_output_set *s)
{
    if (!s)
        return;
    for (size_t i = 0; i < s->n; i++) {
        out_file *f = &s->files[i];
        if (f->fp)
            fclose(f->fp);
        if (f->tmp_path) {
            unlink(f->tmp_path);
            temp_remove(f->tmp_path);
            free(f->tmp_path);
        }
        free(f->path);
    }
    free(s->files);
    for (size_t i = 0; i < s->n_guards; i++)
        free(s->guards[i].name);
    free(s->guards);
    for (size_t i = 0; i < s->n_owned; i++) {
        free(s->owned[i].dir);
        free(s->owned[i].prefix);
        free(s->owned[i].suffix);
    }
    free(s->owned);
    if (s->lock_fd >= 0)
        close(s->lock_fd); /* releases the flock */
    free(s->msg);
    free(s);
}

/* ---------------------------------------------------- standard streams */

ta_status ta_output_close_stream(FILE *stream, char *msg, size_t msg_len)
{
    /* fflush first: with data still buffered it fails again and sets errno
     * to the reason (EPIPE, ENOSPC, EBADF) */
    errno = 0;
    int flushed = fflush(stream);
    int bad = flushed != 0 || ferror(stream) ? (errno ? errno : EIO) : 0;
    if (fclose(stream) != 0 && !bad)
        bad = errno ? errno : EIO;
    if (bad)
        return ta_fail(msg, msg_len, TA_ERR_IO, "%s", strerror(bad));
    return TA_OK;
}

void ta_output_guard_std_fds(void)
{
    for (int fd = 0; fd <= 2; fd++) {
        if (fcntl(fd, F_GETFD) != -1 || errno != EBADF)
            continue;
        int n = open("/dev/null", fd == 0 || fd == 1 ? O_RDONLY : O_WRONLY);
        if (n >= 0 && n != fd) {
            dup2(n, fd);
            close(n);
        }
    }
}
