/*
 * cmd_audit.c - `audit` and `validate`: the user's main job.
 *
 * Order of work, so that bad input never produces partial output:
 *   1. load the rules and every track, collecting all diagnostics;
 *   2. audit every track (a numerical failure stops here, nothing written);
 *   3. write the reports to temporary files, then rename them all into place.
 * Exit: 0 all sections pass, 1 any fails, 2 bad input or usage, 3 numerical failure.
 */
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "commands.h"
#include "options.h"
#include "output_file.h"
#include "ta_audit.h"
#include "ta_model.h"
#include "ta_report.h"

#define DEFAULT_RULES "rules/containment.yaml"
#define TRACKS_DIR "tracks"
#define REPORTS_DIR "reports"
#define MAX_TRACKS 256

typedef enum { FMT_TEXT, FMT_JSON, FMT_MD } report_format;

static report_format format_of(const char *name)
{
    return strcmp(name, "json") == 0 ? FMT_JSON : strcmp(name, "md") == 0 ? FMT_MD : FMT_TEXT;
}

static void write_report(FILE *out, report_format f, const ta_audit_run *run)
{
    switch (f) {
    case FMT_JSON: ta_write_audit_json(out, run); break;
    case FMT_MD: ta_write_audit_md(out, run); break;
    case FMT_TEXT: ta_write_audit_text(out, run); break;
    }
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
        ta_cli_error("audit", "cannot open the %s/ directory (run from the project root, or name the track files)",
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
            ta_cli_error("audit", "more than %d track files in %s/", max, TRACKS_DIR);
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

/* reports/<track file's base name without .yaml>.<ext> */
static char *report_path(const char *track_file, const char *ext)
{
    const char *base = strrchr(track_file, '/');
    base = base ? base + 1 : track_file;
    size_t len = strlen(base);
    if (len > 5 && strcmp(base + len - 5, ".yaml") == 0)
        len -= 5;
    size_t need = strlen(REPORTS_DIR) + len + strlen(ext) + 3;
    char *p = malloc(need);
    if (p)
        snprintf(p, need, "%s/%.*s.%s", REPORTS_DIR, (int)len, base, ext);
    return p;
}

/* Write run (one track each when per_track) into the default reports. */
static int write_default_reports(const ta_audit_run *run)
{
    static const struct {
        const char *ext;
        report_format fmt;
    } kinds[] = {{"json", FMT_JSON}, {"md", FMT_MD}, {"txt", FMT_TEXT}};
    enum { NKINDS = sizeof kinds / sizeof kinds[0] };
    size_t n_out = run->n_tracks * NKINDS;
    output_file *outs = calloc(n_out ? n_out : 1, sizeof *outs);
    if (!outs) {
        ta_cli_error("audit", "out of memory");
        return 2;
    }
    int rc = 0;
    size_t opened = 0;
    for (size_t i = 0; rc == 0 && i < run->n_tracks; i++) {
        ta_audit_run one = *run;
        one.tracks = &run->tracks[i];
        one.n_tracks = 1;
        for (size_t k = 0; rc == 0 && k < NKINDS; k++) {
            char *path = report_path(run->tracks[i].track->file, kinds[k].ext);
            if (!path) {
                rc = 2;
                break;
            }
            output_file *o = &outs[opened];
            rc = output_open(o, path);
            free(path);
            if (rc != 0)
                break;
            opened++;
            write_report(o->fp, kinds[k].fmt, &one);
            rc = output_finish(o);
        }
    }
    for (size_t i = 0; i < opened; i++) {
        if (rc == 0)
            rc = output_commit(&outs[i]);
        else
            output_discard(&outs[i]);
    }
    free(outs);
    return rc;
}

int cmd_audit(int argc, char **argv)
{
    opt o[] = {
        {"--rules", OPT_STRING, "FILE", "rule set", false, 0, 0, false, false, NULL, false, 0, DEFAULT_RULES},
        {"--format", OPT_CHOICE, "", "report format", false, 0, 0, false, false, "text|json|md", false, 0, "text"},
        {"-o", OPT_STRING, "FILE", "write the report here (atomically) instead of stdout", false, 0, 0, false,
         false, NULL, false, 0, NULL},
        {"--speed-scale", OPT_NUMBER, "", "what-if factor on every audit speed", false, 0.5, 2.0, false, false,
         NULL, false, 1.0, NULL},
    };
    enum { O_RULES, O_FORMAT, O_OUT, O_SCALE };
    const size_t n = sizeof o / sizeof o[0];
    const char *positional[MAX_TRACKS];
    size_t n_pos = 0;
    bool help;
    if (ta_opts_parse("audit", o, n, argc, argv, 2, positional, MAX_TRACKS, &n_pos, &help) != 0)
        return 2;
    if (help) {
        ta_opts_help("audit", "[TRACK.yaml ...] [--rules FILE] [--format text|json|md] [-o FILE]",
                     "Audit every fillet location of the tracks: PASS or FAIL per section.\n"
                     "With no track argument: every tracks/*.yaml, summary on stdout, reports written to\n"
                     "reports/NAME.{json,md,txt}.  Exit 0 all pass, 1 any fails, 2 bad input, 3 numerical failure.",
                     o, n);
        return 0;
    }
    const int default_mode = n_pos == 0;
    if (default_mode && o[O_OUT].seen) {
        ta_cli_error("audit", "-o: needs track files (with none, reports go to %s/)", REPORTS_DIR);
        return 2;
    }

    char *listed[MAX_TRACKS];
    int n_listed = 0;
    const char **paths = positional;
    size_t n_paths = n_pos;
    if (default_mode) {
        n_listed = list_tracks(listed, MAX_TRACKS);
        if (n_listed < 0)
            return 2;
        if (n_listed == 0) {
            ta_cli_error("audit", "no *.yaml track files in %s/", TRACKS_DIR);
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
    ta_sim *sim = NULL;
    if (!tracks || !audits) {
        ta_cli_error("audit", "out of memory");
        rc = 2;
        goto done;
    }

    /* 1. load everything, reporting every problem of every file */
    int bad = ta_rules_load(o[O_RULES].text, &rules, &diags) != TA_OK;
    for (size_t i = 0; i < n_paths; i++)
        bad |= ta_track_load(paths[i], &tracks[i], &diags) != TA_OK;
    if (bad) {
        ta_diag_print_all(stderr, &diags);
        rc = 2;
        goto done;
    }

    /* 2. audit */
    char msg[256];
    sim = ta_sim_create(NULL, msg, sizeof msg);
    if (!sim) {
        ta_cli_error("audit", "%s", msg);
        rc = 3;
        goto done;
    }
    ta_audit_options aopt;
    ta_audit_options_defaults(&aopt);
    aopt.speed_scale = o[O_SCALE].number;
    for (size_t i = 0; i < n_paths; i++) {
        ta_status st = ta_audit_track(sim, &tracks[i], &rules, &aopt, &audits[i], &diags);
        if (st != TA_OK) {
            ta_diag_print_all(stderr, &diags);
            rc = st == TA_ERR_INPUT ? 2 : 3;
            goto done;
        }
    }

    /* 3. write */
    ta_audit_run run = {TA_VERSION, &rules, audits, n_paths, aopt.speed_scale};
    report_format fmt = format_of(o[O_FORMAT].text);
    if (default_mode) {
        rc = write_default_reports(&run);
        if (rc == 0) {
            write_report(stdout, fmt, &run);
            if (fmt == FMT_TEXT)
                printf("reports written to %s/ (json, md, txt per track)\n", REPORTS_DIR);
        }
    } else if (o[O_OUT].seen) {
        output_file out;
        rc = output_open(&out, o[O_OUT].text);
        if (rc == 0) {
            write_report(out.fp, fmt, &run);
            rc = output_finish(&out);
            if (rc == 0)
                rc = output_commit(&out);
        }
    } else {
        write_report(stdout, fmt, &run);
    }
    if (rc == 0) {
        size_t sections, pass, fail;
        ta_audit_totals(&run, &sections, &pass, &fail);
        rc = fail ? 1 : 0;
    }

done:
    ta_sim_free(sim);
    for (size_t i = 0; audits && i < n_paths; i++)
        ta_track_audit_free(&audits[i]);
    for (size_t i = 0; tracks && i < n_paths; i++)
        ta_track_free(&tracks[i]);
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
    if (ta_opts_parse("validate", NULL, 0, argc, argv, 2, files, MAX_TRACKS, &n_files, &help) != 0)
        return 2;
    if (help || n_files == 0) {
        if (!help) {
            ta_cli_error("validate", "no files given (usage: trackaudit validate FILE...)");
            return 2;
        }
        ta_opts_help("validate", "FILE...",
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
    ta_diag_print_all(stderr, &diags);
    ta_diag_free(&diags);
    return bad ? 2 : 0;
}
