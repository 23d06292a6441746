/*
 * ta_model.h - the validated input of an audit: tracks and rule sets.
 *
 * The loaders (src/io/) turn YAML files into these structs and guarantee every
 * invariant documented here; the audit (src/audit/) can rely on them without
 * re-checking.  SI units throughout: metres, radians, m/s.  Angles that users
 * write in degrees (the entry-angle envelope) keep their unit in the field name.
 */
#ifndef TA_MODEL_H
#define TA_MODEL_H

#include <stdbool.h>
#include <stddef.h>
#include <sys/types.h>

#include "ta_centreline.h"
#include "ta_profile.h"
#include "ta_ride.h"
#include "ta_status.h"

/* Hex digits of a SHA-256 digest (the audit trail names every input file by
 * it); a buffer needs one more for the '\0'. */
#define TA_SHA256_HEX_LEN 64

/* Limits of the model's inputs, checked where the input is read (loaders,
 * command-line options) so that what validates can be simulated. */
/* Smallest fillet radius other than 0 (a square corner): a luge runner's edge
 * is about 3 mm wide, and below about 1 mm the particle model's launch (which
 * tends to (s0 sin gamma)^2 / 2g as r -> 0, with meganewton contact forces) is
 * no prediction at all (doc/physics.md section 7).  Also keeps CVODE's time scales
 * (r / s0) far above its tolerances. */
#define TA_MIN_FILLET_RADIUS_M 1e-3
/* Smallest entry angle simulated: below it the runner's excursion up the fillet
 * (~ gamma^2) sinks to CVODE's absolute tolerance and the contact events are
 * noise (measured: the contact time is 0.2% off at 1e-4 deg, 7% at 1e-5 deg). */
#define TA_MIN_ENTRY_ANGLE_DEG 1e-3
#define TA_MAX_SPEED_MPS 100.0   /* the simulator's speed range is (0, 100] m/s */
/* A section's allowed ranges (track_load.c), which value +- tolerance must
 * also respect (tracks/README.md). */
#define TA_TURN_RADIUS_MIN_M 1.0
#define TA_TURN_RADIUS_MAX_M 1000.0
#define TA_FILLET_RADIUS_MAX_M 1.0
#define TA_SLOPE_MAX_RAD 0.35
#define TA_WALL_HEIGHT_MAX_M 20.0
#define TA_SECTION_SPEED_MAX_MPS 60.0

/* Plus-or-minus tolerances on a section's parameters (the audit's box), in the
 * parameter's unit; 0 means exact. */
typedef struct {
    double turn_radius_m;
    double fillet_radius_m;
    double slope_rad;
    double exit_wall_height_m;
    double speed_mps;
    double entry_point_m;   /* a measured profile's entry point O along its curve: the toe's band (not a
                               track-file key; from the profile, ta_section_tolerances) */
} ta_tolerances;

/* One cross-section at a fillet location. */
typedef struct {
    char *id;                   /* unique within the track */
    char *turn;                 /* name of the turn it belongs to ("16", "S3 exit") */
    double turn_radius_m;       /* > 0; at this section */
    double fillet_radius_m;     /* 0 = square corner; else 0 < r < turn_radius */
    double slope_rad;           /* along track, downhill positive; |slope| <= 0.35 */
    bool in_bend;               /* inside wall of a bend (false: a straight) */
    double exit_wall_height_m;  /* > 0: the outside wall the flight must clear */
    bool has_exit_wall_distance;
    double exit_wall_distance_m;/* > 0 when given: cross-track distance to that wall */
    bool has_speed;
    double speed_mps;           /* local speed, 0 < s <= 60, when given */
    bool has_station;
    double station_m;           /* its place on the track's centreline, when given */
    ta_tolerances tol;          /* section values, else the track's defaults, else 0 */
    int line, col;              /* where the section starts in its file (for messages) */
    /* A measured cross-section (`profile:` or `profile_file:`), NULL for the
     * quarter circle of fillet_radius.  With a profile, turn_radius_m is the
     * plan radius of the profile's y = 0 and fillet_radius_m the fitted radius. */
    ta_profile *profile;
    char *profile_file;         /* the CSV as opened (relative to the track file), NULL when inline */
    char profile_sha256[TA_SHA256_HEX_LEN + 1]; /* of the CSV's bytes ("" when inline) */
    dev_t profile_dev;          /* the CSV's identity as read, so that no output replaces it */
    ino_t profile_ino;
    /* The wall its fillet is on (`side:`), for the ride (doc/physics.md section 10).
     * When not given, the inside of the curve that contains its station. */
    bool has_side;
    ta_side side;
    /* What the audit judges (ta_judged_items_make): a fillet location of the
     * surface is the wall `side` between station_from_m and station_to_m
     * (derived true; station_m then the station whose geometry is judged); a
     * declared section elsewhere has station_from_m = station_to_m =
     * station_m, or the surface's square-corner stretch it lies in.  The
     * loader leaves these 0. */
    bool derived;
    double station_from_m, station_to_m;
    int curve;                  /* the curve it lies in (1-based, the centreline's order); 0: a straight */
} ta_section;

typedef struct {
    char *file;                 /* path as given */
    char *name;
    char *state;                /* free text, "" if absent */
    char **sources;             /* free text, where the numbers come from */
    size_t n_sources;
    bool has_design_max;
    double design_max_mps;      /* speeds.design_max */
    bool has_measured_max;
    double measured_max_mps;    /* speeds.measured_max */
    ta_section *sections;       /* all sections of all turns, in file order */
    ta_tolerances default_tol;  /* default_tolerances (0 where not given): what a section, or a fillet
                                   location of the surface no section names, has where it gives none */
    size_t n_sections;
    /* The centreline (tracks/README.md): speed_model comes with it; timing is optional
     * (>= 2 splits, stations and times increasing, inside the centreline). */
    bool has_centreline;
    ta_centreline centreline;
    ta_speed_model speed_model;
    ta_param_range grip;        /* speed_model.grip: the steered sled's mu_lat (0.3; doc/physics.md section 11) */
    double grip_slip_speed_mps; /* speed_model.grip_slip_speed: its v_c (0.1 m/s) */
    ta_split *timing;
    size_t n_timing;
    /* The track surface (centreline.floor_width and centreline.cross_sections),
     * for the ride; only with a centreline. */
    bool has_surface;
    ta_ride_surface surface;
} ta_track;

typedef enum {
    TA_SPEED_MEASURED_MAX = 0,  /* the track's speeds.measured_max */
    TA_SPEED_DESIGN_MAX = 1,    /* the track's speeds.design_max */
    TA_SPEED_SECTION = 2,       /* each section's own speed */
    TA_SPEED_PREDICTED_MAX = 3, /* the predicted maximum over the centreline */
    TA_SPEED_PREDICTED_LOCAL = 4 /* the prediction at the section's station */
} ta_speed_basis;
#define TA_SPEED_BASIS_COUNT 5

/* One table (src/io/speed_basis.c): the name in rules files and JSON
 * ("measured_max"), the reports' words ("measured maximum"), and where the
 * speed is read ("speeds.measured_max"). */
const char *ta_speed_basis_name(ta_speed_basis b);
const char *ta_speed_basis_text(ta_speed_basis b);
const char *ta_speed_basis_source(ta_speed_basis b);

typedef enum {
    TA_CRITERION_ZENITH = 0,    /* zenith height + margin must not exceed the exit wall height */
    TA_CRITERION_NONE = 1       /* no containment check (rule sets that have none) */
} ta_criterion;

/* Where a section's entry angles come from (rules key entry_angles). */
typedef enum {
    TA_ENTRY_STATED = 0,        /* the rules' envelope angle_min_deg..angle_max_deg (the default) */
    TA_ENTRY_COMPUTED = 1       /* the worst contact of the ride envelope (ta_ride_envelope_of) */
} ta_entry_angles;

typedef struct {
    char *file;
    char *name;
    char *description;          /* "" if absent */
    ta_speed_basis speed_basis;
    double speed_factor;        /* > 0, multiplies the basis speed */
    double angle_min_deg;       /* entry-angle envelope, 0 < min <= max < 90 */
    double angle_max_deg;
    ta_criterion criterion;
    double margin_m;            /* >= 0, added to the zenith height */
    double com_fraction;        /* (0, 1]: share of the runner's launch speed the centre of mass gets */
    double friction_coeff;      /* [0, 0.2], ice friction assumed in the simulation */
    bool bend_fillets_allowed;  /* false: an inside-wall fillet in a bend is a violation */
    bool has_straight_fillet_radius;
    double straight_fillet_radius_m;      /* required fillet radius in straights */
    double straight_fillet_tolerance_m;   /* allowed deviation from it, >= 0 */
    ta_tolerances min_tol;      /* the least tolerances the audit assumes: a section's own are raised to them */
    double square_corner_radius_m; /* fillets.square_corner_radius, [0, 0.05] m: a (declared or fitted) fillet
                                      radius at or below this is a square corner (default 0: r = 0 only) */
    double profile_coverage_factor; /* fillets.profile_coverage_factor, > 0: a measured profile's fillet radius
                                      tolerance is at least this times the fit's standard error (default 2) */
    /* Speed and load limits: the predicted (or measured) maximum speed
     * and the predicted maximum load, flagged when above. */
    bool has_max_speed;
    double max_speed_mps;
    bool has_max_g_load;
    double max_g_load;
    bool has_design_tolerance;
    double design_tolerance;    /* fraction: design_max below predicted max x (1 - it) is flagged */
    ta_entry_angles entry_angles;
    ta_ride_rules ride;         /* the rules' ride block (defaults: ta_ride_rules_defaults) */
} ta_rules;

/* Load and validate.  On TA_ERR_INPUT every problem found is in diags and *out
 * holds nothing that needs freeing.  Other failures (TA_ERR_IO for a missing
 * file) also add a diagnostic. */
ta_status ta_track_load(const char *path, ta_track *out, ta_diag_list *diags);
ta_status ta_rules_load(const char *path, ta_rules *out, ta_diag_list *diags);

/* Same, from a buffer (used by the fuzzers); name is used in messages. */
ta_status ta_track_parse(const char *name, const char *buf, size_t len, ta_track *out, ta_diag_list *diags);

/* How a track file may name other files.  A section's profile_file is
 * resolved against the track file's folder (the working directory for
 * standard input) and, by default, must stay inside it: an absolute path, a
 * `..` component or a symbolic link that leads outside is refused.
 * profiles_anywhere lifts that (the command line's --allow-outside-profiles).
 * Either way a profile must be a regular file ("-", a FIFO or a device is
 * refused before anything is read). */
typedef struct {
    bool profiles_anywhere;
} ta_track_load_options;

/* ta_track_parse / ta_track_load with options (NULL: the defaults above). */
ta_status ta_track_parse_opt(const char *name, const char *buf, size_t len, const ta_track_load_options *opt,
                             ta_track *out, ta_diag_list *diags);
ta_status ta_track_load_opt(const char *path, const ta_track_load_options *opt, ta_track *out,
                            ta_diag_list *diags);
ta_status ta_rules_parse(const char *name, const char *buf, size_t len, ta_rules *out, ta_diag_list *diags);

/* Whether a parsed document is a rule set rather than a track: it has a
 * top-level key only rule sets have and none only tracks have (a document
 * that does not parse is neither: false, and the track loader says why). */
bool ta_is_rules_document(const char *buf, size_t len);

void ta_track_free(ta_track *t);
void ta_rules_free(ta_rules *r);

#define TA_PROFILE_COVERAGE_DEFAULT 2.0

/* Limits on input size, documented in tracks/README.md. */
#define TA_MAX_FILE_BYTES (16u * 1024u * 1024u)
#define TA_MAX_SECTIONS 100000u

#endif
