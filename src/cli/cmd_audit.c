/*
 * cmd_audit.c - `audit` and `validate`: the user's main job.
 *
 * Order of work, so that bad input never produces partial output:
 *   1. load the rules and every track, collecting all diagnostics, and take
 *      the SHA-256 of every input file for the audit trail;
 *   2. audit every track (a numerical failure stops here, nothing written),
 *      then compute the figures if an HTML or Markdown report is written;
 *   3. write the reports to temporary files, then rename them all into place.
 * Progress ("audit: section 3/12") goes to stderr only when it is a terminal,
 * and not with --quiet.  The report date is SOURCE_DATE_EPOCH when set (so
 * that reports are reproducible), else the current time.
 * Exit: 0 all sections pass, 1 any fails, 2 bad input or usage, 3 numerical failure.
 */
#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "cli_error.h"
#include "commands.h"
#include "options.h"
#include "output_file.h"
#include "ta_audit.h"
#include "ta_document.h"
#include "ta_figures.h"
#include "ta_model.h"
#include "ta_report.h"
#include "ta_sha256.h"

#define DEFAULT_RULES "rules/containment.yaml"
#define TRACKS_DIR "tracks"
#define REPORTS_DIR "reports"
#define MAX_TRACKS 256

/* The report formats' names from the library's table (ta_report_formats),
 * joined by sep: "text|json|md|html" for --format, or their file extensions. */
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

/* Every *.yaml in tracks/, sorted (so runs are reproducible).  Returns the
 * count, or -1 after printing an error. */
static int list_tracks(char **paths, int max)
{
    DIR *d = opendir(TRACKS_DIR);
    if (!d) {
        cli_error("audit", "cannot open the %s/ directory (run from the project root, or name the track files)",
                     TRACKS_DIR);
        return -1;
    }
    int n = 0;
    struct dirent *e;
    while ((e = readdir(d)) != NULL) {
        size_t len = strlen(e->d_name);
        if (len < 6 || strcmp(e->d_name + len - 5, ".yaml") != 0 || e->d_name[0] == '.')
            continue;
        if (n == max) {
            cli_error("audit", "more than %d track files in %s/", max, TRACKS_DIR);
            closedir(d);
            for (int i = 0; i < n; i++)
                free(paths[i]);
            return -1;
        }
        size_t need = strlen(TRACKS_DIR) + len + 2;
        paths[n] = malloc(need);
        if (!paths[n])
            break;
        snprintf(paths[n], need, "%s/%s", TRACKS_DIR, e->d_name);
        n++;
    }
    closedir(d);
    qsort(paths, (size_t)n, sizeof *paths, cmp_str);
    return n;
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

/* dir/name, malloc'd */
static char *join(const char *dir, const char *name)
{
    size_t need = strlen(dir) + strlen(name) + 2;
    char *p = malloc(need);
    if (p)
        snprintf(p, need, "%s/%s", dir, name);
    return p;
}

/* ---------------------------------------------------- reports to files */

/* A set of output files committed together: all renamed into place only
 * after every one of them was written. */
typedef struct {
    output_file *files;
    size_t n, cap;
    int rc;
} output_set;

static FILE *set_open(output_set *s, char *path /* freed here */)
{
    if (s->rc != 0 || !path) {
        free(path);
        if (s->rc == 0) {
            s->rc = cli_fail("audit", TA_ERR_NOMEM, "out of memory");
        }
        return NULL;
    }
    if (s->n == s->cap) {
        size_t cap = s->cap ? 2 * s->cap : 16;
        output_file *p = realloc(s->files, cap * sizeof *p);
        if (!p) {
            free(path);
            s->rc = cli_fail("audit", TA_ERR_NOMEM, "out of memory");
            return NULL;
        }
        s->files = p;
        s->cap = cap;
    }
    s->rc = output_open(&s->files[s->n], path);
    free(path);
    if (s->rc != 0)
        return NULL;
    return s->files[s->n++].fp;
}

static void set_close(output_set *s)
{
    if (s->rc == 0 && s->n > 0 && s->files[s->n - 1].fp) {
        s->rc = output_finish(&s->files[s->n - 1]);
        if (s->rc != 0)
            s->n--; /* output_finish discarded it */
    }
}

static int set_commit(output_set *s)
{
    for (size_t i = 0; i < s->n; i++) {
        if (s->rc == 0)
            s->rc = output_commit(&s->files[i]);
        else
            output_discard(&s->files[i]);
    }
    free(s->files);
    return s->rc;
}

/* The SVG figures of a Markdown report, in dir, named after base. */
static void write_figures(output_set *s, const ta_report_doc *doc, const char *dir, const char *base)
{
    const ta_audit_run *run = doc->run;
    for (size_t i = 0; s->rc == 0 && i < run->n_tracks; i++) {
        size_t off = ta_doc_section_offset(doc, i);
        for (size_t k = 0; s->rc == 0 && k < run->tracks[i].n_findings; k++) {
            if (!doc->figures[i][k].available)
                continue;
            for (int kind = 0; s->rc == 0 && kind < TA_FIG_KIND_COUNT; kind++) {
                char name[512];
                if (ta_figure_file_name(name, sizeof name, base, off + k + 1, run->tracks[i].findings[k].section->id,
                                        (ta_fig_kind)kind) != 0) {
                    cli_error("audit", "figure file name too long for '%s'", base);
                    s->rc = 2;
                    break;
                }
                FILE *fp = set_open(s, join(dir, name));
                if (!fp)
                    break;
                ta_write_figure_svg(fp, doc, i, k, (ta_fig_kind)kind);
                set_close(s);
            }
        }
    }
}

/* dir/NAME.EXT per track in every format, and the figure files of the
 * formats that have them. */
static int write_default_reports(const ta_report_doc *doc, const char *dir)
{
    bool figure_files = false;
    for (size_t k = 0; k < ta_report_format_count; k++)
        figure_files |= ta_report_formats[k].figure_files;
    const ta_audit_run *run = doc->run;
    output_set s = {NULL, 0, 0, 0};
    for (size_t i = 0; s.rc == 0 && i < run->n_tracks; i++) {
        ta_audit_run one_run = *run;
        one_run.tracks = &run->tracks[i];
        one_run.n_tracks = 1;
        ta_audit_trail one_trail;
        if (doc->trail) {
            one_trail = *doc->trail;
            one_trail.tracks = &doc->trail->tracks[i];
        }
        char *base = stem(run->tracks[i].track->file, ".yaml");
        ta_report_doc one = {&one_run, doc->trail ? &one_trail : NULL, &doc->figures[i], base};
        for (size_t k = 0; base && s.rc == 0 && k < ta_report_format_count; k++) {
            const ta_report_format *fmt = &ta_report_formats[k];
            size_t need = strlen(base) + strlen(fmt->extension) + 2;
            char *name = malloc(need);
            if (name)
                snprintf(name, need, "%s.%s", base, fmt->extension);
            FILE *fp = set_open(&s, name ? join(dir, name) : NULL);
            free(name);
            if (!fp)
                break;
            fmt->write(fp, &one);
            set_close(&s);
        }
        if (!base) {
            if (s.rc == 0)
                s.rc = cli_fail("audit", TA_ERR_NOMEM, "out of memory");
        } else if (figure_files) {
            write_figures(&s, &one, dir, base);
        }
        free(base);
    }
    return set_commit(&s);
}

/* One report at path; a format with figure files gets them beside it. */
static int write_report_file(const ta_report_doc *doc, const ta_report_format *fmt, const char *path)
{
    output_set s = {NULL, 0, 0, 0};
    char *dir = NULL, *base = NULL;
    ta_report_doc d = *doc;
    if (fmt->figure_files) {
        const char *slash = strrchr(path, '/');
        size_t dl = slash ? (size_t)(slash - path) : 1;
        char ext[32];
        snprintf(ext, sizeof ext, ".%s", fmt->extension);
        dir = malloc(dl + 1);
        base = stem(path, ext);
        if (dir) {
            memcpy(dir, slash ? path : ".", dl);
            dir[dl] = '\0';
        }
        if (!dir || !base) {
            free(dir);
            free(base);
            return cli_fail("audit", TA_ERR_NOMEM, "out of memory");
        }
        d.figure_base = base;
    }
    size_t len = strlen(path);
    char *copy = malloc(len + 1);
    if (copy)
        memcpy(copy, path, len + 1);
    FILE *fp = set_open(&s, copy);
    if (fp) {
        fmt->write(fp, &d);
        set_close(&s);
    }
    if (fmt->figure_files)
        write_figures(&s, &d, dir, base);
    free(dir);
    free(base);
    return set_commit(&s);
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

static int hash_file(const char *path, ta_trail_file *out)
{
    char msg[512];
    out->path = path;
    if (ta_sha256_file(path, out->sha256, msg, sizeof msg) != TA_OK) {
        cli_error(NULL, "%s", msg);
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

int cmd_audit(int argc, char **argv)
{
    char formats[128], extensions[128], synopsis[256], summary[768];
    format_list(formats, sizeof formats, "|", false);
    format_list(extensions, sizeof extensions, ",", true);
    opt o[] = {
        {"--rules", OPT_STRING, "FILE", "rule set", false, 0, 0, false, false, NULL, false, 0, DEFAULT_RULES},
        {"--format", OPT_CHOICE, "", "report format", false, 0, 0, false, false, formats, false, 0,
         ta_report_formats[0].name},
        {"-o", OPT_STRING, "FILE", "write the report here (atomically) instead of stdout; md: figures beside it",
         false, 0, 0, false, false, NULL, false, 0, NULL},
        {"--speed-scale", OPT_NUMBER, "", "what-if factor on every audit speed", false, 0.5, 2.0, false, false,
         NULL, false, 1.0, NULL},
        {"--reports-dir", OPT_STRING, "DIR", "with no track argument, write the reports here", false, 0, 0, false,
         false, NULL, false, 0, REPORTS_DIR},
        {"--quiet", OPT_FLAG, "", "no progress on stderr (shown only when stderr is a terminal)", false, 0, 0, false,
         false, NULL, false, 0, NULL},
        {"--jobs", OPT_INTEGER, "", "sections audited in parallel (results do not depend on it)", false, 1, 64,
         false, false, NULL, false, 1, NULL},
    };
    enum { O_RULES, O_FORMAT, O_OUT, O_SCALE, O_DIR, O_QUIET, O_JOBS };
    /* default: one job per online processor, at most 8 */
    long cpus = sysconf(_SC_NPROCESSORS_ONLN);
    o[O_JOBS].number = cpus < 1 ? 1 : cpus > 8 ? 8 : (double)cpus;
    const size_t n = sizeof o / sizeof o[0];
    const char *positional[MAX_TRACKS];
    size_t n_pos = 0;
    bool help;
    if (opts_parse("audit", o, n, argc, argv, 2, positional, MAX_TRACKS, &n_pos, &help) != 0)
        return 2;
    if (help) {
        snprintf(synopsis, sizeof synopsis, "[TRACK.yaml ...] [--rules FILE] [--format %s] [-o FILE]", formats);
        snprintf(summary, sizeof summary,
                 "Audit every fillet location of the tracks: PASS or FAIL per section.\n"
                 "With no track argument: every tracks/*.yaml, summary on stdout, reports written to\n"
                 "reports/NAME.{%s} and the Markdown reports' figures to reports/NAME-*.svg.\n"
                 "The report date is SOURCE_DATE_EPOCH when set, else now (UTC).\n"
                 "Exit 0 all pass, 1 any fails, 2 bad input, 3 numerical failure or out of memory.",
                 extensions);
        opts_help("audit", synopsis, summary, o, n);
        return 0;
    }
    const int default_mode = n_pos == 0;
    if (default_mode && o[O_OUT].seen) {
        cli_error("audit", "-o: needs track files (with none, reports go to %s/)", o[O_DIR].text);
        return 2;
    }
    if (!default_mode && o[O_DIR].seen) {
        cli_error("audit", "--reports-dir: only with no track files (use -o FILE)");
        return 2;
    }
    const ta_report_format *fmt = ta_report_format_find(o[O_FORMAT].text); /* opts_parse checked the name */
    const int want_figures = default_mode || fmt->needs_figures;
    char date[32];
    if (report_date(date, sizeof date) != 0)
        return 2;

    char *listed[MAX_TRACKS];
    int n_listed = 0;
    const char **paths = positional;
    size_t n_paths = n_pos;
    if (default_mode) {
        n_listed = list_tracks(listed, MAX_TRACKS);
        if (n_listed < 0)
            return 2;
        if (n_listed == 0) {
            cli_error("audit", "no *.yaml track files in %s/", TRACKS_DIR);
            return 2;
        }
        paths = (const char **)listed;
        n_paths = (size_t)n_listed;
    }

    int rc = 0;
    ta_diag_list diags;
    ta_diag_init(&diags);
    ta_rules rules;
    memset(&rules, 0, sizeof rules);
    ta_track *tracks = calloc(n_paths, sizeof *tracks);
    ta_track_audit *audits = calloc(n_paths, sizeof *audits);
    ta_trail_file *hashes = calloc(n_paths, sizeof *hashes);
    ta_section_figures **figs = calloc(n_paths, sizeof *figs);
    ta_sim *sim = NULL;
    progress prog = {isatty(STDERR_FILENO) && !o[O_QUIET].seen, "section", 0, 0, 0};
    if (!tracks || !audits || !hashes || !figs) {
        rc = cli_fail("audit", TA_ERR_NOMEM, "out of memory");
        goto done;
    }

    /* 1. load everything, reporting every problem of every file */
    ta_audit_options aopt;
    ta_audit_options_defaults(&aopt);
    aopt.speed_scale = o[O_SCALE].number;
    int rules_bad = ta_rules_load(o[O_RULES].text, &rules, &diags) != TA_OK;
    int bad = rules_bad;
    for (size_t i = 0; i < n_paths; i++) {
        int track_bad = ta_track_load(paths[i], &tracks[i], &diags) != TA_OK;
        bad |= track_bad;
        /* what the audit can tell from the inputs alone, for every track, before
         * any simulation: all the input errors of the run at once */
        if (!rules_bad && !track_bad)
            bad |= ta_audit_check(&tracks[i], &rules, &aopt, &diags) != TA_OK;
    }
    if (bad) {
        cli_diags(&diags);
        rc = 2;
        goto done;
    }
    ta_audit_trail trail;
    memset(&trail, 0, sizeof trail);
    trail.date_utc = date;
    trail.tracks = hashes;
    rc = hash_file(rules.file, &trail.rules);
    for (size_t i = 0; rc == 0 && i < n_paths; i++)
        rc = hash_file(tracks[i].file, &hashes[i]);
    if (rc != 0)
        goto done;

    /* 2. audit, then the figures */
    char msg[512];
    ta_sim_settings_defaults(&trail.sim);
    sim = ta_sim_create(&trail.sim, msg, sizeof msg);
    if (!sim) {
        cli_error("audit", "%s", msg);
        rc = 3;
        goto done;
    }
    for (size_t i = 0; i < n_paths; i++)
        prog.total += tracks[i].n_sections;
    aopt.threads = (int)o[O_JOBS].number;
    track_progress tprog = {&prog, 0};
    aopt.progress = on_audited;
    aopt.progress_ctx = &tprog;
    for (size_t i = 0; i < n_paths; i++) {
        ta_status st = ta_audit_track(sim, &tracks[i], &rules, &aopt, &audits[i], &diags);
        tprog.offset += tracks[i].n_sections;
        if (st != TA_OK) {
            progress_end(&prog);
            cli_diags(&diags);
            rc = cli_exit_code(st);
            goto done;
        }
    }
    prog.what = "figures";
    prog.done = 0;
    for (size_t i = 0; want_figures && i < n_paths; i++) {
        figs[i] = calloc(audits[i].n_findings ? audits[i].n_findings : 1, sizeof *figs[i]);
        if (!figs[i]) {
            progress_end(&prog);
            rc = cli_fail("audit", TA_ERR_NOMEM, "out of memory");
            goto done;
        }
        for (size_t k = 0; k < audits[i].n_findings; k++) {
            on_section(k, audits[i].n_findings, &prog);
            const ta_finding *f = &audits[i].findings[k];
            ta_status st = ta_section_figures_compute(sim, &rules, f, &figs[i][k], msg, sizeof msg);
            if (st != TA_OK) {
                progress_end(&prog);
                ta_diag_add(&diags, tracks[i].file, f->section->line, f->section->col, "", "section '%s': %s",
                            f->section->id, msg);
                cli_diags(&diags);
                rc = cli_exit_code(st);
                goto done;
            }
        }
    }
    progress_end(&prog);

    /* 3. write */
    ta_audit_run run = {TA_VERSION, &rules, audits, n_paths, aopt.speed_scale};
    ta_report_doc doc = {&run, &trail, want_figures ? figs : NULL, NULL};
    if (default_mode) {
        rc = write_default_reports(&doc, o[O_DIR].text);
        if (rc == 0) {
            fmt->write(stdout, &doc);
            if (strcmp(fmt->name, "text") == 0) /* a terminal summary, not a report */
                printf("reports written to %s/ (%s per track; svg figures)\n", o[O_DIR].text,
                       format_list(extensions, sizeof extensions, ", ", true));
        }
    } else if (o[O_OUT].seen) {
        rc = write_report_file(&doc, fmt, o[O_OUT].text);
    } else {
        fmt->write(stdout, &doc);
    }
    if (rc == 0) {
        size_t sections, pass, fail;
        ta_audit_totals(&run, &sections, &pass, &fail);
        rc = fail ? 1 : 0;
    }

done:
    ta_sim_free(sim);
    for (size_t i = 0; figs && i < n_paths; i++) {
        for (size_t k = 0; figs[i] && k < audits[i].n_findings; k++)
            ta_section_figures_free(&figs[i][k]);
        free(figs[i]);
    }
    for (size_t i = 0; audits && i < n_paths; i++)
        ta_track_audit_free(&audits[i]);
    for (size_t i = 0; tracks && i < n_paths; i++)
        ta_track_free(&tracks[i]);
    free(figs);
    free(hashes);
    free(audits);
    free(tracks);
    ta_rules_free(&rules);
    ta_diag_free(&diags);
    for (int i = 0; i < n_listed; i++)
        free(listed[i]);
    return rc;
}

/* A rules file has a top-level `containment:` or `entry_angle_deg:` key; anything
 * else is read as a track (and gets the track loader's diagnostics). */
static int looks_like_rules(const char *path)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return 0;
    char line[512];
    int rules = 0;
    while (!rules && fgets(line, sizeof line, f))
        rules = strncmp(line, "containment:", 12) == 0 || strncmp(line, "entry_angle_deg:", 16) == 0;
    fclose(f);
    return rules;
}

int cmd_validate(int argc, char **argv)
{
    const char *files[MAX_TRACKS];
    size_t n_files = 0;
    bool help;
    if (opts_parse("validate", NULL, 0, argc, argv, 2, files, MAX_TRACKS, &n_files, &help) != 0)
        return 2;
    if (help || n_files == 0) {
        if (!help) {
            cli_error("validate", "no files given (usage: trackaudit validate FILE...)");
            return 2;
        }
        opts_help("validate", "FILE...",
                     "Check track and rule files (a file with a top-level 'containment:' or 'entry_angle_deg:'\n"
                     "key is a rule set) without simulating.  Exit 0 all valid, 2 otherwise.",
                     NULL, 0);
        return 0;
    }
    ta_diag_list diags;
    ta_diag_init(&diags);
    int bad = 0;
    for (size_t i = 0; i < n_files; i++) {
        if (looks_like_rules(files[i])) {
            ta_rules r;
            if (ta_rules_load(files[i], &r, &diags) == TA_OK) {
                printf("%s: ok: rules '%s'\n", files[i], r.name);
                ta_rules_free(&r);
            } else {
                bad = 1;
            }
        } else {
            ta_track t;
            if (ta_track_load(files[i], &t, &diags) == TA_OK) {
                printf("%s: ok: track '%s', %zu sections\n", files[i], t.name, t.n_sections);
                ta_track_free(&t);
            } else {
                bad = 1;
            }
        }
    }
    cli_diags(&diags);
    ta_diag_free(&diags);
    return bad ? 2 : 0;
}
