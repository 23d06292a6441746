/*
 * ta_audit.h - the audit: validated tracks and rules in, one finding per
 * section out.  No files, no printing: see ta_report.h for the writers.
 *
 * For each section the audit
 *   1. takes the speed the rules name (measured max, design max, or the
 *      section's own) times the rules' factor and the caller's speed scale;
 *   2. simulates the runner on the fillet over the rules' entry-angle envelope
 *      and finds the worst (largest) zenith height there (ta_worst_in_envelope);
 *   3. finds the critical entry angle, the smallest at which the zenith height
 *      plus the rules' margin reaches the exit wall (ta_critical_angle);
 *   4. applies the fillet policy (inside-wall fillets in bends, the required
 *      fillet radius in straights);
 * and gives PASS only if the flight is contained over the whole envelope and
 * no policy is violated.  A square corner (fillet radius 0) launches nothing:
 * the wall's impulse is horizontal (doc/physics.md section 7); its finding carries
 * the lateral impact speed and the equivalent fall height instead.
 */
#ifndef TA_AUDIT_H
#define TA_AUDIT_H

#include <stdbool.h>

#include "ta_model.h"
#include "ta_search.h"
#include "ta_sim.h"
#include "ta_speed.h"

typedef enum {
    TA_FLAG_NOT_CONTAINED = 1u << 0,            /* worst zenith + margin reaches the exit wall */
    TA_FLAG_REMOVE_INSIDE_FILLET = 1u << 1,     /* inside-wall fillet in a bend, prohibited by the rules */
    TA_FLAG_FILLET_RADIUS_NONCOMPLIANT = 1u << 2, /* straight's fillet radius is not the required one */
    TA_FLAG_SQUARE_CORNER = 1u << 3,            /* no fillet: no launch, lateral impact only (information) */
    TA_FLAG_NO_CONTAINMENT_CRITERION = 1u << 4, /* the rules check no containment (information) */
    TA_FLAG_FAILS_WITHIN_TOLERANCE = 1u << 5,   /* contained at nominal values, not over the tolerance box */
    /* track-level flags (from the speed prediction), in ta_track_audit.flags */
    TA_FLAG_SPEED_LIMIT_EXCEEDED = 1u << 6,     /* predicted or measured maximum speed above the rules' limit */
    TA_FLAG_G_LOAD_EXCEEDED = 1u << 7,          /* predicted maximum load above the rules' limit */
    TA_FLAG_DESIGN_SPEED_BELOW_PREDICTED = 1u << 8, /* speeds.design_max below the prediction by more than
                                                      the rules' design_tolerance (the Whistler flag) */
    TA_FLAG_PARTICLE_UPPER_BOUND = 1u << 9,     /* fillet radius below TA_PARTICLE_MIN_RADIUS_M: the particle
                                                   model's h_z is an upper bound, not a prediction (information) */
    /* the computed entry (rules entry_angles: computed; doc/physics.md section 10) */
    TA_FLAG_NOT_REACHED = 1u << 10,             /* no ride of the envelope box touches the location's wall
                                                   between its ends: nothing meets the fillet (it passes) */
    TA_FLAG_BANK_OVERTOPPED = 1u << 11,         /* track: the nominal ride or a ride of an envelope search went
                                                   over a wall (ta_track_audit.ride_events) */
    TA_FLAG_AIRBORNE = 1u << 12,                /* track: a ride left the ice (the normal force fell to 0) */
    TA_FLAG_LIFT_OFF = 1u << 13                 /* track: the centreline prediction leaves the ice on a crest
                                                   (g cos theta - v^2 theta' < 0; ta_speed_result.lift_off) */
} ta_flag;

#define TA_FLAG_COUNT 14

/* Below this fillet radius (declared or fitted) the particle model converts
 * nearly all the lateral speed into vertical speed with contact forces of
 * meganewtons, while a runner's edge is ~3 mm wide and its contact patch
 * ~12 cm long: the result is an upper bound, not a prediction (doc/physics.md
 * section 7, "below a few centimetres"). */
#define TA_PARTICLE_MIN_RADIUS_M 0.03
/* The track-level flags that fail a track (all of them: a sled over a wall or
 * off the ice is as much a failure of the design as a speed over the limit;
 * LIFT_OFF whatever the rules). */
#define TA_TRACK_FAILING_FLAGS \
    (TA_FLAG_SPEED_LIMIT_EXCEEDED | TA_FLAG_G_LOAD_EXCEEDED | TA_FLAG_DESIGN_SPEED_BELOW_PREDICTED | \
     TA_FLAG_BANK_OVERTOPPED | TA_FLAG_AIRBORNE | TA_FLAG_LIFT_OFF)
const char *ta_flag_name(ta_flag f);  /* "NOT_CONTAINED", "REMOVE_INSIDE_FILLET", ... */
const char *ta_flag_advice(ta_flag f);/* what to do about it, one sentence */

/* Parameters of one evaluation of the worst-case search.  geom is the
 * section's parameter vector: the surface's shape (ta_surface.h) names its
 * entries (turn_radius, fillet_radius, slope for the quarter circle). */
typedef struct {
    double angle_deg;
    double speed_mps;
    double exit_wall_height_m;
    double geom[TA_SHAPE_MAX_PARAMS];
} ta_params;

/* The worst case over the tolerance box times the entry-angle envelope:
 * the largest h_z - h_w, found by DIRECT-L (fixed budget, batched) over the box,
 * a LN_BOBYQA polish from the best point, and every corner of the box. */
typedef struct {
    bool computed;                    /* false: no tolerances, the nominal result is the worst case */
    const ta_shape *shape;            /* names the entries of at.geom and critical_at.geom */
    int dimensions;                   /* parameters that vary (angle included) */
    double zenith_height_m;           /* largest h_z found */
    double margin_m;                  /* lowest exit wall - (h_z + rules margin) over the box; < 0 fails */
    ta_params at;                     /* where it occurs (exit wall at its lowest) */
    bool has_critical;
    double critical_angle_deg;        /* smallest critical angle over the points tried (see worst_case.c) */
    ta_params critical_at;
    long simulations;
} ta_worst_case;

/* The tolerance on the parameter called name ("turn_radius", "fillet_radius",
 * "slope", "exit_wall_height", "speed": the track-file keys; "entry_point": a
 * measured profile's band); 0 for a name that has none.  The tolerance box's
 * lookup: each entry of a shape's parameter vector varies by the tolerance of
 * its name (worst_case.c). */
double ta_tolerance_of(const ta_tolerances *t, const char *name);

/* Search the worst case for a section with plus-or-minus tolerances *tol.
 * The nominal geometry is base->surface (its shape and parameter vector; each
 * parameter varies by the tolerance of its name, ta_tolerance_of); *nominal
 * gives the nominal angle, speed and exit wall height (its geom is not read);
 * *base supplies friction, fraction, gravity. */
ta_status ta_worst_case_search(ta_sim *sim, const ta_sim_input *base, const ta_params *nominal,
                               const ta_tolerances *tol, double angle_min_deg, double angle_max_deg,
                               double margin_m, ta_worst_case *out, char *msg, size_t msg_len);

/* Whether a measured profile pins O and its curve to what h_z needs (issue
 * 25: within 3 % or refused with a reason): in is the run from O (its speed,
 * angle and surface), zenith_height_m its h_z.  TA_OK, or TA_ERR_INPUT and
 * the reason when O moved by one standard error of its fit
 * (ta_profile_entry_stderr_m) either way moves h_z by more than
 * TA_ENTRY_HZ_REL of it, or when that change and the RMS of h_z over refits
 * of synthetic surveys drawn from the fitted curve with the survey's noise,
 * together in quadrature, exceed it (src/audit/entry_check.c); a failed
 * simulation's or allocation's status and message otherwise.  *simulations
 * (unless NULL): the simulations it ran. */
#define TA_ENTRY_HZ_REL 0.03
ta_status ta_entry_check(ta_sim *sim, const ta_sim_input *in, const ta_profile *p, double zenith_height_m,
                         int *simulations, char *msg, size_t msg_len);

typedef struct {
    const ta_section *section;
    bool pass;
    unsigned flags;                   /* ta_flag bits */
    double speed_mps;                 /* the speed simulated */
    bool has_critical;                /* false: the wall is never reached up to critical_search_max_deg */
    double critical_angle_deg;
    double critical_search_max_deg;   /* the critical-angle search's upper end (ta_critical_search_max_deg) */
    double worst_angle_deg;           /* where the largest zenith over the envelope occurs */
    ta_sim_result worst;              /* the simulation at the worst angle (zeroed for a square corner) */
    double worst_zenith_height_m;     /* = worst.zenith_height_m (0 for a square corner) */
    double exit_wall_height_m;
    double required_wall_height_m;    /* the nominal exit wall the verdict needs: over the tolerance box
                                         (box h_z + margin + wall tolerance) when computed, else
                                         nominal_required_wall_height_m; a square corner needs the margin */
    double nominal_required_wall_height_m; /* worst zenith + margin at the nominal values */
    double containment_margin_m;      /* exit wall - required wall; <= 0 means not contained */
    bool has_height_at_exit_wall;     /* the section gives exit_wall_distance and the worst angle launches */
    double height_at_exit_wall_m;     /* flight height when the worst-angle path has covered that distance
                                         (doc/physics.md section 7; information, the verdict uses the zenith;
                                         0 when it is back on the floor before the wall) */
    double lateral_impact_speed_mps;  /* s sin(gamma_max): speed into the wall at the envelope's largest angle */
    double impact_fall_height_m;      /* (s sin gamma_max)^2 / (2 g): the equivalent fall */
    ta_tolerances tol;                /* tolerances used: the section's, at least the rules' minimum */
    ta_worst_case worst_case;         /* over the tolerance box; decides the verdict when computed */
    /* The entry angles tested: the rules' envelope, or (computed entry) the
     * worst computed angle at both ends. */
    double angle_lo_deg, angle_hi_deg;
    /* The computed entry (rules entry_angles: computed, a section with a
     * station): the ride envelope of its wall.  When reached, the section is
     * simulated at the worst contact's angle and speed (x the rules' factor and
     * the speed scale); when not, it passes with TA_FLAG_NOT_REACHED and
     * critical_angle_deg is at the basis speed (information). */
    bool has_computed_entry;
    ta_side entry_side;
    ta_ride_envelope entry;
    bool has_sensitivity;             /* computed for fillets when the options ask for it */
    ta_sensitivity sensitivity;       /* elasticities at the nominal point, h_z at the worst angle */
    long simulations;                 /* simulations spent on this section */
} ta_finding;

/* A ride that went over a wall or left the ice (track flags BANK_OVERTOPPED
 * and AIRBORNE): the nominal ride's, then each envelope search's, in section order. */
typedef struct {
    ta_ride_end_kind kind;            /* TA_RIDE_END_OVERTOPPED or TA_RIDE_END_AIRBORNE */
    long section;                     /* the section whose envelope search saw it; -1: the nominal ride */
    double station_m;
    ta_side side;                     /* overtopped: which wall */
    double by_m;                      /* overtopped: how far above the wall's top the sled would rise
                                         (ta_ride_result.overtop_by_m: (dz/dt)^2 / 2g there) */
} ta_ride_event;

/* What an audit judges (ta_judged_items_make, below). */
typedef struct {
    ta_section *items;
    bool *owned_id;
    size_t n;
} ta_judged_items;

typedef struct {
    const ta_track *track;
    ta_finding *findings;             /* one per section, in file order */
    size_t n_findings;
    size_t n_pass, n_fail;
    /* The speed prediction along the centreline, when the track has
     * one: the fastest end of its speed model, 5 m samples, every section's station. */
    bool has_speed_prediction;
    ta_speed_prediction speed_prediction;
    unsigned flags;                   /* track-level ta_flag bits (TA_TRACK_FAILING_FLAGS) */
    bool speed_limit_checked;         /* the rules have max_speed and a maximum was known */
    double speed_limit_basis_mps;     /* the larger of the predicted and the measured maximum */
    bool g_load_checked;              /* the rules have max_g_load and the track a centreline */
    double worst_g_load;              /* the largest load over the speed_model ranges: the larger of the
                                         fastest and the slowest end's maxima (ta_speed_params_slowest) */
    double worst_g_load_station_m;
    bool worst_g_load_slowest;        /* it comes from the slowest end (a crest) */
    bool design_checked;              /* rules' design_tolerance, design_max and a prediction all given */
    /* The calibration on the track's timing (information: it does not change the
     * verdict, which takes the fastest end), when it has >= 2 splits. */
    bool has_calibration;             /* the fit converged */
    ta_calibration calibration;
    ta_speed_prediction calibrated;      /* the prediction at the calibrated values */
    char calibration_error[256];      /* why not, when the track has timing but the fit failed ("" else) */
    /* The ride (rules entry_angles: computed): the nominal ride from the start
     * at lateral 0, the speed model's fastest end, samples every
     * TA_RIDE_AUDIT_SAMPLE_M, and what the rides saw. */
    bool has_ride;
    ta_ride_result ride;
    ta_ride_nominal *ride_nominal;    /* the same ride once more, without samples: every envelope starts from it */
    ta_ride_event *ride_events;
    size_t n_ride_events;
    ta_judged_items judged;           /* what the findings judge: findings[i].section == &judged.items[i] */
} ta_track_audit;

#define TA_RIDE_AUDIT_SAMPLE_M 5.0    /* the nominal ride's samples (the figures) */

/* The track passes: every section passes and no track-level flag fails it. */
bool ta_track_audit_passes(const ta_track_audit *a);

/* The speed prediction of a track for the audit (ta_track_speed_params, samples
 * every TA_SPEED_DEFAULT_INTERVAL_M, the default solver settings).  TA_ERR_INPUT
 * with a diagnostic naming the track when it has no centreline. */
ta_status ta_audit_prediction(const ta_track *t, ta_speed_prediction *out, ta_diag_list *diags);

/* The worst load over the speed_model ranges (the slowest end's run next to the
 * fastest's p) into out->worst_g_load*.  TA_ERR_NUMERIC with a diagnostic when
 * the prediction fails. */
ta_status ta_audit_worst_load(const ta_track *t, const ta_speed_prediction *p, ta_track_audit *out, ta_diag_list *diags);

/* The track-level checks (limits, design speed) from a prediction (NULL when the
 * track has no centreline) into out->flags and the *_checked fields. */
void ta_audit_track_checks(const ta_track *t, const ta_rules *r, const ta_speed_prediction *p, ta_track_audit *out);

/* The calibration of a track with timing (ta_calibrate with its defaults) and
 * the prediction at the fitted values, into out; a failed fit leaves its reason
 * in out->calibration_error and is not an error of the audit. */
ta_status ta_audit_calibration(const ta_track *t, ta_track_audit *out, ta_diag_list *diags);

/* The predicted speed the rules' basis names at a section (predicted_max or
 * predicted_local), before the factor.  TA_ERR_INPUT with a diagnostic when the
 * section has no station (local) or the sled stops before it. */
ta_status ta_predicted_basis_speed(const ta_track *t, const ta_section *s, const ta_rules *r,
                                   const ta_speed_prediction *p, double *speed, ta_diag_list *diags);

typedef struct {
    double speed_scale;               /* what-if multiplier on every speed (1: as the rules say) */
    bool sensitivity;                 /* compute elasticities per section (~40 simulations each) */
    int threads;                      /* sections audited in parallel (1: in the caller's thread only);
                                         results do not depend on it */
    /* Called after each section (from whichever thread finished it, one call
     * at a time) with the number done so far; NULL for none. */
    void (*progress)(size_t done, size_t total, void *ctx);
    void *progress_ctx;
} ta_audit_options;

void ta_audit_options_defaults(ta_audit_options *o);

/* The simulation input the audit uses for a section with a fillet: its
 * geometry, the given speed, the rules' friction and centre-of-mass fraction,
 * and the envelope's smallest angle.  The one definition the audit and the
 * report figures share. */
void ta_audit_section_input(const ta_section *s, const ta_rules *r, double speed_mps, ta_sim_input *in);

/* Everything about a track and rules that can be known before simulating: the
 * speed the rules name exists, the audit speed (basis x factor x scale, and the
 * sensitivity's steps) is in the simulator's range, and value +- tolerance
 * (the section's, at least the rules' minimum) stays in each key's allowed
 * range.  TA_ERR_INPUT with every diagnostic, else TA_OK (a failed speed
 * prediction the rules' basis needs: its status).  It is ta_audit_prepare with
 * the prediction thrown away. */
ta_status ta_audit_check(const ta_track *track, const ta_rules *rules, const ta_audit_options *opts,
                         ta_diag_list *diags);

/* The section's cross-section: its shape, the shape's data (*data) and the
 * parameter vector (params[0 .. shape->n_params)). */
const ta_shape *ta_section_shape(const ta_section *s, const void **data, double *params);

/* The tolerances the audit uses for a section: its own (or the track's
 * defaults), at least the rules' minimum, and for a measured profile at least
 * the rules' profile_coverage_factor times the fit's standard error of the
 * radius (a measured tolerance on the shape). */
void ta_section_tolerances(const ta_section *s, const ta_rules *r, ta_tolerances *out);
double ta_section_measured_fillet_tolerance(const ta_section *s, const ta_rules *r); /* 0 without a profile */

/* The section has no fillet in the rules' sense: its (declared or fitted)
 * fillet radius is at most the rules' square_corner_radius_m. */
bool ta_section_is_square_corner(const ta_section *s, const ta_rules *r);

/* Audit one track under one rule set.  TA_ERR_INPUT (with diagnostics) when the
 * rules need a speed the track does not give; TA_ERR_NUMERIC when a simulation
 * or a search fails (diagnostic names the section).  On error *out is empty.
 * It is ta_audit_prepare then ta_audit_complete. */
ta_status ta_audit_track(ta_sim *sim, const ta_track *track, const ta_rules *rules,
                         const ta_audit_options *opts, ta_track_audit *out, ta_diag_list *diags);

/* The two halves of ta_audit_track, for callers with several tracks that
 * check all of them before simulating any (the command line).  Prepare: the
 * checks of ta_audit_check into *out (out->track set), keeping the speed
 * prediction when the rules' basis needed it, so that it is computed once.
 * Run: everything else, on a prepared *out with the same rules and options.
 * On error either leaves *out empty. */
ta_status ta_audit_prepare(const ta_track *track, const ta_rules *rules, const ta_audit_options *opts,
                           ta_track_audit *out, ta_diag_list *diags);
ta_status ta_audit_complete(ta_sim *sim, const ta_rules *rules, const ta_audit_options *opts, ta_track_audit *out,
                       ta_diag_list *diags);

void ta_track_audit_free(ta_track_audit *a);

/* ---- the computed entry (src/audit/ride_entry.c) ----------------------------------- */

/* The nominal ride of a track with a surface: from the first grade station at
 * its start speed, lateral 0, the fastest end of the speed model. */
ta_status ta_audit_nominal_ride(const ta_track *t, const ta_rules *r, ta_ride_result *out, char *msg,
                                size_t msg_len);
/* The model the rules ride on track t (r NULL: the point mass): the rules'
 * ride.model and driver, the track's grip range and slip speed. */
void ta_audit_ride_model(const ta_track *t, const ta_rules *r, ta_ride_model_setup *out);

/* The envelope of section s's wall (its side) with the rules' ride block:
 * ta_ride_envelope_judged from the track's nominal ride (made once per track
 * by ta_audit_track) and steered by judge (the audit's: h_z + margin - h_w of
 * each contact; NULL: by the entry angle), or, when nominal is NULL,
 * ta_ride_envelope_of (riding the track to the window first; steered by the
 * entry angle, judge unused).  s must have a station and a side. */
/* The reach margin of a computed entry no ride of the box reaches
 * (ta_ride_reach_margin at the critical angle angle_deg) into entry's reach_*
 * fields; its rides added to entry->rides. */
ta_status ta_audit_reach_margin(const ta_track *t, const ta_ride_nominal *nominal, const ta_section *s,
                                const ta_rules *r, double angle_deg, ta_ride_envelope *entry, char *msg, size_t msg_len);
ta_status ta_audit_entry_envelope(const ta_track *t, const ta_ride_nominal *nominal, const ta_section *s,
                                  const ta_rules *r, const ta_contact_judge *judge, ta_ride_envelope *out, char *msg,
                                  size_t msg_len);

/* The computed entry of one section as the audit makes it: its envelope
 * searched for the largest h_z + margin - h_w of a contact (the judged
 * search) and that contact's figures in *out (worst_value_m, worst_angle_deg,
 * speed_mps, station_m, the perturbation; no contacts kept).  For tests and
 * measurements of the search: ta_audit_track does the same per section. */
/* What contact c on section s is worth to the audit: h_z + margin - h_w at
 * c's speed and angle and the geometry at its station (the judged search's
 * value, bit for bit). */
ta_status ta_audit_contact_value(ta_sim *sim, const ta_track *t, const ta_section *s, const ta_rules *r,
                                 const ta_audit_options *opts, const ta_envelope_contact *c, double *value_m,
                                 char *msg, size_t msg_len);
ta_status ta_audit_judged_envelope(ta_sim *sim, const ta_track *t, const ta_ride_nominal *nominal,
                                   const ta_section *s, const ta_rules *r, const ta_audit_options *opts,
                                   ta_ride_envelope *out, ta_diag_list *diags);

/* The computed entry's input checks of ta_audit_check: a surface, a rules
 * ride.lateral_offset_m that keeps a start off the centreline on the track's
 * floor (at most floor_width / 2), and a side for every section with a
 * station.  TA_ERR_INPUT with diagnostics. */
ta_status ta_audit_check_ride(const ta_track *t, const ta_rules *r, ta_diag_list *diags);

/* BANK_OVERTOPPED and AIRBORNE from the nominal ride and the findings'
 * envelopes into a->ride_events and a->flags.  TA_OK, or TA_ERR_NOMEM with
 * the reason in msg. */
ta_status ta_audit_ride_events(ta_track_audit *a, char *msg, size_t msg_len);

/* ---- fillet locations of the surface (locations.c; issue 24) ---- */

typedef enum { TA_CORNER_SQUARE = 0, TA_CORNER_FILLET, TA_CORNER_BANK } ta_corner_kind;
const char *ta_corner_kind_name(ta_corner_kind k);   /* "square corner", "fillet", "bank" */

/* A maximal stretch of one wall whose corner is of one kind. */
typedef struct {
    ta_corner_kind kind;
    ta_side side;
    double from_m, to_m;
} ta_corner_stretch;

/* The stretch of `side` containing station s (t has a surface). */
void ta_corner_stretch_at(const ta_track *t, const ta_rules *rules, ta_side side, double s, ta_corner_stretch *out);
/* The surface's geometry of a fillet on `side` at station s, into out's
 * fillet_radius_m, exit_wall_height_m (the opposite wall), slope_rad,
 * in_bend, turn_radius_m, station_m, side (the rest untouched). */
void ta_location_geometry_at(const ta_track *t, ta_side side, double s, ta_section *out);
/* The curve overlapping [a, b] most, 1-based; 0 when none. */
int ta_track_curve_of(const ta_track *t, double a, double b);
/* Declared sections against the surface: each value that disagrees beyond
 * its tolerance, a bank under a section, two sections naming one location:
 * TA_ERR_INPUT with a located diagnostic each. */
ta_status ta_locations_check(const ta_track *t, const ta_rules *rules, ta_diag_list *diags);

/* What an audit judges: under computed entries on a track with a surface,
 * every fillet location of the surface (named by the declared section in it,
 * if any), then the declared sections on no fillet stretch; otherwise the
 * declared sections.  Items are copies; ids of unnamed locations are owned. */
ta_status ta_judged_items_make(const ta_track *t, const ta_rules *rules, ta_judged_items *out, ta_diag_list *diags);
void ta_judged_items_free(ta_judged_items *j);

#endif
