/*
 * test_files.h - what the tests that read files share: a whole file into
 * memory, file-name endings, and the check of a list of diagnostics against
 * an .expect file.
 */
#ifndef TEST_FILES_H
#define TEST_FILES_H

#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ta_status.h"
#include "test_util.h"

/* The whole file, NUL-terminated (its length in *len), or NULL. */
static inline char *slurp(const char *path, size_t *len)
{
    *len = 0;
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    size_t cap = 4096, n = 0, got;
    char *buf = malloc(cap + 1);
    while (buf && (got = fread(buf + n, 1, cap - n, f)) > 0) {
        n += got;
        if (n == cap) {
            char *b = realloc(buf, 2 * cap + 1);
            if (!b) {
                free(buf);
                buf = NULL;
                break;
            }
            buf = b;
            cap *= 2;
        }
    }
    fclose(f);
    if (buf)
        buf[n] = '\0';
    *len = n;
    return buf;
}

static inline bool ends_with(const char *s, const char *suffix)
{
    size_t n = strlen(s), k = strlen(suffix);
    return n >= k && !strcmp(s + n - k, suffix);
}

/* One diagnostic as the command line prints it (without the newline), malloc'd. */
static inline char *diag_line(const ta_diag *d)
{
    char *text = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    if (!f)
        return NULL;
    ta_diag_print(f, d);
    fclose(f);
    if (text && len && text[len - 1] == '\n')
        text[len - 1] = '\0';
    return text;
}

/* Every diagnostic of d as the command line prints them, malloc'd. */
static inline char *render(const ta_diag_list *d)
{
    char *text = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    assert_non_null(f);
    ta_diag_print_all(f, d);
    fclose(f);
    return text;
}

/* Check the diagnostics d of input `name` against the .expect file at path:
 * every line of it that is not empty or a '#' comment must occur in a
 * diagnostic of its own, and no diagnostic may be left over (so an extra
 * error fails too).  Returns the number of failures, printed with every
 * diagnostic.  A missing file is a failure when required, else the check is
 * skipped (0). */
static inline int check_expect(const char *name, const char *path, const ta_diag_list *d, bool required)
{
    size_t elen;
    char *expect = slurp(path, &elen);
    if (!expect) {
        if (required)
            print_error("%s: missing %s\n", name, path);
        return required ? 1 : 0;
    }
    char **lines = calloc(d->count ? d->count : 1, sizeof *lines);
    bool *used = calloc(d->count ? d->count : 1, sizeof *used);
    assert_true(lines && used);
    for (size_t k = 0; k < d->count; k++)
        lines[k] = diag_line(&d->items[k]);
    int failures = 0, n_expected = 0;
    for (char *want = strtok(expect, "\n"); want; want = strtok(NULL, "\n")) {
        if (!*want || *want == '#')
            continue;
        n_expected++;
        size_t k = 0;
        while (k < d->count && (used[k] || !lines[k] || !strstr(lines[k], want)))
            k++;
        if (k < d->count) {
            used[k] = true;
        } else {
            print_error("%s: expected a diagnostic containing\n    %s\n", name, want);
            failures++;
        }
    }
    for (size_t k = 0; k < d->count; k++)
        if (!used[k]) {
            print_error("%s: unexpected diagnostic\n    %s\n", name, lines[k] ? lines[k] : "?");
            failures++;
        }
    if (n_expected == 0) {
        print_error("%s: %s lists nothing\n", name, path);
        failures++;
    }
    if (failures) {
        print_error("%s: the diagnostics were:\n", name);
        for (size_t k = 0; k < d->count; k++)
            print_error("    %s\n", lines[k] ? lines[k] : "?");
    }
    for (size_t k = 0; k < d->count; k++)
        free(lines[k]);
    free(lines);
    free(used);
    free(expect);
    return failures;
}

#endif
