/*
 * options.h - command-line option tables for the trackaudit subcommands.
 *
 * Each subcommand declares a table of options; ta_opts_parse fills it from argv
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
int ta_opts_parse(const char *command, opt *opts, size_t n_opts, int argc, char **argv, int first,
                  const char **positional, size_t max_positional, size_t *n_positional, bool *help);

/* Print an option table as help text. */
void ta_opts_help(const char *command, const char *synopsis, const char *summary, const opt *opts,
                  size_t n_opts);

/* Print "trackaudit COMMAND: message" on stderr (usage errors). */
void ta_cli_error(const char *command, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

opt *ta_opt_find(opt *opts, size_t n, const char *name);

/* Levenshtein distance, for "did you mean" (shared with the YAML loaders' idea). */
size_t ta_edit_distance(const char *a, const char *b);

#endif
