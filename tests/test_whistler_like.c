/*
 * test_whistler_like.c - the illustrative Whistler-like reconstruction
 * (tracks/whistler-like.yaml, tools/whistler_like.py; issue 26 item 5;
 * doc/physics.md section 11, "A Whistler-like reconstruction") under the
 * steered sled's homologation rules (rules/homologation.yaml).
 *
 * Only Turn 16's inside exit fillet location is checked (the one the
 * section t16-exit-inside names): the sled's rides are expensive.  Checks,
 * each with its oracle:
 *   - the expert driver with no error (the rules' default driver, grip at the
 *     track's lowest, the speed model's fastest end; what `trackaudit ride
 *     --model sled` rides) reaches the finish and has no contact on Turn 16's
 *     inside wall anywhere on the location: the oracle is section 11's claim,
 *     "an expert driver with no error meets no inside exit fillet on a
 *     Whistler-like curve"; tolerance: none (a count of contacts, 0); checked
 *     twice, on one ride from the start at the ride's own tolerance and on the
 *     audit's no-error envelope (a box of one point) from the nominal ride;
 *   - under the rules' driver-error envelope (late steer 0-0.4 s, a kick of up
 *     to 2 deg, offset 0-0.3 m, grip 0.3-0.5) the audit's judged worst contact
 *     on the location is at 8 deg or more: the oracle is the accident (the
 *     paper: 8 deg at 39.8 m/s at Turn 16's inside exit fillet) and section 11's
 *     claim that the envelope contains it; tolerance: the search's accuracy,
 *     0.05 deg (issue 24), taken against the claim: the worst must be at least
 *     8.05 deg;
 *   - that contact's zenith height clears the 1 m outside exit wall (the paper:
 *     1.04 m at 8 deg and 39.81 m/s over a 1 m wall: the accident): h_z - h_w >
 *     0 by more than 0.05 deg of entry angle in h_z (tests/test_envelope_search.c's
 *     tol_value_m), so the location FAILS NOT_CONTAINED; the exit wall at the
 *     contact's station is the paper's 1 m (within the 5 cm a declared section
 *     must agree with the surface);
 *   - the sled's rides are continuous in the driver's errors (the model's
 *     right-hand side is smooth in them): a box point's worst contact on the
 *     location moves by less than 1e-3 deg when its late steer moves by one
 *     rounding unit or 1e-9 s (test_rides_continuous_in_errors).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ride_engine.h"
#include "ta_audit.h"
#include "ta_model.h"
#include "test_util.h"

#define TRACK "tracks/whistler-like.yaml"
#define RULES "rules/homologation.yaml"
#define LOCATION "t16-exit-inside"
#define ACCIDENT_ANGLE_DEG 8.0   /* the paper: Turn 16's entry angle */
#define TOL_SEARCH_DEG 0.05      /* issue 24's accuracy of the search */
#define PAPER_EXIT_WALL_M 1.0    /* the paper's Table 1 */
#define TOL_WALL_M 0.05          /* a declared section's exit wall against the surface (tracks/README.md) */

static ta_track track;
static ta_rules rules;
static ta_judged_items items;
static ta_ride_nominal *nominal;
static ta_sim *sim;
static const ta_section *t16;

static int setup(void **state)
{
    (void)state;
    setvbuf(stdout, NULL, _IOLBF, 0);
    ta_diag_list d;
    ta_diag_init(&d);
    char msg[256];
    if (ta_rules_load(RULES, &rules, &d) != TA_OK || ta_track_load(TRACK, &track, &d) != TA_OK ||
        ta_judged_items_make(&track, &rules, &items, &d) != TA_OK) {
        ta_diag_print_all(stderr, &d);
        return -1;
    }
    ta_diag_free(&d);
    ta_ride_model_setup m;
    ta_audit_ride_model(&track, &rules, &m);
    if (m.model != TA_RIDE_SLED) {
        fprintf(stderr, "%s does not ride the sled\n", RULES);
        return -1;
    }
    if (ta_ride_nominal_create_model(&track.centreline, &track.surface, &track.speed_model, TA_GRAVITY_MPS2, &m,
                                     &nominal, msg, sizeof msg) != TA_OK ||
        ta_sim_create(NULL, &sim, msg, sizeof msg) != TA_OK) {
        fprintf(stderr, "%s\n", msg);
        return -1;
    }
    for (size_t i = 0; i < items.n; i++)
        if (strcmp(items.items[i].id, LOCATION) == 0)
            t16 = &items.items[i];
    if (!t16) {
        fprintf(stderr, "%s: no location %s\n", TRACK, LOCATION);
        return -1;
    }
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    ta_sim_free(sim);
    ta_ride_nominal_free(nominal);
    ta_judged_items_free(&items);
    ta_rules_free(&rules);
    ta_track_free(&track);
    return 0;
}

/* The expert driver with no error (the rules' driver, grip at the track's
 * lowest, the speed model's fastest end) from the track's start, as
 * `trackaudit ride --model sled` rides it. */
static ta_ride_start expert_from_start(void)
{
    ta_ride_start st;
    memset(&st, 0, sizeof st);
    st.station_m = track.centreline.grade[0].station_m;
    st.speed_mps = track.centreline.start_speed_mps;
    ta_speed_params_fastest(&track.speed_model, TA_GRAVITY_MPS2, &st.params);
    st.model = TA_RIDE_SLED;
    ta_ride_sled_defaults(&st.sled);
    st.sled.driver = rules.ride.driver;
    st.sled.grip = track.grip.lo;
    st.sled.slip_speed_mps = track.grip_slip_speed_mps;
    return st;
}

static void test_expert_driver_meets_no_inside_exit_fillet(void **state)
{
    (void)state;
    /* one ride from the start, as `trackaudit ride --model sled` rides it */
    ta_ride_start st = expert_from_start();
    ta_ride_result r;
    char msg[256];
    if (ta_ride_run(&track.centreline, &track.surface, &st, &r, msg, sizeof msg) != TA_OK)
        fail_msg("the nominal sled ride: %s", msg);
    int on_t16 = 0;
    for (size_t i = 0; i < r.n_contacts; i++) {
        const ta_ride_contact *c = &r.contacts[i];
        bool here = c->side == t16->side && c->station_m >= t16->station_from_m - 1e-9 &&
                    c->station_m <= t16->station_to_m + 1e-9;
        on_t16 += here;
        printf("  contact at %.2f m %s, %.2f deg at %.2f m/s%s\n", c->station_m, ta_side_name(c->side),
               c->entry_angle_deg, c->speed_mps, here ? " (Turn 16's inside)" : "");
    }
    printf("  nominal sled ride (grip %.2f): %s at %.2f m, %zu contacts, %d on %s (%s wall %.1f-%.1f m)\n",
           st.sled.grip, ta_ride_end_name(r.end), r.end_station_m, r.n_contacts, on_t16, LOCATION,
           ta_side_name(t16->side), t16->station_from_m, t16->station_to_m);
    ta_ride_end_kind end = r.end;
    ta_ride_result_free(&r);
    assert_int_equal(end, TA_RIDE_END_FINISH);   /* it rides to the finish */
    assert_int_equal(on_t16, 0);                 /* section 11: no inside exit fillet for the expert */

    /* the audit's no-error box (one point) from the nominal ride: the location is not reached */
    ta_ride_rules none = rules.ride;
    none.late_steer_s = none.heading_kick_deg = none.offset_m = (ta_param_range){ 0.0, 0.0 };
    ta_ride_envelope e;
    if (ta_ride_envelope_from(nominal, &none, t16->station_from_m, t16->station_to_m, t16->side, &e, msg,
                              sizeof msg) != TA_OK)
        fail_msg("%s: %s", LOCATION, msg);
    ta_ride_envelope_free(&e);
    printf("  the no-error box from the nominal ride: %s (%d rides)\n", e.reached ? "reached" : "not reached",
           e.rides);
    if (e.reached)
        printf("    %.3f deg at %.2f m, %.2f m/s\n", e.worst_angle_deg, e.station_m, e.speed_mps);
    assert_false(e.reached);
}

static void test_error_envelope_fails_turn_16(void **state)
{
    (void)state;
    ta_audit_options opts;
    ta_audit_options_defaults(&opts);
    ta_diag_list d;
    ta_diag_init(&d);
    ta_rules r = rules;
    const char *box = "the rules' whole box";
    if (!ta_check_full()) {
        /* make check: the box's face at its largest late steer and kick, without offset (the grip and the
         * kick's station searched): its worst is a lower bound on the whole box's, so the claims below
         * hold for the rules if they hold here */
        r.ride.late_steer_s.lo = r.ride.late_steer_s.hi;
        r.ride.heading_kick_deg.lo = r.ride.heading_kick_deg.hi;
        r.ride.offset_m.hi = r.ride.offset_m.lo;
        box = "the box's face at late steer 0.4 s, kick 2 deg, offset 0 (make check-full: the whole box)";
    }
    ta_ride_envelope e;
    if (ta_audit_judged_envelope(sim, &track, nominal, t16, &r, &opts, &e, &d) != TA_OK) {
        ta_diag_print_all(stderr, &d);
        fail_msg("%s: the judged envelope failed", LOCATION);
    }
    ta_diag_free(&d);
    ta_section g;
    ta_location_geometry_at(&track, t16->side, e.station_m, &g);
    const double h_z = e.worst_value_m - rules.margin_m + g.exit_wall_height_m;
    printf("  %s under %s, %s: %s; worst %.3f deg at %.2f m, %.2f m/s (late steer %.3f s, kick %.2f deg at %.1f m, "
           "offset %.3f m, grip %.3f); h_z %.3f m over the %.3f m wall (h_z + margin - h_w %+.3f m); %d rides, "
           "converged %.2g m\n", LOCATION, RULES, box, e.reached ? "reached" : "not reached", e.worst_angle_deg,
           e.station_m, e.speed_mps, e.late_steer_s, e.kick_deg, e.kick_station_m, e.aim_offset_m, e.grip, h_z,
           g.exit_wall_height_m, e.worst_value_m, e.rides, e.converged_value);
    assert_true(e.reached);
    assert_int_equal(e.model, TA_RIDE_SLED);
    /* the accident's 8 deg, with the search's accuracy taken against the claim */
    assert_true(e.worst_angle_deg >= ACCIDENT_ANGLE_DEG + TOL_SEARCH_DEG);
    expect_near("the exit wall at the worst contact, m", "the paper's Table 1 (the 1 m outside exit wall)",
                g.exit_wall_height_m, PAPER_EXIT_WALL_M, TOL_WALL_M);
    /* NOT_CONTAINED: the zenith over the wall by more than 0.05 deg of entry angle in h_z
     * (the slope of h_z <= v^2 sin^2(gamma) / (2 g), doc/physics.md section 12) */
    const double v = e.speed_mps * rules.speed_factor, gam = e.worst_angle_deg * M_PI / 180.0;
    const double tol_m = v * v * sin(2.0 * gam) / (2.0 * TA_GRAVITY_MPS2) * (TOL_SEARCH_DEG * M_PI / 180.0);
    printf("  h_z + margin - h_w %.3f m against the search's accuracy %.3f m\n", e.worst_value_m, tol_m);
    assert_true(e.worst_value_m > tol_m);
}

/* The worst contact (deg) of ride p on Turn 16's location, 0 when none. */
static double worst_on_t16(ride_engine *en, const ta_ride_start *p)
{
    ta_ride_result r;
    char msg[256];
    ta_status s = ta_ride_engine_run(en, p, &r, msg, sizeof msg);
    if (s != TA_OK && s != TA_ERR_INPUT)
        fail_msg("a ride of the errors box: %s", msg);
    double worst = 0.0;
    for (size_t i = 0; s == TA_OK && i < r.n_contacts; i++) {
        const ta_ride_contact *c = &r.contacts[i];
        if (c->side == t16->side && c->station_m >= t16->station_from_m && c->station_m <= t16->station_to_m)
            worst = fmax(worst, c->entry_angle_deg);
    }
    if (s == TA_OK)
        ta_ride_result_free(&r);
    return worst;
}

/* The sled's ride is continuous in the driver's errors (section 11's model
 * is: its right-hand side, the driver's locks aside, is smooth in them), so a
 * box point's worst contact on Turn 16's location must not move when the
 * late steer moves by one rounding unit or by 1e-9 s.  Tolerance 1e-3 deg:
 * the worst contact moves by about 30 deg per second of late steer (0.3 to
 * 0.301 s: 7.489 to 7.519 deg), 3e-8 deg for 1e-9 s, beside the rides'
 * integration error at the search's 1e-7 (2.6e-4 deg against 1e-9,
 * tests/test_ride_tolerance.c).  Cases: the envelope's two starts of the
 * location (the no-error sled's state there at 1e-9), random points of the
 * rules' box (late steer, a 2 deg kick anywhere along the ride, offset,
 * grip), every ride at 1e-7; make check 100 per start, check-full 1,500.
 * Before the feed-forward's region at a root was decided by q's rate against
 * the moving top (ta_rs_region_moving), 18 of 3,000 moved by up to 1.9 deg
 * (doc/physics.md section 11, "isolated rides"); 2 of these 200. */
static void test_rides_continuous_in_errors(void **state)
{
    (void)state;
    char msg[256];
    ride_engine *en = NULL;
    if (ta_ride_engine_create(&track.centreline, &track.surface, &en, msg, sizeof msg) != TA_OK)
        fail_msg("%s", msg);
    const int per_start = ta_check_full() ? 1500 : 100;
    const double starts[2] = { t16->station_from_m - rules.ride.window_m, t16->station_from_m };
    unsigned long long rng = 12345;
    int bad = 0, cases = 0, reached = 0;
    double worst_jump = 0.0;
    for (int k = 0; k < 2; k++) {
        ta_ride_start st = expert_from_start();
        st.stop_station_m = starts[k];
        ta_ride_result r;
        assert_int_equal(ta_ride_engine_set_tolerance(en, 0.0, msg, sizeof msg), TA_OK);
        if (ta_ride_engine_run(en, &st, &r, msg, sizeof msg) != TA_OK)
            fail_msg("the no-error sled to %.3f m: %s", starts[k], msg);
        assert_int_equal(r.end, TA_RIDE_END_STATION);
        ta_ride_start base = st;
        base.station_m = r.end_station_m;
        base.lateral_m = r.end_lateral_m;
        base.lateral_speed_mps = r.end_lateral_speed_mps;
        base.speed_mps = r.end_speed_mps;
        base.stop_station_m = t16->station_to_m;
        ta_ride_result_free(&r);
        assert_int_equal(ta_ride_engine_set_tolerance(en, 1e-7, msg, sizeof msg), TA_OK);
        for (int i = 0; i < per_start; i++) {
            double u[4];
            for (int j = 0; j < 4; j++) {
                rng = rng * 6364136223846793005ULL + 1442695040888963407ULL;
                u[j] = (double)(rng >> 11) / 9007199254740992.0;
            }
            ta_ride_start p = base;
            p.sled.errors.late_steer_s = rules.ride.late_steer_s.lo +
                                         u[0] * (rules.ride.late_steer_s.hi - rules.ride.late_steer_s.lo);
            p.sled.errors.heading_kick_deg = rules.ride.heading_kick_deg.hi;
            p.sled.errors.kick_station_m = base.station_m + 1.0 + u[1] * (base.stop_station_m - base.station_m - 2.0);
            p.sled.errors.offset_m = rules.ride.offset_m.lo + u[2] * (rules.ride.offset_m.hi - rules.ride.offset_m.lo);
            p.sled.grip = track.grip.lo + u[3] * (track.grip.hi - track.grip.lo);
            ta_ride_start q1 = p, q2 = p;
            q1.sled.errors.late_steer_s = nextafter(p.sled.errors.late_steer_s, 1.0);
            q2.sled.errors.late_steer_s += 1e-9;
            const double a = worst_on_t16(en, &p), b = worst_on_t16(en, &q1), c = worst_on_t16(en, &q2);
            const double jump = fmax(fabs(a - b), fabs(a - c));
            cases++;
            reached += a > 0.0;
            worst_jump = fmax(worst_jump, jump);
            if (jump > 1e-3) {
                bad++;
                printf("  start %.3f m, late steer %.17g s, kick at %.4f m, offset %.4f m, grip %.4f: %.4f deg; "
                       "one unit later %.4f, 1e-9 s later %.4f\n", starts[k], p.sled.errors.late_steer_s,
                       p.sled.errors.kick_station_m, p.sled.errors.offset_m, p.sled.grip, a, b, c);
            }
        }
    }
    ta_ride_engine_free(en);
    printf("  %d box points (%d meeting %s): %d move by more than 1e-3 deg; the largest move %.2e deg\n", cases,
           reached, LOCATION, bad, worst_jump);
    assert_true(reached >= cases / 10);   /* the points meet the location (38 of 200): the check is not empty */
    assert_int_equal(bad, 0);
}

/* A ride of curve 13's envelope under the sled rules that the sled's earlier
 * BDF solver could not integrate (CV_ERR_FAILURE at 1080.4 m, which stopped
 * the whole-track audit with exit 3): the sled on curve 12's bank with a late
 * steer and an aim offset.  Oracle: the ride reaches its stop (the audit's
 * rides must not fail), and its work is never negative (section 11's
 * energy: friction, drag and grip only take energy). */
static void test_curve_13_ride_integrates(void **state)
{
    (void)state;
    ta_ride_start st;
    memset(&st, 0, sizeof st);
    st.station_m = 1023.9737014900893;
    st.lateral_m = 3.6807779559010951;
    st.speed_mps = 41.012159544302079;
    st.lateral_speed_mps = 0.087291972452733277;
    ta_speed_params_fastest(&track.speed_model, TA_GRAVITY_MPS2, &st.params);
    st.model = TA_RIDE_SLED;
    ta_ride_sled_defaults(&st.sled);
    st.sled.grip = 0.4;
    st.sled.slip_speed_mps = 0.1;
    st.sled.errors.late_steer_s = 0.05;
    st.sled.errors.offset_m = 0.3;
    st.stop_station_m = 1149.33;
    st.sample_interval_m = 5.0;
    ta_ride_result r;
    char msg[512];
    ta_status s = ta_ride_run(&track.centreline, &track.surface, &st, &r, msg, sizeof msg);
    if (s != TA_OK)
        fail_msg("the ride failed: %s", msg);
    printf("  curve 13's ride from 1023.97 m: %s at %.2f m, %zu samples\n", ta_ride_end_name(r.end), r.end_station_m,
           r.n_samples);
    assert_true(r.end == TA_RIDE_END_STATION || r.end == TA_RIDE_END_OVERTOPPED || r.end == TA_RIDE_END_AIRBORNE);
    for (size_t i = 0; i < r.n_samples; i++)
        assert_true(r.samples[i].work_jpkg >= -1e-9);
    ta_ride_result_free(&r);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_expert_driver_meets_no_inside_exit_fillet),
        cmocka_unit_test(test_error_envelope_fails_turn_16),
        cmocka_unit_test(test_rides_continuous_in_errors),
        cmocka_unit_test(test_curve_13_ride_integrates),
    };
    if (getenv("TEST_FILTER"))
        cmocka_set_test_filter(getenv("TEST_FILTER"));
    return cmocka_run_group_tests(tests, setup, teardown);
}
