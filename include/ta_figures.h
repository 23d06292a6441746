/*
 * ta_figures.h - the data behind a report's figures, computed in the audit
 * layer so that writers only draw (writers format what was computed and compute nothing, ta_report.h).
 *
 * For a section with a fillet, from its finding and the rules:
 *   - the zenith height against the entry angle (the paper's Fig. 6c): a sweep
 *     of TA_FIG_SWEEP_POINTS angles evenly over [0, max(envelope max,
 *     critical + TA_FIG_PAST_CRITICAL_DEG)], with the envelope, the exit wall,
 *     the critical angle, the worst point and, when it lies in the range, the
 *     paper's reconstructed accident angle TA_FIG_REFERENCE_ANGLE_DEG;
 *   - the contact phase at the envelope's worst angle, the flight that sets the
 *     required wall (Fig. 4: normal force and vertical speed against time),
 *     about TA_FIG_HISTORY_SAMPLES samples from ta_sim_run's callback;
 *   - the path up the fillet (a projection of Fig. 5): height above the floor
 *     and distance across from the fillet's toe, against distance along track.
 * The simulation input is rebuilt from the finding exactly as the audit builds
 * it; the history run must reproduce the audit's worst zenith height
 * (TA_ERR_NUMERIC otherwise), which checks that the figures show the audited case.
 * A square corner (fillet radius 0) has no figures (available = false).
 */
#ifndef TA_FIGURES_H
#define TA_FIGURES_H

#include <stdbool.h>
#include <stddef.h>

#include "ta_audit.h"
#include "ta_model.h"
#include "ta_sim.h"

#define TA_FIG_SWEEP_POINTS 121        /* h_z(gamma) curve, angle 0 included */
#define TA_FIG_PAST_CRITICAL_DEG 2.0   /* the sweep extends this far past the critical angle */
#define TA_FIG_REFERENCE_ANGLE_DEG 8.0 /* paper, Results: the accident reconstruction, h_z 1.04 m */
#define TA_FIG_HISTORY_SAMPLES 200     /* samples over the contact phase */
#define TA_FIG_CURVE_POINTS 240        /* the profile's smooth curve and fitted circle */

typedef struct {
    double angle_deg;
    double zenith_height_m;
    ta_event event;
} ta_fig_point;

typedef struct {
    bool available;                 /* false: square corner, nothing is launched */

    /* Fig. 6c: h_z against the entry angle */
    ta_fig_point *sweep;            /* n_sweep points, angles ascending from 0 (h_z 0 at 0 by definition) */
    size_t n_sweep;
    double sweep_max_deg;
    double envelope_min_deg, envelope_max_deg;
    double exit_wall_height_m;
    double threshold_m;             /* exit wall - rules margin: the critical angle's threshold */
    bool has_critical;
    double critical_angle_deg;
    ta_fig_point worst;             /* largest h_z over the envelope (the audit's) */
    bool has_reference;             /* TA_FIG_REFERENCE_ANGLE_DEG lies within [0, sweep_max_deg] */
    ta_fig_point reference;

    /* Fig. 4 and 5: the contact phase at history_angle_deg */
    double history_angle_deg;       /* = the envelope's worst angle */
    ta_sim_result history;          /* the run the samples come from */
    size_t n_samples;
    double *time_ms;                /* n_samples each */
    double *normal_force_kN;
    double *vertical_speed_mps;     /* world vertical, dz/dt */
    double *normal_speed_mps;       /* along the floor normal at the same longitude: what launches
                                       (= vertical speed on a level floor); central differences of
                                       the dense output, 2nd order; the release value is the engine's */
    double *along_m;                /* x: along the track from the entry point O */
    double *height_m;               /* above the floor at the same longitude, along its normal */
    double *across_m;               /* from the fillet's toe towards the inside wall, in the floor plane */
    double fillet_height_m;         /* height of the top of the fillet above the floor */
    double weight_kN;               /* m g, for scale on the force plot */

    /* The measured cross-section (sections with a profile only): the points,
     * the smooth curve simulated, the fitted floor + circle + wall, and where
     * on the curve the runner left the ice at history_angle_deg; profile
     * coordinates (y towards the inside wall, z up), m. */
    bool has_profile;
    size_t n_profile_points;
    double *profile_y_m, *profile_z_m;
    size_t n_curve;                 /* TA_FIG_CURVE_POINTS */
    double *curve_y_m, *curve_z_m;
    double *circle_y_m, *circle_z_m;/* the fit, n_curve points: floor line, arc, wall line */
    double release_v;               /* the history run's last latitude (curve parameter for a profile) */
    double release_y_m, release_z_m;
    double fit_radius_m, fit_radius_stderr_m;

    /* what to do: the nominal exit wall that contains the worst case over the
     * tolerance box (= exit wall - worst_case.margin); the finding's
     * required_wall_height_m when no tolerances */
    double required_wall_over_tolerances_m;
} ta_section_figures;

/* Figures of one finding.  TA_ERR_NUMERIC (msg) if a simulation fails,
 * TA_ERR_NOMEM.  On error *out holds nothing that needs freeing. */
ta_status ta_section_figures_compute(ta_sim *sim, const ta_rules *rules, const ta_finding *f,
                                     ta_section_figures *out, char *msg, size_t msg_len);
void ta_section_figures_free(ta_section_figures *fig);

#endif
