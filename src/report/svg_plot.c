/*
 * svg_plot.c - line plots as SVG (see svg_plot.h).
 *
 * Layout, in SVG user units: a 640-wide figure, title on top, plot area
 * [PL, PR] x [PT, PB] (PB = PT + the plot's height: 286 unless it asks for
 * another), the x-axis label under it, then the legend, one entry per line.
 * Coordinates are written with two decimals, so equal inputs give equal bytes.
 */
#include <math.h>
#include <stdbool.h>
#include <string.h>

#include "svg_plot.h"

enum { W = 640, PL = 76, PR = 616, PT = 44, PLOT_HEIGHT = 286, LEGEND_GAP = 64, LEGEND_ROW = 20 };
enum { EQUAL_MARGIN = 24 };   /* px around the data of an equal_aspect plot: room for its labels and markers */
/* a label (svg_label): 12 px bold; a digit is about 0.7 em wide, a capital 0.73 em high */
#define LABEL_CHAR_W 8.4
#define LABEL_H 9.0
#define LABEL_GAP 5.0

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
    int pb;             /* the plot area's bottom (PT + its height) */
} axes;

static double px(const axes *a, double x)
{
    return PL + (x - a->x_lo) / (a->x_hi - a->x_lo) * (PR - PL);
}

static double py(const axes *a, double y)
{
    return a->pb - (y - a->y_lo) / (a->y_hi - a->y_lo) * (a->pb - PT);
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
    for (size_t l = 0; l < p->n_labels; l++) {
        extend(p->labels[l].x, &xl, &xh, &xa);
        extend(p->labels[l].y, &yl, &yh, &ya);
    }
    if (p->x_zero)
        extend(0.0, &xl, &xh, &xa);
    if (p->y_zero)
        extend(0.0, &yl, &yh, &ya);
    a->pb = PT + (p->plot_height > 0 ? p->plot_height : PLOT_HEIGHT);
    if (p->equal_aspect) {
        /* one scale for both axes, the data's own extent (not a nice axis's)
         * filling the plot area less the margin along its longer side,
         * centred; ticks at the nicer (larger) of the two axes' steps */
        double wp = PR - PL, hp = a->pb - PT;
        double u = fmax((xh - xl) / (wp - 2 * EQUAL_MARGIN), (yh - yl) / (hp - 2 * EQUAL_MARGIN));
        if (!(u > 0.0) || !isfinite(u))
            u = 1.0 / EQUAL_MARGIN;
        double cx = 0.5 * (xl + xh), cy = 0.5 * (yl + yh);
        a->x_lo = cx - 0.5 * u * wp;
        a->x_hi = cx + 0.5 * u * wp;
        a->y_lo = cy - 0.5 * u * hp;
        a->y_hi = cy + 0.5 * u * hp;
        double lo, hi, sx, sy;
        ta_svg_nice_axis(a->x_lo, a->x_hi, 6, &lo, &hi, &sx);
        ta_svg_nice_axis(a->y_lo, a->y_hi, 5, &lo, &hi, &sy);
        a->x_step = a->y_step = fmax(sx, sy);
        return;
    }
    ta_svg_nice_axis(xl, xh, 6, &a->x_lo, &a->x_hi, &a->x_step);
    /* room above the highest point for the labels */
    ta_svg_nice_axis(yl, yh + 0.08 * (yh - yl), 5, &a->y_lo, &a->y_hi, &a->y_step);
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

/* A segments series (ticks): its style's colour and width, solid. */
static void segment_attrs(FILE *out, int style)
{
    int s = style >= 0 && style < SVG_STYLES ? style : 0;
    fprintf(out, " stroke=\"%s\" stroke-width=\"%.1f\"", STYLE[s].colour, STYLE[s].width);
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
 * (circle, square, diamond, triangle up, triangle down, ring), so that no two
 * series differ by colour alone.  The ring is drawn open, around what it marks. */
static void series_marker(FILE *out, int style, double x, double y)
{
    int s = style >= 0 && style < SVG_STYLES ? style : 0;
    fputs("<path d=\"", out);
    switch (s) {
    case 0:
        fputs("M", out); num(out, x - 4.5, 2); fputc(',', out); num(out, y, 2);
        fputs("a4.5,4.5 0 1,0 9,0a4.5,4.5 0 1,0 -9,0z", out);
        break;
    case 1:
        fputs("M", out); num(out, x - 4, 2); fputc(',', out); num(out, y - 4, 2);
        fputs("h8v8h-8z", out);
        break;
    case 2:
        fputs("M", out); num(out, x, 2); fputc(',', out); num(out, y - 5.5, 2);
        fputs("l5.5,5.5l-5.5,5.5l-5.5,-5.5z", out);
        break;
    case 3:
        fputs("M", out); num(out, x, 2); fputc(',', out); num(out, y - 6.5, 2);
        fputs("l6.5,10.5h-13z", out);
        break;
    case 4:
        fputs("M", out); num(out, x, 2); fputc(',', out); num(out, y + 6.5, 2);
        fputs("l6.5,-10.5h-13z", out);
        break;
    default:
        fputs("M", out); num(out, x - 7, 2); fputc(',', out); num(out, y, 2);
        fprintf(out, "a7,7 0 1,0 14,0a7,7 0 1,0 -14,0z\" fill=\"none\" stroke=\"%s\" stroke-width=\"2\"/>\n",
                STYLE[s].colour);
        return;
    }
    fprintf(out, "\" fill=\"%s\" stroke=\"#ffffff\" stroke-width=\"1\"/>\n", STYLE[s].colour);
}

#define LABEL_ATTRS " font-size=\"12\" font-weight=\"bold\" paint-order=\"stroke\" stroke=\"#ffffff\" stroke-width=\"3\""

/* Where a label goes: its text's centre (*cx, *cy) and half-width (*hw): beside
 * its point, moved along its direction until the text's box clears the point
 * by LABEL_GAP, kept inside the plot area. */
static void label_place(const axes *a, const svg_label *lb, double *cx_out, double *cy_out, double *hw)
{
    double x = px(a, lb->x), y = py(a, lb->y);
    double ux = lb->dx, uy = -lb->dy, len = hypot(ux, uy); /* on the page y points down */
    if (!(len > 0.0) || !isfinite(len)) {
        ux = 0.0;
        uy = -1.0;
    } else {
        ux /= len;
        uy /= len;
    }
    double tw = LABEL_CHAR_W * (double)strlen(lb->text ? lb->text : ""), th = LABEL_H;
    double d = LABEL_GAP + 0.5 * (fabs(ux) * tw + fabs(uy) * th);
    double cx = x + ux * d, cy = y + uy * d;
    *cx_out = fmin(fmax(cx, PL + 0.5 * tw + 2.0), PR - 0.5 * tw - 2.0);
    *cy_out = fmin(fmax(cy, PT + 0.5 * th + 2.0), a->pb - 0.5 * th - 2.0);
    *hw = 0.5 * tw;
}

static void label_at(FILE *out, const axes *a, const svg_label *lb)
{
    double cx, cy, hw;
    label_place(a, lb, &cx, &cy, &hw);
    text_at(out, cx, cy + 0.5 * LABEL_H, "middle", LABEL_ATTRS, lb->text);
}

/* A mark's note (13 px bold, about 0.65 em a character) whose baseline starts
 * (anchor "start") or ends ("end") at (x, y) overlaps a label. */
static bool note_hits_label(const svg_plot *p, const axes *a, double x, double y, bool end, const char *note)
{
    double w = 8.5 * (double)strlen(note ? note : ""), x0 = end ? x - w : x, x1 = end ? x : x + w;
    double y0 = y - 11.0, y1 = y + 3.0;
    for (size_t l = 0; l < p->n_labels; l++) {
        double cx, cy, hw;
        label_place(a, &p->labels[l], &cx, &cy, &hw);
        if (x0 < cx + hw && cx - hw < x1 && y0 < cy + 0.5 * LABEL_H + 2.0 && cy - 0.5 * LABEL_H - 2.0 < y1)
            return true;
    }
    return false;
}

static void legend_line(FILE *out, int top, int row, int style, const char *label)
{
    double y = top + row * LEGEND_ROW;
    fprintf(out, "<line x1=\"%d\" y1=\"%.2f\" x2=\"%d\" y2=\"%.2f\"", PL, y - 4, PL + 36, y - 4);
    stroke_attrs(out, style);
    fputs("/>\n", out);
    text_at(out, PL + 44, y, "start", NULL, label);
}

void ta_svg_plot_write(FILE *out, const svg_plot *p)
{
    axes a;
    compute_axes(p, &a);
    const int PB = a.pb, LEGEND_TOP = a.pb + LEGEND_GAP;
    int rows = (int)(p->n_series + p->n_rules + p->n_marks + (p->has_band ? 1 : 0) + (p->n_ticks ? 1 : 0) +
                     (p->n_labels ? 1 : 0));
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
        if (p->segments & (1u << s)) {
            /* one path of separate strokes; solid: a dash pattern on a tick of ~20 px would cut it */
            fputs("<path d=\"", out);
            for (size_t i = 0; i + 1 < se->n; i += 2) {
                fputs(i ? " M" : "M", out);
                num(out, px(&a, se->x[i]), 2);
                fputc(',', out);
                num(out, py(&a, se->y[i]), 2);
                fputc('L', out);
                num(out, px(&a, se->x[i + 1]), 2);
                fputc(',', out);
                num(out, py(&a, se->y[i + 1]), 2);
            }
            fputs("\"", out);
            segment_attrs(out, se->style);
            fputs("/>\n", out);
            continue;
        }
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
    for (size_t l = 0; l < p->n_labels; l++)
        label_at(out, &a, &p->labels[l]);
    for (size_t m = 0; m < p->n_marks; m++) {
        const svg_mark *mk = &p->marks[m];
        double x = px(&a, mk->x), y = py(&a, mk->y);
        marker(out, (int)m, x, y);
        int right = x > (PL + PR) / 2.0;
        double ty = y - 9 < PT + 12 ? y + 20 : y - 9;
        /* a note over a label goes below its point (or above, when it was below) */
        if (p->n_labels && note_hits_label(p, &a, right ? x - 9 : x + 9, ty, right, mk->note)) {
            double alt = ty < y ? y + 20 : y - 9;
            if (alt < a.pb - 2 && alt > PT + 12 && !note_hits_label(p, &a, right ? x - 9 : x + 9, alt, right, mk->note))
                ty = alt;
        }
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
        } else if (p->segments & (1u << s)) {
            /* three slanted ticks: a shape of their own, not a line told apart by colour */
            double y = LEGEND_TOP + row++ * LEGEND_ROW;
            fprintf(out, "<path d=\"M%d,%.2fl8,-10M%d,%.2fl8,-10M%d,%.2fl8,-10\" fill=\"none\"", PL + 2, y + 1, PL + 14, y + 1,
                    PL + 26, y + 1);
            segment_attrs(out, p->series[s].style);
            fputs("/>\n", out);
            text_at(out, PL + 44, y, "start", NULL, p->series[s].label);
        } else {
            legend_line(out, LEGEND_TOP, row++, p->series[s].style, p->series[s].label);
        }
    }
    for (size_t r = 0; r < p->n_rules; r++)
        legend_line(out, LEGEND_TOP, row++, p->rules[r].style, p->rules[r].label);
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
    if (p->n_labels) {
        double y = LEGEND_TOP + row++ * LEGEND_ROW;
        text_at(out, PL + 18, y, "middle", LABEL_ATTRS, p->labels[0].text);
        text_at(out, PL + 44, y, "start", NULL, p->labels_legend);
    }
    for (size_t m = 0; m < p->n_marks; m++) {
        double y = LEGEND_TOP + row++ * LEGEND_ROW;
        marker(out, (int)m, PL + 18, y - 4);
        text_at(out, PL + 44, y, "start", NULL, p->marks[m].label);
    }
    fputs("</svg>\n", out);
}
