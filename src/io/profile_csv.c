/*
 * profile_csv.c - measured profile points from a CSV file, and the located
 * check of points wherever they come from (CSV or a track file's inline
 * `profile:` list).  Format: see ta_profile.h and tracks/README.md.
 */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ta_profile.h"
#include "yaml_fields.h"

void ta_profile_points_free(ta_profile_points *p)
{
    free(p->y_m);
    free(p->z_m);
    free(p->line);
    free(p->col);
    memset(p, 0, sizeof *p);
}

typedef struct {
    const ta_profile_points *p;
    const char *file, *prefix;
    int whole_line, whole_col;
    ta_diag_list *diags;
} check_ctx;

static void located(size_t index, const char *message, void *ctx)
{
    check_ctx *c = ctx;
    char path[64] = "";
    if (c->prefix)
        snprintf(path, sizeof path, "%s/%zu", c->prefix, index < c->p->n ? index : c->p->n);
    if (index < c->p->n)
        ta_diag_add(c->diags, c->file, c->p->line[index], c->p->col[index], index < c->p->n ? path : "", "%s",
                    message);
    else
        ta_diag_add(c->diags, c->file, c->whole_line, c->whole_col, c->prefix ? c->prefix : "", "%s", message);
}

ta_status ta_profile_points_check(const ta_profile_points *p, const char *file, const char *path_prefix,
                                  int whole_line, int whole_col, ta_diag_list *diags)
{
    check_ctx c = {p, file, path_prefix, whole_line, whole_col, diags};
    return ta_profile_check(p->y_m, p->z_m, p->n, located, &c) ? TA_ERR_INPUT : TA_OK;
}

/* One field [s, e) as a finite number; 0 on success. */
static int number(const char *s, const char *e, double *v)
{
    while (s < e && isspace((unsigned char)*s))
        s++;
    while (e > s && isspace((unsigned char)e[-1]))
        e--;
    if (s == e || e - s > 63)
        return -1;
    char tmp[64];
    memcpy(tmp, s, (size_t)(e - s));
    tmp[e - s] = '\0';
    char *end;
    errno = 0;
    *v = strtod(tmp, &end);
    return *end == '\0' && errno == 0 ? 0 : -1;
}

static int push(ta_profile_points *p, size_t *cap, double y, double z, int line, int col)
{
    if (p->n == *cap) {
        size_t nc = *cap ? 2 * *cap : 64;
        double *ny = realloc(p->y_m, nc * sizeof *ny);
        if (ny)
            p->y_m = ny;
        double *nz = realloc(p->z_m, nc * sizeof *nz);
        if (nz)
            p->z_m = nz;
        int *nl = realloc(p->line, nc * sizeof *nl);
        if (nl)
            p->line = nl;
        int *ncl = realloc(p->col, nc * sizeof *ncl);
        if (ncl)
            p->col = ncl;
        if (!ny || !nz || !nl || !ncl)
            return -1;
        *cap = nc;
    }
    p->y_m[p->n] = y;
    p->z_m[p->n] = z;
    p->line[p->n] = line;
    p->col[p->n] = col;
    p->n++;
    return 0;
}

static ta_status parse_csv(ta_yf_ctx *c, const char *name, const char *buf, size_t len, void *out)
{
    ta_profile_points *p = out;
    memset(p, 0, sizeof *p);
    size_t cap = 0, errors = 0;
    int line = 0, header = 0;
    const char *s = buf, *end = buf + len;
    while (s < end) {
        const char *eol = memchr(s, '\n', (size_t)(end - s));
        if (!eol)
            eol = end;
        line++;
        const char *e = eol > s && eol[-1] == '\r' ? eol - 1 : eol;
        const char *t = s;
        while (t < e && isspace((unsigned char)*t))
            t++;
        if (memchr(s, '\0', (size_t)(e - s))) {
            ta_diag_add(c->diags, name, line, 1, "", "the line contains a NUL byte: not a text CSV file");
            errors++;
        } else if (t == e || *t == '#') {
            /* blank line or comment */
        } else if (!header) {
            /* the header names the columns, so a file of other data is not taken for a profile */
            char h[64];
            size_t k = 0;
            for (const char *q = t; q < e && k + 1 < sizeof h; q++)
                if (!isspace((unsigned char)*q))
                    h[k++] = *q;
            h[k] = '\0';
            if (strcmp(h, "y_m,z_m") != 0) {
                ta_diag_add(c->diags, name, line, (int)(t - s) + 1, "",
                            "the first line must be the header y_m,z_m (got '%.*s')", (int)(e - t > 40 ? 40 : e - t),
                            t);
                errors++;
            }
            header = 1;
        } else {
            const char *comma = memchr(t, ',', (size_t)(e - t));
            double y, z;
            if (!comma || memchr(comma + 1, ',', (size_t)(e - comma - 1))) {
                ta_diag_add(c->diags, name, line, (int)(t - s) + 1, "", "expected two columns y_m,z_m");
                errors++;
            } else if (number(t, comma, &y) != 0) {
                ta_diag_add(c->diags, name, line, (int)(t - s) + 1, "", "y_m: not a number ('%.*s')",
                            (int)(comma - t > 40 ? 40 : comma - t), t);
                errors++;
            } else if (number(comma + 1, e, &z) != 0) {
                ta_diag_add(c->diags, name, line, (int)(comma + 1 - s) + 1, "", "z_m: not a number ('%.*s')",
                            (int)(e - comma - 1 > 40 ? 40 : e - comma - 1), comma + 1);
                errors++;
            } else if (p->n >= TA_PROFILE_MAX_POINTS) {
                ta_diag_add(c->diags, name, line, 1, "", "more than %d points", TA_PROFILE_MAX_POINTS);
                errors++;
                break;
            } else if (push(p, &cap, y, z, line, (int)(t - s) + 1) != 0) {
                ta_diag_add(c->diags, name, line, 1, "", "out of memory reading the profile");
                ta_profile_points_free(p);
                return TA_ERR_NOMEM;
            }
        }
        if (errors >= TA_YF_MAX_ERRORS)
            break;
        s = eol + 1;
    }
    if (!header && !errors) {
        ta_diag_add(c->diags, name, 0, 0, "", "empty: a profile CSV has a header y_m,z_m and at least %d points",
                    TA_PROFILE_MIN_POINTS);
        errors++;
    }
    if (!errors && ta_profile_points_check(p, name, NULL, line, 1, c->diags) != TA_OK)
        errors++;
    if (errors) {
        ta_profile_points_free(p);
        return TA_ERR_INPUT;
    }
    return TA_OK;
}

ta_status ta_profile_csv_parse(const char *name, const char *buf, size_t len, ta_profile_points *out,
                               ta_diag_list *diags)
{
    return ta_yf_parse_buffer(name, buf, len, parse_csv, out, diags);
}

ta_status ta_profile_csv_load(const char *path, ta_profile_points *out, ta_diag_list *diags)
{
    memset(out, 0, sizeof *out);
    return ta_yf_parse_path(path, parse_csv, out, diags);
}
