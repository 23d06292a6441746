/*
 * datadir.h - where trackaudit finds its default rules and bundled tracks, and
 * its version; both compiled in from the Makefile (VERSION, DATADIR).
 *
 * The data search path, in order:
 *   - $TRACKAUDIT_DATA, alone, when it is set and not empty (an explicit
 *     choice never falls back to another directory);
 *   - else the working directory (a checkout, or a project laid out like one:
 *     rules/, tracks/), then the compiled-in $(DATADIR)/trackaudit.
 * A path found in the working directory is returned as given ("tracks"), so
 * that reports name their inputs as they always have.
 */
#ifndef TA_CLI_DATADIR_H
#define TA_CLI_DATADIR_H

#include <stdbool.h>
#include <stddef.h>

/* The version, "0.1.0" (the VERSION file). */
const char *cli_version(void);

/* The compiled-in data directory, "/usr/local/share/trackaudit". */
const char *cli_datadir(void);

/* The first directory of the search path that holds rel (a directory when
 * want_dir, else any file), as "DIR/rel" or rel for the working directory;
 * malloc'd.  NULL when none holds it, or out of memory (*nomem set). */
char *cli_data_find(const char *rel, bool want_dir, bool *nomem);

/* A --rules argument: a path as given when it is "-", holds a '/', or names a
 * file in the working directory (returned as NULL, *by_name false: use the
 * argument); else rules/NAME or rules/NAME.yaml on the data search path,
 * malloc'd, *by_name true.  NULL too when no rule set has that name (the
 * argument then fails to open and says so) or out of memory (*nomem). */
char *cli_rules_resolve(const char *arg, bool *by_name, bool *nomem);

/* Every rule set on the data search path (rules/NAME.yaml, regular files; the
 * first of a name wins): fn(name, path) for each, in name order.  0, or -1 out
 * of memory or when no rules/ directory is found. */
int cli_rules_each(void (*fn)(const char *name, const char *path, void *arg), void *arg);

/* The search path for messages and --help, into buf: "relative to the
 * working directory, then under /usr/local/share/trackaudit", or
 * "under TRACKAUDIT_DATA=/x only". */
const char *cli_data_search_path(char *buf, size_t len);

#endif
