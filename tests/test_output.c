/*
 * test_output.c - a run's output files as one all-or-nothing set (ta_output.h).
 *
 * Oracles: the contract of ta_output.h, observed on a scratch directory:
 * its listing, contents and modes before and after (a failure before the
 * renames leaves the directory byte for byte as it was); stat(2) for modes
 * (0666 & ~umask for a new file, the old mode for a replaced one) and
 * identities; and the order of the system calls, seen through ld's --wrap of
 * fsync and rename (the Makefile links this test so): every temporary is
 * fsync'd before any rename, and each directory after the renames into it.
 * The same wrappers inject EIO to make a close or a rename fail.
 */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "../src/io/ta_output.h"
#include "test_util.h"

/* ------------------------------------------- the wrapped system calls */

int __real_fsync(int fd);
int __real_rename(const char *from, const char *to);

#define LOG_MAX 64
static char call_log[LOG_MAX][PATH_MAX + 16];
static int n_log;
static int fsync_fail_at = -1;  /* fail the Nth fsync (0-based) with EIO; -1: never */
static int rename_fail_at = -1; /* the same for rename */
static int n_fsync, n_rename;

static void log_call(const char *what, const char *path)
{
    if (n_log < LOG_MAX)
        snprintf(call_log[n_log++], sizeof call_log[0], "%s %s", what, path);
}

int __wrap_fsync(int fd);
int __wrap_fsync(int fd)
{
    char link[64], path[PATH_MAX];
    snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
    ssize_t n = readlink(link, path, sizeof path - 1);
    path[n > 0 ? n : 0] = '\0';
    log_call("fsync", path);
    if (n_fsync++ == fsync_fail_at) {
        errno = EIO;
        return -1;
    }
    return __real_fsync(fd);
}

int __wrap_rename(const char *from, const char *to);
int __wrap_rename(const char *from, const char *to)
{
    log_call("rename", to);
    if (n_rename++ == rename_fail_at) {
        errno = EIO;
        return -1;
    }
    return __real_rename(from, to);
}

/* ------------------------------------------------ a scratch directory */

static char dir[512]; /* short, so that every path built in it fits in PATH_MAX */

static void path_in(char *out, const char *name)
{
    snprintf(out, PATH_MAX, "%s/%s", dir, name);
}

static void put(const char *name, const char *text, mode_t mode)
{
    char p[PATH_MAX];
    path_in(p, name);
    FILE *fp = fopen(p, "w");
    assert_non_null(fp);
    fputs(text, fp);
    assert_int_equal(fclose(fp), 0);
    assert_int_equal(chmod(p, mode), 0);
}

static char *get(const char *name)
{
    static char buf[4096];
    char p[PATH_MAX];
    path_in(p, name);
    FILE *fp = fopen(p, "r");
    if (!fp)
        return NULL;
    size_t n = fread(buf, 1, sizeof buf - 1, fp);
    fclose(fp);
    buf[n] = '\0';
    return buf;
}

static int by_name(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

/* Every entry of the directory, sorted, with its mode and contents: equal
 * snapshots mean the directory is as it was. */
static char *snapshot(void)
{
    char *names[64];
    size_t n = 0;
    DIR *d = opendir(dir);
    assert_non_null(d);
    struct dirent *e;
    while ((e = readdir(d)) != NULL && n < 64)
        if (strcmp(e->d_name, ".") != 0 && strcmp(e->d_name, "..") != 0)
            names[n++] = strdup(e->d_name);
    closedir(d);
    qsort(names, n, sizeof names[0], by_name);
    char *out = NULL;
    size_t len = 0;
    FILE *mem = open_memstream(&out, &len);
    for (size_t i = 0; i < n; i++) {
        char p[PATH_MAX];
        path_in(p, names[i]);
        struct stat st;
        assert_int_equal(lstat(p, &st), 0);
        const char *text = S_ISREG(st.st_mode) ? get(names[i]) : "";
        fprintf(mem, "%s %o [%s]\n", names[i], (unsigned)st.st_mode, text ? text : "?");
        free(names[i]);
    }
    fclose(mem);
    return out;
}

/* The number of temporaries (NAME.tmp.XXXXXX) in the directory. */
static int temporaries(void)
{
    int n = 0;
    DIR *d = opendir(dir);
    assert_non_null(d);
    struct dirent *e;
    while ((e = readdir(d)) != NULL)
        n += strstr(e->d_name, ".tmp.") != NULL;
    closedir(d);
    return n;
}

static int setup(void **state)
{
    (void)state;
    snprintf(dir, sizeof dir, "%s/test_output.XXXXXX", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp");
    char real[PATH_MAX];
    if (!mkdtemp(dir) || !realpath(dir, real) || strlen(real) >= sizeof dir)
        return -1;
    memcpy(dir, real, strlen(real) + 1); /* one spelling: the calls logged name it so */
    n_log = n_fsync = n_rename = 0;
    fsync_fail_at = rename_fail_at = -1;
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    DIR *d = opendir(dir);
    if (!d)
        return -1;
    struct dirent *e;
    while ((e = readdir(d)) != NULL) {
        char p[PATH_MAX];
        path_in(p, e->d_name);
        if (strcmp(e->d_name, ".") != 0 && strcmp(e->d_name, "..") != 0)
            unlink(p);
    }
    closedir(d);
    umask(022);
    return rmdir(dir);
}

static ta_output_set *new_set(const ta_output_hooks *hooks)
{
    ta_output_set *s = NULL;
    char msg[64];
    assert_int_equal(ta_output_create(hooks, &s, msg, sizeof msg), TA_OK);
    assert_non_null(s);
    return s;
}

/* Write text to dir/name through the set; the status of the close. */
static ta_status write_one(ta_output_set *s, const char *name, const char *text)
{
    char p[PATH_MAX];
    path_in(p, name);
    FILE *fp;
    ta_status st = ta_output_open(s, p, &fp);
    if (st != TA_OK) {
        assert_null(fp);
        return st;
    }
    fputs(text, fp);
    return ta_output_close(s);
}

static void expect_error_has(const ta_output_set *s, const char *part)
{
    if (!strstr(ta_output_error(s), part)) {
        print_error("message [ta_output.h]: got \"%s\", expected it to contain \"%s\"\n", ta_output_error(s), part);
        fail();
    }
}

/* --------------------------------------------------------------- tests */

/* Nothing replaces a target before the commit; the commit puts every file
 * in place and leaves no temporary. */
static void test_set_is_all_or_nothing(void **state)
{
    (void)state;
    put("a.txt", "old a", 0644);
    put("b.txt", "old b", 0644);
    ta_output_set *s = new_set(NULL);
    assert_int_equal(write_one(s, "a.txt", "new a"), TA_OK);
    assert_int_equal(write_one(s, "b.txt", "new b"), TA_OK);
    assert_int_equal(write_one(s, "c.txt", "new c"), TA_OK);
    assert_string_equal(get("a.txt"), "old a");
    assert_string_equal(get("b.txt"), "old b");
    assert_null(get("c.txt"));
    assert_int_equal(temporaries(), 3);
    assert_int_equal(ta_output_commit(s), TA_OK);
    assert_string_equal(ta_output_error(s), "");
    assert_string_equal(get("a.txt"), "new a");
    assert_string_equal(get("b.txt"), "new b");
    assert_string_equal(get("c.txt"), "new c");
    assert_int_equal(temporaries(), 0);
    ta_output_free(s);
}

/* A failure before the renames (a file that cannot be synced, two files of
 * one name, an input as a target, a set freed without a commit) leaves the
 * directory byte for byte as it was, and the first failure is the set's. */
static void test_failure_leaves_directory(void **state)
{
    (void)state;
    put("a.txt", "old a", 0644);
    put("b.txt", "old b", 0600);
    char *before = snapshot();

    fsync_fail_at = 1; /* the second file's close */
    ta_output_set *s = new_set(NULL);
    assert_int_equal(write_one(s, "a.txt", "new a"), TA_OK);
    assert_int_equal(write_one(s, "b.txt", "new b"), TA_ERR_IO);
    expect_error_has(s, "b.txt: Input/output error");
    assert_int_equal(write_one(s, "c.txt", "new c"), TA_ERR_IO); /* refused: the set failed */
    assert_int_equal(ta_output_commit(s), TA_ERR_IO);
    assert_int_equal(ta_output_status(s), TA_ERR_IO);
    assert_int_equal(n_rename, 0);
    ta_output_free(s);
    char *after = snapshot();
    assert_string_equal(after, before);
    free(after);
    fsync_fail_at = -1;

    s = new_set(NULL);
    assert_int_equal(write_one(s, "a.txt", "new a"), TA_OK);
    assert_int_equal(write_one(s, "a.txt", "new a again"), TA_ERR_INPUT);
    expect_error_has(s, "two outputs of this run are named");
    assert_int_equal(ta_output_commit(s), TA_ERR_INPUT);
    ta_output_free(s);
    after = snapshot();
    assert_string_equal(after, before);
    free(after);

    s = new_set(NULL); /* written, never committed */
    assert_int_equal(write_one(s, "a.txt", "new a"), TA_OK);
    assert_int_equal(write_one(s, "d.txt", "new d"), TA_OK);
    ta_output_free(s);
    after = snapshot();
    assert_string_equal(after, before);
    free(after);
    free(before);
}

/* A rename that fails part-way: the files renamed before it are new, the
 * others old, no temporary is left once the set is freed (ta_output.h, the
 * window of the rename phase). */
static void test_rename_failure(void **state)
{
    (void)state;
    put("a.txt", "old a", 0644);
    put("b.txt", "old b", 0644);
    rename_fail_at = 1;
    ta_output_set *s = new_set(NULL);
    assert_int_equal(write_one(s, "a.txt", "new a"), TA_OK);
    assert_int_equal(write_one(s, "b.txt", "new b"), TA_OK);
    assert_int_equal(ta_output_commit(s), TA_ERR_IO);
    expect_error_has(s, "cannot write ");
    ta_output_free(s);
    assert_string_equal(get("a.txt"), "new a");
    assert_string_equal(get("b.txt"), "old b");
    assert_int_equal(temporaries(), 0);
}

static mode_t mode_of(const char *name)
{
    char p[PATH_MAX];
    path_in(p, name);
    struct stat st;
    assert_int_equal(stat(p, &st), 0);
    return st.st_mode & 07777;
}

/* A new file is 0666 & ~umask (the umask when the set was made); a replaced
 * file keeps its mode, whatever the umask. */
static void test_modes(void **state)
{
    (void)state;
    static const mode_t masks[] = {0, 022, 027, 077};
    for (size_t i = 0; i < sizeof masks / sizeof masks[0]; i++) {
        put("kept.txt", "old", 0640);
        chmod(dir, 0755);
        umask(masks[i]);
        ta_output_set *s = new_set(NULL);
        umask(022); /* the set's own umask counts, not the one at open */
        char name[32];
        snprintf(name, sizeof name, "new%zu.txt", i);
        assert_int_equal(write_one(s, name, "new"), TA_OK);
        assert_int_equal(write_one(s, "kept.txt", "new"), TA_OK);
        assert_int_equal(ta_output_commit(s), TA_OK);
        ta_output_free(s);
        assert_int_equal(mode_of(name), 0666 & ~masks[i]);
        assert_int_equal(mode_of("kept.txt"), 0640);
    }
}

/* An input is known by device and inode: no other spelling of it (a hard
 * link, a symbolic link, a "./" path) is replaced or removed. */
static void test_guards_by_identity(void **state)
{
    (void)state;
    put("in.yaml", "input", 0644);
    char in[PATH_MAX], hard[PATH_MAX], soft[PATH_MAX], dotted[PATH_MAX];
    path_in(in, "in.yaml");
    path_in(hard, "hard.yaml");
    path_in(soft, "soft.yaml");
    snprintf(dotted, sizeof dotted, "%s/./in.yaml", dir);
    assert_int_equal(link(in, hard), 0);
    assert_int_equal(symlink("in.yaml", soft), 0);
    struct stat st;
    assert_int_equal(stat(in, &st), 0);
    const char *aliases[] = {in, hard, soft, dotted};
    for (size_t i = 0; i < 4; i++) {
        ta_output_set *s = new_set(NULL);
        assert_int_equal(ta_output_guard(s, "in.yaml", st.st_dev, st.st_ino), TA_OK);
        assert_int_equal(ta_output_check_target(s, aliases[i], false), TA_ERR_INPUT);
        expect_error_has(s, "is the input in.yaml; refusing to replace it");
        ta_output_free(s);
        s = new_set(NULL);
        assert_int_equal(ta_output_guard(s, "in.yaml", st.st_dev, st.st_ino), TA_OK);
        FILE *fp;
        assert_int_equal(ta_output_open(s, aliases[i], &fp), TA_ERR_INPUT);
        assert_null(fp);
        assert_int_equal(ta_output_commit(s), TA_ERR_INPUT);
        ta_output_free(s);
    }
    /* owned names that match an input are kept too */
    ta_output_set *s = new_set(NULL);
    assert_int_equal(ta_output_guard(s, "in.yaml", st.st_dev, st.st_ino), TA_OK);
    assert_int_equal(ta_output_own(s, dir, "", ".yaml", NULL), TA_OK);
    assert_int_equal(write_one(s, "out.yaml", "out"), TA_OK);
    assert_int_equal(ta_output_commit(s), TA_OK);
    ta_output_free(s);
    assert_string_equal(get("in.yaml"), "input");
    assert_string_equal(get("hard.yaml"), "input");
    assert_int_equal(lstat(soft, &st), 0);
    assert_true(S_ISLNK(st.st_mode));
}

/* The checks of a target and of a directory, before any work. */
static void test_checks(void **state)
{
    (void)state;
    char p[PATH_MAX];
    ta_output_set *s = new_set(NULL);
    assert_int_equal(ta_output_check_target(s, dir, false), TA_ERR_IO);
    expect_error_has(s, "Is a directory");
    ta_output_free(s);

    path_in(p, "dangling");
    assert_int_equal(symlink("nowhere/x", p), 0);
    s = new_set(NULL);
    assert_int_equal(ta_output_check_target(s, p, false), TA_ERR_IO);
    expect_error_has(s, "dangling: a symbolic link to nothing");
    ta_output_free(s);

    s = new_set(NULL);
    assert_int_equal(ta_output_check_target(s, "/dev/null", true), TA_ERR_INPUT);
    expect_error_has(s, "needs a regular file");
    ta_output_free(s);
    s = new_set(NULL);
    assert_int_equal(ta_output_check_target(s, "/dev/null", false), TA_OK);
    path_in(p, "new.md");
    assert_int_equal(ta_output_check_target(s, p, true), TA_OK);
    ta_output_free(s);

    path_in(p, "none/x.md");
    s = new_set(NULL);
    assert_int_equal(ta_output_check_target(s, p, false), TA_ERR_IO);
    expect_error_has(s, "cannot write in its directory: No such file or directory");
    ta_output_free(s);

    put("file", "x", 0644);
    path_in(p, "file");
    s = new_set(NULL);
    assert_int_equal(ta_output_check_dir(s, p), TA_ERR_IO);
    expect_error_has(s, "file: Not a directory");
    ta_output_free(s);
    s = new_set(NULL);
    assert_int_equal(ta_output_check_dir(s, dir), TA_OK);
    ta_output_free(s);
}

static int find_log(const char *entry, int from)
{
    for (int i = from; i < n_log; i++)
        if (strcmp(call_log[i], entry) == 0)
            return i;
    return -1;
}

static int find_log_prefix(const char *prefix)
{
    for (int i = 0; i < n_log; i++)
        if (strncmp(call_log[i], prefix, strlen(prefix)) == 0)
            return i;
    return -1;
}

/* The order on disk: each temporary is fsync'd before any rename (its close
 * syncs it), then the renames, then each directory once. */
static void test_fsync_order(void **state)
{
    (void)state;
    const char *real = dir; /* resolved by setup */
    put("a.txt", "old", 0644);
    ta_output_set *s = new_set(NULL);
    assert_int_equal(write_one(s, "a.txt", "new a"), TA_OK);
    assert_int_equal(write_one(s, "b.txt", "new b"), TA_OK);
    assert_int_equal(ta_output_commit(s), TA_OK);
    ta_output_free(s);
    /* fsync a.txt.tmp, fsync b.txt.tmp, rename a, rename b, fsync dir */
    assert_int_equal(n_log, 5);
    char want[PATH_MAX + 16];
    snprintf(want, sizeof want, "fsync %s/a.txt.tmp.", real);
    assert_int_equal(find_log_prefix(want), 0);
    snprintf(want, sizeof want, "fsync %s/b.txt.tmp.", real);
    assert_int_equal(find_log_prefix(want), 1);
    char a[PATH_MAX], b[PATH_MAX];
    path_in(a, "a.txt");
    path_in(b, "b.txt");
    snprintf(want, sizeof want, "rename %s", a);
    assert_int_equal(find_log(want, 0), 2);
    snprintf(want, sizeof want, "rename %s", b);
    assert_int_equal(find_log(want, 0), 3);
    snprintf(want, sizeof want, "fsync %s", real);
    assert_int_equal(find_log(want, 0), 4);

    /* written directly: no temporary, no sync, no rename */
    n_log = 0;
    s = new_set(NULL);
    FILE *fp;
    assert_int_equal(ta_output_open(s, "/dev/null", &fp), TA_OK);
    fputs("x", fp);
    assert_int_equal(ta_output_close(s), TA_OK);
    assert_int_equal(ta_output_commit(s), TA_OK);
    ta_output_free(s);
    assert_int_equal(n_log, 0);
}

/* A symbolic link is followed: its target is replaced, the link stays. */
static void test_symlink_followed(void **state)
{
    (void)state;
    put("target.txt", "old", 0600);
    char link_path[PATH_MAX];
    path_in(link_path, "link.txt");
    assert_int_equal(symlink("target.txt", link_path), 0);
    ta_output_set *s = new_set(NULL);
    assert_int_equal(write_one(s, "link.txt", "new"), TA_OK);
    assert_int_equal(ta_output_commit(s), TA_OK);
    ta_output_free(s);
    struct stat st;
    assert_int_equal(lstat(link_path, &st), 0);
    assert_true(S_ISLNK(st.st_mode));
    assert_string_equal(get("target.txt"), "new");
    assert_int_equal(mode_of("target.txt"), 0600);
}

/* Owned names the set did not write are removed at the commit; others stay. */
static int digits(const char *middle, size_t len)
{
    for (size_t i = 0; i < len; i++)
        if (middle[i] < '0' || middle[i] > '9')
            return 0;
    return len > 0;
}

static void test_owned_stale(void **state)
{
    (void)state;
    put("fig-1.svg", "old 1", 0644);
    put("fig-2.svg", "old 2", 0644);
    put("fig-x.svg", "not a figure", 0644);
    put("other.svg", "other", 0644);
    ta_output_set *s = new_set(NULL);
    assert_int_equal(ta_output_own(s, dir, "fig-", ".svg", digits), TA_OK);
    assert_int_equal(write_one(s, "fig-1.svg", "new 1"), TA_OK);
    assert_string_equal(get("fig-2.svg"), "old 2"); /* only at the commit */
    assert_int_equal(ta_output_commit(s), TA_OK);
    ta_output_free(s);
    assert_string_equal(get("fig-1.svg"), "new 1");
    assert_null(get("fig-2.svg"));
    assert_string_equal(get("fig-x.svg"), "not a figure");
    assert_string_equal(get("other.svg"), "other");
}

/* ta_output_remove_temps (what a signal handler calls) leaves none. */
static void test_remove_temps(void **state)
{
    (void)state;
    ta_output_set *s = new_set(NULL);
    assert_int_equal(write_one(s, "a.txt", "a"), TA_OK);
    assert_int_equal(write_one(s, "b.txt", "b"), TA_OK);
    assert_int_equal(temporaries(), 2);
    ta_output_remove_temps();
    assert_int_equal(temporaries(), 0);
    ta_output_free(s);
    assert_null(get("a.txt"));
}

/* A second set waits for the first one's lock, and says so first. */
static void on_wait(void *ctx, const char *d, const char *lock)
{
    (void)d;
    (void)lock;
    int fd = *(int *)ctx;
    ssize_t w = write(fd, "W", 1);
    (void)w;
}

static void test_lock_waits(void **state)
{
    (void)state;
    /* the child is forked before the lock is taken: a child holding a copy
     * of the locked descriptor would keep the lock itself */
    int to_child[2], from_child[2];
    assert_int_equal(pipe(to_child), 0);
    assert_int_equal(pipe(from_child), 0);
    fflush(NULL);
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        close(to_child[1]);
        close(from_child[0]);
        char go;
        if (read(to_child[0], &go, 1) != 1)
            _exit(4);
        ta_output_hooks hooks = {on_wait, NULL, &from_child[1]};
        ta_output_set *second;
        if (ta_output_create(&hooks, &second, NULL, 0) != TA_OK)
            _exit(3);
        ta_status st = ta_output_lock_dir(second, dir); /* waits until the parent frees its set */
        ssize_t w = write(from_child[1], st == TA_OK ? "L" : "E", 1);
        (void)w;
        ta_output_free(second);
        _exit(0);
    }
    close(to_child[0]);
    close(from_child[1]);
    ta_output_set *first = new_set(NULL);
    assert_int_equal(ta_output_lock_dir(first, dir), TA_OK);
    assert_int_equal(write(to_child[1], "g", 1), 1);
    char c = 0;
    assert_int_equal(read(from_child[0], &c, 1), 1);
    assert_int_equal(c, 'W'); /* told, and still waiting */
    ta_output_free(first);     /* releases the lock */
    assert_int_equal(read(from_child[0], &c, 1), 1);
    assert_int_equal(c, 'L');
    int status;
    assert_int_equal(waitpid(pid, &status, 0), pid);
    assert_true(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    close(to_child[1]);
    close(from_child[0]);
    char lock[PATH_MAX];
    path_in(lock, ".trackaudit.lock");
    assert_int_equal(access(lock, F_OK), 0);
}

/* A stream whose last write fails reports why (close_stdout). */
static void test_close_stream(void **state)
{
    (void)state;
    FILE *fp = fopen("/dev/full", "w");
    if (!fp) {
        /* a machine without /dev/full (a bare container) skips; CI may not */
        const char *ci = getenv("CI");
        print_message("no /dev/full: %s\n", strerror(errno));
        if (ci && strcmp(ci, "true") == 0)
            fail_msg("CI=true: test_close_stream may not be skipped (no /dev/full)");
        skip();
    }
    fputs("x", fp);
    char msg[128];
    assert_int_equal(ta_output_close_stream(fp, msg, sizeof msg), TA_ERR_IO);
    assert_string_equal(msg, strerror(ENOSPC));
    fp = fopen("/dev/null", "w");
    assert_non_null(fp);
    fputs("x", fp);
    assert_int_equal(ta_output_close_stream(fp, msg, sizeof msg), TA_OK);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_set_is_all_or_nothing, setup, teardown),
        cmocka_unit_test_setup_teardown(test_failure_leaves_directory, setup, teardown),
        cmocka_unit_test_setup_teardown(test_rename_failure, setup, teardown),
        cmocka_unit_test_setup_teardown(test_modes, setup, teardown),
        cmocka_unit_test_setup_teardown(test_guards_by_identity, setup, teardown),
        cmocka_unit_test_setup_teardown(test_checks, setup, teardown),
        cmocka_unit_test_setup_teardown(test_fsync_order, setup, teardown),
        cmocka_unit_test_setup_teardown(test_symlink_followed, setup, teardown),
        cmocka_unit_test_setup_teardown(test_owned_stale, setup, teardown),
        cmocka_unit_test_setup_teardown(test_remove_temps, setup, teardown),
        cmocka_unit_test_setup_teardown(test_lock_waits, setup, teardown),
        cmocka_unit_test_setup_teardown(test_close_stream, setup, teardown),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
