/*
 * test_svg_plot.c - white-box tests of the report module's SVG plotting
 * helpers (src/report/svg_plot.h, internal to the library; the Makefile gives
 * this test alone -Isrc/report).  Everything else is tested through the
 * public headers.
 *
 * Oracles: the 1-2-5 rule for axis steps with about 6 intervals, the axis
 * covering the data; XML 1.0 for what escaping must replace.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "svg_plot.h"
#include "test_util.h"

static void test_nice_axis(void **state)
{
    (void)state;
    const struct {
        double min, max, lo, hi, step;
    } cases[] = {
        {0, 12, 0, 12, 2},       {0, 14.2, 0, 15, 5},     {0, 3.44, 0, 4, 1},    {0, 0.135, 0, 0.15, 0.05},
        {0, 70.7, 0, 80, 20},    {-3.9, 6.9, -4, 8, 2},  {0, 23.4, 0, 25, 5},   {0, 1.04, 0, 1.2, 0.2},
        {2, 2, 1.8, 2.2, 0.1},   {0, 0, -1, 1, 0.5},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        double lo, hi, step;
        int target = 6;
        ta_svg_nice_axis(cases[i].min, cases[i].max, target, &lo, &hi, &step);
        double m = step / pow(10.0, floor(log10(step) + 1e-12));
        assert_true(fabs(m - 1) < 1e-9 || fabs(m - 2) < 1e-9 || fabs(m - 5) < 1e-9);
        assert_true(lo <= cases[i].min && hi >= cases[i].max);
        expect_near("step", "1-2-5 rule, about 6 intervals", step, cases[i].step, 1e-12);
        expect_near("axis low", "a multiple of the step", lo, cases[i].lo, 1e-12);
        expect_near("axis high", "a multiple of the step", hi, cases[i].hi, 1e-12);
    }
}

static void test_xml_escaping(void **state)
{
    (void)state;
    char *out = NULL;
    size_t len;
    FILE *mf = open_memstream(&out, &len);
    assert_non_null(mf);
    ta_svg_xml_text(mf, "<script>a & \"b\" 'c'</script>\x01");
    fclose(mf);
    assert_string_equal(out, "&lt;script&gt;a &amp; &quot;b&quot; &#39;c&#39;&lt;/script&gt; ");
    free(out);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_nice_axis),
        cmocka_unit_test(test_xml_escaping),
    };
    return cmocka_run_group_tests_name("svg_plot", tests, NULL, NULL);
}
