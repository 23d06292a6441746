/*
 * cli_error.c - the one path from an error to the user's terminal, and the one
 * status-to-exit-code table.
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

#include "cli_error.h"

int cli_exit_code(ta_status st)
{
    switch (st) {
    case TA_OK:
        return CLI_EXIT_OK;
    case TA_ERR_INPUT:
    case TA_ERR_IO:
        return CLI_EXIT_INPUT;
    case TA_ERR_NUMERIC:
    case TA_ERR_NOMEM:
        return CLI_EXIT_RUN;
    }
    return CLI_EXIT_RUN;
}

/* The only function that writes an error to stderr. */
static void print_error(const ta_diag *d)
{
    ta_diag_print(stderr, d);
}

static void vcli_error(const char *command, const char *fmt, va_list ap)
{
    char where[64], fixed[512];
    snprintf(where, sizeof where, "trackaudit%s%s", command ? " " : "", command ? command : "");
    va_list ap2;
    va_copy(ap2, ap);
    int n = vsnprintf(fixed, sizeof fixed, fmt, ap2);
    va_end(ap2);
    /* a message longer than the fixed buffer (a long path) is not cut short
     * unless memory has run out */
    char *message = n >= (int)sizeof fixed ? malloc((size_t)n + 1) : NULL;
    if (message)
        vsnprintf(message, (size_t)n + 1, fmt, ap);
    ta_diag d = {where, 0, 0, "", message ? message : fixed};
    print_error(&d);
    free(message);
}

void cli_error(const char *command, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vcli_error(command, fmt, ap);
    va_end(ap);
}

int cli_fail(const char *command, ta_status st, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vcli_error(command, fmt, ap);
    va_end(ap);
    return cli_exit_code(st);
}

void cli_diags(const ta_diag_list *l)
{
    for (size_t i = 0; l && i < l->count; i++)
        print_error(&l->items[i]);
}

void cli_note(const char *command, const char *fmt, ...)
{
    char message[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(message, sizeof message, fmt, ap);
    va_end(ap);
    fprintf(stderr, "trackaudit%s%s: note: ", command ? " " : "", command ? command : "");
    ta_diag_print_text(stderr, message);
    fputc('\n', stderr);
}
