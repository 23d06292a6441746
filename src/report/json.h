/*
 * json.h - the JSON primitives every writer uses (json.c): strings, numbers,
 * and an object's members with their layout.  Internal: not installed.
 */
#ifndef TA_REPORT_JSON_H
#define TA_REPORT_JSON_H

#include <stdio.h>

void ta_json_string(FILE *out, const char *s);
void ta_json_number(FILE *out, double x);
/* One member of an object: indent, "key": value, after.  indent is the line's
 * indentation ("" inside a line), after what follows the value (",\n", ", ",
 * "\n", "},\n", ...).  The key is the writer's own literal: not escaped. */
void ta_json_key_number(FILE *out, const char *indent, const char *key, double x, const char *after);
void ta_json_key_string(FILE *out, const char *indent, const char *key, const char *s, const char *after);

#endif
