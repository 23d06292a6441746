/*
 * test_sled_envelope.c - the entry envelope over the steered sled's
 * driver-error box (src/ride/envelope.c; issue 26 item 4; doc/physics.md
 * section 11, "Driver errors: the entry envelope").
 *
 * Track: tests/data/tracks/two-curves.yaml (tools/test_tracks.py), two curves
 * of R 40 and 50 m with 10 m transitions and 10 cm fillets, with the grip
 * range the checks need.  Checks, each with its oracle:
 *   - reduction (section 11's first check: with mu_lat = 0 the sled is section
 *     10's point mass, first contact within 1e-5 m and 1e-5 deg): the sled's
 *     envelope with grip 0 and no errors, on every fillet location, against
 *     the point mass's own envelope with a box of one point, both riding at
 *     the search's tolerance (1e-7, envelope.c SEARCH_TOL): reached alike,
 *     worst angle within 1e-4 deg, its station within 1e-4 m (section 11's
 *     1e-5 deg and 1e-5 m are for rides at 1e-9, tests/test_ride_sled.c; at
 *     the search's 100x looser tolerance the two integrators, Adams to order 4
 *     and to 12, part by up to 1.1e-5 deg and 3.5e-5 m here; 1e-4 deg is
 *     1/500 of the search's 0.05 deg accuracy).  Both against the point mass's one ride from the
 *     track's start at its own 1e-9 (ta_ride_run) and its largest contact on
 *     the location: within the search's ride tolerance (2.5e-3 deg and 1 cm,
 *     tests/test_ride_tolerance.c).  The sled's rides start each window with
 *     the runners along the velocity, which with no grip changes nothing
 *     (section 11);
 *   - the box is searched: a late steer range [0, 0.4] s (the homologation
 *     envelope's) finds a worst no smaller than the no-error ride's, and
 *     reports its box point inside the box;
 *   - nested boxes (as the point mass's, tests/test_envelope_search.c): the
 *     worst over late steer [0, 0.4] s is no more than 0.05 deg below the worst
 *     over [0, 0.2] s;
 *   - make check-full (TA_CHECK_FULL=1): against brute force, the n x n x 3 x 3
 *     reference grid plus compass refinement over (late steer, kick station,
 *     grip, aim offset), within 0.05 deg, on one location.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ta_audit.h"
#include "ta_model.h"
#include "test_util.h"

#define TRACK "tests/data/tracks/two-curves.yaml"
#define TOL_REDUCTION_DEG 1e-4   /* section 11: mu_lat = 0 is the point mass, 1e-5 deg at 1e-9; 1e-4 at 1e-7 (above) */
#define TOL_REDUCTION_M 1e-4     /* ... and 1e-5 m at 1e-9; at the search's 1e-7, 1e-4 m (above) */
#define TOL_SEARCH_RIDE_DEG 2.5e-3 /* the search's rides against the ride at 1e-9 (tests/test_ride_tolerance.c) */
#define TOL_SEARCH_RIDE_M 1e-2
#define TOL_SEARCH_DEG 0.05      /* issue 24's accuracy of the search */

static ta_track track;
static ta_judged_items items;

static int setup(void **state)
{
    (void)state;
    setvbuf(stdout, NULL, _IOLBF, 0);
    ta_diag_list d;
    ta_diag_init(&d);
    ta_rules rules;
    if (ta_rules_load("rules/homologation-point-mass.yaml", &rules, &d) != TA_OK || ta_track_load(TRACK, &track, &d) != TA_OK ||
        ta_judged_items_make(&track, &rules, &items, &d) != TA_OK) {
        ta_diag_print_all(stderr, &d);
        return -1;
    }
    ta_rules_free(&rules);
    ta_diag_free(&d);
    /* the speed model at its fastest end alone: the point mass's box then has one point in friction and drag,
     * as the sled's (which rides the fastest end) */
    ta_speed_params fast;
    ta_speed_params_fastest(&track.speed_model, TA_GRAVITY_MPS2, &fast);
    track.speed_model.friction_coeff.lo = track.speed_model.friction_coeff.hi = fast.friction_coeff;
    track.speed_model.drag_area_m2.lo = track.speed_model.drag_area_m2.hi = fast.drag_area_m2;
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    ta_judged_items_free(&items);
    ta_track_free(&track);
    return 0;
}

static ta_ride_rules no_errors(ta_ride_model model)
{
    ta_ride_rules r;
    ta_ride_rules_defaults(&r);
    ta_ride_rules_model_defaults(&r);
    r.model = model;
    r.lateral_offset_m = 0.0;
    r.steering_speed_mps = 0.0;
    return r;
}

/* The envelope of location s with rules rr, the sled's grip range grip. */
static ta_ride_envelope envelope(const ta_section *s, const ta_ride_rules *rr, ta_param_range grip)
{
    ta_ride_model_setup m = { .model = rr->model, .driver = rr->driver, .grip = grip,
                              .slip_speed_mps = track.grip_slip_speed_mps };
    ta_ride_nominal *nom;
    char msg[256];
    if (ta_ride_nominal_create_model(&track.centreline, &track.surface, &track.speed_model, TA_GRAVITY_MPS2, &m, &nom,
                                     msg, sizeof msg) != TA_OK)
        fail_msg("nominal ride: %s", msg);
    ta_ride_envelope e;
    ta_status st = ta_ride_envelope_from(nom, rr, s->station_from_m, s->station_to_m, s->side, &e, msg, sizeof msg);
    ta_ride_nominal_free(nom);
    if (st != TA_OK)
        fail_msg("%s: %s", s->id, msg);
    ta_ride_envelope_free(&e);
    return e;
}

static const ta_section *location(const char *id)
{
    for (size_t i = 0; i < items.n; i++)
        if (strcmp(items.items[i].id, id) == 0)
            return &items.items[i];
    fail_msg("no location %s", id);
    return NULL;
}

/* The point mass's ride from the track's start (the speed model's fastest
 * end, lateral 0) at its own tolerance: its largest contact on location s. */
static bool point_mass_contact(const ta_section *s, ta_ride_contact *out)
{
    ta_ride_start st;
    memset(&st, 0, sizeof st);
    st.station_m = track.centreline.grade[0].station_m;
    st.speed_mps = track.centreline.start_speed_mps;
    ta_speed_params_fastest(&track.speed_model, TA_GRAVITY_MPS2, &st.params);
    st.stop_station_m = s->station_to_m;
    ta_ride_result r;
    char msg[256];
    if (ta_ride_run(&track.centreline, &track.surface, &st, &r, msg, sizeof msg) != TA_OK)
        fail_msg("point mass ride: %s", msg);
    bool found = false;
    for (size_t i = 0; i < r.n_contacts; i++) {
        const ta_ride_contact *c = &r.contacts[i];
        if (c->side == s->side && c->station_m >= s->station_from_m - 1e-9 && c->station_m <= s->station_to_m + 1e-9 &&
            (!found || c->entry_angle_deg > out->entry_angle_deg)) {
            *out = *c;
            found = true;
        }
    }
    ta_ride_result_free(&r);
    return found;
}

static void test_no_grip_is_the_point_mass(void **state)
{
    (void)state;
    const ta_param_range none = { 0.0, 0.0 };
    int reached = 0;
    for (size_t i = 0; i < items.n; i++) {
        const ta_section *s = &items.items[i];
        ta_ride_rules pm = no_errors(TA_RIDE_POINT_MASS), sl = no_errors(TA_RIDE_SLED);
        ta_ride_envelope a = envelope(s, &pm, none), b = envelope(s, &sl, none);
        ta_ride_contact c;
        bool hit = point_mass_contact(s, &c);
        printf("  %-20s %-5s point mass ride %s %.7f deg at %.6f m; its envelope %.7f deg at %.6f m; sled, grip 0: "
               "%s %.7f deg at %.6f m (%d rides)\n", s->id, ta_side_name(s->side), hit ? "reached" : "not reached",
               hit ? c.entry_angle_deg : 0.0, hit ? c.station_m : 0.0, a.worst_angle_deg, a.station_m,
               b.reached ? "reached" : "not reached", b.worst_angle_deg, b.station_m, b.rides);
        assert_int_equal(hit, b.reached);
        assert_int_equal(a.reached, b.reached);
        assert_int_equal(b.model, TA_RIDE_SLED);
        if (!hit)
            continue;
        reached++;
        expect_near("sled envelope's worst angle with mu_lat = 0, deg", "the point mass's envelope (section 11's "
                    "reduction)", b.worst_angle_deg, a.worst_angle_deg, TOL_REDUCTION_DEG);
        expect_near("its station, m", "the point mass's envelope (section 11's reduction)", b.station_m, a.station_m,
                    TOL_REDUCTION_M);
        expect_near("the sled envelope's worst angle, deg", "the point mass's ride at 1e-9 (the search rides at 1e-7)",
                    b.worst_angle_deg, c.entry_angle_deg, TOL_SEARCH_RIDE_DEG);
        expect_near("its station, m", "the point mass's ride at 1e-9", b.station_m, c.station_m, TOL_SEARCH_RIDE_M);
        expect_near("the point mass envelope's worst angle, deg", "its ride at 1e-9 (the search rides at 1e-7)",
                    a.worst_angle_deg, c.entry_angle_deg, TOL_SEARCH_RIDE_DEG);
    }
    assert_true(reached >= 2);   /* the track's fillets are met: the check is not empty */
}

static void test_late_steer_box(void **state)
{
    (void)state;
    const ta_section *s = location("curve2-right-80m");
    const ta_param_range grip = track.grip;
    ta_ride_rules none = no_errors(TA_RIDE_SLED), inner = none, outer = none;
    inner.late_steer_s = (ta_param_range){ 0.0, 0.2 };
    outer.late_steer_s = (ta_param_range){ 0.0, 0.4 };
    ta_ride_envelope e0 = envelope(s, &none, grip), ei = envelope(s, &inner, grip), eo = envelope(s, &outer, grip);
    printf("  %s: no error %s %.4f deg (%d rides); late steer [0, 0.2] s %.4f deg at %.3f s (%d rides); [0, 0.4] s "
           "%.4f deg at %.3f s (%d rides)\n", s->id, e0.reached ? "" : "(not reached)", e0.worst_angle_deg, e0.rides,
           ei.worst_angle_deg, ei.late_steer_s, ei.rides, eo.worst_angle_deg, eo.late_steer_s, eo.rides);
    assert_true(eo.reached);
    if (e0.reached)
        assert_true(eo.worst_angle_deg >= e0.worst_angle_deg);   /* the no-error ride is the box's corner */
    assert_true(eo.late_steer_s >= 0.0 && eo.late_steer_s <= 0.4);
    assert_true(eo.grip >= grip.lo && eo.grip <= grip.hi);
    if (ei.reached)
        expect_near("worst angle, inner box less outer box, deg", "a box inside another: never larger",
                    fmax(ei.worst_angle_deg - eo.worst_angle_deg, 0.0), 0.0, TOL_SEARCH_DEG);
}

static void test_against_reference(void **state)
{
    (void)state;
    if (!ta_check_full()) {
        printf("  (make check-full: the brute-force grid over the sled's box)\n");
        return;
    }
    const ta_section *s = location("curve2-right-80m");
    ta_ride_rules lat = no_errors(TA_RIDE_SLED);
    lat.late_steer_s = (ta_param_range){ 0.0, 0.4 };
    lat.heading_kick_deg = (ta_param_range){ 0.0, 2.0 };
    lat.offset_m = (ta_param_range){ 0.0, 0.3 };
    ta_ride_rules ref = lat;
    ref.reference_grid = 9;
    ta_ride_envelope a = envelope(s, &lat, track.grip), b = envelope(s, &ref, track.grip);
    printf("  %s: lattice %.4f deg (%d rides), reference 9x9x3x3 %.4f deg (%d rides)\n", s->id, a.worst_angle_deg,
           a.rides, b.worst_angle_deg, b.rides);
    assert_int_equal(a.reached, b.reached);
    expect_near("sled lattice worst angle, deg", "brute-force grid + compass refinement",
                fmin(a.worst_angle_deg, b.worst_angle_deg), b.worst_angle_deg, TOL_SEARCH_DEG);
}

/* ---- the example design redrawn for the sled, under rules/homologation.yaml ----
 * A location whose inside wall the box's rides meet only in a sliver of the
 * box (the ride reaching the toe in the last metre before the corner widens
 * into the next curve's bank) is "not reached" by the coarse lattice alone;
 * the reach stage (envelope.c) walks the rides that end near the wall onto
 * it.  Oracle: the brute-force grid, 21 x 21 x 3 x 3 plus compass refinement
 * (the reference search, judged as the audit judges), measured +0.1815 m at
 * 14.126 deg on curve10-right-834m (NOT_CONTAINED) and -0.2135 m at 14.024
 * deg on t2-exit-inside, where the lattice without the reach stage reached
 * neither (488 and 244 rides); tolerance: 0.05 deg of entry angle in the
 * judged value at the grid's contact (tests/test_envelope_search.c's
 * tol_value_m), measured 0.0226 and 0.0171 m.  make check: the lattice
 * against those recorded figures; make check-full: against the grid run now;
 * TA_FULL_REFERENCE=1: every location of the example against the grid
 * (TA_SLED_REFERENCE_TRACK=tracks/whistler-like.yaml: of that track). */
typedef struct {
    const char *id;
    double grid_value_m, tol_m;   /* the grid's judged worst and its tolerance, measured */
} sliver_case;

static void test_redrawn_example_against_reference(void **state)
{
    (void)state;
    static const sliver_case cases[] = { { "curve10-right-834m", 0.1815, 0.0226 },
                                         { "t2-exit-inside", -0.2135, 0.0171 } };
    const bool full = getenv("TA_FULL_REFERENCE") && strcmp(getenv("TA_FULL_REFERENCE"), "1") == 0;
    ta_track ex;
    ta_rules r;
    ta_judged_items its;
    ta_diag_list d;
    ta_diag_init(&d);
    /* a measurement's choice (TA_FULL_REFERENCE=1): another track under the same rules */
    const char *track = full && getenv("TA_SLED_REFERENCE_TRACK") ? getenv("TA_SLED_REFERENCE_TRACK")
                                                                    : "tracks/example-design.yaml";
    if (ta_track_load(track, &ex, &d) != TA_OK ||
        ta_rules_load("rules/homologation.yaml", &r, &d) != TA_OK || ta_judged_items_make(&ex, &r, &its, &d) != TA_OK) {
        ta_diag_print_all(stderr, &d);
        fail();
    }
    ta_ride_model_setup m;
    ta_audit_ride_model(&ex, &r, &m);
    ta_ride_nominal *nom;
    ta_sim *sim;
    char msg[256];
    if (ta_ride_nominal_create_model(&ex.centreline, &ex.surface, &ex.speed_model, TA_GRAVITY_MPS2, &m, &nom, msg,
                                     sizeof msg) != TA_OK || ta_sim_create(NULL, &sim, msg, sizeof msg) != TA_OK)
        fail_msg("%s", msg);
    ta_audit_options opts;
    ta_audit_options_defaults(&opts);
    int checked = 0, misses = 0;
    for (size_t i = 0; i < its.n; i++) {
        const ta_section *s = &its.items[i];
        const sliver_case *c = NULL;
        for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++)
            if (strcmp(s->id, cases[k].id) == 0)
                c = &cases[k];
        if (!s->derived || (!c && !full))
            continue;
        ta_rules lat = r, ref = r;
        ref.ride.reference_grid = 21;
        ta_ride_envelope a, b;
        memset(&b, 0, sizeof b);
        if (ta_audit_judged_envelope(sim, &ex, nom, s, &lat, &opts, &a, &d) != TA_OK)
            fail_msg("%s: the judged envelope failed", s->id);
        const bool grid = full || ta_check_full();
        if (grid && ta_audit_judged_envelope(sim, &ex, nom, s, &ref, &opts, &b, &d) != TA_OK)
            fail_msg("%s: the reference grid failed", s->id);
        double want = c ? c->grid_value_m : 0.0, tol = c ? c->tol_m : 0.0;
        if (grid && b.reached) {
            /* 0.05 deg of entry angle in the judged value at the grid's contact, or the bound's slope */
            ta_envelope_contact ec = { .station_m = b.station_m, .speed_mps = b.speed_mps,
                                       .entry_angle_deg = b.worst_angle_deg };
            double v0, v1;
            if (ta_audit_contact_value(sim, &ex, s, &r, &opts, &ec, &v0, msg, sizeof msg) != TA_OK)
                fail_msg("%s: %s", s->id, msg);
            ec.entry_angle_deg += TOL_SEARCH_DEG;
            if (ta_audit_contact_value(sim, &ex, s, &r, &opts, &ec, &v1, msg, sizeof msg) != TA_OK)
                fail_msg("%s: %s", s->id, msg);
            const double v = b.speed_mps * r.speed_factor, g = b.worst_angle_deg * M_PI / 180.0;
            want = b.worst_value_m;
            tol = fmax(v1 - v0, v * v * sin(2.0 * g) / (2.0 * TA_GRAVITY_MPS2) * (TOL_SEARCH_DEG * M_PI / 180.0));
        }
        const bool expect_reached = grid ? b.reached : c != NULL;
        printf("  %-20s lattice %s %+.4f m at %.3f deg (%d rides); %s %s %+.4f m (tolerance %.4f m)\n", s->id,
               a.reached ? "reached" : "not reached", a.worst_value_m, a.worst_angle_deg, a.rides,
               grid ? "grid 21x21x3x3 now" : "the grid as measured", expect_reached ? "reached" : "not reached",
               want, tol);
        checked++;
        if (a.reached != expect_reached || (expect_reached && a.worst_value_m < want - tol))
            misses++;
        ta_ride_envelope_free(&a);
        ta_ride_envelope_free(&b);
    }
    ta_sim_free(sim);
    ta_ride_nominal_free(nom);
    ta_judged_items_free(&its);
    ta_rules_free(&r);
    ta_track_free(&ex);
    ta_diag_free(&d);
    assert_true(checked >= (full ? 1 : 2));
    expect_near("locations the lattice misses (not reached, or short of the grid by more than its tolerance)",
                "the brute-force grid, judged", misses, 0, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_no_grip_is_the_point_mass),
        cmocka_unit_test(test_late_steer_box),
        cmocka_unit_test(test_against_reference),
        cmocka_unit_test(test_redrawn_example_against_reference),
    };
    if (getenv("TEST_FILTER"))
        cmocka_set_test_filter(getenv("TEST_FILTER"));
    return cmocka_run_group_tests(tests, setup, teardown);
}
