/*
 * status.c - ta_fail, the one way library code hands an error message back.
 */
#include <stdarg.h>
#include <stdio.h>

#include "ta_status.h"

ta_status ta_fail(char *msg, size_t msg_len, ta_status st, const char *fmt, ...)
{
    if (msg && msg_len > 0) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(msg, msg_len, fmt, ap);
        va_end(ap);
    }
    return st;
}
