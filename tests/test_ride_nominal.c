/*
 * test_ride_nominal.c - the nominal ride ridden once per track and resumed
 * (src/ride/ride.c ta_ride_engine_trace / ta_ride_engine_resume; envelope.c
 * ta_ride_nominal, ta_ride_envelope_from).
 *
 * Oracle: the ride from the start itself.  A ride from the start that ends at
 * a station W (ta_ride_engine_run with stop_station_m = W) is what every
 * envelope starts from; resuming the traced nominal ride must give it bit for
 * bit (tolerance 0: the same end, station, states and time, and its contacts
 * after the checkpoint the same as the last ones of the ride from the start), so that
 * the audit's results do not change at all (make reports leaves reports/
 * unchanged).  Checked
 *   - on the example design at a station every 3.7 m, and on, just before and
 *     just after (1e-10 .. 1e-6 m) every grade station, curve end, transition
 *     end and cross-section station, where the pieces (and so the
 *     checkpoints) begin and end (make check: 1 station in 10 of the 3.7 m
 *     sweep, and each break station with 1 in 3 of the offsets about it, a
 *     fixed sample; make check-full: all);
 *   - on the example with every wall at 0.4 of its height, whose nominal ride
 *     goes over a wall: before and after that point (the resumed ride ends the
 *     same way, where the ride from the start does);
 *   - the cost: resuming near the finish takes at most a tenth of the steps
 *     of the ride from the start (it rides from the last checkpoint, one piece
 *     or one event back);
 *   - the envelopes: ta_ride_envelope_from one nominal ride equals
 *     ta_ride_envelope_of field by field and contact by contact (exactly) on
 *     20 m about the first four sections of the example, about a station
 *     closer to the start than the window (no nominal
 *     ride), at the finish, and, on the low-walled track, after the overtop
 *     (the search starts on the centreline at the 1-D model's speed).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ride_engine.h"
#include "ta_model.h"
#include "example_track.h"
#include "ta_audit.h"
#include "test_util.h"

#define G 9.80665

static ta_ride_start nominal_start(const ta_track *t)
{
    ta_ride_start st;
    memset(&st, 0, sizeof st);
    st.station_m = t->centreline.grade[0].station_m;
    st.speed_mps = t->centreline.start_speed_mps;
    ta_speed_params_fastest(&t->speed_model, G, &st.params);
    return st;
}

static void same_ride(double w, const ta_ride_result *a, const ta_ride_result *b)
{
    bool same = a->end == b->end && a->end_station_m == b->end_station_m && a->end_side == b->end_side &&
                a->overtop_by_m == b->overtop_by_m && a->end_lateral_m == b->end_lateral_m &&
                a->end_speed_mps == b->end_speed_mps && a->end_lateral_speed_mps == b->end_lateral_speed_mps &&
                a->end_time_s == b->end_time_s && b->n_contacts <= a->n_contacts;
    /* the resumed ride's contacts are those after its checkpoint: the last
     * ones of the ride from the start */
    for (size_t i = 0, k = a->n_contacts - b->n_contacts; same && i < b->n_contacts; i++, k++) {
        const ta_ride_contact *x = &a->contacts[k], *y = &b->contacts[i];
        same = x->station_m == y->station_m && x->time_s == y->time_s && x->side == y->side &&
               x->speed_mps == y->speed_mps && x->entry_angle_deg == y->entry_angle_deg &&
               x->lateral_speed_mps == y->lateral_speed_mps;
    }
    if (!same)
        fail_msg("stop at %.12g m: from the start %s at %.17g m, q %.17g, v %.17g, %zu contacts; resumed %s at "
                 "%.17g m, q %.17g, v %.17g, %zu contacts",
                 w, ta_ride_end_name(a->end), a->end_station_m, a->end_lateral_m, a->end_speed_mps, a->n_contacts,
                 ta_ride_end_name(b->end), b->end_station_m, b->end_lateral_m, b->end_speed_mps, b->n_contacts);
}

/* Resume against the ride from the start at stop station w. */
static void check_at(ride_engine *e, const ride_trace *tr, const ta_ride_start *st, double w, long *steps_run,
                     long *steps_resumed)
{
    char msg[256];
    ta_ride_start s2 = *st;
    s2.stop_station_m = w;
    ta_ride_result a, b;
    ta_status sa = ta_ride_engine_run(e, &s2, &a, msg, sizeof msg);
    ta_status sb = ta_ride_engine_resume(e, tr, w, &b, msg, sizeof msg);
    assert_int_equal(sa, sb);
    if (sa == TA_OK)
        same_ride(w, &a, &b);
    if (steps_run)
        *steps_run = a.steps;
    if (steps_resumed)
        *steps_resumed = b.steps;
    ta_ride_result_free(&a);
    ta_ride_result_free(&b);
}

/* Every station where the pieces can begin or end, and offsets around it:
 * under make check-full every offset of every station; under make check each
 * station itself and a fixed sample of 1 in 3 of the (station, offset) pairs
 * off it (ta_check_keep, test_util.h: every offset is kept at some stations). */
static void check_breaks(ride_engine *e, const ride_trace *tr, const ta_ride_start *st, const ta_track *t)
{
    const ta_centreline *c = &t->centreline;
    static const double off[] = { 0.0, -1e-10, 1e-10, -5e-10, 5e-10, -1e-9, 1e-9, -2e-9, 2e-9, -1e-6, 1e-6 };
    double *at = malloc((c->n_grade + 4 * c->n_curves + t->surface.n_sections) * sizeof *at);
    assert_non_null(at);
    size_t n = 0;
    for (size_t i = 0; i < c->n_grade; i++)
        at[n++] = c->grade[i].station_m;
    for (size_t i = 0; i < c->n_curves; i++) {
        const ta_curve *cv = &c->curves[i];
        at[n++] = cv->start_m;
        at[n++] = cv->start_m + cv->transition_m;
        at[n++] = cv->start_m + cv->length_m - cv->transition_m;
        at[n++] = cv->start_m + cv->length_m;
    }
    for (size_t i = 0; i < t->surface.n_sections; i++)
        at[n++] = t->surface.sections[i].station_m;
    const size_t n_off = sizeof off / sizeof *off;
    size_t kept[sizeof off / sizeof *off] = { 0 };
    for (size_t i = 0; i < n; i++)
        for (size_t k = 0; k < n_off; k++)
            if (at[i] + off[k] > st->station_m && (k == 0 || ta_check_keep(i * n_off + k, 3))) {
                check_at(e, tr, st, at[i] + off[k], NULL, NULL);
                kept[k]++;
            }
    for (size_t k = 0; k < n_off; k++)
        if (kept[k] == 0)
            fail_msg("offset %g m: no station checked", off[k]);
    free(at);
}

static void test_resume_is_the_ride(void **state)
{
    (void)state;
    ta_track t;
    load_example_point_mass(&t);
    ride_engine *e;
    char msg[256];
    assert_int_equal(ta_ride_engine_create(&t.centreline, &t.surface, &e, msg, sizeof msg), TA_OK);
    ta_ride_start st = nominal_start(&t);
    ride_trace *tr;
    ta_ride_result full;
    assert_int_equal(ta_ride_engine_trace(e, &st, &tr, &full, msg, sizeof msg), TA_OK);
    assert_non_null(tr);
    assert_int_equal(full.end, TA_RIDE_END_FINISH);
    ta_ride_result_free(&full);
    const double first = t.centreline.grade[0].station_m, last = t.centreline.grade[t.centreline.n_grade - 1].station_m;
    /* every 3.7 m under make check-full; 1 station in 10 of those (a fixed
     * sample, test_util.h) under make check */
    int kept = 0;
    for (unsigned long k = 0; first + 0.5 + 3.7 * (double)k < last; k++)
        if (ta_check_keep(k, 10)) {
            check_at(e, tr, &st, first + 0.5 + 3.7 * (double)k, NULL, NULL);
            kept++;
        }
    print_message("resumed at %d stations 3.7 m apart%s\n", kept, ta_check_full() ? "" : " (a sample: make check-full for all)");
    check_breaks(e, tr, &st, &t);
    check_at(e, tr, &st, last, NULL, NULL);   /* to the finish */
    long run_steps = 0, resumed_steps = 0;
    check_at(e, tr, &st, last - 20.0, &run_steps, &resumed_steps);
    if (!(resumed_steps * 10 <= run_steps))
        fail_msg("resuming at %g m took %ld steps, the ride from the start %ld", last - 20.0, resumed_steps, run_steps);
    /* a traced ride is to the finish without samples */
    ride_trace *bad;
    ta_ride_start s2 = st;
    s2.sample_interval_m = 5.0;
    assert_int_equal(ta_ride_engine_trace(e, &s2, &bad, &full, msg, sizeof msg), TA_ERR_INPUT);
    assert_null(bad);
    ta_ride_trace_free(tr);
    ta_ride_engine_free(e);
    ta_track_free(&t);
}

static void lower_walls(ta_track *t)
{
    for (size_t i = 0; i < t->surface.n_sections; i++)
        for (int k = 0; k < 2; k++)
            t->surface.sections[i].side[k].height_m *= 0.4;
}

static void test_resume_after_overtop(void **state)
{
    (void)state;
    ta_track t;
    load_example_point_mass(&t);
    lower_walls(&t);
    ride_engine *e;
    char msg[256];
    assert_int_equal(ta_ride_engine_create(&t.centreline, &t.surface, &e, msg, sizeof msg), TA_OK);
    ta_ride_start st = nominal_start(&t);
    ride_trace *tr;
    ta_ride_result full;
    assert_int_equal(ta_ride_engine_trace(e, &st, &tr, &full, msg, sizeof msg), TA_OK);
    assert_int_equal(full.end, TA_RIDE_END_OVERTOPPED);   /* the premise: the nominal ride leaves the track */
    const double over = full.end_station_m, last = t.centreline.grade[t.centreline.n_grade - 1].station_m;
    ta_ride_result_free(&full);
    for (double w = st.station_m + 0.5; w < last; w += 9.1)
        check_at(e, tr, &st, w, NULL, NULL);
    check_at(e, tr, &st, over, NULL, NULL);
    check_at(e, tr, &st, over + 1e-9, NULL, NULL);
    check_at(e, tr, &st, over - 1e-9, NULL, NULL);
    check_breaks(e, tr, &st, &t);
    ta_ride_trace_free(tr);
    ta_ride_engine_free(e);
    ta_track_free(&t);
}

static void same_envelope(double station, const ta_ride_envelope *a, const ta_ride_envelope *b)
{
    bool same = a->reached == b->reached && a->rides == b->rides && a->from_nominal == b->from_nominal &&
                a->overtopped == b->overtopped && a->airborne == b->airborne;
    if (same && a->reached)
        same = a->worst_angle_deg == b->worst_angle_deg && a->speed_mps == b->speed_mps &&
               a->station_m == b->station_m && a->lateral_offset_m == b->lateral_offset_m &&
               a->lateral_speed_mps == b->lateral_speed_mps && a->friction_coeff == b->friction_coeff &&
               a->drag_area_m2 == b->drag_area_m2;
    if (same && a->overtopped)
        same = a->overtop_station_m == b->overtop_station_m && a->overtop_by_m == b->overtop_by_m &&
               a->overtop_side == b->overtop_side;
    if (same && a->airborne)
        same = a->airborne_station_m == b->airborne_station_m;
    if (!same)
        fail_msg("envelope at %g m: alone %s %.17g deg (%d rides), from the nominal ride %s %.17g deg (%d rides)",
                 station, a->reached ? "reached" : "not reached", a->worst_angle_deg, a->rides,
                 b->reached ? "reached" : "not reached", b->worst_angle_deg, b->rides);
}

static void envelopes_agree(const ta_track *t, const double *stations, const ta_side *sides, size_t n)
{
    ta_ride_rules rr;
    ta_ride_rules_defaults(&rr);
    char msg[256];
    ta_ride_nominal *nom;
    assert_int_equal(ta_ride_nominal_create(&t->centreline, &t->surface, &t->speed_model, G, &nom, msg, sizeof msg),
                     TA_OK);
    const double first = t->centreline.grade[0].station_m, last = t->centreline.grade[t->centreline.n_grade - 1].station_m;
    for (size_t i = 0; i < n; i++) {
        /* a location of 20 m about the station (the old contact window) */
        double from = fmax(first, stations[i] - 10.0), to = fmin(last, stations[i] + 10.0);
        ta_ride_envelope a, b;
        ta_status sa = ta_ride_envelope_of(&t->centreline, &t->surface, &t->speed_model, G, &rr, from, to, sides[i],
                                           &a, msg, sizeof msg);
        ta_status sb = ta_ride_envelope_from(nom, &rr, from, to, sides[i], &b, msg, sizeof msg);
        assert_int_equal(sa, TA_OK);
        assert_int_equal(sb, TA_OK);
        same_envelope(stations[i], &a, &b);
        assert_int_equal(a.n_contacts, b.n_contacts);
        for (size_t k = 0; k < a.n_contacts; k++)
            assert_memory_equal(&a.contacts[k], &b.contacts[k], sizeof a.contacts[k]);
        ta_ride_envelope_free(&a);
        ta_ride_envelope_free(&b);
    }
    ta_ride_nominal_free(nom);
}

static void test_envelopes_from_one_nominal(void **state)
{
    (void)state;
    ta_track t;
    load_example_point_mass(&t);
    double st[16];
    ta_side sd[16];
    size_t n = 0;
    for (size_t i = 0; i < t.n_sections && n < 4; i++)
        if (t.sections[i].has_station && t.sections[i].has_side) {
            st[n] = t.sections[i].station_m;
            sd[n++] = t.sections[i].side;
        }
    assert_true(n >= 4);
    const double last = t.centreline.grade[t.centreline.n_grade - 1].station_m;
    st[n] = 30.0;   /* closer to the start than the window: no nominal ride */
    sd[n++] = TA_SIDE_LEFT;
    st[n] = last;
    sd[n++] = TA_SIDE_RIGHT;
    st[n] = 920.0;  /* a fillet the nominal ride meets (tests/test_ride.c) */
    sd[n++] = TA_SIDE_RIGHT;
    envelopes_agree(&t, st, sd, n);
    /* low walls: the nominal ride goes over one; an envelope after it */
    lower_walls(&t);
    ta_ride_start s0 = nominal_start(&t);
    ta_ride_result full;
    char msg[256];
    assert_int_equal(ta_ride_run(&t.centreline, &t.surface, &s0, &full, msg, sizeof msg), TA_OK);
    assert_int_equal(full.end, TA_RIDE_END_OVERTOPPED);
    double after[2] = { full.end_station_m + 100.0, full.end_station_m - 30.0 };
    ta_side sides[2] = { TA_SIDE_LEFT, TA_SIDE_RIGHT };
    ta_ride_result_free(&full);
    envelopes_agree(&t, after, sides, 2);
    ta_track_free(&t);
}

/* The sled's rides that differ only in where the heading kick happens
 * (envelope.c prefix_ride): a ride kicked at K resumed at the last checkpoint
 * before K of a ride kicked elsewhere, its earlier contacts taken from that
 * ride, is the ride from the start kicked at K, bit for bit (tolerance 0:
 * the end, its state and every contact).  Oracle: the ride from the start.
 * On the example under rules/homologation.yaml's driver, at the search's
 * tolerance 1e-7, a late steer of 0.2 s, the grip at its lowest and an aim
 * offset of 0.1 m, from 380 m to 900 m (curves 6-10, where the box's rides
 * meet fillets), kicks every 34 m from 880 m down to 404 m, each resumed
 * from the ride kicked latest so far (as the search keeps it), then the
 * other way up.  Without the checkpoints' last output station (CVODE
 * estimates its first step from the first one after a re-initialisation
 * and ends its root searches at one inside a step: two rides share a
 * checkpoint only if they asked for the same ones before it) a ride resumed
 * past the checkpoint it shares: 1 of these 30 (kicked at 424 m) ended
 * 1.4e-9 m off, and the homologation audit's JSON differed in the 10th
 * digit. */
static void test_kick_resume_is_the_ride(void **state)
{
    (void)state;
    ta_track t;
    ta_rules rules;
    ta_diag_list d;
    ta_diag_init(&d);
    if (ta_track_load("tracks/example-design.yaml", &t, &d) != TA_OK ||
        ta_rules_load("rules/homologation.yaml", &rules, &d) != TA_OK) {
        ta_diag_print_all(stderr, &d);
        fail();
    }
    ta_diag_free(&d);
    ride_engine *e;
    char msg[256];
    assert_int_equal(ta_ride_engine_create(&t.centreline, &t.surface, &e, msg, sizeof msg), TA_OK);
    assert_int_equal(ta_ride_engine_set_tolerance(e, 1e-7, msg, sizeof msg), TA_OK);
    /* the nominal sled ride to 380 m gives the start */
    ta_ride_start st = nominal_start(&t);
    st.model = TA_RIDE_SLED;
    ta_ride_sled_defaults(&st.sled);
    st.sled.driver = rules.ride.driver;
    st.sled.grip = t.grip.lo;
    st.sled.slip_speed_mps = t.grip_slip_speed_mps;
    st.stop_station_m = 380.0;
    ta_ride_result to;
    assert_int_equal(ta_ride_engine_run(e, &st, &to, msg, sizeof msg), TA_OK);
    assert_int_equal(to.end, TA_RIDE_END_STATION);
    st.station_m = 380.0;
    st.lateral_m = to.end_lateral_m;
    st.lateral_speed_mps = to.end_lateral_speed_mps;
    st.speed_mps = to.end_speed_mps;
    st.stop_station_m = 900.0;
    st.sled.errors.late_steer_s = 0.2;
    st.sled.errors.offset_m = 0.1;
    st.sled.errors.heading_kick_deg = 2.0;
    ta_ride_result_free(&to);
    int resumed = 0, compared = 0;
    long steps_full = 0, steps_resumed = 0;
    for (int pass = 0; pass < 2; pass++) {
        ride_trace *kept = NULL;
        ta_ride_contact *kept_c = NULL;
        size_t kept_n = 0;
        double kept_kick = -INFINITY;
        for (int k = 0; k <= 14; k++) {
            ta_ride_start sk = st;
            sk.sled.errors.kick_station_m = pass == 0 ? 880.0 - 34.0 * k : 390.0 + 34.0 * k;
            ta_ride_result a, b;
            assert_int_equal(ta_ride_engine_run(e, &sk, &a, msg, sizeof msg), TA_OK);
            const size_t from = kept ? ta_ride_trace_kick_resume(kept, sk.sled.errors.kick_station_m) : (size_t)-1;
            ride_trace *rec = NULL;
            assert_int_equal(ta_ride_engine_run_recorded(e, &sk, from != (size_t)-1 ? kept : NULL,
                                                         from != (size_t)-1 ? from : 0, &rec, &b, msg, sizeof msg),
                             TA_OK);
            assert_non_null(rec);
            /* the resumed ride's contacts: the kept ride's up to the checkpoint, then its own */
            size_t n_pre = 0;
            if (from != (size_t)-1) {
                const double at = ta_ride_trace_station(kept, from);
                while (n_pre < kept_n && kept_c[n_pre].station_m <= at)
                    n_pre++;
                resumed++;
            }
            steps_full += a.steps;
            steps_resumed += b.steps;
            /* with the kept ride's contacts before its own, it is the ride from the start whole */
            if (n_pre > 0) {
                ta_ride_contact *c = malloc((n_pre + b.n_contacts) * sizeof *c);
                assert_non_null(c);
                memcpy(c, kept_c, n_pre * sizeof *c);
                if (b.n_contacts)
                    memcpy(c + n_pre, b.contacts, b.n_contacts * sizeof *c);
                free(b.contacts);
                b.contacts = c;
                b.n_contacts += n_pre;
            }
            if (b.n_contacts != a.n_contacts)
                fail_msg("kick at %.1f m (resumed at checkpoint %zu): %zu contacts from the start, %zu resumed",
                         sk.sled.errors.kick_station_m, from, a.n_contacts, b.n_contacts);
            same_ride(sk.sled.errors.kick_station_m, &a, &b);
            compared++;
            if (sk.sled.errors.kick_station_m > kept_kick) {   /* the latest kick kept, as the search keeps it */
                ta_ride_trace_free(kept);
                free(kept_c);
                kept = rec;
                rec = NULL;
                kept_n = a.n_contacts;
                kept_c = malloc((kept_n ? kept_n : 1) * sizeof *kept_c);
                assert_non_null(kept_c);
                memcpy(kept_c, a.contacts, kept_n * sizeof *kept_c);
                kept_kick = sk.sled.errors.kick_station_m;
            }
            ta_ride_trace_free(rec);
            ta_ride_result_free(&a);
            ta_ride_result_free(&b);
        }
        ta_ride_trace_free(kept);
        free(kept_c);
    }
    printf("  %d kicked sled rides compared, %d resumed; %ld steps resumed against %ld from the start\n", compared,
           resumed, steps_resumed, steps_full);
    assert_true(resumed >= 14);   /* every ride of the first pass after the first */
    ta_ride_engine_free(e);
    ta_rules_free(&rules);
    ta_track_free(&t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_resume_is_the_ride),
        cmocka_unit_test(test_resume_after_overtop),
        cmocka_unit_test(test_envelopes_from_one_nominal),
        cmocka_unit_test(test_kick_resume_is_the_ride),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
