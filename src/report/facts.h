/*
 * facts.h - the report model's facts (internal to src/report/): a fact is a
 * key (its unit in the name: "speed_mps") and one value, a number, a count, a
 * truth or a text, or none.  A writer builds a list of them once from the
 * audit's results and a backend renders it: as JSON members or as CSV
 * columns (a header of keys, then rows), so that the same judged item reads
 * the same in every format.  A number is written as ta_json_number_text
 * writes it; "none" is JSON null and an empty CSV field.
 */
#ifndef TA_REPORT_FACTS_H
#define TA_REPORT_FACTS_H

#include <math.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

typedef enum { TA_FACT_NUM, TA_FACT_INT, TA_FACT_BOOL, TA_FACT_STR } ta_fact_kind;

typedef struct {
    const char *key; /* the writer's own literal: not escaped */
    ta_fact_kind kind;
    double num;      /* NUM; INT and BOOL (0 or 1) too; NAN: none */
    const char *str; /* STR; NULL: none */
} ta_fact;

#define TA_FACT_N(k, x) ((ta_fact){ (k), TA_FACT_NUM, (x), NULL })
#define TA_FACT_I(k, x) ((ta_fact){ (k), TA_FACT_INT, (double)(x), NULL })
#define TA_FACT_B(k, x) ((ta_fact){ (k), TA_FACT_BOOL, (x) ? 1.0 : 0.0, NULL })
#define TA_FACT_S(k, x) ((ta_fact){ (k), TA_FACT_STR, 0.0, (x) })
/* a truth only where there is one (none: NAN) */
#define TA_FACT_B_IF(k, has, x) ((ta_fact){ (k), TA_FACT_BOOL, (has) ? ((x) ? 1.0 : 0.0) : NAN, NULL })
#define TA_FACTS_N(a) (sizeof (a) / sizeof *(a))

/* A fact's value as text ("12.5", "3", "true", the text itself), or NULL for
 * none; buf holds a number's (TA_JSON_NUMBER_LEN). */
const char *ta_fact_text(const ta_fact *f, char *buf, size_t len);

/* facts[0..n) as JSON members: each `indent"key": value`, then sep, the last
 * then end (", " and "}" inside a line, ",\n" and ",\n" one a line). */
void ta_facts_json(FILE *out, const ta_fact *facts, size_t n, const char *indent, const char *sep,
                   const char *end);

/* facts[0..n) as CSV fields, each after a ',' but the line's first (*count
 * counts the line's fields): the keys (prefixed with prefix) on a header
 * line, else the values; a text holding a comma, a double quote or a line
 * break is quoted as RFC 4180 says. */
void ta_facts_csv(FILE *out, const ta_fact *facts, size_t n, bool header, const char *prefix, int *count);

/* Flag names of the bits of flags in mask, in bit order, joined by sep into
 * buf (none: buf = none).  Returns buf. */
const char *ta_flags_text(char *buf, size_t len, unsigned flags, unsigned mask, const char *sep, const char *none);
/* The flags of `flags` as a JSON array of names. */
void ta_flags_json(FILE *out, unsigned flags);

#endif
