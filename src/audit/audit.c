/*
 * audit.c - per-section verdicts.  See ta_audit.h for the procedure.
 */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#include <pthread.h>

#include "ta_audit.h"
#include "ta_search.h"

#define DEG2RAD (M_PI / 180.0)

static const struct {
    ta_flag flag;
    const char *name;
    const char *advice;
} FLAGS[TA_FLAG_COUNT] = {
    {TA_FLAG_NOT_CONTAINED, "NOT_CONTAINED",
     "raise the exit wall to at least the required height, or remove the launching fillet"},
    {TA_FLAG_REMOVE_INSIDE_FILLET, "REMOVE_INSIDE_FILLET",
     "remove the inside-wall fillet: square off the corner between floor and inside wall"},
    {TA_FLAG_FILLET_RADIUS_NONCOMPLIANT, "FILLET_RADIUS_NONCOMPLIANT",
     "rebuild the fillet to the radius the rules require in straights"},
    {TA_FLAG_SQUARE_CORNER, "SQUARE_CORNER",
     "no launch; check the wall padding for the lateral impact speed shown"},
    {TA_FLAG_NO_CONTAINMENT_CRITERION, "NO_CONTAINMENT_CRITERION",
     "these rules do not check containment: the zenith height is shown for information only"},
    {TA_FLAG_FAILS_WITHIN_TOLERANCE, "FAILS_WITHIN_TOLERANCE",
     "contained at the nominal values only: survey the section or design for the worst case shown"},
    {TA_FLAG_SPEED_LIMIT_EXCEEDED, "SPEED_LIMIT_EXCEEDED",
     "the track is faster than the rules allow: reduce the drop or add braking sections, then predict again"},
    {TA_FLAG_G_LOAD_EXCEEDED, "G_LOAD_EXCEEDED",
     "a curve loads the slider beyond the rules' limit: open its radius or slow the track before it"},
    {TA_FLAG_DESIGN_SPEED_BELOW_PREDICTED, "DESIGN_SPEED_BELOW_PREDICTED",
     "the design speed is below the prediction: audit at the predicted speed (speed.basis: predicted_max)"},
    {TA_FLAG_PARTICLE_UPPER_BOUND, "PARTICLE_UPPER_BOUND",
     "the fillet is smaller than the few centimetres at which the particle model predicts: its zenith height "
     "is an upper bound, not a prediction; a square corner (r = 0) launches nothing, and the truth lies between"},
    {TA_FLAG_NOT_REACHED, "NOT_REACHED",
     "no ride of the envelope meets this wall here, so nothing is launched from it; audit it again when the "
     "curves before it change"},
    {TA_FLAG_BANK_OVERTOPPED, "BANK_OVERTOPPED",
     "a ride goes over a wall: raise the wall where shown, or open the curve's radius or bank so that the line "
     "stays lower"},
    {TA_FLAG_AIRBORNE, "AIRBORNE",
     "a ride leaves the ice: smooth the bank or the grade where shown so that the surface does not drop away "
     "under the sled"},
    {TA_FLAG_LIFT_OFF, "LIFT_OFF",
     "the sled leaves the ice on a crest: round the crest (a longer vertical curve) or slow the track before it"},
};

const char *ta_flag_name(ta_flag f)
{
    for (int i = 0; i < TA_FLAG_COUNT; i++)
        if (FLAGS[i].flag == f)
            return FLAGS[i].name;
    return "UNKNOWN";
}

const char *ta_flag_advice(ta_flag f)
{
    for (int i = 0; i < TA_FLAG_COUNT; i++)
        if (FLAGS[i].flag == f)
            return FLAGS[i].advice;
    return "";
}

void ta_audit_options_defaults(ta_audit_options *o)
{
    memset(o, 0, sizeof *o);
    o->speed_scale = 1.0;
    o->sensitivity = true;
    o->threads = 1;
}

bool ta_section_is_square_corner(const ta_section *s, const ta_rules *r)
{
    return s->fillet_radius_m <= r->square_corner_radius_m;
}

const ta_shape *ta_section_shape(const ta_section *s, const void **data, double *params)
{
    params[TA_PARAM_TURN_RADIUS] = s->turn_radius_m;
    params[TA_PARAM_FILLET_RADIUS] = s->fillet_radius_m; /* a profile's: the fitted radius, scale 1 */
    params[TA_PARAM_SLOPE] = s->slope_rad;
    if (s->profile) {
        *data = ta_profile_curve(s->profile);
        params[TA_PARAM_ENTRY_POINT] = 0.0; /* O where the profile puts it; the box covers its band */
        return &ta_shape_swept;
    }
    *data = NULL;
    return &ta_shape_quarter_circle;
}

double ta_section_measured_fillet_tolerance(const ta_section *s, const ta_rules *r)
{
    if (!s->profile)
        return 0.0;
    return r->profile_coverage_factor * ta_profile_get_fit(s->profile)->fillet_radius_stderr_m;
}

void ta_section_tolerances(const ta_section *s, const ta_rules *r, ta_tolerances *out)
{
    out->turn_radius_m = fmax(s->tol.turn_radius_m, r->min_tol.turn_radius_m);
    out->fillet_radius_m = fmax(fmax(s->tol.fillet_radius_m, r->min_tol.fillet_radius_m),
                                ta_section_measured_fillet_tolerance(s, r));
    out->slope_rad = fmax(s->tol.slope_rad, r->min_tol.slope_rad);
    out->exit_wall_height_m = fmax(s->tol.exit_wall_height_m, r->min_tol.exit_wall_height_m);
    out->speed_mps = fmax(s->tol.speed_mps, r->min_tol.speed_mps);
    /* a measured profile's entry point O: the band where its toe may lie */
    out->entry_point_m = s->profile ? ta_profile_entry_band_m(s->profile) : 0.0;
}

void ta_audit_section_input(const ta_section *s, const ta_rules *r, double speed_mps, ta_sim_input *in)
{
    ta_sim_input_defaults(in);
    const void *data;
    double p[TA_SHAPE_MAX_PARAMS];
    const ta_shape *shape = ta_section_shape(s, &data, p);
    /* the loader has checked the parameters against the shape's domain */
    (void)ta_surface_build(shape, data, p, &in->surface, NULL, 0);
    in->speed_mps = speed_mps;
    in->friction_coeff = r->friction_coeff;
    in->com_fraction = r->com_fraction;
    in->entry_angle_rad = r->angle_min_deg * DEG2RAD;
}

/* The speed the rules ask for at this section, or a diagnostic.  prediction is the
 * track's speed prediction (NULL when it has no centreline). */
static ta_status section_speed(const ta_track *t, const ta_section *s, const ta_rules *r,
                               const ta_speed_prediction *prediction, double *speed, ta_diag_list *diags)
{
    switch (r->speed_basis) {
    case TA_SPEED_PREDICTED_MAX:
    case TA_SPEED_PREDICTED_LOCAL:
        if (ta_predicted_basis_speed(t, s, r, prediction, speed, diags) != TA_OK)
            return TA_ERR_INPUT;
        break;
    case TA_SPEED_MEASURED_MAX:
        if (!t->has_measured_max) {
            ta_diag_add(diags, t->file, 0, 0, "/speeds/measured_max",
                        "missing: rules '%s' (%s) take the speed from speeds.measured_max", r->name, r->file);
            return TA_ERR_INPUT;
        }
        *speed = t->measured_max_mps;
        break;
    case TA_SPEED_DESIGN_MAX:
        if (!t->has_design_max) {
            ta_diag_add(diags, t->file, 0, 0, "/speeds/design_max",
                        "missing: rules '%s' (%s) take the speed from speeds.design_max", r->name, r->file);
            return TA_ERR_INPUT;
        }
        *speed = t->design_max_mps;
        break;
    case TA_SPEED_SECTION:
        if (!s->has_speed) {
            ta_diag_add(diags, t->file, s->line, s->col, "", "section '%s' has no speed: rules '%s' (%s) "
                        "take the speed from each section", s->id, r->name, r->file);
            return TA_ERR_INPUT;
        }
        *speed = s->speed_mps;
        break;
    }
    *speed *= r->speed_factor;
    return TA_OK;
}

/* Height of the ballistic flight above the floor once it has covered a
 * horizontal distance d from the release point: the flight path judged at the
 * wall rather than at its zenith.  Gravity normal to the floor is g cos(beta). */
static bool height_at_distance(const ta_sim_result *r, double slope_rad, double d, double *height)
{
    double vn = r->com_vertical_speed_mps;
    double vh = sqrt(fmax(r->release_speed_mps * r->release_speed_mps -
                          r->launch_vertical_speed_mps * r->launch_vertical_speed_mps, 0.0));
    if (vh <= 0.0)
        return false;
    double t = d / vh, g = TA_GRAVITY_MPS2 * cos(slope_rad);
    /* 0: the flight is back on the floor before the wall */
    *height = fmax(r->release_height_m + vn * t - 0.5 * g * t * t, 0.0);
    return true;
}

/* The fillet policy (step 5) and the verdict. */
static void fillet_policy(const ta_section *s, const ta_rules *r, bool square, ta_finding *f)
{
    if (!square && s->fillet_radius_m < TA_PARTICLE_MIN_RADIUS_M && !(f->flags & TA_FLAG_NOT_REACHED))
        f->flags |= TA_FLAG_PARTICLE_UPPER_BOUND;
    if (!square && s->in_bend && !r->bend_fillets_allowed)
        f->flags |= TA_FLAG_REMOVE_INSIDE_FILLET;
    if (!s->in_bend && r->has_straight_fillet_radius &&
        fabs(s->fillet_radius_m - r->straight_fillet_radius_m) > r->straight_fillet_tolerance_m + 1e-12)
        f->flags |= TA_FLAG_FILLET_RADIUS_NONCOMPLIANT;

    const unsigned failing = TA_FLAG_NOT_CONTAINED | TA_FLAG_REMOVE_INSIDE_FILLET | TA_FLAG_FILLET_RADIUS_NONCOMPLIANT;
    f->pass = (f->flags & failing) == 0;
}

/* The worst computed angle as the fillet check takes it: at least
 * TA_MIN_ENTRY_ANGLE_DEG (a graze below it is simulated there, which can only
 * raise the zenith), and below 90 deg (the ride's contacts move forwards). */
static ta_status computed_angle(const ta_track *t, const ta_section *s, const ta_ride_envelope *e, double *angle_deg,
                                ta_diag_list *diags)
{
    double a = e->worst_angle_deg;
    if (!(isfinite(a) && a > 0.0 && a < 90.0 && isfinite(e->speed_mps) && e->speed_mps > 0.0 &&
          e->speed_mps <= TA_MAX_SPEED_MPS)) {
        ta_diag_add(diags, t->file, s->line, s->col, "",
                    "section '%s': the entry envelope gave a contact the fillet check cannot take (%g deg at %g "
                    "m/s; it needs (0, 90) deg and (0, %g] m/s)", s->id, a, e->speed_mps, TA_MAX_SPEED_MPS);
        return TA_ERR_NUMERIC;
    }
    *angle_deg = a < TA_MIN_ENTRY_ANGLE_DEG ? TA_MIN_ENTRY_ANGLE_DEG : a;
    return TA_OK;
}

/* A section whose wall no ride of its envelope meets (computed entry): nothing
 * meets the fillet, so nothing is launched and containment is not at issue;
 * the fillet policy still applies (it is a rule about the ice, not about the
 * line).  The critical angle at the rules' basis speed is computed for
 * information: how far the design is from a launch should the line change. */
static ta_status not_reached(ta_sim *sim, const ta_track *t, const ta_section *s, const ta_rules *r, double speed,
                             bool square, ta_finding *f, ta_diag_list *diags)
{
    f->flags |= TA_FLAG_NOT_REACHED;
    f->speed_mps = speed;
    f->worst_angle_deg = 0.0;
    f->critical_search_max_deg = ta_critical_search_max_deg(r->angle_max_deg);
    if (square) {
        f->flags |= TA_FLAG_SQUARE_CORNER;
    } else {
        ta_sim_input in;
        ta_audit_section_input(s, r, speed, &in);
        char msg[512];
        ta_critical c;
        ta_status st = ta_critical_angle(sim, &in, s->exit_wall_height_m - r->margin_m, f->critical_search_max_deg,
                                         &c, msg, sizeof msg);
        if (st != TA_OK) {
            ta_diag_add(diags, t->file, s->line, s->col, "", "section '%s' at %.4g m/s: %s", s->id, speed, msg);
            return st;
        }
        f->simulations += c.simulations;
        f->has_critical = c.found;
        f->critical_angle_deg = c.found ? c.angle_deg : 0.0;
    }
    f->nominal_required_wall_height_m = r->margin_m;
    f->required_wall_height_m = r->margin_m;
    f->containment_margin_m = s->exit_wall_height_m - r->margin_m;
    if (r->criterion == TA_CRITERION_NONE)
        f->flags |= TA_FLAG_NO_CONTAINMENT_CRITERION;
    fillet_policy(s, r, square, f);
    return TA_OK;
}

/* What a contact of a computed entry is worth: h_z + margin - h_w, the
 * contact simulated at its own speed and at the geometry of its station (the
 * surface's, for a location of it; the declared section's otherwise; a square
 * corner launches nothing: margin - h_w).  The envelope search maximises it
 * (contact_judge), and judge_contacts keeps the largest.  g: the geometry. */
typedef struct {
    ta_sim *sim;
    const ta_track *t;
    const ta_section *s;
    const ta_rules *r;
    const ta_audit_options *opts;
    ta_finding *f;              /* its simulations counted */
} judge_ctx;

static void contact_geometry(const judge_ctx *j, const ta_envelope_contact *c, ta_section *g)
{
    const ta_section *s = j->s;
    *g = *s;
    if (s->derived) {
        double declared_radius = s->fillet_radius_m;
        ta_location_geometry_at(j->t, s->side, c->station_m, g);
        if (s->profile)
            g->fillet_radius_m = declared_radius;   /* the survey: the fillet as built */
    }
}

static ta_status contact_value(judge_ctx *j, const ta_envelope_contact *c, double *value, ta_section *g, char *msg,
                               size_t msg_len)
{
    const ta_rules *r = j->r;
    const double max_speed = j->opts->sensitivity ? TA_SENS_MAX_SPEED_MPS : TA_MAX_SPEED_MPS;
    contact_geometry(j, c, g);
    double speed = c->speed_mps * r->speed_factor * j->opts->speed_scale;
    double a = c->entry_angle_deg;
    if (!(isfinite(a) && a > 0.0 && a < 90.0 && speed > 0.0 && speed <= max_speed))
        return ta_fail(msg, msg_len, TA_ERR_NUMERIC, "the entry envelope gave a contact the fillet check cannot take "
                       "(%g deg at %g m/s at station %g m; it needs (0, 90) deg and (0, %g] m/s)", a, speed,
                       c->station_m, max_speed);
    if (a < TA_MIN_ENTRY_ANGLE_DEG)
        a = TA_MIN_ENTRY_ANGLE_DEG;
    *value = -g->exit_wall_height_m + r->margin_m;
    if (ta_section_is_square_corner(g, r))
        return TA_OK;
    ta_sim_input in;
    ta_audit_section_input(g, r, speed, &in);
    ta_sim_result res;
    ta_status st = ta_zenith_at(j->sim, &in, a, &res);
    j->f->simulations++;
    if (st != TA_OK)
        return ta_fail(msg, msg_len, st, "the contact at station %g m (%g deg, %g m/s): the simulation failed",
                       c->station_m, a, speed);
    *value += res.zenith_height_m;
    return TA_OK;
}

static ta_status contact_judge(void *ctx, const ta_envelope_contact *c, double *value, char *msg, size_t msg_len)
{
    ta_section g;
    return contact_value(ctx, c, value, &g, msg, msg_len);
}

/* The judged search's stop (envelope.c): a rise of h_z + margin - h_w below
 * 1 mm at the pattern search's finest step.  The angle search's 0.01 deg is
 * 0.5-2 mm of h_z at the bundled tracks' 25-37 m/s and 3-20 deg (dh_z/dgamma
 * about v^2 sin(2 gamma) / 2 g), so this is no coarser. */
#define JUDGE_CONVERGED_M 0.001

/* The contact of a computed entry judged worst: the largest h_z + margin -
 * h_w (contact_value; the value the judged search kept with each contact,
 * bit for bit what contact_value gives).  Sets s's geometry and f->entry's
 * contact to it, and f->entry.worst_value_m. */
static ta_status judge_contacts(judge_ctx *j, ta_section *s, ta_diag_list *diags)
{
    ta_finding *f = j->f;
    ta_ride_envelope *e = &f->entry;
    double best = -INFINITY;
    size_t best_i = 0;
    ta_section best_geom = *s;
    for (size_t i = 0; i < e->n_contacts; i++) {
        const ta_envelope_contact *c = &e->contacts[i];
        ta_section g;
        double value;
        char msg[512];
        ta_status st = TA_OK;
        if (e->judged && isfinite(c->value)) {
            contact_geometry(j, c, &g);
            value = c->value;
        } else {
            st = contact_value(j, c, &value, &g, msg, sizeof msg);
        }
        if (st != TA_OK) {
            ta_diag_add(diags, j->t->file, s->line, s->col, "", "section '%s': %s", s->id, msg);
            return st;
        }
        /* the larger value; at a tie the larger angle (the fillet check then searches no less) */
        if (value > best || (value == best && c->entry_angle_deg > e->contacts[best_i].entry_angle_deg)) {
            best = value;
            best_i = i;
            best_geom = g;
        }
    }
    ta_ride_envelope_take(e, &e->contacts[best_i]);
    e->worst_value_m = best;
    best_geom.in_bend = s->in_bend;   /* the fillet policy: the location's (ta_judged_items_make) */
    *s = best_geom;
    return TA_OK;
}

ta_status ta_audit_contact_value(ta_sim *sim, const ta_track *t, const ta_section *s, const ta_rules *r,
                                 const ta_audit_options *opts, const ta_envelope_contact *c, double *value_m,
                                 char *msg, size_t msg_len)
{
    ta_finding f;
    memset(&f, 0, sizeof f);
    judge_ctx jc = { .sim = sim, .t = t, .s = s, .r = r, .opts = opts, .f = &f };
    ta_section g;
    return contact_value(&jc, c, value_m, &g, msg, msg_len);
}

/* The computed entry of section s into f->entry: its envelope searched by the
 * audit's judge, the contacts judged and freed (the worst is kept); s takes
 * the geometry at the worst contact. */
static ta_status computed_entry(ta_sim *sim, const ta_track *t, const ta_ride_nominal *nominal, ta_section *s,
                                const ta_rules *r, const ta_audit_options *opts, ta_finding *f, ta_diag_list *diags)
{
    char msg[512];
    judge_ctx jc = { .sim = sim, .t = t, .s = s, .r = r, .opts = opts, .f = f };
    const ta_contact_judge judge = { .fn = contact_judge, .ctx = &jc, .converged = JUDGE_CONVERGED_M };
    ta_status st = ta_audit_entry_envelope(t, nominal, s, r, &judge, &f->entry, msg, sizeof msg);
    if (st != TA_OK) {
        ta_diag_add(diags, t->file, s->line, s->col, "", "section '%s' at stations %g-%g m: the entry envelope: %s",
                    s->id, s->station_from_m, s->station_to_m, msg);
        return st;
    }
    if (f->entry.reached)
        st = judge_contacts(&jc, s, diags);
    ta_ride_envelope_free(&f->entry);   /* the contacts are judged: the worst is kept */
    return st;
}

ta_status ta_audit_judged_envelope(ta_sim *sim, const ta_track *t, const ta_ride_nominal *nominal,
                                   const ta_section *s, const ta_rules *r, const ta_audit_options *opts,
                                   ta_ride_envelope *out, ta_diag_list *diags)
{
    ta_finding f;
    memset(&f, 0, sizeof f);
    ta_section g = *s;
    ta_status st = computed_entry(sim, t, nominal, &g, r, opts, &f, diags);
    *out = f.entry;
    return st;
}

static ta_status audit_section(ta_sim *sim, const ta_track *t, const ta_ride_nominal *nominal, ta_section *s,
                               const ta_rules *r, const ta_audit_options *opts, double speed, ta_finding *f,
                               ta_diag_list *diags)
{
    memset(f, 0, sizeof *f);
    f->section = s;

    /* The computed entry: the section is simulated at its worst contact's
     * angle and speed, or not at all when no ride reaches its wall. */
    if (r->entry_angles == TA_ENTRY_COMPUTED && s->has_station) {
        ta_status st = computed_entry(sim, t, nominal, s, r, opts, f, diags);
        if (st != TA_OK)
            return st;
        f->has_computed_entry = true;
        f->entry_side = s->side;
    }
    f->exit_wall_height_m = s->exit_wall_height_m;
    f->angle_lo_deg = r->angle_min_deg;
    f->angle_hi_deg = r->angle_max_deg;
    ta_section_tolerances(s, r, &f->tol);
    const bool square = ta_section_is_square_corner(s, r);
    if (f->has_computed_entry) {
        if (!f->entry.reached) {
            ta_status st = not_reached(sim, t, s, r, speed, square, f, diags);
            if (st == TA_OK && f->has_critical && nominal) {
                /* how far from being reached: the reach margin (issue 24) */
                char msg[512];
                st = ta_audit_reach_margin(t, nominal, s, r, f->critical_angle_deg, &f->entry, msg, sizeof msg);
                if (st != TA_OK)
                    ta_diag_add(diags, t->file, s->line, s->col, "", "section '%s': the reach margin: %s", s->id, msg);
            }
            return st;
        }
        ta_status cst = computed_angle(t, s, &f->entry, &f->angle_lo_deg, diags);
        if (cst != TA_OK)
            return cst;
        f->angle_hi_deg = f->angle_lo_deg;
        speed = f->entry.speed_mps * r->speed_factor * opts->speed_scale;
    }
    f->speed_mps = speed;
    double s_lat = speed * sin(f->angle_hi_deg * DEG2RAD);
    f->lateral_impact_speed_mps = s_lat;
    f->impact_fall_height_m = s_lat * s_lat / (2.0 * TA_GRAVITY_MPS2);
    f->worst_angle_deg = f->angle_hi_deg;
    /* The critical-angle search reaches at least to the envelope's top: a
     * section that fails inside the envelope has a critical angle there. */
    f->critical_search_max_deg = ta_critical_search_max_deg(f->angle_hi_deg);

    if (square) {
        f->flags |= TA_FLAG_SQUARE_CORNER;
    } else {
        ta_sim_input in;
        ta_audit_section_input(s, r, speed, &in);

        char msg[512];
        ta_worst w;
        ta_critical c;
        ta_status st = ta_angle_searches(sim, &in, f->angle_lo_deg, f->angle_hi_deg,
                                         s->exit_wall_height_m - r->margin_m, f->critical_search_max_deg, &w, &c,
                                         msg, sizeof msg);
        if (st == TA_OK) {
            f->worst = w.at_worst;
            f->worst_angle_deg = w.angle_deg;
            f->worst_zenith_height_m = w.at_worst.zenith_height_m;
            f->simulations += w.simulations + c.simulations;
            f->has_critical = c.found;
            f->critical_angle_deg = c.found ? c.angle_deg : 0.0;
            /* a measured profile whose toe the survey does not place to what
             * h_z needs at the worst angle is refused (issue 25: within 3 %
             * or refused with a reason; doc/physics.md section 8) */
            if (s->profile) {
                ta_sim_input at = in;
                at.entry_angle_rad = f->worst_angle_deg * DEG2RAD;
                int checked = 0;
                st = ta_entry_check(sim, &at, s->profile, f->worst_zenith_height_m, &checked, msg, sizeof msg);
                f->simulations += checked;
            }
        }
        if (st == TA_OK) {
            ta_params nominal = {f->worst_angle_deg, speed, s->exit_wall_height_m, {0}};
            st = ta_worst_case_search(sim, &in, &nominal, &f->tol, f->angle_lo_deg, f->angle_hi_deg, r->margin_m,
                                      &f->worst_case, msg, sizeof msg);
            f->simulations += f->worst_case.simulations;
        }
        if (st == TA_OK && opts->sensitivity) {
            in.entry_angle_rad = f->worst_angle_deg * DEG2RAD;
            st = ta_sensitivity_at(sim, &in, s->exit_wall_height_m - r->margin_m, &c, &f->sensitivity, msg,
                                   sizeof msg);
            f->has_sensitivity = st == TA_OK;
            f->simulations += f->sensitivity.simulations;
        }
        if (st != TA_OK) {
            ta_diag_add(diags, t->file, s->line, s->col, "", "section '%s' at %.4g m/s: %s", s->id, speed, msg);
            return st;
        }
    }

    if (s->has_exit_wall_distance && f->worst.event != TA_EVENT_RETURNED_TO_FLOOR &&
        !(f->flags & TA_FLAG_SQUARE_CORNER))
        f->has_height_at_exit_wall = height_at_distance(&f->worst, s->slope_rad, s->exit_wall_distance_m,
                                                        &f->height_at_exit_wall_m);
    /* The requirement is the figure the verdict uses: over the tolerance box
     * (its lowest wall is h_w - tol, so the nominal wall must exceed the box's
     * h_z + margin + tol) when there is one, else the nominal h_z + margin.  A
     * square corner launches nothing (h_z = 0) but still needs margin < h_w. */
    f->nominal_required_wall_height_m = f->worst_zenith_height_m + r->margin_m;
    f->required_wall_height_m = f->nominal_required_wall_height_m;
    if (f->worst_case.computed)
        f->required_wall_height_m = fmax(f->required_wall_height_m,
                                         s->exit_wall_height_m - f->worst_case.margin_m);
    f->containment_margin_m = s->exit_wall_height_m - f->required_wall_height_m;
    /* Reaching the wall top is not containment (margin <= 0 fails). */
    if (r->criterion == TA_CRITERION_NONE) {
        f->flags |= TA_FLAG_NO_CONTAINMENT_CRITERION;
    } else {
        bool nominal_fails = s->exit_wall_height_m - f->nominal_required_wall_height_m <= 0.0;
        bool box_fails = f->worst_case.computed && f->worst_case.margin_m <= 0.0;
        if (nominal_fails || box_fails)
            f->flags |= TA_FLAG_NOT_CONTAINED;
        if (box_fails && !nominal_fails)
            f->flags |= TA_FLAG_FAILS_WITHIN_TOLERANCE;
    }

    fillet_policy(s, r, square, f);
    return TA_OK;
}

/* ------------------------------------------------- sections, in parallel */

/* Workers take the next section from a shared counter.  Each has its own
 * simulator (CVODE instance) and diagnostics; sections are independent, so
 * the findings are the same whatever the number of threads or the order.  On
 * a failure the workers stop, and the failure of the lowest-numbered section
 * among those that failed is reported. */
typedef struct {
    const ta_track *track;
    const ta_rules *rules;
    const ta_audit_options *opts;
    ta_track_audit *out;
    pthread_mutex_t lock;
    size_t next, done;
    size_t failed_at;         /* lowest failing section, n_sections if none */
    ta_status failed_status;
    ta_diag_list failed_diags;
} section_queue;

typedef struct {
    section_queue *q;
    ta_sim *sim;
    ta_status status;         /* of creating the simulator */
} worker;

static int take(section_queue *q, size_t *i)
{
    pthread_mutex_lock(&q->lock);
    int ok = q->next < q->out->judged.n && q->failed_at == q->out->judged.n;
    if (ok)
        *i = q->next++;
    pthread_mutex_unlock(&q->lock);
    return ok;
}

static void *work(void *arg)
{
    worker *w = arg;
    section_queue *q = w->q;
    size_t i;
    while (take(q, &i)) {
        ta_diag_list d;
        ta_diag_init(&d);
        ta_finding *f = &q->out->findings[i];
        ta_status st = audit_section(w->sim, q->track, q->out->ride_nominal, &q->out->judged.items[i], q->rules, q->opts,
                                     f->speed_mps, f, &d);
        pthread_mutex_lock(&q->lock);
        if (st != TA_OK && i < q->failed_at) {
            ta_diag_free(&q->failed_diags);
            q->failed_diags = d;
            ta_diag_init(&d);
            q->failed_at = i;
            q->failed_status = st;
        }
        q->done++;
        if (st == TA_OK && q->opts->progress)
            q->opts->progress(q->done, q->out->judged.n, q->opts->progress_ctx);
        pthread_mutex_unlock(&q->lock);
        ta_diag_free(&d);
    }
    return NULL;
}

enum { MAX_THREADS = 64 };

static ta_status audit_sections(ta_sim *sim, const ta_track *track, const ta_rules *rules,
                                const ta_audit_options *opts, ta_track_audit *out, ta_diag_list *diags)
{
    section_queue q;
    memset(&q, 0, sizeof q);
    q.track = track;
    q.rules = rules;
    q.opts = opts;
    q.out = out;
    q.failed_at = out->judged.n;
    q.failed_status = TA_OK;
    ta_diag_init(&q.failed_diags);
    if (pthread_mutex_init(&q.lock, NULL) != 0) {
        ta_diag_add(diags, track->file, 0, 0, "", "cannot create a mutex for the audit threads");
        return TA_ERR_NOMEM;
    }
    int n = opts->threads < 1 ? 1 : opts->threads > MAX_THREADS ? MAX_THREADS : opts->threads;
    if ((size_t)n > out->judged.n)
        n = out->judged.n ? (int)out->judged.n : 1;
    worker workers[MAX_THREADS];
    pthread_t threads[MAX_THREADS];
    int started = 0;
    ta_status st = TA_OK;
    for (int k = 0; k < n; k++) {
        workers[k].q = &q;
        workers[k].status = TA_OK;
        workers[k].sim = sim;
        if (k == 0)
            continue; /* the caller's thread, with the caller's simulator */
        char msg[256];
        st = ta_sim_create(ta_sim_get_settings(sim), &workers[k].sim, msg, sizeof msg);
        if (st != TA_OK) {
            ta_diag_add(diags, track->file, 0, 0, "", "%s", msg);
            break;
        }
        if (pthread_create(&threads[k], NULL, work, &workers[k]) != 0) {
            ta_sim_free(workers[k].sim);
            break; /* fewer threads: still correct */
        }
        started = k;
    }
    if (st == TA_OK)
        work(&workers[0]);
    else {
        pthread_mutex_lock(&q.lock);
        q.next = out->judged.n; /* stop the others */
        pthread_mutex_unlock(&q.lock);
    }
    for (int k = 1; k <= started; k++) {
        pthread_join(threads[k], NULL);
        ta_sim_free(workers[k].sim);
    }
    if (st == TA_OK && q.failed_at < out->judged.n) {
        for (size_t k = 0; k < q.failed_diags.count; k++) {
            const ta_diag *d = &q.failed_diags.items[k];
            ta_diag_add(diags, d->file, d->line, d->col, d->path, "%s", d->message);
        }
        st = q.failed_status;
    }
    ta_diag_free(&q.failed_diags);
    pthread_mutex_destroy(&q.lock);
    return st;
}

/* value - tol and value + tol inside [lo, hi] (lo exclusive when lo_open) */
static bool box_inside(double value, double tol, double lo, bool lo_open, double hi)
{
    double a = value - tol, b = value + tol;
    return (lo_open ? a > lo : a >= lo) && b <= hi;
}

/* ta_audit_check's checks.  prediction is the track's prediction when the rules'
 * speed basis needs one (NULL: they do not, or the track has no centreline). */
static ta_status check_inputs(const ta_track *track, const ta_rules *rules, const ta_audit_options *opts,
                              const ta_speed_prediction *prediction, ta_diag_list *diags)
{
    /* The sensitivity's central differences step the speed up by TA_SENS_REL_STEP. */
    const double max_speed = opts->sensitivity ? TA_SENS_MAX_SPEED_MPS : TA_MAX_SPEED_MPS;
    ta_status st = TA_OK;
    for (size_t i = 0; i < track->n_sections; i++) {
        const ta_section *s = &track->sections[i];
        double speed;
        if (section_speed(track, s, rules, prediction, &speed, diags) != TA_OK) {
            st = TA_ERR_INPUT;
            if (rules->speed_basis != TA_SPEED_SECTION &&
                !(rules->speed_basis == TA_SPEED_PREDICTED_LOCAL && prediction))
                break; /* one missing track-level speed: say it once */
            continue;
        }
        speed *= opts->speed_scale;
        if (!(speed > 0.0 && speed <= max_speed)) {
            ta_diag_add(diags, track->file, s->line, s->col, "",
                        "section '%s': the audit speed %.6g m/s (basis x factor %g x scale %g) is outside "
                        "(0, %.6g] m/s, the simulator's range%s", s->id, speed, rules->speed_factor,
                        opts->speed_scale, max_speed, opts->sensitivity ? " less the sensitivity's step" : "");
            st = TA_ERR_INPUT;
        }
        /* The tolerances the audit uses are the section's, at least the rules'
         * minimum: the loader checked the section's own; the rules' can still
         * take the box outside the section's allowed ranges. */
        if (ta_section_is_square_corner(s, rules))
            continue; /* a square corner has no tolerance box */
        struct {
            const char *key, *unit;
            double value, own, min, lo, hi;
            bool lo_open;
        } box[] = {
            {"turn_radius", "m", s->turn_radius_m, s->tol.turn_radius_m, rules->min_tol.turn_radius_m,
             TA_TURN_RADIUS_MIN_M, TA_TURN_RADIUS_MAX_M, false},
            {"fillet_radius", "m", s->fillet_radius_m,
             fmax(s->tol.fillet_radius_m, ta_section_measured_fillet_tolerance(s, rules)),
             rules->min_tol.fillet_radius_m, 0.0, TA_FILLET_RADIUS_MAX_M, false},
            {"slope", "rad", s->slope_rad, s->tol.slope_rad, rules->min_tol.slope_rad, -TA_SLOPE_MAX_RAD,
             TA_SLOPE_MAX_RAD, false},
            {"exit_wall_height", "m", s->exit_wall_height_m, s->tol.exit_wall_height_m,
             rules->min_tol.exit_wall_height_m, 0.0, TA_WALL_HEIGHT_MAX_M, true},
            {"speed", "m/s", speed, s->tol.speed_mps, rules->min_tol.speed_mps, 0.0, TA_MAX_SPEED_MPS, true},
        };
        for (size_t k = 0; k < sizeof box / sizeof box[0]; k++) {
            double tol = fmax(box[k].own, box[k].min);
            if (box_inside(box[k].value, tol, box[k].lo, box[k].lo_open, box[k].hi))
                continue;
            ta_diag_add(diags, track->file, s->line, s->col, "",
                        "section '%s': %s %g +- %g %s (%s) leaves the allowed range %s%g to %g %s",
                        s->id, box[k].key, box[k].value, tol, box[k].unit,
                        tol > box[k].own ? "the minimum tolerance of the rules" : "its tolerance",
                        box[k].lo_open ? "above " : "", box[k].lo, box[k].hi, box[k].unit);
            st = TA_ERR_INPUT;
        }
    }
    if (ta_audit_check_ride(track, rules, diags) != TA_OK)
        st = TA_ERR_INPUT;
    if (rules->entry_angles == TA_ENTRY_COMPUTED && opts->speed_scale != 1.0) {
        /* the entries are the rides' contacts at the speed model's speeds: a
         * scaled speed would need other rides (another line), not a scaled
         * contact, so the what-if is refused rather than half done */
        ta_diag_add(diags, track->file, 0, 0, "",
                    "--speed-scale %g: rules '%s' (%s) compute the entry angles by riding the track, at the speed "
                    "model's speeds; a what-if speed needs other rides, not scaled contacts: change the track's "
                    "speed_model (friction, drag_area) instead, or use stated entry angles", opts->speed_scale,
                    rules->name, rules->file);
        st = TA_ERR_INPUT;
    }
    if (ta_locations_check(track, rules, diags) != TA_OK)
        st = TA_ERR_INPUT;
    return st;
}

ta_status ta_audit_prepare(const ta_track *track, const ta_rules *rules, const ta_audit_options *opts,
                           ta_track_audit *out, ta_diag_list *diags)
{
    memset(out, 0, sizeof *out);
    out->track = track;
    ta_audit_options defaults;
    if (!opts) {
        ta_audit_options_defaults(&defaults);
        opts = &defaults;
    }
    const bool predicted = rules->speed_basis == TA_SPEED_PREDICTED_MAX ||
                           rules->speed_basis == TA_SPEED_PREDICTED_LOCAL;
    ta_status st = TA_OK;
    if (predicted && track->has_centreline) {
        st = ta_audit_prediction(track, &out->speed_prediction, diags);
        out->has_speed_prediction = st == TA_OK;
    }
    if (st == TA_OK)
        st = check_inputs(track, rules, opts, out->has_speed_prediction ? &out->speed_prediction : NULL, diags);
    if (st != TA_OK)
        ta_track_audit_free(out);
    return st;
}

ta_status ta_audit_check(const ta_track *track, const ta_rules *rules, const ta_audit_options *opts,
                         ta_diag_list *diags)
{
    ta_track_audit a;
    ta_status st = ta_audit_prepare(track, rules, opts, &a, diags);
    ta_track_audit_free(&a);
    return st;
}

ta_status ta_audit_complete(ta_sim *sim, const ta_rules *rules, const ta_audit_options *opts, ta_track_audit *out,
                       ta_diag_list *diags)
{
    const ta_track *track = out->track;
    ta_audit_options defaults;
    if (!opts) {
        ta_audit_options_defaults(&defaults);
        opts = &defaults;
    }
    ta_status st = ta_judged_items_make(track, rules, &out->judged, diags);
    const size_t n_items = out->judged.n;
    out->findings = st == TA_OK ? calloc(n_items ? n_items : 1, sizeof *out->findings) : NULL;
    if (st == TA_OK && !out->findings) {
        ta_diag_add(diags, track->file, 0, 0, "", "out of memory for %zu sections", n_items);
        st = TA_ERR_NOMEM;
    }
    /* the prediction is part of every report of a track with a centreline:
     * computed here unless the rules' speed basis needed it in the check */
    if (st == TA_OK && track->has_centreline && !out->has_speed_prediction) {
        st = ta_audit_prediction(track, &out->speed_prediction, diags);
        out->has_speed_prediction = st == TA_OK;
    }
    if (st == TA_OK && out->has_speed_prediction)
        st = ta_audit_worst_load(track, &out->speed_prediction, out, diags);
    if (st == TA_OK)
        ta_audit_track_checks(track, rules, out->has_speed_prediction ? &out->speed_prediction : NULL, out);
    if (st == TA_OK)
        st = ta_audit_calibration(track, out, diags);
    for (size_t i = 0; st == TA_OK && i < n_items; i++)
        section_speed(track, &out->judged.items[i], rules, out->has_speed_prediction ? &out->speed_prediction : NULL,
                      &out->findings[i].speed_mps, NULL);
    for (size_t i = 0; st == TA_OK && i < n_items; i++)
        out->findings[i].speed_mps *= opts->speed_scale;
    if (st == TA_OK && rules->entry_angles == TA_ENTRY_COMPUTED) {
        char msg[512];
        st = ta_audit_nominal_ride(track, rules, &out->ride, msg, sizeof msg);
        if (st != TA_OK)
            ta_diag_add(diags, track->file, 0, 0, "", "the nominal ride: %s", msg);
        out->has_ride = st == TA_OK;
        /* the nominal ride once for every envelope (ta_ride_envelope_from) */
        if (st == TA_OK) {
            ta_ride_model_setup m;
            ta_audit_ride_model(track, rules, &m);
            st = ta_ride_nominal_create_model(&track->centreline, &track->surface, &track->speed_model,
                                              TA_GRAVITY_MPS2, &m, &out->ride_nominal, msg, sizeof msg);
            if (st != TA_OK)
                ta_diag_add(diags, track->file, 0, 0, "", "the nominal ride: %s", msg);
        }
    }
    if (st == TA_OK)
        st = audit_sections(sim, track, rules, opts, out, diags);
    for (size_t i = 0; st == TA_OK && i < n_items; i++) {
        out->n_findings++;
        if (out->findings[i].pass)
            out->n_pass++;
        else
            out->n_fail++;
    }
    char msg[128];
    if (st == TA_OK && (st = ta_audit_ride_events(out, msg, sizeof msg)) != TA_OK)
        ta_diag_add(diags, track->file, 0, 0, "", "%s", msg);
    if (st != TA_OK) {
        ta_track_audit_free(out);
        return st;
    }
    return TA_OK;
}

ta_status ta_audit_track(ta_sim *sim, const ta_track *track, const ta_rules *rules,
                         const ta_audit_options *opts, ta_track_audit *out, ta_diag_list *diags)
{
    ta_status st = ta_audit_prepare(track, rules, opts, out, diags);
    return st == TA_OK ? ta_audit_complete(sim, rules, opts, out, diags) : st;
}

void ta_track_audit_free(ta_track_audit *a)
{
    for (size_t i = 0; a->findings && i < a->judged.n; i++)
        ta_ride_envelope_free(&a->findings[i].entry);
    free(a->findings);
    ta_judged_items_free(&a->judged);
    ta_speed_prediction_free(&a->speed_prediction);
    ta_speed_prediction_free(&a->calibrated);
    ta_calibration_free(&a->calibration);
    ta_ride_result_free(&a->ride); /* safe on a ride that failed or never ran */
    ta_ride_nominal_free(a->ride_nominal);
    free(a->ride_events);
    memset(a, 0, sizeof *a);
}
