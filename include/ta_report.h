/*
 * ta_report.h - writers: results and findings to text, JSON, CSV, Markdown.
 *
 * Writers format what the engine and the audit computed; they compute nothing.
 * They write to the FILE* they are given (the command line decides whether that
 * is stdout or a temporary file renamed into place).  Numbers are SI unless the
 * key says otherwise (angle_deg).  A non-finite number is never printed: JSON
 * gets null, text gets "n/a" (the engine already refuses to return one).
 */
#ifndef TA_REPORT_H
#define TA_REPORT_H

#include <stdio.h>

#include "ta_audit.h"
#include "ta_profile.h"
#include "ta_search.h"
#include "ta_sensitivity.h"
#include "ta_sim.h"

/* JSON primitives */
void ta_json_string(FILE *out, const char *s);
void ta_json_number(FILE *out, double x);
/* One member of an object: indent, "key": value, after.  indent is the line's
 * indentation ("" inside a line), after what follows the value (",\n", ", ",
 * "\n", "},\n", ...).  The key is the writer's own literal: not escaped. */
void ta_json_key_number(FILE *out, const char *indent, const char *key, double x, const char *after);
void ta_json_key_string(FILE *out, const char *indent, const char *key, const char *s, const char *after);

/* Elasticities as a JSON object body (keys zenith_height_m, critical_angle_deg,
 * zenith_elasticity, critical_angle_elasticity); indent prefixes every line. */
void ta_write_sensitivity_json(FILE *out, const ta_sensitivity *s, const char *indent);

/* One simulation as JSON members at indent: event, contact_time_s,
 * release_latitude_rad, release_height_m, launch_vertical_speed_mps,
 * com_vertical_speed_mps, zenith_height_m, time_to_zenith_s,
 * distance_to_zenith_m, normal_force_entry_N, normal_force_release_N,
 * contact_path_length_m, release_speed_mps, energy_drift_rel, cvode_steps,
 * in that order (a non-finite number is null). */
void ta_write_sim_json(FILE *out, const ta_sim_result *r, const char *indent);
void ta_write_sim_text(FILE *out, const ta_sim_input *in, const ta_sim_result *r);

/* What the physics commands print: `simulate --format json` (the angle, then
 * the simulation's keys), `critical` as JSON or a line of text, `sensitivity`
 * as a table of elasticities and derivatives. */
void ta_write_simulate_json(FILE *out, double angle_deg, const ta_sim_result *r);
void ta_write_critical_json(FILE *out, const ta_critical *c, double wall_height_m, double max_deg);
void ta_write_critical_text(FILE *out, const ta_critical *c, double wall_height_m, double max_deg);
void ta_write_sensitivity_text(FILE *out, const ta_sensitivity *s, double angle_deg, double wall_height_m);

/* Contact-phase time history (CSV with header). */
void ta_write_samples_csv(FILE *out, const ta_sim_sample *s, size_t n);

/* Sweep over entry angles: rows[i] was simulated at angles_deg[i]. */
void ta_write_sweep_json(FILE *out, const double *angles_deg, const ta_sim_result *rows, size_t n);
void ta_write_sweep_csv(FILE *out, const double *angles_deg, const ta_sim_result *rows, size_t n);
void ta_write_sweep_text(FILE *out, const ta_sim_input *in, const double *angles_deg,
                         const ta_sim_result *rows, size_t n);

/* A measured profile's fit (fit-profile) as JSON members at indent: the
 * circle fit (fillet_radius_m, fillet_radius_stderr_m, floor_z_m,
 * floor_cross_slope_rad, wall_y_m, wall_lean_rad, rms_residual_m,
 * non_circularity, n_points), the standard errors of the floor and wall,
 * the fillet's toe and top points, then the noise estimate and the
 * smoothing used (noise_estimate_m, smoothing_lambda). */
void ta_write_profile_fit_json(FILE *out, const ta_profile *p, const char *indent);
void ta_write_profile_fit_text(FILE *out, const ta_profile *p, const char *name);

/* simulate --profile: the entry point O the simulation used, its band, what
 * h_z does over it and the normal force at first contact from the toe's
 * curvature. */
typedef struct {
    double zenith_band_lo_m, zenith_band_hi_m; /* h_z with O at the early and the late end of its band */
    double dhz_dO;                             /* dh_z / dO, central difference, m per m along the curve */
    double normal_force_first_N;               /* m (w^2 kappa_toe + g), w the lateral speed at O */
} ta_profile_entry_result;
void ta_write_profile_entry_text(FILE *out, const ta_profile *p, const ta_profile_entry_result *e);
void ta_write_profile_entry_json(FILE *out, const ta_profile *p, const ta_profile_entry_result *e,
                                 const char *indent);
/* simulate's JSON with the entry point block of a profile (p NULL: none). */
void ta_write_simulate_profile_json(FILE *out, double angle_deg, const ta_sim_result *r, const ta_profile *p,
                                    const ta_profile_entry_result *e);

/* What `speed` prints: a track's prediction p (ta_speed_prediction_compute on t)
 * as JSON (the maxima, the parameters, every sample, every section with a
 * station), CSV (the samples) or text (a summary, the sections, the samples;
 * "the fastest end of every range" when t's speed_model has ranges). */
void ta_write_speed_json(FILE *out, const ta_track *t, const ta_speed_prediction *p);
void ta_write_speed_csv(FILE *out, const ta_speed_prediction *p);
void ta_write_speed_text(FILE *out, const ta_track *t, const ta_speed_prediction *p);

/* What `calibrate` prints: the fit c on t's timing splits as JSON or text. */
void ta_write_calibration_json(FILE *out, const ta_track *t, const ta_calibration *c);
void ta_write_calibration_text(FILE *out, const ta_track *t, const ta_calibration *c);

/* A whole audit run: what the audit reports are written from. */
typedef struct {
    const char *tool_version;
    const ta_rules *rules;
    const ta_track_audit *tracks;
    size_t n_tracks;
    double speed_scale;           /* what-if factor applied on top of the rules (1: none) */
} ta_audit_run;

/* The JSON and text reports.  TA_OK, or TA_ERR_NOMEM when the report could
 * not be written whole (the caller must not take it as written). */
ta_status ta_write_audit_json(FILE *out, const ta_audit_run *run);
ta_status ta_write_audit_text(FILE *out, const ta_audit_run *run);

/* Totals over a run. */
void ta_audit_totals(const ta_audit_run *run, size_t *sections, size_t *pass, size_t *fail);
/* How many tracks of a run fail (ta_track_audit_passes false). */
size_t ta_audit_failing_tracks(const ta_audit_run *run);

#endif
