/*
 * centreline_load.c - the centreline, speed_model and timing of a track file
 * (issue 11; the format is in tracks/README.md, "The centreline").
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

static const ta_yf_key CENTRELINE_KEYS[] = { { "start_speed", true }, { "grade", true }, { "curves", false } };
static const ta_yf_key CURVE_KEYS[] = {
    { "start", true }, { "length", true }, { "radius", true }, { "direction", true }, { "transition", false },
};
static const ta_yf_key MODEL_KEYS[] = {
    { "mass", false }, { "friction", true }, { "drag_area", true }, { "air_density", false },
};
static const ta_yf_key SPLIT_KEYS[] = { { "station", true }, { "time", true } };

static const ta_yf_range START_SPEED = { 0.0, 30.0, true, false, "m/s" };
static const ta_yf_range STATION = { -1e5, 1e5, false, false, "m" };
static const ta_yf_range GRADE = { -50.0, 50.0, false, false, "%" };
static const ta_yf_range CURVE_LENGTH = { 0.0, 1e4, true, false, "m" };
static const ta_yf_range CURVE_RADIUS = { 1.0, 1e5, false, false, "m" };
static const ta_yf_range TRANSITION = { 0.0, 1e4, false, false, "m" };
static const ta_yf_range MASS = { 1.0, 1000.0, false, false, "kg" };
static const ta_yf_range FRICTION = { 0.0, 0.1, false, false, "" };
static const ta_yf_range DRAG_AREA = { 0.0, 2.0, false, false, "m^2" };
static const ta_yf_range AIR_DENSITY = { 0.5, 1.6, false, false, "kg/m^3" };
static const ta_yf_range SPLIT_TIME = { 0.0, 600.0, true, false, "s" };
static const char *const DIRECTIONS[] = { "left", "right" };

static bool is_seq(ta_yf_ctx *c, const ta_yf_node *n, const char *path, const char *what, size_t min)
{
    if (!n || n->reported)
        return false;
    if (n->kind == TA_YF_SEQ && n->n_kids >= min && n->n_kids <= MAX_POINTS)
        return true;
    char got[128];
    ta_yf_show(got, sizeof got, n);
    if (n->kind == TA_YF_SEQ && n->n_kids > MAX_POINTS)
        ta_yf_error(c, n, path, "too many entries (%zu; the limit is %u)", n->n_kids, MAX_POINTS);
    else if (n->kind == TA_YF_SEQ)
        ta_yf_error(c, n, path, "must be a sequence of at least %zu %s (got %zu)", min, what, n->n_kids);
    else
        ta_yf_error(c, n, path, "must be a sequence of %s (got %s)", what, got);
    return false;
}

/* A number node in a range; false (reported) otherwise. */
static bool number_in(ta_yf_ctx *c, const ta_yf_node *n, const char *path, const ta_yf_range *r, double *out)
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

static bool parse_grade(ta_yf_ctx *c, const ta_yf_node *n, ta_centreline *cl)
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
        const ta_yf_node *pt = n->kids[i];
        char ppath[TA_YF_PATH_MAX], vpath[TA_YF_PATH_MAX];
        ta_yf_path_index(ppath, path, i);
        if (pt->reported) {
            ok = prev_ok = false;
            continue;
        }
        if (pt->kind != TA_YF_SEQ || pt->n_kids != 2) {
            char got[128];
            ta_yf_show(got, sizeof got, pt);
            ta_yf_error(c, pt, ppath, "must be a pair [station m, grade %%] (got %s)",
                        pt->kind == TA_YF_SEQ ? "a sequence of another length" : got);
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
    cl->n_grade = n->n_kids;
    return ok;
}

/* Curves need a valid grade table for the "inside" check (grade_ok). */
static bool parse_curves(ta_yf_ctx *c, const ta_yf_node *n, ta_centreline *cl, bool grade_ok)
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
        const ta_yf_node *cn = n->kids[i];
        char cpath[TA_YF_PATH_MAX], vpath[TA_YF_PATH_MAX];
        ta_yf_path_index(cpath, path, i);
        if (!ta_yf_check_map(c, cn, cpath, CURVE_KEYS, N_OF(CURVE_KEYS))) {
            ok = false;
            continue;
        }
        ta_curve *cv = &cl->curves[i];
        size_t before = c->n_errors;
        bool s_ok = ta_yf_field_number(c, cn, cpath, "start", &STATION, &cv->start_m) == TA_YF_OK;
        bool l_ok = ta_yf_field_number(c, cn, cpath, "length", &CURVE_LENGTH, &cv->length_m) == TA_YF_OK;
        ta_yf_field_number(c, cn, cpath, "radius", &CURVE_RADIUS, &cv->radius_m);
        int dir = 0;
        if (ta_yf_field_enum(c, cn, cpath, "direction", DIRECTIONS, N_OF(DIRECTIONS), &dir) == TA_YF_OK)
            cv->direction = dir ? TA_CURVE_RIGHT : TA_CURVE_LEFT;
        cv->transition_m = 0.0;
        ta_yf_result tr = ta_yf_field_number(c, cn, cpath, "transition", &TRANSITION, &cv->transition_m);
        if (l_ok && tr == TA_YF_OK && 2.0 * cv->transition_m > cv->length_m) {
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

static bool parse_centreline(ta_yf_ctx *c, const ta_yf_node *n, ta_centreline *cl)
{
    if (!ta_yf_check_map(c, n, "/centreline", CENTRELINE_KEYS, N_OF(CENTRELINE_KEYS)))
        return false;
    size_t before = c->n_errors;
    ta_yf_field_number(c, n, "/centreline", "start_speed", &START_SPEED, &cl->start_speed_mps);
    bool grade_ok = parse_grade(c, ta_yf_get(n, "grade"), cl);
    parse_curves(c, ta_yf_get(n, "curves"), cl, grade_ok);
    return c->n_errors == before && ta_yf_get(n, "start_speed") && grade_ok;
}

/* ==== speed model ===================================================================== */

/* A value or a [min, max] range, both ends in r. */
static bool parse_param(ta_yf_ctx *c, const ta_yf_node *model, const char *key, const ta_yf_range *r,
                        double fallback, ta_param_range *out)
{
    const ta_yf_node *n = ta_yf_get(model, key);
    char path[TA_YF_PATH_MAX], vpath[TA_YF_PATH_MAX];
    ta_yf_path_key(path, "/speed_model", key);
    if (!n) {
        out->lo = out->hi = fallback;
        return true;
    }
    if (n->reported)
        return false;
    if (n->kind == TA_YF_SCALAR) {
        if (!number_in(c, n, path, r, &out->lo))
            return false;
        out->hi = out->lo;
        return true;
    }
    if (n->kind != TA_YF_SEQ || n->n_kids != 2) {
        char got[128];
        ta_yf_show(got, sizeof got, n);
        ta_yf_error(c, n, path, "must be a number or a range [min, max] (got %s)",
                    n->kind == TA_YF_SEQ ? "a sequence of another length" : got);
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

static bool parse_model(ta_yf_ctx *c, const ta_yf_node *n, ta_speed_model *m)
{
    if (!ta_yf_check_map(c, n, "/speed_model", MODEL_KEYS, N_OF(MODEL_KEYS)))
        return false;
    bool ok = parse_param(c, n, "mass", &MASS, DEFAULT_MASS_KG, &m->mass_kg);
    ok = parse_param(c, n, "friction", &FRICTION, 0.0, &m->friction_coeff) && ok;
    ok = parse_param(c, n, "drag_area", &DRAG_AREA, 0.0, &m->drag_area_m2) && ok;
    ok = parse_param(c, n, "air_density", &AIR_DENSITY, DEFAULT_AIR_DENSITY, &m->air_density_kgpm3) && ok;
    return ok && ta_yf_get(n, "friction") && ta_yf_get(n, "drag_area");
}

/* ==== timing ========================================================================== */

static void parse_timing(ta_yf_ctx *c, const ta_yf_node *n, ta_track *t, bool line_ok)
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
        const ta_yf_node *sn = n->kids[i];
        char spath[TA_YF_PATH_MAX], vpath[TA_YF_PATH_MAX];
        ta_yf_path_index(spath, path, i);
        if (!ta_yf_check_map(c, sn, spath, SPLIT_KEYS, N_OF(SPLIT_KEYS)))
            continue;
        ta_split *sp = &t->timing[i];
        bool s_ok = ta_yf_field_number(c, sn, spath, "station", &STATION, &sp->station_m) == TA_YF_OK;
        bool t_ok = ta_yf_field_number(c, sn, spath, "time", &SPLIT_TIME, &sp->time_s) == TA_YF_OK;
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

void ta_yf_track_centreline(ta_yf_ctx *c, const ta_yf_node *root, ta_track *t)
{
    const ta_yf_node *cl = ta_yf_get(root, "centreline");
    const ta_yf_node *model = ta_yf_get(root, "speed_model");
    const ta_yf_node *timing = ta_yf_get(root, "timing");
    if (!cl) {
        if (model)
            ta_yf_error(c, model, "/speed_model", "a speed_model needs a centreline");
        if (timing)
            ta_yf_error(c, timing, "/timing", "timing needs a centreline");
        return;
    }
    bool line_ok = parse_centreline(c, cl, &t->centreline);
    bool model_ok = false;
    if (model)
        model_ok = parse_model(c, model, &t->speed_model);
    else
        ta_yf_error(c, cl, "/centreline", "a centreline needs a speed_model (mass, friction, drag_area)");
    if (timing)
        parse_timing(c, timing, t, line_ok);
    t->has_centreline = line_ok && model_ok;
}

void ta_yf_section_station(ta_yf_ctx *c, bool centreline_given, const ta_yf_node *sec, const char *path,
                           const ta_track *t, ta_section *s)
{
    const ta_yf_node *n = ta_yf_get(sec, "station");
    if (!n)
        return;
    char spath[TA_YF_PATH_MAX];
    ta_yf_path_key(spath, path, "station");
    if (!centreline_given) {
        ta_yf_error(c, n, spath, "a station needs the track's centreline");
        return;
    }
    double v;
    if (!number_in(c, n, spath, &STATION, &v))
        return;
    if (t->has_centreline) {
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
    t->centreline.grade = NULL;
    t->centreline.curves = NULL;
    t->timing = NULL;
    t->has_centreline = false;
}
