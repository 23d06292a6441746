/*
 * surface.c - the track surface of doc/physics.md section 10: cross-sections
 * blended between stations, per side a corner arc and a wall, and the surface
 * X(s, q) with its first and second derivatives (formulas in ride_surface.h).
 *
 * One side's cross-section, in Q = |q| (arc length from the centreline), with
 * half floor width b and corner radius r:
 *
 *     floor  Q <= b:               Y = Q,                Z = 0
 *     arc    b <= Q <= b + pi r/2: Y = b + r sin(phi),   Z = r (1 - cos phi),  phi = (Q - b) / r
 *     wall   Q >= b + pi r/2:      Y = b + r,            Z = r + Q - b - pi r / 2
 *
 * (y, z) = (Y, Z) on the left, (-Y, Z) of Q = -q on the right.  The radius is
 * a function of the station, so y and z have s-derivatives through r(s):
 * on the arc, with dphi/dr = -phi / r,
 *
 *     Y_r = sin phi - phi cos phi            Z_r = 1 - cos phi - phi sin phi
 *     Y_rr = -phi^2 sin(phi) / r             Z_rr = phi^2 cos(phi) / r
 *     Y_rQ = phi sin(phi) / r                Z_rQ = -phi cos(phi) / r
 *
 * and on the wall Y_r = 1, Z_r = 1 - pi/2 (the same values at phi = pi/2, so
 * X is C1 across the arc's top; its curvature jumps there and at the toe).
 * tests/test_ride.c checks every derivative against finite differences.
 */
#include <math.h>
#include <stdbool.h>

#include "ride_surface.h"

const char *ta_side_name(ta_side s) { return s == TA_SIDE_RIGHT ? "right" : "left"; }

double ta_rs_smootherstep(double f, double *d1, double *d2)
{
    if (f <= 0.0 || f >= 1.0) {
        *d1 = *d2 = 0.0;
        return f <= 0.0 ? 0.0 : 1.0;
    }
    *d1 = 30.0 * f * f * (f - 1.0) * (f - 1.0);
    *d2 = 60.0 * f * (f - 1.0) * (2.0 * f - 1.0);
    return f * f * f * (f * (6.0 * f - 15.0) + 10.0);
}

/* index i with st[i] <= s < st[i+1]; n-1 past the last; (size_t)-1 before the first */
static size_t find_station(const ta_ride_surface *surf, double s)
{
    const ta_ride_cross_section *x = surf->sections;
    size_t n = surf->n_sections;
    if (s < x[0].station_m)
        return (size_t)-1;
    if (s >= x[n - 1].station_m)
        return n - 1;
    size_t lo = 0, hi = n - 1;
    while (hi - lo > 1) {
        size_t mid = lo + (hi - lo) / 2;
        if (x[mid].station_m <= s)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

void ta_ride_surface_at(const ta_ride_surface *surf, double station_m, ta_ride_wall out[2])
{
    rs_section x;
    ta_rs_section_at(surf, station_m, &x);
    for (int k = 0; k < 2; k++) {
        out[k].corner_radius_m = x.r_raw[k];
        out[k].height_m = x.height[k];
    }
}

/* find_station, trying *hint and the interval after it first: a ride asks for
 * stations close to the last one (its right-hand side, 3-4 times a step), and
 * the binary search was 6% of a ride's time. */
static size_t find_station_near(const ta_ride_surface *surf, double s, size_t *hint)
{
    const ta_ride_cross_section *x = surf->sections;
    const size_t n = surf->n_sections, h = *hint;
    for (size_t i = h; i < n - 1 && i <= h + 1; i++)
        if (x[i].station_m <= s && s < x[i + 1].station_m)
            return *hint = i;
    return *hint = find_station(surf, s);
}

static void section_of(const ta_ride_surface *surf, size_t i, double s, rs_section *out);

void ta_rs_section_at(const ta_ride_surface *surf, double s, rs_section *out)
{
    section_of(surf, find_station(surf, s), s, out);
}

void ta_rs_section_near(const ta_ride_surface *surf, double s, size_t *hint, rs_section *out)
{
    section_of(surf, find_station_near(surf, s, hint), s, out);
}

/* The blended section at s, which lies in interval i (find_station). */
static void section_of(const ta_ride_surface *surf, size_t i, double s, rs_section *out)
{
    const ta_ride_cross_section *xs = surf->sections;
    size_t n = surf->n_sections;
    out->half_w = 0.5 * surf->floor_width_m;
    const bool outside = i == (size_t)-1 || i == n - 1;
    /* the blend, the same for both sides (the sled's driver looks up ~10 sections per right-hand side) */
    double L = 0.0, d1 = 0.0, d2 = 0.0, F = 0.0;
    if (!outside) {
        L = xs[i + 1].station_m - xs[i].station_m;
        F = ta_rs_smootherstep((s - xs[i].station_m) / L, &d1, &d2);
    }
    for (int k = 0; k < 2; k++) {
        double r, dr = 0.0, ddr = 0.0, h;
        if (outside) {
            const ta_ride_cross_section *e = i == (size_t)-1 ? &xs[0] : &xs[n - 1];
            r = e->side[k].corner_radius_m;
            h = e->side[k].height_m;
        } else {
            const ta_ride_cross_section *a = &xs[i], *b = &xs[i + 1];
            double dR = b->side[k].corner_radius_m - a->side[k].corner_radius_m;
            r = a->side[k].corner_radius_m + dR * F;
            dr = dR * d1 / L;
            ddr = dR * d2 / (L * L);
            h = a->side[k].height_m + (b->side[k].height_m - a->side[k].height_m) * F;
        }
        out->r_raw[k] = r;
        if (r < TA_RIDE_MIN_CORNER_RADIUS_M) {
            r = TA_RIDE_MIN_CORNER_RADIUS_M;
            dr = ddr = 0.0;
        }
        out->r[k] = r;
        out->dr[k] = dr;
        out->ddr[k] = ddr;
        out->height[k] = h;
    }
}

double ta_rs_toe_q(const rs_section *x, ta_side side) { return side == TA_SIDE_LEFT ? x->half_w : -x->half_w; }

double ta_rs_top_q(const rs_section *x, ta_side side)
{
    double Q = x->half_w + 0.5 * M_PI * x->r[side];
    return side == TA_SIDE_LEFT ? Q : -Q;
}

rs_region ta_rs_region_of(const rs_section *x, double q, double dir)
{
    return ta_rs_region_moving(x, q, dir, 0.0);
}

rs_region ta_rs_region_moving(const rs_section *x, double q, double dir, double s_rate)
{
    rs_region r = { RS_FLOOR, q >= 0.0 ? TA_SIDE_LEFT : TA_SIDE_RIGHT };
    double Q = fabs(q);
    /* moving outwards (dQ > 0) a boundary belongs to the outer part */
    double dQ = q >= 0.0 ? dir : -dir;
    if (q == 0.0)
        return r;
    double b = x->half_w, top = b + 0.5 * M_PI * x->r[r.side];
    if (Q > top || (Q == top && dQ - 0.5 * M_PI * x->dr[r.side] * s_rate > 0.0))
        r.part = RS_WALL;
    else if (Q > b || (Q == b && dQ > 0.0))
        r.part = RS_ARC;
    return r;
}

void ta_rs_line_make(double G, double dG, double k, double dk, rs_line *out)
{
    double q = 1.0 + G * G;
    out->cos_t = 1.0 / sqrt(q);
    out->sin_t = G * out->cos_t;
    out->dtheta = dG / q;
    out->k = k;
    out->dk = dk;
}

/* One side's profile in Q with the radius' partials (see the head comment). */
typedef struct {
    double Y, Z, Y_Q, Z_Q, Y_QQ, Z_QQ;
    double Y_r, Z_r, Y_rr, Z_rr, Y_rQ, Z_rQ;
} side_profile;

static void profile(double b, double r, double Q, rs_part part, side_profile *p)
{
    *p = (side_profile){ 0 };
    switch (part) {
    case RS_FLOOR:
        p->Y = Q;
        p->Y_Q = 1.0;
        break;
    case RS_ARC: {
        double phi = (Q - b) / r, c = cos(phi), s = sin(phi);
        p->Y = b + r * s;
        p->Z = r * (1.0 - c);
        p->Y_Q = c;
        p->Z_Q = s;
        p->Y_QQ = -s / r;
        p->Z_QQ = c / r;
        p->Y_r = s - phi * c;
        p->Z_r = 1.0 - c - phi * s;
        p->Y_rr = -phi * phi * s / r;
        p->Z_rr = phi * phi * c / r;
        p->Y_rQ = phi * s / r;
        p->Z_rQ = -phi * c / r;
        break;
    }
    case RS_WALL:
        p->Y = b + r;
        p->Z = r + Q - b - 0.5 * M_PI * r;
        p->Z_Q = 1.0;
        p->Y_r = 1.0;
        p->Z_r = 1.0 - 0.5 * M_PI;
        break;
    }
}

void ta_rs_eval(const rs_line *L, const rs_section *x, double q, rs_region reg, rs_geom *g)
{
    /* y, z and their partials in (s, q) */
    double y, z, y_q, z_q, y_qq, z_qq, y_s = 0.0, z_s = 0.0, y_ss = 0.0, z_ss = 0.0, y_sq = 0.0, z_sq = 0.0;
    if (reg.part == RS_FLOOR) {
        y = q;
        z = 0.0;
        y_q = 1.0;
        z_q = y_qq = z_qq = 0.0;
    } else {
        int k = reg.side;
        double sg = k == TA_SIDE_LEFT ? 1.0 : -1.0; /* y = sg Y(Q), Q = sg q */
        side_profile p;
        profile(x->half_w, x->r[k], sg * q, reg.part, &p);
        double dr = x->dr[k], ddr = x->ddr[k];
        y = sg * p.Y;
        z = p.Z;
        y_q = p.Y_Q;                     /* sg * Y_Q * dQ/dq = sg^2 Y_Q */
        z_q = sg * p.Z_Q;
        y_qq = sg * p.Y_QQ;
        z_qq = p.Z_QQ;
        y_s = sg * p.Y_r * dr;
        z_s = p.Z_r * dr;
        y_ss = sg * (p.Y_rr * dr * dr + p.Y_r * ddr);
        z_ss = p.Z_rr * dr * dr + p.Z_r * ddr;
        y_sq = p.Y_rQ * dr;
        z_sq = sg * p.Z_rQ * dr;
    }
    double k = L->k, a = L->cos_t - k * y;
    g->y = y;
    g->z = z;
    g->z_s = z_s;
    g->z_q = z_q;
    g->Xs[0] = a;
    g->Xs[1] = y_s;
    g->Xs[2] = z_s - L->sin_t;
    g->Xq[0] = 0.0;
    g->Xq[1] = y_q;
    g->Xq[2] = z_q;
    g->Xss[0] = -L->sin_t * L->dtheta - 2.0 * k * y_s - L->dk * y;
    g->Xss[1] = y_ss + k * a;
    g->Xss[2] = z_ss - L->cos_t * L->dtheta;
    g->Xsq[0] = -k * y_q;
    g->Xsq[1] = y_sq;
    g->Xsq[2] = z_sq;
    g->Xqq[0] = 0.0;
    g->Xqq[1] = y_qq;
    g->Xqq[2] = z_qq;
    /* n = X_s x X_q / |.|: H x N = Z, so on the floor it is +Z, into the track */
    double c0 = g->Xs[1] * g->Xq[2] - g->Xs[2] * g->Xq[1];
    double c1 = g->Xs[2] * g->Xq[0] - g->Xs[0] * g->Xq[2];
    double c2 = g->Xs[0] * g->Xq[1] - g->Xs[1] * g->Xq[0];
    double m = sqrt(c0 * c0 + c1 * c1 + c2 * c2);
    g->n[0] = c0 / m;
    g->n[1] = c1 / m;
    g->n[2] = c2 / m;
}

/* One curve's signed curvature at s, or 0 outside it (*inside says which). */
static double curve_curvature(const ta_curve *cv, double s, bool *inside)
{
    double u = s - cv->start_m, L = cv->length_m, T = cv->transition_m;
    *inside = !(u < 0.0 || u > L);
    if (!*inside)
        return 0.0;
    double k = 1.0 / cv->radius_m;
    if (T > 0.0 && u < T)
        k *= u / T;
    else if (T > 0.0 && u > L - T)
        k *= (L - u) / T;
    return cv->direction == TA_CURVE_LEFT ? k : -k;
}

/* The curves are ordered by start and do not overlap (ta_centreline.h), so a
 * binary search finds the last one starting at or before s; where one curve
 * ends exactly where the next begins both hold s, and the earlier one counts
 * (as a scan from the first would find).  A scan costs O(curves) per call, and
 * a track of 100,000 curves makes ~10^6 calls building its pieces. */
double ta_rs_curvature_signed(const ta_centreline *c, double s)
{
    const ta_curve *cv = c->curves;
    size_t n = c->n_curves;
    if (n == 0 || s < cv[0].start_m)
        return 0.0;
    size_t lo = 0, hi = n;   /* cv[lo].start_m <= s < cv[hi].start_m */
    while (hi - lo > 1) {
        size_t mid = lo + (hi - lo) / 2;
        if (cv[mid].start_m <= s)
            lo = mid;
        else
            hi = mid;
    }
    bool inside;
    if (lo > 0) {
        double k = curve_curvature(&cv[lo - 1], s, &inside);
        if (inside)
            return k;
    }
    return curve_curvature(&cv[lo], s, &inside);
}

/* ------------------------------------------------------------------ the surface must not fold */

/* Inside a curve the surface's length along the track at offset y is
 * (cos theta - k y) per metre of station (X_s's along-track component,
 * ta_rs_eval): it falls to 0, and the surface folds over itself, where the
 * inside wall stands R cos(theta) from the centreline.  The wall's face is
 * at |y| = b + r, at every height.  Over a curve the blended radius is
 * monotone between given stations and constant outside them, and the grade
 * linear between grade points, so the largest b + r and the steepest grade
 * are at the curve's ends or at a station inside it: the check is exact for
 * the full curvature 1/R and conservative in the transitions. */
bool ta_ride_surface_folds(const ta_centreline *c, const ta_ride_surface *surf, ta_ride_fold *out)
{
    const double b = 0.5 * surf->floor_width_m;
    for (size_t i = 0; i < c->n_curves; i++) {
        const ta_curve *cv = &c->curves[i];
        const double a = cv->start_m, e = cv->start_m + cv->length_m;
        const int in = cv->direction == TA_CURVE_LEFT ? TA_SIDE_LEFT : TA_SIDE_RIGHT;
        ta_ride_wall w[2];
        ta_ride_surface_at(surf, a, w);
        double r = w[in].corner_radius_m;
        ta_ride_surface_at(surf, e, w);
        r = fmax(r, w[in].corner_radius_m);
        /* the stations inside the curve: from the first after a (curves do
         * not overlap, so this walks each station about once) */
        size_t k0 = find_station(surf, a);
        for (size_t k = k0 == (size_t)-1 ? 0 : k0 + 1; k < surf->n_sections && surf->sections[k].station_m < e; k++)
            r = fmax(r, surf->sections[k].side[in].corner_radius_m);
        double G = fmax(fabs(ta_centreline_grade(c, a)), fabs(ta_centreline_grade(c, e)));
        size_t lo = 0, hi = c->n_grade;   /* the first grade point after a */
        while (lo < hi) {
            size_t mid = lo + (hi - lo) / 2;
            if (c->grade[mid].station_m <= a)
                lo = mid + 1;
            else
                hi = mid;
        }
        for (size_t k = lo; k < c->n_grade && c->grade[k].station_m < e; k++)
            G = fmax(G, fabs(c->grade[k].grade_pct));
        const double reach = b + fmax(r, TA_RIDE_MIN_CORNER_RADIUS_M);
        const double limit = cv->radius_m / sqrt(1.0 + G * G / 1e4);
        if (!(reach < limit)) {
            *out = (ta_ride_fold){ .curve = i, .reach_m = reach, .limit_m = limit, .side = (ta_side)in };
            return true;
        }
    }
    return false;
}
