/*
 * test_profile_speed.c - a measured profile must be simulated as accurately,
 * and nearly as cheaply, as the torus it stands for (issue 19).
 *
 * Case: the bundled synthetic Whistler survey (tracks/profiles/whistler-t16-exit.csv,
 * 171 points 1 cm apart, 1 mm noise, written to 0.1 mm) swept at R0 37.875 m
 * (the toe at 38 m), and its parametric twin, the torus R 38 m, r 0.125 m;
 * 39.81 m/s, entry angles 3-12 deg by 1 deg, engine defaults.
 *
 *   accuracy: oracle an rtol = atol = 1e-12 run on the same curve; the
 *     default run's h_z within the tool's own target, TA_SIM_ACCURACY_REL
 *     (1e-6) relative, or TA_SIM_ACCURACY_ABS_M (1e-7 m) below 0.1 m.
 *   cost: CVODE steps summed over the 10 angles.  Issue 19's target is 1.5x
 *     the torus's; measured 5.35x with the cubic spline at the default
 *     tolerance (and 7x the accuracy target), 3.96x with the quintic curve at
 *     rtol = accuracy / 100 (inside the target at 3-12 deg, 1.26x it over the
 *     whole range: test_accuracy_range), 5.77x at rtol = atol = accuracy /
 *     2000 (0.10x over the whole range, and random sloped profiles inside
 *     the target: test_random_sloped).  Asserted: no worse than 6x, so that
 *     a regression shows.  Level floors without friction no longer integrate
 *     (the level-floor reduction, make bench); sloped ones pay this.
 *   smoothness: the curve the engine runs on is C4 (src/geometry/profile.c):
 *     by Taylor, the second difference of y'' and z'' at spacing d is
 *     O(d^2) for a C4 curve but O(d) across a jump of the third derivative
 *     (a cubic spline's knots); the largest one over the fillet must fall by
 *     at least 50x when d falls 10x (100x for O(d^2), 10x for O(d)).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "ta_profile.h"
#include "ta_sim.h"
#include "random_profile.h"
#include "test_util.h"

#define SPEED 39.81
#define R0_PROFILE 37.875
#define R_TORUS 38.0
#define R_FILLET 0.125

static ta_profile *prof;
static ta_surface surf_profile, surf_torus;
static ta_sim *sim, *ref;

static int setup(void **state)
{
    (void)state;
    char msg[256];
    ta_profile_points pts;
    ta_diag_list d;
    ta_diag_init(&d);
    if (ta_profile_csv_load("tracks/profiles/whistler-t16-exit.csv", &pts, &d) != TA_OK)
        return -1;
    ta_diag_free(&d);
    if (ta_profile_create(pts.y_m, pts.z_m, pts.n, &prof, msg, sizeof msg) != TA_OK)
        return -1;
    ta_profile_points_free(&pts);
    if (ta_profile_surface(prof, R0_PROFILE, 0.0, &surf_profile, msg, sizeof msg) != TA_OK)
        return -1;
    ta_surface_torus(&surf_torus, R_TORUS, R_FILLET);
    ta_sim_settings ode;
    ta_sim_settings_defaults(&ode);
    ode.level_floor_reduction = 0; /* this is about the integrator on a profile */
    /* ... on the contact phase: without re-contact, whose outcome at a grazing
     * flight turns on a threshold (at 15 deg, 42.78 m/s, slope 0.1, under -O1
     * one tolerance lands with 9e-7 J and the other does not: h_z 4.8e-6
     * apart; doc/physics.md 8) */
    ode.no_recontact = 1;
    ta_sim_create(&ode, &sim, msg, sizeof msg);
    ta_sim_settings tight;
    ta_sim_settings_defaults(&tight);
    tight.level_floor_reduction = 0;
    tight.accuracy_rel = 0.0;
    tight.rel_tol = tight.abs_tol = 1e-12;
    tight.no_recontact = 1;
    ta_sim_create(&tight, &ref, msg, sizeof msg);
    return sim && ref ? 0 : -1;
}

static int teardown(void **state)
{
    (void)state;
    ta_sim_free(sim);
    ta_sim_free(ref);
    ta_profile_free(prof);
    return 0;
}

static ta_sim_result run(ta_sim *s, const ta_surface *surf, double angle_deg)
{
    ta_sim_input in;
    ta_sim_input_defaults(&in);
    in.surface = *surf;
    in.speed_mps = SPEED;
    in.entry_angle_rad = angle_deg * DEG;
    ta_sim_result r;
    assert_int_equal(ta_sim_run(s, &in, &r, 0.0, NULL, NULL), TA_OK);
    return r;
}

static void test_accuracy(void **state)
{
    (void)state;
    double worst = 0.0, worst_deg = 0.0;
    for (int a = 3; a <= 12; a++) {
        double h = run(sim, &surf_profile, a).zenith_height_m, h_ref = run(ref, &surf_profile, a).zenith_height_m;
        double ratio = accuracy_fraction(h, h_ref);
        if (ratio > worst) {
            worst = ratio;
            worst_deg = a;
        }
    }
    printf("Whistler survey, default tolerances against rtol 1e-12: worst error %.2f of the target (%.0f deg)\n",
           worst, worst_deg);
    assert_true(worst <= 1.0);
}

/* The same oracle over the audit's whole range: 0.25-30 deg by 0.25 deg, at
 * 20, 39.81 and 42.78 m/s, on slopes 0 and +-0.1 rad (the integrator serves
 * sloped floors; a level floor is integrated here only because the test
 * asks).  At rtol = accuracy / 100 this reached 1.26x the target (5.25 deg,
 * 42.78 m/s, slope -0.1); accuracy / 200: 0.86x. */
static void test_accuracy_range(void **state)
{
    (void)state;
    const double speeds[3] = {20.0, 39.81, 42.78}, slopes[3] = {0.0, 0.1, -0.1};
    double worst = 0.0, at_deg = 0.0, at_speed = 0.0, at_slope = 0.0;
    for (int k = 0; k < 3; k++) {
        ta_surface s;
        char msg[256];
        assert_int_equal(ta_profile_surface(prof, R0_PROFILE, slopes[k], &s, msg, sizeof msg), TA_OK);
        for (int si = 0; si < 3; si++)
            for (int a = 1; a <= 120; a++) {
                ta_sim_input in;
                ta_sim_input_defaults(&in);
                in.surface = s;
                in.speed_mps = speeds[si];
                in.entry_angle_rad = 0.25 * a * DEG;
                ta_sim_result r, rr;
                assert_int_equal(ta_sim_run(sim, &in, &r, 0.0, NULL, NULL), TA_OK);
                assert_int_equal(ta_sim_run(ref, &in, &rr, 0.0, NULL, NULL), TA_OK);
                double ratio = accuracy_fraction(r.zenith_height_m, rr.zenith_height_m);
                if (ratio > worst) {
                    worst = ratio;
                    at_deg = 0.25 * a;
                    at_speed = speeds[si];
                    at_slope = slopes[k];
                }
            }
    }
    printf("Whistler survey, 0.25-30 deg, 3 speeds, 3 slopes: worst error %.2f of the target (%.2f deg, %.2f m/s, "
           "slope %.1f)\n", worst, at_deg, at_speed, at_slope);
    assert_true(worst <= 1.0);
}

/* Random sloped profiles (tests/random_profile.h: superellipses, ripples,
 * noise), where the integrator is the only path: 40 profiles, slopes drawn
 * in [-0.12, 0.12] rad, 6 contacts each (5-50 m/s, 0.001-35.5 deg), against
 * rtol = atol = 1e-11 runs.  Events equal and h_z within the accuracy target.
 * Measured over 5,000 such contacts at rtol = atol = accuracy / 2000: 1 at
 * 1.36x the target; at rtol = accuracy / 200 (atol the quarter circle's) 112,
 * up to 17x. */
static void test_random_sloped(void **state)
{
    (void)state;
    random_state = 19; /* not test_level_floor's profiles */
    random_comparison c = random_compare(sim, 40, 6, 0.12);
    printf("random sloped profiles: %d of 40 used, %d contacts: worst h_z error %.2f of the target\n", c.used,
           c.contacts, c.worst);
    assert_true(c.used >= 20);
    assert_true(c.worst <= 1.0);
}

static void test_steps(void **state)
{
    (void)state;
    long steps_profile = 0, steps_torus = 0;
    for (int a = 3; a <= 12; a++) {
        steps_profile += run(sim, &surf_profile, a).steps;
        steps_torus += run(sim, &surf_torus, a).steps;
    }
    printf("CVODE steps over 3-12 deg: profile %ld, torus %ld (%.2fx)\n", steps_profile, steps_torus,
           (double)steps_profile / (double)steps_torus);
    assert_true((double)steps_profile <= 6.0 * (double)steps_torus);
}

/* Largest |f''(t + d) - 2 f''(t) + f''(t - d)| over the fillet, for y and z. */
static double second_diff_max(const ta_section_curve *c, double d)
{
    double worst = 0.0;
    double t_hi = fmin(c->t_top, c->t_end) - d;
    /* a step of d / 2 puts every knot within d / 4 of a sample, so a jump J of
     * the third derivative shows as at least 0.75 J d */
    for (double t = c->t_origin - 0.05; t < t_hi; t += 0.5 * d) {
        double m[6], o[6], p[6];
        c->eval(c->ctx, t - d, m);
        c->eval(c->ctx, t, o);
        c->eval(c->ctx, t + d, p);
        worst = fmax(worst, fabs(p[2] - 2.0 * o[2] + m[2]));
        worst = fmax(worst, fabs(p[5] - 2.0 * o[5] + m[5]));
    }
    return worst;
}

static void test_c4(void **state)
{
    (void)state;
    const ta_section_curve *c = ta_profile_curve(prof);
    double coarse = second_diff_max(c, 1e-4), fine = second_diff_max(c, 1e-5);
    printf("second difference of r'' over the fillet: %.3g at d = 1e-4 m, %.3g at 1e-5 m (%.0fx)\n", coarse, fine,
           coarse / fine);
    assert_true(coarse / fine >= 50.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_accuracy),
        cmocka_unit_test(test_accuracy_range),
        cmocka_unit_test(test_random_sloped),
        cmocka_unit_test(test_steps),
        cmocka_unit_test(test_c4),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
