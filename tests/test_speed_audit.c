/*
 * test_speed_audit.c - what the audit takes from the speed prediction (issue 11).
 *
 * Oracles (exact unless said):
 *   - predicted_max: every section's speed is the prediction's maximum times the
 *     factor; predicted_local: the prediction's value at the section's station;
 *     both = ta_speed_predict's own numbers (same settings, deterministic);
 *   - the limits, against numbers chosen around the prediction: max_speed just
 *     below / above the predicted maximum flags / does not flag
 *     SPEED_LIMIT_EXCEEDED, likewise max_g_load and G_LOAD_EXCEEDED; a measured
 *     maximum above the limit flags it without a centreline;
 *   - design speed: flagged iff design_max < predicted max x (1 - tolerance);
 *   - predicted bases on a track without centreline: TA_ERR_INPUT naming the track;
 *   - rules/homologation.yaml on tracks/example-design.yaml: predicted_max,
 *     37.5 m/s, 4.5 g, G_LOAD_EXCEEDED and DESIGN_SPEED_BELOW_PREDICTED
 *     (prediction 36.5 m/s and 4.64 g at the fastest end, design 31 m/s);
 *   - the slowest end decides G_LOAD_EXCEEDED (issue 17): on a crest (the grade
 *     rising from -4% to 12% over 100 m, start 20 m/s) the slowest end of the
 *     ranges is pressed harder; with the limit halfway between the two ends'
 *     maxima the fastest end alone passes and the worst over the ranges
 *     (ta_audit_worst_load) flags it, naming the slowest end;
 *   - LIFT_OFF (issue 17): the crest of tests/data/speed/crest-lift-off.yaml is
 *     flagged LIFT_OFF under rules with no load limit too, and fails the track;
 *   - a calibration that fails inside an audit (splits 50% slow): the audit
 *     goes on, the reason is in calibration_error, has_calibration is false;
 *   - the prediction is computed once: ta_audit_prepare keeps it under a
 *     predicted basis (bit for bit ta_audit_prediction's) and not under a
 *     measured one, ta_audit_complete keeps that very buffer, and prepare then
 *     complete gives ta_audit_track's findings bit for bit (same computation).
 */
#include <stdlib.h>
#include <string.h>

#include "ta_audit.h"
#include "test_util.h"

static ta_track example, whistler;

static int setup(void **state)
{
    (void)state;
    ta_diag_list d;
    ta_diag_init(&d);
    int bad = ta_track_load("tracks/example-design.yaml", &example, &d) != TA_OK;
    bad |= ta_track_load("tracks/whistler-2010.yaml", &whistler, &d) != TA_OK;
    if (bad)
        ta_diag_print_all(stderr, &d);
    ta_diag_free(&d);
    return bad ? -1 : 0;
}

static int teardown(void **state)
{
    (void)state;
    ta_track_free(&example);
    ta_track_free(&whistler);
    return 0;
}

static ta_rules rules_text(const char *speed, const char *limits)
{
    char buf[1024];
    snprintf(buf, sizeof buf,
             "name: t\nspeed: {%s}\n%s\nentry_angle_deg: {min: 0.5, max: 12}\n"
             "containment: {criterion: zenith}\nfillets: {bend_inside_fillets: prohibited}\n", speed, limits);
    ta_rules r;
    ta_diag_list d;
    ta_diag_init(&d);
    ta_status st = ta_rules_parse("t.yaml", buf, strlen(buf), &r, &d);
    if (st != TA_OK)
        ta_diag_print_all(stderr, &d);
    ta_diag_free(&d);
    assert_int_equal(st, TA_OK);
    return r;
}

static void test_bases(void **state)
{
    (void)state;
    ta_speed_prediction p;
    assert_int_equal(ta_audit_prediction(&example, &p, NULL), TA_OK);
    ta_rules rmax = rules_text("basis: predicted_max, factor: 1.1", "");
    ta_rules rloc = rules_text("basis: predicted_local", "");
    for (size_t i = 0; i < example.n_sections; i++) {
        double v;
        assert_int_equal(ta_predicted_basis_speed(&example, &example.sections[i], &rmax, &p, &v, NULL), TA_OK);
        expect_near("predicted_max basis", "prediction maximum", v, p.result.max_speed_mps, 0.0);
        assert_int_equal(ta_predicted_basis_speed(&example, &example.sections[i], &rloc, &p, &v, NULL), TA_OK);
        expect_near("predicted_local basis", "prediction at the station", v, p.sections[i].at.speed_mps, 0.0);
        assert_true(v < p.result.max_speed_mps);
    }
    assert_int_equal(ta_audit_check(&example, &rmax, NULL, NULL), TA_OK);

    /* no centreline: input error naming the track */
    ta_diag_list d;
    ta_diag_init(&d);
    assert_int_equal(ta_audit_check(&whistler, &rmax, NULL, &d), TA_ERR_INPUT);
    assert_int_equal(d.count, 1);
    assert_non_null(strstr(d.items[0].message, "track 'Whistler Sliding Centre' has no centreline"));
    ta_diag_free(&d);
    ta_speed_prediction_free(&p);
    ta_rules_free(&rmax);
    ta_rules_free(&rloc);
}

static unsigned flags_with(const ta_track *t, const ta_speed_prediction *p, const char *speed, const char *limits)
{
    ta_rules r = rules_text(speed, limits);
    ta_track_audit a;
    memset(&a, 0, sizeof a);
    ta_audit_track_checks(t, &r, p, &a);
    ta_rules_free(&r);
    return a.flags;
}

static void test_prediction_once(void **state)
{
    (void)state;
    ta_rules rmax = rules_text("basis: predicted_max", "");
    ta_rules rmeas = rules_text("basis: measured_max", "");
    ta_speed_prediction p;
    assert_int_equal(ta_audit_prediction(&example, &p, NULL), TA_OK);
    ta_track_audit a, b;
    assert_int_equal(ta_audit_prepare(&example, &rmeas, NULL, &a, NULL), TA_OK);
    assert_false(a.has_speed_prediction); /* the measured basis needs none: the check computes none */
    ta_track_audit_free(&a);
    assert_int_equal(ta_audit_prepare(&example, &rmax, NULL, &a, NULL), TA_OK);
    assert_true(a.has_speed_prediction && a.track == &example);
    assert_int_equal(a.speed_prediction.n_samples, p.n_samples);
    assert_memory_equal(&a.speed_prediction.result, &p.result, sizeof p.result);
    const ta_speed_sample *kept = a.speed_prediction.samples;

    ta_audit_options o;
    ta_audit_options_defaults(&o);
    o.sensitivity = false;
    ta_sim_settings set;
    ta_sim_settings_defaults(&set);
    char msg[256];
    ta_sim *sim = NULL;
    assert_int_equal(ta_sim_create(&set, &sim, msg, sizeof msg), TA_OK);
    assert_int_equal(ta_audit_complete(sim, &rmax, &o, &a, NULL), TA_OK);
    assert_ptr_equal(a.speed_prediction.samples, kept); /* not computed again */
    assert_int_equal(ta_audit_track(sim, &example, &rmax, &o, &b, NULL), TA_OK);
    assert_int_equal(a.n_findings, example.n_sections);
    assert_int_equal(b.n_findings, a.n_findings);
    assert_int_equal(a.flags, b.flags);
    for (size_t i = 0; i < a.n_findings; i++) {
        assert_int_equal(a.findings[i].flags, b.findings[i].flags);
        assert_memory_equal(&a.findings[i].speed_mps, &b.findings[i].speed_mps, sizeof(double));
        assert_memory_equal(&a.findings[i].worst_zenith_height_m, &b.findings[i].worst_zenith_height_m,
                            sizeof(double));
        assert_memory_equal(&a.findings[i].critical_angle_deg, &b.findings[i].critical_angle_deg, sizeof(double));
    }
    ta_track_audit_free(&a);
    ta_track_audit_free(&b);
    ta_sim_free(sim);
    ta_speed_prediction_free(&p);
    ta_rules_free(&rmax);
    ta_rules_free(&rmeas);
}

static void test_limits(void **state)
{
    (void)state;
    ta_speed_prediction p;
    assert_int_equal(ta_audit_prediction(&example, &p, NULL), TA_OK);
    double v = p.result.max_speed_mps, g = p.result.max_g_load;
    char lim[128];
    snprintf(lim, sizeof lim, "limits: {max_speed: %.9f, max_g_load: %.9f}", v * 0.999, g * 0.999);
    unsigned f = flags_with(&example, &p, "basis: measured_max", lim);
    assert_true(f & TA_FLAG_SPEED_LIMIT_EXCEEDED);
    assert_true(f & TA_FLAG_G_LOAD_EXCEEDED);
    snprintf(lim, sizeof lim, "limits: {max_speed: %.9f, max_g_load: %.9f}", v * 1.001, g * 1.001);
    f = flags_with(&example, &p, "basis: measured_max", lim);
    assert_false(f & (TA_FLAG_SPEED_LIMIT_EXCEEDED | TA_FLAG_G_LOAD_EXCEEDED));

    /* design speed 31 m/s: below v (1 - tol) iff tol < 1 - 31 / v */
    double edge = 1.0 - example.design_max_mps / v;
    char sp[128];
    snprintf(sp, sizeof sp, "basis: measured_max, design_tolerance: %.9f", edge * 0.99);
    assert_true(flags_with(&example, &p, sp, "") & TA_FLAG_DESIGN_SPEED_BELOW_PREDICTED);
    snprintf(sp, sizeof sp, "basis: measured_max, design_tolerance: %.9f", edge * 1.01);
    assert_false(flags_with(&example, &p, sp, "") & TA_FLAG_DESIGN_SPEED_BELOW_PREDICTED);

    /* no centreline: the measured maximum (42.78 m/s) is still held to the limit */
    f = flags_with(&whistler, NULL, "basis: measured_max", "limits: {max_speed: 37.5, max_g_load: 4.5}");
    assert_int_equal(f, TA_FLAG_SPEED_LIMIT_EXCEEDED);
    ta_speed_prediction_free(&p);
}

static void test_homologation_rules(void **state)
{
    (void)state;
    ta_rules r;
    assert_int_equal(ta_rules_load("rules/homologation-point-mass.yaml", &r, NULL), TA_OK);
    assert_int_equal(r.speed_basis, TA_SPEED_PREDICTED_MAX);
    expect_near("max speed", "FIL for Sochi, 135 km/h (doc/physics.md 9)", r.max_speed_mps, 37.5, 0.0);
    expect_near("max load", "national luge rules (doc/physics.md 9)", r.max_g_load, 4.5, 0.0);
    ta_speed_prediction p;
    assert_int_equal(ta_audit_prediction(&example, &p, NULL), TA_OK);
    ta_track_audit a;
    memset(&a, 0, sizeof a);
    ta_audit_track_checks(&example, &r, &p, &a);
    assert_int_equal(a.flags, TA_FLAG_G_LOAD_EXCEEDED | TA_FLAG_DESIGN_SPEED_BELOW_PREDICTED);
    assert_true(a.speed_limit_checked && a.g_load_checked && a.design_checked);
    ta_speed_prediction_free(&p);
    ta_rules_free(&r);
}

static void test_slowest_end_decides(void **state)
{
    (void)state;
    ta_track t = example;
    ta_grade_point g[] = { { 0.0, -4.0 }, { 100.0, 12.0 } };
    t.centreline = (ta_centreline){ 20.0, g, 2, NULL, 0 };
    t.speed_model = (ta_speed_model){ { 90.0, 120.0 }, { 0.003, 0.006 }, { 0.06, 0.12 }, { 1.0, 1.3 } };
    t.n_sections = 0;
    t.n_timing = 0;
    ta_speed_prediction p;
    assert_int_equal(ta_audit_prediction(&t, &p, NULL), TA_OK);
    ta_track_audit a;
    memset(&a, 0, sizeof a);
    assert_int_equal(ta_audit_worst_load(&t, &p, &a, NULL), TA_OK);
    assert_true(a.worst_g_load_slowest);
    assert_true(a.worst_g_load > p.result.max_g_load);
    print_message("crest: fastest end %.6f g, slowest end %.6f g at %.1f m\n", p.result.max_g_load, a.worst_g_load,
                  a.worst_g_load_station_m);
    char lim[128];
    snprintf(lim, sizeof lim, "limits: {max_g_load: %.9f}", 0.5 * (p.result.max_g_load + a.worst_g_load));
    ta_rules r = rules_text("basis: measured_max", lim);
    ta_track_audit fast_only;
    memset(&fast_only, 0, sizeof fast_only);
    ta_audit_track_checks(&t, &r, &p, &fast_only);   /* worst_g_load 0: the fastest end alone */
    assert_false(fast_only.flags & TA_FLAG_G_LOAD_EXCEEDED);
    ta_audit_track_checks(&t, &r, &p, &a);
    assert_true(a.flags & TA_FLAG_G_LOAD_EXCEEDED);
    assert_false(a.flags & TA_FLAG_LIFT_OFF);
    ta_rules_free(&r);
    ta_speed_prediction_free(&p);
}

static void test_lift_off_flag(void **state)
{
    (void)state;
    ta_track t;
    ta_diag_list d;
    ta_diag_init(&d);
    assert_int_equal(ta_track_load("tests/data/speed/crest-lift-off.yaml", &t, &d), TA_OK);
    ta_diag_free(&d);
    ta_speed_prediction p;
    assert_int_equal(ta_audit_prediction(&t, &p, NULL), TA_OK);
    assert_true(p.result.lift_off);
    ta_rules r = rules_text("basis: measured_max", "");   /* no limits at all */
    ta_track_audit a;
    memset(&a, 0, sizeof a);
    a.n_fail = 0;
    ta_audit_track_checks(&t, &r, &p, &a);
    assert_int_equal(a.flags, TA_FLAG_LIFT_OFF);
    assert_false(ta_track_audit_passes(&a));
    assert_string_equal(ta_flag_name(TA_FLAG_LIFT_OFF), "LIFT_OFF");
    ta_rules_free(&r);
    ta_speed_prediction_free(&p);
    ta_track_free(&t);
}

static void test_calibration_fails_in_audit(void **state)
{
    (void)state;
    ta_track t = example;
    ta_split slow[64];
    assert_true(example.n_timing <= 64);
    for (size_t i = 0; i < example.n_timing; i++)
        slow[i] = (ta_split){ example.timing[i].station_m, 1.5 * example.timing[i].time_s };
    t.timing = slow;
    ta_track_audit a;
    memset(&a, 0, sizeof a);
    ta_diag_list d;
    ta_diag_init(&d);
    assert_int_equal(ta_audit_calibration(&t, &a, &d), TA_OK);
    assert_int_equal(d.count, 0);
    assert_false(a.has_calibration);
    assert_non_null(strstr(a.calibration_error, "fit these splits"));
    assert_non_null(strstr(a.calibration_error, "rms residual"));
    assert_null(a.calibration.predicted_s);
    print_message("calibration in the audit: %s\n", a.calibration_error);
    ta_diag_free(&d);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bases),
        cmocka_unit_test(test_prediction_once),
        cmocka_unit_test(test_limits),
        cmocka_unit_test(test_homologation_rules),
        cmocka_unit_test(test_slowest_end_decides),
        cmocka_unit_test(test_lift_off_flag),
        cmocka_unit_test(test_calibration_fails_in_audit),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
