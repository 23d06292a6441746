/*
 * yaml_node.c - the context where a YAML file's errors go (every error with
 * its position, sorted into file order at the end, the count capped), and
 * how a value is shown in a message (yaml_node.h).
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "yaml_node.h"

/* ==== context ====================================================================== */

void ta_yf_ctx_init(yf_ctx *c, const char *file, ta_diag_list *diags)
{
    c->file = file ? file : "";
    c->diags = diags;
    c->first = diags->count;
    c->n_errors = 0;
    c->nomem = false;
    c->profiles_anywhere = false;
}

void ta_yf_error(yf_ctx *c, const yf_node *at, const char *path, const char *fmt, ...)
{
    if (c->n_errors++ >= YF_MAX_ERRORS)
        return;
    char msg[1024];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    ta_diag_add(c->diags, c->file, at ? at->line : 0, at ? at->col : 0, path ? path : "", "%s", msg);
}

/* Where a diagnostic sorts: its own line and column, or, for one of another
 * file (a profile CSV's, added right after the track's line that reads it),
 * that line's place and then its order in the group ("errors follow"). */
typedef struct {
    int line, col;
    size_t sub;
} sort_key;

static int before(const sort_key *a, const sort_key *b)
{
    return a->line < b->line || (a->line == b->line && (a->col < b->col || (a->col == b->col && a->sub < b->sub)));
}

void ta_yf_ctx_finish(yf_ctx *c)
{
    ta_diag *d = c->diags->items;
    size_t n = c->diags->count - c->first;
    sort_key *k = n ? malloc(n * sizeof *k) : NULL;
    if (k) { /* out of memory: left in the order found */
        sort_key anchor = {0, 0, 0};
        for (size_t i = 0; i < n; i++) {
            const ta_diag *x = &d[c->first + i];
            if (!x->file || strcmp(x->file, c->file) == 0) {
                anchor = (sort_key){x->line, x->col, 0};
                k[i] = anchor;
            } else {
                anchor.sub++;
                k[i] = anchor;
            }
        }
        /* insertion sort: stable, and a file's own items are at most YF_MAX_ERRORS */
        for (size_t i = 1; i < n; i++) {
            ta_diag x = d[c->first + i];
            sort_key kx = k[i];
            size_t j = i;
            while (j > 0 && before(&kx, &k[j - 1])) {
                d[c->first + j] = d[c->first + j - 1];
                k[j] = k[j - 1];
                j--;
            }
            d[c->first + j] = x;
            k[j] = kx;
        }
        free(k);
    }
    if (c->n_errors > YF_MAX_ERRORS)
        ta_diag_add(c->diags, c->file, 0, 0, "", "%zu more errors not shown",
                    c->n_errors - YF_MAX_ERRORS);
}

/* ==== showing values ==================================================================== */

/* Printable copy of at most YF_SHOW_MAX bytes of s, cut on a UTF-8 boundary. */
void ta_yf_show_text(char *out, size_t size, const char *s, size_t len)
{
    /* each byte takes at most 2 characters, plus "..." and the NUL */
    size_t max = (size - 4) / 2 < YF_SHOW_MAX ? (size - 4) / 2 : YF_SHOW_MAX, o = 0;
    size_t n = len;
    bool cut = false;
    if (n > max) {
        n = max;
        while (n > 0 && ((unsigned char)s[n] & 0xC0) == 0x80)
            n--;
        cut = true;
    }
    for (size_t i = 0; i < n; i++) {
        unsigned char ch = (unsigned char)s[i];
        if (ch == '\n' || ch == '\t') {
            out[o++] = '\\';
            out[o++] = ch == '\n' ? 'n' : 't';
        } else {
            out[o++] = (ch < 0x20 || ch == 0x7f) ? '?' : (char)ch;
        }
    }
    if (cut) {
        memcpy(out + o, "...", 3);
        o += 3;
    }
    out[o] = '\0';
}

const char *ta_yf_kind_name(const yf_node *n)
{
    return n->kind == YF_MAP ? "a mapping" : n->kind == YF_SEQ ? "a sequence" : "a scalar";
}

void ta_yf_show(char *out, size_t size, const yf_node *n)
{
    if (n->kind != YF_SCALAR) {
        snprintf(out, size, "%s", ta_yf_kind_name(n));
    } else if (!n->plain) {
        char s[YF_SHOW_BUF + 16];
        ta_yf_show_text(s, sizeof s, n->text, n->len);
        snprintf(out, size, "string \"%s\"", s);
    } else if (n->len == 0) {
        snprintf(out, size, "an empty value");
    } else {
        ta_yf_show_text(out, size, n->text, n->len);
    }
}
