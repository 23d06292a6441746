/*
 * json.c - the JSON primitives every writer uses: strings, numbers, and an
 * object's members with their layout.
 */
#include <math.h>

#include "json.h"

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
const char *ta_json_number_text(char *buf, size_t len, double x)
{
    if (!isfinite(x))
        return NULL;
    if (x == 0.0)
        x = 0.0; /* no "-0" */
    snprintf(buf, len, "%.10g", x);
    return buf;
}

void ta_json_number(FILE *out, double x)
{
    char buf[TA_JSON_NUMBER_LEN];
    const char *t = ta_json_number_text(buf, sizeof buf, x);
    fputs(t ? t : "null", out);
}

void ta_json_key_number(FILE *out, const char *indent, const char *key, double x, const char *after)
{
    fprintf(out, "%s\"%s\": ", indent, key);
    ta_json_number(out, x);
    fputs(after, out);
}
