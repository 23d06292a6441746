/*
 * test_svg_plot.c - white-box tests of the report module's SVG plotting
 * helpers (src/report/svg_plot.h, internal to the library; the Makefile gives
 * this test alone -Isrc/report).  Everything else is tested through the
 * public headers.
 *
 * Oracles: the 1-2-5 rule for axis steps with about 6 intervals, the axis
 * covering the data; XML 1.0 for what escaping must replace; the layout's own
 * numbers (svg_plot.c: plot area [76, 616] x [44, 44 + height], a 24 px margin
 * round an equal-aspect plot's data, a label 12 px bold of 8.4 px a character
 * and 9 px high, 5 px from its point) for where the plan's pieces go, to the
 * 0.01 px the coordinates are written with.
 */
#include <stdbool.h>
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

/* The plot as a string (freed by the caller). */
static char *write_plot(const svg_plot *p)
{
    char *out = NULL;
    size_t len;
    FILE *mf = open_memstream(&out, &len);
    assert_non_null(mf);
    ta_svg_plot_write(mf, p);
    fclose(mf);
    return out;
}

/* The position of the text element whose content is exactly `text`; false when none. */
static bool text_pos(const char *svg, const char *text, double *x, double *y)
{
    char key[128];
    snprintf(key, sizeof key, ">%s</text>", text);
    const char *hit = strstr(svg, key);
    if (!hit)
        return false;
    const char *t = NULL;
    for (const char *q = svg; (q = strstr(q, "<text x=\"")) != NULL && q < hit; q++)
        t = q;
    return t && sscanf(t, "<text x=\"%lf\" y=\"%lf\"", x, y) == 2;
}

/* The points of the path markers whose outline follows "M x,y" with `tail`,
 * drawn in the plot area (above its bottom pb; the legend's samples are below). */
static size_t markers(const char *svg, const char *tail, double pb, double *xs, double *ys, size_t cap)
{
    size_t n = 0;
    for (const char *q = svg; (q = strstr(q, "<path d=\"M")) != NULL; q++) {
        double x, y;
        int used = 0;
        if (sscanf(q, "<path d=\"M%lf,%lf%n", &x, &y, &used) != 2 || strncmp(q + used, tail, strlen(tail)) != 0)
            continue;
        if (y < pb && n < cap) {
            xs[n] = x;
            ys[n++] = y;
        }
    }
    return n;
}

/* An equal-aspect plot (a plan view): the data fill the plot area less a 24
 * px margin along their longer extent, centred, one unit as long on both
 * axes; the plot area as tall as asked.  Points of styles 3, 4, 5 are
 * triangles up and down and an open ring (no two styles share a shape). */
static void test_equal_aspect_and_shapes(void **state)
{
    (void)state;
    const double X[] = {0, 100, 100, 0}, Y[] = {0, 0, 50, 50};
    svg_plot p;
    memset(&p, 0, sizeof p);
    p.id = "t";
    p.title = "plan";
    p.x_label = "east (m)";
    p.y_label = "north (m)";
    p.equal_aspect = true;
    p.plot_height = 400;
    p.points = 0xfu;
    p.series[p.n_series++] = (svg_series){X, Y, 4, "corners", 2};
    p.series[p.n_series++] = (svg_series){X, Y, 1, "up", 3};
    p.series[p.n_series++] = (svg_series){X + 1, Y + 1, 1, "down", 4};
    p.series[p.n_series++] = (svg_series){X + 2, Y + 2, 1, "ring", 5};
    char *svg = write_plot(&p);
    /* 44 + 400 (plot) + 64 (axis label, gap) + 4 legend rows of 20 */
    assert_non_null(strstr(svg, "viewBox=\"0 0 640 588\""));
    double xs[8], ys[8];
    assert_int_equal(markers(svg, "l5.5,5.5l-5.5,5.5l-5.5,-5.5z", 444, xs, ys, 8), 4);
    /* the diamond's path starts 5.5 px above its point */
    for (int i = 0; i < 4; i++)
        ys[i] += 5.5;
    expect_near("x of east 0", "the plot's left edge 76 + the margin 24", xs[0], 100.0, 0.006);
    expect_near("x of east 100", "the plot's right edge 616 - the margin 24", xs[1], 592.0, 0.006);
    double kx = (xs[1] - xs[0]) / 100.0, ky = (ys[0] - ys[3]) / 50.0;
    expect_near("px per unit north", "px per unit east (one scale)", ky, kx, 0.0003);
    expect_near("centre north", "the plot area's middle, (44 + 444) / 2", 0.5 * (ys[0] + ys[3]), 244.0, 0.006);
    double x, y;
    assert_int_equal(markers(svg, "l6.5,10.5h-13z", 444, &x, &y, 1), 1);     /* up, at (0, 0) */
    expect_near("triangle up: apex", "6.5 px above its point", y, ys[0] - 6.5, 0.006);
    assert_int_equal(markers(svg, "l6.5,-10.5h-13z", 444, &x, &y, 1), 1);    /* down, at (100, 0) */
    expect_near("triangle down: apex", "6.5 px below its point", y, ys[1] + 6.5, 0.006);
    assert_int_equal(markers(svg, "a7,7 0 1,0 14,0a7,7 0 1,0 -14,0z\" fill=\"none\"", 444, &x, &y, 1), 1);
    expect_near("ring: start", "7 px left of its point (100, 50)", x, xs[2] - 7.0, 0.006);
    free(svg);
}

/* Labels (a plan's curve numbers): beside their point in their direction,
 * clear of it by 5 px, inside the plot area, with one legend row; a mark's
 * note that would cover a label goes below its point. */
static void test_labels(void **state)
{
    (void)state;
    const double X[] = {0, 100}, Y[] = {0, 50};
    const svg_label L[] = {
        {50, 25, 1, 0, "12"},      /* east of the middle */
        {20, 10, 0, 1, "7"},       /* north of (20, 10) */
        {100, 50, 1, 1, "99"},     /* north-east of the corner: kept inside */
        {60, 40, 0, 1, "NOTE"},    /* north of the mark below, where its note would go */
    };
    svg_plot p;
    memset(&p, 0, sizeof p);
    p.id = "l";
    p.title = "labels";
    p.x_label = "east (m)";
    p.y_label = "north (m)";
    p.equal_aspect = true;
    p.points = 1u;
    p.series[p.n_series++] = (svg_series){X, Y, 2, "corners", 0};
    p.labels = L;
    p.n_labels = 4;
    p.labels_legend = "curve numbers";
    p.marks[p.n_marks++] = (svg_mark){60, 40, "mark", "a mark"};
    char *svg = write_plot(&p);
    /* the default plot height (286): 44 + 286 + 64 + 3 legend rows (series, labels, mark) */
    assert_non_null(strstr(svg, "viewBox=\"0 0 640 454\""));
    /* the scale from the two circles at (0, 0) and (100, 50) (a circle's path starts 4.5 px left) */
    double xs[2], ys[2];
    assert_int_equal(markers(svg, "a4.5,4.5 0 1,0 9,0", 330, xs, ys, 2), 2);
    double x0 = xs[0] + 4.5, y0 = ys[0], k = (xs[1] - xs[0]) / 100.0;
    double x, y;
    assert_true(text_pos(svg, "12", &x, &y));
    /* centred 5 px + half its width (2 x 8.4 / 2) east; baseline half its height (9 / 2) below the point */
    expect_near("label east: x", "the point + 5 + 8.4", x, x0 + 50 * k + 13.4, 0.02);
    expect_near("label east: baseline", "the point + 4.5", y, y0 - 25 * k + 4.5, 0.02);
    assert_true(text_pos(svg, "7", &x, &y));
    expect_near("label north: x", "the point's", x, x0 + 20 * k, 0.02);
    expect_near("label north: baseline", "5 px above the point", y, y0 - 10 * k - 5.0, 0.02);
    assert_true(text_pos(svg, "99", &x, &y));
    assert_true(x <= 616 - 8.4 - 2 + 0.01 && y - 9.0 >= 44 + 2 - 0.01);
    /* the legend: the first label's text as the sample, then the legend's text */
    const char *legend = strstr(svg, ">curve numbers</text>");
    assert_non_null(legend);
    assert_non_null(strstr(svg, "<text x=\"94.00\""));
    /* the mark's note would sit 9 px above its point, over NOTE: it goes 20 px below */
    double mx = x0 + 60 * k, my = y0 - 40 * k;
    assert_true(text_pos(svg, "mark", &x, &y));
    expect_near("note: x", "ends 9 px left of the mark (right of the middle)", x, mx - 9.0, 0.02);
    expect_near("note: y", "20 px below the mark (NOTE is above it)", y, my + 20.0, 0.02);
    free(svg);
    /* without the label in its way, the note stays above */
    p.n_labels = 3;
    svg = write_plot(&p);
    assert_true(text_pos(svg, "mark", &x, &y));
    expect_near("note: y", "9 px above the mark", y, my - 9.0, 0.02);
    free(svg);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_nice_axis),
        cmocka_unit_test(test_xml_escaping),
        cmocka_unit_test(test_equal_aspect_and_shapes),
        cmocka_unit_test(test_labels),
    };
    return cmocka_run_group_tests_name("svg_plot", tests, NULL, NULL);
}
