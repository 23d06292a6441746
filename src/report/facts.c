/*
 * facts.c - the report model's facts and their JSON and CSV backends
 * (facts.h).
 */
#include <string.h>

#include "facts.h"
#include "json.h"
#include "ta_audit.h"

const char *ta_fact_text(const ta_fact *f, char *buf, size_t len)
{
    if (f->kind == TA_FACT_STR)
        return f->str;
    if (isnan(f->num))
        return NULL;
    if (f->kind == TA_FACT_BOOL)
        return f->num != 0.0 ? "true" : "false";
    if (f->kind == TA_FACT_INT) {
        snprintf(buf, len, "%ld", (long)f->num);
        return buf;
    }
    return ta_json_number_text(buf, len, f->num);
}

void ta_facts_json(FILE *out, const ta_fact *facts, size_t n, const char *indent, const char *sep,
                   const char *end)
{
    for (size_t i = 0; i < n; i++) {
        char buf[TA_JSON_NUMBER_LEN];
        const char *t = ta_fact_text(&facts[i], buf, sizeof buf);
        fprintf(out, "%s\"%s\": ", indent, facts[i].key);
        if (facts[i].kind == TA_FACT_STR && t)
            ta_json_string(out, t);
        else
            fputs(t ? t : "null", out);
        fputs(i + 1 < n ? sep : end, out);
    }
}

static void csv_field(FILE *out, const char *s)
{
    if (!s || !strpbrk(s, ",\"\r\n")) {
        fputs(s ? s : "", out);
        return;
    }
    fputc('"', out);
    for (const char *p = s; *p; p++) {
        if (*p == '"')
            fputc('"', out);
        fputc(*p, out);
    }
    fputc('"', out);
}

void ta_facts_csv(FILE *out, const ta_fact *facts, size_t n, bool header, const char *prefix, int *count)
{
    for (size_t i = 0; i < n; i++) {
        if ((*count)++)
            fputc(',', out);
        if (header) {
            fputs(prefix, out);
            fputs(facts[i].key, out);
        } else {
            char buf[TA_JSON_NUMBER_LEN];
            csv_field(out, ta_fact_text(&facts[i], buf, sizeof buf));
        }
    }
}

const char *ta_flags_text(char *buf, size_t len, unsigned flags, unsigned mask, const char *sep, const char *none)
{
    size_t used = 0;
    buf[0] = '\0';
    for (unsigned bit = 1; bit < (1u << TA_FLAG_COUNT); bit <<= 1)
        if (flags & mask & bit) {
            snprintf(buf + used, len - used, "%s%s", used ? sep : "", ta_flag_name((ta_flag)bit));
            used = strlen(buf);
        }
    if (!used)
        snprintf(buf, len, "%s", none);
    return buf;
}

void ta_flags_json(FILE *out, unsigned flags)
{
    fputc('[', out);
    for (unsigned bit = 1, first = 1; bit < (1u << TA_FLAG_COUNT); bit <<= 1)
        if (flags & bit) {
            fputs(first ? "" : ", ", out);
            ta_json_string(out, ta_flag_name((ta_flag)bit));
            first = 0;
        }
    fputc(']', out);
}
