/*
 * ta_report.h - writers: results and findings to text, JSON, CSV, Markdown;
 * the data behind a report's figures ("figures", below); and the full audit
 * report, one HTML file or Markdown with SVG figures ("the report document").
 *
 * Writers format what the engine and the audit computed; they compute nothing.
 * They write to the FILE* they are given (the command line decides whether that
 * is stdout or a temporary file renamed into place).  Numbers are SI unless the
 * key says otherwise (angle_deg).  A non-finite number is never printed: JSON
 * gets null, text gets "n/a" (the engine already refuses to return one).
 */
#ifndef TA_REPORT_H
#define TA_REPORT_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#include "ta_audit.h"
#include "ta_model.h"
#include "ta_profile.h"
#include "ta_search.h"
#include "ta_sim.h"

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
    double normal_force_first_stderr_N;        /* its standard error, m w^2 se(kappa_toe) (NaN: unknown) */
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

/* What `ride` prints: the ride r from st over track t as JSON (its end, the
 * contacts, banks and samples, the parameters), CSV (the samples) or text (the
 * line through each curve, the banks, the contacts).  A contact is matched to
 * the section of t on its wall nearest it within window_m (the first in the
 * file among equally near ones; none: null in JSON, "-" in text).  TA_OK, or
 * TA_ERR_NOMEM before anything is written. */
ta_status ta_write_ride_json(FILE *out, const ta_track *t, const ta_ride_start *st, const ta_ride_result *r,
                             double window_m);
ta_status ta_write_ride_csv(FILE *out, const ta_ride_start *st, const ta_ride_result *r);
ta_status ta_write_ride_text(FILE *out, const ta_track *t, const ta_ride_start *st, const ta_ride_result *r,
                             double window_m);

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
/* The CSV report: a header row, then one row per judged item (each section
 * of each track) with the JSON report's keys for it as columns (a nested
 * object's keys prefixed with its name: worst_case_margin_m), numbers as in
 * the JSON, an empty field for its null; RFC 4180 quoting. */
ta_status ta_write_audit_csv(FILE *out, const ta_audit_run *run);

/* Totals over a run. */
void ta_audit_totals(const ta_audit_run *run, size_t *sections, size_t *pass, size_t *fail);
/* How many tracks of a run fail (ta_track_audit_passes false). */
size_t ta_audit_failing_tracks(const ta_audit_run *run);

/* ---- figures --------------------------------------------------------------
 * The data behind a report's figures, computed in the audit layer
 * (src/audit/figures.c) so that writers only draw.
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

/* ---- the report document ---------------------------------------------------
 * The full audit report: an audit run, the data of its figures and its audit
 * trail, written as one self-contained HTML file or as Markdown with the
 * figures as SVG files beside it.
 *
 * Like every writer these format what the audit computed and compute
 * nothing.  The output depends only on the document: the date is the
 * one the caller puts in the trail (SOURCE_DATE_EPOCH when set), so the same
 * inputs give byte-identical reports.  Text from input files is escaped.
 */

/* One input file and the digest of its bytes. */
typedef struct {
    const char *path;                    /* as given */
    char sha256[TA_SHA256_HEX_LEN + 1];  /* lowercase hex, as sha256sum prints it */
} ta_trail_file;

/* What a reviewer needs to reproduce the run. */
typedef struct {
    const char *date_utc;                /* ISO 8601, UTC: "2024-01-01T00:00:00Z" */
    ta_trail_file rules;
    const ta_trail_file *tracks;         /* tracks[i] for run->tracks[i] */
    ta_sim_settings sim;                 /* integrator settings used */
} ta_audit_trail;

typedef struct {
    const ta_audit_run *run;
    const ta_audit_trail *trail;                 /* NULL: no trail section */
    ta_section_figures *const *figures;          /* figures[i][k] for run->tracks[i].findings[k]; NULL: none */
    const char *figure_base;                     /* Markdown: figure files are named after this
                                                    (ta_figure_file_name); NULL: no figure links */
} ta_report_doc;

typedef enum { TA_FIG_ZENITH, TA_FIG_FORCE, TA_FIG_VSPEED, TA_FIG_PATH, TA_FIG_PROFILE, TA_FIG_KIND_COUNT } ta_fig_kind;

/* The figure kind is drawn for this section: every kind for a section with
 * figures, the profile only for a measured cross-section. */
bool ta_fig_applies(const ta_section_figures *fig, ta_fig_kind kind);

const char *ta_fig_kind_name(ta_fig_kind k); /* "zenith", "force", "vspeed", "path", "profile" */

/* Deterministic, filesystem-safe name of one figure file:
 *   BASE-N-ID-KIND.svg
 * N the section's 1-based number in the report (across all its tracks), ID the
 * section id with every byte outside [A-Za-z0-9._] replaced by '_' (a '-' too)
 * and cut to 40 bytes, BASE with every byte outside [A-Za-z0-9._-] replaced by
 * '_' and cut to 100 bytes.  ID and KIND hold no '-', so a name is read from
 * the right unambiguously: figures of different tracks never share a name
 * (track a, section b-1-c and track a-1-b, section c: a-1-b_1_c-... and
 * a-1-b-1-c-...).  Returns 0, or -1 if buf is too small. */
int ta_figure_file_name(char *buf, size_t len, const char *base, size_t number, const char *section_id,
                        ta_fig_kind kind);
/* "BASE-" as ta_figure_file_name spells it: every figure of that base starts so. */
int ta_figure_name_prefix(char *buf, size_t len, const char *base);
/* Whether rest (len bytes, after the prefix and before ".svg") has the shape
 * N-ID-KIND of a figure name, so that it belongs to that base and no other. */
int ta_figure_name_rest(const char *rest, size_t len);

/* The figures of a track with a centreline: speed and load against
 * station.  Their files are BASE-N-centreline-KIND.svg, N the track's 1-based
 * number in the report and KIND "speed" or "load" (kinds no section figure
 * has, so the names never meet a section's). */
/* With a ride (rules entry_angles: computed, doc/physics.md section 10) a track
 * also has: the plan view with the nominal ride's line ("plan"), the height
 * reached on each wall against station with the walls' heights ("walls"), and
 * each section's worst computed entry angle against its critical angle ("entry"). */
typedef enum {
    TA_TRACK_FIG_SPEED, TA_TRACK_FIG_LOAD, TA_TRACK_FIG_PLAN, TA_TRACK_FIG_WALLS, TA_TRACK_FIG_ENTRY,
    TA_TRACK_FIG_KIND_COUNT
} ta_track_fig_kind;
const char *ta_track_fig_kind_name(ta_track_fig_kind k); /* "speed", "load", "plan", "walls", "entry" */
/* The figure is drawn for this track: speed and load with a prediction, the
 * ride's three with a ride. */
bool ta_track_fig_applies(const ta_track_audit *a, ta_track_fig_kind k);
int ta_track_figure_file_name(char *buf, size_t len, const char *base, size_t track_number, ta_track_fig_kind kind);
/* A track's figure as a standalone SVG file (nothing when it does not apply). */
ta_status ta_write_track_figure_svg(FILE *out, const ta_report_doc *doc, size_t track, ta_track_fig_kind kind);

/* Total sections before track i: section k of track i is number offset + k + 1. */
size_t ta_doc_section_offset(const ta_report_doc *doc, size_t track);

/* TA_OK, or TA_ERR_NOMEM when a part could not be written (a figure, the
 * ride's banks): the document is not whole and must not be kept. */
ta_status ta_write_audit_html(FILE *out, const ta_report_doc *doc);
ta_status ta_write_audit_md_doc(FILE *out, const ta_report_doc *doc);

/* An audit report format: the table is src/report/formats.c. */
typedef struct {
    const char *name;      /* the --format value: "html" */
    const char *extension; /* of its file in the reports directory, without the dot: "html", "txt" */
    ta_status (*write)(FILE *out, const ta_report_doc *doc); /* TA_OK, or why it is not whole */
    bool needs_figures;    /* the figures are computed for it (doc->figures) */
    bool figure_files;     /* its figures are SVG files beside the report (named after doc->figure_base) */
} ta_report_format;

extern const ta_report_format ta_report_formats[]; /* the first is the default */
extern const size_t ta_report_format_count;

/* The format called name, or NULL. */
const ta_report_format *ta_report_format_find(const char *name);

/* One figure of section k of track i as a standalone SVG file (nothing is
 * written for a section whose figures are not available). */
void ta_write_figure_svg(FILE *out, const ta_report_doc *doc, size_t track, size_t k, ta_fig_kind kind);

#endif
