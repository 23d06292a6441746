/*
 * json.h - the JSON primitives every writer uses (json.c): strings, numbers,
 * and an object's members with their layout.  Internal: not installed.
 */
#ifndef TA_REPORT_JSON_H
#define TA_REPORT_JSON_H

#include <stddef.h>
#include <stdio.h>

/* A number as every report writes it (%.10g, no "-0"), into buf; NULL when x
 * is not finite (JSON writes null, CSV an empty field).  TA_JSON_NUMBER_LEN
 * holds any double so written. */
#define TA_JSON_NUMBER_LEN 32
const char *ta_json_number_text(char *buf, size_t len, double x);

void ta_json_string(FILE *out, const char *s);
void ta_json_number(FILE *out, double x);
/* One member of an object: indent, "key": value, after.  indent is the line's
 * indentation ("" inside a line), after what follows the value (",\n", ", ",
 * "\n", "},\n", ...).  The key is the writer's own literal: not escaped.
 * (Lists of members, texts among them, are facts.h's.) */
void ta_json_key_number(FILE *out, const char *indent, const char *key, double x, const char *after);

#endif
