/*
 * test_json.c - the JSON primitives and the member emitter every writer uses
 * (src/report/json.c).
 *
 * Oracles (exact strings): RFC 8259 (a string escapes '"', '\' and the
 * control characters; JSON has no NaN or infinity, so a non-finite number is
 * null), the documented number format (%.10g, never "-0"), and the member
 * layout of ta_report.h: indent, "key": value, then what follows; the number
 * as text for the CSV report (the JSON's digits, NULL for its null).  The
 * report model's facts (src/report/facts.c): one list rendered as JSON
 * members (none is null, a count has no exponent, a text is escaped) and as
 * CSV fields (a header of prefixed keys; none is an empty field; RFC 4180
 * quoting of a comma, a double quote or a line break), and flag lists.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../src/report/facts.h"
#include "../src/report/json.h"
#include "ta_report.h"
#include "test_util.h"

/* What stmt writes to out, as a string in buf (freed by the caller). */
#define CAPTURE(buf, stmt)                                   \
    do {                                                     \
        size_t len_;                                         \
        FILE *out = open_memstream(&(buf), &len_);           \
        assert_non_null(out);                                \
        stmt;                                                \
        assert_int_equal(fclose(out), 0);                    \
    } while (0)

static void test_numbers(void **state)
{
    (void)state;
    char *s;
    CAPTURE(s, (ta_json_number(out, 1.5), fputc(' ', out), ta_json_number(out, -0.0), fputc(' ', out),
                ta_json_number(out, NAN), fputc(' ', out), ta_json_number(out, -INFINITY), fputc(' ', out),
                ta_json_number(out, 1.0 / 3.0), fputc(' ', out), ta_json_number(out, 6.02214076e23)));
    assert_string_equal(s, "1.5 0 null null 0.3333333333 6.02214076e+23");
    free(s);
}

/* The number as text, what the CSV report writes: the same digits as the
 * JSON, NULL (an empty field) where the JSON has null; the longest %.10g of
 * a double fits TA_JSON_NUMBER_LEN. */
static void test_number_text(void **state)
{
    (void)state;
    char buf[TA_JSON_NUMBER_LEN];
    assert_string_equal(ta_json_number_text(buf, sizeof buf, 1.0 / 3.0), "0.3333333333");
    assert_string_equal(ta_json_number_text(buf, sizeof buf, -0.0), "0");
    assert_string_equal(ta_json_number_text(buf, sizeof buf, -2.2250738585072014e-308), "-2.225073859e-308");
    assert_null(ta_json_number_text(buf, sizeof buf, NAN));
    assert_null(ta_json_number_text(buf, sizeof buf, INFINITY));
}

static void test_strings(void **state)
{
    (void)state;
    char *s;
    CAPTURE(s, (ta_json_string(out, "a\"b\\c\n\t\x01"), ta_json_string(out, NULL)));
    assert_string_equal(s, "\"a\\\"b\\\\c\\n\\t\\u0001\"\"\"");
    free(s);
}

static void test_members(void **state)
{
    (void)state;
    char *s;
    CAPTURE(s, (ta_json_key_number(out, "  ", "speed_mps", 39.8, ",\n"), ta_json_key_number(out, "", "x", NAN, ", "),
                ta_json_key_number(out, "", "y", 2.0, "}\n")));
    assert_string_equal(s, "  \"speed_mps\": 39.8,\n\"x\": null, \"y\": 2}\n");
    free(s);
}

static void test_facts(void **state)
{
    (void)state;
    const ta_fact f[] = {
        TA_FACT_N("speed_mps", 39.8), TA_FACT_N("x", NAN),      TA_FACT_I("n", 12345678901L),
        TA_FACT_B("ok", 1),           TA_FACT_B_IF("r", 0, 1), TA_FACT_S("id", "t\"16, b"), TA_FACT_S("side", NULL),
    };
    char *s;
    CAPTURE(s, ta_facts_json(out, f, TA_FACTS_N(f), "", ", ", "}"));
    assert_string_equal(s, "\"speed_mps\": 39.8, \"x\": null, \"n\": 12345678901, \"ok\": true, \"r\": null, "
                           "\"id\": \"t\\\"16, b\", \"side\": null}");
    free(s);
    CAPTURE(s, ta_facts_json(out, f, 2, "  ", ",\n", ",\n"));
    assert_string_equal(s, "  \"speed_mps\": 39.8,\n  \"x\": null,\n");
    free(s);
    int n = 0;
    CAPTURE(s, (ta_facts_csv(out, f, 2, true, "", &n), ta_facts_csv(out, f + 2, 5, true, "g_", &n)));
    assert_string_equal(s, "speed_mps,x,g_n,g_ok,g_r,g_id,g_side");
    assert_int_equal(n, 7);
    free(s);
    n = 0;
    CAPTURE(s, ta_facts_csv(out, f, TA_FACTS_N(f), false, "", &n));
    assert_string_equal(s, "39.8,,12345678901,true,,\"t\"\"16, b\",");
    free(s);
}

static void test_flags(void **state)
{
    (void)state;
    char buf[512], *s;
    const unsigned two = TA_FLAG_NOT_CONTAINED | TA_FLAG_SQUARE_CORNER;
    assert_string_equal(ta_flags_text(buf, sizeof buf, 0, ~0u, " ", "-"), "-");
    char want[128]; /* in bit order: NOT_CONTAINED is bit 0, SQUARE_CORNER bit 3 */
    snprintf(want, sizeof want, "%s, %s", ta_flag_name(TA_FLAG_NOT_CONTAINED), ta_flag_name(TA_FLAG_SQUARE_CORNER));
    assert_string_equal(ta_flags_text(buf, sizeof buf, two, ~0u, ", ", ""), want);
    assert_string_equal(ta_flags_text(buf, sizeof buf, two, TA_FLAG_SQUARE_CORNER, " ", ""),
                        ta_flag_name(TA_FLAG_SQUARE_CORNER));
    CAPTURE(s, (ta_flags_json(out, 0), ta_flags_json(out, TA_FLAG_SQUARE_CORNER)));
    snprintf(want, sizeof want, "[][\"%s\"]", ta_flag_name(TA_FLAG_SQUARE_CORNER));
    assert_string_equal(s, want);
    free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_numbers),
        cmocka_unit_test(test_number_text),
        cmocka_unit_test(test_strings),
        cmocka_unit_test(test_members),
        cmocka_unit_test(test_facts),
        cmocka_unit_test(test_flags),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
