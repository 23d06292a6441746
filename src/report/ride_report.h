/*
 * ride_report.h - the ride (rules entry_angles: computed; doc/physics.md
 * section 10) in the audit reports: a section's computed entry and the
 * track's nominal ride and events in JSON and text, and the ride's three
 * figures (plan, walls, entry) for HTML and Markdown (internal to src/report/).
 * Writers only: the audit computed everything shown (ta_track_audit.ride,
 * ride_events, ta_finding.entry).
 */
#ifndef TA_RIDE_REPORT_H
#define TA_RIDE_REPORT_H

#include <stdio.h>

#include "ta_audit.h"
#include "ta_report.h"

/* One contact's members, `"station_m": X, "side": "left", "speed_mps": X,
 * "entry_angle_deg": X` (no braces: the ride command adds its section), and
 * one bank as an object: what the audit's JSON and `ride --format json` share. */
void ta_ride_contact_json(FILE *out, const ta_ride_contact *c);
void ta_ride_bank_json(FILE *out, const ta_ride_bank *b);

/* `"ride": {...} | null,` of a track object. */
void ta_ride_report_json(FILE *out, const ta_track_audit *a, const char *in);

/* The margin of the worst computed angle to the critical angle, in degrees, as
 * the tables show it: "+2.31", ">23.50" (no critical angle up to the search's
 * end), "-" (not reached, or no computed entry).  Both return buf. */
const char *ta_ride_margin_text(char *buf, size_t len, const ta_finding *f);
/* The worst computed angle as the tables show it: "5.12", "not reached", "stated" (no station). */
const char *ta_ride_angle_text(char *buf, size_t len, const ta_finding *f);

/* The ride's banks in station order (then left before right): idx[0..n) of
 * r->banks, n = r->n_banks; idx NULL or too small (cap) gives 0. */
size_t ta_ride_bank_order(const ta_ride_result *r, size_t *idx, size_t cap);

/* The bank the nominal ride rides in the curve [a, b] (stations): of the
 * banks it reached (from_m up to its end), the one overlapping [a, b] most
 * (then the higher reached), as an index of r->banks; -1 when none.  order:
 * ta_ride_bank_order's n indices. */
long ta_ride_curve_bank(const ta_ride_result *r, const size_t *order, size_t n, double a, double b);

/* Any track figure as SVG (speed and load: ta_speed_report_svg; the ride's: here).
 * TA_ERR_NOMEM when it cannot be drawn (nothing is written). */
ta_status ta_track_figure_svg(FILE *out, const ta_track_audit *a, const ta_rules *r, ta_track_fig_kind kind,
                           const char *id, int standalone);

/* One-line caption of a ride figure (plain text). */
const char *ta_ride_report_caption(ta_track_fig_kind kind);

#endif
