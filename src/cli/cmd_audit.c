/* placeholder until the loaders land */
#include <stdio.h>
#include "commands.h"
int cmd_audit(int argc, char **argv) { (void)argc; (void)argv; fputs("trackaudit audit: not yet\n", stderr); return 2; }
int cmd_validate(int argc, char **argv) { (void)argc; (void)argv; fputs("trackaudit validate: not yet\n", stderr); return 2; }
