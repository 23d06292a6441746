/*
 * options.h - command-line option tables for the trackaudit subcommands.
 *
 * Each subcommand declares a table of options; opts_parse fills it from argv
 * and checks every value against its range before anything is computed, so a
 * bad argument gives one clear line on stderr, nothing on stdout, and exit 2.
 */
#ifndef TA_CLI_OPTIONS_H
#define TA_CLI_OPTIONS_H

#include <stdbool.h>
#include <stddef.h>

typedef enum { OPT_NUMBER, OPT_INTEGER, OPT_CHOICE, OPT_STRING, OPT_FLAG } opt_kind;

typedef struct {
    const char *name;     /* "--turn-radius" */
    opt_kind kind;
    const char *unit;     /* "m", "m/s", "deg", "" */
    const char *help;
    bool required;
    double min, max;      /* allowed range for numbers */
    bool min_open, max_open; /* true: the bound itself is excluded */
    const char *choices;  /* "text|json|csv" for OPT_CHOICE */
    /* filled by parsing: */
    bool seen;
    double number;        /* default on input, value on output */
    const char *text;     /* default on input, value on output (choices, strings) */
} opt;

/* Parse argv[first..argc) into opts; positional arguments go to positional[]
 * (at most max_positional; NULL allowed when none are accepted).  Returns 0, or
 * 2 after printing one error line to stderr.  "--help" sets *help. */
int opts_parse(const char *command, opt *opts, size_t n_opts, int argc, char **argv, int first,
                  const char **positional, size_t max_positional, size_t *n_positional, bool *help);

/* Print an option table as help text. */
void opts_help(const char *command, const char *synopsis, const char *summary, const opt *opts,
                  size_t n_opts);

opt *opt_find(opt *opts, size_t n, const char *name);

/* The option of every command that loads tracks (ta_track_load_options). */
#define OPT_ALLOW_OUTSIDE_PROFILES_NAME "--allow-outside-profiles"
#define OPT_ALLOW_OUTSIDE_PROFILES                                                                               \
    {.name = OPT_ALLOW_OUTSIDE_PROFILES_NAME, .kind = OPT_FLAG, .unit = "",                                      \
     .help = "a profile_file may be absolute, contain '..' or lead outside the track file's folder"}

#endif
