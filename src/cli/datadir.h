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

/* The search path for messages and --help, into buf: "relative to the
 * working directory, then under /usr/local/share/trackaudit", or
 * "under TRACKAUDIT_DATA=/x only". */
const char *cli_data_search_path(char *buf, size_t len);

#endif
