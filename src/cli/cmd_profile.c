/*
 * cmd_profile.c - `fit-profile FILE.csv`: the circle fit of a measured
 * cross-section (floor line, wall line, circular fillet; ta_profile.h).
 * Everything is computed before anything is written.
 */
#include <stdio.h>
#include <string.h>

#include "../base/ta_text.h"
#include "cli_error.h"
#include "commands.h"
#include "options.h"
#include "ta_profile.h"
#include "ta_report.h"

int cmd_fit_profile(int argc, char **argv)
{
    opt o[] = {
        {.name = "--format", .kind = OPT_CHOICE, .unit = "", .help = "output format", .choices = "text|json",
         .text = "text"},
    };
    const size_t n = sizeof o / sizeof o[0];
    const char *files[1];
    size_t n_files = 0;
    bool help;
    if (opts_parse("fit-profile", o, n, argc, argv, 2, files, 1, &n_files, &help) != 0)
        return 2;
    if (help) {
        opts_help("fit-profile", "FILE.csv [--format text|json]",
                     "Fit floor line + wall line + circular fillet to a measured cross-section (CSV with the\n"
                     "header y_m,z_m) by least squares on the geometric distance: the fillet radius with its\n"
                     "standard error, floor level and cross slope, wall position and lean, RMS residual and\n"
                     "non-circularity.",
                     o, n);
        return 0;
    }
    if (n_files != 1) {
        cli_error("fit-profile", "give one profile file (CSV with columns y_m,z_m)");
        return 2;
    }
    ta_diag_list diags;
    ta_diag_init(&diags);
    ta_profile_points pts;
    ta_status st = ta_profile_csv_load(files[0], &pts, &diags);
    if (st != TA_OK) {
        cli_diags(&diags);
        ta_diag_free(&diags);
        return cli_exit_code(st);
    }
    ta_diag_free(&diags);
    ta_profile *p;
    char msg[512];
    st = ta_profile_create(pts.y_m, pts.z_m, pts.n, &p, msg, sizeof msg);
    if (st != TA_OK) {
        ta_profile_points_free(&pts);
        return cli_fail("fit-profile", st, "%s: %s", files[0], msg);
    }
    if (strcmp(o[0].text, "json") == 0) {
        fputs("{\n", stdout);
        ta_write_profile_fit_json(stdout, p, "");
        fputs("}\n", stdout);
    } else {
        ta_write_profile_fit_text(stdout, p, files[0]);
        /* each outlier left out, where it was written */
        for (size_t k = 0; k < ta_profile_n_rejected(p); k++) {
            size_t i = ta_profile_rejected_index(p, k);
            fputs("  outlier left out: ", stdout);
            ta_text_write(stdout, files[0]);
            fprintf(stdout, ":%d: point %zu (%.4f, %.4f) m, more than 8 x %.2g m off the smooth curve of its "
                    "neighbours\n", pts.line[i], i, pts.y_m[i], pts.z_m[i], ta_profile_outlier_scale_m(p));
        }
    }
    ta_profile_points_free(&pts);
    ta_profile_free(p);
    return 0;
}
