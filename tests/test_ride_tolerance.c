/*
 * test_ride_tolerance.c - the envelope search's rides at CVODE's 1e-7
 * (envelope.c SEARCH_TOL, issue 28) against the same rides at the ride's own
 * 1e-9 (src/ride/ride.c REL_TOL).
 *
 * Oracle: the ride at 1e-9, whose energy holds to 4e-8 relative
 * (tests/test_ride.c).  The search judges every contact of its rides, so what
 * the looser tolerance may move is each contact: its entry angle, its station
 * and its speed, and each ride's end.  Tolerances, argued from the envelope's
 * stated accuracy (its agreement with the brute-force grid, 0.05 deg,
 * tests/test_envelope_search.c): an entry angle within 2.5e-3 deg (5% of it),
 * a station and an overtop or airborne point within 1 cm, a speed within
 * 1e-3 m/s.  Measured on all cases: 1.24e-3 deg, 6.5 mm and 2.3e-4 m/s, all
 * at one contact, a 0.32 deg graze at 201.9 m after a ride along the left
 * bank (at a graze the station is ill-conditioned: 1/tan(0.32 deg) = 180 m
 * of station per metre of lateral error).  The error scales with the
 * tolerance: 1.8e-2 deg at 1e-6, 1.0e-4 deg at 1e-8.  A grazing contact
 * (entry angle below 0.05 deg) may appear at one tolerance and not the
 * other (the root's sign change is then below the integration error), and
 * cannot move the search's worst beyond its 0.05 deg; none did here.
 *
 * Cases: the example design, a start every 25 m from 25 m to 1,275 m (the
 * nominal ride's state there, ridden at 1e-9), and from each the 3^4 box of
 * the homologation rules (lateral offset +-0.3 m, lateral speed +-0.5 m/s, the
 * speed model's friction and drag area ranges, each at its ends and middle),
 * every ride 80 m long (the 60 m window and a 20 m location), 4,131 pairs of
 * rides; `make check` runs every fourth start, `make check-full` all.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "example_track.h"
#include "ride_engine.h"
#include "ta_model.h"
#include "test_util.h"

#define G 9.80665
#define LOOSE 1e-7
#define ANGLE_TOL_DEG 2.5e-3
#define STATION_TOL_M 1e-2
#define SPEED_TOL_MPS 1e-3
#define GRAZING_DEG 0.05

static void ride(ride_engine *e, double tol, const ta_ride_start *st, ta_ride_result *r)
{
    char msg[256];
    assert_int_equal(ta_ride_engine_set_tolerance(e, tol, msg, sizeof msg), TA_OK);
    ta_status s = ta_ride_engine_run(e, st, r, msg, sizeof msg);
    if (s != TA_OK && s != TA_ERR_INPUT)
        fail_msg("ride from %g m: %s", st->station_m, msg);
    if (s == TA_ERR_INPUT)
        r->n_contacts = 0, r->end = TA_RIDE_END_STATION, r->end_station_m = -1.0;
}

/* The contact of b matching a's (same side, within STATION_TOL_M), or NULL. */
static const ta_ride_contact *match(const ta_ride_contact *c, const ta_ride_result *b)
{
    for (size_t i = 0; i < b->n_contacts; i++)
        if (b->contacts[i].side == c->side && fabs(b->contacts[i].station_m - c->station_m) <= STATION_TOL_M)
            return &b->contacts[i];
    return NULL;
}

static double worst_seen_deg, worst_station_m;
static size_t pairs, contacts, grazing;

static void compare(const ta_ride_start *st, const ta_ride_result *tight, const ta_ride_result *loose)
{
    pairs++;
    if (tight->end != loose->end)
        fail_msg("start %g m (q %+.3f, w %+.3f, mu %.4f, CdA %.3f): ends %s at 1e-9, %s at 1e-7", st->station_m,
                 st->lateral_m, st->lateral_speed_mps, st->params.friction_coeff, st->params.drag_area_m2,
                 ta_ride_end_name(tight->end), ta_ride_end_name(loose->end));
    expect_near("end station (m)", "the ride at 1e-9", loose->end_station_m, tight->end_station_m, STATION_TOL_M);
    for (int pass = 0; pass < 2; pass++) {
        const ta_ride_result *a = pass ? loose : tight, *b = pass ? tight : loose;
        for (size_t i = 0; i < a->n_contacts; i++) {
            const ta_ride_contact *c = &a->contacts[i], *m = match(c, b);
            if (!m) {
                if (!(c->entry_angle_deg < GRAZING_DEG)) {
                    for (int z = 0; z < 2; z++) { const ta_ride_result *R = z ? loose : tight;
                        fprintf(stderr, "%s end %s %.4f\n", z ? "loose" : "tight", ta_ride_end_name(R->end), R->end_station_m);
                        for (size_t j = 0; j < R->n_contacts; j++) fprintf(stderr, "  %s %.5f %.5f deg\n", ta_side_name(R->contacts[j].side), R->contacts[j].station_m, R->contacts[j].entry_angle_deg); }
                }
                if (!(c->entry_angle_deg < GRAZING_DEG))
                    fail_msg("start %g m (q %+.3f, w %+.3f): a %.4f deg contact at %.3f m %s only at %s",
                             st->station_m, st->lateral_m, st->lateral_speed_mps, c->entry_angle_deg, c->station_m,
                             ta_side_name(c->side), pass ? "1e-7" : "1e-9");
                grazing++;
                continue;
            }
            if (pass)
                continue;   /* each matched pair once */
            contacts++;
            expect_near("contact entry angle (deg)", "the ride at 1e-9", m->entry_angle_deg, c->entry_angle_deg,
                        ANGLE_TOL_DEG);
            expect_near("contact speed (m/s)", "the ride at 1e-9", m->speed_mps, c->speed_mps, SPEED_TOL_MPS);
            double d = fabs(m->entry_angle_deg - c->entry_angle_deg);
            if (d > worst_seen_deg) {
                worst_seen_deg = d;
                worst_station_m = c->station_m;
            }
        }
    }
}

/* A ride of track tr's start (the speed model's fastest end; the sled's
 * no-error ride when sled is given) ridden at 1e-9 to station at; *base: its
 * state there, to ride len metres on.  False when it does not get there. */
static bool start_at(ride_engine *en, const ta_track *tr, const ta_ride_sled *sled, double at, double len,
                     ta_ride_start *base)
{
    ta_ride_start st;
    memset(&st, 0, sizeof st);
    st.station_m = tr->centreline.grade[0].station_m;
    st.speed_mps = tr->centreline.start_speed_mps;
    ta_speed_params_fastest(&tr->speed_model, G, &st.params);
    if (sled) {
        st.model = TA_RIDE_SLED;
        st.sled = *sled;
    }
    st.stop_station_m = at;
    ta_ride_result r;
    ride(en, 0.0, &st, &r);
    const bool there = r.end == TA_RIDE_END_STATION;
    *base = st;
    base->station_m = r.end_station_m;
    base->lateral_m = r.end_lateral_m;
    base->lateral_speed_mps = r.end_lateral_speed_mps;
    base->speed_mps = r.end_speed_mps;
    base->stop_station_m = at + len;
    ta_ride_result_free(&r);
    return there;
}

/* The ride of p at 1e-9 and at LOOSE, compared. */
static void ride_pair(ride_engine *en, const ta_ride_start *p)
{
    ta_ride_result tight, loose;
    ride(en, 0.0, p, &tight);
    ride(en, LOOSE, p, &loose);
    compare(p, &tight, &loose);
    ta_ride_result_free(&tight);
    ta_ride_result_free(&loose);
}

static ta_track t;
static ride_engine *e;

static int setup(void **state)
{
    (void)state;
    load_example_point_mass(&t);
    char msg[256];
    if (ta_ride_engine_create(&t.centreline, &t.surface, &e, msg, sizeof msg) != TA_OK) {
        fprintf(stderr, "%s\n", msg);
        return -1;
    }
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    ta_ride_engine_free(e);
    ta_track_free(&t);
    return 0;
}

static void test_search_rides_at_loose_tolerance(void **state)
{
    (void)state;
    const ta_param_range mu = t.speed_model.friction_coeff, cda = t.speed_model.drag_area_m2;
    for (int k = 1; k * 25.0 <= 1275.0; k++) {
        if (!ta_check_full() && k % 4 != 1)
            continue;
        const double w = k * 25.0;
        ta_ride_start base;
        if (!start_at(e, &t, NULL, w, 80.0, &base))
            continue;
        for (int a = -1; a <= 1; a++)
            for (int b = -1; b <= 1; b++)
                for (int c = 0; c <= 2; c++)
                    for (int d = 0; d <= 2; d++) {
                        ta_ride_start p = base;
                        p.lateral_m += 0.3 * a;
                        p.lateral_speed_mps += 0.5 * b;
                        p.params.friction_coeff = mu.lo + 0.5 * c * (mu.hi - mu.lo);
                        p.params.drag_area_m2 = cda.lo + 0.5 * d * (cda.hi - cda.lo);
                        ride_pair(e, &p);
                    }
    }
    print_message("%zu pairs of rides, %zu contacts matched, %zu grazing (< %g deg) at one tolerance only; "
                  "largest entry angle change %.2e deg (at %.1f m; tolerance %g)\n",
                  pairs, contacts, grazing, GRAZING_DEG, worst_seen_deg, worst_station_m, ANGLE_TOL_DEG);
    assert_true(contacts > 100);   /* the cases reach the fillets */
}

/* The sled's rides at the search's tolerance (issue 26: the envelope over the
 * driver's errors rides the steered sled, doc/physics.md section 11, at the
 * same 1e-7 as the point mass's search).  Oracle and tolerances as above: the
 * same ride at 1e-9.  Cases: tracks/whistler-like.yaml under
 * rules/homologation.yaml's driver, a start every 100 m from 100 m to
 * 1,400 m (the no-error sled's state there at 1e-9, heading along the velocity
 * as the envelope starts), and from each the 3^4 box of the errors (late steer
 * 0, 0.2, 0.4 s; no kick, or 2 deg 20 or 45 m on; aim offset 0, 0.15, 0.3 m;
 * the grip's ends and middle), each ride 100 m; `make check` every fourth start. */
static void test_sled_rides_at_loose_tolerance(void **state)
{
    (void)state;
    ta_track w;
    ta_rules rules;
    ta_diag_list d;
    ta_diag_init(&d);
    if (ta_track_load("tracks/whistler-like.yaml", &w, &d) != TA_OK ||
        ta_rules_load("rules/homologation.yaml", &rules, &d) != TA_OK) {
        ta_diag_print_all(stderr, &d);
        fail();
    }
    ta_diag_free(&d);
    char msg[256];
    ride_engine *es = NULL;
    if (ta_ride_engine_create(&w.centreline, &w.surface, &es, msg, sizeof msg) != TA_OK)
        fail_msg("%s", msg);
    const ta_param_range grip = w.grip;
    ta_ride_sled sled;
    ta_ride_sled_defaults(&sled);
    sled.driver = rules.ride.driver;
    sled.grip = grip.lo;
    sled.slip_speed_mps = w.grip_slip_speed_mps;
    worst_seen_deg = 0.0;
    size_t contacts_before = contacts;
    for (int k = 1; k <= 14; k++) {
        if (!ta_check_full() && k % 4 != 1)
            continue;
        const double at = 100.0 * k;
        ta_ride_start base;
        if (!start_at(es, &w, &sled, at, 100.0, &base))
            continue;
        for (int a = 0; a <= 2; a++)
            for (int b = 0; b <= 2; b++)
                for (int c = 0; c <= 2; c++)
                    for (int g = 0; g <= 2; g++) {
                        ta_ride_start p = base;
                        p.sled.errors.late_steer_s = 0.2 * a;
                        if (b > 0) {
                            p.sled.errors.heading_kick_deg = 2.0;
                            p.sled.errors.kick_station_m = at + (b == 1 ? 20.0 : 45.0);
                        }
                        p.sled.errors.offset_m = 0.15 * c;
                        p.sled.grip = grip.lo + 0.5 * g * (grip.hi - grip.lo);
                        ride_pair(es, &p);
                    }
    }
    print_message("sled: %zu contacts matched; largest entry angle change %.2e deg (at %.1f m; tolerance %g)\n",
                  contacts - contacts_before, worst_seen_deg, worst_station_m, ANGLE_TOL_DEG);
    assert_true(contacts - contacts_before > 20);   /* the cases reach the fillets */
    ta_ride_engine_free(es);
    ta_rules_free(&rules);
    ta_track_free(&w);
}

/* The tolerance's domain: 0 (the default), [1e-9, 1e-4]; anything else is refused. */
static void test_tolerance_domain(void **state)
{
    (void)state;
    char msg[256];
    const double bad[] = { -1e-6, 1e-10, 1e-3, NAN, INFINITY };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++)
        assert_int_equal(ta_ride_engine_set_tolerance(e, bad[i], msg, sizeof msg), TA_ERR_INPUT);
    assert_int_equal(ta_ride_engine_set_tolerance(e, 1e-4, msg, sizeof msg), TA_OK);
    assert_int_equal(ta_ride_engine_set_tolerance(e, 0.0, msg, sizeof msg), TA_OK);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_search_rides_at_loose_tolerance),
        cmocka_unit_test(test_sled_rides_at_loose_tolerance),
        cmocka_unit_test(test_tolerance_domain),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
