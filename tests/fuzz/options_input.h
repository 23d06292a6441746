/*
 * options_input.h - what fuzz_options feeds opts_parse, shared with the
 * regression test (tests/test_regress.c) so a saved input replays exactly.
 *
 * The input is split at '\n' and '\0' into argv[2..] (at most OPTS_MAX_ARGS in
 * all); argv[0..1] are "trackaudit simulate".  The table mirrors `simulate` plus
 * an integer, a string and a flag option and two positionals, so every opt_kind
 * is reached.  A successful parse must leave every number inside its declared
 * range; an unsuccessful one returns 2.  Returns 0 when every check holds.
 */
#ifndef TA_FUZZ_OPTIONS_INPUT_H
#define TA_FUZZ_OPTIONS_INPUT_H

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "options.h"
#include "ta_status.h"

#define OPTS_MAX_ARGS 64

static int opts_in_range(const opt *o)
{
    if (!o->seen || (o->kind != OPT_NUMBER && o->kind != OPT_INTEGER))
        return 1;
    if (!isfinite(o->number))
        return 0;
    if (o->min_open ? !(o->number > o->min) : !(o->number >= o->min))
        return 0;
    if (o->max_open ? !(o->number < o->max) : !(o->number <= o->max))
        return 0;
    return o->kind != OPT_INTEGER || o->number == floor(o->number);
}

static int opts_run_input(const unsigned char *data, size_t size)
{
    opt o[] = {
        {.name = "--turn-radius", .kind = OPT_NUMBER, .unit = "m", .help = "turn radius", .required = true,
         .min = 0, .max = 10000, .min_open = true},
        {.name = "--fillet-radius", .kind = OPT_NUMBER, .unit = "m", .help = "fillet radius", .min = 0,
         .max = 10000, .min_open = true},
        {.name = "--speed", .kind = OPT_NUMBER, .unit = "m/s", .help = "speed", .min = 0, .max = 100,
         .min_open = true},
        {.name = "--slope", .kind = OPT_NUMBER, .unit = "rad", .help = "slope", .min = -0.5, .max = 0.5},
        {.name = "--angle", .kind = OPT_NUMBER, .unit = "deg", .help = "angle", .min = 0, .max = 90,
         .min_open = true, .max_open = true},
        {.name = "--steps", .kind = OPT_INTEGER, .unit = "", .help = "steps", .min = 1, .max = 10000, .number = 10},
        {.name = "--format", .kind = OPT_CHOICE, .unit = "", .help = "format", .choices = "text|json|csv",
         .text = "text"},
        {.name = "--output", .kind = OPT_STRING, .unit = "FILE", .help = "output"},
        {.name = "--verbose", .kind = OPT_FLAG, .unit = "", .help = "verbose"},
    };
    const size_t n = sizeof o / sizeof o[0];

    char *buf = malloc(size + 1);
    if (!buf)
        return 0;
    if (size)
        memcpy(buf, data, size);
    buf[size] = '\0';
    char *argv[OPTS_MAX_ARGS + 1];
    int argc = 0;
    argv[argc++] = "trackaudit";
    argv[argc++] = "simulate";
    char *p = buf, *end = buf + size;
    while (argc < OPTS_MAX_ARGS && p <= end) {
        char *q = p;
        while (q < end && *q != '\n' && *q != '\0')
            q++;
        *q = '\0';
        argv[argc++] = p;
        p = q + 1;
    }
    argv[argc] = NULL;

    const char *positional[2] = {NULL, NULL};
    size_t n_pos = 0;
    bool help = false;
    int ok = 1;
    int rc = opts_parse("simulate", o, n, argc, argv, 2, positional, 2, &n_pos, &help);
    if (rc != 0 && rc != 2)
        ok = 0;
    if (rc == 0 && !help) {
        if (n_pos > 2 || !o[0].seen)
            ok = 0;
        for (size_t k = 0; k < n; k++)
            if (!opts_in_range(&o[k]))
                ok = 0;
        for (size_t k = 0; k < n_pos; k++)
            if (!positional[k])
                ok = 0;
    }
    const char *names[] = {"--fillet-radius", "--turn-radius"};
    (void)ta_suggest(argv[argc - 1], names, 2);
    free(buf);
    return ok ? 0 : 1;
}

#endif
