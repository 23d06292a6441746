/*
 * commands.h - the trackaudit subcommands.  Each returns the process exit code:
 * 0 success (audit: every section passes), 1 audit found a failing section,
 * 2 bad input or usage, 3 numerical failure or out of memory (the table from
 * ta_status is cli_exit_code, cli_error.h).
 */
#ifndef TA_CLI_COMMANDS_H
#define TA_CLI_COMMANDS_H

#include "datadir.h"

/* The version, from the VERSION file (through the Makefile and datadir.c):
 * --version and the reports' audit trail both show it. */
#define TA_VERSION cli_version()

int cmd_simulate(int argc, char **argv);
int cmd_sweep(int argc, char **argv);
int cmd_critical(int argc, char **argv);
int cmd_sensitivity(int argc, char **argv);
int cmd_audit(int argc, char **argv);
int cmd_validate(int argc, char **argv);
int cmd_fit_profile(int argc, char **argv);
int cmd_speed(int argc, char **argv);
int cmd_calibrate(int argc, char **argv);
int cmd_ride(int argc, char **argv);
int cmd_rules(int argc, char **argv);

#endif
