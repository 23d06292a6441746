/*
 * test_search.c - critical angle and worst case over an envelope.
 *
 * Oracles: plain bisection on the same simulation (they agree to 1e-5 deg); the paper's Fig. 6c (critical angle for h_w = 1 m at the accident
 * speed near 7.9 deg); a brute-force grid for the envelope maximum.  The batched
 * searches (ta_angle_searches: both scans sharing their angles;
 * ta_smallest_critical_angle over several inputs) against the same bisection,
 * 1e-5 deg, and the envelope search run alone (h_z to the accuracy target).
 */
#include <stdlib.h>

#include "ta_search.h"
#include "test_sim.h"
#include "test_util.h"

static ta_sim_input make_input(double R, double r, double slope, double speed)
{
    ta_sim_input in;
    ta_sim_input_defaults(&in);
    ta_surface_for_slope(&in.surface, R, r, slope);
    in.speed_mps = speed;
    in.entry_angle_rad = 0.1;
    return in;
}

static double zenith(const ta_sim_input *in, double deg)
{
    ta_sim_result r;
    assert_int_equal(ta_zenith_at(sim, in, deg, &r), TA_OK);
    return r.zenith_height_m;
}

/* Smallest angle with h_z >= thr, by scanning at 0.05 deg then bisecting to 1e-9 deg. */
static int bisect_critical(const ta_sim_input *in, double thr, double *angle)
{
    double lo = 0.01;
    if (zenith(in, lo) >= thr) {
        *angle = lo;
        return 1;
    }
    for (double hi = 0.05; hi <= 30.0 + 1e-9; hi += 0.05) {
        if (zenith(in, hi) >= thr) {
            while (hi - lo > 1e-9) {
                double mid = 0.5 * (lo + hi);
                if (zenith(in, mid) >= thr)
                    hi = mid;
                else
                    lo = mid;
            }
            *angle = hi;
            return 1;
        }
        lo = hi;
    }
    return 0;
}

static void test_paper_critical(void **state)
{
    (void)state;
    ta_sim_input in = make_input(38.0, 0.125, 0.0, 39.81);
    ta_critical c;
    char msg[256];
    assert_int_equal(ta_critical_angle(sim, &in, 1.0, 30.0, &c, msg, sizeof msg), TA_OK);
    assert_true(c.found);
    print_message("critical angle at 39.81 m/s, h_w 1 m: %.6f deg (%ld sims)\n", c.angle_deg, c.simulations);
    expect_near("critical angle deg", "paper, Fig. 6c: h_z = 1 m just below 8 deg", c.angle_deg, 7.9, 0.1);
    in.speed_mps = 42.78;
    assert_int_equal(ta_critical_angle(sim, &in, 1.0, 30.0, &c, msg, sizeof msg), TA_OK);
    print_message("critical angle at 42.78 m/s: %.6f deg\n", c.angle_deg);
    expect_near("critical angle deg", "paper, Fig. 6c read at h_w = 1 m: about 7.5 deg at the measured maximum", c.angle_deg, 7.5, 0.15);
}

static void test_critical_against_bisection(void **state)
{
    (void)state;
    int cases = 0, none = 0;
    double worst = 0.0;
    for (int i = 0; i < 36; i++) {
        double R = 15.0 + 13.0 * (i % 6);
        double r = 0.04 + 0.05 * ((i / 6) % 3);
        double slope = ((i % 5) - 2) * 0.05;
        double speed = 22.0 + 3.5 * (i % 7);
        const double thresholds[4] = {0.6, 1.1, 3.0, 12.0}; /* m; 12 m is out of reach of the slower cases */
        double thr = thresholds[i % 4];
        ta_sim_input in = make_input(R, r, slope, speed);
        ta_critical c;
        char msg[256];
        assert_int_equal(ta_critical_angle(sim, &in, thr, 30.0, &c, msg, sizeof msg), TA_OK);
        double ref;
        int found = bisect_critical(&in, thr, &ref);
        assert_int_equal(c.found, found);
        cases++;
        if (!found) {
            none++;
            continue;
        }
        double err = fabs(c.angle_deg - ref);
        if (err > worst)
            worst = err;
        expect_near("critical angle deg", "bisection on the same simulation", c.angle_deg, ref, 1e-5);
    }
    print_message("%d sections, %d without a critical angle, worst |NLopt - bisection| = %.3g deg\n", cases,
                  none, worst);
    assert_true(cases >= 30);
    assert_true(none >= 1);
}

static void test_worst_in_envelope(void **state)
{
    (void)state;
    ta_sim_input in = make_input(38.0, 0.125, 0.0, 42.78);
    ta_worst w;
    char msg[256];
    assert_int_equal(ta_worst_in_envelope(sim, &in, 0.5, 12.0, &w, msg, sizeof msg), TA_OK);
    double grid_best = 0.0;
    for (int i = 0; i <= 230; i++) {
        double h = zenith(&in, 0.5 + 0.05 * i);
        if (h > grid_best)
            grid_best = h;
    }
    print_message("worst h_z %.6f m at %.4f deg; grid best %.6f m\n", w.at_worst.zenith_height_m, w.angle_deg,
                  grid_best);
    assert_true(w.at_worst.zenith_height_m >= grid_best - 1e-9);
}

/* The two scans sharing their angles give what the searches give alone. */
static void test_angle_searches_combined(void **state)
{
    (void)state;
    for (int i = 0; i < 12; i++) {
        ta_sim_input in = make_input(15.0 + 13.0 * (i % 6), 0.04 + 0.05 * (i % 3), ((i % 5) - 2) * 0.05,
                                     22.0 + 3.5 * (i % 7));
        const double thr = i % 2 ? 0.6 : 3.0;
        ta_worst w, w_alone;
        ta_critical c;
        char msg[256];
        assert_int_equal(ta_angle_searches(sim, &in, 0.5, 12.0, thr, 30.0, &w, &c, msg, sizeof msg), TA_OK);
        assert_int_equal(ta_worst_in_envelope(sim, &in, 0.5, 12.0, &w_alone, msg, sizeof msg), TA_OK);
        double h = w_alone.at_worst.zenith_height_m;
        expect_near("worst h_z m", "ta_worst_in_envelope alone, accuracy target (1e-6 rel + 1e-7 m)",
                    w.at_worst.zenith_height_m, h, TA_SIM_ACCURACY_REL * h + TA_SIM_ACCURACY_ABS_M);
        double ref;
        int found = bisect_critical(&in, thr, &ref);
        assert_int_equal(c.found, found);
        if (found)
            expect_near("critical angle deg", "bisection on the same simulation", c.angle_deg, ref, 1e-5);
    }
}

/* The smallest critical angle over groups of inputs (one batch of scans, only
 * the candidates refined) is the smallest of the bisected ones. */
static void test_smallest_critical(void **state)
{
    (void)state;
    enum { GROUP = 6 };
    for (int g = 0; g < 4; g++) {
        ta_sim_input in[GROUP];
        double best = INFINITY;
        for (int k = 0; k < GROUP; k++) {
            int i = g * GROUP + k;
            in[k] = make_input(30.0 + 2.0 * k, 0.10 + 0.01 * (k % 3), 0.02 * (k % 2), 33.0 + 0.5 * (i % 4));
            double ref;
            if (bisect_critical(&in[k], 1.2 + 0.5 * g, &ref) && ref < best)
                best = ref;
        }
        size_t which = 0;
        ta_critical c;
        long sims = 0;
        char msg[256];
        assert_int_equal(ta_smallest_critical_angle(sim, in, GROUP, 1.2 + 0.5 * g, 30.0, &which, &c, &sims, msg,
                                                    sizeof msg),
                         TA_OK);
        assert_int_equal(c.found, isfinite(best));
        if (!c.found)
            continue;
        print_message("group %d: smallest critical angle %.6f deg (input %zu, %ld sims)\n", g, c.angle_deg, which,
                      sims);
        expect_near("smallest critical angle deg", "the smallest of the bisected ones", c.angle_deg, best, 1e-5);
        double own;
        assert_true(bisect_critical(&in[which], 1.2 + 0.5 * g, &own));
        expect_near("critical angle of the input named deg", "its bisection", own, best, 1e-5);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_paper_critical),
        cmocka_unit_test(test_critical_against_bisection),
        cmocka_unit_test(test_worst_in_envelope),
        cmocka_unit_test(test_angle_searches_combined),
        cmocka_unit_test(test_smallest_critical),
    };
    return cmocka_run_group_tests_name("search", tests, sim_setup, sim_teardown);
}
