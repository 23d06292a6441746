/*
 * test_warm_start.c - the warm start of the tolerance box's critical-angle
 * scans (ta_smallest_critical_angle, doc/physics.md section 12).
 *
 * Oracles:
 *  - the bound: h_z <= s0^2 sin^2(gamma) / (2 g) on a level quarter circle
 *    without friction (energy and angular momentum, section 12), checked on
 *    the simulation itself (reduction and integrator) within its accuracy
 *    target (TA_SIM_ACCURACY_REL, TA_SIM_ACCURACY_ABS_M);
 *  - the warm-started search against the full scan from 0.01 deg: the
 *    smallest of ta_critical_angle over the same inputs (each a full scan and
 *    the same refinement), to TA_ANGLE_XTOL_DEG, on random tolerance boxes
 *    (slopes, friction, centre-of-mass fractions, measured profiles);
 *  - the monotonicity the warm start relies on for a sloped quarter circle,
 *    h_z nondecreasing in the angle, on random cases at 0.05 deg steps, and its
 *    failure on measured profiles (a counter-example must be found: the reason
 *    profiles always scan in full).
 */
#include <stdlib.h>

#include "random_profile.h"
#include "ta_search.h"
#include "test_sim.h"
#include "test_util.h"

/* The bound holds on random level quarter circles, any regime. */
static void test_bound(void **state)
{
    (void)state;
    ta_sim *integ = random_oracle(1e-8); /* integrates every contact */
    assert_non_null(integ);
    double worst = 0.0; /* largest h_z / bound */
    int n = 0;
    for (int i = 0; i < 300; i++) {
        ta_sim_input in;
        ta_sim_input_defaults(&in);
        double R = 10.0 + 70.0 * random_uniform(), r = 0.002 + 0.3 * random_uniform();
        ta_surface_for_slope(&in.surface, R, r, 0.0);
        in.speed_mps = 5.0 + 45.0 * random_uniform();
        in.com_fraction = random_uniform() < 0.5 ? 1.0 : 0.2 + 0.8 * random_uniform();
        double a = 0.01 + 40.0 * random_uniform();
        double b = ta_zenith_bound_m(&in, a);
        assert_true(isfinite(b));
        ta_sim *s = i % 2 ? integ : sim;
        ta_sim_result res;
        assert_int_equal(ta_zenith_at(s, &in, a, &res), TA_OK);
        double tol = TA_SIM_ACCURACY_REL * b + TA_SIM_ACCURACY_ABS_M;
        if (res.zenith_height_m > b + tol)
            print_error("R %g r %g s0 %g f %g gamma %g: h_z %.9g > bound %.9g\n", R, r, in.speed_mps,
                        in.com_fraction, a, res.zenith_height_m, b);
        expect_near("h_z above the bound, m", "section 12: h_z <= s0^2 sin^2(gamma) / (2 g), accuracy target",
                    fmax(res.zenith_height_m - b, 0.0), 0.0, tol);
        if (b > 0.01)
            worst = fmax(worst, res.zenith_height_m / b);
        n++;
    }
    print_message("bound: %d cases, largest h_z / bound %.4f\n", n, worst);
    /* not proven where it does not apply */
    ta_sim_input in;
    ta_sim_input_defaults(&in);
    ta_surface_for_slope(&in.surface, 38.0, 0.125, 0.05);
    in.speed_mps = 39.81;
    assert_false(isfinite(ta_zenith_bound_m(&in, 8.0)));
    ta_surface_for_slope(&in.surface, 38.0, 0.125, 0.0);
    in.friction_coeff = 0.01;
    assert_false(isfinite(ta_zenith_bound_m(&in, 8.0)));
    ta_sim_free(integ);
}

/* h_z nondecreasing in the angle on random quarter circles (slopes to
 * +-0.3 rad, friction to 0.02, fractions 0.3-1), 0.01-30 deg at 0.05 deg. */
enum { NGRID = 600 };

static int first_drop(const ta_sim_result *r, int n, double *from, double *to, int *at)
{
    double hmax = -1.0;
    for (int i = 0; i < n; i++) {
        double h = r[i].zenith_height_m;
        if (h < hmax - TA_SIM_ACCURACY_REL * 10.0 * fmax(hmax, 0.1)) {
            *from = hmax;
            *to = h;
            *at = i;
            return 1;
        }
        hmax = fmax(hmax, h);
    }
    return 0;
}

static void test_monotone_quarter_circle(void **state)
{
    (void)state;
    static double ang[NGRID];
    static ta_sim_result r[NGRID];
    for (int i = 0; i < NGRID; i++)
        ang[i] = 0.01 + 0.05 * i;
    int cases = 0;
    for (int c = 0; c < 60; c++) {
        ta_sim_input in;
        ta_sim_input_defaults(&in);
        double R = 15.0 + 65.0 * random_uniform(), r0 = 0.003 + 0.3 * random_uniform();
        double slope = c % 4 == 0 ? 0.0 : 0.3 * (2.0 * random_uniform() - 1.0);
        ta_surface_for_slope(&in.surface, R, r0, slope);
        in.speed_mps = 15.0 + 30.0 * random_uniform();
        in.com_fraction = random_uniform() < 0.3 ? 0.3 + 0.7 * random_uniform() : 1.0;
        in.friction_coeff = random_uniform() < 0.3 ? 0.02 * random_uniform() : 0.0;
        size_t bad = 0;
        assert_int_equal(ta_zenith_batch(sim, &in, ang, NGRID, r, &bad), TA_OK);
        double from = 0.0, to = 0.0;
        int at = 0;
        if (first_drop(r, NGRID, &from, &to, &at))
            print_error("R %g r %g slope %g s0 %g: h_z falls from %.6g to %.6g m at %g deg\n", R, r0, slope,
                        in.speed_mps, from, to, ang[at]);
        assert_false(first_drop(r, NGRID, &from, &to, &at));
        cases++;
    }
    print_message("quarter circle: h_z nondecreasing at 0.05 deg steps in %d random cases\n", cases);
}

/* Measured profiles: h_z is not monotone (a release at a ripple's crest).
 * The search for a counter-example rides the fixed seed's profiles in turn;
 * under make check it starts at NOT_MONOTONE_FROM, the first found by make
 * check-full (which rides every one from the first; the simulator's default
 * settings, re-contact on): those before it are drawn (the same sequence for
 * the tests after) but not ridden, 16 s of CPU less.  Should the model change
 * so that it no longer falls, the search goes on to the next (and fails if
 * none falls): then set it to the one make check-full prints. */
#define NOT_MONOTONE_FROM 21
static void test_profiles_not_monotone(void **state)
{
    (void)state;
    enum { MAXP = 4000 };
    static double y[MAXP], z[MAXP], ang[NGRID];
    static ta_sim_result r[NGRID];
    for (int i = 0; i < NGRID; i++)
        ang[i] = 0.01 + 0.05 * i;
    const int from_profile = ta_check_full() ? 1 : NOT_MONOTONE_FROM;
    int found = 0, tried = 0;
    for (int c = 0; c < 400 && !found; c++) {
        random_profile rp;
        ta_profile *p = NULL;
        ta_sim_input in;
        ta_sim_input_defaults(&in);
        double slope_max = 0.3 * random_uniform();
        in.speed_mps = 15.0 + 30.0 * random_uniform();
        if (!random_section(&rp, y, z, MAXP, slope_max, &p, &in.surface))
            continue;
        tried++;
        if (tried < from_profile) {
            ta_profile_free(p);
            continue;
        }
        size_t bad = 0;
        double from = 0.0, to = 0.0;
        int at = 0;
        if (ta_zenith_batch(sim, &in, ang, NGRID, r, &bad) == TA_OK && first_drop(r, NGRID, &from, &to, &at) &&
            from - to > 0.1) {
            found = 1;
            print_message("profile %d (slope %.3f, %.2f m/s): h_z falls from %.4f m to %.4f m at %.2f deg "
                          "(searched from profile %d%s)\n",
                          tried, in.surface.slope_rad, in.speed_mps, from, to, ang[at], from_profile,
                          from_profile > 1 ? ": make check-full from the first" : "");
            /* a threshold between the two: the search still finds the first crossing */
            double thr = 0.5 * (from + to), full = 0.0;
            ta_critical own, warm;
            char msg[256];
            assert_int_equal(ta_critical_angle(sim, &in, thr, 30.0, &own, msg, sizeof msg), TA_OK);
            size_t which = 0;
            long sims = 0;
            assert_int_equal(
                ta_smallest_critical_angle(sim, &in, 1, thr, 30.0, &which, &warm, &sims, msg, sizeof msg), TA_OK);
            assert_true(own.found && warm.found);
            full = own.angle_deg;
            assert_true(full < ang[at]);
            expect_near("critical angle deg", "the full scan from 0.01 deg", warm.angle_deg, full, TA_ANGLE_XTOL_DEG);
        }
        ta_profile_free(p);
    }
    assert_true(found);
}

/* Random tolerance boxes: the warm-started smallest critical angle over the
 * corners is the full scan's. */
static void test_warm_against_full_scan(void **state)
{
    (void)state;
    enum { MAXP = 4000, MAXIN = 17 };
    static double y[MAXP], z[MAXP];
    long sims_warm = 0, sims_full = 0;
    int boxes = 0, fallbacks = 0, exact = 0, none = 0, proven = 0;
    for (int b = 0; b < 48; b++) {
        ta_sim_input nom;
        ta_sim_input_defaults(&nom);
        ta_profile *prof = NULL;
        random_profile rp;
        int kind = b % 4; /* 0 level, 1 sloped, 2 sloped with friction, 3 a measured profile */
        double R = 15.0 + 65.0 * random_uniform(), r0 = 0.01 + 0.2 * random_uniform();
        double slope = kind == 0 ? 0.0 : 0.3 * (2.0 * random_uniform() - 1.0);
        nom.speed_mps = 20.0 + 25.0 * random_uniform();
        nom.friction_coeff = kind == 2 ? 0.02 * random_uniform() : 0.0;
        nom.com_fraction = random_uniform() < 0.25 ? 0.5 + 0.5 * random_uniform() : 1.0;
        if (kind == 3) {
            if (!random_section(&rp, y, z, MAXP, 0.2 * random_uniform(), &prof, &nom.surface))
                continue;
        } else {
            ta_surface_for_slope(&nom.surface, R, r0, slope);
        }
        /* the box: corners in speed and turn radius (and fillet radius and slope on
         * the quarter circle: a slope tolerance moves a level box off the level) */
        double dv = 0.5 + 1.5 * random_uniform(), dR = 0.5, dr = 0.2 * r0, ds = kind == 0 && b % 8 ? 0.0 : 0.02;
        ta_sim_input in[MAXIN];
        int n = 0;
        char msg[256];
        int dims = kind == 3 ? 2 : 4;
        for (int m = 0; m < (1 << dims); m++) {
            in[n] = nom;
            in[n].speed_mps += m & 1 ? dv : -dv;
            if (kind == 3) {
                assert_int_equal(ta_surface_with_param(&nom.surface, TA_PARAM_TURN_RADIUS,
                                                       nom.surface.params[TA_PARAM_TURN_RADIUS] + (m & 2 ? dR : -dR),
                                                       &in[n].surface, msg, sizeof msg),
                                 0);
            } else {
                ta_surface_for_slope(&in[n].surface, R + (m & 2 ? dR : -dR), r0 + (m & 4 ? dr : -dr),
                                     slope + (m & 8 ? ds : -ds));
            }
            n++;
        }
        in[n++] = nom;
        /* the threshold: the nominal h_z at 3-20 deg, or out of reach */
        double thr;
        if (b % 12 == 11) {
            thr = 1e3;
        } else {
            ta_sim_result res;
            assert_int_equal(ta_zenith_at(sim, &nom, 3.0 + 17.0 * random_uniform(), &res), TA_OK);
            thr = fmax(res.zenith_height_m, 0.05);
        }
        /* the oracle: every input's full scan and refinement */
        double best = INFINITY;
        for (int i = 0; i < n; i++) {
            ta_critical c;
            assert_int_equal(ta_critical_angle(sim, &in[i], thr, 30.0, &c, msg, sizeof msg), TA_OK);
            sims_full += c.simulations;
            if (c.found && c.angle_deg < best)
                best = c.angle_deg;
            if (kind == 0 && isfinite(ta_zenith_bound_m(&in[i], 1.0)))
                proven++;
        }
        size_t which = 0;
        ta_critical w;
        long sims = 0;
        assert_int_equal(ta_smallest_critical_angle(sim, in, (size_t)n, thr, 30.0, &which, &w, &sims, msg, sizeof msg),
                         TA_OK);
        sims_warm += sims;
        fallbacks += w.warm_fallbacks;
        boxes++;
        if (w.found != isfinite(best))
            print_error("box %d (kind %d): found %d, the full scan %d\n", b, kind, w.found, isfinite(best));
        assert_int_equal(w.found, isfinite(best));
        if (!w.found) {
            none++;
        } else {
            expect_near("smallest critical angle deg", "the full scans from 0.01 deg (ta_critical_angle)",
                        w.angle_deg, best, TA_ANGLE_XTOL_DEG);
            exact += w.angle_deg == best;
        }
        ta_profile_free(prof);
    }
    print_message("%d boxes (%d without a crossing): %d equal to the last digit; simulations %ld warm, %ld full "
                  "scans; %d warm starts fell back; %d proven-class inputs\n",
                  boxes, none, exact, sims_warm, sims_full, fallbacks, proven);
    assert_true(proven > 0); /* the proven skip ran */
    assert_true(sims_warm < sims_full);
}

/* A steep floor lifts h_z above the levelled bound (measured: 1.21 times it
 * at -0.6 rad, about 1 / cos(beta): heights are measured with g cos(beta)),
 * so the check 0.5 deg below the bound's reach fails: the scan falls back to
 * 0.01 deg, with the same answer. */
static void test_fallback(void **state)
{
    (void)state;
    int fallbacks = 0;
    for (int i = 0; i < 8; i++) {
        ta_sim_input in;
        ta_sim_input_defaults(&in);
        double slope = i % 2 ? 0.6 : -0.6;
        ta_surface_for_slope(&in.surface, 75.0, 0.005, slope);
        in.speed_mps = 30.0;
        double thr = 1.5 + 0.1 * i;
        ta_critical own, warm;
        char msg[256];
        assert_int_equal(ta_critical_angle(sim, &in, thr, 30.0, &own, msg, sizeof msg), TA_OK);
        size_t which = 0;
        long sims = 0;
        assert_int_equal(ta_smallest_critical_angle(sim, &in, 1, thr, 30.0, &which, &warm, &sims, msg, sizeof msg),
                         TA_OK);
        assert_true(own.found && warm.found);
        expect_near("critical angle deg", "the full scan from 0.01 deg", warm.angle_deg, own.angle_deg,
                    TA_ANGLE_XTOL_DEG);
        print_message("slope %+.2f thr %.2f m: critical %.6f deg, %d fallback, %ld simulations (full scan %ld)\n",
                      slope, thr, warm.angle_deg, warm.warm_fallbacks, sims, own.simulations);
        fallbacks += warm.warm_fallbacks;
    }
    assert_true(fallbacks > 0);
}

int main(void)
{
    (void)random_compare; /* random_profile.h's, not used here */
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bound),
        cmocka_unit_test(test_monotone_quarter_circle),
        cmocka_unit_test(test_profiles_not_monotone),
        cmocka_unit_test(test_warm_against_full_scan),
        cmocka_unit_test(test_fallback),
    };
    return cmocka_run_group_tests_name("warm_start", tests, sim_setup, sim_teardown);
}
