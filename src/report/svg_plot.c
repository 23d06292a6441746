/*
 * svg_plot.c - line plots as SVG (see svg_plot.h).
 *
 * Layout, in SVG user units: a 640-wide figure, title on top, plot area
 * [PL, PR] x [PT, PB], the x-axis label under it, then the legend, one entry
 * per line.  Coordinates are written with two decimals, so equal inputs give
 * equal bytes.
 */
#include <math.h>
#include <string.h>

#include "svg_plot.h"

enum { W = 640, PL = 76, PR = 616, PT = 44, PB = 330, LEGEND_TOP = 394, LEGEND_ROW = 20 };

#define FONT "DejaVu Sans, Liberation Sans, Arial, Helvetica, sans-serif"

/* Okabe-Ito colours, each with its own dash pattern */
static const struct {
    const char *colour;
    const char *dash; /* "" = solid */
    double width;
} STYLE[SVG_STYLES] = {
    {"#0072B2", "", 2.5},          /* blue, solid */
    {"#D55E00", "9 4", 2.0},       /* vermillion, dashed */
    {"#009E73", "2 3", 2.5},       /* bluish green, dotted */
    {"#CC79A7", "10 3 2 3", 2.0},  /* reddish purple, dash-dot */
    {"#E69F00", "14 5", 2.0},      /* orange, long dash */
    {"#000000", "4 2 4 6", 1.5},   /* black, paired dash */
};

void ta_svg_xml_text(FILE *out, const char *s)
{
    for (; s && *s; s++) {
        switch (*s) {
        case '&': fputs("&amp;", out); break;
        case '<': fputs("&lt;", out); break;
        case '>': fputs("&gt;", out); break;
        case '"': fputs("&quot;", out); break;
        case '\'': fputs("&#39;", out); break;
        default:
            /* control characters are not allowed in XML 1.0 */
            if ((unsigned char)*s < 0x20 && *s != '\t' && *s != '\n')
                fputc(' ', out);
            else
                fputc(*s, out);
        }
    }
}

void ta_svg_nice_axis(double min, double max, int target, double *lo, double *hi, double *step)
{
    if (!(max > min)) {
        double pad = fabs(min) > 0.0 ? 0.1 * fabs(min) : 1.0;
        min -= pad;
        max += pad;
    }
    double raw = (max - min) / (target > 0 ? target : 5);
    double p = pow(10.0, floor(log10(raw)));
    double f = raw / p;
    double m = f <= 1.0 + 1e-9 ? 1.0 : f <= 2.0 + 1e-9 ? 2.0 : f <= 5.0 + 1e-9 ? 5.0 : 10.0;
    *step = m * p;
    *lo = floor(min / *step + 1e-9) * *step;
    *hi = ceil(max / *step - 1e-9) * *step;
}

/* A number with d decimals, never "-0". */
static void num(FILE *out, double v, int d)
{
    char buf[64];
    snprintf(buf, sizeof buf, "%.*f", d, v);
    int zero = 1;
    for (const char *c = buf; *c; c++)
        if (*c >= '1' && *c <= '9')
            zero = 0;
    fputs(zero && buf[0] == '-' ? buf + 1 : buf, out);
}

static int decimals_for(double step)
{
    int d = (int)-floor(log10(step) + 1e-9);
    return d > 0 ? d : 0;
}

typedef struct {
    double x_lo, x_hi, x_step, y_lo, y_hi, y_step;
} axes;

static double px(const axes *a, double x)
{
    return PL + (x - a->x_lo) / (a->x_hi - a->x_lo) * (PR - PL);
}

static double py(const axes *a, double y)
{
    return PB - (y - a->y_lo) / (a->y_hi - a->y_lo) * (PB - PT);
}

static void extend(double v, double *lo, double *hi, int *any)
{
    if (!isfinite(v))
        return;
    if (!*any || v < *lo)
        *lo = v;
    if (!*any || v > *hi)
        *hi = v;
    *any = 1;
}

static void compute_axes(const svg_plot *p, axes *a)
{
    double xl = 0, xh = 0, yl = 0, yh = 0;
    int xa = 0, ya = 0;
    for (size_t s = 0; s < p->n_series; s++)
        for (size_t i = 0; i < p->series[s].n; i++) {
            extend(p->series[s].x[i], &xl, &xh, &xa);
            extend(p->series[s].y[i], &yl, &yh, &ya);
        }
    for (size_t r = 0; r < p->n_rules; r++) {
        if (p->rules[r].vertical)
            extend(p->rules[r].value, &xl, &xh, &xa);
        else
            extend(p->rules[r].value, &yl, &yh, &ya);
    }
    if (p->has_band) {
        extend(p->band_lo, &xl, &xh, &xa);
        extend(p->band_hi, &xl, &xh, &xa);
    }
    for (size_t m = 0; m < p->n_marks; m++) {
        extend(p->marks[m].x, &xl, &xh, &xa);
        extend(p->marks[m].y, &yl, &yh, &ya);
    }
    if (p->x_zero)
        extend(0.0, &xl, &xh, &xa);
    if (p->y_zero)
        extend(0.0, &yl, &yh, &ya);
    ta_svg_nice_axis(xl, xh, 6, &a->x_lo, &a->x_hi, &a->x_step);
    /* room above the highest point for the labels */
    ta_svg_nice_axis(yl, yh + 0.08 * (yh - yl), 5, &a->y_lo, &a->y_hi, &a->y_step);
    if (p->equal_aspect) {
        /* one step for both, and the axis with fewer units per pixel widened
         * about its centre to the other's scale */
        double step = fmax(a->x_step, a->y_step);
        a->x_step = a->y_step = step;
        double ux = (a->x_hi - a->x_lo) / (PR - PL), uy = (a->y_hi - a->y_lo) / (PB - PT);
        if (ux > uy) {
            double c = 0.5 * (a->y_lo + a->y_hi), h = 0.5 * ux * (PB - PT);
            a->y_lo = c - h;
            a->y_hi = c + h;
        } else {
            double c = 0.5 * (a->x_lo + a->x_hi), h = 0.5 * uy * (PR - PL);
            a->x_lo = c - h;
            a->x_hi = c + h;
        }
    }
}

/* The ticks of an axis: first value and count.  A nice axis starts on a
 * multiple of its step; a widened one (equal_aspect) has them inside it. */
static void tick_range(const svg_plot *p, double lo, double hi, double step, double *first, long *count)
{
    if (!p->equal_aspect) {
        *first = lo;
        *count = lround((hi - lo) / step);
        return;
    }
    *first = ceil(lo / step - 1e-9) * step;
    *count = (long)floor((hi - *first) / step + 1e-9);
}

static void stroke_attrs(FILE *out, int style)
{
    int s = style >= 0 && style < SVG_STYLES ? style : 0;
    fprintf(out, " stroke=\"%s\" stroke-width=\"%.1f\"", STYLE[s].colour, STYLE[s].width);
    if (STYLE[s].dash[0])
        fprintf(out, " stroke-dasharray=\"%s\"", STYLE[s].dash);
}

/* Marks differ by shape: circle, square, diamond, triangle. */
static void marker(FILE *out, int shape, double x, double y)
{
    fputs("<path d=\"", out);
    switch (shape % 4) {
    case 0:
        fputs("M", out); num(out, x - 5, 2); fputc(',', out); num(out, y, 2);
        fputs("a5,5 0 1,0 10,0a5,5 0 1,0 -10,0z", out);
        break;
    case 1:
        fputs("M", out); num(out, x - 4.5, 2); fputc(',', out); num(out, y - 4.5, 2);
        fputs("h9v9h-9z", out);
        break;
    case 2:
        fputs("M", out); num(out, x, 2); fputc(',', out); num(out, y - 6, 2);
        fputs("l6,6l-6,6l-6,-6z", out);
        break;
    default:
        fputs("M", out); num(out, x, 2); fputc(',', out); num(out, y - 6, 2);
        fputs("l6,10h-12z", out);
    }
    fputs("\" fill=\"#000000\" stroke=\"#ffffff\" stroke-width=\"1\"/>\n", out);
}

static void text_at(FILE *out, double x, double y, const char *anchor, const char *extra, const char *s)
{
    fputs("<text x=\"", out);
    num(out, x, 2);
    fputs("\" y=\"", out);
    num(out, y, 2);
    fprintf(out, "\" text-anchor=\"%s\"%s>", anchor, extra ? extra : "");
    ta_svg_xml_text(out, s);
    fputs("</text>\n", out);
}

/* A point of a points-only series: its style's colour and a shape by style
 * (circle, square, diamond), so that no two series differ by colour alone. */
static void series_marker(FILE *out, int style, double x, double y)
{
    int s = style >= 0 && style < SVG_STYLES ? style : 0;
    fputs("<path d=\"", out);
    if (s % 3 == 0) {
        fputs("M", out); num(out, x - 4.5, 2); fputc(',', out); num(out, y, 2);
        fputs("a4.5,4.5 0 1,0 9,0a4.5,4.5 0 1,0 -9,0z", out);
    } else if (s % 3 == 1) {
        fputs("M", out); num(out, x - 4, 2); fputc(',', out); num(out, y - 4, 2);
        fputs("h8v8h-8z", out);
    } else {
        fputs("M", out); num(out, x, 2); fputc(',', out); num(out, y - 5.5, 2);
        fputs("l5.5,5.5l-5.5,5.5l-5.5,-5.5z", out);
    }
    fprintf(out, "\" fill=\"%s\" stroke=\"#ffffff\" stroke-width=\"1\"/>\n", STYLE[s].colour);
}

static void legend_line(FILE *out, int row, int style, const char *label)
{
    double y = LEGEND_TOP + row * LEGEND_ROW;
    fprintf(out, "<line x1=\"%d\" y1=\"%.2f\" x2=\"%d\" y2=\"%.2f\"", PL, y - 4, PL + 36, y - 4);
    stroke_attrs(out, style);
    fputs("/>\n", out);
    text_at(out, PL + 44, y, "start", NULL, label);
}

void ta_svg_plot_write(FILE *out, const svg_plot *p)
{
    axes a;
    compute_axes(p, &a);
    int rows = (int)(p->n_series + p->n_rules + p->n_marks + (p->has_band ? 1 : 0) + (p->n_ticks ? 1 : 0));
    int h = LEGEND_TOP + rows * LEGEND_ROW;

    if (p->standalone)
        fputs("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n", out);
    fprintf(out, "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 %d %d\" width=\"%d\" height=\"%d\" "
                 "role=\"img\" aria-labelledby=\"%s-title\" font-family=\"%s\" font-size=\"13\">\n",
            W, h, W, h, p->id, FONT);
    fprintf(out, "<title id=\"%s-title\">", p->id);
    ta_svg_xml_text(out, p->title);
    fputs("</title>\n", out);
    fprintf(out, "<rect x=\"0\" y=\"0\" width=\"%d\" height=\"%d\" fill=\"#ffffff\"/>\n", W, h);
    text_at(out, W / 2.0, 22, "middle", " font-size=\"15\" font-weight=\"bold\"", p->title);
    fprintf(out, "<defs><clipPath id=\"%s-clip\"><rect x=\"%d\" y=\"%d\" width=\"%d\" height=\"%d\"/></clipPath></defs>\n",
            p->id, PL, PT, PR - PL, PB - PT);

    /* band, grid, axes, ticks */
    if (p->has_band) {
        fputs("<rect x=\"", out);
        num(out, px(&a, p->band_lo), 2);
        fprintf(out, "\" y=\"%d\" width=\"", PT);
        num(out, px(&a, p->band_hi) - px(&a, p->band_lo), 2);
        fprintf(out, "\" height=\"%d\" fill=\"#000000\" fill-opacity=\"0.07\"/>\n", PB - PT);
    }
    int xd = decimals_for(a.x_step), yd = decimals_for(a.y_step);
    double x0, y0;
    long nx, ny;
    tick_range(p, a.x_lo, a.x_hi, a.x_step, &x0, &nx);
    tick_range(p, a.y_lo, a.y_hi, a.y_step, &y0, &ny);
    fputs("<g stroke=\"#d9d9d9\" stroke-width=\"1\">\n", out);
    for (long i = 0; i <= nx; i++) {
        double x = px(&a, x0 + (double)i * a.x_step);
        fputs("<line x1=\"", out); num(out, x, 2);
        fprintf(out, "\" y1=\"%d\" x2=\"", PT); num(out, x, 2);
        fprintf(out, "\" y2=\"%d\"/>\n", PB);
    }
    for (long i = 0; i <= ny; i++) {
        double y = py(&a, y0 + (double)i * a.y_step);
        fprintf(out, "<line x1=\"%d\" y1=\"", PL); num(out, y, 2);
        fprintf(out, "\" x2=\"%d\" y2=\"", PR); num(out, y, 2);
        fputs("\"/>\n", out);
    }
    fputs("</g>\n", out);
    fprintf(out, "<rect x=\"%d\" y=\"%d\" width=\"%d\" height=\"%d\" fill=\"none\" stroke=\"#000000\" "
                 "stroke-width=\"1\"/>\n", PL, PT, PR - PL, PB - PT);
    char buf[64];
    for (long i = 0; i <= nx; i++) {
        double v = x0 + (double)i * a.x_step, x = px(&a, v);
        fputs("<line x1=\"", out); num(out, x, 2);
        fprintf(out, "\" y1=\"%d\" x2=\"", PB); num(out, x, 2);
        fprintf(out, "\" y2=\"%d\" stroke=\"#000000\"/>\n", PB + 5);
        snprintf(buf, sizeof buf, "%.*f", xd, fabs(v) < 1e-9 * a.x_step ? 0.0 : v);
        text_at(out, x, PB + 20, "middle", NULL, buf);
    }
    for (long i = 0; i <= ny; i++) {
        double v = y0 + (double)i * a.y_step, y = py(&a, v);
        fprintf(out, "<line x1=\"%d\" y1=\"", PL - 5); num(out, y, 2);
        fprintf(out, "\" x2=\"%d\" y2=\"", PL); num(out, y, 2);
        fputs("\" stroke=\"#000000\"/>\n", out);
        snprintf(buf, sizeof buf, "%.*f", yd, fabs(v) < 1e-9 * a.y_step ? 0.0 : v);
        text_at(out, PL - 8, y + 4, "end", NULL, buf);
    }
    text_at(out, (PL + PR) / 2.0, PB + 42, "middle", NULL, p->x_label);
    char rot[96];
    snprintf(rot, sizeof rot, " transform=\"rotate(-90 18 %.2f)\"", (PT + PB) / 2.0);
    text_at(out, 18, (PT + PB) / 2.0, "middle", rot, p->y_label);

    /* data, clipped to the plot area */
    fprintf(out, "<g clip-path=\"url(#%s-clip)\" fill=\"none\">\n", p->id);
    for (size_t t = 0; t < p->n_ticks; t++) {
        double x = px(&a, p->tick_x[t]);
        fputs("<line x1=\"", out); num(out, x, 2);
        fprintf(out, "\" y1=\"%d\" x2=\"", PT); num(out, x, 2);
        fprintf(out, "\" y2=\"%d\" stroke=\"#777777\" stroke-width=\"1\" stroke-dasharray=\"1 3\"/>\n", PB);
    }
    for (size_t r = 0; r < p->n_rules; r++) {
        const svg_rule *ru = &p->rules[r];
        if (ru->vertical) {
            double x = px(&a, ru->value);
            fputs("<line x1=\"", out); num(out, x, 2);
            fprintf(out, "\" y1=\"%d\" x2=\"", PT); num(out, x, 2);
            fprintf(out, "\" y2=\"%d\"", PB);
        } else {
            double y = py(&a, ru->value);
            fprintf(out, "<line x1=\"%d\" y1=\"", PL); num(out, y, 2);
            fprintf(out, "\" x2=\"%d\" y2=\"", PR); num(out, y, 2);
            fputs("\"", out);
        }
        stroke_attrs(out, ru->style);
        fputs("/>\n", out);
    }
    for (size_t s = 0; s < p->n_series; s++) {
        const svg_series *se = &p->series[s];
        if (p->points & (1u << s))
            continue; /* drawn with the marks, on top */
        fputs("<polyline points=\"", out);
        for (size_t i = 0; i < se->n; i++) {
            if (i)
                fputc(' ', out);
            num(out, px(&a, se->x[i]), 2);
            fputc(',', out);
            num(out, py(&a, se->y[i]), 2);
        }
        fputs("\" stroke-linejoin=\"round\"", out);
        stroke_attrs(out, se->style);
        fputs("/>\n", out);
    }
    fputs("</g>\n", out);

    /* direct labels: ticks, rules, then marks (on top) */
    for (size_t t = 0; t < p->n_ticks; t++) {
        char nb[24];
        snprintf(nb, sizeof nb, "%zu", t + 1);
        text_at(out, px(&a, p->tick_x[t]), PT + 12 + 11 * (double)(t % 2), "middle",
                " font-size=\"10\" fill=\"#555555\"", nb);
    }
    int n_vertical = 0;
    for (size_t r = 0; r < p->n_rules; r++) {
        const svg_rule *ru = &p->rules[r];
        if (ru->vertical) {
            double x = px(&a, ru->value);
            int right = x > (PL + PR) / 2.0;
            text_at(out, right ? x - 5 : x + 5, PB - 8 - 16 * n_vertical++, right ? "end" : "start",
                    " paint-order=\"stroke\" stroke=\"#ffffff\" stroke-width=\"4\"", ru->label);
        } else {
            double y = py(&a, ru->value);
            text_at(out, PL + 6, y - 5, "start", " paint-order=\"stroke\" stroke=\"#ffffff\" stroke-width=\"4\"",
                    ru->label);
        }
    }
    for (size_t s = 0; s < p->n_series; s++) {
        const svg_series *se = &p->series[s];
        for (size_t i = 0; (p->points & (1u << s)) && i < se->n; i++)
            series_marker(out, se->style, px(&a, se->x[i]), py(&a, se->y[i]));
    }
    for (size_t m = 0; m < p->n_marks; m++) {
        const svg_mark *mk = &p->marks[m];
        double x = px(&a, mk->x), y = py(&a, mk->y);
        marker(out, (int)m, x, y);
        int right = x > (PL + PR) / 2.0;
        double ty = y - 9 < PT + 12 ? y + 20 : y - 9;
        text_at(out, right ? x - 9 : x + 9, ty, right ? "end" : "start",
                " font-weight=\"bold\" paint-order=\"stroke\" stroke=\"#ffffff\" stroke-width=\"4\"", mk->note);
    }

    /* legend */
    int row = 0;
    for (size_t s = 0; s < p->n_series; s++) {
        if (p->points & (1u << s)) {
            double y = LEGEND_TOP + row++ * LEGEND_ROW;
            series_marker(out, p->series[s].style, PL + 18, y - 4);
            text_at(out, PL + 44, y, "start", NULL, p->series[s].label);
        } else {
            legend_line(out, row++, p->series[s].style, p->series[s].label);
        }
    }
    for (size_t r = 0; r < p->n_rules; r++)
        legend_line(out, row++, p->rules[r].style, p->rules[r].label);
    if (p->has_band) {
        double y = LEGEND_TOP + row++ * LEGEND_ROW;
        fprintf(out, "<rect x=\"%d\" y=\"%.2f\" width=\"36\" height=\"12\" fill=\"#000000\" fill-opacity=\"0.07\" "
                     "stroke=\"#999999\"/>\n", PL, y - 10);
        text_at(out, PL + 44, y, "start", NULL, p->band_label);
    }
    if (p->n_ticks) {
        double y = LEGEND_TOP + row++ * LEGEND_ROW;
        fprintf(out, "<line x1=\"%d\" y1=\"%.2f\" x2=\"%d\" y2=\"%.2f\" stroke=\"#777777\" stroke-width=\"1\" "
                     "stroke-dasharray=\"1 3\"/>\n", PL, y - 4, PL + 36, y - 4);
        text_at(out, PL + 44, y, "start", NULL, p->ticks_label);
    }
    for (size_t m = 0; m < p->n_marks; m++) {
        double y = LEGEND_TOP + row++ * LEGEND_ROW;
        marker(out, (int)m, PL + 18, y - 4);
        text_at(out, PL + 44, y, "start", NULL, p->marks[m].label);
    }
    fputs("</svg>\n", out);
}
