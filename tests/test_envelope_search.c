/*
 * test_envelope_search.c - the entry envelope's lattice search (src/ride/
 * envelope.c, issue 24) against an independent search, on the fillet
 * locations of the example design and four synthetic S-bend tracks
 * (tests/data/tracks/, tools/test_tracks.py).
 *
 * Oracle: brute force.  The reference search (ta_ride_rules.reference_grid)
 * rides an n x n grid over (lateral offset, lateral speed) times 3 x 3 over
 * (friction, drag area), every point, then a compass search in all four
 * dimensions from its 3 best points down to steps of 1e-4 of the box: a
 * search that shares nothing with the lattice but the ride.  Checks:
 *   - the lattice's worst angle is no more than 0.05 deg (issue 24) below the
 *     reference's: make check, n = 11 on every sixth location of the example
 *     (the first included: a fixed sample); make check-full (TA_CHECK_FULL=1),
 *     n = 21 on every location of the example; TA_FULL_REFERENCE=1 (a
 *     measurement, about 20 minutes per test on one core), n = 41, the figure,
 *     on every location of the five tracks;
 *   - nested boxes: the worst over a box (offset +-0.3 m, lateral speed
 *     +-0.5 m/s) is never below the worst over the box inside it (+-0.2 m,
 *     +-0.35 m/s) by more than the same 0.05 deg, and a location that the
 *     inner box reaches is reached by the outer (the same locations);
 *   - the search reports its convergence: converged_deg < 0.05 deg;
 *   - the one miss the full measurement found (a crest into the box's side,
 *     test_crest_into_the_side), against its grid;
 *   - the judged search (the audit's: steered by h_z + margin - h_w of each
 *     contact, the figure the verdict is made of, not by the entry angle):
 *     against the same grid steered by the same judge, the lattice's worst
 *     value no more than 0.05 deg's worth of h_z below the grid's (the rise
 *     of the simulated h_z + margin - h_w over 0.05 deg at the grid's worst
 *     contact, and at least the slope of the bound h_z <= v^2 sin^2(gamma) /
 *     2 g of doc/physics.md section 12: tol_value_m), nested boxes likewise
 *     (make check-full and the full measurement), on the same sample of
 *     locations as the angle's.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ta_audit.h"
#include "ta_model.h"
#include "test_util.h"

#define TOL_DEG 0.05   /* issue 24: agree with the brute-force grid within 0.05 deg */

static const char *const TRACKS[] = {
    "tests/data/tracks/example-point-mass.yaml",
    /* synthetic S-bends of 2-8 curves, fillets on both walls (tools/test_tracks.py) */
    "tests/data/tracks/two-curves.yaml", "tests/data/tracks/s-bends-4.yaml", "tests/data/tracks/s-bends-6.yaml",
    "tests/data/tracks/eight-curves.yaml",
};
#define N_TRACKS (sizeof TRACKS / sizeof TRACKS[0])

typedef struct {
    ta_track track;
    ta_ride_nominal *nominal;
    ta_judged_items items;
} one_track;

static ta_rules rules;
static one_track tracks[N_TRACKS];
static ta_sim *sim;   /* the judged search's fillet simulations */
static bool full;   /* TA_FULL_REFERENCE=1: every track and location at n = 41 */
static bool check_full;   /* TA_CHECK_FULL=1 (make check-full): every location of the example at n = 21 */

static int setup(void **state)
{
    (void)state;
    setvbuf(stdout, NULL, _IOLBF, 0);
    full = getenv("TA_FULL_REFERENCE") && strcmp(getenv("TA_FULL_REFERENCE"), "1") == 0;
    check_full = getenv("TA_CHECK_FULL") && strcmp(getenv("TA_CHECK_FULL"), "1") == 0;
    ta_diag_list d;
    ta_diag_init(&d);
    if (ta_rules_load("rules/homologation-point-mass.yaml", &rules, &d) != TA_OK) {
        ta_diag_print_all(stderr, &d);
        return -1;
    }
    for (size_t k = 0; k < N_TRACKS; k++) {
        one_track *o = &tracks[k];
        char msg[256];
        if (ta_track_load(TRACKS[k], &o->track, &d) != TA_OK ||
            ta_ride_nominal_create(&o->track.centreline, &o->track.surface, &o->track.speed_model, TA_GRAVITY_MPS2,
                                   &o->nominal, msg, sizeof msg) != TA_OK ||
            ta_judged_items_make(&o->track, &rules, &o->items, &d) != TA_OK) {
            ta_diag_print_all(stderr, &d);
            return -1;
        }
    }
    ta_diag_free(&d);
    char msg[256];
    if (ta_sim_create(NULL, &sim, msg, sizeof msg) != TA_OK) {
        fprintf(stderr, "%s\n", msg);
        return -1;
    }
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    for (size_t k = 0; k < N_TRACKS; k++) {
        ta_judged_items_free(&tracks[k].items);
        ta_ride_nominal_free(tracks[k].nominal);
        ta_track_free(&tracks[k].track);
    }
    ta_rules_free(&rules);
    ta_sim_free(sim);
    return 0;
}

static ta_ride_envelope envelope(const one_track *o, const ta_section *s, const ta_ride_rules *rr)
{
    ta_ride_envelope e;
    char msg[256];
    ta_status st = ta_ride_envelope_from(o->nominal, rr, s->station_from_m, s->station_to_m, s->side, &e, msg,
                                         sizeof msg);
    if (st != TA_OK)
        fail_msg("%s: %s", s->id, msg);
    ta_ride_envelope_free(&e);
    return e;
}

/* The audit's judged envelope of s with the ride rules rr (the rules'
 * containment otherwise): worst_value_m is h_z + margin - h_w at its worst
 * contact. */
static ta_ride_envelope judged(const one_track *o, const ta_section *s, const ta_ride_rules *rr)
{
    ta_rules r = rules;
    r.ride = *rr;
    ta_audit_options opts;
    ta_audit_options_defaults(&opts);
    ta_diag_list d;
    ta_diag_init(&d);
    ta_ride_envelope e;
    if (ta_audit_judged_envelope(sim, &o->track, o->nominal, s, &r, &opts, &e, &d) != TA_OK) {
        ta_diag_print_all(stderr, &d);
        fail_msg("%s: the judged envelope failed", s->id);
    }
    ta_diag_free(&d);
    return e;
}

/* 0.05 deg of entry angle in h_z at envelope e's worst contact on s (m):
 * the rise of the audit's value (h_z + margin - h_w, the fillet simulated)
 * from that contact's angle to 0.05 deg more, and at least the slope of the
 * bound h_z <= v^2 sin^2(gamma) / (2 g) (doc/physics.md section 12) times
 * 0.05 deg, where h_z is flat (returned to the floor).  Near a change of
 * regime h_z rises up to 3x faster than the bound's slope (eight-curves,
 * right wall 150-252 m: 1.04 cm over 0.032 deg at 15.3 deg and 19 m/s). */
static double tol_value_m(const one_track *o, const ta_section *s, const ta_ride_envelope *e)
{
    const double v = e->speed_mps * rules.speed_factor, g = e->worst_angle_deg * M_PI / 180.0;
    const double bound = v * v * sin(2.0 * g) / (2.0 * TA_GRAVITY_MPS2) * (TOL_DEG * M_PI / 180.0);
    ta_envelope_contact c = { .station_m = e->station_m, .speed_mps = e->speed_mps,
                              .entry_angle_deg = e->worst_angle_deg };
    ta_audit_options opts;
    ta_audit_options_defaults(&opts);
    double v0, v1;
    char msg[512];
    if (ta_audit_contact_value(sim, &o->track, s, &rules, &opts, &c, &v0, msg, sizeof msg) != TA_OK)
        fail_msg("%s: %s", s->id, msg);
    c.entry_angle_deg += TOL_DEG;
    if (ta_audit_contact_value(sim, &o->track, s, &rules, &opts, &c, &v1, msg, sizeof msg) != TA_OK)
        fail_msg("%s: %s", s->id, msg);
    return fmax(v1 - v0, bound);
}

/* The locations checked: every one of every track with TA_FULL_REFERENCE=1;
 * every one of the example's with TA_CHECK_FULL=1; else every sixth of the
 * example's, the first included (a fixed sample). */
static bool sampled(size_t track, const ta_section *s, int *k)
{
    const char *only = getenv("TA_REFERENCE_TRACKS");   /* a measurement's choice: "1234" */
    if (only && !strchr(only, (int)('0' + track)))
        return false;
    const char *id = getenv("TA_REFERENCE_ID");   /* a measurement's choice: one location's id */
    if (id && strcmp(id, s->id) != 0)
        return false;
    if (full)
        return true;
    return track == 0 && (check_full || (*k)++ % 6 == 0);
}

/* The brute-force grid's n: 41 (the issue's) with TA_FULL_REFERENCE=1, 21
 * under make check-full, else 11; TA_REFERENCE_N=n for a measurement. */
static int reference_n(void)
{
    if (getenv("TA_REFERENCE_N"))
        return atoi(getenv("TA_REFERENCE_N"));
    return full ? 41 : check_full ? 21 : 11;
}

static void test_lattice_against_reference(void **state)
{
    (void)state;
    int n_loc = 0;
    double worst_gap = 0.0;
    for (size_t t = 0; t < N_TRACKS; t++) {
        int k = 0;
        for (size_t i = 0; i < tracks[t].items.n; i++) {
            const ta_section *s = &tracks[t].items.items[i];
            if (!s->derived || !sampled(t, s, &k))
                continue;
            n_loc++;
            ta_ride_rules lat = rules.ride, ref = rules.ride;
            ref.reference_grid = reference_n();
            ta_ride_envelope a = envelope(&tracks[t], s, &lat), b = envelope(&tracks[t], s, &ref);
            double va = a.reached ? a.worst_angle_deg : 0.0, vb = b.reached ? b.worst_angle_deg : 0.0;
            printf("  %-14.14s %-22s %-5s %7.1f-%7.1f m: lattice %8.4f deg (%4d rides, converged %.4f), reference "
                   "%dx%dx3x3 %8.4f deg (%5d rides)\n", tracks[t].track.name, s->id, ta_side_name(s->side),
                   s->station_from_m, s->station_to_m, va, a.rides, a.converged_deg, ref.reference_grid,
                   ref.reference_grid, vb, b.rides);
            expect_near("lattice worst angle, deg", "brute-force grid + compass refinement", fmin(va, vb), vb, TOL_DEG);
            assert_true(a.converged_deg < TOL_DEG);
            if (vb - va > worst_gap)
                worst_gap = vb - va;
        }
    }
    printf("  %d locations; largest shortfall of the lattice %.4f deg (tolerance %.2f)\n", n_loc, worst_gap, TOL_DEG);
    assert_true(n_loc >= (full ? 30 : check_full ? 15 : 3));
}

/* Nested boxes: the worst over a box (offset +-0.3 m, lateral speed +-0.5
 * m/s) is never below the worst over the box inside it (+-0.2 m, +-0.35 m/s)
 * by more than the tolerance, and a location the inner box reaches is
 * reached by the outer; by the angle (ta_ride_envelope_from) or judged (the
 * audit's search, in h_z + margin - h_w, to 0.05 deg's worth of h_z). */
static void nested_boxes(bool by_judge)
{
    for (size_t t = 0; t < N_TRACKS; t++) {
        int k = 0;
        for (size_t i = 0; i < tracks[t].items.n; i++) {
            const ta_section *s = &tracks[t].items.items[i];
            if (!s->derived || !sampled(t, s, &k))
                continue;
            ta_ride_rules outer = rules.ride, inner = rules.ride;
            inner.lateral_offset_m = 0.2;
            inner.steering_speed_mps = 0.35;
            ta_ride_envelope a = by_judge ? judged(&tracks[t], s, &outer) : envelope(&tracks[t], s, &outer);
            ta_ride_envelope b = by_judge ? judged(&tracks[t], s, &inner) : envelope(&tracks[t], s, &inner);
            double va = by_judge ? a.worst_value_m : a.worst_angle_deg;
            double vb = by_judge ? b.worst_value_m : b.worst_angle_deg;
            printf("  %-14.14s %-22s outer %+8.4f %s (%d rides), inner %+8.4f %s (%d rides)\n", tracks[t].track.name,
                   s->id, a.reached ? va : NAN, by_judge ? "m" : "deg", a.rides, b.reached ? vb : NAN,
                   by_judge ? "m" : "deg", b.rides);
            if (b.reached)
                assert_true(a.reached);
            if (a.reached && b.reached)
                expect_near(by_judge ? "judged value, inner box less outer box, m"
                                     : "worst angle, inner box less outer box, deg",
                            "a box inside another: never larger", fmax(vb - va, 0.0), 0.0,
                            by_judge ? tol_value_m(&tracks[t], s, &b) : TOL_DEG);
        }
    }
}

static void test_nested_boxes(void **state)
{
    (void)state;
    nested_boxes(false);
}

static void test_judged_against_reference(void **state)
{
    (void)state;
    int n_loc = 0, misses = 0;
    double worst_gap = 0.0, worst_share = 0.0;
    for (size_t t = 0; t < N_TRACKS; t++) {
        int k = 0;
        for (size_t i = 0; i < tracks[t].items.n; i++) {
            const ta_section *s = &tracks[t].items.items[i];
            if (!s->derived || !sampled(t, s, &k))
                continue;
            n_loc++;
            ta_ride_rules lat = rules.ride, ref = rules.ride;
            ref.reference_grid = reference_n();
            ta_ride_envelope a = judged(&tracks[t], s, &lat), b = judged(&tracks[t], s, &ref);
            assert_true(a.judged && b.judged);
            assert_int_equal(a.reached, b.reached);   /* the same rides reach the wall or none does */
            if (!b.reached)
                continue;
            const double tol = tol_value_m(&tracks[t], s, &b), gap = b.worst_value_m - a.worst_value_m;
            printf("  %-14.14s %-22s %-5s: lattice %+8.4f m at %7.3f deg, %.2f m/s, %.1f m (%4d rides, converged "
                   "%.5f m), reference %dx%dx3x3 %+8.4f m at %7.3f deg, %.2f m/s, %.1f m (%5d rides); tolerance "
                   "%.4f m\n", tracks[t].track.name, s->id, ta_side_name(s->side), a.worst_value_m, a.worst_angle_deg,
                   a.speed_mps, a.station_m, a.rides, a.converged_value, ref.reference_grid, ref.reference_grid,
                   b.worst_value_m, b.worst_angle_deg, b.speed_mps, b.station_m, b.rides, tol);
            if (getenv("TA_REFERENCE_ID"))   /* one location measured: the box points of both */
                printf("  box points: lattice dq %+.5f m, dw %+.5f m/s, mu %.5f, CdA %.5f; "
                       "reference dq %+.5f m, dw %+.5f m/s, mu %.5f, CdA %.5f; location %.3f-%.3f m\n",
                       a.lateral_offset_m, a.lateral_speed_mps, a.friction_coeff, a.drag_area_m2,
                       b.lateral_offset_m, b.lateral_speed_mps, b.friction_coeff, b.drag_area_m2, s->station_from_m, s->station_to_m);
            /* every location measured before the verdict (a miss is listed, the test fails at the end) */
            if (gap > tol || !(a.converged_value < tol)) {
                printf("  MISS: %s %s: %.4f m below the grid (tolerance %.4f), converged %.5f m\n",
                       tracks[t].track.name, s->id, gap, tol, a.converged_value);
                misses++;
            }
            if (gap > worst_gap)
                worst_gap = gap;
            if (gap / tol > worst_share)
                worst_share = gap / tol;
        }
    }
    printf("  %d locations; largest shortfall of the judged lattice %.4f m (%.0f%% of its tolerance); %d over it\n",
           n_loc, worst_gap, 100.0 * worst_share, misses);
    expect_near("locations where the judged lattice is short of the grid by more than 0.05 deg's worth of h_z",
                "brute-force grid + compass refinement, same judge", misses, 0, 0);
    assert_true(n_loc >= (full ? 30 : check_full ? 15 : 3));
}

/* make check-full and the full measurement only: make check holds the judged
 * search to the grid (test_judged_against_reference) and the angle's boxes
 * (test_nested_boxes), within its 60 s */
static void test_judged_nested_boxes(void **state)
{
    (void)state;
    if (!full && !check_full) {
        printf("  (make check-full: the judged search's nested boxes)\n");
        return;
    }
    nested_boxes(true);
}

/* The case that the full measurement found missed (issue 24's only one over
 * the tolerance): s-bends-6, right wall 250-410 m, where a crest of f rises
 * towards the box's side dq = +0.3 m askew to the search's moves (falling 23
 * deg per box width on one side, rising 1.3 deg per box width along it); the
 * search in the box stopped at 11.3797 deg, 0.0547 below the 41 x 41 x 3 x 3
 * grid's 11.4344 deg, until the faces were refined (envelope.c).  make check
 * holds the lattice to that grid's figure, as the full measurement gave it
 * (TA_FULL_REFERENCE=1, at SEARCH_TOL 1e-7); make check-full rides the grid
 * again. */
static void test_crest_into_the_side(void **state)
{
    (void)state;
    const one_track *o = &tracks[3];
    const ta_section *loc = NULL;
    for (size_t i = 0; i < o->items.n; i++)
        if (o->items.items[i].derived && o->items.items[i].side == TA_SIDE_RIGHT &&
            fabs(o->items.items[i].station_from_m - 250.0) < 0.5)
            loc = &o->items.items[i];
    assert_non_null(loc);
    ta_ride_rules lat = rules.ride, ref = rules.ride;
    ta_ride_envelope a = envelope(o, loc, &lat);
    double grid = 11.4344;
    if (check_full || full) {
        ref.reference_grid = 41;
        ta_ride_envelope b = envelope(o, loc, &ref);
        grid = b.worst_angle_deg;
    }
    printf("  s-bends-6 %s: lattice %.4f deg (%d rides, dq %+.4f m, dw %+.4f m/s), grid 41x41x3x3 %.4f deg%s\n",
           loc->id, a.worst_angle_deg, a.rides, a.lateral_offset_m, a.lateral_speed_mps, grid,
           check_full || full ? "" : " (as measured)");
    expect_near("lattice worst angle, deg", "brute-force grid + compass refinement", fmin(a.worst_angle_deg, grid),
                grid, TOL_DEG);
}

/* The reason for the judged search: on the example's right wall 260-412 m
 * (s1-right) the steepest contact is not the most dangerous one.  Oracle:
 * the contacts the search steered by the angle keeps, each judged by the
 * audit (ta_audit_contact_value), the largest value of them; the judged
 * search must find at least that plus 1 cm (measured 2026-12-22: 2.0585 m of
 * h_z by the angle's contacts, 2.0731 m judged, at 29.04 against 29.13 m/s).
 * make check-full (two envelopes of 7,000 rides). */
static void test_judged_beats_the_angle(void **state)
{
    (void)state;
    if (!full && !check_full) {
        printf("  (make check-full: the judged search against the angle's contacts on s1-right)\n");
        return;
    }
    const one_track *o = &tracks[0];
    const ta_section *s = NULL;
    for (size_t i = 0; i < o->items.n; i++)
        if (strcmp(o->items.items[i].id, "s1-right") == 0)
            s = &o->items.items[i];
    assert_non_null(s);
    ta_ride_envelope e;
    char msg[512];
    assert_int_equal(ta_ride_envelope_from(o->nominal, &rules.ride, s->station_from_m, s->station_to_m, s->side, &e,
                                           msg, sizeof msg), TA_OK);
    ta_audit_options opts;
    ta_audit_options_defaults(&opts);
    double by_angle = -INFINITY;
    for (size_t i = 0; i < e.n_contacts; i++) {
        double v;
        assert_int_equal(ta_audit_contact_value(sim, &o->track, s, &rules, &opts, &e.contacts[i], &v, msg, sizeof msg),
                         TA_OK);
        by_angle = fmax(by_angle, v);
    }
    size_t n = e.n_contacts;
    ta_ride_envelope_free(&e);
    ta_ride_envelope j = judged(o, s, &rules.ride);
    printf("  s1-right: the angle's %zu contacts judged %+.4f m; the judged search %+.4f m at %.3f deg, %.2f m/s\n", n,
           by_angle, j.worst_value_m, j.worst_angle_deg, j.speed_mps);
    assert_true(j.worst_value_m >= by_angle + 0.01);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_lattice_against_reference),
        cmocka_unit_test(test_nested_boxes),
        cmocka_unit_test(test_crest_into_the_side),
        cmocka_unit_test(test_judged_against_reference),
        cmocka_unit_test(test_judged_nested_boxes),
        cmocka_unit_test(test_judged_beats_the_angle),
    };
    if (getenv("TEST_FILTER"))
        cmocka_set_test_filter(getenv("TEST_FILTER"));   /* one test of these: TEST_FILTER=test_nested_boxes */
    return cmocka_run_group_tests(tests, setup, teardown);
}
