/*
 * finding_values.h - the values of a finding that the reports derive rather
 * than copy (internal to src/report/): which stations, which worst case, which
 * reach margin a report shows.  The JSON and CSV reports both take them from
 * here, so that one judged item reads the same in both.
 */
#ifndef TA_REPORT_FINDING_VALUES_H
#define TA_REPORT_FINDING_VALUES_H

#include <stdbool.h>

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
} ta_finding_values;

void ta_finding_values_get(const ta_finding *f, ta_finding_values *v);

#endif
