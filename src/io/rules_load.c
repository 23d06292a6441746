/*
 * rules_load.c - a rules file (rules/NAME.yaml) to a validated ta_rules;
 * the format is in tracks/README.md.
 *
 * A rule set says which speed to test at, which entry angles to try, what counts
 * as contained, and what the fillets must look like.  Every error is reported;
 * on any error nothing is returned.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ta_model.h"
#include "yaml_fields.h"

/* ==== the format ==================================================================== */

static const yf_key RULES_KEYS[] = {
    { "name", true }, { "description", false }, { "speed", true }, { "entry_angle_deg", true },
    { "containment", true }, { "fillets", true }, { "simulation", false }, { "min_tolerances", false },
    { "limits", false }, { "entry_angles", false }, { "ride", false },
};
static const yf_key SPEED_KEYS[] = { { "basis", true }, { "factor", false }, { "design_tolerance", false } };
static const yf_key LIMIT_KEYS[] = { { "max_speed", false }, { "max_g_load", false } };
static const yf_key ANGLE_KEYS[] = { { "min", true }, { "max", true } };
static const yf_key CONTAINMENT_KEYS[] = {
    { "criterion", true }, { "margin", false }, { "com_fraction", false },
};
static const yf_key FILLET_KEYS[] = {
    { "bend_inside_fillets", true }, { "straight_radius", false }, { "straight_radius_tolerance", false },
    { "square_corner_radius", false }, { "profile_coverage_factor", false },
};
static const yf_key SIMULATION_KEYS[] = { { "friction", false } };
static const yf_key RIDE_KEYS[] = {
    { "window_m", false }, { "lateral_offset_m", false }, { "steering_speed_mps", false },
    { "contact_window_m", false }, { "model", false }, { "driver", false }, { "errors", false },
};
static const yf_key DRIVER_KEYS[] = {
    { "lag_s", false }, { "anticipation_s", false }, { "preview_s", false }, { "look_ahead_min_m", false },
    { "yaw_rate_max_rad_s", false }, { "line_floor_margin_m", false }, { "line_top_margin_m", false },
    { "line_min_inclination_deg", false },
};
static const yf_key ERROR_KEYS[] = { { "late_steer_s", false }, { "heading_kick_deg", false }, { "offset_m", false } };
#define N_OF(a) (sizeof(a) / sizeof((a)[0]))

/* index = the enum value */
static const char *const CRITERION_NAMES[] = { "zenith", "none" };
static const char *const BEND_NAMES[] = { "allowed", "prohibited" };
static const char *const ENTRY_NAMES[] = { "stated", "computed" };
static const char *const MODEL_NAMES[] = { "point_mass", "sled" };   /* = ta_ride_model */

static const yf_range FACTOR = { 0.0, 2.0, true, false, "" };
static const yf_range ANGLE = { TA_MIN_ENTRY_ANGLE_DEG, 90.0, false, true, "deg" };
static const yf_range MARGIN = { 0.0, 10.0, false, false, "m" };
static const yf_range COM_FRACTION = { 0.0, 1.0, true, false, "" };
static const yf_range STRAIGHT_RADIUS = { 0.0, 1.0, true, true, "m" };
static const yf_range STRAIGHT_TOL = { 0.0, INFINITY, false, false, "m" };
static const yf_range FRICTION = { 0.0, 0.2, false, false, "" };
static const yf_range SQUARE_CORNER = { 0.0, 0.05, false, false, "m" };
static const yf_range COVERAGE = { 0.0, 10.0, true, false, "" };
static const yf_range DESIGN_TOL = { 0.0, 1.0, false, true, "" };
static const yf_range MAX_SPEED = { 0.0, 100.0, true, false, "m/s" };
static const yf_range MAX_G_LOAD = { 0.0, 20.0, true, false, "" };
/* The ride block's limits (judgements, tracks/README.md): a window of a few
 * curves; an offset of at most 1 m, since a rules file cannot know the track
 * and 1 m is half the floor of the widest bobsleigh floors (about 2 m): a
 * larger "offset" starts the sled on a wall of every track, not off its line
 * on the floor (the audit refuses an offset beyond the floor of the track it
 * rides, ta_audit_check_ride); steering inputs up to 5 m/s, a sideways speed
 * no slider gives a sled on purpose (at 20 m/s a 14 deg heading, beyond the
 * stated envelope's 12 deg); and a contact window shorter than the window the
 * rides start from. */
static const yf_range RIDE_WINDOW = { 0.0, 500.0, true, false, "m" };
static const yf_range RIDE_OFFSET = { 0.0, 1.0, false, false, "m" };
static const yf_range RIDE_STEERING = { 0.0, 5.0, false, false, "m/s" };
static const yf_range RIDE_CONTACT_WINDOW = { 0.0, 100.0, true, false, "m" };
/* The sled's driver and errors (doc/physics.md section 11): ta_ride.h's limits */
static const yf_range DRIVER_LAG = { TA_RIDE_LAG_MIN_S, TA_RIDE_TIME_MAX_S, false, false, "s" };
static const yf_range DRIVER_ANTICIPATION = { 0.0, TA_RIDE_TIME_MAX_S, false, false, "s" };
static const yf_range DRIVER_PREVIEW = { TA_RIDE_PREVIEW_MIN_S, TA_RIDE_TIME_MAX_S, false, false, "s" };
static const yf_range DRIVER_LOOK_AHEAD = { TA_RIDE_LOOK_AHEAD_MIN_M, TA_RIDE_LOOK_AHEAD_MAX_M, false, false, "m" };
static const yf_range DRIVER_YAW_RATE = { 0.0, TA_RIDE_YAW_RATE_MAX_RAD_S, true, false, "rad/s" };
static const yf_range DRIVER_MARGIN = { 0.0, TA_RIDE_MARGIN_MAX_M, false, false, "m" };
static const yf_range DRIVER_INCLINATION = { TA_RIDE_INCLINATION_MIN_DEG, TA_RIDE_INCLINATION_MAX_DEG, false, false,
                                             "deg" };
static const yf_range ERR_LATE_STEER = { -TA_RIDE_TIME_MAX_S, TA_RIDE_TIME_MAX_S, false, false, "s" };
static const yf_range ERR_KICK = { -TA_RIDE_HEADING_ERROR_MAX_DEG, TA_RIDE_HEADING_ERROR_MAX_DEG, false, false, "deg" };
static const yf_range ERR_OFFSET = { -TA_RIDE_OFFSET_MAX_M, TA_RIDE_OFFSET_MAX_M, false, false, "m" };

/* ==== parts ========================================================================== */

static void parse_speed(yf_ctx *c, const yf_node *n, ta_rules *r)
{
    if (!ta_yf_check_map(c, n, "/speed", SPEED_KEYS, N_OF(SPEED_KEYS)))
        return;
    const char *basis_names[TA_SPEED_BASIS_COUNT];
    for (int i = 0; i < TA_SPEED_BASIS_COUNT; i++)
        basis_names[i] = ta_speed_basis_name((ta_speed_basis)i);
    int basis = 0;
    if (ta_yf_field_enum(c, n, "/speed", "basis", basis_names, TA_SPEED_BASIS_COUNT, &basis) == YF_OK)
        r->speed_basis = (ta_speed_basis)basis;
    ta_yf_field_number(c, n, "/speed", "factor", &FACTOR, &r->speed_factor);
    r->has_design_tolerance = ta_yf_field_number(c, n, "/speed", "design_tolerance", &DESIGN_TOL,
                                                 &r->design_tolerance) == YF_OK;
}

/* limits: a maximum speed (MAX_SPEED, m/s) and a maximum load (MAX_G_LOAD, in g), each optional */
static void parse_limits(yf_ctx *c, const yf_node *n, ta_rules *r)
{
    if (!n || !ta_yf_check_map(c, n, "/limits", LIMIT_KEYS, N_OF(LIMIT_KEYS)))
        return;
    r->has_max_speed = ta_yf_field_number(c, n, "/limits", "max_speed", &MAX_SPEED, &r->max_speed_mps) == YF_OK;
    r->has_max_g_load = ta_yf_field_number(c, n, "/limits", "max_g_load", &MAX_G_LOAD, &r->max_g_load) == YF_OK;
}

static void parse_angles(yf_ctx *c, const yf_node *n, ta_rules *r)
{
    if (!ta_yf_check_map(c, n, "/entry_angle_deg", ANGLE_KEYS, N_OF(ANGLE_KEYS)))
        return;
    bool lo = ta_yf_field_number(c, n, "/entry_angle_deg", "min", &ANGLE, &r->angle_min_deg) == YF_OK;
    bool hi = ta_yf_field_number(c, n, "/entry_angle_deg", "max", &ANGLE, &r->angle_max_deg) == YF_OK;
    if (lo && hi && r->angle_min_deg > r->angle_max_deg)
        ta_yf_error(c, ta_yf_get(n, "min"), "/entry_angle_deg/min", "must be <= max %g (got %g)",
                    r->angle_max_deg, r->angle_min_deg);
}

static void parse_containment(yf_ctx *c, const yf_node *n, ta_rules *r)
{
    if (!ta_yf_check_map(c, n, "/containment", CONTAINMENT_KEYS, N_OF(CONTAINMENT_KEYS)))
        return;
    int crit = 0;
    if (ta_yf_field_enum(c, n, "/containment", "criterion", CRITERION_NAMES, N_OF(CRITERION_NAMES),
                         &crit) == YF_OK)
        r->criterion = (ta_criterion)crit;
    ta_yf_field_number(c, n, "/containment", "margin", &MARGIN, &r->margin_m);
    ta_yf_field_number(c, n, "/containment", "com_fraction", &COM_FRACTION, &r->com_fraction);
}

static void parse_fillets(yf_ctx *c, const yf_node *n, ta_rules *r)
{
    if (!ta_yf_check_map(c, n, "/fillets", FILLET_KEYS, N_OF(FILLET_KEYS)))
        return;
    int allowed = 0;
    if (ta_yf_field_enum(c, n, "/fillets", "bend_inside_fillets", BEND_NAMES, N_OF(BEND_NAMES),
                         &allowed) == YF_OK)
        r->bend_fillets_allowed = allowed == 0;
    yf_result rad = ta_yf_field_number(c, n, "/fillets", "straight_radius", &STRAIGHT_RADIUS,
                                          &r->straight_fillet_radius_m);
    r->has_straight_fillet_radius = rad == YF_OK;
    ta_yf_field_number(c, n, "/fillets", "square_corner_radius", &SQUARE_CORNER, &r->square_corner_radius_m);
    ta_yf_field_number(c, n, "/fillets", "profile_coverage_factor", &COVERAGE, &r->profile_coverage_factor);
    yf_result tol = ta_yf_field_number(c, n, "/fillets", "straight_radius_tolerance", &STRAIGHT_TOL,
                                          &r->straight_fillet_tolerance_m);
    const yf_node *tn = ta_yf_get(n, "straight_radius_tolerance");
    if (tol == YF_OK && rad == YF_ABSENT)
        ta_yf_error(c, tn, "/fillets/straight_radius_tolerance",
                    "has no effect without straight_radius; give both or neither");
    else if (tol == YF_OK && rad == YF_OK &&
             r->straight_fillet_tolerance_m >= r->straight_fillet_radius_m)
        ta_yf_error(c, tn, "/fillets/straight_radius_tolerance",
                    "must be >= 0 and smaller than straight_radius %g (got %g)",
                    r->straight_fillet_radius_m, r->straight_fillet_tolerance_m);
}

/* A number or a [min, max] range, each end in r, at parent/key of map. */
static void range_field(yf_ctx *c, const yf_node *map, const char *parent, const char *key, const yf_range *r,
                        ta_param_range *out)
{
    const yf_node *n = ta_yf_get(map, key);
    if (!n || n->reported)
        return;
    char path[YF_PATH_MAX], vpath[YF_PATH_MAX];
    ta_yf_path_key(path, parent, key);
    if (n->kind == YF_SCALAR) {
        double v = 0.0;
        if (ta_yf_field_number(c, map, parent, key, r, &v) == YF_OK)
            out->lo = out->hi = v;
        return;
    }
    if (n->kind != YF_SEQ || n->n_kids != 2) {
        char got[128];
        ta_yf_show(got, sizeof got, n);
        ta_yf_error(c, n, path, "must be a number or a range [min, max] (got %s)",
                 n->kind == YF_SEQ ? "a sequence of another length" : got);
        return;
    }
    double v[2];
    bool ok = true;
    for (size_t i = 0; i < 2; i++) {
        ta_yf_path_index(vpath, path, i);
        if (!ta_yf_number(c, n->kids[i], vpath, &v[i])) {
            ok = false;
        } else if (!ta_yf_in_range(v[i], r)) {
            char range[128], got[YF_SHOW_BUF + 16];
            ta_yf_range_text(range, sizeof range, r);
            ta_yf_show(got, sizeof got, n->kids[i]);
            ta_yf_error(c, n->kids[i], vpath, "must be %s (got %s)", range, got);
            ok = false;
        }
    }
    if (ok && v[0] > v[1]) {
        ta_yf_path_index(vpath, path, 1);
        ta_yf_error(c, n->kids[1], vpath, "the range's max must be >= its min %g (got %g)", v[0], v[1]);
        ok = false;
    }
    if (ok) {
        out->lo = v[0];
        out->hi = v[1];
    }
}

/* ride.model, ride.driver, ride.errors (doc/physics.md section 11) */
static void parse_ride_model(yf_ctx *c, const yf_node *n, ta_ride_rules *ride)
{
    int model = 0;
    if (ta_yf_field_enum(c, n, "/ride", "model", MODEL_NAMES, N_OF(MODEL_NAMES), &model) == YF_OK)
        ride->model = (ta_ride_model)model;
    const yf_node *d = ta_yf_get(n, "driver");
    if (d && ta_yf_check_map(c, d, "/ride/driver", DRIVER_KEYS, N_OF(DRIVER_KEYS))) {
        const char *p = "/ride/driver";
        ta_ride_driver *dr = &ride->driver;
        ta_yf_field_number(c, d, p, "lag_s", &DRIVER_LAG, &dr->lag_s);
        ta_yf_field_number(c, d, p, "anticipation_s", &DRIVER_ANTICIPATION, &dr->anticipation_s);
        ta_yf_field_number(c, d, p, "preview_s", &DRIVER_PREVIEW, &dr->preview_s);
        ta_yf_field_number(c, d, p, "look_ahead_min_m", &DRIVER_LOOK_AHEAD, &dr->look_ahead_min_m);
        ta_yf_field_number(c, d, p, "yaw_rate_max_rad_s", &DRIVER_YAW_RATE, &dr->yaw_rate_max_rad_s);
        ta_yf_field_number(c, d, p, "line_floor_margin_m", &DRIVER_MARGIN, &dr->line_floor_margin_m);
        ta_yf_field_number(c, d, p, "line_top_margin_m", &DRIVER_MARGIN, &dr->line_top_margin_m);
        ta_yf_field_number(c, d, p, "line_min_inclination_deg", &DRIVER_INCLINATION, &dr->line_min_inclination_deg);
    }
    const yf_node *e = ta_yf_get(n, "errors");
    if (e && ta_yf_check_map(c, e, "/ride/errors", ERROR_KEYS, N_OF(ERROR_KEYS))) {
        range_field(c, e, "/ride/errors", "late_steer_s", &ERR_LATE_STEER, &ride->late_steer_s);
        range_field(c, e, "/ride/errors", "heading_kick_deg", &ERR_KICK, &ride->heading_kick_deg);
        range_field(c, e, "/ride/errors", "offset_m", &ERR_OFFSET, &ride->offset_m);
    }
    if ((d || e) && ride->model != TA_RIDE_SLED && !ta_yf_get(n, "model"))
        ta_yf_error(c, d ? d : e, d ? "/ride/driver" : "/ride/errors",
                 "has no effect without model: sled; give model: sled or leave it out");
}

/* entry_angles (stated | computed) and the ride block; the block only means
 * something to computed entry angles, so with stated ones it is an error (as
 * a misspelt key would be), and its window must reach past the contact window. */
static void parse_entry(yf_ctx *c, const yf_node *root, ta_rules *r)
{
    int kind = 0;
    yf_result e = ta_yf_field_enum(c, root, "", "entry_angles", ENTRY_NAMES, N_OF(ENTRY_NAMES), &kind);
    if (e == YF_OK)
        r->entry_angles = kind ? TA_ENTRY_COMPUTED : TA_ENTRY_STATED;
    const yf_node *n = ta_yf_get(root, "ride");
    if (!n)
        return;
    if (!ta_yf_check_map(c, n, "/ride", RIDE_KEYS, N_OF(RIDE_KEYS)))
        return;
    if (r->entry_angles != TA_ENTRY_COMPUTED && e != YF_BAD)
        ta_yf_error(c, n, "/ride", "has no effect without entry_angles: computed; give both or neither");
    ta_ride_rules *ride = &r->ride;
    bool w_ok = ta_yf_field_number(c, n, "/ride", "window_m", &RIDE_WINDOW, &ride->window_m) != YF_BAD;
    ta_yf_field_number(c, n, "/ride", "lateral_offset_m", &RIDE_OFFSET, &ride->lateral_offset_m);
    ta_yf_field_number(c, n, "/ride", "steering_speed_mps", &RIDE_STEERING, &ride->steering_speed_mps);
    bool cw_ok = ta_yf_field_number(c, n, "/ride", "contact_window_m", &RIDE_CONTACT_WINDOW,
                                 &ride->contact_window_m) != YF_BAD;
    if (w_ok && cw_ok && !(ride->window_m > ride->contact_window_m)) {
        const yf_node *at = ta_yf_get(n, "window_m") ? ta_yf_get(n, "window_m") : ta_yf_get(n, "contact_window_m");
        ta_yf_error(c, at, ta_yf_get(n, "window_m") ? "/ride/window_m" : "/ride/contact_window_m",
                 "window_m (%g m) must be larger than contact_window_m (%g m): the rides start before the "
                 "contacts that count", ride->window_m, ride->contact_window_m);
    }
    parse_ride_model(c, n, ride);
}

static ta_status parse_rules(yf_ctx *c, const char *name, const char *buf, size_t len, ta_rules *out)
{
    yf_node *root = NULL;
    ta_status st = ta_yf_parse(c, buf, len, &root);
    if (st != TA_OK)
        return st;

    ta_rules r;
    memset(&r, 0, sizeof r);
    r.speed_factor = 1.0;
    r.com_fraction = 1.0;
    r.profile_coverage_factor = TA_PROFILE_COVERAGE_DEFAULT;
    r.entry_angles = TA_ENTRY_STATED;
    ta_ride_rules_defaults(&r.ride);
    ta_ride_rules_model_defaults(&r.ride);
    size_t nl = strlen(name);
    r.file = malloc(nl + 1);
    if (r.file)
        memcpy(r.file, name, nl + 1);
    else
        c->nomem = true;

    if (ta_yf_check_map(c, root, "", RULES_KEYS, N_OF(RULES_KEYS))) {
        ta_yf_field_string(c, root, "", "name", true, &r.name);
        if (ta_yf_field_string(c, root, "", "description", false, &r.description) == YF_ABSENT) {
            r.description = calloc(1, 1);
            if (!r.description)
                c->nomem = true;
        }
        parse_speed(c, ta_yf_get(root, "speed"), &r);
        parse_angles(c, ta_yf_get(root, "entry_angle_deg"), &r);
        parse_containment(c, ta_yf_get(root, "containment"), &r);
        parse_fillets(c, ta_yf_get(root, "fillets"), &r);
        parse_limits(c, ta_yf_get(root, "limits"), &r);
        parse_entry(c, root, &r);
        const yf_node *sim = ta_yf_get(root, "simulation");
        if (sim && ta_yf_check_map(c, sim, "/simulation", SIMULATION_KEYS, N_OF(SIMULATION_KEYS)))
            ta_yf_field_number(c, sim, "/simulation", "friction", &FRICTION, &r.friction_coeff);
        yf_tols mt;
        ta_yf_tolerances(c, ta_yf_get(root, "min_tolerances"), "/min_tolerances", &mt);
        ta_yf_tols_store(&mt, &r.min_tol);
    }
    ta_yf_free(root);

    if (c->n_errors > 0 || c->nomem) {
        ta_rules_free(&r);
        return c->nomem ? TA_ERR_NOMEM : TA_ERR_INPUT;
    }
    *out = r;
    return TA_OK;
}

/* ==== public entry points ============================================================== */

/* parse_rules with the untyped signature the shared entry points take */
static ta_status parse_rules_any(yf_ctx *c, const char *name, const char *buf, size_t len, void *out)
{
    return parse_rules(c, name, buf, len, out);
}

ta_status ta_rules_parse(const char *name, const char *buf, size_t len, ta_rules *out, ta_diag_list *diags)
{
    memset(out, 0, sizeof *out);
    return ta_yf_parse_buffer(name, buf, len, parse_rules_any, out, diags);
}

ta_status ta_rules_load(const char *path, ta_rules *out, ta_diag_list *diags)
{
    memset(out, 0, sizeof *out);
    return ta_yf_parse_path(path, parse_rules_any, out, diags);
}

void ta_rules_free(ta_rules *r)
{
    if (!r)
        return;
    free(r->file);
    free(r->name);
    free(r->description);
    memset(r, 0, sizeof *r);
}

bool ta_is_rules_document(const char *buf, size_t len)
{
    /* The parsed document decides, whatever its style (block or flow): a
     * top-level key that only rule sets have, and none that only tracks have. */
    static const char *const RULES_ONLY[] = {"speed", "entry_angle_deg", "containment", "fillets", "simulation",
                                             "min_tolerances", "entry_angles", "ride"};
    static const char *const TRACK_ONLY[] = {"turns", "speeds", "default_tolerances", "state", "sources"};
    ta_diag_list quiet;
    ta_diag_init(&quiet);
    yf_ctx c;
    ta_yf_ctx_init(&c, "", &quiet);
    yf_node *root = NULL;
    bool rules = false;
    if (ta_yf_parse(&c, buf, len, &root) == TA_OK && root) {
        for (size_t i = 0; i < N_OF(RULES_ONLY); i++)
            rules |= ta_yf_get(root, RULES_ONLY[i]) != NULL;
        for (size_t i = 0; i < N_OF(TRACK_ONLY); i++)
            rules &= ta_yf_get(root, TRACK_ONLY[i]) == NULL;
    }
    ta_yf_free(root);
    ta_yf_ctx_finish(&c);
    ta_diag_free(&quiet);
    return rules;
}
