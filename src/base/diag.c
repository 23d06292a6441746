/*
 * diag.c - the diagnostic list and its compiler-style rendering.
 *
 *   file:line:col: error: path: message
 *
 * Out of memory must never lose the fact that something went wrong, so the list
 * always keeps one spare slot (or falls back to a static one) for a final
 * "out of memory" entry whose strings are static and never freed.
 */
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "ta_status.h"
#include "ta_text.h"

static char oom_text[] = "out of memory while recording diagnostics";
static char empty_text[] = "";
static ta_diag oom_slot[1];   /* used when not even the first slot can be allocated */

static int is_oom(const ta_diag *d)
{
    return d->message == oom_text;
}

static void free_one(ta_diag *d)
{
    if (is_oom(d))
        return;
    free(d->file);
    free(d->path);
    free(d->message);
}

void ta_diag_init(ta_diag_list *l)
{
    l->items = NULL;
    l->count = 0;
    l->cap = 0;
}

void ta_diag_free(ta_diag_list *l)
{
    if (!l)
        return;
    for (size_t i = 0; i < l->count; i++)
        free_one(&l->items[i]);
    if (l->items != oom_slot)
        free(l->items);
    ta_diag_init(l);
}

static char *dup_or_empty(const char *s)
{
    s = s ? s : "";
    size_t n = strlen(s) + 1;
    char *p = malloc(n);
    if (p)
        memcpy(p, s, n);
    return p;
}

static char *vformat(const char *fmt, va_list ap)
{
    va_list ap2;
    va_copy(ap2, ap);
    int n = vsnprintf(NULL, 0, fmt, ap2);
    va_end(ap2);
    if (n < 0)
        return dup_or_empty("(unformattable message)");
    char *p = malloc((size_t)n + 1);
    if (p)
        vsnprintf(p, (size_t)n + 1, fmt, ap);
    return p;
}

/* Put the static out-of-memory entry in slot `i` (which must exist). */
static void set_oom(ta_diag_list *l, size_t i)
{
    ta_diag *d = &l->items[i];
    d->file = empty_text;
    d->line = 0;
    d->col = 0;
    d->path = empty_text;
    d->message = oom_text;
    l->count = i + 1;
}

void ta_diag_add(ta_diag_list *l, const char *file, int line, int col, const char *path,
                 const char *fmt, ...)
{
    if (!l)
        return;
    if (l->count > 0 && is_oom(&l->items[l->count - 1]))
        return;   /* nothing after the out-of-memory entry */

    /* keep one spare slot after the new item for a possible OOM entry */
    if (l->count + 2 > l->cap) {
        size_t cap = l->cap < 8 ? 8 : l->cap * 2;
        ta_diag *items = l->items == oom_slot ? NULL : l->items;
        ta_diag *p = realloc(items, cap * sizeof *p);
        if (!p) {
            if (l->cap == 0) {
                l->items = oom_slot;
                l->cap = 1;
            }
            set_oom(l, l->count);
            return;
        }
        l->items = p;
        l->cap = cap;
    }

    va_list ap;
    va_start(ap, fmt);
    char *msg = vformat(fmt, ap);
    va_end(ap);
    char *f = dup_or_empty(file);
    char *pa = dup_or_empty(path);
    if (!msg || !f || !pa) {
        free(msg);
        free(f);
        free(pa);
        set_oom(l, l->count);
        return;
    }
    ta_diag *d = &l->items[l->count++];
    d->file = f;
    d->line = line > 0 ? line : 0;
    d->col = line > 0 && col > 0 ? col : 0;
    d->path = pa;
    d->message = msg;
}

void ta_diag_print(FILE *out, const ta_diag *d)
{
    /* file names, paths and messages quote the input: escaped for the terminal */
    const char *file = d->file ? d->file : "";
    if (*file) {
        ta_text_write(out, file);
        if (d->line > 0) {
            fprintf(out, ":%d", d->line);
            if (d->col > 0)
                fprintf(out, ":%d", d->col);
        }
        fputs(": ", out);
    } else if (d->line > 0) {
        fprintf(out, "%d:", d->line);
        if (d->col > 0)
            fprintf(out, "%d:", d->col);
        fputc(' ', out);
    }
    fputs("error: ", out);
    if (d->path && *d->path) {
        ta_text_write(out, d->path);
        fputs(": ", out);
    }
    ta_text_write(out, d->message ? d->message : "");
    fputc('\n', out);
}

void ta_diag_print_text(FILE *out, const char *s)
{
    ta_text_write(out, s);
}

void ta_diag_print_all(FILE *out, const ta_diag_list *l)
{
    if (!l)
        return;
    for (size_t i = 0; i < l->count; i++)
        ta_diag_print(out, &l->items[i]);
}
