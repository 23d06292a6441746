/*
 * options.c - parsing and range-checking of command-line options.
 */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_error.h"
#include "options.h"
#include "ta_status.h"

/* more options than any command has; names past it are not suggested */
#define MAX_OPTS 64

opt *opt_find(opt *opts, size_t n, const char *name)
{
    for (size_t i = 0; i < n; i++)
        if (strcmp(opts[i].name, name) == 0)
            return &opts[i];
    return NULL;
}

/* "> 0 and <= 100 m/s" */
static void describe_range(const opt *o, char *buf, size_t len)
{
    const char *unit = o->unit && *o->unit ? o->unit : "";
    const char *sep = *unit ? " " : "";
    if (o->kind == OPT_INTEGER)
        snprintf(buf, len, "an integer %s %g and %s %g%s%s", o->min_open ? ">" : ">=", o->min,
                 o->max_open ? "<" : "<=", o->max, sep, unit);
    else
        snprintf(buf, len, "%s %g and %s %g%s%s", o->min_open ? ">" : ">=", o->min, o->max_open ? "<" : "<=",
                 o->max, sep, unit);
}

static int set_value(const char *command, opt *o, const char *value)
{
    char range[128];
    switch (o->kind) {
    case OPT_NUMBER:
    case OPT_INTEGER: {
        describe_range(o, range, sizeof range);
        char *end = NULL;
        errno = 0;
        double x = strtod(value, &end);
        if (end == value || *end != '\0' || errno == ERANGE) {
            cli_error(command, "%s: expected a number (%s), got '%s'", o->name, range, value);
            return 2;
        }
        if (!isfinite(x)) {
            cli_error(command, "%s: must be a finite number (%s), got '%s'", o->name, range, value);
            return 2;
        }
        if (o->kind == OPT_INTEGER && x != floor(x)) {
            cli_error(command, "%s: must be %s (got %s)", o->name, range, value);
            return 2;
        }
        if ((o->min_open ? x <= o->min : x < o->min) || (o->max_open ? x >= o->max : x > o->max)) {
            cli_error(command, "%s: must be %s (got %s)", o->name, range, value);
            return 2;
        }
        o->number = x;
        return 0;
    }
    case OPT_CHOICE: {
        size_t n = strlen(value);
        const char *p = o->choices;
        while (p && *p) {
            const char *bar = strchr(p, '|');
            size_t len = bar ? (size_t)(bar - p) : strlen(p);
            if (len == n && strncmp(p, value, n) == 0) {
                o->text = value;
                return 0;
            }
            p = bar ? bar + 1 : NULL;
        }
        cli_error(command, "%s: must be one of %s (got '%s')", o->name, o->choices, value);
        return 2;
    }
    case OPT_STRING:
        if (!*value) {
            cli_error(command, "%s: must not be empty", o->name);
            return 2;
        }
        o->text = value;
        return 0;
    case OPT_FLAG:
        return 0;
    }
    return 2;
}

int opts_parse(const char *command, opt *opts, size_t n_opts, int argc, char **argv, int first,
                  const char **positional, size_t max_positional, size_t *n_positional, bool *help)
{
    *help = false;
    if (n_positional)
        *n_positional = 0;
    bool options_done = false;
    for (int i = first; i < argc; i++) {
        const char *arg = argv[i];
        if (!options_done && strcmp(arg, "--") == 0) {
            options_done = true; /* the rest are arguments, even "-x" or "--help" */
            continue;
        }
        if (!options_done && (strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0)) {
            *help = true;
            return 0;
        }
        if (options_done || arg[0] != '-' || arg[1] == '\0') {
            if (!positional || !n_positional || *n_positional >= max_positional) {
                cli_error(command, "unexpected argument '%s' (see 'trackaudit %s --help')", arg, command);
                return 2;
            }
            positional[(*n_positional)++] = arg;
            continue;
        }
        char name[64];
        const char *eq = strchr(arg, '=');
        size_t len = eq ? (size_t)(eq - arg) : strlen(arg);
        if (len >= sizeof name)
            len = sizeof name - 1;
        memcpy(name, arg, len);
        name[len] = '\0';
        opt *o = opt_find(opts, n_opts, name);
        if (!o) {
            const char *names[MAX_OPTS];
            size_t n_names = 0;
            for (size_t k = 0; k < n_opts && n_names < MAX_OPTS; k++)
                names[n_names++] = opts[k].name;
            const char *best = ta_suggest(name, names, n_names);
            if (best)
                cli_error(command, "unknown option '%s'; did you mean '%s'? (see 'trackaudit %s --help')", name,
                          best, command);
            else
                cli_error(command, "unknown option '%s' (see 'trackaudit %s --help')", name, command);
            return 2;
        }
        if (o->seen) {
            cli_error(command, "%s: given more than once", o->name);
            return 2;
        }
        o->seen = true;
        if (o->kind == OPT_FLAG) {
            if (eq) {
                cli_error(command, "%s: takes no value", o->name);
                return 2;
            }
            continue;
        }
        const char *value = eq ? eq + 1 : NULL;
        if (!value) {
            if (i + 1 >= argc) {
                cli_error(command, "%s: missing value", o->name);
                return 2;
            }
            value = argv[++i];
        }
        if (set_value(command, o, value) != 0)
            return 2;
    }
    for (size_t k = 0; k < n_opts; k++) {
        if (opts[k].required && !opts[k].seen) {
            char range[128] = "";
            if (opts[k].kind == OPT_NUMBER || opts[k].kind == OPT_INTEGER)
                describe_range(&opts[k], range, sizeof range);
            cli_error(command, "missing required option %s (%s)", opts[k].name,
                         *range ? range : opts[k].help);
            return 2;
        }
    }
    return 0;
}

/* The placeholder of a number without a unit in the help: its usual symbol. */
static const char *metavar(const char *name)
{
    static const struct {
        const char *name, *var;
    } known[] = {{"--friction", "MU"}, {"--com-fraction", "F"}, {"--speed-scale", "FACTOR"}};
    for (size_t i = 0; i < sizeof known / sizeof known[0]; i++)
        if (strcmp(name, known[i].name) == 0)
            return known[i].var;
    return "X";
}

void opts_help(const char *command, const char *synopsis, const char *summary, const opt *opts,
                  size_t n_opts)
{
    printf("usage: trackaudit %s %s\n\n%s\n\noptions:\n", command, synopsis, summary);
    for (size_t i = 0; i < n_opts; i++) {
        const opt *o = &opts[i];
        char value[96] = "";
        if (o->kind == OPT_NUMBER && !*o->unit)
            /* a pure number says so: --friction MU reads as newtons otherwise */
            snprintf(value, sizeof value, " %s (dimensionless)", metavar(o->name));
        else if (o->kind == OPT_NUMBER || o->kind == OPT_INTEGER)
            snprintf(value, sizeof value, " %s", *o->unit ? o->unit : "N");
        else if (o->kind == OPT_CHOICE)
            snprintf(value, sizeof value, " %s", o->choices);
        else if (o->kind == OPT_STRING)
            snprintf(value, sizeof value, " %s", o->unit && *o->unit ? o->unit : "VALUE");
        char left[160];
        snprintf(left, sizeof left, "%s%s", o->name, value);
        printf("  %-28s %s", left, o->help);
        if (o->required)
            printf(" (required)");
        else if ((o->kind == OPT_NUMBER || o->kind == OPT_INTEGER) && !isnan(o->number))
            printf(" (default %g)", o->number);   /* NaN: no default (an override of a file's value) */
        else if (o->kind == OPT_CHOICE || (o->kind == OPT_STRING && o->text))
            printf(" (default %s)", o->text);
        printf("\n");
    }
    printf("  %-28s %s\n", "--help", "show this help");
}
