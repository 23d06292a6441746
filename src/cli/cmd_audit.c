/*
 * cmd_audit.c - `audit`: the user's main job, in four phases so that bad input
 * never produces partial output:
 *   1. load: every input (rules, tracks) is read once into memory, parsed from
 *      that buffer and hashed from it for the audit trail; every problem of
 *      every file, and everything the audit can tell from the inputs alone
 *      (ta_audit_prepare), is reported before anything is computed.  The output
 *      is checked too, before the work: -o must not be an input and must be
 *      writable; a reports directory is locked (ta_output.h);
 *   2. audit every track (a numerical failure stops here, nothing written);
 *   3. the figures, when an HTML or Markdown report is written;
 *   4. write: every file to a temporary, then all renamed into place.
 * Progress ("audit: section 3/12") goes to stderr only when it is a terminal,
 * and not with --quiet.  The report date is SOURCE_DATE_EPOCH when set (so
 * that reports are reproducible), else the current time; with no track
 * argument and no SOURCE_DATE_EPOCH, a track's reports that would change only
 * in their date keep the date they have (kept_date), so that an audit run by
 * hand on unchanged inputs rewrites nothing of the committed reports/.
 * Exit: 0 all sections pass, 1 any fails, 2 bad input or usage, 3 numerical failure.
 */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "../base/ta_text.h"
#include "../io/ta_input.h"
#include "cli_error.h"
#include "commands.h"
#include "datadir.h"
#include "options.h"
#include "output_file.h"
#include "ta_audit.h"
#include "ta_model.h"
#include "ta_report.h"

#define DEFAULT_RULES "rules/containment.yaml"
#define TRACKS_DIR "tracks"
#define REPORTS_DIR "reports"

/* The report formats' names from the library's table (ta_report_formats),
 * joined by sep: "text|json|md|html|csv" for --format, or their file extensions. */
static const char *format_list(char *buf, size_t len, const char *sep, bool extensions)
{
    size_t used = 0;
    buf[0] = '\0';
    for (size_t i = 0; i < ta_report_format_count && used < len; i++) {
        const ta_report_format *f = &ta_report_formats[i];
        int k = snprintf(buf + used, len - used, "%s%s", i ? sep : "", extensions ? f->extension : f->name);
        if (k < 0)
            break;
        used += (size_t)k;
    }
    return buf;
}

static int cmp_str(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

/* dir/name, malloc'd */
static char *join(const char *dir, const char *name)
{
    size_t need = strlen(dir) + strlen(name) + 2;
    char *p = malloc(need);
    if (p)
        snprintf(p, need, "%s/%s", dir, name);
    return p;
}

/* dir/base.EXT, EXT the format's file extension, malloc'd */
static char *report_path(const char *dir, const char *base, const ta_report_format *fmt)
{
    size_t need = strlen(dir) + strlen(base) + strlen(fmt->extension) + 3;
    char *p = malloc(need);
    if (p)
        snprintf(p, need, "%s/%s.%s", dir, base, fmt->extension);
    return p;
}

/* Every *.yaml in the tracks/ of the data search path (datadir.h), sorted
 * (so runs are reproducible), into *out (malloc'd, each path malloc'd).
 * Returns the count, or -1 after an error. */
static int list_tracks(char ***out, char **tracks_dir)
{
    *out = NULL;
    char where[1024];
    bool nomem;
    const char *dir = *tracks_dir = cli_data_find(TRACKS_DIR, true, &nomem);
    if (!dir) {
        if (nomem)
            cli_fail("audit", TA_ERR_NOMEM, "out of memory");
        else
            cli_error("audit", "no %s/ directory found, searched %s: name the track files, or set "
                      "TRACKAUDIT_DATA", TRACKS_DIR, cli_data_search_path(where, sizeof where));
        return -1;
    }
    DIR *d = opendir(dir);
    if (!d) {
        cli_error("audit", "cannot open the %s/ directory: %s", dir, strerror(errno));
        return -1;
    }
    char **paths = NULL;
    size_t n = 0, cap = 0;
    struct dirent *e;
    while ((e = readdir(d)) != NULL) {
        size_t len = strlen(e->d_name);
        if (len < 6 || strcmp(e->d_name + len - 5, ".yaml") != 0 || e->d_name[0] == '.')
            continue;
        char *p = join(dir, e->d_name);
        if (p && n == cap) {
            cap = cap ? 2 * cap : 16;
            char **q = realloc(paths, cap * sizeof *q);
            if (!q) {
                free(p);
                p = NULL;
            } else {
                paths = q;
            }
        }
        if (!p) { /* never skip a track silently */
            closedir(d);
            for (size_t i = 0; i < n; i++)
                free(paths[i]);
            free(paths);
            cli_fail("audit", TA_ERR_NOMEM, "out of memory listing %s/", dir);
            return -1;
        }
        paths[n++] = p;
    }
    closedir(d);
    if (n)
        qsort(paths, n, sizeof *paths, cmp_str);
    *out = paths;
    return (int)n;
}

/* The file's base name without the extension ext (".yaml", ".md"), malloc'd. */
static char *stem(const char *path, const char *ext)
{
    const char *base = strrchr(path, '/');
    base = base ? base + 1 : path;
    size_t len = strlen(base), el = strlen(ext);
    if (len > el && strcmp(base + len - el, ext) == 0)
        len -= el;
    char *p = malloc(len + 1);
    if (p) {
        memcpy(p, base, len);
        p[len] = '\0';
    }
    return p;
}

/* ---------------------------------------------------- reports to files */

/* Rename the set's files into place: 0, or the first failure printed and its
 * exit code (a failure while writing stops the writing and is reported here,
 * once). */
static int commit(ta_output_set *s)
{
    return cli_output_rc("audit", s, ta_output_commit(s), "");
}

/* dir/name opened in the set: the stream, or NULL with the set failed (so
 * that no report set is committed with a figure missing). */
static FILE *open_figure(ta_output_set *s, const char *dir, const char *name)
{
    char *path = name ? join(dir, name) : NULL;
    FILE *fp = NULL;
    if (!name)
        ta_output_abandon(s, TA_ERR_INPUT, "a figure's file name is too long: nothing written");
    else if (!path)
        ta_output_abandon(s, TA_ERR_NOMEM, "out of memory naming a figure: nothing written");
    else
        ta_output_open(s, path, &fp);
    free(path);
    return fp;
}

/* The SVG figures of a Markdown report, in dir, named after base; the
 * figures of base that this run does not write (sections renamed or gone)
 * are removed when the set is committed.  Every failure fails the set: the
 * caller's commit reports it. */
static void write_figures(ta_output_set *s, const ta_report_doc *doc, const char *dir, const char *base)
{
    char prefix[160], name[512];
    if (ta_figure_name_prefix(prefix, sizeof prefix, base) != 0) {
        open_figure(s, dir, NULL);
        return;
    }
    if (ta_output_own(s, dir, prefix, ".svg", ta_figure_name_rest) != TA_OK)
        return;
    const ta_audit_run *run = doc->run;
    for (size_t i = 0; i < run->n_tracks; i++) {
        size_t off = ta_doc_section_offset(doc, i);
        for (size_t k = 0; k < run->tracks[i].n_findings; k++) {
            if (!doc->figures[i][k].available)
                continue;
            for (int kind = 0; kind < TA_FIG_KIND_COUNT; kind++) {
                if (!ta_fig_applies(&doc->figures[i][k], (ta_fig_kind)kind))
                    continue;
                bool named = ta_figure_file_name(name, sizeof name, base, off + k + 1,
                                                 run->tracks[i].findings[k].section->id, (ta_fig_kind)kind) == 0;
                FILE *fp = open_figure(s, dir, named ? name : NULL);
                if (!fp)
                    return;
                ta_write_figure_svg(fp, doc, i, k, (ta_fig_kind)kind);
                if (ta_output_close(s) != TA_OK)
                    return;
            }
        }
        /* the track's own figures: speed and load along the centreline, the ride's */
        for (int kind = 0; kind < TA_TRACK_FIG_KIND_COUNT; kind++) {
            if (!ta_track_fig_applies(&run->tracks[i], (ta_track_fig_kind)kind))
                continue;
            bool named = ta_track_figure_file_name(name, sizeof name, base, i + 1, (ta_track_fig_kind)kind) == 0;
            FILE *fp = open_figure(s, dir, named ? name : NULL);
            if (!fp)
                return;
            ta_status wst = ta_write_track_figure_svg(fp, doc, i, (ta_track_fig_kind)kind);
            if (ta_output_close(s) != TA_OK ||
                ta_output_abandon(s, wst, "out of memory drawing a track figure") != TA_OK)
                return;
        }
    }
}

/* Is c a character of an ISO 8601 date at the place where the pattern has p? */
static bool date_char(char p, char c)
{
    return p >= '0' && p <= '9' ? c >= '0' && c <= '9' : c == p;
}

/* Does the file at path hold exactly new_text but for the date: every place
 * where new_text has date holds another date of the same shape, the same
 * one everywhere (and the same as *old when it is set already)?  Then that
 * date is copied to old (len bytes). */
static bool same_but_date(const char *path, const char *new_text, size_t new_len, const char *date, char *old,
                          size_t len)
{
    /* only a regular file is compared: a FIFO there must not block the run */
    int fd = open(path, O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    struct stat st;
    FILE *fp = fd >= 0 && fstat(fd, &st) == 0 && S_ISREG(st.st_mode) ? fdopen(fd, "rb") : NULL;
    if (!fp) {
        if (fd >= 0)
            close(fd);
        return false;
    }
    char *have = malloc(new_len + 1);
    size_t got = have ? fread(have, 1, new_len + 1, fp) : 0;
    fclose(fp);
    bool same = have && got == new_len;
    size_t dl = strlen(date);
    for (size_t i = 0; same && i < new_len;) {
        if (i + dl <= new_len && memcmp(new_text + i, date, dl) == 0) {
            for (size_t k = 0; same && k < dl; k++)
                same = date_char(date[k], have[i + k]);
            if (same && old[0])
                same = strncmp(old, have + i, dl) == 0;
            else if (same && dl < len) {
                memcpy(old, have + i, dl);
                old[dl] = '\0';
            }
            i += dl;
        } else {
            same = new_text[i] == have[i];
            i++;
        }
    }
    free(have);
    return same;
}

/* The date a track's reports keep: when every report of the track in dir
 * would change only in its date, the date they have (into old), so that an
 * audit of unchanged inputs rewrites nothing, run by hand or by make
 * (HACKING.md, "Reports").  false: write them with the run's date. */
static bool kept_date(const ta_report_doc *one, const char *dir, const char *base, char *old, size_t len)
{
    const char *date = one->trail ? one->trail->date_utc : NULL;
    if (!date || !*date)
        return false;
    old[0] = '\0';
    bool same = true;
    for (size_t k = 0; same && k < ta_report_format_count; k++) {
        const ta_report_format *fmt = &ta_report_formats[k];
        char *text = NULL;
        size_t text_len = 0;
        FILE *mem = open_memstream(&text, &text_len);
        if (!mem)
            return false;
        ta_status wst = fmt->write(mem, one);
        bool written = fclose(mem) == 0 && text && wst == TA_OK;
        char *path = written ? report_path(dir, base, fmt) : NULL;
        same = path && same_but_date(path, text, text_len, date, old, len);
        free(path);
        free(text);
    }
    return same && old[0];
}

/* dir/NAME.EXT per track in every format, and the figure files of the
 * formats that have them.  keep_dates: a track's reports that would change
 * only in their date keep it (kept_date). */
static int write_default_reports(ta_output_set *s, const ta_report_doc *doc, const char *dir, bool keep_dates)
{
    bool figure_files = false;
    for (size_t k = 0; k < ta_report_format_count; k++)
        figure_files |= ta_report_formats[k].figure_files;
    const ta_audit_run *run = doc->run;
    for (size_t i = 0; i < run->n_tracks; i++) {
        ta_audit_run one_run = *run;
        one_run.tracks = &run->tracks[i];
        one_run.n_tracks = 1;
        ta_audit_trail one_trail;
        if (doc->trail) {
            one_trail = *doc->trail;
            one_trail.tracks = &doc->trail->tracks[i];
        }
        char *base = stem(run->tracks[i].track->file, ".yaml");
        if (!base)
            return cli_fail("audit", TA_ERR_NOMEM, "out of memory");
        ta_report_doc one = {&one_run, doc->trail ? &one_trail : NULL, &doc->figures[i], base};
        char old_date[32];
        if (keep_dates && doc->trail && kept_date(&one, dir, base, old_date, sizeof old_date))
            one_trail.date_utc = old_date;
        for (size_t k = 0; k < ta_report_format_count; k++) {
            const ta_report_format *fmt = &ta_report_formats[k];
            char *path = report_path(dir, base, fmt);
            if (!path) {
                free(base);
                return cli_fail("audit", TA_ERR_NOMEM, "out of memory");
            }
            FILE *fp;
            ta_status st = ta_output_open(s, path, &fp);
            free(path);
            if (st != TA_OK) {
                free(base);
                return commit(s); /* commits nothing: the error's exit code */
            }
            ta_status wst = fmt->write(fp, &one);
            ta_output_close(s);
            if (ta_output_abandon(s, wst, "out of memory writing a report: nothing written") != TA_OK) {
                free(base);
                return commit(s);
            }
        }
        if (figure_files)
            write_figures(s, &one, dir, base);
        free(base);
    }
    return commit(s);
}

/* The report on standard output, whole or not at all: written to memory
 * first, so that a writer that fails (out of memory) leaves no partial report. */
static int write_stdout(const ta_report_format *fmt, const ta_report_doc *doc)
{
    char *text = NULL;
    size_t len = 0;
    FILE *mem = open_memstream(&text, &len);
    if (!mem)
        return cli_fail("audit", TA_ERR_NOMEM, "out of memory");
    ta_status st = fmt->write(mem, doc);
    if (fclose(mem) != 0 || !text)
        st = TA_ERR_NOMEM;
    if (st == TA_OK)
        fwrite(text, 1, len, stdout); /* checked at exit (cli_output_close_stdout) */
    free(text);
    return st == TA_OK ? 0 : cli_fail("audit", st, "out of memory writing the report: nothing written");
}

/* One report at path; a format with figure files gets them beside it. */
static int write_report_file(ta_output_set *s, const ta_report_doc *doc, const ta_report_format *fmt, const char *path)
{
    ta_report_doc d = *doc;
    char *dir = NULL, *base = NULL;
    char *real = NULL;
    if (fmt->figure_files) {
        /* the figures go beside the file the report is really written to (a
         * symlink's target, as ta_output_open replaces it), so its links work */
        struct stat st;
        if (stat(path, &st) == 0 && S_ISREG(st.st_mode))
            real = realpath(path, NULL);
        const char *where = real ? real : path;
        const char *slash = strrchr(where, '/');
        size_t dl = slash ? (slash == where ? 1 : (size_t)(slash - where)) : 1;
        char ext[32];
        snprintf(ext, sizeof ext, ".%s", fmt->extension);
        dir = malloc(dl + 1);
        base = stem(where, ext);
        if (!dir || !base) {
            free(dir);
            free(base);
            free(real);
            return cli_fail("audit", TA_ERR_NOMEM, "out of memory");
        }
        memcpy(dir, slash ? where : ".", dl);
        dir[dl] = '\0';
        d.figure_base = base;
    }
    FILE *fp;
    if (ta_output_open(s, path, &fp) == TA_OK) {
        ta_status wst = fmt->write(fp, &d);
        ta_output_close(s);
        ta_output_abandon(s, wst, "out of memory writing the report: nothing written");
    }
    if (fp && fmt->figure_files)
        write_figures(s, &d, dir, base);
    free(dir);
    free(base);
    free(real);
    return commit(s);
}

/* ------------------------------------------------------------ trail */

/* ISO 8601 UTC date of SOURCE_DATE_EPOCH when set, else of now.  Returns 0,
 * or 2 after an error for a malformed SOURCE_DATE_EPOCH. */
static int report_date(char *buf, size_t len)
{
    const char *env = getenv("SOURCE_DATE_EPOCH");
    time_t t;
    if (env && *env) {
        char *end;
        errno = 0;
        long long v = strtoll(env, &end, 10);
        if (errno || *end || v < 0 || v > 253402300799LL) {
            cli_error("audit", "SOURCE_DATE_EPOCH: expected seconds since 1970-01-01 UTC, got '%s'", env);
            return 2;
        }
        t = (time_t)v;
    } else {
        t = time(NULL);
    }
    struct tm tm;
    if (!gmtime_r(&t, &tm) || strftime(buf, len, "%Y-%m-%dT%H:%M:%SZ", &tm) == 0) {
        cli_error("audit", "cannot format the report date");
        return 2;
    }
    return 0;
}

/* --------------------------------------------------------- progress */

typedef struct {
    int on;            /* stderr is a terminal and no --quiet */
    const char *what;  /* "section", "figures" */
    size_t done, total;
    int shown;         /* a progress line is on screen */
} progress;

static void progress_show(progress *p)
{
    if (!p->on)
        return;
    fprintf(stderr, "\raudit: %s %zu/%zu", p->what, p->done + 1, p->total);
    fflush(stderr);
    p->shown = 1;
}

static void progress_end(progress *p)
{
    if (p->shown)
        fputs("\r\033[K", stderr);
    p->shown = 0;
}

/* Before each figure: "k of n" counts from 0. */
static void on_section(size_t k, size_t n, void *ctx)
{
    (void)k;
    (void)n;
    progress *p = ctx;
    progress_show(p);
    p->done++;
}

/* After each audited section (ta_audit_options.progress): sections of the
 * earlier tracks plus `done` of this one. */
typedef struct {
    progress *p;
    size_t offset;
} track_progress;

static void on_audited(size_t done, size_t total, void *ctx)
{
    (void)total;
    track_progress *t = ctx;
    t->p->done = t->offset + done - 1;
    progress_show(t->p);
}

/* ------------------------------------------------------------- audit */

/* What one run holds; freed by run_free. */
typedef struct {
    ta_input rules_in;
    ta_input *track_in;
    ta_rules rules;
    ta_track *tracks;
    ta_track_audit *audits;
    ta_trail_file *hashes;
    ta_section_figures **figs;
    size_t n;
    ta_diag_list diags;
    ta_sim *sim;
    ta_output_set *out;
    bool rules_found;   /* the rules came from the data search path: a regular file only */
    bool tracks_listed; /* the tracks are those listed in tracks/ of the data search path: regular files only */
} run_state;

static void run_free(run_state *r)
{
    ta_sim_free(r->sim);
    for (size_t i = 0; r->figs && i < r->n; i++) {
        for (size_t k = 0; r->figs[i] && k < r->audits[i].n_findings; k++)
            ta_section_figures_free(&r->figs[i][k]);
        free(r->figs[i]);
    }
    for (size_t i = 0; r->audits && i < r->n; i++)
        ta_track_audit_free(&r->audits[i]);
    for (size_t i = 0; r->tracks && i < r->n; i++)
        ta_track_free(&r->tracks[i]);
    for (size_t i = 0; r->track_in && i < r->n; i++)
        ta_input_free(&r->track_in[i]);
    ta_input_free(&r->rules_in);
    free(r->figs);
    free(r->hashes);
    free(r->audits);
    free(r->tracks);
    free(r->track_in);
    ta_rules_free(&r->rules);
    ta_diag_free(&r->diags);
    ta_output_free(r->out);
}

/* Phase 1: read every input once, parse it, check what can be checked before
 * simulating; every diagnostic of every file.  0, or the exit code. */
static int load(run_state *r, const char *rules_path, const char **paths, const ta_audit_options *aopt,
                const ta_track_load_options *lo)
{
    int stdin_uses = strcmp(rules_path, "-") == 0;
    for (size_t i = 0; i < r->n; i++)
        stdin_uses += strcmp(paths[i], "-") == 0;
    if (stdin_uses > 1)
        return cli_fail("audit", TA_ERR_INPUT, "standard input ('-') can be read only once");
    int bad;
    if (!*rules_path) { /* the default rules are nowhere on the data search path */
        char where[1024];
        ta_diag_add(&r->diags, DEFAULT_RULES, 0, 0, "", "cannot find the default rules, searched %s: give --rules "
                    "FILE, or set TRACKAUDIT_DATA", cli_data_search_path(where, sizeof where));
        bad = 1;
    } else {
        bad = (r->rules_found ? ta_input_read_file(rules_path, &r->rules_in, &r->diags)
                              : ta_input_read(rules_path, &r->rules_in, &r->diags)) != TA_OK;
        if (!bad)
            bad = ta_rules_parse(r->rules_in.name, r->rules_in.data, r->rules_in.len, &r->rules, &r->diags) != TA_OK;
    }
    const int rules_bad = bad;
    for (size_t i = 0; i < r->n; i++) {
        int track_bad = (r->tracks_listed ? ta_input_read_file(paths[i], &r->track_in[i], &r->diags)
                                          : ta_input_read(paths[i], &r->track_in[i], &r->diags)) != TA_OK;
        if (!track_bad)
            track_bad = ta_track_parse_opt(r->track_in[i].name, r->track_in[i].data, r->track_in[i].len, lo,
                                           &r->tracks[i], &r->diags) != TA_OK;
        /* what the audit can tell from the inputs alone, for every track */
        if (!rules_bad && !track_bad)
            track_bad = ta_audit_prepare(&r->tracks[i], &r->rules, aopt, &r->audits[i], &r->diags) != TA_OK;
        bad |= track_bad;
    }
    if (bad) {
        cli_diags(&r->diags);
        return CLI_EXIT_INPUT;
    }
    /* the trail hashes the bytes that were parsed */
    for (size_t i = 0; i < r->n; i++) {
        r->hashes[i].path = r->track_in[i].name;
        memcpy(r->hashes[i].sha256, r->track_in[i].sha256, sizeof r->hashes[i].sha256);
    }
    /* no output may replace an input */
    ta_status st = r->rules_in.regular ? ta_output_guard(r->out, r->rules_in.name, r->rules_in.dev, r->rules_in.ino)
                                       : TA_OK;
    for (size_t i = 0; st == TA_OK && i < r->n; i++)
        if (r->track_in[i].regular)
            st = ta_output_guard(r->out, r->track_in[i].name, r->track_in[i].dev, r->track_in[i].ino);
    for (size_t i = 0; i < r->n; i++) /* a profile CSV is an input too */
        for (size_t k = 0; st == TA_OK && k < r->tracks[i].n_sections; k++) {
            const ta_section *s = &r->tracks[i].sections[k];
            if (s->profile_file)
                st = ta_output_guard(r->out, s->profile_file, s->profile_dev, s->profile_ino);
        }
    return cli_output_rc("audit", r->out, st, "");
}

/* Phase 2: audit every track.  0, or the exit code. */
static int audit_all(run_state *r, ta_audit_options *aopt, progress *prog, ta_sim_settings *settings)
{
    char msg[512];
    ta_sim_settings_defaults(settings);
    ta_status created = ta_sim_create(settings, &r->sim, msg, sizeof msg);
    if (created != TA_OK)
        return cli_fail("audit", created, "%s", msg);
    for (size_t i = 0; i < r->n; i++)
        prog->total += r->tracks[i].n_sections;
    track_progress tprog = {prog, 0};
    aopt->progress = on_audited;
    aopt->progress_ctx = &tprog;
    for (size_t i = 0; i < r->n; i++) {
        ta_status st = ta_audit_complete(r->sim, &r->rules, aopt, &r->audits[i], &r->diags);
        tprog.offset += r->tracks[i].n_sections;
        if (st != TA_OK) {
            progress_end(prog);
            cli_diags(&r->diags);
            return cli_exit_code(st);
        }
    }
    aopt->progress = NULL;
    return 0;
}

/* Phase 3: the figures of every finding.  0, or the exit code. */
static int figures_all(run_state *r, progress *prog)
{
    char msg[512];
    prog->what = "figures";
    prog->done = 0;
    for (size_t i = 0; i < r->n; i++) {
        r->figs[i] = calloc(r->audits[i].n_findings ? r->audits[i].n_findings : 1, sizeof *r->figs[i]);
        if (!r->figs[i]) {
            progress_end(prog);
            return cli_fail("audit", TA_ERR_NOMEM, "out of memory");
        }
        for (size_t k = 0; k < r->audits[i].n_findings; k++) {
            on_section(k, r->audits[i].n_findings, prog);
            const ta_finding *f = &r->audits[i].findings[k];
            ta_status st = ta_section_figures_compute(r->sim, &r->rules, f, &r->figs[i][k], msg, sizeof msg);
            if (st != TA_OK) {
                progress_end(prog);
                ta_diag_add(&r->diags, r->tracks[i].file, f->section->line, f->section->col, "",
                            "section '%s': %s", f->section->id, msg);
                cli_diags(&r->diags);
                return cli_exit_code(st);
            }
        }
    }
    progress_end(prog);
    return 0;
}

int cmd_audit(int argc, char **argv)
{
    char formats[128], extensions[128], synopsis[256], summary[1536], where[1024];
    format_list(formats, sizeof formats, "|", false);
    format_list(extensions, sizeof extensions, ",", true);
    opt o[] = {
        {.name = "--rules", .kind = OPT_STRING, .unit = "FILE|NAME",
         .help = "rule set: a file ('-': standard input), or the NAME of one on the data path "
                 "(trackaudit rules lists them); by default containment", .text = DEFAULT_RULES},
        {.name = "--format", .kind = OPT_CHOICE, .unit = "", .help = "report format", .choices = formats,
         .text = ta_report_formats[0].name},
        {.name = "-o", .kind = OPT_STRING, .unit = "FILE",
         .help = "write the report here (atomically) instead of stdout; md: figures beside it"},
        {.name = "--speed-scale", .kind = OPT_NUMBER, .unit = "", .help = "what-if factor on every audit speed",
         .min = 0.5, .max = 2.0, .number = 1.0},
        {.name = "--reports-dir", .kind = OPT_STRING, .unit = "DIR",
         .help = "with no track argument, write the reports here", .text = REPORTS_DIR},
        {.name = "--quiet", .kind = OPT_FLAG, .unit = "",
         .help = "no progress on stderr (shown only when stderr is a terminal)"},
        {.name = "--jobs", .kind = OPT_INTEGER, .unit = "",
         .help = "sections audited in parallel (results do not depend on it)", .min = 1, .max = 64, .number = 1},
        OPT_ALLOW_OUTSIDE_PROFILES,
    };
    enum { O_RULES, O_FORMAT, O_OUT, O_SCALE, O_DIR, O_QUIET, O_JOBS, O_ANYWHERE };
    /* default: one job per online processor, at most 8 */
    long cpus = sysconf(_SC_NPROCESSORS_ONLN);
    o[O_JOBS].number = cpus < 1 ? 1 : cpus > 8 ? 8 : (double)cpus;
    const size_t n = sizeof o / sizeof o[0];
    const char **positional = malloc((size_t)(argc > 0 ? argc : 1) * sizeof *positional);
    if (!positional)
        return cli_fail("audit", TA_ERR_NOMEM, "out of memory");
    size_t n_pos = 0;
    bool help;
    if (opts_parse("audit", o, n, argc, argv, 2, positional, (size_t)argc, &n_pos, &help) != 0) {
        free(positional);
        return 2;
    }
    if (help) {
        free(positional);
        snprintf(synopsis, sizeof synopsis, "[TRACK.yaml ...] [--rules FILE] [--format %s] [-o FILE]", formats);
        snprintf(summary, sizeof summary,
                 "Audit every fillet location of the tracks: PASS or FAIL per section.\n"
                 "With no track argument: every tracks/*.yaml, summary on stdout, reports written to\n"
                 "reports/NAME.{%s} and the Markdown reports' figures to reports/NAME-*.svg,\n"
                 "all or nothing (a reports directory is locked: a second run waits for the first).\n"
                 "'-' as a track or --rules reads standard input; '--' ends the options.\n"
                 "The report date is SOURCE_DATE_EPOCH when set, else now (UTC); with no track argument,\n"
                 "a track's reports that would change only in their date keep it (nothing is rewritten).\n"
                 "A profile_file stays inside its track file's folder unless --allow-outside-profiles.\n"
                 "The default rules (rules/containment.yaml) and tracks (tracks/) are searched\n"
                 "%s (see trackaudit --help).\n"
                 "Exit 0 all pass, 1 any fails, 2 bad input or output, 3 numerical failure or out of memory.",
                 extensions, cli_data_search_path(where, sizeof where));
        opts_help("audit", synopsis, summary, o, n);
        return 0;
    }
    const int default_mode = n_pos == 0;
    if (default_mode && o[O_OUT].seen) {
        free(positional);
        return cli_fail("audit", TA_ERR_INPUT, "-o: needs track files (with none, reports go to %s/)",
                        o[O_DIR].text);
    }
    if (!default_mode && o[O_DIR].seen) {
        free(positional);
        return cli_fail("audit", TA_ERR_INPUT, "--reports-dir: only with no track files (use -o FILE)");
    }
    const ta_report_format *fmt = ta_report_format_find(o[O_FORMAT].text); /* opts_parse checked the name */
    const int want_figures = default_mode || fmt->needs_figures;
    char date[32];
    if (report_date(date, sizeof date) != 0) {
        free(positional);
        return 2;
    }
    char **listed = NULL, *tracks_dir = NULL;
    int n_listed = 0;
    const char **paths = positional;
    size_t n_paths = n_pos;
    if (default_mode) {
        n_listed = list_tracks(&listed, &tracks_dir);
        if (n_listed <= 0) {
            if (n_listed == 0)
                cli_error("audit", "no *.yaml track files in %s/", tracks_dir);
            free(tracks_dir);
            free(positional);
            return 2;
        }
        paths = (const char **)listed;
        n_paths = (size_t)n_listed;
    }

    /* the default rules from the data search path (datadir.h); "" when found
     * nowhere, and load says where it looked */
    bool rules_nomem = false, rules_by_name = false;
    char *rules_found = o[O_RULES].seen ? cli_rules_resolve(o[O_RULES].text, &rules_by_name, &rules_nomem)
                                        : cli_data_find(DEFAULT_RULES, false, &rules_nomem);
    if (rules_found || !o[O_RULES].seen)
        o[O_RULES].text = rules_found ? rules_found : "";

    int rc = 0;
    run_state r;
    memset(&r, 0, sizeof r);
    ta_diag_init(&r.diags);
    r.n = n_paths;
    r.rules_found = !o[O_RULES].seen || rules_by_name;
    r.tracks_listed = default_mode;
    r.track_in = calloc(n_paths, sizeof *r.track_in);
    r.tracks = calloc(n_paths, sizeof *r.tracks);
    r.audits = calloc(n_paths, sizeof *r.audits);
    r.hashes = calloc(n_paths, sizeof *r.hashes);
    r.figs = calloc(n_paths, sizeof *r.figs);
    r.out = cli_output_create("audit");
    progress prog = {isatty(STDERR_FILENO) && !o[O_QUIET].seen, "section", 0, 0, 0};
    ta_audit_options aopt;
    ta_audit_options_defaults(&aopt);
    aopt.speed_scale = o[O_SCALE].number;
    aopt.threads = (int)o[O_JOBS].number;
    if (!r.track_in || !r.tracks || !r.audits || !r.hashes || !r.figs || !r.out || rules_nomem) {
        rc = cli_fail("audit", TA_ERR_NOMEM, "out of memory");
        goto done;
    }

    /* 1. load, and check the output before the work */
    ta_track_load_options lo = {o[O_ANYWHERE].seen};
    rc = load(&r, o[O_RULES].text, paths, &aopt, &lo);
    if (rc == 0 && default_mode) {
        /* a missing reports directory is made (one level, as mkdir does); an
         * error names the directory, and says when it is the default */
        char prefix[160];
        if (o[O_DIR].seen)
            snprintf(prefix, sizeof prefix, "--reports-dir ");
        else
            snprintf(prefix, sizeof prefix, "the reports directory (the default, %s/; --reports-dir DIR to choose "
                     "another): ", REPORTS_DIR);
        struct stat dst;
        if (lstat(o[O_DIR].text, &dst) != 0 && errno == ENOENT && mkdir(o[O_DIR].text, 0777) != 0) {
            rc = cli_fail("audit", TA_ERR_IO, "%s%s: cannot create it: %s", prefix, o[O_DIR].text, strerror(errno));
            goto done;
        }
        rc = cli_output_rc("audit", r.out, ta_output_check_dir(r.out, o[O_DIR].text), prefix);
        if (rc == 0)
            rc = cli_output_rc("audit", r.out, ta_output_lock_dir(r.out, o[O_DIR].text), "");
    } else if (rc == 0 && o[O_OUT].seen)
        rc = cli_output_rc("audit", r.out, ta_output_check_target(r.out, o[O_OUT].text, fmt->figure_files), "-o ");
    if (rc != 0)
        goto done;
    ta_audit_trail trail;
    memset(&trail, 0, sizeof trail);
    trail.date_utc = date;
    trail.tracks = r.hashes;
    trail.rules.path = r.rules_in.name;
    memcpy(trail.rules.sha256, r.rules_in.sha256, sizeof trail.rules.sha256);

    /* 2. audit; 3. figures */
    rc = audit_all(&r, &aopt, &prog, &trail.sim);
    if (rc == 0 && want_figures)
        rc = figures_all(&r, &prog);
    if (rc != 0)
        goto done;

    /* 4. write */
    ta_audit_run run = {TA_VERSION, &r.rules, r.audits, n_paths, aopt.speed_scale};
    ta_report_doc doc = {&run, &trail, want_figures ? r.figs : NULL, NULL};
    if (default_mode) {
        const char *epoch = getenv("SOURCE_DATE_EPOCH");
        rc = write_default_reports(r.out, &doc, o[O_DIR].text, !epoch || !*epoch);
        if (rc == 0)
            rc = write_stdout(fmt, &doc);
        if (rc == 0) {
            if (strcmp(fmt->name, "text") == 0) { /* a terminal summary, not a report */
                fputs("reports written to ", stdout);
                ta_text_write(stdout, o[O_DIR].text);
                printf("/ (%s per track; svg figures)\n", format_list(extensions, sizeof extensions, ", ", true));
            }
        }
    } else if (o[O_OUT].seen) {
        rc = write_report_file(r.out, &doc, fmt, o[O_OUT].text);
    } else {
        rc = write_stdout(fmt, &doc);
    }
    if (rc == 0) {
        size_t sections, pass, fail;
        ta_audit_totals(&run, &sections, &pass, &fail);
        rc = fail ? 1 : 0;
        for (size_t i = 0; i < n_paths; i++)
            if (!ta_track_audit_passes(&r.audits[i]))
                rc = 1; /* a track-level flag (speed or load limit, design speed) */
    }

done:
    run_free(&r);
    free(rules_found);
    free(tracks_dir);
    for (int i = 0; i < n_listed; i++)
        free(listed[i]);
    free(listed);
    free(positional);
    return rc;
}
