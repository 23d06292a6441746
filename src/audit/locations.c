/*
 * locations.c - the fillet locations of a track surface (issue 24): what the
 * audit judges when a track has centreline.cross_sections.
 *
 * The surface (ta_ride_surface) gives each wall's corner radius r(s) along
 * the centreline: constant before the first and after the last cross-section,
 * the smootherstep blend between two, so monotone between two given
 * stations.  Each wall's stations fall into stretches of one kind:
 *
 *     square   r <= the rules' square_corner_radius (no launch)
 *     fillet   square_corner_radius < r < TA_RIDE_BANK_MIN_RADIUS_M
 *     bank     r >= TA_RIDE_BANK_MIN_RADIUS_M
 *
 * and every maximal fillet stretch of a wall is one location.  Between two
 * given stations r is monotone, so a kind changes there at most twice, at
 * the stations where r crosses a threshold (found by bisection to 1e-9 m).
 *
 * At a station s of a wall, the geometry the fillet check takes is the
 * surface's (ta_location_geometry_at): the fillet radius r(s), the exit wall
 * (the opposite wall, the one a launched slider must clear: its height at s),
 * the floor slope atan(grade(s)), and, on the inside wall of a curve (the
 * curve turns towards that wall), the plan radius at the toe 1/k(s) - w/2; on
 * an outside wall or in a straight the fillet is taken as in a straight
 * (TA_TURN_RADIUS_MAX_M: the particle model has no outside-wall torus; the
 * ride's entry angle is already measured against the wall).
 *
 * A declared section (a `sections` entry with a station) names the location
 * its station lies in, and may attach a survey and tolerances; what it
 * declares of the geometry must agree with the surface there
 * (ta_locations_check).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ta_audit.h"

#define BISECT_M 1e-9
#define SLIVER_M 1e-3               /* a stretch shorter than this is rounding, not ice (the blend is flat
                                       to within rounding over ~30 um at its ends) */
#define SLOPE_TOL_MIN_RAD 0.01      /* a declared slope within 0.01 rad of the grade's agrees */
#define FILLET_TOL_MIN_M 0.005      /* a declared fillet radius within 5 mm of the surface's agrees */
#define WALL_TOL_MIN_M 0.05         /* a declared wall height within 5 cm of the surface's agrees */
#define TURN_TOL_MIN_REL 0.10       /* a declared turn radius within 10% of the toe's plan radius agrees */

static ta_corner_kind kind_of(double r, const ta_rules *rules)
{
    if (r <= rules->square_corner_radius_m)
        return TA_CORNER_SQUARE;
    return r < TA_RIDE_BANK_MIN_RADIUS_M ? TA_CORNER_FILLET : TA_CORNER_BANK;
}

const char *ta_corner_kind_name(ta_corner_kind k)
{
    static const char *const names[] = { "square corner", "fillet", "bank" };
    return names[k];
}

static double radius_at(const ta_ride_surface *surf, ta_side side, double s)
{
    ta_ride_wall w[2];
    ta_ride_surface_at(surf, s, w);
    return w[side].corner_radius_m;
}

/* The station in [a, b] where the kind changes from kind_of(a) (one change). */
static double kind_change(const ta_ride_surface *surf, ta_side side, const ta_rules *rules, double a, double b)
{
    ta_corner_kind ka = kind_of(radius_at(surf, side, a), rules);
    while (b - a > BISECT_M) {
        double m = 0.5 * (a + b);
        if (kind_of(radius_at(surf, side, m), rules) == ka)
            a = m;
        else
            b = m;
    }
    return b;
}

/* The stretches of one wall, in station order, adjacent ones of different
 * kinds, covering the centreline.  *n_out 0 when out of memory. */
static ta_corner_stretch *wall_stretches(const ta_track *t, const ta_rules *rules, ta_side side, size_t *n_out)
{
    const ta_ride_surface *surf = &t->surface;
    const double first = t->centreline.grade[0].station_m;
    const double last = t->centreline.grade[t->centreline.n_grade - 1].station_m;
    size_t cap = 3 * surf->n_sections + 2, n = 0;
    ta_corner_stretch *out = malloc(cap * sizeof *out);
    *n_out = 0;
    if (!out)
        return NULL;
    /* the pieces of constant kind: between two neighbouring breakpoints
     * (the centreline's ends and the given stations between them) r is
     * constant or one smootherstep, so monotone, and crosses a threshold at
     * most twice */
    double a = first;
    for (size_t i = 0; i <= surf->n_sections && a < last; i++) {
        double b = i < surf->n_sections ? surf->sections[i].station_m : last;
        if (!(b > a))
            continue;
        b = fmin(b, last);
        double cuts[4];
        int nc = 0;
        cuts[nc++] = a;
        double c1 = kind_change(surf, side, rules, a, b);
        if (c1 < b) {
            cuts[nc++] = c1;
            double c2 = kind_change(surf, side, rules, c1, b);
            if (c2 < b)
                cuts[nc++] = c2;
        }
        cuts[nc++] = b;
        for (int k = 0; k + 1 < nc; k++)
            out[n++] = (ta_corner_stretch){ kind_of(radius_at(surf, side, 0.5 * (cuts[k] + cuts[k + 1])), rules),
                                            side, cuts[k], cuts[k + 1] };
        a = b;
    }
    if (n == 0)
        out[n++] = (ta_corner_stretch){ kind_of(radius_at(surf, side, first), rules), side, first, last };
    /* merge neighbours of one kind, and slivers (a threshold met exactly at
     * a given station leaves a piece of rounding width) into the one before */
    size_t m = 0;
    for (size_t k = 0; k < n; k++) {
        if (m > 0 && (out[m - 1].kind == out[k].kind || out[k].to_m - out[k].from_m < SLIVER_M))
            out[m - 1].to_m = out[k].to_m;
        else if (m == 1 && out[0].to_m - out[0].from_m < SLIVER_M) {
            out[0].kind = out[k].kind;
            out[0].to_m = out[k].to_m;
        } else
            out[m++] = out[k];
    }
    *n_out = m;
    return out;
}

/* The stretch of one kind of `side` that contains station s. */
void ta_corner_stretch_at(const ta_track *t, const ta_rules *rules, ta_side side, double s, ta_corner_stretch *out)
{
    size_t n;
    ta_corner_stretch *w = wall_stretches(t, rules, side, &n);
    const double first = t->centreline.grade[0].station_m;
    const double last = t->centreline.grade[t->centreline.n_grade - 1].station_m;
    *out = (ta_corner_stretch){ kind_of(radius_at(&t->surface, side, s), rules), side, first, last };
    for (size_t k = 0; k < n; k++)
        if (s >= w[k].from_m && s <= w[k].to_m && w[k].kind == out->kind) {
            *out = w[k];
            break;
        }
    free(w);
}

/* The fillet stretches of both walls, in station order per wall (left first). */
static ta_status fillet_stretches(const ta_track *t, const ta_rules *rules, ta_corner_stretch **out, size_t *n_out)
{
    *out = NULL;
    *n_out = 0;
    ta_corner_stretch *all = NULL;
    size_t n_all = 0;
    for (int side = 0; side < 2; side++) {
        size_t n;
        ta_corner_stretch *w = wall_stretches(t, rules, (ta_side)side, &n);
        if (!w) {
            free(all);
            return TA_ERR_NOMEM;
        }
        ta_corner_stretch *p = realloc(all, (n_all + n + 1) * sizeof *p);
        if (!p) {
            free(w);
            free(all);
            return TA_ERR_NOMEM;
        }
        all = p;
        for (size_t k = 0; k < n; k++)
            if (w[k].kind == TA_CORNER_FILLET && w[k].to_m > w[k].from_m)
                all[n_all++] = w[k];
        free(w);
    }
    *out = all;
    *n_out = n_all;
    return TA_OK;
}

/* The curve (1-based, centreline order) that overlaps [a, b] most; 0: none. */
int ta_track_curve_of(const ta_track *t, double a, double b)
{
    int best = 0;
    double best_overlap = -1.0;
    for (size_t i = 0; i < t->centreline.n_curves; i++) {
        const ta_curve *c = &t->centreline.curves[i];
        double lo = fmax(a, c->start_m), hi = fmin(b, c->start_m + c->length_m);
        if (hi < lo || (hi == lo && !(a == b)))
            continue;
        if (hi - lo > best_overlap) {
            best_overlap = hi - lo;
            best = (int)i + 1;
        }
    }
    return best;
}

void ta_location_geometry_at(const ta_track *t, ta_side side, double s, ta_section *out)
{
    ta_ride_wall w[2];
    ta_ride_surface_at(&t->surface, s, w);
    out->station_m = s;
    out->has_station = true;
    out->has_side = true;
    out->side = side;
    out->fillet_radius_m = w[side].corner_radius_m > 0.0 ? w[side].corner_radius_m : 0.0;
    out->exit_wall_height_m = w[1 - side].height_m;
    out->slope_rad = atan(ta_centreline_grade(&t->centreline, s) / 100.0);
    /* inside wall of a curve: the curve that contains s turns towards side */
    out->in_bend = false;
    out->turn_radius_m = TA_TURN_RADIUS_MAX_M;
    double k = ta_centreline_curvature(&t->centreline, s);
    int curve = ta_track_curve_of(t, s, s);
    if (k > 0.0 && curve > 0) {
        ta_curve_direction d = t->centreline.curves[curve - 1].direction;
        bool inside = (d == TA_CURVE_LEFT) == (side == TA_SIDE_LEFT);
        if (inside) {
            double r = 1.0 / k - 0.5 * t->surface.floor_width_m;
            out->in_bend = true;
            out->turn_radius_m = fmin(TA_TURN_RADIUS_MAX_M, fmax(r, TA_TURN_RADIUS_MIN_M));
        }
    }
    /* the particle model needs a fillet inside its turn */
    if (out->turn_radius_m <= 2.0 * out->fillet_radius_m)
        out->turn_radius_m = 2.0 * out->fillet_radius_m + TA_TURN_RADIUS_MIN_M;
}

/* ------------------------------------------------------ the judged items */

static char *dup_printf(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
#include <stdarg.h>
static char *dup_printf(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    if (n < 0)
        return NULL;
    char *p = malloc((size_t)n + 1);
    if (!p)
        return NULL;
    va_start(ap, fmt);
    vsnprintf(p, (size_t)n + 1, fmt, ap);
    va_end(ap);
    return p;
}

/* A declared section against the surface at its station: a located error
 * for each value that disagrees beyond its tolerance. */
static ta_status check_declared(const ta_track *t, const ta_rules *rules, const ta_section *s,
                                const ta_corner_stretch *st, ta_diag_list *diags)
{
    ta_section g;
    memset(&g, 0, sizeof g);
    ta_location_geometry_at(t, s->side, s->station_m, &g);
    ta_status bad = TA_OK;
    const char *side = ta_side_name(s->side);
    if (st->kind == TA_CORNER_BANK) {
        ta_diag_add(diags, t->file, s->line, s->col, "",
                    "section '%s': the surface has a bank on the %s wall at station %g m (corner radius %g m >= %g m, "
                    "cross-sections %g-%g m), not a fillet: a section names a fillet or a square corner; move it or "
                    "give its side", s->id, side, s->station_m, g.fillet_radius_m, TA_RIDE_BANK_MIN_RADIUS_M,
                    st->from_m, st->to_m);
        return TA_ERR_INPUT;
    }
    if (!s->profile) {
        double tol = fmax(s->tol.fillet_radius_m, FILLET_TOL_MIN_M);
        bool declared_square = s->fillet_radius_m <= rules->square_corner_radius_m;   /* as the audit's test */
        if ((declared_square != (st->kind == TA_CORNER_SQUARE)) || fabs(s->fillet_radius_m - g.fillet_radius_m) > tol) {
            ta_diag_add(diags, t->file, s->line, s->col, "",
                        "section '%s': fillet_radius %g m, but the surface's %s wall at station %g m has a corner "
                        "radius of %g m (%s; tolerance %g m): the cross-sections are the track, fix one of them",
                        s->id, s->fillet_radius_m, side, s->station_m, g.fillet_radius_m, ta_corner_kind_name(st->kind),
                        tol);
            bad = TA_ERR_INPUT;
        }
    }
    double wtol = fmax(s->tol.exit_wall_height_m, WALL_TOL_MIN_M);
    if (fabs(s->exit_wall_height_m - g.exit_wall_height_m) > wtol) {
        ta_diag_add(diags, t->file, s->line, s->col, "",
                    "section '%s': exit_wall_height %g m, but the surface's %s wall (opposite the %s fillet) at station "
                    "%g m is %g m high (tolerance %g m)", s->id, s->exit_wall_height_m, ta_side_name(1 - s->side), side,
                    s->station_m, g.exit_wall_height_m, wtol);
        bad = TA_ERR_INPUT;
    }
    double btol = fmax(s->tol.slope_rad, SLOPE_TOL_MIN_RAD);
    if (fabs(s->slope_rad - g.slope_rad) > btol) {
        ta_diag_add(diags, t->file, s->line, s->col, "",
                    "section '%s': slope %g rad, but the centreline's grade at station %g m gives %.4g rad (tolerance "
                    "%g rad)", s->id, s->slope_rad, s->station_m, g.slope_rad, btol);
        bad = TA_ERR_INPUT;
    }
    if (s->in_bend != g.in_bend) {
        ta_diag_add(diags, t->file, s->line, s->col, "",
                    "section '%s': in_bend: %s, but at station %g m the %s wall is %s", s->id,
                    s->in_bend ? "true" : "false", s->station_m, side,
                    g.in_bend ? "the inside wall of a curve" : "not the inside wall of a curve (a straight, or the "
                                                               "outside of a curve)");
        bad = TA_ERR_INPUT;
    } else if (g.in_bend) {
        double ttol = fmax(s->tol.turn_radius_m, TURN_TOL_MIN_REL * g.turn_radius_m);
        if (fabs(s->turn_radius_m - g.turn_radius_m) > ttol) {
            ta_diag_add(diags, t->file, s->line, s->col, "",
                        "section '%s': turn_radius %g m, but the centreline's plan radius at the %s toe at station %g m "
                        "is %g m (tolerance %g m)", s->id, s->turn_radius_m, side, s->station_m, g.turn_radius_m, ttol);
            bad = TA_ERR_INPUT;
        }
    }
    return bad;
}

ta_status ta_locations_check(const ta_track *t, const ta_rules *rules, ta_diag_list *diags)
{
    if (!t->has_surface)
        return TA_OK;
    ta_status bad = TA_OK;
    for (size_t i = 0; i < t->n_sections; i++) {
        const ta_section *s = &t->sections[i];
        if (!s->has_station || !s->has_side)
            continue;   /* the ride check asks for the side */
        ta_corner_stretch st;
        ta_corner_stretch_at(t, rules, s->side, s->station_m, &st);
        if (check_declared(t, rules, s, &st, diags) != TA_OK)
            bad = TA_ERR_INPUT;
        for (size_t j = 0; j < i && st.kind == TA_CORNER_FILLET; j++) {
            const ta_section *o = &t->sections[j];
            if (!o->has_station || !o->has_side || o->side != s->side)
                continue;
            if (o->station_m >= st.from_m && o->station_m <= st.to_m) {
                ta_diag_add(diags, t->file, s->line, s->col, "",
                            "section '%s' at station %g m names the %s fillet at stations %g-%g m, which section '%s' "
                            "(line %d) names already: one section per location", s->id, s->station_m,
                            ta_side_name(s->side), st.from_m, st.to_m, o->id, o->line);
                bad = TA_ERR_INPUT;
                break;
            }
        }
    }
    return bad;
}

void ta_judged_items_free(ta_judged_items *j)
{
    for (size_t i = 0; i < j->n; i++)
        if (j->owned_id[i])
            free(j->items[i].id);
    free(j->items);
    free(j->owned_id);
    memset(j, 0, sizeof *j);
}

/* One item of a location: the declared section that names it, or one of
 * the surface's own; its geometry at `station` (the named section's, or the
 * stretch's middle: what a NOT_REACHED location's critical angle is computed
 * at, until a contact gives the station that counts). */
static ta_status location_item(const ta_track *t, const ta_corner_stretch *st, const ta_section *named,
                               ta_section *out, bool *owned)
{
    if (named) {
        *out = *named;      /* id, turn, profile, tolerances, speed: the declared section's */
        *owned = false;
    } else {
        memset(out, 0, sizeof *out);
        out->tol = t->default_tol;   /* the track's default_tolerances, as a section without its own */
        *owned = true;
    }
    double at = named ? named->station_m : 0.5 * (st->from_m + st->to_m);
    double declared_radius = out->fillet_radius_m;
    ta_location_geometry_at(t, st->side, at, out);
    if (named && named->profile)
        out->fillet_radius_m = declared_radius;   /* the survey's fitted radius: the fillet as built */
    /* the fillet policy's in_bend: some part of the location is the inside
     * wall of a curve (the geometry judged at a contact keeps its own) */
    out->in_bend = false;
    for (size_t i = 0; i < t->centreline.n_curves; i++) {
        const ta_curve *c = &t->centreline.curves[i];
        bool towards = (c->direction == TA_CURVE_LEFT) == (st->side == TA_SIDE_LEFT);
        if (towards && c->start_m < st->to_m && c->start_m + c->length_m > st->from_m)
            out->in_bend = true;
    }
    out->derived = true;
    out->station_from_m = st->from_m;
    out->station_to_m = st->to_m;
    out->curve = ta_track_curve_of(t, st->from_m, st->to_m);
    if (!named) {
        out->id = out->curve ? dup_printf("curve%d-%s-%.0fm", out->curve, ta_side_name(st->side), st->from_m)
                             : dup_printf("straight-%s-%.0fm", ta_side_name(st->side), st->from_m);
        if (!out->id)
            return TA_ERR_NOMEM;
        out->turn = (char *)"";
        out->line = out->col = 0;
    }
    return TA_OK;
}

ta_status ta_judged_items_make(const ta_track *t, const ta_rules *rules, ta_judged_items *out, ta_diag_list *diags)
{
    memset(out, 0, sizeof *out);
    const bool surface = t->has_surface && rules->entry_angles == TA_ENTRY_COMPUTED;
    ta_corner_stretch *fil = NULL;
    size_t n_fil = 0;
    if (surface && fillet_stretches(t, rules, &fil, &n_fil) != TA_OK)
        goto nomem;
    size_t cap = n_fil + t->n_sections + 1;
    out->items = calloc(cap, sizeof *out->items);
    out->owned_id = calloc(cap, sizeof *out->owned_id);
    if (!out->items || !out->owned_id)
        goto nomem;
    /* the declared sections not on a fillet stretch (square corners, or every
     * section when the audit does not ride the surface), in file order */
    bool *names = calloc(t->n_sections + 1, sizeof *names);   /* sections that name a location */
    if (!names)
        goto nomem;
    for (size_t i = 0; i < t->n_sections; i++) {
        const ta_section *s = &t->sections[i];
        if (surface && s->has_station && s->has_side) {
            for (size_t k = 0; k < n_fil; k++)
                if (fil[k].side == s->side && s->station_m >= fil[k].from_m && s->station_m <= fil[k].to_m)
                    names[i] = true;
        }
    }
    for (size_t k = 0; k < n_fil; k++) {
        const ta_section *named = NULL;
        for (size_t i = 0; i < t->n_sections && !named; i++) {
            const ta_section *s = &t->sections[i];
            if (names[i] && s->side == fil[k].side && s->station_m >= fil[k].from_m && s->station_m <= fil[k].to_m)
                named = s;
        }
        if (location_item(t, &fil[k], named, &out->items[out->n], &out->owned_id[out->n]) != TA_OK) {
            free(names);
            goto nomem;
        }
        out->n++;
    }
    for (size_t i = 0; i < t->n_sections; i++) {
        if (names[i])
            continue;
        ta_section *it = &out->items[out->n++];
        *it = t->sections[i];
        it->station_from_m = it->station_to_m = it->station_m;
        if (surface && it->has_station && it->has_side) {
            /* a square corner of the surface: the contacts on its stretch count */
            ta_corner_stretch st;
            ta_corner_stretch_at(t, rules, it->side, it->station_m, &st);
            it->station_from_m = st.from_m;
            it->station_to_m = st.to_m;
            it->curve = ta_track_curve_of(t, st.from_m, st.to_m);
        } else if (t->has_centreline && it->has_station) {
            it->curve = ta_track_curve_of(t, it->station_m, it->station_m);
        }
    }
    free(names);
    free(fil);
    return TA_OK;
nomem:
    free(fil);
    ta_judged_items_free(out);
    ta_diag_add(diags, t->file, 0, 0, "", "out of memory for the track's fillet locations");
    return TA_ERR_NOMEM;
}
void ta_debug_stretches(const ta_track *t, const ta_rules *rules, int side);
void ta_debug_stretches(const ta_track *t, const ta_rules *rules, int side)
{
    size_t n;
    ta_corner_stretch *w = wall_stretches(t, rules, (ta_side)side, &n);
    for (size_t k = 0; k < n; k++)
        fprintf(stderr, "%d %.12f %.12f\n", w[k].kind, w[k].from_m, w[k].to_m);
    free(w);
}
