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
 *     critical - computed angle; the text table shows both angles.
 */
#include <stdlib.h>
#include <string.h>

#include "ta_audit.h"
#include "ta_report.h"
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

    assert_int_equal(ta_rules_load("rules/homologation.yaml", &r, NULL), TA_OK);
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

static char *run_report(const ta_rules *r, const ta_track_audit *a, void (*write)(FILE *, const ta_audit_run *))
{
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    assert_non_null(f);
    ta_audit_run run = {"test", r, a, 1, 1.0};
    write(f, &run);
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
    assert_non_null(strstr(json, "\"margin_deg\": 3.25}"));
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

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_side_defaults),
        cmocka_unit_test(test_rules_entry),
        cmocka_unit_test(test_check_inputs),
        cmocka_unit_test(test_report_plumbing),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
