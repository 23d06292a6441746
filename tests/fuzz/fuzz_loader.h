/*
 * fuzz_loader.h - the libFuzzer entry point the loader harnesses share:
 * parse the input as TYPE with PARSE; TA_OK must give a value that CHECK
 * accepts (then FREE it), any error at least one diagnostic; the diagnostics
 * are formatted too (to /dev/null), since they quote the offending input.
 *
 *     FUZZ_LOADER(ta_track, ta_track_parse, check_track, ta_track_free)
 */
#ifndef FUZZ_LOADER_H
#define FUZZ_LOADER_H

#include <assert.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "ta_status.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define FUZZ_LOADER(TYPE, PARSE, CHECK, FREE)                                                \
    int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)                              \
    {                                                                                         \
        static FILE *sink;                                                                    \
        if (!sink)                                                                            \
            sink = fopen("/dev/null", "w");                                                   \
        TYPE value;                                                                           \
        ta_diag_list d;                                                                       \
        ta_diag_init(&d);                                                                     \
        ta_status st = PARSE("fuzz.yaml", (const char *)data, size, &value, &d);              \
        if (st == TA_OK) {                                                                    \
            CHECK(&value);                                                                    \
            FREE(&value);                                                                     \
        } else {                                                                              \
            assert(d.count > 0);                                                              \
        }                                                                                     \
        if (sink)                                                                             \
            ta_diag_print_all(sink, &d);                                                      \
        ta_diag_free(&d);                                                                     \
        return 0;                                                                             \
    }

#endif
