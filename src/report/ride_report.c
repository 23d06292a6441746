/*
 * ride_report.c - the ride in the audit reports (see ride_report.h).
 *
 * The plan view needs the centreline's plan, which the audit does not keep:
 * it is integrated here from the curvature (doc/physics.md section 10:
 * heading' = k(s), signed, left positive; C' = cos(theta) H in plan), with
 * RK2 (midpoint) steps of PLAN_STEP_M.  The curvature is piecewise linear, the
 * heading therefore piecewise quadratic, and the midpoint rule on a 0.5 m step
 * is exact for the heading and within ~1e-4 m per curve for the position:
 * far below a pixel of the figure.  Geometry for a drawing, not a result.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "facts.h"
#include "json.h"
#include "ride_report.h"
#include "speed_report.h"
#include "svg_plot.h"
#include "ta_report.h"

#define PLAN_STEP_M 0.5
#define PLAN_DRAW_EVERY 4        /* plan points drawn: every 2 m */
#define PLAN_LATERAL_SCALE 20.0 /* the ride line's offset from the centreline, exaggerated to be seen */
#define PLAN_LOCATION_STEP_M 5.0 /* a fillet location's markers on the plan view, this far apart */
/* The sled's heading on the plan view: a tick from the ride's line at a sample
 * at least PLAN_HEADING_EVERY_M past the last tick's, where the runners depart
 * from the track by more than PLAN_HEADING_MIN_DEG (about what a driver's
 * correction is; the nominal ride on a bank holds well under it), its
 * PLAN_HEADING_TICK_M long in plan.  Its angle to the centreline is drawn as
 * the offsets are, tan x PLAN_LATERAL_SCALE: a sled going where its runners
 * point moves across the track at tan(heading) per metre, so the tick then
 * lies along the exaggerated ride line, and where it does not the runners
 * slip. */
#define PLAN_HEADING_EVERY_M 10.0
#define PLAN_HEADING_MIN_DEG 1.0
#define PLAN_HEADING_TICK_M 8.0

/* ------------------------------------------------------------------ JSON */

void ta_ride_contact_json(FILE *out, const ta_ride_contact *c)
{
    const ta_fact f[] = {
        TA_FACT_N("station_m", c->station_m), TA_FACT_S("side", ta_side_name(c->side)),
        TA_FACT_N("speed_mps", c->speed_mps), TA_FACT_N("entry_angle_deg", c->entry_angle_deg),
    };
    ta_facts_json(out, f, TA_FACTS_N(f), "", ", ", "");
}

void ta_ride_bank_json(FILE *out, const ta_ride_bank *b)
{
    const ta_fact f[] = {
        TA_FACT_N("from_m", b->from_m), TA_FACT_N("to_m", b->to_m), TA_FACT_S("side", ta_side_name(b->side)),
        TA_FACT_N("max_height_m", b->max_height_m), TA_FACT_N("wall_height_m", b->wall_height_m),
    };
    fputc('{', out);
    ta_facts_json(out, f, TA_FACTS_N(f), "", ", ", "}");
}

void ta_ride_report_json(FILE *out, const ta_track_audit *a, const char *in)
{
    fprintf(out, "%s\"ride\": ", in);
    if (!a->has_ride) {
        fputs("null,\n", out);
        return;
    }
    const ta_ride_result *r = &a->ride;
    const ta_fact end[] = { TA_FACT_S("kind", ta_ride_end_name(r->end)), TA_FACT_N("station_m", r->end_station_m) };
    fprintf(out, "{\n%s  \"nominal\": {\"end\": {", in);
    ta_facts_json(out, end, TA_FACTS_N(end), "", ", ", "}, \"contacts\": [");
    for (size_t i = 0; i < r->n_contacts; i++) {
        fprintf(out, "%s\n%s    {", i ? "," : "", in);
        ta_ride_contact_json(out, &r->contacts[i]);
        fputs("}", out);
    }
    fprintf(out, r->n_contacts ? "\n%s  ], \"banks\": [" : "%s], \"banks\": [", r->n_contacts ? in : "");
    for (size_t i = 0; i < r->n_banks; i++) {
        fprintf(out, "%s\n%s    ", i ? "," : "", in);
        ta_ride_bank_json(out, &r->banks[i]);
    }
    fprintf(out, r->n_banks ? "\n%s  ]},\n" : "%s]},\n", r->n_banks ? in : "");
    fprintf(out, "%s  \"events\": [", in);
    for (size_t i = 0; i < a->n_ride_events; i++) {
        const ta_ride_event *e = &a->ride_events[i];
        const bool over = e->kind == TA_RIDE_END_OVERTOPPED;
        const ta_fact f[] = {
            TA_FACT_S("kind", over ? "overtopped" : "airborne"), TA_FACT_S("ride", "nominal"),
            TA_FACT_N("station_m", e->station_m), TA_FACT_S("side", ta_side_name(e->side)), TA_FACT_N("by_m", e->by_m),
        };
        fprintf(out, "%s\n%s    {", i ? "," : "", in);
        if (e->section < 0) {
            ta_facts_json(out, f, 2, "", ", ", ", ");
        } else { /* a ride of a section's envelope */
            const ta_fact of = TA_FACT_S("envelope_of", a->findings[e->section].section->id);
            ta_facts_json(out, f, 1, "", "", ", \"ride\": {");
            ta_facts_json(out, &of, 1, "", "", "}, ");
        }
        ta_facts_json(out, f + 2, over ? 3 : 1, "", ", ", "}"); /* over a wall: which, and by how much */
    }
    fprintf(out, a->n_ride_events ? "\n%s  ]\n%s},\n" : "%s]\n%s},\n", a->n_ride_events ? in : "", in);
}

/* ------------------------------------------------------------------ text */

/* The ride being sorted, for the comparator (qsort has no context argument;
 * thread-local, since reports may be written from several threads). */
static _Thread_local const ta_ride_result *bank_sort_ride;

/* By station, then side; ties by index, so the order is total and qsort
 * gives what a stable sort would (the insertion sort this replaced). */
static int cmp_bank(const void *x, const void *y)
{
    size_t i = *(const size_t *)x, j = *(const size_t *)y;
    const ta_ride_bank *a = &bank_sort_ride->banks[i], *b = &bank_sort_ride->banks[j];
    if (a->from_m != b->from_m)
        return a->from_m < b->from_m ? -1 : 1;
    if (a->side != b->side)
        return a->side < b->side ? -1 : 1;
    return (i > j) - (i < j);
}

size_t ta_ride_bank_order(const ta_ride_result *r, size_t *idx, size_t cap)
{
    if (!idx || cap < r->n_banks)
        return 0;
    for (size_t i = 0; i < r->n_banks; i++)
        idx[i] = i;
    /* qsort, not an insertion sort: a track can have ~10^5 banks */
    bank_sort_ride = r;
    if (r->n_banks > 1)
        qsort(idx, r->n_banks, sizeof *idx, cmp_bank);
    bank_sort_ride = NULL;
    return r->n_banks;
}

long ta_ride_curve_bank(const ta_ride_result *r, const size_t *order, size_t n, double a, double b)
{
    /* the banks starting before b are order[0 .. lo); going back from there,
     * a side is done at its first bank ending by a (each side's stretches do
     * not overlap, so its earlier ones end earlier still) */
    size_t lo = 0, hi = n;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (r->banks[order[mid]].from_m < b)
            lo = mid + 1;
        else
            hi = mid;
    }
    long best = -1;
    double best_len = 0.0;
    bool done[2] = {false, false};
    for (size_t k = lo; k-- > 0 && !(done[TA_SIDE_LEFT] && done[TA_SIDE_RIGHT]);) {
        const ta_ride_bank *bk = &r->banks[order[k]];
        if (done[bk->side])
            continue;
        if (bk->to_m <= a) {
            done[bk->side] = true;
            continue;
        }
        if (bk->from_m > r->end_station_m)
            continue; /* after the ride's end: not ridden */
        double len = fmin(bk->to_m, b) - fmax(bk->from_m, a);
        if (len > best_len || (len == best_len && best >= 0 && bk->max_height_m > r->banks[best].max_height_m)) {
            best = (long)order[k];
            best_len = len;
        }
    }
    return best;
}

const char *ta_ride_angle_text(char *buf, size_t len, const ta_finding *f)
{
    if (!f->has_computed_entry)
        snprintf(buf, len, "stated");
    else if (!f->entry.reached)
        snprintf(buf, len, "not reached");
    else
        snprintf(buf, len, "%.2f", f->worst_angle_deg);
    return buf;
}

const char *ta_ride_margin_text(char *buf, size_t len, const ta_finding *f)
{
    if (!f->has_computed_entry || !f->entry.reached || (f->flags & TA_FLAG_SQUARE_CORNER))
        snprintf(buf, len, "-");
    else if (f->has_critical)
        snprintf(buf, len, "%+.2f", f->critical_angle_deg - f->worst_angle_deg);
    else
        snprintf(buf, len, ">%.2f", f->critical_search_max_deg - f->worst_angle_deg);
    return buf;
}

/* ------------------------------------------------------------------ figures */

const char *ta_ride_report_caption(ta_track_fig_kind kind)
{
    switch (kind) {
    case TA_TRACK_FIG_PLAN:
        return "Plan view of the centreline and the nominal ride's line (the speed model's fastest end, from the "
               "start at lateral 0), each curve numbered beside its outer wall; every fillet location on its wall in "
               "its verdict's colour, a ring where it is judged (the worst contact of its envelope), and where a ride "
               "goes over a wall or leaves the ice. Offsets from the centreline are drawn 20 times larger than they "
               "are, so that they can be seen at the scale of the track.";
    case TA_TRACK_FIG_WALLS:
        return "Height the nominal ride reaches on each wall against station (above the floor line; 0 on the "
               "floor), with each wall's height: where the line touches its wall's top, the ride goes over.";
    case TA_TRACK_FIG_ENTRY:
        return "Each section's worst computed entry angle (the worst contact of its ride envelope) against its "
               "critical angle, at the sections' stations: a section is contained while its computed angle stays "
               "below its critical angle.";
    default:
        return ta_speed_report_caption(kind);
    }
}

/* Signed plan curvature at s: left positive (ta_centreline_curvature is 1/R). */
static double signed_curvature(const ta_centreline *c, double s)
{
    double k = ta_centreline_curvature(c, s);
    for (size_t i = 0; i < c->n_curves; i++) {
        const ta_curve *cv = &c->curves[i];
        if (s >= cv->start_m && s <= cv->start_m + cv->length_m)
            return cv->direction == TA_CURVE_RIGHT ? -k : k;
    }
    return k;
}

typedef struct {
    double s0, step;
    size_t n;
    double *x, *y, *psi; /* n points each, at s0 + i step */
} plan;

static int plan_build(const ta_centreline *c, plan *p)
{
    double s0 = c->grade[0].station_m, s1 = c->grade[c->n_grade - 1].station_m;
    p->s0 = s0;
    p->step = PLAN_STEP_M;
    p->n = (size_t)ceil((s1 - s0) / PLAN_STEP_M) + 1;
    p->x = malloc(3 * p->n * sizeof *p->x);
    if (!p->x)
        return -1;
    p->y = p->x + p->n;
    p->psi = p->y + p->n;
    p->x[0] = p->y[0] = p->psi[0] = 0.0;
    for (size_t i = 1; i < p->n; i++) {
        double a = s0 + (double)(i - 1) * PLAN_STEP_M, b = fmin(s0 + (double)i * PLAN_STEP_M, s1), h = b - a;
        double m = 0.5 * (a + b);
        double psi_m = p->psi[i - 1] + 0.5 * h * signed_curvature(c, a);
        double ct = cos(atan(ta_centreline_grade(c, m) / 100.0));
        p->x[i] = p->x[i - 1] + h * ct * cos(psi_m);
        p->y[i] = p->y[i - 1] + h * ct * sin(psi_m);
        p->psi[i] = p->psi[i - 1] + h * signed_curvature(c, m);
    }
    return 0;
}

/* Station s between the plan's points i and j = i + 1 (clamped to its ends),
 * at weight w of the way from i to j. */
static void plan_interval(const plan *p, double s, size_t *i, size_t *j, double *w)
{
    double f = (s - p->s0) / p->step;
    *i = f <= 0 ? 0 : (size_t)f;
    if (*i >= p->n - 1)
        *i = p->n > 1 ? p->n - 2 : 0;
    double t = p->n > 1 ? f - (double)*i : 0.0;
    *w = t < 0 ? 0 : t > 1 ? 1 : t;
    *j = p->n > 1 ? *i + 1 : *i;
}

/* The plan heading at station s (interpolated as plan_at's). */
static double plan_psi(const plan *p, double s)
{
    size_t i, j;
    double w;
    plan_interval(p, s, &i, &j, &w);
    return p->psi[i] + w * (p->psi[j] - p->psi[i]);
}

/* The plan position of station s, lateral q (left positive). */
static void plan_at(const plan *p, double s, double q, double *x, double *y)
{
    size_t i, j;
    double w;
    plan_interval(p, s, &i, &j, &w);
    double cx = p->x[i] + w * (p->x[j] - p->x[i]), cy = p->y[i] + w * (p->y[j] - p->y[i]);
    double psi = plan_psi(p, s);
    *x = cx - q * sin(psi);
    *y = cy + q * cos(psi);
}

/* The plan's lateral offset (x PLAN_LATERAL_SCALE) of a wall's face at station s:
 * the toe plus the corner's radius, on `side`. */
static double plan_wall_q(const ta_track *t, ta_side side, double s)
{
    ta_ride_wall w[2];
    ta_ride_surface_at(&t->surface, s, w);
    return (side == TA_SIDE_LEFT ? 1.0 : -1.0) * PLAN_LATERAL_SCALE *
           (0.5 * t->surface.floor_width_m + w[side].corner_radius_m);
}

#define PLAN_LABEL_LEN 24 /* a curve's number as text */

/* Whether the audit's nominal ride is the steered sled's (the rules' model,
 * as the audit chose it): only the sled has runners, so a heading. */
static bool ride_is_sled(const ta_track_audit *a, const ta_rules *rules)
{
    ta_ride_model_setup m;
    ta_audit_ride_model(a->track, rules, &m);
    return m.model == TA_RIDE_SLED;
}

/* The sled's heading ticks (PLAN_HEADING_*) into x, y: pairs of points, from
 * the ride's drawn line (rx, ry) at each chosen sample; their number of
 * points (twice the ticks). */
static size_t heading_ticks(const plan *p, const ta_ride_result *r, const double *rx, const double *ry, double *x,
                            double *y)
{
    size_t n = 0;
    double last = -INFINITY;
    for (size_t i = 0; i < r->n_samples; i++) {
        const ta_ride_sample *sm = &r->samples[i];
        if (sm->station_m < last + PLAN_HEADING_EVERY_M)
            continue;
        if (!(fabs(sm->heading_deg) > PLAN_HEADING_MIN_DEG))
            continue; /* NaN too */
        last = sm->station_m;
        double dir = plan_psi(p, sm->station_m) + atan(PLAN_LATERAL_SCALE * tan(sm->heading_deg * M_PI / 180.0));
        x[n] = rx[i];
        y[n++] = ry[i];
        x[n] = rx[i] + PLAN_HEADING_TICK_M * cos(dir);
        y[n++] = ry[i] + PLAN_HEADING_TICK_M * sin(dir);
    }
    return n;
}

static ta_status plan_svg(FILE *out, const ta_track_audit *a, const ta_rules *rules, svg_plot *pl)
{
    const ta_track *t = a->track;
    const ta_centreline *c = &t->centreline;
    const ta_ride_result *r = &a->ride;
    plan p;
    if (plan_build(c, &p) != 0)
        return TA_ERR_NOMEM;
    /* the centreline drawn every PLAN_DRAW_EVERY steps (2 m) and at its end;
     * the judged locations, a marker every PLAN_LOCATION_STEP_M; their worst
     * contacts; the rides' events; the curves' numbers */
    size_t nc = (p.n + PLAN_DRAW_EVERY - 1) / PLAN_DRAW_EVERY + 1, nr = r->n_samples, np = 0;
    for (size_t i = 0; i < a->n_findings; i++) {
        const ta_section *sec = a->findings[i].section;
        if (sec->has_side && sec->has_station && sec->station_to_m >= sec->station_from_m)
            np += (size_t)((sec->station_to_m - sec->station_from_m) / PLAN_LOCATION_STEP_M) + 2;
    }
    size_t nw = a->n_findings, ne = a->n_ride_events, nl = c->n_curves;
    const size_t nh = ride_is_sled(a, rules) ? 2 * nr : 0; /* at most a tick per sample */
    double *mem = malloc((2 * nc + 2 * nr + 2 * np + 2 * nw + 2 * ne + 2 * nh + 1) * sizeof *mem);
    svg_label *labels = malloc((nl + 1) * sizeof *labels);
    char *texts = malloc((nl + 1) * PLAN_LABEL_LEN);
    if (!mem || !labels || !texts) {
        free(texts);
        free(labels);
        free(mem);
        free(p.x);
        return TA_ERR_NOMEM;
    }
    double *cx = mem, *cy = cx + nc, *rx = cy + nc, *ry = rx + nr;
    double *fx = ry + nr, *fy = fx + np, *wx = fy + np, *wy = wx + nw, *ox = wy + nw, *oy = ox + ne;
    double *hx = oy + ne, *hy = hx + nh;
    size_t k = 0;
    for (size_t i = 0; i < p.n; i += PLAN_DRAW_EVERY, k++) {
        cx[k] = p.x[i];
        cy[k] = p.y[i];
    }
    if ((p.n - 1) % PLAN_DRAW_EVERY) {
        cx[k] = p.x[p.n - 1];
        cy[k++] = p.y[p.n - 1];
    }
    nc = k;
    for (size_t i = 0; i < nr; i++)
        plan_at(&p, r->samples[i].station_m, PLAN_LATERAL_SCALE * r->samples[i].lateral_m, &rx[i], &ry[i]);
    pl->title = "Plan view with the nominal ride and the fillet locations";
    pl->x_label = "east (m, from the start)";
    pl->y_label = "north (m)";
    pl->equal_aspect = true;
    pl->plot_height = 400;
    pl->series[pl->n_series++] = (svg_series){cx, cy, nc, "centreline", 5};
    pl->series[pl->n_series++] =
        (svg_series){rx, ry, nr, "nominal ride's line (its offset from the centreline x 20)", 0};
    size_t nht = nh ? heading_ticks(&p, r, rx, ry, hx, hy) : 0;
    if (nht) {
        pl->segments |= 1u << pl->n_series;
        pl->series[pl->n_series++] =
            (svg_series){hx, hy, nht,
                         "runners' heading > 1 deg off the track: a tick every 10 m (its tan x 20)", 3};
    }
    /* the judged locations on their walls (at the toe, the offset x 20 like the
     * ride's), in two series by verdict: the FAIL ones from the front of the
     * array, the PASS ones from its back */
    const double half_w = 0.5 * t->surface.floor_width_m;
    size_t nf = 0, npass = 0;
    for (size_t i = 0; i < a->n_findings; i++) {
        const ta_finding *f = &a->findings[i];
        const ta_section *sec = f->section;
        if (!(sec->has_side && sec->has_station && sec->station_to_m >= sec->station_from_m))
            continue;
        double from = sec->station_to_m > sec->station_from_m ? sec->station_from_m : sec->station_m;
        double to = sec->station_to_m > sec->station_from_m ? sec->station_to_m : sec->station_m;
        double q = (sec->side == TA_SIDE_LEFT ? 1.0 : -1.0) * PLAN_LATERAL_SCALE * half_w;
        for (double st = from;; st += PLAN_LOCATION_STEP_M) {
            double at = st < to ? st : to;
            size_t slot = f->pass ? np - 1 - npass++ : nf++;
            plan_at(&p, at, q, &fx[slot], &fy[slot]);
            if (!(st < to))
                break;
        }
    }
    if (nf) {
        pl->points |= 1u << pl->n_series;
        pl->series[pl->n_series++] = (svg_series){fx, fy, nf, "fillet locations that FAIL, on their wall", 1};
    }
    if (npass) {
        pl->points |= 1u << pl->n_series;
        pl->series[pl->n_series++] =
            (svg_series){fx + np - npass, fy + np - npass, npass, "fillet locations that PASS, on their wall", 2};
    }
    /* the contact each location is judged on (its envelope's worst), at the toe of its wall */
    size_t nwc = 0;
    for (size_t i = 0; i < a->n_findings; i++) {
        const ta_finding *f = &a->findings[i];
        if (!f->has_computed_entry || !f->entry.reached)
            continue;
        double q = (f->entry_side == TA_SIDE_LEFT ? 1.0 : -1.0) * PLAN_LATERAL_SCALE * half_w;
        plan_at(&p, f->entry.station_m, q, &wx[nwc], &wy[nwc]);
        nwc++;
    }
    if (nwc) {
        pl->points |= 1u << pl->n_series;
        pl->series[pl->n_series++] =
            (svg_series){wx, wy, nwc, "the contact each location is judged on (its envelope's worst)", 5};
    }
    /* where rides leave the track (the nominal ride's and the envelopes'):
     * over a wall at that wall's face, the BANK_OVERTOPPED ones from the front
     * of the array; off the ice, the AIRBORNE ones from its back: the nominal
     * ride where it is, an envelope's ride on the centreline (its station is
     * all the audit keeps) */
    size_t no = 0, nair = 0;
    for (size_t i = 0; i < ne; i++) {
        const ta_ride_event *e = &a->ride_events[i];
        if (e->kind == TA_RIDE_END_OVERTOPPED) {
            plan_at(&p, e->station_m, plan_wall_q(t, e->side, e->station_m), &ox[no], &oy[no]);
            no++;
        } else {
            size_t slot = ne - 1 - nair++;
            double q = e->section < 0 ? PLAN_LATERAL_SCALE * r->end_lateral_m : 0.0;
            plan_at(&p, e->station_m, q, &ox[slot], &oy[slot]);
        }
    }
    if (no) {
        pl->points |= 1u << pl->n_series;
        pl->series[pl->n_series++] = (svg_series){ox, oy, no, "a ride goes over the wall here (BANK_OVERTOPPED)", 3};
    }
    if (nair) {
        pl->points |= 1u << pl->n_series;
        pl->series[pl->n_series++] =
            (svg_series){ox + ne - nair, oy + ne - nair, nair,
                         "a ride leaves the ice here (AIRBORNE; an envelope's ride on the centreline)", 4};
    }
    /* each curve's number at its middle, outside its outer wall */
    for (size_t i = 0; i < nl; i++) {
        const ta_curve *cv = &c->curves[i];
        double mid = cv->start_m + 0.5 * cv->length_m, psi = plan_psi(&p, mid);
        ta_side outer = cv->direction == TA_CURVE_LEFT ? TA_SIDE_RIGHT : TA_SIDE_LEFT;
        double sg = outer == TA_SIDE_LEFT ? 1.0 : -1.0, x, y;
        plan_at(&p, mid, plan_wall_q(t, outer, mid), &x, &y);
        char *txt = texts + i * PLAN_LABEL_LEN;
        snprintf(txt, PLAN_LABEL_LEN, "%zu", i + 1);
        labels[i] = (svg_label){x, y, -sg * sin(psi), sg * cos(psi), txt};
    }
    pl->labels = labels;
    pl->n_labels = nl;
    pl->labels_legend = "curve numbers (the centreline's order, as in the curves table)";
    char notes[2][64], labels_end[2][160]; /* on the stack: figures may be drawn in several threads */
    double sx, sy, ex, ey;
    plan_at(&p, p.s0, 0.0, &sx, &sy);
    snprintf(notes[0], sizeof notes[0], "start");
    snprintf(labels_end[0], sizeof labels_end[0], "start, station %.0f m", p.s0);
    pl->marks[pl->n_marks++] = (svg_mark){sx, sy, notes[0], labels_end[0]};
    plan_at(&p, r->end_station_m, PLAN_LATERAL_SCALE * r->end_lateral_m, &ex, &ey);
    snprintf(notes[1], sizeof notes[1], "%s", ta_ride_end_name(r->end));
    snprintf(labels_end[1], sizeof labels_end[1], "the nominal ride ends (%s) at station %.1f m",
             ta_ride_end_name(r->end), r->end_station_m);
    pl->marks[pl->n_marks++] = (svg_mark){ex, ey, notes[1], labels_end[1]};
    ta_svg_plot_write(out, pl);
    free(texts);
    free(labels);
    free(mem);
    free(p.x);
    return TA_OK;
}

static ta_status walls_svg(FILE *out, const ta_track_audit *a, svg_plot *pl)
{
    const ta_track *t = a->track;
    const ta_ride_result *r = &a->ride;
    size_t n = r->n_samples;
    double *mem = malloc((6 * n + 1) * sizeof *mem);
    if (!mem)
        return TA_ERR_NOMEM;
    double *x = mem, *hl = x + n, *hr = hl + n, *wl = hr + n, *wr = wl + n, *hq = wr + n;
    for (size_t i = 0; i < n; i++) {
        const ta_ride_sample *s = &r->samples[i];
        ta_ride_wall w[2];
        ta_ride_surface_at(&t->surface, s->station_m, w);
        x[i] = s->station_m;
        hl[i] = s->lateral_m > 0.0 ? s->height_m : 0.0;
        hr[i] = s->lateral_m < 0.0 ? s->height_m : 0.0;
        wl[i] = w[TA_SIDE_LEFT].height_m;
        wr[i] = w[TA_SIDE_RIGHT].height_m;
        hq[i] = s->line_ref_height_m;
    }
    pl->title = "Height on each wall along the nominal ride";
    pl->x_label = "station along the centreline (m)";
    pl->y_label = "height above the floor (m)";
    pl->x_zero = pl->y_zero = true;
    pl->series[pl->n_series++] = (svg_series){x, hl, n, "height reached on the left wall", 0};
    pl->series[pl->n_series++] = (svg_series){x, hr, n, "height reached on the right wall", 1};
    pl->series[pl->n_series++] = (svg_series){x, wl, n, "left wall's height", 2};
    pl->series[pl->n_series++] = (svg_series){x, wr, n, "right wall's height", 3};
    /* for the point mass too: on a bank's arc above phi_0 the line is its equilibrium, what it swings about */
    pl->series[pl->n_series++] =
        (svg_series){x, hq, n, "quasi-static line at the ride's speed, on the curve's outer wall (physics.md 11)", 4};
    char notes[4][64], labels[4][160]; /* on the stack: figures may be drawn in several threads */
    for (size_t i = 0; i < a->n_ride_events && pl->n_marks < SVG_MAX_MARKS; i++) {
        const ta_ride_event *e = &a->ride_events[i];
        if (e->section >= 0 || e->kind != TA_RIDE_END_OVERTOPPED)
            continue; /* the nominal ride's only: the envelopes' rides are not drawn */
        ta_ride_wall w[2];
        ta_ride_surface_at(&t->surface, e->station_m, w);
        size_t m = pl->n_marks;
        snprintf(notes[m], sizeof notes[m], "over the wall");
        snprintf(labels[m], sizeof labels[m], "over the %s wall at station %.1f m, rising %.3f m above its top",
                 ta_side_name(e->side), e->station_m, e->by_m);
        pl->marks[pl->n_marks++] = (svg_mark){e->station_m, w[e->side].height_m, notes[m], labels[m]};
    }
    ta_svg_plot_write(out, pl);
    free(mem);
    return TA_OK;
}

static ta_status entry_svg(FILE *out, const ta_track_audit *a, svg_plot *pl)
{
    const ta_track *t = a->track;
    size_t n = a->n_findings;
    double *mem = malloc((7 * n + 1) * sizeof *mem);
    if (!mem)
        return TA_ERR_NOMEM;
    double *xw = mem, *yw = xw + n, *xc = yw + n, *yc = xc + n, *ticks = yc + n, *xn = ticks + n, *yn = xn + n;
    size_t nw = 0, ncr = 0, nt = 0, nn = 0;
    for (size_t i = 0; i < t->n_sections; i++)
        if (t->sections[i].has_station)
            ticks[nt++] = t->sections[i].station_m;
    for (size_t i = 0; i < n; i++) {
        const ta_finding *f = &a->findings[i];
        if (!f->has_computed_entry)
            continue;
        double st = f->section->station_m;
        if (f->entry.reached) {
            xw[nw] = st;
            yw[nw++] = f->worst_angle_deg;
        } else {
            xn[nn] = st;
            yn[nn++] = 0.0;
        }
        if (f->has_critical && !(f->flags & TA_FLAG_SQUARE_CORNER)) {
            xc[ncr] = st;
            yc[ncr++] = f->critical_angle_deg;
        }
    }
    pl->title = "Worst computed entry angle and critical angle";
    pl->x_label = "station along the centreline (m)";
    pl->y_label = "angle (deg)";
    pl->x_zero = pl->y_zero = true;
    pl->tick_x = ticks;
    pl->n_ticks = nt;
    pl->ticks_label = "sections at their stations (numbered in file order)";
    pl->points = 3u; /* values per section, not curves */
    pl->series[pl->n_series++] = (svg_series){xw, yw, nw, "worst computed entry angle (the ride envelope)", 0};
    pl->series[pl->n_series++] = (svg_series){xc, yc, ncr, "critical angle (the flight reaches the exit wall)", 1};
    if (nn) {
        pl->points |= 4u;
        pl->series[pl->n_series++] = (svg_series){xn, yn, nn, "not reached: no ride meets the wall (drawn at 0)", 2};
    }
    ta_svg_plot_write(out, pl);
    free(mem);
    return TA_OK;
}

ta_status ta_track_figure_svg(FILE *out, const ta_track_audit *a, const ta_rules *r, ta_track_fig_kind kind,
                           const char *id, int standalone)
{
    if (kind == TA_TRACK_FIG_SPEED || kind == TA_TRACK_FIG_LOAD)
        return ta_speed_report_svg(out, a, r, kind, id, standalone);
    if (!a->has_ride)
        return TA_OK;
    svg_plot pl;
    memset(&pl, 0, sizeof pl);
    pl.id = id;
    pl.standalone = standalone != 0;
    if (kind == TA_TRACK_FIG_PLAN)
        return plan_svg(out, a, r, &pl);
    if (kind == TA_TRACK_FIG_WALLS)
        return walls_svg(out, a, &pl);
    if (kind == TA_TRACK_FIG_ENTRY)
        return entry_svg(out, a, &pl);
    return TA_OK;
}
