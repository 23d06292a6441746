/*
 * yaml_tree.c - the libfyaml quarantine: YAML text to a position-annotated
 * tree (yf_node), and the pre-screens for libfyaml 0.7.12's bugs.  The only
 * file that includes libfyaml.h.
 *
 * Why events and not libfyaml's document tree: the 0.7 public API gives no start
 * mark for mapping and sequence nodes, and messages such as "missing required
 * key" must point at the mapping.  Events carry marks for every node.
 *
 * libfyaml writes its own diagnostics to stderr by default.  The library must
 * never print, so the parser gets a private fy_diag whose output callback
 * discards text and which collects errors; those become ta_diag entries.
 */
#include <ctype.h>
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <libfyaml.h>

#include "ta_model.h"
#include "yaml_tree.h"

#define MAX_DEPTH 64       /* nesting deeper than this is not a track file */

/* ==== parsing ======================================================================= */

void ta_yf_free(yf_node *n)
{
    if (!n)
        return;
    for (size_t i = 0; i < n->n_kids; i++)
        ta_yf_free(n->kids[i]);   /* depth is bounded by MAX_DEPTH */
    free(n->kids);
    free(n->text);
    free(n);
}

static yf_node *new_node(yf_kind kind, const struct fy_mark *m, const char *text, size_t len)
{
    yf_node *n = calloc(1, sizeof *n);
    if (!n)
        return NULL;
    n->kind = kind;
    n->line = m ? m->line + 1 : 0;
    n->col = m ? m->column + 1 : 0;
    n->text = malloc(len + 1);
    if (!n->text) {
        free(n);
        return NULL;
    }
    if (len)
        memcpy(n->text, text, len);
    n->text[len] = '\0';
    n->len = len;
    return n;
}

static bool add_kid(yf_node *parent, yf_node *kid)
{
    if (parent->n_kids == parent->cap) {
        size_t cap = parent->cap ? parent->cap * 2 : 4;
        yf_node **k = realloc(parent->kids, cap * sizeof *k);
        if (!k)
            return false;
        parent->kids = k;
        parent->cap = cap;
    }
    parent->kids[parent->n_kids++] = kid;
    return true;
}

static void discard_output(struct fy_diag *diag, void *user, const char *buf, size_t len)
{
    (void)diag;
    (void)user;
    (void)buf;
    (void)len;
}


static void show_token(char *out, size_t size, struct fy_token *t)
{
    size_t len = 0;
    const char *s = t ? fy_token_get_text(t, &len) : NULL;
    ta_yf_show_text(out, size, s ? s : "", s ? len : 0);
}


/* The content of a single-quoted scalar (the text between the quotes, src[0..n))
 * with '' unescaped and line breaks folded (YAML 1.2, 7.3.2), into out (n + 1
 * bytes).  Returns the length.  Done here, not by fy_token_get_text: libfyaml
 * 0.7.12 leaks a buffer on five or more consecutive '' escapes and also drops
 * characters after them (found by tests/fuzz/fuzz_rules; tests/data/regress/),
 * and it reads CR LF as two line breaks. */
static size_t single_quoted_text(const char *src, size_t n, char *out)
{
    size_t o = 0, line_o = 0;   /* line_o: where the current line's text starts in out */
    size_t i = 0;
    while (i < n) {
        char ch = src[i];
        if (ch == '\'' && i + 1 < n && src[i + 1] == '\'') {
            out[o++] = '\'';
            i += 2;
        } else if (ch == '\n' || ch == '\r') {
            while (o > line_o && (out[o - 1] == ' ' || out[o - 1] == '\t'))
                o--;            /* trailing white space of a line is not content */
            int breaks = 0;
            while (i < n && (src[i] == '\n' || src[i] == '\r')) {
                i += (src[i] == '\r' && i + 1 < n && src[i + 1] == '\n') ? 2 : 1;
                breaks++;
                while (i < n && (src[i] == ' ' || src[i] == '\t'))
                    i++;        /* nor is leading white space of the next */
            }
            if (breaks == 1)
                out[o++] = ' ';
            else
                for (int k = 1; k < breaks; k++)
                    out[o++] = '\n';
            line_o = o;
        } else {
            out[o++] = ch;
            i++;
        }
    }
    out[o] = '\0';
    return o;
}

/* What the event parser builds into: the root and the open collections. */
typedef struct {
    yf_ctx *c;
    const char *buf;        /* the input, to place quoted scalars */
    size_t len;
    yf_node *root;
    yf_node *stack[MAX_DEPTH];
    int depth;
    int docs;
} builder;

/* Attach a new node; push it when it is a collection.  false: stop parsing. */
static bool attach(builder *b, yf_node *n, ta_status *st)
{
    if (!n) {
        *st = TA_ERR_NOMEM;
        return false;
    }
    if (b->depth == 0) {
        if (b->root) {          /* cannot happen with one document; be safe */
            ta_yf_free(n);
            return true;
        }
        b->root = n;
    } else {
        yf_node *parent = b->stack[b->depth - 1];
        if (n->line == 0) {
            /* an empty value has no mark of its own: point at its key (or its sequence) */
            const yf_node *near = parent->kind == YF_MAP && parent->n_kids % 2 == 1
                                         ? parent->kids[parent->n_kids - 1] : parent;
            n->line = near->line;
            n->col = near->col;
        }
        if (!add_kid(parent, n)) {
            ta_yf_free(n);
            *st = TA_ERR_NOMEM;
            return false;
        }
    }
    if (n->kind != YF_SCALAR) {
        if (b->depth == MAX_DEPTH) {
            ta_yf_error(b->c, n, "", "nesting deeper than %d levels", MAX_DEPTH);
            *st = TA_ERR_INPUT;
            return false;
        }
        b->stack[b->depth++] = n;
    }
    return true;
}

/* Tags are refused, and anchors like aliases (tracks/README.md): a lone "&x"
 * would otherwise pass unnoticed.  what: "tags", sigil: how the token is written. */
static void refuse_token(builder *b, struct fy_token *tok, const struct fy_mark *m, const char *what,
                         const char *sigil, const char *advice)
{
    if (!tok)
        return;
    char s[YF_SHOW_BUF + 16];
    show_token(s, sizeof s, tok);
    const struct fy_mark *tm = fy_token_start_mark(tok); /* the token itself, else its node */
    if (tm)
        m = tm;
    yf_node at = { .line = m ? m->line + 1 : 0, .col = m ? m->column + 1 : 0 };
    /* libfyaml's anchor token starts after its '&': point at the '&' */
    if (tm && *sigil && tm->input_pos > 0 && tm->input_pos <= b->len && b->buf[tm->input_pos - 1] == *sigil &&
        at.col > 1)
        at.col--;
    ta_yf_error(b->c, &at, "", "YAML %s are not supported (got '%s%s')%s", what, sigil, s, advice);
}

static void check_tag(builder *b, struct fy_token *tag, const struct fy_mark *m)
{
    refuse_token(b, tag, m, "tags", "", "");
}

static void check_anchor(builder *b, struct fy_token *anchor, const struct fy_mark *m)
{
    refuse_token(b, anchor, m, "anchors", "&", "; write the value out");
}

/* One event; false: stop. */
static bool on_event(builder *b, struct fy_event *ev, ta_status *st)
{
    const struct fy_mark *m = fy_event_start_mark(ev);
    switch (ev->type) {
    case FYET_DOCUMENT_START:
        if (++b->docs > 1) {
            yf_node at = { .line = m ? m->line + 1 : 0, .col = m ? m->column + 1 : 0 };
            ta_yf_error(b->c, &at, "", "only one YAML document is allowed per file");
            *st = TA_ERR_INPUT;
            return false;
        }
        return true;
    case FYET_MAPPING_START:
        check_tag(b, ev->mapping_start.tag, m);
        check_anchor(b, ev->mapping_start.anchor, m);
        return attach(b, new_node(YF_MAP, m, "", 0), st);
    case FYET_SEQUENCE_START:
        check_tag(b, ev->sequence_start.tag, m);
        check_anchor(b, ev->sequence_start.anchor, m);
        return attach(b, new_node(YF_SEQ, m, "", 0), st);
    case FYET_MAPPING_END:
    case FYET_SEQUENCE_END:
        if (b->depth > 0)
            b->depth--;
        return true;
    case FYET_SCALAR: {
        check_tag(b, ev->scalar.tag, m);
        check_anchor(b, ev->scalar.anchor, m);
        enum fy_scalar_style style = fy_token_scalar_style(ev->scalar.value);
        const struct fy_mark *ts = fy_token_start_mark(ev->scalar.value);
        const struct fy_mark *te = fy_token_end_mark(ev->scalar.value);
        yf_node *n;
        if (style == FYSS_SINGLE_QUOTED && ts && te && ts->input_pos <= te->input_pos &&
            te->input_pos <= b->len) {
            size_t raw = te->input_pos - ts->input_pos;
            char *text = malloc(raw + 1);
            n = text ? new_node(YF_SCALAR, m, text,
                                single_quoted_text(b->buf + ts->input_pos, raw, text)) : NULL;
            free(text);
        } else {
            size_t len = 0;
            const char *text = fy_token_get_text(ev->scalar.value, &len);
            if (!text) {
                text = "";
                len = 0;
            }
            n = new_node(YF_SCALAR, m, text, len);
        }
        if (n) {
            n->plain = style == FYSS_PLAIN || style == FYSS_ANY;
            /* libfyaml marks a quoted scalar at its first character inside the
             * quotes; the node starts at the quote */
            char q = style == FYSS_DOUBLE_QUOTED ? '"' : style == FYSS_SINGLE_QUOTED ? '\'' : 0;
            if (q && m && m->input_pos > 0 && m->input_pos <= b->len && b->buf[m->input_pos - 1] == q &&
                n->col > 1)
                n->col--;
        }
        return attach(b, n, st);
    }
    case FYET_ALIAS: {
        char s[YF_SHOW_BUF + 16];
        show_token(s, sizeof s, ev->alias.anchor);
        yf_node *n = new_node(YF_SCALAR, m, "", 0);
        if (n) {
            n->reported = true;
            n->plain = true;
            ta_yf_error(b->c, n, "", "YAML aliases are not supported (got '*%s'); write the value out", s);
        }
        return attach(b, n, st);
    }
    default:
        return true;
    }
}

/* Length of the well-formed UTF-8 sequence at p (RFC 3629: no overlong forms, no
 * surrogates, nothing above U+10FFFF) with its code point in *cp, or 0 if it is
 * not one. */
static size_t utf8_decode(const unsigned char *p, size_t left, unsigned long *cp)
{
    unsigned char b = p[0];
    size_t n;
    unsigned lo = 0x80, hi = 0xBF;  /* allowed range of the second byte */
    if (b < 0x80) {
        *cp = b;
        return 1;
    }
    if (b >= 0xC2 && b <= 0xDF) {
        n = 2;
        *cp = b & 0x1Fu;
    } else if (b >= 0xE0 && b <= 0xEF) {
        n = 3;
        *cp = b & 0x0Fu;
        if (b == 0xE0)
            lo = 0xA0;
        else if (b == 0xED)
            hi = 0x9F;
    } else if (b >= 0xF0 && b <= 0xF4) {
        n = 4;
        *cp = b & 0x07u;
        if (b == 0xF0)
            lo = 0x90;
        else if (b == 0xF4)
            hi = 0x8F;
    } else
        return 0;
    if (left < n || p[1] < lo || p[1] > hi)
        return 0;
    for (size_t i = 1; i < n; i++) {
        if (p[i] < 0x80 || p[i] > 0xBF)
            return 0;
        *cp = (*cp << 6) | (p[i] & 0x3Fu);
    }
    return n;
}

/* YAML 1.2 c-printable: tab, line feed, carriage return, and the printable
 * characters (no C0 or C1 controls but NEL, no U+FFFE/U+FFFF). */
static bool yaml_printable(unsigned long cp)
{
    return cp == 0x09 || cp == 0x0A || cp == 0x0D || (cp >= 0x20 && cp <= 0x7E) || cp == 0x85 ||
           (cp >= 0xA0 && cp <= 0xD7FF) || (cp >= 0xE000 && cp <= 0xFFFD) || (cp >= 0x10000 && cp <= 0x10FFFF);
}

/* Is there an explicit-key indicator: '?' followed by a blank or the end, first
 * on its line or after other indicators ("- ? a", "a: ? b")?  Explicit keys are
 * refused before libfyaml sees them: 0.7.12 frees memory twice when a tab
 * before a block indicator follows a ':' inside one ("? a:\t- b", found by
 * tests/fuzz/fuzz_rules; tests/data/regress/).  Flow collections ({? a: b}) do
 * not reach that code and are left alone.  A line of prose that starts with
 * "? " inside a multi-line string is refused too; quote the string on one line. */
static bool find_explicit_key(const char *buf, size_t len, int *line_out, int *col_out)
{
    int line = 1, col = 1;
    char prev = '\n';     /* last non-blank character on this line ('\n': none yet) */
    bool blank_since = true; /* a blank since prev */
    for (size_t i = 0; i < len; i++) {
        char ch = buf[i];
        if (ch == '\n' || ch == '\r') {
            prev = '\n';
            blank_since = true;
            if (ch == '\n') {
                line++;
                col = 1;
            }
            continue;
        }
        if (ch == ' ' || ch == '\t') {
            blank_since = true;
        } else {
            bool next_blank = i + 1 == len || buf[i + 1] == ' ' || buf[i + 1] == '\t' || buf[i + 1] == '\n' ||
                              buf[i + 1] == '\r';
            bool at_indicator = prev == '\n' || (blank_since && (prev == '-' || prev == '?' || prev == ':'));
            if (ch == '?' && next_blank && at_indicator) {
                *line_out = line;
                *col_out = col;
                return true;
            }
            prev = ch;
            blank_since = false;
        }
        col++;
    }
    return false;
}

/* The text must be UTF-8 and every character one YAML allows.  Checked before
 * libfyaml sees the text: 0.7.12 loops forever on a malformed sequence in a
 * reserved directive ("%\xff") and crashes in fy_parser_destroy after a NUL
 * byte in a complex key ("? S:\t\0"); both found by tests/fuzz/, both in
 * tests/data/regress/. */
static bool check_text(yf_ctx *c, const char *buf, size_t len)
{
    const unsigned char *p = (const unsigned char *)buf;
    int line = 1, col = 1;
    for (size_t i = 0; i < len;) {
        unsigned long cp = 0;
        size_t n = utf8_decode(p + i, len - i, &cp);
        yf_node at = { .line = line, .col = col };
        if (n == 0) {
            ta_yf_error(c, &at, "", "not valid UTF-8 (byte 0x%02X); save the file as UTF-8", p[i]);
            return false;
        }
        if (!yaml_printable(cp)) {
            ta_yf_error(c, &at, "", "control character U+%04lX is not allowed in YAML (only printable "
                        "characters, tabs and line breaks)", cp);
            return false;
        }
        if (p[i] == '\n') {
            line++;
            col = 1;
        } else
            col++;
        i += n;
    }
    int kl, kc;
    if (find_explicit_key(buf, len, &kl, &kc)) {
        yf_node at = { .line = kl, .col = kc };
        ta_yf_error(c, &at, "", "explicit keys ('? ') are not supported; write 'key: value'");
        return false;
    }
    return true;
}

ta_status ta_yf_parse(yf_ctx *c, const char *buf, size_t len, yf_node **root)
{
    *root = NULL;
    if (len > TA_MAX_FILE_BYTES) {
        ta_yf_error(c, NULL, "", "file is too large (%zu bytes; the limit is %u bytes)", len,
                    TA_MAX_FILE_BYTES);
        return TA_ERR_INPUT;
    }
    if (!check_text(c, buf, len))
        return TA_ERR_INPUT;

    struct fy_diag_cfg dcfg;
    fy_diag_cfg_default(&dcfg);
    dcfg.fp = NULL;                 /* never stderr */
    dcfg.output_fn = discard_output;
    dcfg.user = NULL;
    dcfg.colorize = false;
    struct fy_diag *diag = fy_diag_create(&dcfg);
    if (!diag) {
        c->nomem = true;
        ta_yf_error(c, NULL, "", "out of memory creating the YAML parser");
        return TA_ERR_NOMEM;
    }
    fy_diag_set_collect_errors(diag, true);

    struct fy_parse_cfg pcfg;
    memset(&pcfg, 0, sizeof pcfg);
    pcfg.flags = FYPCF_QUIET;
    pcfg.diag = diag;
    struct fy_parser *fyp = fy_parser_create(&pcfg);
    if (!fyp || (len > 0 && fy_parser_set_string(fyp, buf, len) != 0)) {
        if (fyp)
            fy_parser_destroy(fyp);
        fy_diag_destroy(diag);
        c->nomem = true;
        ta_yf_error(c, NULL, "", "out of memory creating the YAML parser");
        return TA_ERR_NOMEM;
    }

    builder b = { .c = c, .buf = buf, .len = len };
    ta_status st = TA_OK;
    struct fy_event *ev;
    size_t errors_before = c->n_errors;
    while (len > 0 && (ev = fy_parser_parse(fyp)) != NULL) {
        bool go = on_event(&b, ev, &st);
        fy_parser_event_free(fyp, ev);
        if (!go)
            break;
    }
    if (st == TA_OK && len > 0 && fy_parser_get_stream_error(fyp)) {
        st = TA_ERR_INPUT;
        void *it = NULL;
        struct fy_diag_error *e;
        bool any = false;
        while ((e = fy_diag_errors_iterate(diag, &it)) != NULL) {
            if (e->type < FYET_ERROR)
                continue;
            yf_node at = { .line = e->line, .col = e->column };
            ta_yf_error(c, &at, "", "invalid YAML: %s", e->msg ? e->msg : "syntax error");
            any = true;
        }
        if (!any) {
            /* libfyaml gives no message for an unsupported %YAML version: find it */
            int line = 1;
            const char *p = buf, *end = buf + len;
            while (p < end && !(end - p >= 5 && strncmp(p, "%YAML", 5) == 0 && (p == buf || p[-1] == '\n'))) {
                if (*p == '\n')
                    line++;
                p++;
            }
            if (p < end) {
                const char *v = p + 5, *ve = v;
                while (v < end && (*v == ' ' || *v == '\t'))
                    v++;
                ve = v;
                while (ve < end && ve - v < 16 && *ve != '\n' && *ve != '\r' && *ve != ' ')
                    ve++;
                yf_node at = { .line = line, .col = 1 };
                ta_yf_error(c, &at, "", "invalid YAML: unsupported YAML version '%.*s' in the %%YAML directive "
                            "(1.1 and 1.2 are read)", (int)(ve - v), v);
            } else {
                ta_yf_error(c, NULL, "", "invalid YAML");
            }
        }
    }
    fy_parser_destroy(fyp);
    fy_diag_destroy(diag);

    if (st == TA_ERR_NOMEM) {
        c->nomem = true;
        ta_yf_error(c, NULL, "", "out of memory parsing YAML");
    }
    if (st == TA_OK && c->n_errors > errors_before)
        st = TA_ERR_INPUT;   /* tags, aliases */
    if (st != TA_OK) {
        ta_yf_free(b.root);
        return st;
    }
    yf_node *r = b.root;
    if (!r || (r->kind == YF_SCALAR && r->plain && r->len == 0)) {
        ta_yf_free(r);
        ta_yf_error(c, NULL, "", "file is empty (expected a mapping of keys to values)");
        return TA_ERR_INPUT;
    }
    if (r->kind != YF_MAP) {
        /* its kind and size only, never its text: a file that is not YAML at all
         * (a track symlinked to /etc/passwd) parses as one plain scalar, and
         * its first bytes must not reach the terminal or a log */
        char got[96];
        if (r->kind == YF_SCALAR)
            snprintf(got, sizeof got, "text of %zu bytes, not shown: is it a YAML file?", r->len);
        else
            snprintf(got, sizeof got, "a sequence");
        ta_yf_error(c, r, "", "the top level must be a mapping of keys to values (got %s)", got);
        ta_yf_free(r);
        return TA_ERR_INPUT;
    }
    *root = r;
    return TA_OK;
}

