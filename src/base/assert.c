/*
 * assert.c - the failure of an internal invariant (ta_assert.h).  The one
 * place the library writes to stderr: an invariant that fails is a bug in it,
 * and only the sanitizer and coverage builds check them.
 */
#include <stdio.h>
#include <stdlib.h>

#include "ta_assert.h"

#ifdef TA_ASSERTS
_Noreturn void ta_assert_fail(const char *cond, const char *file, int line, const char *func)
{
    fprintf(stderr, "%s:%d: %s: internal invariant failed: %s\n", file, line, func, cond);
    fflush(stderr);
    abort();
}

int ta_asserts_enabled(void) { return 1; }
#else
int ta_asserts_enabled(void) { return 0; }
#endif
