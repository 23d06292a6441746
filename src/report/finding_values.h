/*
 * finding_values.h - the values of a finding that the reports derive rather
 * than copy (internal to src/report/): which stations, which worst case, which
 * reach margin a report shows.  The JSON and CSV reports both take them from
 * here, so that one judged item reads the same in both (the text, Markdown
 * and HTML reports take a measured profile's frame and units from here too).
 */
#ifndef TA_REPORT_FINDING_VALUES_H
#define TA_REPORT_FINDING_VALUES_H

#include <stdbool.h>
#include <stddef.h>

#include "facts.h"
#include "ta_audit.h"

/* A number a finding does not have is NAN (JSON null, an empty CSV field). */
typedef struct {
    double station_m, station_from_m, station_to_m; /* a point location: from = to = station */
    const char *worst_event;                        /* "square_corner" for a square corner */
    double critical_angle_deg;
    double height_at_exit_wall_m;
    /* the worst case over the tolerance box; without tolerances the nominal
     * result (computed false) */
    bool worst_case_computed;
    double worst_case_margin_m, worst_case_zenith_height_m, worst_case_critical_angle_deg;
    /* a location no ride reaches: by how much the steering speed would have
     * to grow (NAN: reached, no critical angle, or none up to the limit) */
    double reach_margin_mps, reach_margin_limit_mps;
    /* the computed entry's search (NAN without a computed entry): the worst
     * angle's change over its last refinement, and, steered by a judge, the
     * judged value's (h_z + margin - h_w, m) */
    double entry_converged_deg, entry_converged_m;
    /* the sled's errors box point of the worst contact (NAN under the point
     * mass, without a computed entry, or not reached; the kick's station NAN
     * without a kick): entry_sled says the JSON writes them */
    bool entry_sled;
    double entry_late_steer_s, entry_heading_kick_deg, entry_kick_station_m, entry_aim_offset_m, entry_grip;
    /* a measured profile (issue 25; NAN, false and "" without one): the
     * scanner frame's tilt its floor and wall lines show (deg; 0 when they
     * show none), whether the points were levelled by it (above 3 standard
     * errors and TA_PROFILE_MIN_TILT_RAD), and the warning about its units */
    bool has_profile;
    /* its entry point O (y, z; no -0.0000 at 4 decimals) and the normal force
     * at first contact at the worst angle, from the curvature at its toe,
     * with its standard error (N) */
    double profile_entry_y_m, profile_entry_z_m, first_contact_N, first_contact_stderr_N;
    double profile_frame_tilt_deg;
    bool profile_frame_levelled;
    char profile_unit_warning[512];
} ta_finding_values;

void ta_finding_values_get(const ta_finding *f, ta_finding_values *v);

/* A finding's facts (facts.h), in the CSV report's column order; the JSON
 * report writes them in its own order by these indices, and the groups from
 * FV_GEOMETRY, FV_WORST_CASE and FV_ENTRY as objects of their own (the CSV
 * prefixes their keys with the object's name). */
enum {
    FV_ID, FV_TURN, FV_SIDE, FV_STATION, FV_STATION_FROM, FV_STATION_TO, FV_DERIVED, FV_CURVE, FV_VERDICT, FV_FLAGS,
    FV_SPEED, FV_CRITICAL, FV_CRITICAL_MAX, FV_WORST_ANGLE, FV_WORST_EVENT, FV_WORST_ZENITH, FV_LAUNCH,
    FV_LANDINGS, FV_LANDING_LOSS, FV_EXIT_WALL, FV_REQUIRED, FV_NOMINAL_REQUIRED, FV_CONTAINMENT,
    FV_HEIGHT_AT_WALL, FV_IMPACT_SPEED, FV_IMPACT_FALL,
    FV_GEOMETRY,                       /* turn_radius_m, fillet_radius_m, slope_rad, in_bend */
    FV_WORST_CASE = FV_GEOMETRY + 4,   /* computed, margin_m, zenith_height_m, critical_angle_deg */
    FV_ENTRY = FV_WORST_CASE + 4,      /* reached, worst_angle_deg, speed_mps, station_m, margin_deg,
                                          converged_deg, converged_m, then the sled's box point (5) */
    FV_ENTRY_SLED = FV_ENTRY + 7,
    FV_REACH = FV_ENTRY_SLED + 5,      /* reach_margin_mps, reach_margin_limit_mps */
    FV_PROFILE = FV_REACH + 2,         /* profile_frame_tilt_deg, profile_frame_levelled, profile_unit_warning */
    FV_SIMULATIONS = FV_PROFILE + 3,
    FV_COUNT
};

typedef struct {
    ta_finding_values v;
    char flags[512]; /* FV_FLAGS's text: the names, separated by spaces */
    ta_fact fact[FV_COUNT];
} ta_finding_facts;

void ta_finding_facts_get(const ta_finding *f, ta_finding_facts *ff);
/* The critical angle as the tables show it: "17.45", else no_fillet for a
 * square corner, else no_critical, a printf format taking the search's end
 * in degrees ("none<=30"); NULL spellings write "".  Returns buf. */
const char *ta_finding_critical_text(char *buf, size_t len, const ta_finding *f, const char *no_fillet,
                                     const char *no_critical);
/* A measured profile's frame tilt as the text, Markdown and HTML reports say
 * it: the value ("+0.500 deg") and what was done ("levelled (...)"); "" and
 * "" without a profile. */
void ta_finding_frame_tilt_text(const ta_finding_values *v, char *value, size_t vlen, char *remark, size_t rlen);

#endif
