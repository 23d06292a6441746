/*
 * test_ride_audit.c - the audit's computed entry (rules entry_angles: computed;
 * doc/physics.md section 10): the side key, the rules, the input checks and
 * the reports' plumbing.
 *
 * Oracles (exact unless said):
 *   - side: a section without `side:` takes the inside of the curve whose
 *     [start, start + length] holds its station (a left curve's inside is the
 *     left wall: its centre of curvature is on the left); a given side wins;
 *     a section in a straight has none;
 *   - rules: no entry_angles means stated (today's envelope), and the ride
 *     block's defaults are the issue's {60, 0.3, 0.5, 10}; given keys replace
 *     them one by one;
 *   - input checks: computed rules on a track without cross-sections is
 *     TA_ERR_INPUT naming the track and centreline.cross_sections; a section
 *     at a station in a straight without `side:` is TA_ERR_INPUT at the
 *     section's line and column, naming the section and the key;
 *   - reports: computed_entry is null under stated and carries the envelope's
 *     numbers (written back exactly, %.10g) under computed; a section not
 *     reached has nulls for the contact and "reached": false; the margin is
 *     critical - computed angle; the text table shows both angles;
 *   - track flags: the nominal ride's end, then each envelope's overtopping and
 *     leaving the ice in section order, each setting BANK_OVERTOPPED or
 *     AIRBORNE (both fail the track), in JSON and text;
 *   - the audit on a synthetic track (a straight, a left curve banked on the
 *     right, a straight): a section placed at the nominal ride's first contact
 *     gets a computed angle at least the nominal contact's (the box holds the
 *     nominal ride: 1e-6 relative), and is simulated at that angle and the
 *     contact's speed: h_z and the critical angle equal ta_zenith_at and
 *     ta_critical_angle there exactly; a section in the first straight is
 *     NOT_REACHED and passes: on a straight without curvature the lateral
 *     position after t seconds is at most offset + steering x t (a straight
 *     line), 0.05 + 0.05 x 7.2 s = 0.41 m < the toe at 0.7 m; 1 and 2 threads
 *     give the same findings to the bit; under stated rules every
 *     computed_entry is null.
 */
#include <stdlib.h>
#include <string.h>

#include "ta_audit.h"
#include "ta_report.h"
#include "ta_search.h"
#include "test_util.h"

/* A track with a left curve over [100, 160] m and a right one over [200, 260] m. */
static const char TRACK[] =
    "name: ride test\n"
    "centreline:\n"
    "  start_speed: 4.0\n"
    "  grade: [[0.0, 10.0], [400.0, 10.0]]\n"
    "  curves:\n"
    "    - {start: 100.0, length: 60.0, radius: 40.0, direction: left, transition: 10.0}\n"
    "    - {start: 200.0, length: 60.0, radius: 40.0, direction: right, transition: 10.0}\n"
    "speed_model: {friction: 0.004, drag_area: 0.08}\n"
    "turns:\n"
    "  - name: \"1\"\n"
    "    sections:\n"
    "      - {id: in-left, station: 130.0, turn_radius: 40, fillet_radius: 0.1, in_bend: true, exit_wall_height: 1.5}\n"
    "      - {id: in-right, station: 230.0, turn_radius: 40, fillet_radius: 0.1, in_bend: true, exit_wall_height: 1.5}\n"
    "      - {id: given, station: 230.0, side: left, turn_radius: 40, fillet_radius: 0.1, in_bend: false,\n"
    "         exit_wall_height: 1.5}\n"
    "      - {id: edge, station: 160.0, turn_radius: 40, fillet_radius: 0.1, in_bend: true, exit_wall_height: 1.5}\n"
    "      - {id: straight, station: 180.0, turn_radius: 80, fillet_radius: 0.1, in_bend: false,\n"
    "         exit_wall_height: 1.5}\n"
    "      - {id: nowhere, turn_radius: 80, fillet_radius: 0.1, in_bend: false, exit_wall_height: 1.5}\n";

static const char RULES_COMPUTED[] =
    "name: computed\n"
    "speed: {basis: predicted_max}\n"
    "entry_angle_deg: {min: 0.5, max: 12}\n"
    "containment: {criterion: zenith}\n"
    "fillets: {bend_inside_fillets: allowed}\n"
    "entry_angles: computed\n"
    "ride: {window_m: 80, steering_speed_mps: 0.25}\n";

static const char RULES_STATED[] =
    "name: stated\n"
    "speed: {basis: predicted_max}\n"
    "entry_angle_deg: {min: 0.5, max: 12}\n"
    "containment: {criterion: zenith}\n"
    "fillets: {bend_inside_fillets: allowed}\n";

static void load_track(ta_track *t)
{
    ta_diag_list d;
    ta_diag_init(&d);
    ta_status st = ta_track_parse("ride-test.yaml", TRACK, strlen(TRACK), t, &d);
    if (st != TA_OK)
        ta_diag_print_all(stderr, &d);
    assert_int_equal(st, TA_OK);
    ta_diag_free(&d);
}

static void load_rules(const char *text, ta_rules *r)
{
    ta_diag_list d;
    ta_diag_init(&d);
    ta_status st = ta_rules_parse("rules-test.yaml", text, strlen(text), r, &d);
    if (st != TA_OK)
        ta_diag_print_all(stderr, &d);
    assert_int_equal(st, TA_OK);
    ta_diag_free(&d);
}

/* ---- the side key ------------------------------------------------------------------ */

static void test_side_defaults(void **state)
{
    (void)state;
    ta_track t;
    load_track(&t);
    assert_int_equal(t.n_sections, 6);
    const ta_section *s = t.sections;
    assert_true(s[0].has_side); /* in the left curve: its inside */
    assert_int_equal(s[0].side, TA_SIDE_LEFT);
    assert_true(s[1].has_side); /* in the right curve */
    assert_int_equal(s[1].side, TA_SIDE_RIGHT);
    assert_true(s[2].has_side); /* given: wins over the curve's inside */
    assert_int_equal(s[2].side, TA_SIDE_LEFT);
    assert_true(s[3].has_side); /* at the left curve's end: still in it */
    assert_int_equal(s[3].side, TA_SIDE_LEFT);
    assert_false(s[4].has_side); /* a straight: none */
    assert_false(s[5].has_side); /* no station: none */
    ta_track_free(&t);
}

/* Curves end to end: where one ends and the next starts, the earlier one's
 * inside (the rule the loader applies for the audit and `trackaudit ride`:
 * tracks/README.md); either end of a curve is in it, a station just outside
 * every curve is in a straight.  Oracle: the rule as written, station by
 * station. */
static const char TRACK_ADJACENT[] =
    "name: adjacent curves\n"
    "centreline:\n"
    "  start_speed: 4.0\n"
    "  grade: [[0.0, 10.0], [400.0, 10.0]]\n"
    "  curves:\n"
    "    - {start: 100.0, length: 60.0, radius: 40.0, direction: left, transition: 10.0}\n"
    "    - {start: 160.0, length: 60.0, radius: 40.0, direction: right, transition: 10.0}\n"
    "    - {start: 220.0, length: 60.0, radius: 40.0, direction: left, transition: 10.0}\n"
    "speed_model: {friction: 0.004, drag_area: 0.08}\n"
    "turns:\n"
    "  - name: \"1\"\n"
    "    sections:\n"
    "      - {id: a, station: 99.999, turn_radius: 40, fillet_radius: 0.1, in_bend: false, exit_wall_height: 1.5}\n"
    "      - {id: b, station: 100.0, turn_radius: 40, fillet_radius: 0.1, in_bend: true, exit_wall_height: 1.5}\n"
    "      - {id: c, station: 160.0, turn_radius: 40, fillet_radius: 0.1, in_bend: true, exit_wall_height: 1.5}\n"
    "      - {id: d, station: 160.001, turn_radius: 40, fillet_radius: 0.1, in_bend: true, exit_wall_height: 1.5}\n"
    "      - {id: e, station: 220.0, turn_radius: 40, fillet_radius: 0.1, in_bend: true, exit_wall_height: 1.5}\n"
    "      - {id: f, station: 280.0, turn_radius: 40, fillet_radius: 0.1, in_bend: true, exit_wall_height: 1.5}\n"
    "      - {id: g, station: 280.001, turn_radius: 40, fillet_radius: 0.1, in_bend: false, exit_wall_height: 1.5}\n"
    "      - {id: h, station: 0.0, turn_radius: 40, fillet_radius: 0.1, in_bend: false, exit_wall_height: 1.5}\n";

static void test_side_adjacent_curves(void **state)
{
    (void)state;
    ta_track t;
    ta_diag_list d;
    ta_diag_init(&d);
    ta_status st = ta_track_parse("adjacent.yaml", TRACK_ADJACENT, strlen(TRACK_ADJACENT), &t, &d);
    if (st != TA_OK)
        ta_diag_print_all(stderr, &d);
    assert_int_equal(st, TA_OK);
    ta_diag_free(&d);
    assert_int_equal(t.n_sections, 8);
    const struct {
        bool has;
        ta_side side;
    } want[8] = { { false, 0 }, { true, TA_SIDE_LEFT }, { true, TA_SIDE_LEFT }, { true, TA_SIDE_RIGHT },
                  { true, TA_SIDE_RIGHT }, { true, TA_SIDE_LEFT }, { false, 0 }, { false, 0 } };
    for (size_t i = 0; i < 8; i++) {
        if (t.sections[i].has_side != want[i].has)
            fail_msg("section '%s' at %g m: has_side %d, want %d", t.sections[i].id, t.sections[i].station_m,
                     t.sections[i].has_side, want[i].has);
        if (want[i].has && t.sections[i].side != want[i].side)
            fail_msg("section '%s' at %g m: side %s, want %s", t.sections[i].id, t.sections[i].station_m,
                     ta_side_name(t.sections[i].side), ta_side_name(want[i].side));
    }
    ta_track_free(&t);
}

/* ---- the rules ---------------------------------------------------------------------- */

static void test_rules_entry(void **state)
{
    (void)state;
    ta_rules r;
    load_rules(RULES_STATED, &r);
    assert_int_equal(r.entry_angles, TA_ENTRY_STATED);
    expect_near("window_m default", "issue 16", r.ride.window_m, 60.0, 0.0);
    expect_near("lateral_offset_m default", "issue 16", r.ride.lateral_offset_m, 0.3, 0.0);
    expect_near("steering_speed_mps default", "issue 16", r.ride.steering_speed_mps, 0.5, 0.0);
    expect_near("contact_window_m default", "issue 16", r.ride.contact_window_m, 10.0, 0.0);
    ta_rules_free(&r);

    load_rules(RULES_COMPUTED, &r);
    assert_int_equal(r.entry_angles, TA_ENTRY_COMPUTED);
    expect_near("window_m given", "file", r.ride.window_m, 80.0, 0.0);
    expect_near("lateral_offset_m default", "issue 16", r.ride.lateral_offset_m, 0.3, 0.0);
    expect_near("steering_speed_mps given", "file", r.ride.steering_speed_mps, 0.25, 0.0);
    expect_near("contact_window_m default", "issue 16", r.ride.contact_window_m, 10.0, 0.0);
    ta_rules_free(&r);

    assert_int_equal(ta_rules_load("rules/homologation-point-mass.yaml", &r, NULL), TA_OK);
    assert_int_equal(r.entry_angles, TA_ENTRY_COMPUTED);
    ta_rules_free(&r);
    assert_int_equal(ta_rules_load("rules/containment.yaml", &r, NULL), TA_OK);
    assert_int_equal(r.entry_angles, TA_ENTRY_STATED);
    ta_rules_free(&r);
}

/* ---- the input checks ---------------------------------------------------------------- */

static int has_diag(const ta_diag_list *d, const char *path, const char *text, int line)
{
    for (size_t i = 0; i < d->count; i++)
        if ((!path || strcmp(d->items[i].path, path) == 0) && strstr(d->items[i].message, text) &&
            (line < 0 || d->items[i].line == line))
            return 1;
    return 0;
}

static void test_check_inputs(void **state)
{
    (void)state;
    ta_track t;
    ta_rules r;
    load_track(&t);
    load_rules(RULES_COMPUTED, &r);
    ta_diag_list d;
    ta_diag_init(&d);
    /* no cross-sections: the track, the key */
    assert_int_equal(ta_audit_check_ride(&t, &r, &d), TA_ERR_INPUT);
    assert_true(has_diag(&d, "/centreline/cross_sections", "centreline.cross_sections", 0));
    assert_string_equal(d.items[0].file, "ride-test.yaml");
    ta_diag_free(&d);
    ta_diag_init(&d);
    ta_audit_options o;
    ta_audit_options_defaults(&o);
    assert_int_equal(ta_audit_check(&t, &r, &o, &d), TA_ERR_INPUT);
    assert_true(has_diag(&d, "/centreline/cross_sections", "entry_angles: computed", 0));
    ta_diag_free(&d);

    /* with a surface: the straight's section needs a side, at its line */
    ta_ride_cross_section xs = {0.0, {{0.1, 1.2}, {0.1, 1.2}}, 0, 0};
    t.has_surface = true;
    t.surface.floor_width_m = 1.4;
    t.surface.sections = &xs;
    t.surface.n_sections = 1;
    ta_diag_init(&d);
    assert_int_equal(ta_audit_check_ride(&t, &r, &d), TA_ERR_INPUT);
    assert_int_equal(d.count, 1);
    assert_true(has_diag(&d, "", "section 'straight' at station 180 m is in a straight", t.sections[4].line));
    assert_true(has_diag(&d, "", "side: left | right", t.sections[4].line));
    assert_int_equal(d.items[0].col, t.sections[4].col);
    ta_diag_free(&d);
    /* stated rules ask nothing */
    ta_rules st;
    load_rules(RULES_STATED, &st);
    ta_diag_init(&d);
    assert_int_equal(ta_audit_check_ride(&t, &st, &d), TA_OK);
    assert_int_equal(d.count, 0);
    ta_diag_free(&d);
    t.has_surface = false;
    memset(&t.surface, 0, sizeof t.surface);
    ta_rules_free(&st);
    ta_rules_free(&r);
    ta_track_free(&t);
}

/* ---- the reports' plumbing -------------------------------------------------------------- */

static char *run_report(const ta_rules *r, const ta_track_audit *a, ta_status (*write)(FILE *, const ta_audit_run *))
{
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    assert_non_null(f);
    ta_audit_run run = {"test", r, a, 1, 1.0};
    assert_int_equal(write(f, &run), TA_OK);
    fclose(f);
    return buf;
}

static void test_report_plumbing(void **state)
{
    (void)state;
    ta_track t;
    load_track(&t);
    ta_rules r;
    load_rules(RULES_COMPUTED, &r);
    ta_finding f[2];
    memset(f, 0, sizeof f);
    f[0].section = &t.sections[0];
    f[0].pass = true;
    f[0].speed_mps = 31.25;
    f[0].has_critical = true;
    f[0].critical_angle_deg = 9.5;
    f[0].worst_angle_deg = 6.25;
    f[0].critical_search_max_deg = 30.0;
    f[0].has_computed_entry = true;
    f[0].entry_side = TA_SIDE_LEFT;
    f[0].entry = (ta_ride_envelope){.reached = true, .worst_angle_deg = 6.25, .speed_mps = 31.25,
                                    .station_m = 133.5, .lateral_offset_m = -0.125, .lateral_speed_mps = 0.5,
                                    .friction_coeff = 0.004, .drag_area_m2 = 0.08, .rides = 77};
    f[1].section = &t.sections[1];
    f[1].pass = true;
    f[1].flags = TA_FLAG_NOT_REACHED;
    f[1].speed_mps = 30.0;
    f[1].has_computed_entry = true;
    f[1].entry_side = TA_SIDE_RIGHT;
    f[1].entry = (ta_ride_envelope){.reached = false, .rides = 41};
    ta_track_audit a;
    memset(&a, 0, sizeof a);
    a.track = &t;
    a.findings = f;
    a.n_findings = 2;
    a.n_pass = 2;

    char *json = run_report(&r, &a, ta_write_audit_json);
    assert_non_null(strstr(json, "\"entry_angles\": \"computed\""));
    assert_non_null(strstr(json, "\"computed_entry\": {\"worst_angle_deg\": 6.25, \"speed_mps\": 31.25, "
                                 "\"station_m\": 133.5, \"lateral_offset_m\": -0.125, \"lateral_speed_mps\": 0.5, "
                                 "\"rides\": 77, \"reached\": true, \"side\": \"left\""));
    assert_non_null(strstr(json, "\"margin_deg\": 3.25, \"starts\": "));
    assert_non_null(strstr(json, "\"computed_entry\": {\"worst_angle_deg\": null, \"speed_mps\": null, "
                                 "\"station_m\": null, \"lateral_offset_m\": null, \"lateral_speed_mps\": null, "
                                 "\"rides\": 41, \"reached\": false, \"side\": \"right\""));
    assert_non_null(strstr(json, "\"NOT_REACHED\""));
    assert_non_null(strstr(json, "\"ride\": null"));
    free(json);

    char *text = run_report(&r, &a, ta_write_audit_text);
    assert_non_null(strstr(text, "computed"));
    assert_non_null(strstr(text, "6.25      9.50   +3.25"));
    assert_non_null(strstr(text, "not reached"));
    free(text);

    /* stated: null, and today's table */
    ta_rules st;
    load_rules(RULES_STATED, &st);
    f[0].has_computed_entry = f[1].has_computed_entry = false;
    f[1].flags = 0;
    json = run_report(&st, &a, ta_write_audit_json);
    assert_non_null(strstr(json, "\"entry_angles\": \"stated\""));
    const char *p = json;
    int nulls = 0;
    while ((p = strstr(p, "\"computed_entry\": null,")) != NULL) {
        nulls++;
        p++;
    }
    assert_int_equal(nulls, 2);
    free(json);
    ta_rules_free(&st);
    ta_rules_free(&r);
    ta_track_free(&t);
}

/* ---- the track flags from what the rides saw ------------------------------------------------ */

/* The nominal ride's end first, then each envelope in section order; each
 * event sets its flag; a track without a ride has none (exact). */
static void test_ride_events(void **state)
{
    (void)state;
    ta_track t;
    load_track(&t);
    ta_rules r;
    load_rules(RULES_COMPUTED, &r);
    ta_finding f[3];
    memset(f, 0, sizeof f);
    for (int i = 0; i < 3; i++) {
        f[i].section = &t.sections[i];
        f[i].has_computed_entry = true;
    }
    f[0].entry.airborne = true;
    f[0].entry.airborne_station_m = 150.5;
    f[2].entry.overtopped = true;
    f[2].entry.overtop_station_m = 240.25;
    f[2].entry.overtop_side = TA_SIDE_LEFT;
    f[2].entry.overtop_by_m = 0.75;
    ta_track_audit a;
    memset(&a, 0, sizeof a);
    a.track = &t;
    a.findings = f;
    a.n_findings = 3;
    assert_int_equal(ta_audit_ride_events(&a, NULL, 0), TA_OK);
    assert_int_equal(a.n_ride_events, 0); /* no ride: nothing */
    assert_int_equal(a.flags, 0);

    a.has_ride = true;
    a.ride.end = TA_RIDE_END_OVERTOPPED;
    a.ride.end_station_m = 120.0;
    a.ride.end_side = TA_SIDE_RIGHT;
    a.ride.overtop_by_m = 0.5;
    assert_int_equal(ta_audit_ride_events(&a, NULL, 0), TA_OK);
    assert_int_equal(a.n_ride_events, 3);
    assert_int_equal(a.flags, TA_FLAG_BANK_OVERTOPPED | TA_FLAG_AIRBORNE);
    assert_true(ta_track_audit_passes(&a) == false);
    const ta_ride_event *e = a.ride_events;
    assert_int_equal(e[0].kind, TA_RIDE_END_OVERTOPPED);
    assert_int_equal(e[0].section, -1);
    assert_int_equal(e[0].side, TA_SIDE_RIGHT);
    expect_near("nominal overtop", "the ride's end", e[0].station_m, 120.0, 0.0);
    expect_near("nominal overtop by", "the ride's end", e[0].by_m, 0.5, 0.0);
    assert_int_equal(e[1].kind, TA_RIDE_END_AIRBORNE);
    assert_int_equal(e[1].section, 0);
    expect_near("airborne", "section 0's envelope", e[1].station_m, 150.5, 0.0);
    assert_int_equal(e[2].kind, TA_RIDE_END_OVERTOPPED);
    assert_int_equal(e[2].section, 2);
    assert_int_equal(e[2].side, TA_SIDE_LEFT);
    expect_near("overtop by", "section 2's envelope", e[2].by_m, 0.75, 0.0);

    a.n_pass = 3;
    char *json = run_report(&r, &a, ta_write_audit_json);
    assert_non_null(strstr(json, "{\"kind\": \"overtopped\", \"ride\": \"nominal\", \"station_m\": 120, "
                                 "\"side\": \"right\", \"by_m\": 0.5}"));
    assert_non_null(strstr(json, "{\"kind\": \"airborne\", \"ride\": {\"envelope_of\": \"in-left\"}, "
                                 "\"station_m\": 150.5}"));
    assert_non_null(strstr(json, "\"flags\": [\"BANK_OVERTOPPED\", \"AIRBORNE\"]"));
    free(json);
    char *text = run_report(&r, &a, ta_write_audit_text);
    assert_non_null(strstr(text, "off the ice: AIRBORNE: at station 150.5 m, a ride of the envelope of section in-left"));
    assert_non_null(strstr(text, "over a wall: BANK_OVERTOPPED: the right wall at station 120.0 m, rising 0.500 m "
                                 "above its top, the nominal ride (the track fails): "));
    /* issue 24: every section passes, yet the track fails, and says so in its summary and JSON */
    assert_int_equal(a.n_fail, 0);
    assert_non_null(strstr(text, "3 PASS, 0 FAIL; track "));
    assert_non_null(strstr(text, ": FAIL (BANK_OVERTOPPED, AIRBORNE)"));
    free(text);
    json = run_report(&r, &a, ta_write_audit_json);
    assert_non_null(strstr(json, "      \"verdict\": \"FAIL\",\n      \"pass\": 3,"));
    assert_non_null(strstr(json, "\"summary\": {\"verdict\": \"FAIL\", \"tracks\": 1, \"tracks_failing\": 1,"));
    free(json);
    free(a.ride_events);
    ta_rules_free(&r);
    ta_track_free(&t);
}

/* ---- the audit on a synthetic track ------------------------------------------------------ */

static const char TRACK2[] =
    "name: synthetic ride track\n"
    "centreline:\n"
    "  start_speed: 4.0\n"
    "  grade: [[0.0, 10.0], [500.0, 10.0]]\n"
    "  curves:\n"
    "    - {start: 150.0, length: 80.0, radius: 60.0, direction: left, transition: 15.0}\n"
    "speed_model: {friction: [0.003, 0.005], drag_area: [0.06, 0.10]}\n"
    "turns:\n"
    "  - name: \"1\"\n"
    "    sections:\n"
    "      - {id: exit, station: 300.0, side: left, turn_radius: 1000, fillet_radius: 0.1, in_bend: false,\n"
    "         slope: 0.0997, exit_wall_height: 1.5}\n";

static const char RULES2[] =
    "name: computed, small box\n"
    "speed: {basis: predicted_max}\n"
    "entry_angle_deg: {min: 0.5, max: 12}\n"
    "containment: {criterion: zenith}\n"
    "fillets: {bend_inside_fillets: allowed}\n"
    "entry_angles: computed\n"
    "ride: {window_m: 60, lateral_offset_m: 0.05, steering_speed_mps: 0.05, contact_window_m: 10}\n";

/* Fillets of 0.1 m and 1.5 m walls, a 2.5 m bank on the curve's outside
 * (right), kept to the curve's end and blended out over the 50 m after it. */
static ta_ride_cross_section XS2[] = {
    {0.0, {{0.1, 1.5}, {0.1, 1.5}}, 0, 0},   {150.0, {{0.1, 1.5}, {0.1, 1.5}}, 0, 0},
    {165.0, {{0.1, 1.5}, {2.5, 3.0}}, 0, 0}, {230.0, {{0.1, 1.5}, {2.5, 3.0}}, 0, 0},
    {280.0, {{0.1, 1.5}, {0.1, 1.5}}, 0, 0},
};

static void load_track2(ta_track *t)
{
    ta_diag_list d;
    ta_diag_init(&d);
    ta_status st = ta_track_parse("synthetic-ride.yaml", TRACK2, strlen(TRACK2), t, &d);
    if (st != TA_OK)
        ta_diag_print_all(stderr, &d);
    assert_int_equal(st, TA_OK);
    ta_diag_free(&d);
    t->has_surface = true;
    t->surface.floor_width_m = 1.4;
    t->surface.sections = XS2;
    t->surface.n_sections = sizeof XS2 / sizeof XS2[0];
}

static void free_track2(ta_track *t)
{
    t->has_surface = false; /* the surface is static here */
    memset(&t->surface, 0, sizeof t->surface);
    ta_track_free(t);
}

static ta_status audit_with(ta_sim *sim, const ta_track *t, const ta_rules *r, int threads, ta_track_audit *a)
{
    ta_audit_options o;
    ta_audit_options_defaults(&o);
    o.sensitivity = false;
    o.threads = threads;
    ta_diag_list d;
    ta_diag_init(&d);
    ta_status st = ta_audit_track(sim, t, r, &o, a, &d);
    if (st != TA_OK)
        ta_diag_print_all(stderr, &d);
    ta_diag_free(&d);
    return st;
}

static void test_audit_synthetic(void **state)
{
    (void)state;
    ta_track t;
    ta_rules r;
    load_track2(&t);
    load_rules(RULES2, &r);
    char msg[256];
    ta_sim *sim = NULL;
    assert_int_equal(ta_sim_create(NULL, &sim, msg, sizeof msg), TA_OK);
    ta_track_audit a, b;
    assert_int_equal(audit_with(sim, &t, &r, 1, &a), TA_OK);
    assert_true(a.has_ride);
    /* the surface's locations: the left wall's fillet all along (named by
     * the section 'exit'), the right wall's before and after its bank */
    const ta_finding *fx = NULL;
    for (size_t i = 0; i < a.n_findings; i++)
        if (strcmp(a.findings[i].section->id, "exit") == 0)
            fx = &a.findings[i];
    assert_non_null(fx);
    assert_true(a.n_findings >= 3);
    assert_true(fx->section->derived);
    expect_near("location start", "the left fillet's stretch", fx->section->station_from_m, 0.0, 0.0);
    expect_near("location end", "the left fillet's stretch", fx->section->station_to_m, 500.0, 0.0);

    assert_true(fx->has_computed_entry);
    assert_true(fx->entry.reached);
    expect_near("angle tested", "the computed entry, at both ends", fx->angle_lo_deg, fx->entry.worst_angle_deg, 0.0);
    expect_near("angle tested", "the computed entry, at both ends", fx->angle_hi_deg, fx->entry.worst_angle_deg, 0.0);
    expect_near("speed", "the contact's, factor 1", fx->speed_mps, fx->entry.speed_mps, 0.0);
    ta_sim_input in;
    ta_audit_section_input(fx->section, &r, fx->speed_mps, &in);
    ta_sim_result z;
    assert_int_equal(ta_zenith_at(sim, &in, fx->entry.worst_angle_deg, &z), TA_OK);
    expect_near("h_z", "ta_zenith_at at the judged contact and its station's geometry", fx->worst_zenith_height_m,
                z.zenith_height_m, 0.0);
    /* the judged contact is the worst (h_z - h_w): no contact of the nominal
     * ride (a ride of the box) on that wall is worse */
    ta_ride_result nom;
    assert_int_equal(ta_audit_nominal_ride(&t, NULL, &nom, msg, sizeof msg), TA_OK);
    int seen = 0;
    for (size_t i = 0; i < nom.n_contacts; i++) {
        const ta_ride_contact *c = &nom.contacts[i];
        if (c->side != TA_SIDE_LEFT)
            continue;
        ta_section g = *fx->section;
        ta_location_geometry_at(&t, TA_SIDE_LEFT, c->station_m, &g);
        ta_audit_section_input(&g, &r, c->speed_mps, &in);
        assert_int_equal(ta_zenith_at(sim, &in, fmax(c->entry_angle_deg, TA_MIN_ENTRY_ANGLE_DEG), &z), TA_OK);
        double excess = z.zenith_height_m - g.exit_wall_height_m;
        if (!(fx->worst_zenith_height_m - fx->exit_wall_height_m >= excess - 1e-9))
            fail_msg("the nominal ride's contact at %g m (%g deg) has h_z - h_w %.9g m, above the judged %.9g m",
                     c->station_m, c->entry_angle_deg, excess, fx->worst_zenith_height_m - fx->exit_wall_height_m);
        seen++;
    }
    assert_true(seen > 0);
    ta_ride_result_free(&nom);
    ta_critical cr;
    ta_audit_section_input(fx->section, &r, fx->speed_mps, &in);
    assert_int_equal(ta_critical_angle(sim, &in, fx->exit_wall_height_m - r.margin_m, fx->critical_search_max_deg,
                                       &cr, msg, sizeof msg), TA_OK);
    assert_int_equal(fx->has_critical, cr.found);
    if (cr.found)
        expect_near("critical angle", "ta_critical_angle at the contact's speed", fx->critical_angle_deg,
                    cr.angle_deg, 0.0);
    assert_int_equal(fx->pass, fx->containment_margin_m > 0.0);

    /* issue 24: the section that names the location moved 10.4 m along it
     * judges the same location: the same contact, the same verdict (with a
     * +-10 m contact window it became NOT_REACHED and passed) */
    {
        ta_track_audit m;
        const double was = t.sections[0].station_m;
        t.sections[0].station_m = was + 10.4;
        assert_int_equal(audit_with(sim, &t, &r, 1, &m), TA_OK);
        t.sections[0].station_m = was;
        const ta_finding *fm = NULL;
        for (size_t i = 0; i < m.n_findings; i++)
            if (strcmp(m.findings[i].section->id, "exit") == 0)
                fm = &m.findings[i];
        assert_non_null(fm);
        assert_int_equal(fm->pass, fx->pass);
        assert_int_equal(fm->flags, fx->flags);
        assert_memory_equal(&fm->entry, &fx->entry, sizeof fm->entry);
        assert_memory_equal(&fm->worst_zenith_height_m, &fx->worst_zenith_height_m, sizeof(double));
        ta_track_audit_free(&m);
    }

    /* 2 threads: the same findings to the bit */
    assert_int_equal(audit_with(sim, &t, &r, 2, &b), TA_OK);
    for (size_t i = 0; i < a.n_findings; i++) {
        const ta_finding *p = &a.findings[i], *q = &b.findings[i];
        assert_int_equal(p->flags, q->flags);
        assert_memory_equal(&p->entry, &q->entry, sizeof p->entry);
        assert_memory_equal(&p->worst_zenith_height_m, &q->worst_zenith_height_m, sizeof(double));
        assert_memory_equal(&p->critical_angle_deg, &q->critical_angle_deg, sizeof(double));
    }
    assert_int_equal(a.flags, b.flags);
    assert_int_equal(a.n_ride_events, b.n_ride_events);
    ta_track_audit_free(&b);

    /* stated: no computed entry, null in JSON */
    ta_rules st;
    load_rules(RULES_STATED, &st);
    assert_int_equal(audit_with(sim, &t, &st, 1, &b), TA_OK);
    assert_false(b.has_ride);
    char *json = run_report(&st, &b, ta_write_audit_json);
    const char *p = json;
    int nulls = 0;
    while ((p = strstr(p, "\"computed_entry\": null,")) != NULL) {
        nulls++;
        p++;
    }
    assert_int_equal(nulls, 1);   /* stated angles judge the declared section alone */
    assert_non_null(strstr(json, "\"ride\": null"));
    free(json);
    ta_track_audit_free(&b);
    ta_rules_free(&st);

    ta_track_audit_free(&a);
    ta_sim_free(sim);
    ta_rules_free(&r);
    free_track2(&t);
}

/* ---- the reach margin (issue 24): a 12 cm wall no ride of the box reaches ----------------- */

/* A straight: the left wall a 0.6 m bank but for a 10 cm fillet at
 * 100-120 m, opposite which the right wall is 12 cm high. */
static const char TRACK3[] =
    "name: straight, a 12 cm wall\n"
    "centreline:\n"
    "  start_speed: 20.0\n"
    "  grade: [[0.0, 10.0], [200.0, 10.0]]\n"
    "  floor_width: 1.4\n"
    "  cross_sections:\n"
    "    - {station: 0.0, left: {corner_radius: 0.6, height: 1.0}, right: {corner_radius: 0.1, height: 1.0}}\n"
    "    - {station: 90.0, left: {corner_radius: 0.6, height: 1.0}, right: {corner_radius: 0.1, height: 1.0}}\n"
    "    - {station: 95.0, left: {corner_radius: 0.35, height: 1.0}, right: {corner_radius: 0.1, height: 0.12}}\n"
    "    - {station: 100.0, left: {corner_radius: 0.1, height: 1.0}, right: {corner_radius: 0.1, height: 0.12}}\n"
    "    - {station: 120.0, left: {corner_radius: 0.1, height: 1.0}, right: {corner_radius: 0.1, height: 0.12}}\n"
    "    - {station: 125.0, left: {corner_radius: 0.35, height: 1.0}, right: {corner_radius: 0.1, height: 0.12}}\n"
    "    - {station: 130.0, left: {corner_radius: 0.6, height: 1.0}, right: {corner_radius: 0.1, height: 1.0}}\n"
    "speed_model: {friction: 0.004, drag_area: 0.08}\n"
    "turns:\n"
    "  - name: \"1\"\n"
    "    sections:\n"
    "      - {id: low, station: 110.0, side: left, turn_radius: 1000, fillet_radius: 0.1, in_bend: false,\n"
    "         slope: 0.0997, exit_wall_height: 0.12}\n";

/* rides from 10 m before: +-0.32 m/s drift at most 0.55 m in the 1.5 s to the
 * fillet's end, short of the 0.7 m to its toe */
static const char RULES3[] =
    "name: computed, short window\n"
    "speed: {basis: predicted_max}\n"
    "entry_angle_deg: {min: 0.5, max: 12}\n"
    "containment: {criterion: zenith}\n"
    "fillets: {bend_inside_fillets: allowed}\n"
    "entry_angles: computed\n"
    "ride: {window_m: 10, lateral_offset_m: 0.05, steering_speed_mps: 0.32, contact_window_m: 5}\n";

static void test_reach_margin(void **state)
{
    (void)state;
    ta_track t;
    ta_rules r;
    ta_diag_list d;
    ta_diag_init(&d);
    ta_status st = ta_track_parse("straight-low.yaml", TRACK3, strlen(TRACK3), &t, &d);
    if (st != TA_OK)
        ta_diag_print_all(stderr, &d);
    assert_int_equal(st, TA_OK);
    ta_diag_free(&d);
    load_rules(RULES3, &r);
    char msg[256];
    ta_sim *sim = NULL;
    assert_int_equal(ta_sim_create(NULL, &sim, msg, sizeof msg), TA_OK);
    ta_track_audit a;
    assert_int_equal(audit_with(sim, &t, &r, 1, &a), TA_OK);
    /* the left fillet, named 'low': no ride of the box reaches it; it passes
     * as not reached, with its margin */
    const ta_finding *f = NULL;
    for (size_t i = 0; i < a.n_findings; i++)
        if (strcmp(a.findings[i].section->id, "low") == 0)
            f = &a.findings[i];
    assert_non_null(f);
    {
        const ta_ride_envelope *e = &f->entry;
        assert_true(f->has_computed_entry);
        assert_false(e->reached);
        assert_true(f->flags & TA_FLAG_NOT_REACHED);
        assert_true(f->pass);
        assert_true(f->has_critical);
        assert_true(e->reach_found);
        expect_near("reach limit", "5 x the box's lateral speed", e->reach_limit_mps, 1.6, 1e-12);
        /* oracle: on a flat floor in a straight the lateral speed is kept
         * until the contact, so a ride meets the wall at atan(w / u): the
         * margin is u tan(critical angle), u the speed at the fillet (the
         * section 9 prediction, the same point mass in a straight) */
        double tc = tan(f->critical_angle_deg * M_PI / 180.0), u_lo = INFINITY, u_hi = 0.0;
        assert_true(a.has_speed_prediction);
        for (size_t k = 0; k < a.speed_prediction.n_samples; k++) {
            const ta_speed_sample *q = &a.speed_prediction.samples[k];
            if (q->station_m >= 95.0 && q->station_m <= 125.0) {
                u_lo = fmin(u_lo, q->speed_mps);
                u_hi = fmax(u_hi, q->speed_mps);
            }
        }
        if (!(e->reach_margin_mps >= u_lo * tc && e->reach_margin_mps <= u_hi * tc))
            fail_msg("%s: reach margin %.6g m/s, critical angle %.4g deg: expected u tan(critical), u %.4g-%.4g m/s "
                     "(the speed prediction at 95-125 m)", f->section->id, e->reach_margin_mps, f->critical_angle_deg,
                     u_lo, u_hi);
        /* and no larger than the box's bound could show: above it */
        assert_true(e->reach_margin_mps > r.ride.steering_speed_mps);
    }
    /* the JSON carries it */
    char *json = run_report(&r, &a, ta_write_audit_json);
    assert_non_null(strstr(json, "\"reach_margin_mps\": 1."));
    assert_non_null(strstr(json, "\"reach_margin_limit_mps\": 1.6,"));
    free(json);
    char *text = run_report(&r, &a, ta_write_audit_text);
    assert_non_null(strstr(text, "reach margin: a lateral speed of "));
    free(text);
    ta_track_audit_free(&a);
    ta_sim_free(sim);
    ta_rules_free(&r);
    ta_track_free(&t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_side_defaults),
        cmocka_unit_test(test_side_adjacent_curves),
        cmocka_unit_test(test_rules_entry),
        cmocka_unit_test(test_check_inputs),
        cmocka_unit_test(test_report_plumbing),
        cmocka_unit_test(test_ride_events),
        cmocka_unit_test(test_audit_synthetic),
        cmocka_unit_test(test_reach_margin),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
