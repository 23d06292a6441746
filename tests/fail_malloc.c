/*
 * fail_malloc.c - preloaded into the command line (LD_PRELOAD) by
 * tests/cli_output.sh: every malloc of exactly TA_FAIL_MALLOC_SIZE bytes
 * returns NULL, so that one allocation of the command line's own (a path it
 * joins, of a length the test chooses) fails where a library-level harness
 * (test_alloc.c, ld --wrap) cannot reach.  Not part of the program.
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stddef.h>
#include <stdlib.h>

void *malloc(size_t n)
{
    static void *(*real)(size_t);
    static long size = -1; /* -1: not read yet, 0: fail nothing */
    if (!real)
        real = (void *(*)(size_t))dlsym(RTLD_NEXT, "malloc");
    if (size < 0) {
        const char *e = getenv("TA_FAIL_MALLOC_SIZE");
        size = e ? atol(e) : 0;
    }
    return size > 0 && (long)n == size ? NULL : real(n);
}
