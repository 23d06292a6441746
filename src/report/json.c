/*
 * json.c - the two JSON primitives every writer uses.
 */
#include <math.h>

#include "ta_report.h"

void ta_json_string(FILE *out, const char *s)
{
    fputc('"', out);
    for (const unsigned char *p = (const unsigned char *)(s ? s : ""); *p; p++) {
        switch (*p) {
        case '"': fputs("\\\"", out); break;
        case '\\': fputs("\\\\", out); break;
        case '\n': fputs("\\n", out); break;
        case '\r': fputs("\\r", out); break;
        case '\t': fputs("\\t", out); break;
        default:
            if (*p < 0x20)
                fprintf(out, "\\u%04x", *p);
            else
                fputc(*p, out);
        }
    }
    fputc('"', out);
}

/* %.10g keeps ten significant digits: more than any input is known to, and
 * stable from run to run (reports are compared byte for byte). */
void ta_json_number(FILE *out, double x)
{
    if (!isfinite(x)) {
        fputs("null", out);
        return;
    }
    if (x == 0.0)
        x = 0.0; /* no "-0" */
    fprintf(out, "%.10g", x);
}
