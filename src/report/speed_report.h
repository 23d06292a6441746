/*
 * speed_report.h - the speed prediction of a track (issue 11) in the audit
 * reports: JSON, text, and the figures of speed and load against station for
 * HTML and Markdown (internal to src/report/).  Writers only: everything shown
 * was computed by the audit (ta_track_audit: profile, flags, calibration).
 */
#ifndef TA_SPEED_REPORT_H
#define TA_SPEED_REPORT_H

#include <stdbool.h>
#include <stdio.h>

#include "facts.h"
#include "ta_audit.h"
#include "ta_report.h"

/* `"flags": [...],` and `"speed_prediction": {...} | null,` lines of a track
 * object; indent prefixes every line. */
void ta_speed_report_json(FILE *out, const ta_track_audit *a, const ta_rules *r, const char *indent);

/* One figure as SVG: speed (or load) against station, with the sections, the
 * limits and the design speed marked.  id: unique in the document ([a-z0-9-]);
 * standalone: a file of its own (XML declaration). */
ta_status ta_speed_report_svg(FILE *out, const ta_track_audit *a, const ta_rules *r, ta_track_fig_kind kind, const char *id,
                      int standalone);

/* A standard error as fmt would print it, or "n/a" when there is none (NaN:
 * no degree of freedom left; ta_calibration_uncertainty_note says why); returns buf. */
const char *ta_speed_report_stderr(char *buf, size_t len, const char *fmt, double x);

/* The facts (facts.h) the speed prediction's JSON shares, the audit's and
 * `speed --format json`'s (and the ride's parameters): the parameters (mass,
 * friction, drag area, air density, gravity), the result's maxima in the
 * order max speed (2), load (2), normal load and lift-off (4), finish (2),
 * and a calibration's: its fit (5), splits, maximum speed (3), last split,
 * extrapolated, degrees of freedom, t95, predictions. */
#define TA_SPEED_PARAM_FACTS 5
#define TA_SPEED_RESULT_FACTS 10
#define TA_CALIBRATION_FACTS 14
void ta_speed_params_facts(const ta_speed_params *p, ta_fact *f);
void ta_speed_result_facts(const ta_speed_result *r, ta_fact *f);
void ta_calibration_facts(const ta_calibration *c, ta_fact *f);
/* `[{"id": ..., "station_m": ..., "predicted_speed_mps": ..., "g_load": ...}, ...]`
 * of the sections with a station (their lines indented by in), and the
 * stations' samples (with normal_g or without). */
void ta_speed_sections_json(FILE *out, const ta_track *t, const ta_speed_prediction *p, const char *in);
void ta_speed_samples_json(FILE *out, const ta_speed_prediction *p, bool normal_g, const char *in);

/* The phrases the text writers share: "mass 90 kg, friction 0.005, drag area
 * 0.1 m^2, air density 1.2 kg/m^3" (with_g: then ", g 9.81 m/s^2"), and
 * `prefix NAME (FILE)` of a track, both from the input escaped for the
 * terminal (ta_text.h).  The phrase returns buf. */
const char *ta_speed_params_text(char *buf, size_t len, const ta_speed_params *p, bool with_g);
void ta_track_name_text(FILE *out, const char *prefix, const ta_track *t);

/* One-line captions (plain text). */
const char *ta_speed_report_caption(ta_track_fig_kind kind);

#endif
