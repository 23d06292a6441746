/*
 * output_file.c - the command line's side of an output set (output_file.h).
 */
#include <signal.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>

#include "cli_error.h"
#include "output_file.h"

/* ---------------------------------------------------------- signals */

/* The signals that end a run from outside: each removes the temporaries that
 * exist, then ends the run as it would have without the handler. */
static const int CLEANUP_SIGNALS[] = {SIGINT, SIGTERM, SIGHUP, SIGPIPE};
#define N_CLEANUP_SIGNALS (sizeof CLEANUP_SIGNALS / sizeof CLEANUP_SIGNALS[0])

static void on_signal(int sig)
{
    ta_output_remove_temps(); /* async-signal-safe: unlink only */
    signal(sig, SIG_DFL);
    raise(sig);
}

/* Hold the signals while the set changes its temporaries, and install the
 * handler for each signal whose action is the default (an ignored signal,
 * as under nohup, stays ignored). */
static void install_handlers(void)
{
    static bool installed;
    if (installed)
        return;
    installed = true;
    sigset_t set;
    sigemptyset(&set);
    for (size_t i = 0; i < N_CLEANUP_SIGNALS; i++)
        sigaddset(&set, CLEANUP_SIGNALS[i]);
    ta_output_hold_signals(&set);
    for (size_t i = 0; i < N_CLEANUP_SIGNALS; i++) {
        struct sigaction old, sa;
        if (sigaction(CLEANUP_SIGNALS[i], NULL, &old) != 0 || old.sa_handler != SIG_DFL)
            continue;
        memset(&sa, 0, sizeof sa);
        sa.sa_handler = on_signal;
        sa.sa_mask = set;
        sigaction(CLEANUP_SIGNALS[i], &sa, NULL);
    }
}

/* ---------------------------------------------------------- the set */

static void on_wait(void *ctx, const char *dir, const char *lock_path)
{
    cli_note(ctx, "waiting for another run writing %s/ (lock %s)", dir, lock_path);
}

static void on_warning(void *ctx, const char *message)
{
    cli_error(ctx, "%s", message);
}

ta_output_set *cli_output_create(const char *command)
{
    install_handlers();
    ta_output_hooks hooks = {on_wait, on_warning, (void *)command};
    ta_output_set *s;
    char msg[128];
    if (ta_output_create(&hooks, &s, msg, sizeof msg) != TA_OK) {
        cli_error(command, "%s", msg);
        return NULL;
    }
    return s;
}

int cli_output_rc(const char *command, const ta_output_set *s, ta_status st, const char *prefix)
{
    if (st == TA_OK)
        return 0;
    return cli_fail(command, st, "%s%s", prefix, ta_output_error(s));
}

int cli_output_close_stdout(void)
{
    char msg[256];
    if (ta_output_close_stream(stdout, msg, sizeof msg) != TA_OK) {
        cli_error(NULL, "write error on standard output: %s", msg);
        return CLI_EXIT_INPUT;
    }
    return 0;
}
