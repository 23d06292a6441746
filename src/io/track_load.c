/*
 * track_load.c - a track file (tracks/NAME.yaml) to a validated ta_track;
 * the format is in tracks/README.md.
 *
 * Checks each value's type and range, then the relations between values of a
 * section (fillet < turn radius, tolerance < value), then that section ids are
 * unique in the track.  Every error is reported; on any error nothing is returned.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "centreline_load.h"
#include "profile_load.h"
#include "ta_model.h"
#include "yaml_fields.h"

/* ==== the format ==================================================================== */

static const yf_key TRACK_KEYS[] = {
    { "name", true }, { "state", false }, { "sources", false }, { "speeds", false },
    { "default_tolerances", false }, { "turns", false }, TA_CENTRELINE_TRACK_KEYS,
};
static const yf_key SPEEDS_KEYS[] = { { "design_max", false }, { "measured_max", false } };
static const yf_key TURN_KEYS[] = { { "name", true }, { "sections", true } };
static const yf_key SECTION_KEYS[] = {
    { "id", true }, { "turn_radius", true }, { "fillet_radius", false }, { "slope", false },
    { "in_bend", true }, { "exit_wall_height", true }, { "exit_wall_distance", false },
    { "speed", false }, { "tolerances", false }, { "station", false }, TA_PROFILE_SECTION_KEYS,
    { "side", false },
};
#define N_OF(a) (sizeof(a) / sizeof((a)[0]))

static const yf_range SPEED = { 0.0, TA_SECTION_SPEED_MAX_MPS, true, false, "m/s" };
static const yf_range TURN_RADIUS = { TA_TURN_RADIUS_MIN_M, TA_TURN_RADIUS_MAX_M, false, false, "m" };
static const yf_range SLOPE = { -TA_SLOPE_MAX_RAD, TA_SLOPE_MAX_RAD, false, false, "rad" };
static const yf_range WALL_HEIGHT = { 0.0, TA_WALL_HEIGHT_MAX_M, true, false, "m" };
static const yf_range WALL_DISTANCE = { 0.0, 500.0, true, false, "m" };
static const char *const SIDE_NAMES[] = { "left", "right" }; /* index = ta_side */
#define FILLET_MAX_M TA_FILLET_RADIUS_MAX_M   /* a larger ice fillet is implausible */

/* Where a section's id is, for the uniqueness check. */
typedef struct {
    const char *id;
    const yf_node *node;
    size_t turn, index, order;
} id_ref;

/* ==== one section ==================================================================== */

/* value +- its tolerance must stay inside the key's allowed range: the
 * tolerance box is then a set of inputs the audit can simulate (a box that
 * validates never fails in the audit for want of a physical input). */
static void check_tol(yf_ctx *c, const yf_node *sec, const char *spath, const char *key,
                      double value, const yf_range *range, const yf_tols *own, const yf_tols *defaults,
                      int k)
{
    const yf_tols *t = own->node[k] ? own : defaults->node[k] ? defaults : NULL;
    if (!t)
        return;
    double tol = t->value[k];
    if (ta_yf_in_range(value - tol, range) && ta_yf_in_range(value + tol, range))
        return;
    char path[YF_PATH_MAX], allowed[96];
    ta_yf_range_text(allowed, sizeof allowed, range);
    double bad = ta_yf_in_range(value - tol, range) ? value + tol : value - tol;
    if (t == own) {
        char tpath[YF_PATH_MAX];
        ta_yf_path_key(tpath, spath, "tolerances");
        ta_yf_path_key(path, tpath, key);
        ta_yf_error(c, own->node[k], path, "%s %g +- %g reaches %g: %s +- its tolerance must stay %s (got %g)",
                    key, value, tol, bad, key, allowed, tol);
    } else {
        ta_yf_path_key(path, spath, key);
        ta_yf_error(c, ta_yf_get(sec, key), path,
                    "+- its tolerance, %g from /default_tolerances/%s at line %d, reaches %g: it must stay %s "
                    "(got %g)", tol, key, defaults->node[k]->line, bad, allowed, value);
    }
}

static void parse_section(yf_ctx *c, const yf_node *n, const char *path, const char *turn,
                          const yf_tols *defaults, ta_section *s, const yf_node **id_node)
{
    *id_node = NULL;
    s->line = n->line;
    s->col = n->col;
    size_t tl = strlen(turn);
    s->turn = malloc(tl + 1);
    if (!s->turn) {
        c->nomem = true;
        ta_yf_error(c, n, path, "out of memory");
        return;
    }
    memcpy(s->turn, turn, tl + 1);
    if (!ta_yf_check_map(c, n, path, SECTION_KEYS, N_OF(SECTION_KEYS)))
        return;

    if (ta_yf_field_string(c, n, path, "id", true, &s->id) == YF_OK)
        *id_node = ta_yf_get(n, "id");

    bool r_ok = ta_yf_field_number(c, n, path, "turn_radius", &TURN_RADIUS, &s->turn_radius_m) == YF_OK;

    /* fillet: 0 <= r < R, and r <= 1 m */
    const yf_node *fn = ta_yf_get(n, "fillet_radius");
    bool f_ok = false;
    if (fn) {
        char fpath[YF_PATH_MAX];
        ta_yf_path_key(fpath, path, "fillet_radius");
        double r;
        if (ta_yf_number(c, fn, fpath, &r)) {
            char got[128];
            ta_yf_show(got, sizeof got, fn);
            if (r < 0.0 || (r_ok && r >= s->turn_radius_m))
                ta_yf_error(c, fn, fpath, r_ok ? "must be >= 0 and smaller than turn_radius (got %s)"
                                               : "must be >= 0 m (got %s)", got);
            else if (r > FILLET_MAX_M)
                ta_yf_error(c, fn, fpath, "must be within [0, %g] m; a larger fillet is implausible (got %s)",
                            FILLET_MAX_M, got);
            else if (r > 0.0 && r < TA_MIN_FILLET_RADIUS_M)
                ta_yf_error(c, fn, fpath, "must be 0 (a square corner) or at least %g m: a runner's edge is "
                            "about 3 mm wide, and below that the particle model means nothing (got %s)",
                            TA_MIN_FILLET_RADIUS_M, got);
            else {
                s->fillet_radius_m = r;
                f_ok = true;
            }
        }
    }

    /* or a measured profile (then fillet_radius_m is its fitted radius) */
    bool measured = ta_yf_section_profile(c, n, path, r_ok, s);

    /* a slope over 1 rad (57 deg: no track) is a percentage or degrees written
     * as radians: the error asks, so that `slope: 12` is not just "out of range" */
    double slope = s->slope_rad;
    yf_result sr = ta_yf_field_number(c, n, path, "slope", NULL, &slope);
    bool b_ok = sr != YF_BAD;
    if (sr == YF_OK && !ta_yf_in_range(slope, &SLOPE)) {
        char range[128], spath[YF_PATH_MAX], got[YF_SHOW_BUF + 16];
        const yf_node *sn = ta_yf_get(n, "slope");
        ta_yf_range_text(range, sizeof range, &SLOPE);
        ta_yf_path_key(spath, path, "slope");
        ta_yf_show(got, sizeof got, sn);
        if (fabs(slope) > 1.0)
            ta_yf_error(c, sn, spath, "must be %s (got %s): percent? slopes are in rad (%s%% is %.4g rad)", range, got,
                     got, atan(slope / 100.0));
        else
            ta_yf_error(c, sn, spath, "must be %s (got %s)", range, got);
        b_ok = false;
    } else if (sr == YF_OK)
        s->slope_rad = slope;
    ta_yf_field_bool(c, n, path, "in_bend", &s->in_bend);
    bool h_ok = ta_yf_field_number(c, n, path, "exit_wall_height", &WALL_HEIGHT,
                                   &s->exit_wall_height_m) == YF_OK;
    s->has_exit_wall_distance = ta_yf_field_number(c, n, path, "exit_wall_distance", &WALL_DISTANCE,
                                                   &s->exit_wall_distance_m) == YF_OK;
    s->has_speed = ta_yf_field_number(c, n, path, "speed", &SPEED, &s->speed_mps) == YF_OK;
    int side = 0;
    if (ta_yf_field_enum(c, n, path, "side", SIDE_NAMES, N_OF(SIDE_NAMES), &side) == YF_OK) {
        s->has_side = true;
        s->side = side ? TA_SIDE_RIGHT : TA_SIDE_LEFT;
    }

    /* tolerances: the section's own, else the track's defaults, else 0 */
    char tpath[YF_PATH_MAX];
    ta_yf_path_key(tpath, path, "tolerances");
    yf_tols own, eff;
    ta_yf_tolerances(c, ta_yf_get(n, "tolerances"), tpath, &own);
    for (int k = 0; k < YF_N_TOL; k++) {
        eff.node[k] = own.node[k] ? own.node[k] : defaults->node[k];
        eff.value[k] = own.node[k] ? own.value[k] : defaults->value[k];
    }
    ta_yf_tols_store(&eff, &s->tol);

    static const yf_range FILLET_RANGE = { 0.0, FILLET_MAX_M, false, false, "m" };
    if (r_ok)
        check_tol(c, n, path, "turn_radius", s->turn_radius_m, &TURN_RADIUS, &own, defaults, YF_TOL_TURN_RADIUS);
    if ((f_ok || measured) && s->fillet_radius_m > 0.0)
        check_tol(c, n, path, "fillet_radius", s->fillet_radius_m, &FILLET_RANGE, &own, defaults,
                  YF_TOL_FILLET_RADIUS);
    if (b_ok)
        check_tol(c, n, path, "slope", s->slope_rad, &SLOPE, &own, defaults, YF_TOL_SLOPE);
    if (h_ok)
        check_tol(c, n, path, "exit_wall_height", s->exit_wall_height_m, &WALL_HEIGHT, &own, defaults,
                  YF_TOL_EXIT_WALL_HEIGHT);
    if (s->has_speed)
        check_tol(c, n, path, "speed", s->speed_mps, &SPEED, &own, defaults, YF_TOL_SPEED);
}

/* ==== the track ======================================================================= */

/* A section without `side:` whose station lies in a curve has its fillet on
 * the inside wall of that curve (the centre of curvature's side: a left curve's
 * inside is the left wall).  The earlier curve wins where one ends and the next
 * starts.  A section in a straight, or one that says in_bend: false (its
 * fillet is not on a curve's inside), keeps has_side false: the audit asks for it
 * where the ride is used (rules with entry_angles: computed).  This is the one
 * place the rule lives: the audit and `trackaudit ride` read has_side.
 *
 * The curves are ordered and do not overlap (ta_centreline.h), so their ends
 * do not decrease: the first curve ending at or after the station is the only
 * one that can be the first holding it (a binary search, since a track can
 * have 100,000 curves and sections). */
static void default_side(const ta_track *t, ta_section *s)
{
    if (s->has_side || !s->has_station || !t->has_centreline || !s->in_bend)
        return;
    const ta_centreline *cl = &t->centreline;
    size_t lo = 0, hi = cl->n_curves;   /* the first curve with start + length >= station */
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (cl->curves[mid].start_m + cl->curves[mid].length_m < s->station_m)
            lo = mid + 1;
        else
            hi = mid;
    }
    if (lo < cl->n_curves && cl->curves[lo].start_m <= s->station_m) {
        s->has_side = true;
        s->side = cl->curves[lo].direction == TA_CURVE_LEFT ? TA_SIDE_LEFT : TA_SIDE_RIGHT;
    }
}

static int cmp_id(const void *a, const void *b)
{
    const id_ref *x = a, *y = b;
    int d = strcmp(x->id, y->id);
    if (d)
        return d;
    return x->order < y->order ? -1 : x->order > y->order;
}

static void check_unique_ids(yf_ctx *c, id_ref *ids, size_t n)
{
    if (n < 2)
        return;
    qsort(ids, n, sizeof *ids, cmp_id);
    size_t first = 0;   /* start of the current run of equal ids (the earliest in the file) */
    for (size_t i = 1; i < n; i++) {
        if (strcmp(ids[first].id, ids[i].id)) {
            first = i;
            continue;
        }
        char path[YF_PATH_MAX], p2[YF_PATH_MAX], p3[YF_PATH_MAX];
        ta_yf_path_index(path, "/turns", ids[i].turn);
        ta_yf_path_key(p2, path, "sections");
        ta_yf_path_index(p3, p2, ids[i].index);
        ta_yf_path_key(path, p3, "id");
        const yf_node *a = ids[first].node, *b = ids[i].node;
        if (a->line == b->line)
            ta_yf_error(c, b, path, "duplicate section id '%.40s' (first used at line %d, column %d)",
                        ids[i].id, a->line, a->col);
        else
            ta_yf_error(c, b, path, "duplicate section id '%.40s' (first used at line %d)",
                        ids[i].id, a->line);
    }
}

static void parse_sources(yf_ctx *c, const yf_node *n, ta_track *t)
{
    if (!n)
        return;
    if (n->kind != YF_SEQ) {
        char got[128];
        ta_yf_show(got, sizeof got, n);
        ta_yf_error(c, n, "/sources", "must be a sequence of strings (got %s)", got);
        return;
    }
    if (n->n_kids == 0)
        return;
    t->sources = calloc(n->n_kids, sizeof *t->sources);
    if (!t->sources) {
        c->nomem = true;
        ta_yf_error(c, n, "/sources", "out of memory");
        return;
    }
    for (size_t i = 0; i < n->n_kids; i++) {
        char path[YF_PATH_MAX];
        ta_yf_path_index(path, "/sources", i);
        char *s = NULL;
        if (ta_yf_string(c, n->kids[i], path, false, &s))
            t->sources[t->n_sources++] = s;
    }
}

/* The sections sequence of a turn, or NULL (reported) when it is not a non-empty one. */
static const yf_node *turn_sections(yf_ctx *c, const yf_node *turn, const char *tpath, bool report)
{
    const yf_node *s = ta_yf_get(turn, "sections");
    if (!s || s->reported)
        return NULL;
    if (s->kind == YF_SEQ && s->n_kids > 0)
        return s;
    if (report) {
        char path[YF_PATH_MAX], got[128];
        ta_yf_path_key(path, tpath, "sections");
        ta_yf_show(got, sizeof got, s);
        ta_yf_error(c, s, path, "must be a non-empty sequence of sections (got %s)",
                    s->kind == YF_SEQ ? "an empty sequence" : got);
    }
    return NULL;
}

static void parse_turns(yf_ctx *c, const yf_node *turns, const yf_tols *defaults, bool centreline_given,
                        ta_track *t)
{
    if (!turns || turns->reported)
        return;
    if (turns->kind != YF_SEQ || turns->n_kids == 0) {
        char got[128];
        ta_yf_show(got, sizeof got, turns);
        ta_yf_error(c, turns, "/turns", "must be a non-empty sequence of turns (got %s)",
                    turns->kind == YF_SEQ ? "an empty sequence" : got);
        return;
    }

    /* count first: the limit, and one allocation */
    size_t total = 0;
    for (size_t i = 0; i < turns->n_kids; i++) {
        const yf_node *turn = turns->kids[i];
        const yf_node *s = turn->kind == YF_MAP ? turn_sections(c, turn, "", false) : NULL;
        total += s ? s->n_kids : 0;
    }
    if (total > TA_MAX_SECTIONS) {
        ta_yf_error(c, turns, "/turns", "too many sections (%zu; the limit is %u)", total, TA_MAX_SECTIONS);
        return;
    }
    id_ref *ids = NULL;
    if (total > 0) {
        t->sections = calloc(total, sizeof *t->sections);
        ids = calloc(total, sizeof *ids);
        if (!t->sections || !ids) {
            free(ids);
            c->nomem = true;
            ta_yf_error(c, turns, "/turns", "out of memory");
            return;
        }
    }
    size_t n_ids = 0;
    for (size_t i = 0; i < turns->n_kids; i++) {
        const yf_node *turn = turns->kids[i];
        char tpath[YF_PATH_MAX], spath[YF_PATH_MAX];
        ta_yf_path_index(tpath, "/turns", i);
        if (!ta_yf_check_map(c, turn, tpath, TURN_KEYS, N_OF(TURN_KEYS)))
            continue;
        char *name = NULL;
        ta_yf_field_string(c, turn, tpath, "name", true, &name);
        const yf_node *secs = turn_sections(c, turn, tpath, true);
        ta_yf_path_key(spath, tpath, "sections");
        for (size_t j = 0; secs && j < secs->n_kids; j++) {
            char path[YF_PATH_MAX];
            ta_yf_path_index(path, spath, j);
            ta_section *s = &t->sections[t->n_sections++];
            const yf_node *idn = NULL;
            parse_section(c, secs->kids[j], path, name ? name : "", defaults, s, &idn);
            if (secs->kids[j]->kind == YF_MAP)
                ta_yf_section_station(c, centreline_given, secs->kids[j], path, t, s);
            default_side(t, s);
            if (idn) {
                ids[n_ids] = (id_ref){ s->id, idn, i, j, n_ids };
                n_ids++;
            }
        }
        free(name);
    }
    check_unique_ids(c, ids, n_ids);
    free(ids);
}

static ta_status parse_track(yf_ctx *c, const char *name, const char *buf, size_t len, ta_track *out)
{
    yf_node *root = NULL;
    ta_status st = ta_yf_parse(c, buf, len, &root);
    if (st != TA_OK)
        return st;

    ta_track t;
    memset(&t, 0, sizeof t);
    size_t nl = strlen(name);
    t.file = malloc(nl + 1);
    if (t.file)
        memcpy(t.file, name, nl + 1);
    else
        c->nomem = true;

    if (ta_yf_check_map(c, root, "", TRACK_KEYS, N_OF(TRACK_KEYS))) {
        ta_yf_field_string(c, root, "", "name", true, &t.name);
        if (ta_yf_field_string(c, root, "", "state", false, &t.state) == YF_ABSENT) {
            t.state = calloc(1, 1);
            if (!t.state)
                c->nomem = true;
        }
        parse_sources(c, ta_yf_get(root, "sources"), &t);

        const yf_node *sp = ta_yf_get(root, "speeds");
        if (sp && ta_yf_check_map(c, sp, "/speeds", SPEEDS_KEYS, N_OF(SPEEDS_KEYS))) {
            t.has_design_max = ta_yf_field_number(c, sp, "/speeds", "design_max", &SPEED,
                                                  &t.design_max_mps) == YF_OK;
            t.has_measured_max = ta_yf_field_number(c, sp, "/speeds", "measured_max", &SPEED,
                                                    &t.measured_max_mps) == YF_OK;
        }

        yf_tols defaults;
        ta_yf_tolerances(c, ta_yf_get(root, "default_tolerances"), "/default_tolerances", &defaults);
        ta_yf_tols_store(&defaults, &t.default_tol);   /* a fillet location no section names takes these */
        ta_yf_track_centreline(c, root, &t);
        /* A track with a surface needs no turns: its fillet locations come
         * from the cross-sections (the audit's ta_judged_items_make), the
         * sections only name them.  Without one the sections are the track. */
        const yf_node *turns = ta_yf_get(root, "turns");
        if (turns)
            parse_turns(c, turns, &defaults, ta_yf_get(root, "centreline") != NULL, &t);
        else if (!(t.has_centreline && t.has_surface) && !ta_yf_get(ta_yf_get(root, "centreline"), "cross_sections"))
            ta_yf_error(c, root, "", "missing required key 'turns' (a track without centreline.cross_sections is its "
                                  "sections)");
    }
    ta_yf_free(root);

    if (c->n_errors > 0 || c->nomem) {
        ta_track_free(&t);
        return c->nomem ? TA_ERR_NOMEM : TA_ERR_INPUT;
    }
    *out = t;
    return TA_OK;
}

/* ==== public entry points ============================================================== */

/* parse_track with the untyped signature the shared entry points take */
typedef struct {
    ta_track *track;
    const ta_track_load_options *opt;
} track_job;

static ta_status parse_track_any(yf_ctx *c, const char *name, const char *buf, size_t len, void *out)
{
    track_job *job = out;
    c->profiles_anywhere = job->opt && job->opt->profiles_anywhere;
    return parse_track(c, name, buf, len, job->track);
}

ta_status ta_track_parse_opt(const char *name, const char *buf, size_t len, const ta_track_load_options *opt,
                             ta_track *out, ta_diag_list *diags)
{
    memset(out, 0, sizeof *out);
    track_job job = {out, opt};
    return ta_yf_parse_buffer(name, buf, len, parse_track_any, &job, diags);
}

ta_status ta_track_load_opt(const char *path, const ta_track_load_options *opt, ta_track *out,
                            ta_diag_list *diags)
{
    memset(out, 0, sizeof *out);
    track_job job = {out, opt};
    return ta_yf_parse_path(path, parse_track_any, &job, diags);
}

ta_status ta_track_parse(const char *name, const char *buf, size_t len, ta_track *out, ta_diag_list *diags)
{
    return ta_track_parse_opt(name, buf, len, NULL, out, diags);
}

ta_status ta_track_load(const char *path, ta_track *out, ta_diag_list *diags)
{
    return ta_track_load_opt(path, NULL, out, diags);
}

void ta_track_free(ta_track *t)
{
    if (!t)
        return;
    free(t->file);
    free(t->name);
    free(t->state);
    for (size_t i = 0; i < t->n_sources; i++)
        free(t->sources[i]);
    free(t->sources);
    for (size_t i = 0; i < t->n_sections; i++) {
        free(t->sections[i].id);
        free(t->sections[i].turn);
        ta_profile_free(t->sections[i].profile);
        free(t->sections[i].profile_file);
    }
    free(t->sections);
    ta_yf_centreline_free(t);
    memset(t, 0, sizeof *t);
}
