/*
 * cmd_validate.c - `validate FILE...`: check track and rule files without
 * simulating.  Each file is read once (type and size checked before reading,
 * so /dev/zero or a 1 TB sparse file is refused at once; pipes, FIFOs and "-"
 * work), and the parsed document decides whether it is a rule set or a track.
 * Exit 0 all valid, 2 otherwise.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../base/ta_text.h"
#include "../io/ta_input.h"
#include "cli_error.h"
#include "commands.h"
#include "datadir.h"
#include "options.h"
#include "ta_model.h"

int cmd_validate(int argc, char **argv)
{
    const char **files = malloc((size_t)(argc > 0 ? argc : 1) * sizeof *files);
    if (!files)
        return cli_fail("validate", TA_ERR_NOMEM, "out of memory");
    size_t n_files = 0;
    bool help;
    opt o[] = {OPT_ALLOW_OUTSIDE_PROFILES};
    if (opts_parse("validate", o, 1, argc, argv, 2, files, (size_t)argc, &n_files, &help) != 0) {
        free(files);
        return 2;
    }
    if (help || n_files == 0) {
        free(files);
        if (!help) {
            cli_error("validate", "no files given (usage: trackaudit validate FILE...)");
            return 2;
        }
        opts_help("validate", "FILE...",
                  "Check track and rule files without simulating.  A document with a top-level key only\n"
                  "rule sets have (speed, entry_angle_deg, containment, fillets, ...) is a rule set, else\n"
                  "a track.  '-' reads standard input.  Exit 0 all valid, 2 otherwise.",
                  o, 1);
        return 0;
    }
    ta_diag_list diags;
    ta_diag_init(&diags);
    int bad = 0, stdin_used = 0;
    ta_track_load_options lo = {o[0].seen};
    for (size_t i = 0; i < n_files; i++) {
        if (strcmp(files[i], "-") == 0 && stdin_used++) {
            ta_diag_add(&diags, TA_STDIN_NAME, 0, 0, "", "standard input ('-') given more than once");
            bad = 1;
            continue;
        }
        ta_input in;
        if (ta_input_read(files[i], &in, &diags) != TA_OK) {
            bad = 1;
            continue;
        }
        if (ta_is_rules_document(in.data, in.len)) {
            ta_rules r;
            if (ta_rules_parse(in.name, in.data, in.len, &r, &diags) == TA_OK) {
                ta_text_write(stdout, in.name);
                fputs(": ok: rules '", stdout);
                ta_text_write(stdout, r.name);
                fputs("'\n", stdout);
                ta_rules_free(&r);
            } else {
                bad = 1;
            }
        } else {
            ta_track t;
            if (ta_track_parse_opt(in.name, in.data, in.len, &lo, &t, &diags) == TA_OK) {
                ta_text_write(stdout, in.name);
                fputs(": ok: track '", stdout);
                ta_text_write(stdout, t.name);
                printf("', %zu sections\n", t.n_sections);
                ta_track_free(&t);
            } else {
                bad = 1;
            }
        }
        ta_input_free(&in);
    }
    cli_diags(&diags);
    ta_diag_free(&diags);
    free(files);
    return bad ? 2 : 0;
}

/* ------------------------------------------------------------- rules */

typedef struct {
    int n;                      /* rule sets listed */
    size_t width;               /* the name column: the longest name and 2 spaces (a first pass finds it) */
    bool print;
} rules_list;

static void list_one(const char *name, const char *path, void *arg)
{
    rules_list *l = arg;
    size_t len = name ? strlen(name) : 0;
    if (!l->print) {
        if (len + 2 > l->width)
            l->width = len + 2;
        return;
    }
    ta_text_write(stdout, name);
    printf("%*s", l->width > len ? (int)(l->width - len) : 2, "");   /* a file added between the passes */
    ta_text_write(stdout, path);
    putchar('\n');
    l->n++;
}

/* `rules`: the rule sets on the data search path, by the name --rules takes. */
int cmd_rules(int argc, char **argv)
{
    bool help;
    size_t n_pos = 0;
    const char *pos[1];
    char where[1024];
    if (opts_parse("rules", NULL, 0, argc, argv, 2, pos, 0, &n_pos, &help) != 0)
        return 2;
    if (help) {
        char summary[1400];
        snprintf(summary, sizeof summary,
                 "List the rule sets on the data search path (rules/*.yaml, searched %s):\n"
                 "one line each, its NAME (what --rules NAME takes) and its file.",
                 cli_data_search_path(where, sizeof where));
        opts_help("rules", "", summary, NULL, 0);
        return 0;
    }
    rules_list l = { .n = 0, .width = 16, .print = false };
    int found = cli_rules_each(list_one, &l);   /* the names' width, then the lines */
    l.print = true;
    if (found == 0)
        found = cli_rules_each(list_one, &l);
    if (found != 0)
        return cli_fail("rules", TA_ERR_INPUT, "no rules/ directory found, searched %s (or out of memory)",
                        cli_data_search_path(where, sizeof where));
    if (l.n == 0)
        return cli_fail("rules", TA_ERR_INPUT, "no rules/*.yaml found, searched %s",
                        cli_data_search_path(where, sizeof where));
    return 0;
}
