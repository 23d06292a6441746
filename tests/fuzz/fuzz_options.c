/*
 * fuzz_options.c - libFuzzer harness for the command-line parser (opts_parse,
 * src/cli/options.c, compiled into this program).  The input format and the
 * checks are in options_input.h.  `make fuzz` runs it with -close_fd_mask=2:
 * the parser's error lines on stderr are dropped, libFuzzer's and the
 * sanitizers' reports are not (libFuzzer keeps its own copy of stderr).
 */
#include <stdint.h>
#include <stdlib.h>

#include "options_input.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (opts_run_input(data, size) != 0)
        abort();   /* a check failed: libFuzzer saves the input */
    return 0;
}
