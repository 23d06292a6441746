/*
 * centreline_load.c - the centreline, speed_model and timing of a track file
 * (the format is in tracks/README.md, "The centreline").
 *
 * Checks each value's type and range, then the relations: grade stations
 * strictly increasing; each curve inside the grade table, 2 x transition <=
 * length, starting where the previous one ends or later; splits strictly
 * increasing in station and time and inside the centreline.  Every error is
 * located at the offending value.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "centreline_load.h"

#define N_OF(a) (sizeof(a) / sizeof((a)[0]))
#define MAX_POINTS 100000u      /* grade points, curves, splits: like TA_MAX_SECTIONS */
#define DEFAULT_MASS_KG 110.0   /* the paper's Table 1 */
#define DEFAULT_AIR_DENSITY 1.2 /* kg/m^3, dry air near 10 C at ~1000 m altitude */

static const yf_key CENTRELINE_KEYS[] = { { "start_speed", true }, { "grade", true }, { "curves", false },
                                          { "floor_width", false }, { "cross_sections", false } };
static const yf_key CURVE_KEYS[] = {
    { "start", true }, { "length", true }, { "radius", true }, { "direction", true }, { "transition", false },
};
static const yf_key MODEL_KEYS[] = {
    { "mass", false }, { "friction", true }, { "drag_area", true }, { "air_density", false },
    { "grip", false }, { "grip_slip_speed", false },
};
static const yf_key SPLIT_KEYS[] = { { "station", true }, { "time", true } };

/* above the speed at which the model counts the sled as stopped (ta_centreline.h) */
static const yf_range START_SPEED = { TA_SPEED_STOP_MPS, 30.0, true, false, "m/s" };
static const yf_range STATION = { -1e5, 1e5, false, false, "m" };
static const yf_range GRADE = { -50.0, 50.0, false, false, "%" };
static const yf_range CURVE_LENGTH = { 0.0, 1e4, true, false, "m" };
static const yf_range CURVE_RADIUS = { 1.0, 1e5, false, false, "m" };
static const yf_range TRANSITION = { 0.0, 1e4, false, false, "m" };
static const yf_range MASS = { 1.0, 1000.0, false, false, "kg" };
static const yf_range FRICTION = { 0.0, 0.1, false, false, "" };
static const yf_range DRAG_AREA = { 0.0, 2.0, false, false, "m^2" };
/* the steered sled's grip and its slip speed (ta_ride.h's limits) */
static const yf_range GRIP = { 0.0, TA_RIDE_GRIP_MAX, false, false, "" };
static const yf_range GRIP_SLIP_SPEED = { TA_RIDE_SLIP_SPEED_MIN_MPS, TA_RIDE_SLIP_SPEED_MAX_MPS, false, false, "m/s" };
static const yf_range AIR_DENSITY = { 0.5, 1.6, false, false, "kg/m^3" };
static const yf_range SPLIT_TIME = { 0.0, 600.0, true, false, "s" };
static const char *const DIRECTIONS[] = { "left", "right" };

/* The track surface for the ride (doc/physics.md section 10; tracks/README.md). */
static const yf_key XSECTION_KEYS[] = { { "station", true }, { "left", true }, { "right", true } };
static const yf_key WALL_KEYS[] = { { "corner_radius", true }, { "height", true } };
static const yf_range FLOOR_WIDTH = { TA_RIDE_MIN_FLOOR_WIDTH_M, 10.0, false, false, "m" };
static const yf_range CORNER_RADIUS = { 0.0, TA_RIDE_MAX_CORNER_RADIUS_M, false, false, "m" };
static const yf_range WALL_HEIGHT = { 0.0, 20.0, true, false, "m" };

static bool is_seq(yf_ctx *c, const yf_node *n, const char *path, const char *what, size_t min)
{
    if (!n || n->reported)
        return false;
    if (n->kind == YF_SEQ && n->n_kids >= min && n->n_kids <= MAX_POINTS)
        return true;
    char got[128];
    ta_yf_show(got, sizeof got, n);
    if (n->kind == YF_SEQ && n->n_kids > MAX_POINTS)
        ta_yf_error(c, n, path, "too many entries (%zu; the limit is %u)", n->n_kids, MAX_POINTS);
    else if (n->kind == YF_SEQ)
        ta_yf_error(c, n, path, "must be a sequence of at least %zu %s (got %zu)", min, what, n->n_kids);
    else
        ta_yf_error(c, n, path, "must be a sequence of %s (got %s)", what, got);
    return false;
}

/* A number node in a range; false (reported) otherwise. */
static bool number_in(yf_ctx *c, const yf_node *n, const char *path, const yf_range *r, double *out)
{
    double v;
    if (!ta_yf_number(c, n, path, &v))
        return false;
    if (!ta_yf_in_range(v, r)) {
        char range[128], got[128];
        ta_yf_range_text(range, sizeof range, r);
        ta_yf_show(got, sizeof got, n);
        ta_yf_error(c, n, path, "must be %s (got %s)", range, got);
        return false;
    }
    *out = v;
    return true;
}

/* ==== centreline ====================================================================== */

static bool parse_grade(yf_ctx *c, const yf_node *n, ta_centreline *cl)
{
    const char *path = "/centreline/grade";
    if (!is_seq(c, n, path, "[station, grade %] pairs", 2))
        return false;
    cl->grade = calloc(n->n_kids, sizeof *cl->grade);
    if (!cl->grade) {
        c->nomem = true;
        ta_yf_error(c, n, path, "out of memory");
        return false;
    }
    bool ok = true, prev_ok = false;
    for (size_t i = 0; i < n->n_kids; i++) {
        const yf_node *pt = n->kids[i];
        char ppath[YF_PATH_MAX], vpath[YF_PATH_MAX];
        ta_yf_path_index(ppath, path, i);
        if (pt->reported) {
            ok = prev_ok = false;
            continue;
        }
        if (pt->kind != YF_SEQ || pt->n_kids != 2) {
            char got[128];
            ta_yf_show(got, sizeof got, pt);
            ta_yf_error(c, pt, ppath, "must be a pair [station m, grade %%] (got %s)",
                        pt->kind == YF_SEQ ? "a sequence of another length" : got);
            ok = prev_ok = false;
            continue;
        }
        ta_grade_point *g = &cl->grade[i];
        ta_yf_path_index(vpath, ppath, 0);
        bool s_ok = number_in(c, pt->kids[0], vpath, &STATION, &g->station_m);
        ta_yf_path_index(vpath, ppath, 1);
        bool g_ok = number_in(c, pt->kids[1], vpath, &GRADE, &g->grade_pct);
        if (s_ok && prev_ok && !(g->station_m > cl->grade[i - 1].station_m + 1e-3)) {
            ta_yf_path_index(vpath, ppath, 0);
            ta_yf_error(c, pt->kids[0], vpath,
                        "stations must increase (by at least 1 mm): %g m follows %g m", g->station_m,
                        cl->grade[i - 1].station_m);
            s_ok = false;
        }
        ok = ok && s_ok && g_ok;
        prev_ok = s_ok;
    }
    /* n_grade counts only a valid table: the centreline's extent is then
     * known, and the splits and section stations are checked against it even
     * when something else of the centreline is wrong (every error in one run) */
    cl->n_grade = ok ? n->n_kids : 0;
    return ok;
}

/* Curves need a valid grade table for the "inside" check (grade_ok). */
static bool parse_curves(yf_ctx *c, const yf_node *n, ta_centreline *cl, bool grade_ok)
{
    const char *path = "/centreline/curves";
    if (!n)
        return true;
    if (!is_seq(c, n, path, "curves", 0))
        return false;
    if (n->n_kids == 0)
        return true;
    cl->curves = calloc(n->n_kids, sizeof *cl->curves);
    if (!cl->curves) {
        c->nomem = true;
        ta_yf_error(c, n, path, "out of memory");
        return false;
    }
    cl->n_curves = n->n_kids;
    double first = grade_ok ? cl->grade[0].station_m : 0.0;
    double last = grade_ok ? cl->grade[cl->n_grade - 1].station_m : 0.0;
    bool ok = true;
    const ta_curve *prev = NULL;
    for (size_t i = 0; i < n->n_kids; i++) {
        const yf_node *cn = n->kids[i];
        char cpath[YF_PATH_MAX], vpath[YF_PATH_MAX];
        ta_yf_path_index(cpath, path, i);
        if (!ta_yf_check_map(c, cn, cpath, CURVE_KEYS, N_OF(CURVE_KEYS))) {
            ok = false;
            continue;
        }
        ta_curve *cv = &cl->curves[i];
        size_t before = c->n_errors;
        bool s_ok = ta_yf_field_number(c, cn, cpath, "start", &STATION, &cv->start_m) == YF_OK;
        bool l_ok = ta_yf_field_number(c, cn, cpath, "length", &CURVE_LENGTH, &cv->length_m) == YF_OK;
        ta_yf_field_number(c, cn, cpath, "radius", &CURVE_RADIUS, &cv->radius_m);
        int dir = 0;
        if (ta_yf_field_enum(c, cn, cpath, "direction", DIRECTIONS, N_OF(DIRECTIONS), &dir) == YF_OK)
            cv->direction = dir ? TA_CURVE_RIGHT : TA_CURVE_LEFT;
        cv->transition_m = 0.0;
        yf_result tr = ta_yf_field_number(c, cn, cpath, "transition", &TRANSITION, &cv->transition_m);
        if (l_ok && tr == YF_OK && 2.0 * cv->transition_m > cv->length_m) {
            ta_yf_path_key(vpath, cpath, "transition");
            ta_yf_error(c, ta_yf_get(cn, "transition"), vpath,
                        "2 x transition must not exceed the curve's length %g m (got %g m)", cv->length_m,
                        cv->transition_m);
        }
        if (s_ok && l_ok && grade_ok && (cv->start_m < first || cv->start_m + cv->length_m > last + 1e-9)) {
            ta_yf_path_key(vpath, cpath, "start");
            ta_yf_error(c, ta_yf_get(cn, "start"), vpath,
                        "the curve [%g, %g] m must lie inside the grade table [%g, %g] m", cv->start_m,
                        cv->start_m + cv->length_m, first, last);
        }
        if (s_ok && prev && cv->start_m < prev->start_m + prev->length_m - 1e-9) {
            ta_yf_path_key(vpath, cpath, "start");
            ta_yf_error(c, ta_yf_get(cn, "start"), vpath,
                        "curves must be in station order without overlap: this one starts at %g m, before the "
                        "previous one ends (%g m)", cv->start_m, prev->start_m + prev->length_m);
        }
        bool this_ok = c->n_errors == before;
        ok = ok && this_ok;
        if (s_ok && l_ok)
            prev = cv;   /* the last curve whose extent is known */
    }
    return ok;
}

static bool parse_centreline(yf_ctx *c, const yf_node *n, ta_centreline *cl)
{
    if (!ta_yf_check_map(c, n, "/centreline", CENTRELINE_KEYS, N_OF(CENTRELINE_KEYS)))
        return false;
    size_t before = c->n_errors;
    ta_yf_field_number(c, n, "/centreline", "start_speed", &START_SPEED, &cl->start_speed_mps);
    bool grade_ok = parse_grade(c, ta_yf_get(n, "grade"), cl);
    parse_curves(c, ta_yf_get(n, "curves"), cl, grade_ok);
    return c->n_errors == before && ta_yf_get(n, "start_speed") && grade_ok;
}

/* ==== the track surface (the ride) ===================================================== */

/* One side's {corner_radius, height}.  A fillet (radius below the bank
 * threshold) must fit under its wall; a bank's arc may rise above the top of
 * its wall (the wall cuts the arc: a banked lip), so no such check there. */
static bool parse_wall(yf_ctx *c, const yf_node *xs, const char *xpath, const char *key, ta_ride_wall *w)
{
    const yf_node *n = ta_yf_get(xs, key);
    char path[YF_PATH_MAX];
    ta_yf_path_key(path, xpath, key);
    if (!ta_yf_check_map(c, n, path, WALL_KEYS, N_OF(WALL_KEYS)))
        return false;
    size_t before = c->n_errors;
    bool r_ok = ta_yf_field_number(c, n, path, "corner_radius", &CORNER_RADIUS, &w->corner_radius_m) == YF_OK;
    bool h_ok = ta_yf_field_number(c, n, path, "height", &WALL_HEIGHT, &w->height_m) == YF_OK;
    if (r_ok && h_ok && w->corner_radius_m < TA_RIDE_BANK_MIN_RADIUS_M && w->height_m < w->corner_radius_m) {
        char vpath[YF_PATH_MAX];
        ta_yf_path_key(vpath, path, "height");
        ta_yf_error(c, ta_yf_get(n, "height"), vpath,
                 "a wall must be at least as high as its fillet's radius %g m (got %g m)", w->corner_radius_m,
                 w->height_m);
    }
    return c->n_errors == before;
}

static void parse_surface(yf_ctx *c, const yf_node *cl, ta_track *t, bool grade_ok)
{
    const yf_node *fw = ta_yf_get(cl, "floor_width"), *xn = ta_yf_get(cl, "cross_sections");
    if (!fw && !xn)
        return;
    if (!fw || !xn) {
        ta_yf_error(c, fw ? fw : xn, fw ? "/centreline/floor_width" : "/centreline/cross_sections",
                 "floor_width and cross_sections come together (the ride's surface needs both)");
        return;
    }
    size_t before = c->n_errors;
    ta_ride_surface *sf = &t->surface;
    ta_yf_field_number(c, cl, "/centreline", "floor_width", &FLOOR_WIDTH, &sf->floor_width_m);
    const char *path = "/centreline/cross_sections";
    if (!is_seq(c, xn, path, "cross-sections {station, left, right}", 1))
        return;
    sf->sections = calloc(xn->n_kids, sizeof *sf->sections);
    if (!sf->sections) {
        c->nomem = true;
        ta_yf_error(c, xn, path, "out of memory");
        return;
    }
    sf->n_sections = xn->n_kids;
    const ta_centreline *line = &t->centreline;
    double first = grade_ok ? line->grade[0].station_m : 0.0;
    double last = grade_ok ? line->grade[line->n_grade - 1].station_m : 0.0;
    const ta_ride_cross_section *prev = NULL;
    for (size_t i = 0; i < xn->n_kids; i++) {
        const yf_node *xs = xn->kids[i];
        char xpath[YF_PATH_MAX], vpath[YF_PATH_MAX];
        ta_yf_path_index(xpath, path, i);
        if (!ta_yf_check_map(c, xs, xpath, XSECTION_KEYS, N_OF(XSECTION_KEYS)))
            continue;
        ta_ride_cross_section *x = &sf->sections[i];
        x->line = xs->line;
        x->col = xs->col;
        bool s_ok = ta_yf_field_number(c, xs, xpath, "station", &STATION, &x->station_m) == YF_OK;
        ta_yf_path_key(vpath, xpath, "station");
        if (s_ok && grade_ok && (x->station_m < first || x->station_m > last)) {
            ta_yf_error(c, ta_yf_get(xs, "station"), vpath, "must be inside the grade table [%g, %g] m (got %g)", first,
                     last, x->station_m);
            s_ok = false;
        }
        /* 1 mm as written: 100.001 after 100 differs by 0.000999999... in binary */
        if (s_ok && prev && !(x->station_m - prev->station_m > 1e-3 - 1e-9)) {
            ta_yf_error(c, ta_yf_get(xs, "station"), vpath,
                     "cross-section stations must increase (by at least 1 mm): %.10g m follows %.10g m", x->station_m,
                     prev->station_m);
            s_ok = false;
        }
        parse_wall(c, xs, xpath, "left", &x->side[TA_SIDE_LEFT]);
        parse_wall(c, xs, xpath, "right", &x->side[TA_SIDE_RIGHT]);
        if (s_ok)
            prev = x;   /* the last cross-section whose station is known */
    }
    /* a curve too tight for its cross-section folds the surface over itself
     * on its inside (ta_ride_surface_folds); said at the curve's radius */
    ta_ride_fold fold;
    const yf_node *curves = ta_yf_get(cl, "curves");
    if (c->n_errors == before && grade_ok && curves && ta_ride_surface_folds(line, sf, &fold) &&
        fold.curve < curves->n_kids) {
        char rpath[YF_PATH_MAX], cpath[YF_PATH_MAX];
        ta_yf_path_index(cpath, "/centreline/curves", fold.curve);
        ta_yf_path_key(rpath, cpath, "radius");
        const ta_curve *cv = &line->curves[fold.curve];
        ta_yf_error(c, ta_yf_get(curves->kids[fold.curve], "radius"), rpath,
                 "too tight for the cross-sections: its %s (inside) wall stands %g m from the centreline "
                 "(floor_width / 2 + corner_radius), so the track surface folds over itself; that must be less "
                 "than radius x cos(grade) = %g m (got radius %g m)",
                 ta_side_name(fold.side), fold.reach_m, fold.limit_m, cv->radius_m);
    }
    t->has_surface = c->n_errors == before;
}

/* ==== speed model ===================================================================== */

/* A value or a [min, max] range, both ends in r. */
static bool parse_param(yf_ctx *c, const yf_node *model, const char *key, const yf_range *r,
                        double fallback, ta_param_range *out)
{
    const yf_node *n = ta_yf_get(model, key);
    char path[YF_PATH_MAX], vpath[YF_PATH_MAX];
    ta_yf_path_key(path, "/speed_model", key);
    if (!n) {
        out->lo = out->hi = fallback;
        return true;
    }
    if (n->reported)
        return false;
    if (n->kind == YF_SCALAR) {
        if (!number_in(c, n, path, r, &out->lo))
            return false;
        out->hi = out->lo;
        return true;
    }
    if (n->kind != YF_SEQ || n->n_kids != 2) {
        char got[128];
        ta_yf_show(got, sizeof got, n);
        ta_yf_error(c, n, path, "must be a number or a range [min, max] (got %s)",
                    n->kind == YF_SEQ ? "a sequence of another length" : got);
        return false;
    }
    ta_yf_path_index(vpath, path, 0);
    bool lo_ok = number_in(c, n->kids[0], vpath, r, &out->lo);
    ta_yf_path_index(vpath, path, 1);
    bool hi_ok = number_in(c, n->kids[1], vpath, r, &out->hi);
    if (lo_ok && hi_ok && out->lo > out->hi) {
        ta_yf_error(c, n->kids[1], vpath, "the range's max must be >= its min %g (got %g)", out->lo, out->hi);
        return false;
    }
    return lo_ok && hi_ok;
}

static bool parse_model(yf_ctx *c, const yf_node *n, ta_speed_model *m, ta_track *t)
{
    if (!ta_yf_check_map(c, n, "/speed_model", MODEL_KEYS, N_OF(MODEL_KEYS)))
        return false;
    bool ok = parse_param(c, n, "mass", &MASS, DEFAULT_MASS_KG, &m->mass_kg);
    ok = parse_param(c, n, "friction", &FRICTION, 0.0, &m->friction_coeff) && ok;
    ok = parse_param(c, n, "drag_area", &DRAG_AREA, 0.0, &m->drag_area_m2) && ok;
    ok = parse_param(c, n, "air_density", &AIR_DENSITY, DEFAULT_AIR_DENSITY, &m->air_density_kgpm3) && ok;
    ta_ride_sled d;
    ta_ride_sled_defaults(&d);
    ok = parse_param(c, n, "grip", &GRIP, d.grip, &t->grip) && ok;
    t->grip_slip_speed_mps = d.slip_speed_mps;
    ok = ta_yf_field_number(c, n, "/speed_model", "grip_slip_speed", &GRIP_SLIP_SPEED, &t->grip_slip_speed_mps) != YF_BAD &&
         ok;
    return ok && ta_yf_get(n, "friction") && ta_yf_get(n, "drag_area");
}

/* ==== timing ========================================================================== */

static void parse_timing(yf_ctx *c, const yf_node *n, ta_track *t, bool line_ok)
{
    const char *path = "/timing";
    if (!is_seq(c, n, path, "splits {station, time}", 2))
        return;
    t->timing = calloc(n->n_kids, sizeof *t->timing);
    if (!t->timing) {
        c->nomem = true;
        ta_yf_error(c, n, path, "out of memory");
        return;
    }
    t->n_timing = n->n_kids;
    double first = line_ok ? t->centreline.grade[0].station_m : 0.0;
    double last = line_ok ? t->centreline.grade[t->centreline.n_grade - 1].station_m : 0.0;
    const ta_split *prev = NULL;
    for (size_t i = 0; i < n->n_kids; i++) {
        const yf_node *sn = n->kids[i];
        char spath[YF_PATH_MAX], vpath[YF_PATH_MAX];
        ta_yf_path_index(spath, path, i);
        if (!ta_yf_check_map(c, sn, spath, SPLIT_KEYS, N_OF(SPLIT_KEYS)))
            continue;
        ta_split *sp = &t->timing[i];
        bool s_ok = ta_yf_field_number(c, sn, spath, "station", &STATION, &sp->station_m) == YF_OK;
        bool t_ok = ta_yf_field_number(c, sn, spath, "time", &SPLIT_TIME, &sp->time_s) == YF_OK;
        ta_yf_path_key(vpath, spath, "station");
        if (s_ok && line_ok && !(sp->station_m > first && sp->station_m <= last)) {
            ta_yf_error(c, ta_yf_get(sn, "station"), vpath,
                        "must be inside the centreline (%g, %g] m (got %g)", first, last, sp->station_m);
            s_ok = false;
        }
        if (s_ok && prev && !(sp->station_m > prev->station_m)) {
            ta_yf_error(c, ta_yf_get(sn, "station"), vpath, "split stations must increase: %g m follows %g m",
                        sp->station_m, prev->station_m);
            s_ok = false;
        }
        if (t_ok && prev && !(sp->time_s > prev->time_s)) {
            ta_yf_path_key(vpath, spath, "time");
            ta_yf_error(c, ta_yf_get(sn, "time"), vpath, "split times must increase: %g s follows %g s",
                        sp->time_s, prev->time_s);
            t_ok = false;
        }
        if (s_ok && t_ok)
            prev = sp;   /* the last valid split */
    }
}

/* ==== entry points ===================================================================== */

/* The grade table is valid: the centreline runs from its first to its last station. */
static bool extent_known(const ta_centreline *cl)
{
    return cl->grade && cl->n_grade >= 2;
}

void ta_yf_track_centreline(yf_ctx *c, const yf_node *root, ta_track *t)
{
    const yf_node *cl = ta_yf_get(root, "centreline");
    const yf_node *model = ta_yf_get(root, "speed_model");
    const yf_node *timing = ta_yf_get(root, "timing");
    if (!cl) {
        if (model)
            ta_yf_error(c, model, "/speed_model", "a speed_model needs a centreline");
        if (timing)
            ta_yf_error(c, timing, "/timing", "timing needs a centreline");
        return;
    }
    bool line_ok = parse_centreline(c, cl, &t->centreline);
    if (ta_yf_get(cl, "grade") && cl->kind == YF_MAP)
        parse_surface(c, cl, t, line_ok);
    bool model_ok = false;
    if (model)
        model_ok = parse_model(c, model, &t->speed_model, t);
    else
        ta_yf_error(c, cl, "/centreline", "a centreline needs a speed_model (mass, friction, drag_area)");
    if (timing)
        parse_timing(c, timing, t, extent_known(&t->centreline));
    t->has_centreline = line_ok && model_ok;
}

void ta_yf_section_station(yf_ctx *c, bool centreline_given, const yf_node *sec, const char *path,
                           const ta_track *t, ta_section *s)
{
    const yf_node *n = ta_yf_get(sec, "station");
    if (!n)
        return;
    char spath[YF_PATH_MAX];
    ta_yf_path_key(spath, path, "station");
    if (!centreline_given) {
        ta_yf_error(c, n, spath, "a station needs the track's centreline");
        return;
    }
    double v;
    if (!number_in(c, n, spath, &STATION, &v))
        return;
    if (extent_known(&t->centreline)) {
        const ta_centreline *cl = &t->centreline;
        double first = cl->grade[0].station_m, last = cl->grade[cl->n_grade - 1].station_m;
        if (v < first || v > last) {
            ta_yf_error(c, n, spath, "must be inside the centreline [%g, %g] m (got %g)", first, last, v);
            return;
        }
    }
    s->has_station = true;
    s->station_m = v;
}

void ta_yf_centreline_free(ta_track *t)
{
    free(t->centreline.grade);
    free(t->centreline.curves);
    free(t->timing);
    free(t->surface.sections);
    t->surface.sections = NULL;
    t->surface.n_sections = 0;
    t->has_surface = false;
    t->centreline.grade = NULL;
    t->centreline.curves = NULL;
    t->timing = NULL;
    t->has_centreline = false;
}
