/*
 * profile_csv.c - measured profile points from a CSV file, and the located
 * check of points wherever they come from (CSV or a track file's inline
 * `profile:` list).  Format: see ta_profile.h and tracks/README.md.
 */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "profile_load.h"
#include "ta_input.h"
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
    size_t budget;      /* at most this many are recorded ... */
    size_t count;       /* ... of this many found */
} check_ctx;

static void located(size_t index, const char *message, void *ctx)
{
    check_ctx *c = ctx;
    if (c->count++ >= c->budget)
        return;
    char path[64] = "";
    if (c->prefix)
        snprintf(path, sizeof path, "%s/%zu", c->prefix, index < c->p->n ? index : c->p->n);
    if (index < c->p->n)
        ta_diag_add(c->diags, c->file, c->p->line[index], c->p->col[index], index < c->p->n ? path : "", "%s",
                    message);
    else
        ta_diag_add(c->diags, c->file, c->whole_line, c->whole_col, c->prefix ? c->prefix : "", "%s", message);
}

/* The check, recording at most budget errors; returns how many it found. */
static size_t points_check(const ta_profile_points *p, const char *file, const char *path_prefix, int whole_line,
                           int whole_col, ta_diag_list *diags, size_t budget)
{
    check_ctx c = {p, file, path_prefix, whole_line, whole_col, diags, budget, 0};
    bool bad = ta_profile_check(p->y_m, p->z_m, p->n, located, &c);
    return bad && c.count == 0 ? 1 : c.count;
}

/* A file's error budget left in c (YF_MAX_ERRORS per file), after which
 * errors are counted for ta_yf_ctx_finish's "N more errors not shown". */
static size_t budget_left(const yf_ctx *c)
{
    return c->n_errors < YF_MAX_ERRORS ? YF_MAX_ERRORS - c->n_errors : 0;
}

ta_status ta_profile_points_check(const ta_profile_points *p, const char *file, const char *path_prefix,
                                  int whole_line, int whole_col, ta_diag_list *diags)
{
    return points_check(p, file, path_prefix, whole_line, whole_col, diags, (size_t)-1) ? TA_ERR_INPUT : TA_OK;
}

/* One error of the CSV at line:col, counted in c (recorded within the budget). */
static void csv_error(yf_ctx *c, const char *name, int line, int col, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 5, 6)))
#endif
    ;
static void csv_error(yf_ctx *c, const char *name, int line, int col, const char *fmt, ...)
{
    if (c->n_errors++ >= YF_MAX_ERRORS)
        return;
    char msg[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    ta_diag_add(c->diags, name, line, col, "", "%s", msg);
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

/* Does the file's name end in .csv (any case)? */
static bool named_csv(const char *name)
{
    size_t n = strlen(name);
    return n >= 4 && name[n - 4] == '.' && tolower((unsigned char)name[n - 3]) == 'c' &&
           tolower((unsigned char)name[n - 2]) == 's' && tolower((unsigned char)name[n - 1]) == 'v';
}

/* Does [s, e) look like a CSV header (names and separators, at most 40 bytes)?
 * Only such a line is quoted back in an error. */
static bool header_like(const char *s, const char *e)
{
    if (e - s > 40)
        return false;
    for (; s < e; s++)
        if (!isalnum((unsigned char)*s) && !strchr("_ ,;\t\"'.()-", *s))
            return false;
    return true;
}

static ta_status parse_csv(yf_ctx *c, const char *name, const char *buf, size_t len, void *out)
{
    ta_profile_points *p = out;
    memset(p, 0, sizeof *p);
    size_t cap = 0, errors = 0;
    int line = 0, header = 0;
    const char *s = buf, *end = buf + len;
    /* a UTF-8 byte order mark (Excel writes one) is not part of the header */
    if (len >= 3 && memcmp(buf, "\xEF\xBB\xBF", 3) == 0)
        s += 3;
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
            csv_error(c, name, line, 1, "the line contains a NUL byte: not a text CSV file");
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
            if (strcmp(h, "y_m,z_m") != 0 && !(named_csv(name) && header_like(t, e))) {
                /* not a CSV header in a .csv file: say nothing of what it holds
                 * (a profile_file: /etc/shadow must not print its first line) */
                csv_error(c, name, line, (int)(t - s) + 1,
                          "the first line must be the header y_m,z_m (it is not a CSV header: not shown)");
                errors++;
            } else if (strcmp(h, "y_m,z_m") != 0) {
                csv_error(c, name, line, (int)(t - s) + 1, "the first line must be the header y_m,z_m (got '%.*s')",
                          (int)(e - t), t);
                errors++;
            }
            header = 1;
            if (errors)
                break; /* not a profile: its other lines are not read (nor shown) */
        } else {
            const char *comma = memchr(t, ',', (size_t)(e - t));
            double y, z;
            if (!comma || memchr(comma + 1, ',', (size_t)(e - comma - 1))) {
                csv_error(c, name, line, (int)(t - s) + 1, "expected two columns y_m,z_m");
                errors++;
            } else if (number(t, comma, &y) != 0) {
                csv_error(c, name, line, (int)(t - s) + 1, "y_m: not a number ('%.*s')",
                            (int)(comma - t > 40 ? 40 : comma - t), t);
                errors++;
            } else if (number(comma + 1, e, &z) != 0) {
                csv_error(c, name, line, (int)(comma + 1 - s) + 1, "z_m: not a number ('%.*s')",
                            (int)(e - comma - 1 > 40 ? 40 : e - comma - 1), comma + 1);
                errors++;
            } else if (p->n >= TA_PROFILE_MAX_POINTS) {
                csv_error(c, name, line, 1, "more than %d points", TA_PROFILE_MAX_POINTS);
                errors++;
                break;
            } else if (push(p, &cap, y, z, line, (int)(t - s) + 1) != 0) {
                csv_error(c, name, line, 1, "out of memory reading the profile");
                ta_profile_points_free(p);
                return TA_ERR_NOMEM;
            }
        }
        s = eol + 1; /* on to the end: every error is counted (the first YF_MAX_ERRORS shown) */
    }
    if (!header && !errors) {
        csv_error(c, name, 0, 0, "empty: a profile CSV has a header y_m,z_m and at least %d points",
                    TA_PROFILE_MIN_POINTS);
        errors++;
    }
    if (!errors) {
        size_t found = points_check(p, name, NULL, line, 1, c->diags, budget_left(c));
        c->n_errors += found;
        errors += found;
    }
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

/* ==== a section's profile in a track file =========================================== */

/* Inline points: a sequence of [y, z] pairs of numbers. */
static bool inline_points(yf_ctx *c, const yf_node *n, const char *path, ta_profile_points *p)
{
    memset(p, 0, sizeof *p);
    if (n->kind != YF_SEQ) {
        char got[128];
        ta_yf_show(got, sizeof got, n);
        ta_yf_error(c, n, path, "must be a sequence of [y, z] points in m (got %s)", got);
        return false;
    }
    if (n->n_kids > TA_PROFILE_MAX_POINTS) {
        ta_yf_error(c, n, path, "at most %d points (got %zu)", TA_PROFILE_MAX_POINTS, n->n_kids);
        return false;
    }
    size_t cap = 0;
    bool ok = true;
    for (size_t i = 0; i < n->n_kids; i++) {
        const yf_node *pt = n->kids[i];
        char ipath[YF_PATH_MAX];
        ta_yf_path_index(ipath, path, i);
        double v[2] = {0.0, 0.0};
        if (pt->kind != YF_SEQ || pt->n_kids != 2) {
            char got[128];
            ta_yf_show(got, sizeof got, pt);
            ta_yf_error(c, pt, ipath, "must be a point [y, z] in m (got %s)", got);
            ok = false;
            continue;
        }
        for (int k = 0; k < 2; k++) {
            char kpath[YF_PATH_MAX];
            ta_yf_path_index(kpath, ipath, (size_t)k);
            if (!ta_yf_number(c, pt->kids[k], kpath, &v[k]))
                ok = false;
        }
        if (ok && push(p, &cap, v[0], v[1], pt->line, pt->col) != 0) {
            c->nomem = true;
            ta_yf_error(c, pt, ipath, "out of memory");
            ta_profile_points_free(p);
            return false;
        }
    }
    if (!ok)
        ta_profile_points_free(p);
    return ok;
}

/* The folder of the track file ("." for a bare name or standard input), malloc'd. */
static char *folder_of(const char *track)
{
    const char *slash = strrchr(track, '/');
    size_t dl = !slash ? 1 : slash == track ? 1 : (size_t)(slash - track);
    char *out = malloc(dl + 1);
    if (out) {
        memcpy(out, slash ? track : ".", dl);
        out[dl] = '\0';
    }
    return out;
}

/* dirname(track) + "/" + rel, or rel when it is absolute or the track has no directory. */
static char *relative_to(const char *track, const char *rel)
{
    const char *slash = strrchr(track, '/');
    size_t dl = rel[0] == '/' || !slash ? 0 : (size_t)(slash - track) + 1;
    size_t rl = strlen(rel);
    char *out = malloc(dl + rl + 1);
    if (out) {
        memcpy(out, track, dl);
        memcpy(out + dl, rel, rl + 1);
    }
    return out;
}

/* Does rel have a ".." component? */
static bool climbs(const char *rel)
{
    for (const char *p = rel; *p;) {
        const char *e = strchr(p, '/');
        size_t n = e ? (size_t)(e - p) : strlen(p);
        if (n == 2 && p[0] == '.' && p[1] == '.')
            return true;
        p += n;
        while (*p == '/')
            p++;
    }
    return false;
}

/* Why the profile_file value rel is refused before any file is touched, or NULL.
 * A track names its profiles beside it (tracks/README.md, "Measured profiles"):
 * a track from elsewhere must not make the audit read /etc/shadow. */
static const char *refused_name(const char *rel, size_t len, bool anywhere)
{
    if (strlen(rel) != len)
        return "contains a NUL byte";
    if (strcmp(rel, "-") == 0)
        return "'-' (standard input) is not read for a profile: name a CSV file beside the track";
    if (!anywhere && rel[0] == '/')
        return "an absolute path: a profile_file is relative to the track file's folder and stays inside it "
               "(the option --allow-outside-profiles allows it)";
    if (!anywhere && climbs(rel))
        return "'..' leads outside the track file's folder: a profile_file stays inside it "
               "(the option --allow-outside-profiles allows it)";
    return NULL;
}

bool ta_yf_section_profile(yf_ctx *c, const yf_node *sec, const char *path, bool turn_ok, ta_section *s)
{
    const yf_node *inl = ta_yf_get(sec, "profile"), *file = ta_yf_get(sec, "profile_file");
    const yf_node *fil = ta_yf_get(sec, "fillet_radius");
    char ppath[YF_PATH_MAX];
    if (!inl && !file) {
        if (!fil)
            ta_yf_error(c, sec, path, "give the cross-section: fillet_radius, profile or profile_file");
        return false;
    }
    if ((inl != NULL) + (file != NULL) + (fil != NULL) > 1) {
        const yf_node *second = fil && (inl || file) ? (inl ? inl : file) : file;
        ta_yf_path_key(ppath, path, second == inl ? "profile" : "profile_file");
        ta_yf_error(c, second, ppath, "give only one of fillet_radius, profile and profile_file");
        return false;
    }
    ta_profile_points pts;
    const char *where;
    if (inl) {
        ta_yf_path_key(ppath, path, "profile");
        if (!inline_points(c, inl, ppath, &pts))
            return false;
        size_t found = points_check(&pts, c->file, ppath, inl->line, inl->col, c->diags, budget_left(c));
        if (found) {
            c->n_errors += found;
            ta_profile_points_free(&pts);
            return false;
        }
        where = c->file;
    } else {
        ta_yf_path_key(ppath, path, "profile_file");
        char *rel = NULL;
        if (!ta_yf_string(c, file, ppath, true, &rel))
            return false;
        const char *why = refused_name(rel, file->len, c->profiles_anywhere);
        if (why) {
            /* rel is escaped where the diagnostic is printed (ta_diag_print) */
            ta_yf_error(c, file, ppath, "'%.160s': %s", rel, why);
            free(rel);
            return false;
        }
        s->profile_file = relative_to(c->file, rel);
        free(rel);
        char *folder = c->profiles_anywhere ? NULL : folder_of(c->file);
        if (!s->profile_file || (!c->profiles_anywhere && !folder)) {
            free(folder);
            c->nomem = true;
            ta_yf_error(c, file, ppath, "out of memory");
            return false;
        }
        ta_input in;
        ta_diag_list local;
        ta_diag_init(&local);
        char msg[512];
        ta_status st = ta_input_read_regular(s->profile_file, folder, &in, msg, sizeof msg);
        free(folder);
        if (st != TA_OK) {
            /* refused or unreadable: one error at the track's line, nothing of the file shown */
            ta_yf_error(c, file, ppath, "%s", msg);
            if (st == TA_ERR_NOMEM)
                c->nomem = true;
            return false;
        }
        memcpy(s->profile_sha256, in.sha256, sizeof s->profile_sha256);
        s->profile_dev = in.dev;
        s->profile_ino = in.ino;
        st = ta_profile_csv_parse(s->profile_file, in.data, in.len, &pts, &local);
        ta_input_free(&in);
        if (st != TA_OK) {
            /* the track's line first (which section), then the CSV's own located errors */
            ta_yf_error(c, file, ppath, "the profile %s cannot be used (errors follow)", s->profile_file);
            /* the CSV's errors were counted and capped by its own context
             * (with its own "N more errors not shown"): not again here */
            bool shown = c->n_errors <= YF_MAX_ERRORS; /* the line above was recorded */
            for (size_t k = 0; shown && k < local.count; k++) {
                const ta_diag *d = &local.items[k];
                ta_diag_add(c->diags, d->file, d->line, d->col, d->path, "%s", d->message);
            }
            ta_diag_free(&local);
            if (st == TA_ERR_NOMEM)
                c->nomem = true;
            return false;
        }
        ta_diag_free(&local);
        where = s->profile_file;
    }
    char msg[512];
    ta_status st = ta_profile_create(pts.y_m, pts.z_m, pts.n, &s->profile, msg, sizeof msg);
    ta_profile_points_free(&pts);
    const yf_node *at = inl ? inl : file;
    if (st != TA_OK) {
        if (st == TA_ERR_NOMEM)
            c->nomem = true;
        /* an input error is a profile that is no fillet or a survey that cannot support a verdict */
        ta_yf_error(c, at, ppath, "%s: %s: %s", where,
                 st == TA_ERR_INPUT ? "the profile is refused" : "the profile cannot be fitted", msg);
        return false;
    }
    s->fillet_radius_m = ta_profile_get_fit(s->profile)->fillet_radius_m;
    if (turn_ok) {
        ta_surface surf;
        if (ta_profile_surface(s->profile, s->turn_radius_m, 0.0, &surf, msg, sizeof msg) != TA_OK) {
            char tpath[YF_PATH_MAX];
            ta_yf_path_key(tpath, path, "turn_radius");
            ta_yf_error(c, ta_yf_get(sec, "turn_radius"), tpath, "%s", msg);
            return false;
        }
    }
    return true;
}
