/*
 * yaml_fields.c - format-neutral access to a parsed input file: reading a
 * file, JSON-pointer paths, mappings with their allowed keys ("did you
 * mean"), typed values checked against their ranges, and the loaders' two
 * entry points.  The tree and the context where errors go are the layer
 * below (yaml_node.c); the tree is built by yaml_tree.c, the only file that
 * knows libfyaml.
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

#include "ta_input.h"
#include "yaml_fields.h"

#define MAX_KEYS 32        /* per mapping kind; the loaders use at most ~10 */

/* ==== reading ======================================================================= */

/* Read a whole file (at most TA_MAX_FILE_BYTES).  TA_ERR_IO or TA_ERR_INPUT with a
 * diagnostic on failure. */
static ta_status yf_read_file(yf_ctx *c, const char *path, char **buf, size_t *len)
{
    *buf = NULL;
    *len = 0;
    int fd = open(path, O_RDONLY | O_NOCTTY);
    if (fd < 0) {
        ta_yf_error(c, NULL, "", "cannot open: %s", strerror(errno));
        return TA_ERR_IO;
    }
    char msg[256];
    ta_status st = ta_input_read_fd(fd, buf, len, msg, sizeof msg); /* the one reader (ta_input.h) */
    close(fd);
    if (st != TA_OK)
        ta_yf_error(c, NULL, "", "%s", msg);
    return st;
}

/* ==== paths ========================================================================== */

void ta_yf_path_key(char *out, const char *parent, const char *key)
{
    snprintf(out, YF_PATH_MAX, "%s/%s", parent, key);
}

void ta_yf_path_index(char *out, const char *parent, size_t index)
{
    snprintf(out, YF_PATH_MAX, "%s/%zu", parent, index);
}

/* ==== mappings ======================================================================== */

static bool key_is(const yf_node *k, const char *name)
{
    return k->kind == YF_SCALAR && k->len == strlen(name) && memcmp(k->text, name, k->len) == 0;
}

const yf_node *ta_yf_get(const yf_node *map, const char *key)
{
    if (!map || map->kind != YF_MAP)
        return NULL;
    for (size_t i = 0; i + 1 < map->n_kids; i += 2)
        if (key_is(map->kids[i], key))
            return map->kids[i + 1];
    return NULL;
}

bool ta_yf_check_map(yf_ctx *c, const yf_node *node, const char *path,
                     const yf_key *keys, size_t n_keys)
{
    if (!node || node->reported)
        return false;
    if (node->kind != YF_MAP) {
        char got[YF_SHOW_BUF + 16];
        ta_yf_show(got, sizeof got, node);
        ta_yf_error(c, node, path, "must be a mapping (got %s)", got);
        return false;
    }
    const yf_node *seen[MAX_KEYS] = { 0 };
    const char *names[MAX_KEYS];
    if (n_keys > MAX_KEYS)
        n_keys = MAX_KEYS;
    for (size_t i = 0; i < n_keys; i++)
        names[i] = keys[i].name;

    for (size_t i = 0; i + 1 < node->n_kids; i += 2) {
        const yf_node *k = node->kids[i];
        if (k->reported)
            continue;
        if (k->kind != YF_SCALAR) {
            ta_yf_error(c, k, path, "keys must be scalars (got %s)", ta_yf_kind_name(k));
            continue;
        }
        size_t idx = n_keys;
        for (size_t j = 0; j < n_keys; j++)
            if (key_is(k, keys[j].name))
                idx = j;
        char shown[YF_SHOW_BUF + 16];
        ta_yf_show_text(shown, sizeof shown, k->text, k->len);
        if (idx == n_keys) {
            const char *hint = memchr(k->text, '\0', k->len) ? NULL : ta_suggest(k->text, names, n_keys);
            if (hint) {
                ta_yf_error(c, k, path, "unknown key '%s'; did you mean '%s'?", shown, hint);
            } else {
                char allowed[512];
                size_t o = 0;
                allowed[0] = '\0';
                for (size_t j = 0; j < n_keys && o < sizeof allowed; j++)
                    o += (size_t)snprintf(allowed + o, sizeof allowed - o, "%s%s", j ? ", " : "", names[j]);
                ta_yf_error(c, k, path, "unknown key '%s' (allowed keys: %s)", shown, allowed);
            }
        } else if (seen[idx]) {
            if (seen[idx]->line == k->line)
                ta_yf_error(c, k, path, "duplicate key '%s' (first given at line %d, column %d)", shown,
                            seen[idx]->line, seen[idx]->col);
            else
                ta_yf_error(c, k, path, "duplicate key '%s' (first given at line %d)", shown, seen[idx]->line);
        } else {
            seen[idx] = k;
        }
    }
    for (size_t j = 0; j < n_keys; j++)
        if (keys[j].required && !seen[j])
            ta_yf_error(c, node, path, "missing required key '%s'", keys[j].name);
    return true;
}

/* ==== typed values ===================================================================== */

static void fmt_num(char *out, size_t size, double v)
{
    snprintf(out, size, "%g", v);
}

void ta_yf_range_text(char *out, size_t size, const yf_range *r)
{
    char lo[32], hi[32];
    fmt_num(lo, sizeof lo, r->lo);
    fmt_num(hi, sizeof hi, r->hi);
    const char *sp = r->unit && *r->unit ? " " : "";
    const char *unit = r->unit ? r->unit : "";
    bool has_lo = isfinite(r->lo), has_hi = isfinite(r->hi);
    if (has_lo && has_hi && !r->lo_open && !r->hi_open)
        snprintf(out, size, "within [%s, %s]%s%s", lo, hi, sp, unit);
    else if (has_lo && has_hi)
        snprintf(out, size, "%s %s and %s %s%s%s", r->lo_open ? ">" : ">=", lo,
                 r->hi_open ? "<" : "<=", hi, sp, unit);
    else if (has_lo)
        snprintf(out, size, "%s %s%s%s", r->lo_open ? ">" : ">=", lo, sp, unit);
    else if (has_hi)
        snprintf(out, size, "%s %s%s%s", r->hi_open ? "<" : "<=", hi, sp, unit);
    else
        snprintf(out, size, "a finite number");
}

bool ta_yf_in_range(double v, const yf_range *r)
{
    if (r->lo_open ? !(v > r->lo) : !(v >= r->lo))
        return false;
    if (r->hi_open ? !(v < r->hi) : !(v <= r->hi))
        return false;
    return true;
}

/* .inf, -.Inf, .NaN ...: YAML's spellings of non-finite floats */
static bool yaml_nonfinite(const char *s)
{
    if (*s == '+' || *s == '-')
        s++;
    if (*s != '.')
        return false;
    s++;
    return !strcmp(s, "inf") || !strcmp(s, "Inf") || !strcmp(s, "INF") || !strcmp(s, "nan") ||
           !strcmp(s, "NaN") || !strcmp(s, "NAN");
}

bool ta_yf_number(yf_ctx *c, const yf_node *n, const char *path, double *out)
{
    if (!n || n->reported)
        return false;
    char got[YF_SHOW_BUF + 16];
    ta_yf_show(got, sizeof got, n);
    if (n->kind != YF_SCALAR || !n->plain || n->len == 0) {
        ta_yf_error(c, n, path, "must be a number (got %s)", got);
        return false;
    }
    if (yaml_nonfinite(n->text)) {
        ta_yf_error(c, n, path, "must be a finite number (got %s)", got);
        return false;
    }
    char *end = NULL;
    errno = 0;
    double v = strtod(n->text, &end);
    if (end == n->text || end != n->text + n->len || isspace((unsigned char)n->text[0])) {
        ta_yf_error(c, n, path, "must be a number (got %s)", got);
        return false;
    }
    if (!isfinite(v)) {
        ta_yf_error(c, n, path, "must be a finite number (got %s)", got);
        return false;
    }
    /* strtod turns 1e-400 into 0 (or a subnormal) with ERANGE: a value that
     * cannot be represented is refused, not silently replaced */
    if (errno == ERANGE && fabs(v) < DBL_MIN) {
        ta_yf_error(c, n, path, "underflows: too small to be represented as a number (got %s); write 0 for zero",
                    got);
        return false;
    }
    *out = v;
    return true;
}

static bool yf_bool(yf_ctx *c, const yf_node *n, const char *path, bool *out)
{
    if (!n || n->reported)
        return false;
    if (n->kind == YF_SCALAR && n->plain && key_is(n, "true")) {
        *out = true;
        return true;
    }
    if (n->kind == YF_SCALAR && n->plain && key_is(n, "false")) {
        *out = false;
        return true;
    }
    char got[YF_SHOW_BUF + 16];
    ta_yf_show(got, sizeof got, n);
    ta_yf_error(c, n, path, "must be true or false (got %s)", got);
    return false;
}

bool ta_yf_string(yf_ctx *c, const yf_node *n, const char *path, bool nonempty, char **out)
{
    if (!n || n->reported)
        return false;
    if (n->kind != YF_SCALAR) {
        ta_yf_error(c, n, path, "must be a string (got %s)", ta_yf_kind_name(n));
        return false;
    }
    if (memchr(n->text, '\0', n->len)) {
        ta_yf_error(c, n, path, "must not contain NUL characters");
        return false;
    }
    if (nonempty && n->len == 0) {
        ta_yf_error(c, n, path, "must not be empty");
        return false;
    }
    char *s = malloc(n->len + 1);
    if (!s) {
        c->nomem = true;
        ta_yf_error(c, n, path, "out of memory");
        return false;
    }
    memcpy(s, n->text, n->len + 1);
    *out = s;
    return true;
}

yf_result ta_yf_field_number(yf_ctx *c, const yf_node *map, const char *parent,
                                const char *key, const yf_range *r, double *out)
{
    const yf_node *n = ta_yf_get(map, key);
    if (!n)
        return YF_ABSENT;
    char path[YF_PATH_MAX];
    ta_yf_path_key(path, parent, key);
    double v;
    if (!ta_yf_number(c, n, path, &v))
        return YF_BAD;
    if (r && !ta_yf_in_range(v, r)) {
        char range[128], got[YF_SHOW_BUF + 16];
        ta_yf_range_text(range, sizeof range, r);
        ta_yf_show(got, sizeof got, n);
        ta_yf_error(c, n, path, "must be %s (got %s)", range, got);
        return YF_BAD;
    }
    *out = v;
    return YF_OK;
}

yf_result ta_yf_field_bool(yf_ctx *c, const yf_node *map, const char *parent,
                              const char *key, bool *out)
{
    const yf_node *n = ta_yf_get(map, key);
    if (!n)
        return YF_ABSENT;
    char path[YF_PATH_MAX];
    ta_yf_path_key(path, parent, key);
    return yf_bool(c, n, path, out) ? YF_OK : YF_BAD;
}

yf_result ta_yf_field_string(yf_ctx *c, const yf_node *map, const char *parent,
                                const char *key, bool nonempty, char **out)
{
    const yf_node *n = ta_yf_get(map, key);
    if (!n)
        return YF_ABSENT;
    char path[YF_PATH_MAX];
    ta_yf_path_key(path, parent, key);
    return ta_yf_string(c, n, path, nonempty, out) ? YF_OK : YF_BAD;
}

yf_result ta_yf_field_enum(yf_ctx *c, const yf_node *map, const char *parent,
                              const char *key, const char *const *names, size_t n_names, int *out)
{
    const yf_node *n = ta_yf_get(map, key);
    if (!n)
        return YF_ABSENT;
    if (n->reported)
        return YF_BAD;
    char path[YF_PATH_MAX];
    ta_yf_path_key(path, parent, key);
    if (n->kind == YF_SCALAR)
        for (size_t i = 0; i < n_names; i++)
            if (key_is(n, names[i])) {
                *out = (int)i;
                return YF_OK;
            }
    char allowed[256], got[YF_SHOW_BUF + 16];
    size_t o = 0;
    allowed[0] = '\0';
    for (size_t i = 0; i < n_names && o < sizeof allowed; i++)
        o += (size_t)snprintf(allowed + o, sizeof allowed - o, "%s%s", i ? ", " : "", names[i]);
    ta_yf_show(got, sizeof got, n);
    const char *hint = n->kind == YF_SCALAR && !memchr(n->text, '\0', n->len)
                           ? ta_suggest(n->text, names, n_names) : NULL;
    if (hint)
        ta_yf_error(c, n, path, "must be one of %s (got %s); did you mean '%s'?", allowed, got, hint);
    else
        ta_yf_error(c, n, path, "must be one of %s (got %s)", allowed, got);
    return YF_BAD;
}

/* ==== loader entry points (shared by track_load.c and rules_load.c) ==================== */

ta_status ta_yf_parse_buffer(const char *name, const char *buf, size_t len, yf_parse_fn parse, void *out,
                             ta_diag_list *diags)
{
    ta_diag_list local;
    ta_diag_init(&local);
    yf_ctx c;
    ta_yf_ctx_init(&c, name, diags ? diags : &local);
    ta_status st = parse(&c, name ? name : "", buf ? buf : "", buf ? len : 0, out);
    ta_yf_ctx_finish(&c);
    ta_diag_free(&local);
    return st;
}

ta_status ta_yf_parse_path(const char *path, yf_parse_fn parse, void *out, ta_diag_list *diags)
{
    ta_diag_list local;
    ta_diag_init(&local);
    yf_ctx c;
    ta_yf_ctx_init(&c, path, diags ? diags : &local);
    char *buf = NULL;
    size_t len = 0;
    ta_status st = path ? yf_read_file(&c, path, &buf, &len) : TA_ERR_IO;
    if (!path)
        ta_yf_error(&c, NULL, "", "cannot open: no file name given");
    if (st == TA_OK)
        st = parse(&c, path, buf, len, out);
    free(buf);
    ta_yf_ctx_finish(&c);
    ta_diag_free(&local);
    return st;
}

