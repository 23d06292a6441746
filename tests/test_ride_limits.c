/*
 * test_ride_limits.c - the ride (doc/physics.md section 10) at the edges of
 * its inputs: the example design without losses, a track as large as the
 * loader allows, a curve too tight for its cross-section.
 *
 * Oracles and tolerances:
 *   - energy on the example design as drawn for the point mass
 *     (tests/data/tracks/example-point-mass.yaml) with mu = 0 and no drag
 *     (the section 10 invariant, as test_ride.c checks it on its own track):
 *     v^2/2 + g (C_z(s) + z) + the w^2/2 each contact removes is constant at
 *     every 1 m sample to 1e-6 of v^2/2 there, from the start to the ride's
 *     end (without losses the sled overtops a wall at ~727 m: the energy holds
 *     to there), and from two perturbed starts (0.3 m left steering left at
 *     0.8 m/s; from 500 m at 25 m/s steering right), C_z in closed form per
 *     linear grade piece;
 *   - a track of 100,000 curves and 100,000 cross-sections (the loader's
 *     limits): the plan curvature the ride uses equals a scan of every curve
 *     (the definition, the first curve holding s) at 400,000 stations,
 *     exactly (the same arithmetic); one ride is created and run over all of
 *     it in under 20 s of CPU (it takes ~1-2 s; looking curves and banks up
 *     by scanning took hours: O(curves x pieces));
 *   - the fold: inside a curve of radius R at grade theta the surface's
 *     length along the track at offset y is cos(theta) - y / R per metre of
 *     station, zero at y = R cos(theta): a cross-section whose inside wall
 *     stands there or beyond (floor_width / 2 + corner radius) is refused with
 *     TA_ERR_INPUT (exact at the boundary: 1.0 + 1.0 = 2 cos(theta) R with R
 *     at that value is refused, 1e-9 m more is ridden); the outside never
 *     folds (a curve the other way with the same surface is ridden);
 *   - a start exactly on a toe (the floor's edge) is the ride from 1e-9 m
 *     inside it: the same contacts (station and angle, 1e-6) and samples
 *     (lateral and height, 1e-6 m); moving outwards onto a fillet, a contact
 *     at the start at gamma = atan(w / sqrt(v^2 - w^2)) on a straight
 *     (1e-9 deg);
 *   - a surface built by hand is checked as the loader checks a file: a floor
 *     narrower than TA_RIDE_MIN_FLOOR_WIDTH_M (1e-300 m rode with no contact
 *     and ended airborne), NaN, unsorted stations, radii outside [0, 10] m,
 *     heights not > 0 are TA_ERR_INPUT naming what is wrong;
 *   - "stopped" going forward while still moving across the track (an uphill
 *     outrun between banks, no losses): the end speed is the energy's,
 *     sqrt(v0^2 - 2 g (C_z + z)), to 1e-6 relative (it was reported as 0);
 *     straight up the floor the sled is at rest (0) where
 *     v0^2 - 0.05^2 = 2 g sin(theta) L (the stop speed, 1e-3 m).
 */
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "ride_surface.h"
#include "ta_model.h"
#include "ta_ride.h"
#include "ta_speed.h"
#include "test_util.h"

#include "ride_oracles.h"

/* ---- energy on the example design ------------------------------------------------- */

static void test_example_energy(void **state)
{
    (void)state;
    ta_track t;
    ta_diag_list d;
    ta_diag_init(&d);
    assert_int_equal(ta_track_load("tests/data/tracks/example-point-mass.yaml", &t, &d), TA_OK);
    ta_diag_free(&d);
    assert_true(t.has_surface);
    const ta_centreline *c = &t.centreline;
    /* the nominal start, one off-centre and steering left, one from 500 m
     * steering right at 25 m/s */
    const ta_ride_start starts[] = {
        { .station_m = c->grade[0].station_m, .speed_mps = c->start_speed_mps, .params = params(0.0, 0.0),
          .sample_interval_m = 1.0 },
        { .station_m = c->grade[0].station_m, .lateral_m = 0.3, .speed_mps = c->start_speed_mps,
          .lateral_speed_mps = 0.8, .params = params(0.0, 0.0), .sample_interval_m = 1.0 },
        { .station_m = 500.0, .lateral_m = -0.2, .speed_mps = 25.0, .lateral_speed_mps = -1.0,
          .params = params(0.0, 0.0), .sample_interval_m = 1.0 },
    };
    for (size_t k = 0; k < sizeof starts / sizeof *starts; k++) {
        const ta_ride_start *st = &starts[k];
        ta_ride_result r;
        char msg[256] = "";
        ta_status s = ta_ride_run(c, &t.surface, st, &r, msg, sizeof msg);
        if (s != TA_OK)
            fprintf(stderr, "ta_ride_run: %s\n", msg);
        assert_int_equal(s, TA_OK);
        const double E0 = 0.5 * st->speed_mps * st->speed_mps + G * centreline_height(c, st->station_m);
        double lost = 0.0, worst = 0.0, zmax = 0.0;
        size_t ic = 0;
        for (size_t i = 0; i < r.n_samples; i++) {
            const ta_ride_sample *p = &r.samples[i];
            for (; ic < r.n_contacts && r.contacts[ic].station_m <= p->station_m; ic++)
                lost += 0.5 * r.contacts[ic].lateral_speed_mps * r.contacts[ic].lateral_speed_mps;
            /* relative to the kinetic energy there: the start's 8 J/kg is not
             * the scale 100 m of drop later */
            const double K = 0.5 * p->speed_mps * p->speed_mps;
            double E = K + G * (centreline_height(c, p->station_m) + p->height_m);
            expect_near("v^2/2 + g (C_z + z) + lost", "energy, mu = 0, no drag (section 10), example design",
                        E + lost, E0, 1e-6 * K);
            worst = fmax(worst, fabs(E + lost - E0) / K);
            zmax = fmax(zmax, p->height_m);
        }
        fprintf(stderr,
                "  example from %g m, y %g m, w %g m/s, mu = 0, no drag: %s at %.2f m, %zu contacts, %zu samples; "
                "largest energy error %.2e of v^2/2, highest point %.2f m\n",
                st->station_m, st->lateral_m, st->lateral_speed_mps, ta_ride_end_name(r.end), r.end_station_m,
                r.n_contacts, r.n_samples, worst, zmax);
        assert_true(r.n_samples > 20);    /* a stretch of the track */
        assert_true(r.n_contacts >= 1);   /* whose contacts' energy is accounted for */
        if (k == 0)
            assert_true(r.n_samples > 500 && zmax > 0.3 && r.n_contacts >= 3);   /* through curves and banks */
        ta_ride_result_free(&r);
    }
    ta_track_free(&t);
}

/* ---- a track as large as the loader allows ------------------------------------------- */

#define N_BIG 100000

/* The definition: the first curve holding s, by a scan. */
static double curvature_scan(const ta_centreline *c, double s)
{
    for (size_t i = 0; i < c->n_curves; i++) {
        const ta_curve *cv = &c->curves[i];
        double u = s - cv->start_m, L = cv->length_m, T = cv->transition_m;
        if (u < 0.0 || u > L)
            continue;
        double k = 1.0 / cv->radius_m;
        if (T > 0.0 && u < T)
            k *= u / T;
        else if (T > 0.0 && u > L - T)
            k *= (L - u) / T;
        return cv->direction == TA_CURVE_LEFT ? k : -k;
    }
    return 0.0;
}

static void test_many_curves(void **state)
{
    (void)state;
    /* 100,000 curves of 12 m, 8 m apart or touching (every fourth ends where
     * the next begins), some without transitions; cross-sections every 20 m
     * turning each side from a fillet into a bank and back */
    ta_curve *cv = calloc(N_BIG, sizeof *cv);
    ta_ride_cross_section *xs = calloc(N_BIG, sizeof *xs);
    assert_non_null(cv);
    assert_non_null(xs);
    double s = 0.0;
    for (size_t i = 0; i < N_BIG; i++) {
        cv[i] = (ta_curve){ .start_m = s, .length_m = 12.0, .radius_m = 150.0 + (double)(i % 7),
                            .transition_m = i % 3 ? 3.0 : 0.0, .direction = i % 2 ? TA_CURVE_RIGHT : TA_CURVE_LEFT };
        s += i % 4 == 3 ? 12.0 : 20.0;
    }
    const double last = s + 10.0;
    for (size_t i = 0; i < N_BIG; i++) {
        double r = i % 2 ? 0.6 : 0.1;
        xs[i] = (ta_ride_cross_section){ .station_m = (double)i * (last / N_BIG),
                                         .side = { { r, 1.5 }, { 0.7 - r, 1.5 } } };
    }
    ta_grade_point gr[] = { { 0.0, 1.5 }, { last, 1.5 } };
    ta_centreline c = { 10.0, gr, 2, cv, N_BIG };
    ta_ride_surface sf = { 1.4, xs, N_BIG };

    /* the curvature: a binary search against the scan, at the curves' ends
     * (shared ends included), their transitions' ends and between */
    for (size_t i = 0; i < N_BIG; i += 250) {
        const ta_curve *k = &cv[i];
        double at[] = { k->start_m - 1.0, k->start_m, k->start_m + 1.0, k->start_m + k->transition_m,
                        k->start_m + 6.0, k->start_m + k->length_m - 1.0, k->start_m + k->length_m,
                        k->start_m + k->length_m + 0.5 };
        for (size_t j = 0; j < sizeof at / sizeof *at; j++)
            assert_true(ta_rs_curvature_signed(&c, at[j]) == curvature_scan(&c, at[j]));
    }

    clock_t t0 = clock();
    ta_ride_start st = { .station_m = 0.0, .speed_mps = 10.0, .params = params(0.004, 0.1),
                         .sample_interval_m = 100.0, .stop_station_m = 20000.0 };
    ta_ride_result r;
    char msg[256] = "";
    ta_status status = ta_ride_run(&c, &sf, &st, &r, msg, sizeof msg);
    double cpu_s = (double)(clock() - t0) / CLOCKS_PER_SEC;
    if (status != TA_OK)
        fprintf(stderr, "ta_ride_run: %s\n", msg);
    assert_int_equal(status, TA_OK);
    fprintf(stderr, "  100,000 curves, 100,000 cross-sections: %s at %.0f m, %zu contacts, %zu banks, %.2f s CPU\n",
            ta_ride_end_name(r.end), r.end_station_m, r.n_contacts, r.n_banks, cpu_s);
    assert_true(r.end == TA_RIDE_END_STATION && r.n_banks > 1000 && r.n_contacts > 100);
    assert_true(cpu_s < 20.0);
    ta_ride_result_free(&r);
    free(cv);
    free(xs);
}

/* ---- a curve too tight for its cross-section ---------------------------------------- */

static void test_fold(void **state)
{
    (void)state;
    const double grade_pct = 5.0, cos_t = 1.0 / sqrt(1.0 + 0.05 * 0.05);
    const double reach = 1.5 + 1.0;   /* floor 3 m, a 1 m corner on the left */
    ta_grade_point gr[] = { { 0.0, grade_pct }, { 200.0, grade_pct } };
    ta_ride_cross_section xs[] = { { 0.0, { { 1.0, 3.0 }, { 0.0, 3.0 } }, 0, 0 } };
    ta_ride_surface sf = { 3.0, xs, 1 };
    ta_ride_start st = { .station_m = 0.0, .speed_mps = 10.0, .params = params(0.005, 0.1),
                         .sample_interval_m = 5.0 };
    ta_ride_result r;
    char msg[512] = "";

    /* a left curve: its inside, the left wall, at R cos(theta) exactly folds */
    ta_curve cv = { 50.0, 30.0, reach / cos_t, 0.0, TA_CURVE_LEFT };
    ta_centreline c = { 10.0, gr, 2, &cv, 1 };
    ta_ride_fold f;
    assert_true(ta_ride_surface_folds(&c, &sf, &f));
    assert_int_equal(f.curve, 0);
    assert_int_equal(f.side, TA_SIDE_LEFT);
    expect_near("inside wall's offset", "floor_width / 2 + corner radius", f.reach_m, reach, 1e-12);
    expect_rel("fold limit", "R cos(theta)", f.limit_m, cv.radius_m * cos_t, 1e-12);
    assert_int_equal(ta_ride_run(&c, &sf, &st, &r, msg, sizeof msg), TA_ERR_INPUT);
    assert_non_null(strstr(msg, "folds over itself"));
    ta_ride_result_free(&r);
    cv.radius_m = 2.0;   /* well inside: the case the command line met (NaN-free nonsense before) */
    assert_int_equal(ta_ride_run(&c, &sf, &st, &r, msg, sizeof msg), TA_ERR_INPUT);
    ta_ride_result_free(&r);

    /* 1e-9 m more radius: no fold */
    cv.radius_m = reach / cos_t + 1e-9;
    assert_false(ta_ride_surface_folds(&c, &sf, &f));
    /* the same radius turning right: the 1 m corner is outside, the inside has 2 cm */
    cv.radius_m = 2.0;
    cv.direction = TA_CURVE_RIGHT;
    assert_false(ta_ride_surface_folds(&c, &sf, &f));
    msg[0] = '\0';
    ta_status s = ta_ride_run(&c, &sf, &st, &r, msg, sizeof msg);
    if (s != TA_OK)
        fprintf(stderr, "ta_ride_run: %s\n", msg);
    assert_int_equal(s, TA_OK);
    ta_ride_result_free(&r);
}

/* ---- a start exactly on a toe ------------------------------------------------------- */

/* The ride from q, and from q moved 1e-9 m onto the floor: the same ride
 * (the toe is the floor's edge), sample by sample. */
static void same_as_just_inside(const ta_centreline *c, const ta_ride_surface *sf, ta_ride_start st,
                                ta_ride_result *r)
{
    char msg[256] = "";
    ta_ride_result in;
    assert_int_equal(ta_ride_run(c, sf, &st, r, msg, sizeof msg), TA_OK);
    st.lateral_m -= copysign(1e-9, st.lateral_m);
    assert_int_equal(ta_ride_run(c, sf, &st, &in, msg, sizeof msg), TA_OK);
    assert_int_equal(r->end, in.end);
    assert_int_equal(r->n_contacts, in.n_contacts);
    for (size_t i = 0; i < r->n_contacts; i++) {
        assert_int_equal(r->contacts[i].side, in.contacts[i].side);
        expect_near("contact station", "the start 1e-9 m inside the toe", r->contacts[i].station_m,
                    in.contacts[i].station_m, 1e-6);
        expect_near("entry angle", "the start 1e-9 m inside the toe", r->contacts[i].entry_angle_deg,
                    in.contacts[i].entry_angle_deg, 1e-6);
    }
    assert_int_equal(r->n_samples, in.n_samples);
    for (size_t i = 0; i < r->n_samples; i++) {
        expect_near("lateral", "the start 1e-9 m inside the toe", r->samples[i].lateral_m, in.samples[i].lateral_m,
                    1e-6);
        expect_near("height", "the start 1e-9 m inside the toe", r->samples[i].height_m, in.samples[i].height_m,
                    1e-6);
    }
    ta_ride_result_free(&in);
}

static void test_start_on_toe(void **state)
{
    (void)state;
    ta_grade_point gr[] = { { 0.0, 5.0 }, { 300.0, 5.0 } };
    ta_curve cv = { 50.0, 60.0, 30.0, 10.0, TA_CURVE_LEFT };
    ta_centreline c = { 10.0, gr, 2, &cv, 1 };
    ta_ride_cross_section xs[] = { { 0.0, { { 0.0, 1.2 }, { 0.0, 1.2 } }, 0, 0 } };
    ta_ride_surface sf = { 1.4, xs, 1 };
    ta_ride_result r;

    /* moving outwards onto a fillet: a contact there and then, at
     * gamma = atan(w / u) (on the floor |X_s| u = sqrt(v^2 - w^2): 1e-9 deg) */
    ta_ride_start st = { .station_m = 0.0, .lateral_m = 0.7, .speed_mps = 4.0, .lateral_speed_mps = 1.0,
                         .params = params(0.005, 0.1), .sample_interval_m = 0.5, .stop_station_m = 40.0 };
    same_as_just_inside(&c, &sf, st, &r);
    assert_true(r.n_contacts >= 1);
    assert_int_equal(r.contacts[0].side, TA_SIDE_LEFT);
    expect_near("contact station", "the start", r.contacts[0].station_m, 0.0, 1e-9);
    expect_near("entry angle", "atan(w / sqrt(v^2 - w^2))", r.contacts[0].entry_angle_deg,
                atan(1.0 / sqrt(15.0)) / DEG, 1e-9);
    ta_ride_result_free(&r);
    st.lateral_m = -0.7, st.lateral_speed_mps = -1.0;   /* the other side */
    same_as_just_inside(&c, &sf, st, &r);
    assert_true(r.n_contacts >= 1 && r.contacts[0].side == TA_SIDE_RIGHT && r.contacts[0].station_m == 0.0);
    ta_ride_result_free(&r);

    /* at rest laterally on the outer toe in the curve, pushed outwards: it
     * leaves the floor onto the fillet, not along the floor's formulas past
     * the toe (before: 1.7 cm past it at height 0, 1.8 cm off the surface
     * a metre later) */
    st = (ta_ride_start){ .station_m = 80.0, .lateral_m = -0.7, .speed_mps = 12.6, .lateral_speed_mps = 0.0,
                          .params = params(0.005, 0.1), .sample_interval_m = 0.5, .stop_station_m = 100.0 };
    same_as_just_inside(&c, &sf, st, &r);
    ta_ride_result_free(&r);
}

/* ---- a surface built by hand: the loader's checks again ------------------------------- */

static void test_bad_surface(void **state)
{
    (void)state;
    ta_grade_point gr[] = { { 0.0, 5.0 }, { 100.0, 5.0 } };
    ta_centreline c = { 10.0, gr, 2, NULL, 0 };
    ta_ride_start st = { .station_m = 0.0, .speed_mps = 10.0, .params = params(0.005, 0.1),
                         .sample_interval_m = 5.0 };
    ta_ride_result r;
    char msg[512];
    const ta_ride_cross_section good = { 10.0, { { 0.1, 1.2 }, { 0.1, 1.2 } }, 0, 0 };
    struct {
        double floor_width_m;
        ta_ride_cross_section x[2];
        const char *what;
    } bad[] = {
        { 1e-300, { good, good }, "floor width" },   /* below the toe's resolution: no contact, airborne */
        { 0.19, { good, good }, "floor width" },
        { NAN, { good, good }, "floor width" },
        { 1.4, { good, { NAN, { { 0.1, 1.2 }, { 0.1, 1.2 } }, 0, 0 } }, "cross-section 2" },
        { 1.4, { good, { 5.0, { { 0.1, 1.2 }, { 0.1, 1.2 } }, 0, 0 } }, "cross-section 2" },
        { 1.4, { good, { 20.0, { { NAN, 1.2 }, { 0.1, 1.2 } }, 0, 0 } }, "cross-section 2" },
        { 1.4, { good, { 20.0, { { 0.1, 1.2 }, { -0.1, 1.2 } }, 0, 0 } }, "cross-section 2" },
        { 1.4, { good, { 20.0, { { 0.1, 1.2 }, { 11.0, 1.2 } }, 0, 0 } }, "cross-section 2" },
        { 1.4, { good, { 20.0, { { 0.1, 0.0 }, { 0.1, 1.2 } }, 0, 0 } }, "cross-section 2" },
        { 1.4, { good, { 20.0, { { 0.1, 1.2 }, { 0.1, INFINITY } }, 0, 0 } }, "cross-section 2" },
    };
    for (size_t i = 0; i < sizeof bad / sizeof *bad; i++) {
        ta_ride_surface sf = { bad[i].floor_width_m, bad[i].x, 2 };
        msg[0] = '\0';
        assert_int_equal(ta_ride_run(&c, &sf, &st, &r, msg, sizeof msg), TA_ERR_INPUT);
        if (!strstr(msg, bad[i].what))
            fail_msg("case %zu: '%s' does not name %s", i, msg, bad[i].what);
        ta_ride_result_free(&r);
    }
    ta_ride_cross_section ok[2] = { good, good };
    ok[1].station_m = 20.0;
    ta_ride_surface sf = { TA_RIDE_MIN_FLOOR_WIDTH_M, ok, 2 };
    assert_int_equal(ta_ride_run(&c, &sf, &st, &r, msg, sizeof msg), TA_OK);
    ta_ride_result_free(&r);
}

/* ---- stopped going forward, still moving across --------------------------------------- */

static void test_stop_moving_across(void **state)
{
    (void)state;
    /* an uphill outrun between two 1 m banks, no losses: started across the
     * floor at 3 m/s it stops going forward with its lateral speed intact */
    ta_grade_point gr[] = { { 0.0, -12.0 }, { 300.0, -12.0 } };
    ta_centreline c = { 6.0, gr, 2, NULL, 0 };
    ta_ride_cross_section xs[] = { { 0.0, { { 1.0, 3.0 }, { 1.0, 3.0 } }, 0, 0 } };
    ta_ride_surface sf = { 1.4, xs, 1 };
    ta_ride_start st = { .station_m = 0.0, .speed_mps = 6.0, .lateral_speed_mps = 3.0, .params = params(0.0, 0.0),
                         .sample_interval_m = 0.1 };
    ta_ride_result r;
    char msg[256] = "";
    assert_int_equal(ta_ride_run(&c, &sf, &st, &r, msg, sizeof msg), TA_OK);
    assert_int_equal(r.end, TA_RIDE_END_STOPPED);
    const ta_ride_sample *e = &r.samples[r.n_samples - 1];
    double v2 = 36.0 - 2.0 * G * (centreline_height(&c, r.end_station_m) + e->height_m);
    fprintf(stderr, "  stopped going forward at %.3f m, %.3f m/s across (energy: %.3f m/s)\n", r.end_station_m,
            r.end_speed_mps, sqrt(v2));
    assert_true(v2 > 1.0);   /* it is moving: the case */
    expect_rel("speed at the stop", "energy, mu = 0, no drag", r.end_speed_mps, sqrt(v2), 1e-6);
    expect_rel("last sample's speed", "energy, mu = 0, no drag", e->speed_mps, sqrt(v2), 1e-6);
    ta_ride_result_free(&r);
    /* straight up the floor: at rest */
    st.lateral_speed_mps = 0.0;
    assert_int_equal(ta_ride_run(&c, &sf, &st, &r, msg, sizeof msg), TA_OK);
    assert_int_equal(r.end, TA_RIDE_END_STOPPED);
    assert_true(r.end_speed_mps == 0.0 && r.samples[r.n_samples - 1].speed_mps == 0.0);
    expect_near("stopping station", "v0^2 / (2 g sin(theta))", r.end_station_m,
                (36.0 - 0.05 * 0.05) / (2.0 * G * 0.12 / sqrt(1.0 + 0.12 * 0.12)), 1e-3);
    ta_ride_result_free(&r);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_example_energy),
        cmocka_unit_test(test_many_curves),
        cmocka_unit_test(test_fold),
        cmocka_unit_test(test_start_on_toe),
        cmocka_unit_test(test_bad_surface),
        cmocka_unit_test(test_stop_moving_across),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
