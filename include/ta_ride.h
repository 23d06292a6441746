/*
 * ta_ride.h - the ride: one point mass over the whole track surface
 * (doc/physics.md section 10) or the steered sled (section 11: runners that
 * grip, a driver who follows the quasi-static line; ta_ride_start.model), and
 * the entry envelope it gives each fillet.
 *
 * The surface is section 9's centreline carrying cross-sections in the
 * vertical plane normal to the plan heading:
 *
 *     X(s, q) = C(s) + y(s, q) N(s) + z(s, q) Z
 *
 * q the arc length along the cross-section from the centreline, positive
 * left.  Each cross-section is a flat floor between toes at y = +-w/2, on each
 * side a circular corner arc of radius r tangent to the floor, rising to the
 * vertical wall face at |y| = w/2 + r, and the wall above it up to the side's
 * height (measured from the floor).  Per-side values blend between given
 * stations with the smootherstep F(f) = 6f^5 - 15f^4 + 10f^3 and stay constant
 * before the first and after the last; corner radii below
 * TA_RIDE_MIN_CORNER_RADIUS_M are ridden as that radius.
 *
 * The motion: gravity, the normal force, Coulomb friction mu N against the
 * velocity, drag rho C_d A v^2 / 2; state (s, q, s', q').  Events: a contact
 * (crossing a corner's toe going outwards: station, side, speed, entry angle
 * gamma = atan(lateral / longitudinal speed), lateral along X_q, longitudinal
 * along X_s), after which the lateral speed into the wall is removed and the
 * ride goes on; overtopped (height above the floor over the wall's height);
 * airborne (N falls to 0); stopped; finish.
 *
 * Library code: no printing, no exit; every function returns a ta_status with
 * a message in msg.
 */
#ifndef TA_RIDE_H
#define TA_RIDE_H

#include <stdbool.h>
#include <stddef.h>

#include "ta_centreline.h"
#include "ta_status.h"

#define TA_RIDE_MIN_CORNER_RADIUS_M 0.02 /* physics.md section 10: the surface needs a tangent everywhere */
#define TA_RIDE_BANK_MIN_RADIUS_M 0.5    /* a corner at least this large is a bank (below: a fillet) */
#define TA_RIDE_MAX_CORNER_RADIUS_M 10.0 /* loader limit */
#define TA_RIDE_MIN_FLOOR_WIDTH_M 0.2    /* a judgement: no sled is narrower; the ride re-arms a side 5 cm onto
                                            the floor, and resolves a toe only on a floor of some width */
#define TA_RIDE_AIRBORNE_G 0.02          /* airborne below N = -0.02 m g (ride.c says why: a wall carries N = 0) */

typedef enum { TA_SIDE_LEFT = 0, TA_SIDE_RIGHT = 1 } ta_side;
const char *ta_side_name(ta_side s);   /* "left", "right" */

/* ---- the surface (track file: centreline.floor_width, centreline.cross_sections) ---- */

typedef struct {
    double corner_radius_m;     /* >= 0, <= TA_RIDE_MAX_CORNER_RADIUS_M; < 0.5 m a fillet, >= 0.5 m a bank */
    double height_m;            /* > 0: top of the wall above the floor */
} ta_ride_wall;

typedef struct {
    double station_m;           /* strictly increasing, inside the grade table */
    ta_ride_wall side[2];       /* indexed by ta_side */
    int line, col;              /* where it was written (messages) */
} ta_ride_cross_section;

typedef struct {
    double floor_width_m;       /* >= TA_RIDE_MIN_FLOOR_WIDTH_M: flat floor between the toes */
    ta_ride_cross_section *sections;
    size_t n_sections;          /* >= 1 */
} ta_ride_surface;

/* The blended cross-section at station s (smootherstep between given
 * stations, constant outside them); radii not yet clamped to the minimum. */
void ta_ride_surface_at(const ta_ride_surface *surf, double station_m, ta_ride_wall out[2]);

/* A curve too tight for its cross-section: the surface folds over itself on
 * the curve's inside (the inside wall's face, floor_width / 2 + the corner
 * radius from the centreline, at least R cos(theta) away). */
typedef struct {
    size_t curve;               /* index in the centreline's curves */
    ta_side side;               /* the curve's inside */
    double reach_m;             /* the inside wall's offset from the centreline (its largest over the curve) */
    double limit_m;             /* R cos(theta), theta the curve's steepest grade */
} ta_ride_fold;

/* True (and *out) for the first curve where the surface folds; the loader
 * refuses such a track, and ta_ride_run too. */
bool ta_ride_surface_folds(const ta_centreline *c, const ta_ride_surface *surf, ta_ride_fold *out);

/* ---- the steered sled (doc/physics.md section 11) ----------------------------------- */

typedef enum {
    TA_RIDE_POINT_MASS = 0,     /* section 10: the passive point mass (the default, a zeroed start) */
    TA_RIDE_SLED = 1            /* section 11: runners that grip, a driver who follows the quasi-static line */
} ta_ride_model;
const char *ta_ride_model_name(ta_ride_model m);   /* "point_mass", "sled" */

/* The driver (section 11's defaults, all judgements: ta_ride_sled_defaults). */
typedef struct {
    double lag_s;               /* tau: first-order lag of the steering (0.2) */
    double anticipation_s;      /* tau_a: the lag the feed-forward anticipates (0.2; an expert: tau) */
    double preview_s;           /* T_p: the pure pursuit's preview time (1.0) */
    double look_ahead_min_m;    /* L_min: the shortest look-ahead (5) */
    double yaw_rate_max_rad_s;  /* r_max: the steering rate's bound (1) */
    double line_floor_margin_m; /* m_floor: how far the line keeps inside a fillet's toe (0.15) */
    double line_top_margin_m;   /* m_top: how far the line keeps below a bank's top (0.2) */
    double line_min_inclination_deg; /* phi_0: below it the line ramps to the toe (10) */
} ta_ride_driver;

/* The driver's errors (0 each: none). */
typedef struct {
    double late_steer_s;        /* dt_ff: the feed-forward late (> 0) or early (< 0) */
    double heading_bias_deg;    /* beta: a constant bias of the aimed heading, positive left */
    double heading_kick_deg;    /* delta psi: a heading kick towards the curve's inside at kick_station_m */
    double kick_station_m;      /* where the kick happens (only when heading_kick_deg != 0) */
    double offset_m;            /* dq: an offset of the aim up the outer bank */
} ta_ride_driver_errors;

typedef struct {
    double grip;                /* mu_lat: the runners' grip across them, a Coulomb coefficient (0.3) */
    double slip_speed_mps;      /* v_c: the slip speed of the tanh regularisation (0.1) */
    ta_ride_driver driver;
    ta_ride_driver_errors errors;
    bool heading_given;         /* true: start with heading_rad; false: along the velocity (section 11) */
    double heading_rad;         /* the runners' start heading against X_s, positive left */
} ta_ride_sled;

/* Limits (the loaders' and ta_ride_run's): each value in [min, max]. */
#define TA_RIDE_GRIP_MAX 2.0
#define TA_RIDE_SLIP_SPEED_MIN_MPS 0.01 /* below it the grip is too stiff for the integrator (section 11) */
#define TA_RIDE_SLIP_SPEED_MAX_MPS 10.0
#define TA_RIDE_LAG_MIN_S 0.01          /* tau divides */
#define TA_RIDE_TIME_MAX_S 5.0          /* lag, anticipation, preview, |late steer| */
#define TA_RIDE_PREVIEW_MIN_S 0.05
#define TA_RIDE_LOOK_AHEAD_MIN_M 0.5
#define TA_RIDE_LOOK_AHEAD_MAX_M 200.0
#define TA_RIDE_YAW_RATE_MAX_RAD_S 20.0 /* r_max in (0, this] */
#define TA_RIDE_MARGIN_MAX_M 5.0
#define TA_RIDE_INCLINATION_MIN_DEG 0.5 /* phi_0 divides */
#define TA_RIDE_INCLINATION_MAX_DEG 60.0
#define TA_RIDE_HEADING_ERROR_MAX_DEG 30.0 /* |bias|, |kick| */
#define TA_RIDE_OFFSET_MAX_M 5.0        /* |dq| */

void ta_ride_sled_defaults(ta_ride_sled *s);
/* What is wrong with s (a value outside its limits above, or not finite),
 * with the offending value in *got and its name in section 11's words; NULL
 * when nothing is. */
const char *ta_ride_sled_problem(const ta_ride_sled *s, double *got);

/* ---- one ride ---------------------------------------------------------------------- */

typedef enum {
    TA_RIDE_END_FINISH = 0,     /* reached the last station of the grade table */
    TA_RIDE_END_CONTACT,        /* stopped at the first contact (ta_ride_start.stop_at_contact) */
    TA_RIDE_END_OVERTOPPED,     /* height above the floor exceeded the wall: left the track */
    TA_RIDE_END_AIRBORNE,       /* N fell below -TA_RIDE_AIRBORNE_G m g: the sled left the ice */
    TA_RIDE_END_STOPPED,        /* the along-track speed fell below 0.05 m/s (end_speed_mps: 0 at rest, else the
                                   speed it still has across the track, from where it would slide back) */
    TA_RIDE_END_STATION         /* reached ta_ride_start.stop_station_m */
} ta_ride_end_kind;
const char *ta_ride_end_name(ta_ride_end_kind k); /* "finish", "contact", "overtopped", "airborne", "stopped",
                                                     "station" */

typedef struct {
    double station_m;           /* > first grade station when from a later point */
    double lateral_m;           /* q, positive left (on the floor: |q| <= w/2) */
    double speed_mps;           /* > 0: total speed at the start */
    double lateral_speed_mps;   /* dq/dt, positive left; |.| < speed */
    ta_speed_params params;     /* mass, friction, drag area, air density, gravity */
    double sample_interval_m;   /* > 0: a sample every this many metres of station; 0: no samples */
    double stop_station_m;      /* > station_m: end there (TA_RIDE_END_STATION); <= 0: ride to the finish */
    bool stop_at_contact;       /* end at the first contact instead of going on */
    ta_ride_model model;        /* TA_RIDE_POINT_MASS (0) or TA_RIDE_SLED */
    ta_ride_sled sled;          /* for TA_RIDE_SLED */
} ta_ride_start;

typedef struct {
    double station_m, time_s;
    ta_side side;
    double speed_mps;
    double entry_angle_deg;     /* atan(lateral / longitudinal speed), > 0 */
    double lateral_speed_mps;   /* into the wall, before it is removed */
} ta_ride_contact;

typedef struct {
    double from_m, to_m;        /* stretch where the side's corner radius is >= TA_RIDE_BANK_MIN_RADIUS_M */
    ta_side side;
    double max_height_m;        /* highest point reached on it, above the floor line */
    double max_height_station_m;
    double wall_height_m;       /* the wall's height there */
} ta_ride_bank;

typedef struct {
    double station_m, time_s;
    double lateral_m;           /* horizontal offset y from the centreline, positive left */
    double height_m;            /* vertical height above the floor line */
    double speed_mps;
    double g_load;              /* N / (m g) */
    double plan_x_m, plan_y_m;  /* the sled in plan: the first station at the origin, heading along +x there */
    /* the sled's (TA_RIDE_SLED; the point mass has the velocity's heading there, 0, 0 and NaN) */
    double heading_deg;         /* the runners against the track (psi), positive left */
    double slip_mps;            /* v_perp: the velocity across the runners, positive left */
    double steering_rad_s;      /* omega: the runners' yaw rate relative to parallel transport */
    double work_jpkg;           /* friction, drag and grip work done since the start, per unit mass (J/kg) */
    /* the quasi-static line q_ref(s, v) of section 11 at the sample's station and speed, as a point on the
     * surface (offset and height as lateral_m and height_m); for the point mass too, with its start's
     * driver or section 11's defaults: on a bank's arc above phi_0 it is the point mass's equilibrium */
    double line_ref_lateral_m;
    double line_ref_height_m;
} ta_ride_sample;

typedef struct {
    ta_ride_end_kind end;
    double end_station_m;
    ta_side end_side;           /* for overtopped */
    double overtop_by_m;        /* for overtopped: how far above the wall */
    ta_ride_contact *contacts;  /* in order */
    size_t n_contacts;
    ta_ride_bank *banks;        /* one per bank stretch of each side */
    size_t n_banks;
    ta_ride_sample *samples;    /* every sample_interval_m from the start, and the end */
    size_t n_samples;
    /* the state at the end (to start another ride from it) */
    double end_lateral_m, end_speed_mps, end_lateral_speed_mps, end_time_s;
    long steps, rhs_evals;      /* integrator work */
} ta_ride_result;

/* Ride the surface from start.  TA_ERR_INPUT for a start out of its domain,
 * TA_ERR_NUMERIC when the integrator fails, TA_ERR_NOMEM.  *out is always
 * safe to ta_ride_result_free. */
ta_status ta_ride_run(const ta_centreline *c, const ta_ride_surface *surf, const ta_ride_start *start,
                      ta_ride_result *out, char *msg, size_t msg_len);
void ta_ride_result_free(ta_ride_result *r);

/* ---- the entry envelope of one fillet -------------------------------------------------- */

/* The rules' ride block (every default a judgement: tracks/README.md). */
typedef struct {
    double window_m;            /* start this far before a location, from the nominal ride's state (60) */
    double lateral_offset_m;    /* perturb the lateral position by up to this (0.3) */
    double steering_speed_mps;  /* perturb the lateral velocity by up to this (0.5) */
    double contact_window_m;    /* `trackaudit ride` only: a contact within this of a declared section's
                                   station is listed with it (10); the audit has no window (issue 24) */
    int reference_grid;         /* tests only: > 1 replaces the lattice search by an n x n x 3 x 3 grid and a
                                   compass search from its 3 best points (envelope.c); 0 in rules files */
    /* the model the rules ride (ride.model, ride.driver, ride.errors; doc/physics.md section 11) */
    ta_ride_model model;        /* TA_RIDE_POINT_MASS (the default) or TA_RIDE_SLED */
    ta_ride_driver driver;      /* the sled's driver (section 11's defaults) */
    ta_param_range late_steer_s;      /* the errors' box: a value or [min, max] each ([0, 0] when not given) */
    ta_param_range heading_kick_deg;
    ta_param_range offset_m;
} ta_ride_rules;
void ta_ride_rules_defaults(ta_ride_rules *r);
/* The model's fields of r: the point mass, section 11's driver, no errors
 * (ta_ride_rules_defaults sets the others). */
void ta_ride_rules_model_defaults(ta_ride_rules *r);

/* One contact of an envelope ride on the location's wall, and the ride that made it. */
typedef struct {
    double station_m, speed_mps, entry_angle_deg;
    double lateral_offset_m;    /* the ride's perturbation (box point) */
    double lateral_speed_mps;
    double friction_coeff, drag_area_m2;
    double start_station_m;     /* where the ride started */
    double value;               /* the judge's value of it (ta_ride_envelope_judged; NAN: not judged) */
    /* the sled's box point (model TA_RIDE_SLED; 0 for the point mass): the driver's errors and the grip */
    double late_steer_s, kick_deg, kick_station_m, aim_offset_m, grip;
} ta_envelope_contact;

typedef struct {
    bool reached;               /* some ride of the box touched that wall on the location */
    double worst_angle_deg;     /* when reached: the largest entry angle of a contact (the audit replaces
                                   these with the contact it judges worst: the largest h_z - h_w) */
    double speed_mps;           /* of that contact */
    double station_m;
    double lateral_offset_m;    /* the perturbation that gives it */
    double lateral_speed_mps;
    double friction_coeff, drag_area_m2;
    ta_ride_model model;        /* the model ridden (the nominal ride's) */
    double late_steer_s, kick_deg, kick_station_m, aim_offset_m, grip;   /* the sled's box point of that contact */
    int rides;                  /* rides run by the search (the resumed nominal rides to the starts included) */
    int starts;                 /* stations the rides start from (window_m before, then window_m apart) */
    int rides_left_track;       /* rides that overtopped or went airborne before the location's end */
    int rides_off_surface;      /* perturbed starts that were not on the surface (not ridden) */
    double converged_deg;       /* the worst angle's change over the search's last refinement (deg; judged:
                                   the change of the angle of the contact judged worst) */
    bool judged;                /* the search was steered by a judge (ta_ride_envelope_judged) */
    double converged_value;     /* judged: the judge's value's rise over the last refinement (its unit) */
    double worst_value_m;       /* the audit's: h_z + margin - h_w of the contact it judges worst (m) */
    bool from_nominal;          /* true: every start is the nominal ride's state; false: that ride left the
                                   track (or stopped) before a start, and the rides from there start on the
                                   centreline at the section 9 model's speed */
    ta_envelope_contact *contacts; /* every contact on the location's wall (owned: ta_ride_envelope_free) */
    /* the reach margin (ta_ride_reach_margin; a location no ride of the box reaches) */
    bool reach_found;           /* some lateral speed up to reach_limit_mps reaches the wall at the angle */
    double reach_margin_mps;    /* the smallest such lateral speed perturbation found */
    double reach_limit_mps;     /* searched up to this (5 x the box's steering_speed_mps) */
    size_t n_contacts;
    /* what the search saw on the way (track-level flags) */
    bool overtopped;
    double overtop_station_m, overtop_by_m;
    ta_side overtop_side;
    bool airborne;
    double airborne_station_m;
} ta_ride_envelope;
void ta_ride_envelope_free(ta_ride_envelope *e);   /* the contacts; safe twice */
/* e's worst (reached, angle, speed, station, the box point) from contact c. */
void ta_ride_envelope_take(ta_ride_envelope *e, const ta_envelope_contact *c);

/* The nominal ride of a track: the speed model's fastest end from the start
 * at lateral 0, to the finish.  It is the same for every location, so it is
 * ridden once per track and handed to each location's envelope
 * (ta_ride_envelope_from), which resumes it just before each start and gets
 * the state there exactly as a ride from the start gives it.  c, surf must
 * outlive it; model is copied.  Read-only once made: envelopes of one nominal
 * ride may run in different threads.  A failure of the ride itself (it
 * cannot be integrated somewhere) is not this call's: each envelope that
 * rides that far fails as it would alone. */
typedef struct ta_ride_nominal ta_ride_nominal;
ta_status ta_ride_nominal_create(const ta_centreline *c, const ta_ride_surface *surf, const ta_speed_model *model,
                                 double gravity_mps2, ta_ride_nominal **out, char *msg, size_t msg_len);

/* The model a nominal ride and its envelopes ride: the point mass, or the
 * steered sled (doc/physics.md section 11) with this driver, the track's grip
 * range (speed_model.grip) and slip speed.  The sled's nominal ride has no
 * driver error and the grip's lowest end; its envelopes search the rules'
 * errors box (ta_ride_envelope_judged). */
typedef struct {
    ta_ride_model model;
    ta_ride_driver driver;
    ta_param_range grip;
    double slip_speed_mps;
} ta_ride_model_setup;
/* ta_ride_nominal_create for a model (NULL: the point mass, as ta_ride_nominal_create). */
ta_status ta_ride_nominal_create_model(const ta_centreline *c, const ta_ride_surface *surf,
                                       const ta_speed_model *model, double gravity_mps2,
                                       const ta_ride_model_setup *setup, ta_ride_nominal **out, char *msg,
                                       size_t msg_len);
void ta_ride_nominal_free(ta_ride_nominal *n);

/* The envelope of the location [from_m, to_m] on `side`: every contact on
 * that wall between those stations of every ride of the box (lateral offset,
 * lateral speed, friction and drag area over the speed model's ranges),
 * started window_m before the location (and window_m apart along a longer
 * one) from the nominal ride's state.  The search is a lattice of the box
 * refined by halving (envelope.c).  out->contacts is owned by the caller
 * (ta_ride_envelope_free), also on failure (then empty). */
ta_status ta_ride_envelope_from(const ta_ride_nominal *nominal, const ta_ride_rules *rules, double from_m,
                                double to_m, ta_side side, ta_ride_envelope *out, char *msg, size_t msg_len);

/* What an envelope search maximises instead of the entry angle: a value per
 * contact (the audit's: h_z + margin - h_w at the contact's station, m), so
 * that the search converges on what decides the verdict and not on a proxy
 * of it.  fn returns TA_OK and *value (finite), or an error (the search stops
 * with it and fn's message).  converged: the pattern search's stop, a rise of
 * the value at its finest step below this (the value's unit). */
typedef ta_status (*ta_contact_judge_fn)(void *ctx, const ta_envelope_contact *c, double *value, char *msg,
                                         size_t msg_len);
typedef struct {
    ta_contact_judge_fn fn;
    void *ctx;
    double converged;
} ta_contact_judge;

/* ta_ride_envelope_from steered by judge: the same lattice, edges and
 * pattern search, every contact kept with its value (contacts[].value), the
 * search maximising the largest value of a ride's contacts on the location.
 * judge NULL: ta_ride_envelope_from. */
ta_status ta_ride_envelope_judged(const ta_ride_nominal *nominal, const ta_ride_rules *rules, double from_m,
                                  double to_m, ta_side side, const ta_contact_judge *judge, ta_ride_envelope *out,
                                  char *msg, size_t msg_len);

/* The reach margin of a location no ride of the box reaches: the smallest
 * lateral speed perturbation |w| (m/s; the lateral offset free within the
 * box, friction and drag area at the fastest end) at which a ride meets its
 * wall at angle_deg or more, searched up to 5 x the box's steering speed
 * (envelope.c).  Into out->reach_found, reach_margin_mps, reach_limit_mps
 * (and rides, starts); out holds no contacts. */
ta_status ta_ride_reach_margin(const ta_ride_nominal *nominal, const ta_ride_rules *rules, double from_m, double to_m,
                               ta_side side, double angle_deg, ta_ride_envelope *out, char *msg, size_t msg_len);

/* ta_ride_envelope_from a ta_ride_nominal of these inputs, with the same
 * result bit for bit, riding the nominal ride from the start to this
 * location only: for one location; for several, ride the nominal once. */
ta_status ta_ride_envelope_of(const ta_centreline *c, const ta_ride_surface *surf, const ta_speed_model *model,
                              double gravity_mps2, const ta_ride_rules *rules, double from_m, double to_m,
                              ta_side side, ta_ride_envelope *out, char *msg, size_t msg_len);

#endif
