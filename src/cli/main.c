/*
 * main.c - the trackaudit command line: dispatch to a subcommand.
 */
#include <stdio.h>
#include <string.h>

#include "cli_error.h"
#include "commands.h"
#include "datadir.h"
#include "output_file.h"

static void usage(FILE *out)
{
    fputs("usage: trackaudit COMMAND [options]\n"
          "\n"
          "Audit ice sliding tracks for launch by the inside-wall fillet (Hubbard, \"Luge Track Safety\").\n"
          "\n"
          "commands:\n"
          "  audit [TRACK.yaml ...]   pass/fail report per fillet location (default: every track in tracks/)\n"
          "  validate FILE...         check track and rule files without simulating\n"
          "  simulate                 one runner contact with a fillet and its flight\n"
          "  sweep                    a range of entry angles (the paper's Fig. 6)\n"
          "  critical                 the smallest entry angle whose flight reaches the wall\n"
          "  sensitivity              elasticities of the zenith height and the critical angle\n"
          "  fit-profile FILE.csv     fit floor, wall and a circular fillet to a measured cross-section\n"
          "  speed TRACK.yaml         predicted speed and load along the track's centreline\n"
          "  calibrate TRACK.yaml     fit friction and drag area to the track's split times\n"
          "  ride TRACK.yaml          one sled over the whole track surface: its line, banks and contacts\n"
          "  rules                    the rule sets on the data path, by the name --rules takes\n"
          "\n"
          "Run 'trackaudit COMMAND --help' for a command's options.\n"
          "  --help       this text\n"
          "  --version    print the version\n"
          "\n"
          "Exit status: 0 success (audit: every section passes), 1 audit: a section fails,\n"
          "2 bad input or usage, 3 the run could not be completed (numerical failure, out of memory).\n",
          out);
    /* where the defaults come from, as this run would find them */
    char where[1024];
    fprintf(out,
            "\n"
            "Default rules (rules/containment.yaml) and tracks (tracks/*.yaml) are searched\n"
            "%s;\n"
            "TRACKAUDIT_DATA=DIR searches DIR only.  Manual: man trackaudit.\n",
            cli_data_search_path(where, sizeof where));
}

static int run(int argc, char **argv)
{
    if (argc < 2) {
        usage(stderr);
        return 2;
    }
    const char *cmd = argv[1];
    if (strcmp(cmd, "--help") == 0 || strcmp(cmd, "-h") == 0 || strcmp(cmd, "help") == 0) {
        usage(stdout);
        return 0;
    }
    if (strcmp(cmd, "--version") == 0) {
        printf("trackaudit %s\n", TA_VERSION);
        return 0;
    }
    if (strcmp(cmd, "simulate") == 0)
        return cmd_simulate(argc, argv);
    if (strcmp(cmd, "sweep") == 0)
        return cmd_sweep(argc, argv);
    if (strcmp(cmd, "critical") == 0)
        return cmd_critical(argc, argv);
    if (strcmp(cmd, "sensitivity") == 0)
        return cmd_sensitivity(argc, argv);
    if (strcmp(cmd, "audit") == 0)
        return cmd_audit(argc, argv);
    if (strcmp(cmd, "validate") == 0)
        return cmd_validate(argc, argv);
    if (strcmp(cmd, "fit-profile") == 0)
        return cmd_fit_profile(argc, argv);
    if (strcmp(cmd, "speed") == 0)
        return cmd_speed(argc, argv);
    if (strcmp(cmd, "calibrate") == 0)
        return cmd_calibrate(argc, argv);
    if (strcmp(cmd, "ride") == 0)
        return cmd_ride(argc, argv);
    if (strcmp(cmd, "rules") == 0)
        return cmd_rules(argc, argv);
    cli_error(NULL, "unknown command '%s' (see 'trackaudit --help')", cmd);
    return 2;
}

int main(int argc, char **argv)
{
    /* a closed stdout makes writes fail (and is reported), never sends them
     * into the first file the run opens */
    ta_output_guard_std_fds();
    int rc = run(argc, argv);
    /* every write to stdout is checked, the last ones at fflush/fclose: a
     * failure is a message and exit 2, as in GNU coreutils' close_stdout */
    if (cli_output_close_stdout() != 0)
        rc = CLI_EXIT_INPUT;
    return rc;
}
