/*
 * svg_plot.h - line plots as SVG, for the HTML and Markdown reports (internal
 * to src/report/).
 *
 * A plot is a few data series, reference lines (the exit wall, the critical
 * angle), an optional shaded x range (the entry-angle envelope) and labelled
 * points.  Axes get "nice" ticks (1, 2 or 5 times a power of ten) and a label
 * with the unit; every element has an entry in the legend below the plot, and
 * styles differ by dash pattern as well as by colour (Okabe-Ito palette), so
 * nothing is told apart by colour alone.  All text is XML-escaped.
 * The output depends only on the input: no ids from counters, no dates.
 */
#ifndef TA_SVG_PLOT_H
#define TA_SVG_PLOT_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#define SVG_MAX_SERIES 8
#define SVG_MAX_RULES 4
#define SVG_MAX_MARKS 4
#define SVG_STYLES 6

typedef struct {
    const double *x, *y;
    size_t n;
    const char *label;  /* legend text */
    int style;          /* 0 .. SVG_STYLES-1: colour and dash pattern; as points (svg_plot.points) colour
                           and shape: circle, square, diamond, triangle up, triangle down, ring */
} svg_series;

typedef struct {
    bool vertical;      /* true: the line x = value; false: y = value */
    double value;
    const char *label;  /* written beside the line and in the legend */
    int style;
} svg_rule;

typedef struct {
    double x, y;
    const char *note;   /* short text beside the point */
    const char *label;  /* the legend's text */
} svg_mark;

/* A short text beside a point (a curve's number on a plan): centred on the
 * point moved from it in the direction (dx, dy) (data units, y up; any
 * length) until the text clears it. */
typedef struct {
    double x, y;
    double dx, dy;
    const char *text;
} svg_label;

typedef struct {
    const char *id;     /* unique within the document, [a-z0-9-] only (clip path ids) */
    const char *title;
    const char *x_label, *y_label; /* with units: "entry angle (deg)" */
    svg_series series[SVG_MAX_SERIES];
    size_t n_series;
    unsigned points;    /* bit s set: series s is drawn as a marker at each point (shape by style), no line:
                           values that are not a curve */
    unsigned segments;  /* bit s set: series s is pairs of points (2i, 2i + 1), each drawn as a short solid
                           line of its style's colour (ticks), and in the legend as three slanted ticks */
    svg_rule rules[SVG_MAX_RULES];
    size_t n_rules;
    bool has_band;
    double band_lo, band_hi;       /* shaded x range */
    const char *band_label;
    svg_mark marks[SVG_MAX_MARKS];
    size_t n_marks;
    const double *tick_x;          /* thin dotted vertical lines at these x (sections on a track),
                                      numbered 1, 2, ... at the top of the plot */
    size_t n_ticks;
    const char *ticks_label;       /* their legend text */
    const svg_label *labels;       /* bold texts at points (n_labels; NULL: none), one legend entry */
    size_t n_labels;
    const char *labels_legend;     /* that entry's text (the first label's text shows as its sample) */
    int plot_height;               /* the plot area's height in px; 0: the default (286) */
    bool x_zero, y_zero;           /* the axis range includes 0 */
    bool equal_aspect;             /* one unit is as long on both axes (a plan view): the data (series,
                                      marks, labels) fill the plot area at the scale of the longer
                                      extent, with a margin for the labels; ticks at the nice step's
                                      multiples inside the range */
    bool standalone;               /* a file of its own: XML declaration first */
} svg_plot;

void ta_svg_plot_write(FILE *out, const svg_plot *p);

/* Text with & < > " ' escaped: safe in XML/HTML text and quoted attributes. */
void ta_svg_xml_text(FILE *out, const char *s);

/* Nice axis: ticks lo, lo + step, ..., hi covering [min, max] with about
 * target intervals; step is 1, 2 or 5 times a power of ten. */
void ta_svg_nice_axis(double min, double max, int target, double *lo, double *hi, double *step);

#endif
